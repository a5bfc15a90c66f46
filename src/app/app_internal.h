/*
 * app_internal.h — app: private to the debugger window's loop; the rs_app
 * record and what the loop's files share.
 *
 * app.c runs the loop (events and --actions to commands, frames) and
 * app_open.c opens, runs and closes the window (the command line: app_opts.c); commands.c is the table of the
 * keys and words; the commands the window applies itself are in app_view.c (what is shown) and app_export.c (Ctrl+S and its
 * kin), the full-speed renders in app_job.c, the status note in app_note.c,
 * the live reload in app_reload.c, the benchmark in app_bench.c,
 * another precision's core under the same window (Shift+P) in app_prec.c,
 * and the lecture as printed and back (W) in app_reading.c.
 *
 * The window reaches the core only through its door (core/door.h): `door`
 * and `core` go together, the state is read from door->state(core), and
 * only the door's calls change it.
 */
#ifndef RS_APP_INTERNAL_H
#define RS_APP_INTERNAL_H

#include "app/accuracy_view.h"
#include "app/app.h"
#include "app/app_opts.h"
#include "app/cost_view.h"
#include "app/commands.h"
#include "app/mouse.h"
#include "app/watch.h"
#include "app/window.h"
#include "app/worker.h"
#include "core/door.h"
#include "draw/view.h"

/* What the status bar says over the run state: the outcome of the last
 * command, or why the scene file as saved is not shown. */
typedef enum app_msg_kind {
    APP_MSG_NONE,
    APP_MSG_EXPORT,     /* what the last export or mark wrote */
    APP_MSG_BREAKPOINT, /* what the last breakpoint toggle or divergence search did */
    APP_MSG_ERROR,      /* why the last command failed */
    APP_MSG_RELOAD      /* why the saved scene is not shown: stays until a save loads */
} app_msg_kind;

typedef struct app_msg {
    app_msg_kind kind;
    char text[640];
} app_msg;

struct rs_app {
    app_opts o;
    const rs_door *door; /* the core's precision */
    rs_core *core;       /* the scene and the debugger stepping it */
    rs_view view;
    rs_window win;
    rs_redraw redraw; /* what the last frame was drawn from: the next draws only what changed */
    int dirty;     /* something changed since the last frame */
    int quit;
    int frames;
    int was_running;
    Uint64 last;   /* performance counter at the last tick */
    rs_pointer ptr; /* clicks and drags in progress */
    char note[640];  /* the status bar's text, made from the state and msg (app_note.c) */
    app_msg msg;     /* the message over the run state, until the next command (rs_app_clear_message) */
    long long mark;  /* position marked for a range export (Ctrl+M), −1 if none */
    rs_watch watch;  /* the scene file's folder: a save reloads the scene */
    long generation;        /* scene reloads so far: what the accuracy views were made of */
    rs_accuracy_view acc;   /* the error map (Shift+H) and the side-by-side numbers (C) */
    rs_cost_view cost;      /* the cost map (Shift+K) */
    rs_worker job;   /* the full-speed render under way, if job.active */
    rs_reading reading_back; /* what W (the lecture as printed) left, to come back to */
    int reading_back_set;    /* 1 while reading_back holds one */
    struct app_compare *cmp; /* raystep compare: the right column (app_compare.c); NULL: one column */
};

/* What the core says of itself now. */
static inline const rs_core_state *rs_app_state(const rs_app *a) { return a->door->state(a->core); }

/* Milliseconds since performance counter t0. */
static inline double rs_app_ms_since(Uint64 t0)
{
    return 1e3 * (double)(SDL_GetPerformanceCounter() - t0) / (double)SDL_GetPerformanceFrequency();
}

/* ---- the loop (app.c) ---------------------------------------------------------- */

/* Draws what changed and presents it; with shot, also writes it as a PNG. */
rs_status rs_app_draw(rs_app *a, const char *shot, rs_error *e);

/* Applies the --actions list; 0, or 2 after printing the word at fault. */
int rs_app_apply_list(rs_app *a, const char *list);

/* ---- the window's life (app_open.c) --------------------------------------------- */

/* The benchmark, one screenshot, or the interactive loop, as asked. */
int rs_app_run(rs_app *a);

/* Points the view at a->core, a new one after a reload or Shift+P. */
void rs_app_use_core(rs_app *a);

/* ---- what runs the table's commands (rs_command_fn) ----------------------------- */

