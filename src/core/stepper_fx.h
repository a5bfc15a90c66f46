/*
 * stepper_fx.h — core: private to the stepper; the sub-steps of a pixel when
 * the scene asks for effects (stepper_fx.c), and what they share with the
 * flat loop (stepper.c).
 */
#ifndef RS_STEPPER_FX_H
#define RS_STEPPER_FX_H

#include "stepper.h"

/* Decodes the scene's colours for the effects; RS_ERR_NOMEM on failure. */
rs_status rs_stepper_fx_init(rs_stepper *st);

/* Executes one sub-step of a scene with effects (st->pos < st->total). */
unsigned rs_stepper_fx_step(rs_stepper *st);

/* putpixel(x, y, cor) with st->color, and the move to the next pixel. */
unsigned rs_stepper_write_pixel(rs_stepper *st);

#endif
