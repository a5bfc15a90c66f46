/*
 * debugger.h — core: the debugger's controller, the stepper plus everything a
 * teacher does with it (step at four sizes both ways, run at a speed, stop at
 * breakpoints, switch the lecture's slips on and off mid-frame).
 *
 * Every input of the window that moves or stops the debugger becomes an
 * rs_action and goes through rs_debugger_apply, so a test or a lesson drives
 * the debugger exactly as the keyboard and the mouse do, without a window.
 * What only changes what is shown (zoom, orbit, theme...) is the window's:
 * its command table (src/app/commands.c) names those, and names these
 * actions' keys.
 *
 * Times and speeds are the host's wall clock, in double whatever `real` is:
 * they pace the loop and never enter the lecture's formulas.
 */
#ifndef RS_DEBUGGER_H
#define RS_DEBUGGER_H

#include "camera.h"
#include "error.h"
#include "object.h"
#include "scene.h"
#include "stepper.h"
#include "action.h"

/* Everything a user can ask of the debugger. Keys are the window's defaults
 * (src/app/commands.c). */
/* The controller. Plain data: hosts read any field; only the functions change it. */
typedef struct rs_debugger {
    const rs_scene *scene; /* not owned; must outlive the debugger */
    rs_stepper st;         /* the loop, built for `reading` and `formula` */
    int camera;            /* camera steps shown (step.h's rs_cam_step): below RS_CAM_STEPS
                            * only at position 0, where the camera is being built */
    rs_reading reading;
    rs_formula formula;
    int running;           /* 1 while running: at full speed, or at settings.speed if animating */
    double carry;          /* fraction of a sub-step owed to the next tick */
    rs_dbg_settings settings; /* the speed and the breakpoints */
    /* Last stop. */
    rs_stop stop;
    int stop_object;  /* object of RS_STOP_HIT / RS_STOP_NEG_ROOT / RS_STOP_NAN, -1 if none */
    unsigned events;  /* RS_EV_* of the last sub-step executed by an action or a tick */
    rs_error error;   /* why the last action that failed failed */
    /* Not owned: the full-speed render of the scene in the current reading
     * and formula, or NULL. Forward moves take the pixels they pass over
     * from it (rs_stepper_seek_with); a reading change drops it. */
    const rs_image *frame;
} rs_debugger;

/* Builds a debugger at position 0, the camera built (RS_CAM_STEPS), paused,
 * with no breakpoints. Its steps go back into the camera's construction
 * from there (one sub-step back, or Home to the data) and forwards through
 * it again: a pixel step from anywhere in it ends after pixel (0, 0). Errors are
 * those of rs_stepper_init (a camera the reading cannot build). */
rs_status rs_debugger_init(rs_debugger *d, const rs_scene *scene, rs_reading r, rs_formula f,
                           rs_error *e);
/* rs_debugger_init with a host's cancel (cancel.h; may be NULL, not owned,
 * must outlive the debugger), asked as the stepper is built
 * (RS_ERR_STOPPED if it stops that) and in every long move or run after:
 * a move it stops ends short of its target, at a valid position. */
rs_status rs_debugger_init_cancel(rs_debugger *d, const rs_scene *scene, rs_reading r,
                                  rs_formula f, const rs_cancel *cancel, rs_error *e);
void rs_debugger_free(rs_debugger *d);

/* Applies one action. RS_ACT_NONE changes nothing. A reading change that the camera cannot
 * build (RS_ERR_CAMERA) leaves the debugger as it was and returns the error;
 * a bad argument (slip index, pixel off the screen) returns RS_ERR_USAGE.
 * Either way d->error says why, in one line. */
rs_status rs_debugger_apply(rs_debugger *d, const rs_action *a);

/* The reading and formula a TOGGLE_SLIP, TOGGLE_STEPPING or TOGGLE_FORMULA
 * action asks for; RS_ERR_USAGE for a slip that does not exist or another
 * action. */
rs_status rs_debugger_reading_for(const rs_debugger *d, const rs_action *a, rs_reading *r,
                                  rs_formula *f, rs_error *e);

/* Replaces the stepper by *fresh (built on the same scene for another
 * reading or formula, perhaps on another thread) and moves it to the old
 * position, as a reading toggle does; the old stepper is freed and *fresh
 * belongs to d. frame (may be NULL) is fresh's full-speed render, kept as
 * d->frame, so that the move costs one pixel's replay. */
void rs_debugger_adopt(rs_debugger *d, rs_stepper *fresh, const rs_image *frame);

/* 1 if any breakpoint is armed. */
int rs_debugger_armed(const rs_debugger *d);

/* Advances a running debugger by `seconds` of wall time: speed·seconds
 * sub-steps when animating (fractions carry over), RS_DBG_SPEED_FULL·seconds
 * at full speed, stopping at a breakpoint or the frame's end. A host that
 * runs at full speed hands out short slices between its events, so that a
 * key press stops the run. Returns 1 if the position changed (the host
 * should redraw). */
int rs_debugger_tick(rs_debugger *d, double seconds);

/* Continues for at most n sub-steps with the breakpoints armed, as a tick
 * does; returns the sub-steps executed. Running state is not changed. */
long long rs_debugger_run(rs_debugger *d, long long n);

/* 1 if a pixel breakpoint is set at (x, y). */
int rs_debugger_breaks_at(const rs_debugger *d, int x, int y);

#endif
