/*
 * mark.h — core, precision-neutral: the steps an export shows, named the
 * way a teacher names them (a pixel, a sub-step of a pixel, a range of
 * either), as read from the command line.
 *
 * A mark is "X,Y" (after pixel (X, Y) is written) or "X,Y:N" (after the
 * first N sub-steps of pixel (X, Y): 1 = V built, 2 = object 0 tested, …).
 * A range is "A..B", two marks, frames taken from A to B inclusive at every
 * sub-step, pixel or row. Reading them needs no stepper, so the commands
 * compiled once read them here; their positions are a precision's stepper's
 * (range.h, through the door).
 */
#ifndef RS_MARK_H
#define RS_MARK_H

#include <stddef.h>

#include "error.h"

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

#endif
