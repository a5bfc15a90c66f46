/*
 * lesson.h — lesson: running a lesson script (Lua 5.4, sandboxed) that
 * drives the debugger, narrates in two languages and asserts the values it
 * teaches. docs/lessons.md describes the script's API.
 *
 * Lua's headers are included inside lesson/ only: this header needs none.
 *
 * A lesson is a sequence of steps: a step ends at each pause(), at each
 * predict{} (the question is one step, the answer the next) and at the end
 * of the script. One file serves three hosts:
 *   - `raystep lesson --check FILE`: rs_lesson_run to the end; a failed
 *     expect() or a wrong answer key is an error naming the file and line;
 *   - the window: rs_lesson_goto(l, i) shows step i (the script is run again
 *     from the start up to the end of step i, so going back is exact);
 *   - the slide deck: rs_lesson_run with a callback, called once at the end
 *     of every step the script marked with slide().
 * Every run is a fresh sandbox: only base (without load, loadfile, dofile,
 * require, collectgarbage, metatables, raw access, print), string (without
 * dump), math, table and utf8; text chunks only; memory capped by the
 * allocator; its work (Lua instructions, the debugger's sub-steps, the
 * pixels of its renders) counted against a budget, the same on every
 * machine, and its wall time capped behind it, by a hook that, once it
 * fires, fires again at every instruction, so neither pcall nor a message
 * handler can keep the lesson going. A lesson reads no file but the scenes
 * it names (*.scene, relative to the lesson's own directory) and writes none.
 */
#ifndef RS_LESSON_H
#define RS_LESSON_H

#include "core/door.h"
#include "core/error.h"
#include "core/options.h"
#include "core/precision.h"
#include "draw/view.h"

/* Limits of one run. */
#define RS_LESSON_MEMORY (16u << 20)       /* bytes the Lua state may hold: a lesson needs well under 1 MB */
#define RS_LESSON_BUDGET 100000000LL      /* units of work per run (sandbox.c): the same on every machine */
#define RS_LESSON_BUDGET_MAX 1000000000000000LL /* the most RAYSTEP_LESSON_BUDGET may give a run */
#define RS_LESSON_SECONDS 10.0             /* wall time per run, only a safety net behind the budget; a slide callback's is not counted */
#define RS_LESSON_SECONDS_MAX 3600.0       /* the most RAYSTEP_LESSON_SECONDS may give a run */
#define RS_LESSON_TEXT (1u << 20)          /* bytes of lesson text */
#define RS_LESSON_NARRATION 4096           /* bytes of one step's narration */

typedef struct rs_lesson rs_lesson;

/* Called at the end of each step marked as a slide, in order: index counts
 * the slides from 0; v is the view as the lesson set it up (v->core is the
 * lesson's core, NULL before a scene, and v->fill its door's fill; v->lang
 * is the lesson's language); narration is the step's text in that language
 * (UTF-8, "" if none). Both are valid during the call only. The call's time
 * (drawing and writing a page) is not the lesson's: its wall-time clock
 * stands still. */
typedef void (*rs_lesson_slide_fn)(void *user, int index, const rs_view *v, const char *narration);

/* Called for each expectation (expect()) and prediction (predict{}'s answer
 * key) a run checks, in order: file and line are where the script checked
 * it; ok is 1 if it holds; what says what was checked ("expect DXTF") or,
 * for a failure, why ("expected DXTF = ... ± ..., got ..."), in the
 * lesson's language. Valid during the call only. */
typedef void (*rs_lesson_check_fn)(void *user, const char *file, int line, int ok, const char *what);

/* Reads the lesson at path (at most RS_LESSON_TEXT bytes) for language lang,
 * to compute in the door rs_lesson_use_door gave. Nothing runs yet. Returns
 * RS_ERR_IO (or RS_ERR_NOMEM, RS_ERR_USAGE) with e set. */
rs_status rs_lesson_open(rs_lesson **out, const char *path, rs_lang lang, rs_error *e);
void rs_lesson_close(rs_lesson *l);
void rs_lesson_set_lang(rs_lesson *l, rs_lang lang); /* for the next run */

/* Reports every expectation and prediction of l's next runs to fn (NULL:
 * none). With fn, a failed one no longer ends the run: the run goes on to
 * the lesson's end, so that every failure of a file is seen, and
 * rs_lesson_run returns RS_OK unless something else goes wrong (a Lua
 * error, a limit, a missing language). */
void rs_lesson_on_check(rs_lesson *l, rs_lesson_check_fn fn, void *user);

/* Runs the whole lesson, calling slide (may be NULL) at each slide. Returns
 * RS_OK, or RS_ERR_PARSE with e holding "FILE:LINE: message" (in e->msg,
 * e->file and e->line) for a syntax error, a runtime error, a failed
 * expectation or answer key, an exceeded limit. */
rs_status rs_lesson_run(rs_lesson *l, rs_lesson_slide_fn slide, void *user, rs_error *e);

/* Runs the lesson from the start to the end of step i (0-based; clamped to
 * the last step) and keeps that state for rs_lesson_core, _view and
 * _narration. Errors as rs_lesson_run; the state shown is then the step
 * where the error happened. */
