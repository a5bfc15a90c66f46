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

/* Everything a user can ask of the debugger. Keys are the window's defaults
 * (src/app/commands.c). */
typedef enum rs_action_kind {
    RS_ACT_NONE,
    /* ---- stepping forwards ---- */
    RS_ACT_STEP_INTO,  /* one sub-step (F11, '.') */
    RS_ACT_STEP_OVER,  /* to the end of the next pixel (F10, PgDn, Right) */
    RS_ACT_STEP_OUT,   /* finish the current pixel (Shift+F11) */
    RS_ACT_NEXT_ROW,   /* the same pixel and sub-step one row down (Down) */
    RS_ACT_RUN_TO_END, /* to the end of the frame, ignoring breakpoints (End) */
    /* ---- stepping backwards: no limit, any size, across the whole frame ---- */
    RS_ACT_BACK_SUB,   /* one sub-step back (Backspace, ',') */
    RS_ACT_BACK_PIXEL, /* to the end of the previous pixel (Shift+F10, PgUp, Left) */
    RS_ACT_BACK_ROW,   /* the same pixel and sub-step one row up (Up): Down then Up returns */
    RS_ACT_BACK_FRAME, /* to the start of the frame (Home) */
    /* ---- running ---- */
    RS_ACT_CONTINUE,    /* run at full speed to a breakpoint, the frame's end or a key (F5) */
    RS_ACT_PAUSE,       /* stop running */
    RS_ACT_RUN_PAUSE,   /* animate if paused, pause if running (Space) */
    RS_ACT_SPEED_UP,    /* next speed of the 1-2-5 ladder ('+', '=') */
    RS_ACT_SPEED_DOWN,  /* previous speed ('-') */
    RS_ACT_RUN_TO_PIXEL, /* to just after pixel (x, y) is written (click in the image) */
    RS_ACT_ANIMATE,      /* run slowly, at the speed, so each sub-step can be watched (A) */
    /* ---- the reading of the lecture: the scan re-runs to the same position ---- */
    RS_ACT_TOGGLE_SLIP,     /* slip `index` (0..3, keys 1-4) */
    RS_ACT_TOGGLE_STEPPING, /* direct <-> incremental (S) */
    RS_ACT_TOGGLE_FORMULA,  /* stable <-> naive (Q) */
    /* ---- breakpoints ---- */
    RS_ACT_BREAK_PIXEL,    /* at pixel (x, y); x < 0: the current pixel (B, right click) */
    RS_ACT_BREAK_HIT,      /* when object `index` is hit (Alt+0..9) */
    RS_ACT_BREAK_EDGE,     /* where the winner changes along a row: a silhouette edge (E) */
    RS_ACT_BREAK_NEG_ROOT, /* at a root s < 0: an object behind the observer (O) */
    RS_ACT_BREAK_NAN,      /* at a NaN (N) */
    RS_ACT_BREAK_CLEAR,    /* remove every breakpoint (Shift+B) */
    RS_ACT_COUNT
} rs_action_kind;

/* One input. Only the fields the kind names are read. */
typedef struct rs_action {
    rs_action_kind kind;
    int x, y;       /* pixel of RUN_TO_PIXEL and BREAK_PIXEL */
    int index;      /* slip or object */
} rs_action;

/* Why the debugger last stopped, for the status bar. */
typedef enum rs_stop {
    RS_STOP_NONE,       /* stepped, or never ran */
    RS_STOP_PAUSED,     /* paused by the user */
    RS_STOP_FRAME_END,  /* ran to the end of the frame */
    RS_STOP_PIXEL,      /* pixel breakpoint (after that pixel's BUILD_V) */
    RS_STOP_HIT,        /* object stop_object was hit */
    RS_STOP_EDGE,       /* the pixel just written shows another object (or a miss) than its left neighbour */
    RS_STOP_NEG_ROOT,   /* the object just tested has a root with s < 0 */
    RS_STOP_NAN         /* a NaN appeared */
} rs_stop;

#define RS_DBG_PIXEL_BREAKS 32 /* pixel breakpoints at once */
#define RS_DBG_HIT_BREAKS 64   /* objects 0..63 can carry a hit breakpoint */
#define RS_DBG_SPEED_MIN 1.0   /* sub-steps per second at the bottom of the ladder */
#define RS_DBG_SPEED_MAX 5e6   /* and at the top */
#define RS_DBG_SPEED_DEFAULT 20.0
#define RS_DBG_SPEED_FULL 1e8  /* sub-steps per second of host time a full-speed run is given */

/* What the teacher has set that outlives one debugger: how it runs and where
 * it stops. Plain numbers, laid out alike whatever `real` is, so that a
 * reload keeps them and Shift+P carries them to another precision's build,
 * each by copying the whole record. */
typedef struct rs_dbg_settings {
    int animate;           /* 1: a run goes at `speed` (A, Space); 0: at full speed (F5) */
    double speed;          /* sub-steps per second while animating */
    int npixel;            /* pixel breakpoints: */
    struct { int x, y; } pixel[RS_DBG_PIXEL_BREAKS];
    unsigned long long hit_mask; /* bit k: stop when object k is hit */
    int on_edge, on_neg_root, on_nan;
} rs_dbg_settings;
/* A view reads the pixel breakpoints as x, y pairs of ints (draw/view.h's break_xy). */
_Static_assert(sizeof ((rs_dbg_settings *)0)->pixel == RS_DBG_PIXEL_BREAKS * 2 * sizeof(int),
               "pixel breakpoints are pairs of ints");

/* The controller. Plain data: hosts read any field; only the functions change it. */
typedef struct rs_debugger {
    const rs_scene *scene; /* not owned; must outlive the debugger */
    rs_stepper st;         /* the loop, built for `reading` and `formula` */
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

/* Builds a debugger at position 0, paused, with no breakpoints. Errors are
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

/* Action names for lessons, --actions and the window's command table:
 * "step-into", "run-to-pixel", ... NULL for an unknown kind. */
const char *rs_action_name(rs_action_kind k);

/* Parses one action word: a name from rs_action_name, with its arguments
 * after colons: "run-to-pixel:3:4", "break-pixel:3:4", "toggle-slip:2"
 * (slips 1..4, as the keys), "break-hit:0". Returns RS_ERR_USAGE naming the
 * word if it is not one (the window's own words, src/app/commands.c, are
 * not). */
rs_status rs_action_parse(const char *word, size_t len, rs_action *a, rs_error *e);

#endif
