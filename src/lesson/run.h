/*
 * run.h — lesson: what one run of a lesson holds, shared by the runner's
 * files (lesson.c runs, sandbox.c guards, api*.c are the script's API).
 * Not for hosts: they use lesson.h.
 */
#ifndef RS_LESSON_RUN_H
#define RS_LESSON_RUN_H

#include <lua.h>

#include "core/options.h"
#include "lesson/lesson.h"

#define RS_LESSON_ACCURACY 24 /* accuracy{} combinations a lesson may measure */
#define RS_LESSON_LANGS 8     /* languages a lesson may speak */

/* Why a run is being unwound: once set, the hook raises it at every
 * instruction until the run is back in rs_lesson_run. */
typedef enum rs_abort {
    RS_ABORT_NONE,
    RS_ABORT_STOP,  /* rs_lesson_goto's step was reached: not an error */
    RS_ABORT_LIMIT, /* the budget spent, too long, too much memory */
    RS_ABORT_FAIL   /* a failed expectation or answer key: raised as an error, kept uncatchable */
} rs_abort;

struct rs_lesson {
    char path[512];
    char *text;     /* the lesson file, read once */
    size_t len;
    rs_lang lang;
    /* ---- one run ---- */
    lua_State *L;
    size_t mem_used;
    long long work;        /* units of work spent so far in this run (sandbox.c) */
    long long budget;      /* units a run may spend: RS_LESSON_BUDGET or RAYSTEP_LESSON_BUDGET */
    long long per_ask;     /* units each question of the core to l->cancel spends: RS_CANCEL_SLICE, or a row's pixels */
    double t0;             /* start of the run, seconds (monotonic clock), moved on by the time slides took to draw */
    double seconds;        /* wall time a run may take: RS_LESSON_SECONDS or RAYSTEP_LESSON_SECONDS */
    rs_cancel cancel;      /* counts the core's long work and asks it to stop once the run is over its budget or time */
    rs_abort abort;
    char abort_msg[600];   /* "FILE:LINE: message" of the first abort */
    int abort_placed;      /* abort_msg has its "FILE:LINE: " */
    int target;            /* rs_lesson_goto's step, −1: run to the end */
    int step;              /* steps ended so far in this run */
    int slide_marked;      /* slide() was called in the current step */
    int touched;           /* the current step has done or said something */
    int slides;            /* slides ended so far in this run */
    rs_lesson_slide_fn slide_fn;
    void *slide_user;
    rs_lesson_check_fn check_fn; /* rs_lesson_on_check: every verdict, and a failure goes on */
    void *check_user;
    /* What the script set up. */
    char title[256];
    char langs[RS_LESSON_LANGS][8]; /* the languages every text gives: languages{}, or the first title{}'s */
    int nlangs;
    int langs_given;       /* languages{} or a title{} has said them (a plain title: none to check) */
    rs_options opts;       /* reading and formula for the next scene() */
    const rs_door *door;   /* the precision the lesson computes in (rs_lesson_use_door) */
    rs_core *core;         /* the scene and its debugger, NULL before scene() or scene_text() */
    rs_view view;
    char scene_path[1100]; /* the scene() file of the core, "" for scene_text */
    char narration[RS_LESSON_NARRATION];
    /* ---- across runs ---- */
    int nsteps, nslides;   /* of the last complete run */
    /* accuracy{} results, kept so that the window's replay of every step
     * from the first line measures each combination once */
    struct rs_lesson_accuracy {
        char scene[1100];
        int prec, stepping, formula;
        rs_sample_error err;
        long long work;    /* the units its measure spent, spent again when it is read from here */
    } acc[RS_LESSON_ACCURACY];
    int nacc;
    int reached;           /* the step the last goto stopped in */
    int check_screen;      /* rs_lesson_check_screen: predictions are looked for on the screen */
    rs_lesson_ask ask;     /* the question of the step being run, if it is one */
    char *screen;          /* the texts drawn at the last question (rs_predict_screen), NULL: none */
};

/* lesson.c: closes l's core, if it has one, and unhooks the view from it. */
void rs_lesson_drop_scene(rs_lesson *l);

/* sandbox.c: a fresh, guarded Lua state for l (l->L), or NULL if out of memory. */
lua_State *rs_sandbox_open(rs_lesson *l);
void rs_sandbox_close(rs_lesson *l);
double rs_sandbox_now(void);   /* monotonic seconds */
/* Starts unwinding the run for `why` with message msg at the current line
 * (the first abort's message is kept); does not return. */
int rs_sandbox_abort(lua_State *L, rs_lesson *l, rs_abort why, const char *msg);
/* Adds units to the run's work and raises the budget (or the wall-time
 * safety net) as an abort if the run has spent it: the API's functions and
 * the string and table functions call it for work the hook cannot see
 * (units 0: only look). */
void rs_sandbox_spend(lua_State *L, rs_lesson *l, long long units);

/* strings.c, tables.c: the string and table functions whose C loops the
 * hook cannot see, replaced in L's libraries by versions that count their
 * work against the lesson's budget as they go. */
void rs_strings_open(lua_State *L);
void rs_tables_open(lua_State *L);

/* predict.c: a prediction's conceal{} and choices{} (at stack index idx,
 * the predict table), set into l->view.conceal and l->ask for its question
 * step; a bad entry is a Lua error. */
void rs_predict_setup(lua_State *L, rs_lesson *l, int idx);
/* predict.c: the texts the window draws now, for the check of answer: kept
 * in l until rs_predict_look_for; nothing unless l->check_screen. */
void rs_predict_screen(lua_State *L, rs_lesson *l);
/* predict.c: fails the run (at the predict) if the answer got, formatted
 * as the panels format it, was among the texts rs_predict_screen kept. */
void rs_predict_look_for(lua_State *L, rs_lesson *l, const rs_quantity *got);
/* keys.c: the word of names (NULL-ended) that w is most likely a slip of, or NULL. */
const char *rs_api_nearest(const char *w, const char *const *names);

/* api.c: registers the lesson API's globals in L. */
void rs_api_open(lua_State *L, rs_lesson *l);
/* api_steps.c: ends the current step: calls the slide callback if marked,
 * and stops the run (RS_ABORT_STOP) if it is rs_lesson_goto's step. */
void rs_api_end_step(lua_State *L, rs_lesson *l);

#endif
