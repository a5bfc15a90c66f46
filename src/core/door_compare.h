/*
 * door_compare.h — core: the door's function for `raystep compare`
 * (door.h), implemented in door_compare.c; only door.c includes this.
 */
#ifndef RS_DOOR_COMPARE_H
#define RS_DOOR_COMPARE_H

#include "door.h"

rs_status rs_door_compare_frame(const rs_core *c, int threads, uint32_t *px, rs_sample *smp,
                                rs_error *e);

#endif
