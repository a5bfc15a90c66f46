/*
 * snap_of.h — tests: a stepper's snapshot (core/snap.h), filled as a host
 * fills it for the panels, for the tests that call the panels' own
 * functions (rs_eq_build, rs_code_state, ...) at a stepper's position.
 */
#ifndef RS_TESTS_DRAW_SNAP_OF_H
#define RS_TESTS_DRAW_SNAP_OF_H

#include "core/snap_fill.h"

/* st's snapshot at its present position (empty if st is NULL), in one
 * snapshot refilled at each call: what it returned before is stale once
 * the stepper moves. Like rs_view_snap's, it lives as long as the test
 * program. */
static rs_snap snap_of_one;

static inline const rs_snap *snap_of(const rs_stepper *st)
{
    rs_error e;
    if (rs_snap_fill(&snap_of_one, st, &e) != RS_OK)
        snap_of_one.scene = NULL;
    return &snap_of_one;
}

#endif