rs_status rs_lesson_goto(rs_lesson *l, int i, rs_error *e);

int rs_lesson_steps(const rs_lesson *l);        /* steps of a complete run; 0 before one */
int rs_lesson_step(const rs_lesson *l);         /* the step rs_lesson_goto last reached */
int rs_lesson_slides(const rs_lesson *l);       /* slides of the last complete run */
const char *rs_lesson_title(const rs_lesson *l); /* title{} in the lesson's language, or the file name */
const char *rs_lesson_path(const rs_lesson *l);  /* the path it was opened with */
const rs_door *rs_lesson_door(const rs_lesson *l);  /* the door of the precision it computes in */
const rs_core *rs_lesson_core(const rs_lesson *l);  /* its scene and debugger; NULL before a scene is loaded */
const rs_view *rs_lesson_view(const rs_lesson *l);  /* the lesson's view of the debugger */
const char *rs_lesson_narration(const rs_lesson *l);       /* the reached step's narration */

/* What the reached step asks, when it ends with a prediction's question:
 * the window's student mode offers it (app/presenter.c). */
#define RS_LESSON_CHOICES 9 /* choices a prediction may offer: keys 1–9 */
typedef struct rs_lesson_ask {
    int open;            /* 1: the reached step is a prediction's question */
    int nchoices;        /* choices{} offered; 0: a number to type (typed 1) or nothing to answer */
    char choice[RS_LESSON_CHOICES][160]; /* each in the lesson's language */
    int right;           /* the index of the choice the answer key names, −1 if none */
    int typed;           /* 1: no choices, and the answer key is a number the student types */
    double answer;       /* that number */
    double tolerance;    /* and the prediction's tolerance */
} rs_lesson_ask;
const rs_lesson_ask *rs_lesson_question(const rs_lesson *l); /* the reached step's; never NULL */

/* 1 if the number typed (text, in either decimal separator) answers ask: it
 * is within ask's tolerance, or within half a unit of its own last digit
 * (a student typing 0.797 for 0.796533 has it to the digits typed); −1 if
 * text is not a number. */
int rs_lesson_typed_right(const rs_lesson_ask *ask, const char *text);

/* With on, every prediction of a run is also checked against the screen
 * (`lesson --check`): the window at its question step, drawn at 1280 × 720
 * in the lesson's language with its narration, must show its answer in no
 * text (predict.c, docs/lessons.md "Predictions"). */
void rs_lesson_check_screen(rs_lesson *l, int on);

/* The window's status for the step reached, in the lesson's language, into
 * b (n bytes): "TITLE · step 2 of 4", or, for a lesson that has never run
 * to its end (an error stops it), "TITLE · step 2, where the lesson stops"
 * rather than a count of steps it does not have. */
void rs_lesson_status(const rs_lesson *l, char *b, size_t n);

/* The precision every lesson computes in, its scenes' cores and
 * precision() (the command's --precision): the program's entry gives its
 * door once, before any lesson runs; a lesson opened after keeps it. Until
 * then (or after NULL) rs_lesson_open refuses, RS_ERR_USAGE. */
void rs_lesson_use_door(const rs_door *door);

/* The builds of every precision the program holds (core/precision.h), for a
 * lesson's accuracy{}: the program's entry gives them once, before any
 * lesson runs. Without them accuracy{} is refused with a message. */
void rs_lesson_use_builds(const rs_prec_build *const *all);

/* The reading every lesson starts with, before its own reading{},
 * as_written() or fixed() change it: the command line's reading options
 * (`raystep --stepping incremental lesson FILE`). rs_options_default() until
 * this is called; the program's front calls it once, before any lesson runs. */
void rs_lesson_use_options(const rs_options *o);

/* What a lesson's action() makes of a word. */
typedef enum rs_lesson_word {
    RS_WORD_DEBUGGER,  /* a debugger action, to apply */
    RS_WORD_VIEW,      /* a command of the lesson's view, applied */
    RS_WORD_ELSEWHERE  /* a command of the window a lesson has no use for */
} rs_lesson_word;

/* Reads one action() word: a debugger action into *a, or a command of the
 * window's table applied to the lesson's view v; RS_ERR_USAGE, e saying
 * why, for a word that is neither. */
typedef rs_status (*rs_lesson_words_fn)(const char *word, size_t len, rs_view *v, rs_action *a,
                                        rs_lesson_word *what, rs_error *e);

/* The window's command table (app/commands.c: rs_commands_lesson_word),
 * which lesson/ may not include, as the words action() takes: the
 * program's entry gives it once, before any lesson runs. Without it
 * action() takes the debugger's words only (rs_action_parse). */
void rs_lesson_use_words(rs_lesson_words_fn fn);

/* The lessons listed in an index file (lessons/index): one file name per
 * line, relative to the index's directory, '#' starts a comment. Fills up
 * to max paths (each n bytes) and returns how many, or −1 with e set if the
 * index cannot be read. */
int rs_lesson_index(const char *index, char (*paths)[512], int max, rs_error *e);

#endif