rs_status rs_app_apply_debugger(rs_app *a, const rs_input *in);  /* app.c: a debugger action */
rs_status rs_app_apply_view(rs_app *a, const rs_input *in);      /* app_view.c: what is shown */
rs_status rs_app_apply_export(rs_app *a, const rs_input *in);    /* app_export.c: Ctrl+M, Ctrl+S, Ctrl+Shift+S */
rs_status rs_app_apply_precision(rs_app *a, const rs_input *in); /* app_prec.c: Shift+P */
rs_status rs_app_next_divergence(rs_app *a, const rs_input *in); /* app_student.c: D, the next pixel that differs */
rs_status rs_app_apply_as_written(rs_app *a, const rs_input *in); /* app_reading.c: W, the lecture as printed / back */
rs_status rs_app_tree_node(rs_app *a, const rs_input *in); /* app_tree.c: a click on a ray of the tree */

/* ---- the status bar (app_note.c) ---------------------------------------------- */

void rs_app_update_note(rs_app *a); /* its text, from the state and the message */

/* Sets the message (printf's format): a reload's error stays until a save
 * loads (rs_app_reloaded), whatever else is said meanwhile. */
void rs_app_message(rs_app *a, app_msg_kind kind, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 3, 4)))
#endif
    ;
void rs_app_message_error(rs_app *a, const rs_error *e); /* an error's text, in the view's language */
void rs_app_clear_message(rs_app *a); /* a command begins: the last one's message goes */
void rs_app_reloaded(rs_app *a);      /* a save loaded: its error goes */

/* ---- full-speed renders (app_job.c) -------------------------------------------- */

int rs_app_needs_job(const rs_app *a, const rs_action *act);        /* 1 if act waits for a render */
rs_status rs_app_debugger_apply(rs_app *a, const rs_action *act);   /* act, a full run as the jump it is */
rs_status rs_app_start_job(rs_app *a, const rs_action *act, int here); /* the render act needs */
rs_status rs_app_collect_job(rs_app *a);                            /* a finished render, then its move */
void rs_app_stop_job(rs_app *a);                                    /* a key stops the render */

/* ---- the place shown, across a reload or Shift+P (app_reload.c) ---------------- */

/* The pixel and the sub-step within it of a core, so that a reloaded scene,
 * or the scene in another precision, opens where the old one was. */
typedef struct app_place {
    int x, y;         /* pixel of the last sub-step executed; x < 0 at position 0 */
    long long within; /* sub-steps of that pixel executed */
    int camera;       /* the camera's construction steps shown (rs_cam_step) */
} app_place;

app_place rs_app_place_of(const rs_door *door, const rs_core *c);
void rs_app_go_to_place(const rs_door *door, rs_core *c, app_place p);
void rs_app_reload(rs_app *a); /* the scene file again, after a save */

/* ---- the benchmark (app_bench.c) ------------------------------------------------ */

void rs_app_bench(rs_app *a); /* --bench N */

/* ---- two columns stepped together (app_compare.c) ------------------------ */

/* Opens the right column's core of o->sides[1] on the scene, beside the
 * left one a->core (o->sides[0]); 0, or the exit status after saying why. */
int rs_app_compare_open(rs_app *a);
void rs_app_compare_close(rs_app *a);
/* A debugger action the left core made (act), made by the right one too
 * where it must be (a reading toggle, a breakpoint, a jump), then the right
 * brought to the left's place: the lock-step (docs/compare.md). */
void rs_app_compare_did(rs_app *a, const rs_action *act);
/* The right column to the left's place and view, after anything else moved
 * the left (a run's ticks, a view command). Nothing without a compare. */
void rs_app_compare_follow(rs_app *a);
/* Draws both columns and presents them (rs_app_draw's compare window). */
rs_status rs_app_compare_draw(rs_app *a, cairo_t *cr, int lw, int lh, const char *shot, rs_error *e);
/* A mouse event's window point made the column's it falls in (a wheel's,
 * the column's the pointer last moved over), *lw × *lh the column's size:
 * the pointer's commands read it as a window of that size. */
void rs_app_compare_event(rs_app *a, SDL_Event *ev, int *lw, int *lh);
/* G: the next pixel in scan order where the two columns differ. */
rs_status rs_app_next_difference(rs_app *a, const rs_input *in);
/* 1 (with the message said) if command id is not for a compare window. */
int rs_app_compare_refuses(rs_app *a, rs_cmd_id id);
/* ---- the window's step as a state (app_state.c) ---------------------------- */

rs_status rs_app_copy_state(rs_app *a, const rs_input *in); /* Ctrl+Shift+C */
int rs_app_save_state(rs_app *a, const char *path);          /* --save-state FILE: 0, or 1 said */
/* Gives a window just opened the state rs_app_set_state handed over (its
 * view, settings, position, stop, mark): 1, or 0 if none was. */
int rs_app_open_state(rs_app *a);

/* ---- a student's divergences (app_student.c) ------------------------------ */

const struct rs_student_view *rs_app_student(void); /* what rs_app_set_student handed over */

#endif
