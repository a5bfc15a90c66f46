/*
 * snap_fill.h — core: a precision's core fills the panels' snapshot
 * (snap.h) from its stepper.
 */
#ifndef RS_SNAP_FILL_H
#define RS_SNAP_FILL_H

#include "snap.h"
#include "stepper.h"

/* Fills o (zeroed, or filled before: its arrays are reused) with st at its
 * position, the scene's part included; st NULL or without a scene leaves o
 * empty (o->scene NULL). RS_ERR_NOMEM leaves it empty too. The snapshot
 * points into st (its picture, the scene's file name and the core's static
 * texts): it is valid while st is and until st moves. */
rs_status rs_snap_fill(rs_snap *o, const rs_stepper *st, rs_error *e);

/* rs_snap_fill for a stepper held as an opaque pointer: an rs_snap_fill_fn,
 * what a host hands a view (draw/view.h's fill) with the stepper as core. */
rs_status rs_snap_fill_from(rs_snap *o, const void *stepper, rs_error *e);

#endif
