/*
 * door_lesson.h — core: what the door offers lessons (door.h, "for
 * lessons"), in this precision; included by door.c, which makes these the
 * door's functions.
 */
#ifndef RS_DOOR_LESSON_H
#define RS_DOOR_LESSON_H

#include "debugger.h"
#include "quantity.h"
#include "scene.h"

/* door->effects on a core's scene s and debugger d. */
rs_status rs_door_lesson_effects(rs_scene *s, rs_debugger *d, const char *text, size_t len,
                                 const double *ambient, rs_reading r, rs_formula f,
                                 const rs_cancel *cancel, rs_error *e);

/* door->quantity on the debugger's stepper st (quantity.c). */
int rs_door_lesson_quantity(const rs_stepper *st, const char *name, rs_quantity *q, rs_tr_in_fn tr,
                            int lang, char *why, size_t n);

#endif
