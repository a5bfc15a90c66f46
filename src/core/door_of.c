/*
 * door_of.c — core, precision-neutral: the doors the program holds
 * (door.h), one per precision whose core it links.
 */
#include "door.h"

const rs_door *rs_doors[RS_PREC_COUNT];

const rs_door *rs_door_of(int p) { return p >= 0 && p < RS_PREC_COUNT ? rs_doors[p] : NULL; }
