/*
 * door_of.c — core, precision-neutral: the doors the program holds
 * (door.h), one per precision whose core it links, the precision a command
 * opens by default, and every precision's build (precision.h).
 */
#include "door.h"

const rs_door *rs_doors[RS_PREC_COUNT];

int rs_precision_default = RS_PREC_DOUBLE;

const rs_prec_build *const *rs_prec_builds;

const rs_door *rs_door_of(int p) { return p >= 0 && p < RS_PREC_COUNT ? rs_doors[p] : NULL; }
