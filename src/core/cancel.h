/*
 * cancel.h — core: a host's way to stop long work before its end, such as
 * a lesson's wall-time limit stopping a run of a whole heavy frame.
 *
 * The core has no clock and no threads; a host that must bound the time of
 * a call hands it an rs_cancel, which the long loops (a run of sub-steps,
 * the counting pass of a scene with effects, the row starts of incremental
 * stepping, an accuracy render) ask between slices of RS_CANCEL_SLICE
 * sub-steps, pixels or rows of work. Once it answers yes the work is left
 * where it is, in a state as valid as any other position, and the call says
 * it stopped. NULL never stops.
 */
#ifndef RS_CANCEL_H
#define RS_CANCEL_H

#define RS_CANCEL_SLICE 4096 /* sub-steps or pixels between two questions: well under a millisecond */

typedef struct rs_cancel {
    int (*stop)(void *user); /* nonzero: stop now */
    void *user;
} rs_cancel;

/* 1 if c asks to stop (never for NULL). */
static inline int rs_cancel_asked(const rs_cancel *c) { return c && c->stop(c->user); }

#endif
