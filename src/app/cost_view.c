/*
 * cost_view.c — app: the window's cost map, counted through the door and
 * kept until its scene, reading, formula or core change (cost_view.h).
 */
#include "app/cost_view.h"

#include <stdio.h>
#include <string.h>

#include "base/i18n.h"

void rs_cost_view_init(rs_cost_view *cv)
{
    memset(cv, 0, sizeof *cv);
    cv->generation = -1;
}

void rs_cost_view_free(rs_cost_view *cv)
{
    rs_cost_map_free(&cv->map);
    rs_cost_view_init(cv);
}

int rs_cost_view_map(rs_cost_view *cv, const rs_door *door, const rs_core *c, long generation, char *err,
                     size_t errn)
{
    const rs_core_state *s = door->state(c);
    if (cv->valid && cv->core == c && cv->precision == door->precision && cv->generation == generation &&
        cv->reading.errata == s->reading.errata && cv->reading.stepping == s->reading.stepping &&
        cv->formula == s->formula)
        return 0;
    rs_cost_view_free(cv);
    rs_error e;
    if (door->cost(c, &cv->map, &e) != RS_OK) {
        snprintf(err, errn, "%s", _("out of memory for the cost map"));
        return 1;
    }
    cv->valid = 1;
    cv->core = c;
    cv->precision = door->precision;
    cv->generation = generation;
    cv->reading = s->reading;
    cv->formula = s->formula;
    return 0;
}
