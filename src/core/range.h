/*
 * range.h — core: the steps an export shows (mark.h) as stepper positions.
 *
 * Positions come from the stepper's own functions, never from arithmetic on
 * sub-steps per pixel, so they stay right whatever number of sub-steps a
 * pixel takes.
 */
#ifndef RS_RANGE_H
#define RS_RANGE_H

#include "error.h"
#include "mark.h"
#include "stepper.h"

/* The stepper position of mark m. Moves st (it is left at *pos). Returns
 * RS_ERR_USAGE when the pixel is off the screen or the pixel has fewer than
 * m->sub sub-steps (the message says how many it has). */
rs_status rs_mark_pos(rs_stepper *st, const rs_mark *m, long long *pos, rs_error *e);

/* The positions of a range's frames: from, then every step of `every` after
 * it up to and including `to` (a sub-step range ends exactly at `to`; a
 * pixel or row range at the last pixel or row end not past it). Fills a
 * malloc'd array the caller frees. Moves st. RS_ERR_USAGE if to < from. */
rs_status rs_range_positions(rs_stepper *st, long long from, long long to, rs_every every,
                             long long **out, long *n, rs_error *e);

#endif
