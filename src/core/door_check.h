/*
 * door_check.h — core: the door's part for `raystep check` (door_check.c),
 * which only door.c calls.
 */
#ifndef RS_DOOR_CHECK_H
#define RS_DOOR_CHECK_H

#include "check_rec.h"
#include "door_core.h"

/* The scene of c as the student's functions see it, in doubles, into sc, and
 * each object's kind (0 sphere, 1 plane) into kinds. Returns
 * RS_CHK_SCENE_OK, or why it cannot be checked (rs_chk_refusal): its camera (read as the
 * fixed reading) cannot be built (e says why), it has more than
 * RS_CHK_OBJECTS objects, or an object that is neither a sphere nor a
 * plane (*m says which). */
int rs_door_check_scene(const rs_core *c, rs_chk_scene *sc, int *kinds, rs_chk_misfit *m,
                        rs_error *e);

/* A comparison against the reference of c's scene (c must outlive it).
 * `loose` (a values file) compares what is given, in any order, instead of
 * demanding every pixel in the scan's order. NULL if memory is short. */
struct rs_chk_cmp *rs_door_check_new(const rs_core *c, int loose);
int rs_door_check_take(void *cmp, const rs_chk_rec *r); /* 1 once every reading has diverged */
void rs_door_check_result(const struct rs_chk_cmp *c, rs_chk_result *out);
void rs_door_check_free(struct rs_chk_cmp *c);

/* Follows reading r alone past each of its divergences (`check --debug`):
 * seen(ctx, d, V) is told of every one as it comes, with the student's V
 * of its pixel (NULL for the camera's, or before a pixel's V), and the
 * comparison goes on to the end. Call before the first record. */
void rs_door_check_follow(struct rs_chk_cmp *c, const rs_chk_reading *r,
                          void (*seen)(void *ctx, const rs_chk_div *d, const double *V),
                          void *ctx);

#endif
