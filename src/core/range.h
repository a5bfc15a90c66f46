/*
 * range.h — core: the steps an export shows, named the way a teacher names
 * them (a pixel, a sub-step of a pixel, a range of either).
 *
 * A mark is "X,Y" (after pixel (X, Y) is written) or "X,Y:N" (after the
 * first N sub-steps of pixel (X, Y): 1 = V built, 2 = object 0 tested, …).
 * A range is "A..B", two marks, frames taken from A to B inclusive at every
 * sub-step, pixel or row. Positions come from the stepper's own functions,
 * never from arithmetic on sub-steps per pixel, so they stay right whatever
 * number of sub-steps a pixel takes.
 */
#ifndef RS_RANGE_H
#define RS_RANGE_H

#include "error.h"
#include "stepper.h"

/* A step of the scan: pixel (x, y) after `sub` of its sub-steps (−1: all of them). */
typedef struct rs_mark {
    int x, y;
    int sub;
} rs_mark;

/* How far apart the frames of a range are. */
typedef enum rs_every {
    RS_EVERY_SUB,   /* every sub-step */
    RS_EVERY_PIXEL, /* every pixel, once written */
    RS_EVERY_ROW    /* every row, once its last pixel is written */
} rs_every;

/* Parses "X,Y" or "X,Y:N" (len bytes of text). RS_ERR_USAGE names the text. */
rs_status rs_mark_parse(const char *text, size_t len, rs_mark *m, rs_error *e);

/* Parses "A..B" into two marks. */
rs_status rs_range_parse(const char *text, rs_mark *a, rs_mark *b, rs_error *e);

/* Parses "sub", "pixel" or "row"; −1 if it is none of them. */
int rs_every_parse(const char *name);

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
