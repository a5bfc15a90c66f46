/* The lecture as printed: DYTV = DXTV × VV, H = W, rays from the corner VV0,
 * V stepped by additions and only V.x reset at the end of a row. */
#define AS_PRINTED
#include "solution.c"
