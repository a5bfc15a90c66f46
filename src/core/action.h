/*
 * action.h — core, precision-neutral: what a teacher asks of the debugger
 * (rs_action), why a run stopped, and the speed and the breakpoints a host
 * may read and set (rs_dbg_settings). None of it holds a number of the
 * lecture, so the layers compiled once for every precision share it with
 * the core (docs/architecture.md, the door).
 */
#ifndef RS_ACTION_H
#define RS_ACTION_H

#include <stddef.h>

#include "error.h"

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
    /* ---- the camera's construction, before the scan (step.h's rs_cam_step) ---- */
    RS_ACT_CAMERA, /* to camera step `index` (0: the data .. RS_CAM_VV0: the scan's start) */
    RS_ACT_COUNT
} rs_action_kind;

/* One input. Only the fields the kind names are read. */
typedef struct rs_action {
    rs_action_kind kind;
    int x, y;       /* pixel of RUN_TO_PIXEL and BREAK_PIXEL */
    int index;      /* slip, object or camera step */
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


/* Action names for lessons, --actions and the window's command table:
 * "step-into", "run-to-pixel", ... NULL for an unknown kind. */
const char *rs_action_name(rs_action_kind k);
/* Parses one action word: a name from rs_action_name, with its arguments
 * after colons: "run-to-pixel:3:4", "break-pixel:3:4", "toggle-slip:2"
 * (slips 1..4, as the keys), "break-hit:0", "camera:DXTV" (a step's
 * name, step.h's rs_cam_step_parse, or its number). Returns RS_ERR_USAGE naming the
 * word if it is not one (the window's own words, src/app/commands.c, are
 * not). */
rs_status rs_action_parse(const char *word, size_t len, rs_action *a, rs_error *e);

#endif
