/*
 * core_of.c — front: the core a command opens, in the precision its
 * reading options name (commands.h).
 */
#include "commands.h"

const rs_door *rs_door_for(const rs_options *o)
{
    const rs_door *d = rs_door_of(o->precision >= 0 ? o->precision : rs_precision_default);
    if (!d)
        rs_report("this program holds one precision only");
    return d;
}
