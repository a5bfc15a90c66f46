/*
 * door.h — core, precision-neutral: the one door through which the layers
 * compiled once (app, lesson, front, draw) reach a precision's core.
 *
 * A core (rs_core) is opaque, as a lua_State or an fftw_plan is: one scene
 * and the debugger stepping it, every number in one precision. Each
 * precision's build of the core offers the same table of functions
 * (rs_door); the program asks rs_door_of(precision) for the one it wants,
 * so two cores of different precisions can live side by side, and Shift+P
 * opens a core in another precision and closes the old one under the same
 * window. What a host reads of a core without calling it is rs_core_state,
 * kept current by every call of the door; what a panel draws is the
 * snapshot (snap.h) the door's fill makes.
 */
#ifndef RS_DOOR_H
#define RS_DOOR_H

#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>

#include "action.h"
#include "cancel.h"
#include "cost_map.h"
#include "error.h"
#include "mark.h"
#include "precision.h"
#include "quantity.h"
#include "snap.h"
#include "step.h"

typedef struct rs_core rs_core;

/* What trace and check exchange with a core (trace_report.h, check_rec.h). */
struct rs_trace_report;
struct rs_tnum;
struct rs_chk_scene;
struct rs_chk_misfit;
struct rs_chk_rec;
struct rs_chk_reading;
struct rs_chk_div;
struct rs_chk_result;
struct rs_chk_cmp;

/* A scene read for the full-speed render alone (render, bench): no
 * debugger, no stepper; its camera and its frame once asked for. */
typedef struct rs_shot rs_shot;

/* What a host reads of a shot, kept current by the door's shot calls. */
typedef struct rs_shot_info {
    const char *file;    /* the scene's name in messages */
    int nobjects;
    int nwarnings;       /* the parser's warnings */
    int nkept;           /* of them, those kept: shot_warning's 0 .. nkept − 1 */
    int bvh_nodes;       /* the layout's hierarchy, 0 for none (accel.h) */
    int lecture_spheres; /* spheres the lecture's loop asks every primary ray
                          * about, for a flat scene without a hierarchy; 0
                          * where that is not what its loop asks */
    int Tx, Ty;          /* the screen, once the camera is built (else 0) */
    const uint32_t *px;  /* the frame, Tx·Ty pixels 0x00RRGGBB (image.h), once made */
} rs_shot_info;

/* Where a core's scene comes from: a file, or text (a lesson's scene_text),
 * named `file` in messages. */
typedef struct rs_core_source {
    const char *path;  /* a scene file, or NULL for text */
    const char *text;  /* the scene's text when path is NULL */
    size_t len;        /* its length in bytes */
    const char *file;  /* the name messages give the text */
} rs_core_source;

/* What a host reads of a core. The core keeps it current: after every call
 * of the door that changes the core, these fields say its new state. The
 * settings are the debugger's own, which a host may change between calls
 * (the speed, a breakpoint removed by hand): the core reads them there. */
typedef struct rs_core_state {
    /* the scene */
    const char *file;   /* its name in messages */
    int Tx, Ty;         /* the physical screen, in pixels */
    int nobjects, nlights;
    int nwarnings;      /* the parser's warnings (the first RS_SCENE_WARNINGS kept) */
    /* the debugger */
    rs_reading reading;
    rs_formula formula;
    int running;        /* 1 while a run goes on (rs_dbg_settings.animate says how) */
    rs_stop stop;       /* why the last run stopped */
    int stop_object;    /* the object of RS_STOP_HIT, _NEG_ROOT, _NAN; −1 if none */
    unsigned events;    /* RS_EV_* of the last sub-step an action or a tick ran */
    rs_error error;     /* why the last action that failed failed */
    int has_frame;      /* 1 while a full-speed frame feeds forward moves */
    rs_dbg_settings *settings;
    /* the stepper */
    int camera;         /* camera steps built (step.h's rs_cam_step): RS_CAM_STEPS but
                         * at position 0 while the camera's construction is stepped */
    long long pos;      /* the position: sub-steps from the frame's start */
    long long total;    /* sub-steps in the whole frame */
    rs_progress progress;
} rs_core_state;

/* ---- for the window ---- */
/* The scene's warnings a core keeps, as scene.h's RS_SCENE_WARNINGS (which
 * door_app.c checks): warning(c, i) answers i < min(nwarnings, this). */
#define RS_CORE_WARNINGS 8

/* A full-speed render of a core's frame, made for one move and adopted by
 * the core when it is done (door_app.c). */
typedef struct rs_core_job rs_core_job;
typedef struct rs_cost_job rs_cost_job; /* a count of a core's frame, off the window's thread */

/* One precision's core, as a table of functions. Every function runs
 * entirely in that precision. Functions that can fail return RS_OK or an
 * error in e (or in the state's error, for actions). */
typedef struct rs_door {
    rs_precision precision;
    const char *name; /* as rs_precision_name */

    /* ---- a core's life ---- */
    /* Reads the scene and builds its debugger at position 0 in reading r
     * with formula f; cancel (may be NULL) is asked while it builds. NULL
     * with e set on failure. */
    rs_core *(*open)(const rs_core_source *src, rs_reading r, rs_formula f,
                     const rs_cancel *cancel, rs_error *e);
    void (*close)(rs_core *c);
    const rs_core_state *(*state)(const rs_core *c);
    /* The scene's warning i (0 ≤ i < min(nwarnings, RS_SCENE_WARNINGS)) as
     * "msg" with its line and column in *w (file:line:col printed by the host). */
    void (*warning)(const rs_core *c, int i, rs_error *w);

    /* ---- the debugger ---- */
    rs_status (*apply)(rs_core *c, const rs_action *a);
    int (*tick)(rs_core *c, double seconds);    /* as rs_debugger_tick */
    long long (*run)(rs_core *c, long long n);  /* as rs_debugger_run */
    int (*armed)(const rs_core *c);             /* any breakpoint set */
    int (*breaks_at)(const rs_core *c, int x, int y);
    /* The reading and formula action a would leave (a toggle), without
     * applying it: RS_OK, or the reason it cannot be read so. */
    rs_status (*reading_for)(const rs_core *c, const rs_action *a, rs_reading *r, rs_formula *f,
                             rs_error *e);

    /* ---- positions ---- */
    void (*seek)(rs_core *c, long long pos);
    long long (*pixel_begin)(const rs_core *c, int x, int y); /* its first sub-step */
    long long (*pixel_end)(const rs_core *c, int x, int y);   /* just after it is written */
    long long (*pixel_steps)(const rs_core *c, int x, int y); /* its sub-steps */
    long long (*pixel_at)(const rs_core *c, long long pos);   /* y·Tx + x of pos's pixel */

    /* ---- what the panels draw ---- */
    /* Fills o with the core's present step (snap.h; free with rs_snap_free).
     * The signature of rs_snap_fill_fn: a view's `core` is the rs_core. */
    rs_status (*fill)(rs_snap *o, const void *core, rs_error *e);

    /* ---- for lessons ---- */
    /* The precision's machine epsilon (real.h's RS_REAL_EPS) as a double:
     * an expectation's tolerance is never below what the precision holds. */
    double eps;
    /* A lesson's effects{}: the scene's effects after the words of an
     * `effects` statement (text, len bytes, named "effects" in messages),
     * its ambient factor first set to *ambient unless ambient is NULL; the
     * debugger is then built again at position 0 in reading r with formula
     * f, cancel asked as for open. RS_ERR_PARSE if the words are not
     * effects; another error if the debugger cannot be built again. Either
     * way the core is left as it was, and e says why. */
    rs_status (*effects)(rs_core *c, const char *text, size_t len, const double *ambient,
                         rs_reading r, rs_formula f, const rs_cancel *cancel, rs_error *e);
    /* The traced value called name now (quantity.h: "DXTF", "V.x",
     * "object[1].Δ", "color"...) into q: 1; or 0 with why (n bytes) the
     * core has no such value (yet), in language lang through tr. */
    int (*quantity)(const rs_core *c, const char *name, rs_quantity *q, rs_tr_in_fn tr, int lang,
                    char *why, size_t n);

    /* ---- for the window ---- */
    /* 1 if move a waits for a render of the whole frame: a reading toggle,
     * or to the end or to a pixel ahead while no full-speed frame is in. */
    int (*job_wanted)(const rs_core *c, const rs_action *a);
    /* The samples a full-speed render of the frame computes: Tx·Ty·N². */
    long long (*frame_samples)(const rs_core *c);
    /* The render move a needs (a toggle: the new reading's debugger built
     * first), ready to run in *j; c does not move. A slip that does not
     * exist is RS_ERR_USAGE, in e and in the state's error. */
    rs_status (*job_new)(rs_core *c, const rs_action *a, rs_core_job **j, rs_error *e);
    /* Runs j on the calling thread, any thread, with `threads` render
     * threads; it reads only j and c's scene, which nobody may change
     * meanwhile. rows_done (may be NULL) counts rows up; once *cancel
     * (may be NULL) is non-zero, rows not begun are skipped. */
    void (*job_run)(rs_core_job *j, int threads, atomic_int *rows_done, const atomic_int *cancel);
    /* Takes a job that ran: its frame becomes c's full-speed frame (a
     * toggle's debugger replaces c's, at the same position). A job that
     * failed leaves c as it was, the error in e and in the state. Frees j. */
    rs_status (*job_adopt)(rs_core *c, rs_core_job *j, rs_error *e);
    void (*job_free)(rs_core_job *j); /* a job not adopted; NULL is nothing */
    /* The stop the state shows, when the host ended a move itself (a key
     * stopped a render; a full run made as the jump to the end). */
    void (*set_stop)(rs_core *c, rs_stop why);
    /* Goes on with (1) or ends (0) a run, as another core of the scene was
     * in: a reload keeps a run going. */
    void (*set_running)(rs_core *c, int running);
    /* The positions of the frames from `from` to `to` (from ≤ to): every
     * sub-step, or with per_pixel every pixel once written (range.h), into
     * a malloc'd array the caller frees. Moves c. */
    rs_status (*range)(rs_core *c, long long from, long long to, int per_pixel, long long **pos,
                       long *n, rs_error *e);
    /* Pixel (x, y)'s numbers in this precision, every digit, of c's scene
     * read in c's reading (accuracy.h, rs_accuracy_pixel): 0, or 1 with a
     * message in err. */
    int (*pixel_numbers)(const rs_core *c, int x, int y, rs_pixel_numbers *out, char *err,
                         size_t errn);

    /* ---- for render, bench and export ---- */
    /* Reads the scene for the full-speed render: NULL with e set (the
     * parser's message) on failure. */
    rs_shot *(*shot_open)(const rs_core_source *src, rs_error *e);
    void (*shot_close)(rs_shot *s);
    const rs_shot_info *(*shot_info)(const rs_shot *s);
    /* The shot's warning i (0 ≤ i < nkept), as the core's warning gives it. */
    void (*shot_warning)(const rs_shot *s, int i, rs_error *w);
    /* Builds the camera of reading r, on a Tx × Ty screen instead of the
     * scene's when Tx > 0 (bench --screen). RS_OK, or the camera's error. */
    rs_status (*shot_camera)(rs_shot *s, rs_reading r, int Tx, int Ty, rs_error *e);
    /* Makes the frame, all black, of the camera's size: RS_OK or RS_ERR_NOMEM. */
    rs_status (*shot_frame)(rs_shot *s, rs_error *e);
    /* Renders the frame at full speed (rs_render_with) with formula f on
     * `threads` threads (≤ 1: the calling thread), adding the rays cast to
     * counts (may be NULL). RS_OK, or RS_ERR_NOMEM (the effects' memory). */
    rs_status (*shot_render)(rs_shot *s, rs_formula f, int threads, rs_ray_counts *counts);
    /* The position of mark m, where the core is left (range.h's
     * rs_mark_pos): RS_ERR_USAGE for a pixel off the screen or a sub-step
     * it has not. */
    rs_status (*mark_pos)(rs_core *c, const rs_mark *m, long long *pos, rs_error *e);
    /* The positions of a range's frames from `from` to `to` (range.h's
     * rs_range_positions), in a malloc'd array the caller frees. Moves the core. */
    rs_status (*range_positions)(rs_core *c, long long from, long long to, rs_every every,
                                 long long **out, long *n, rs_error *e);

    /* ---- for trace and check ---- */
    /* Reads the scene alone: a core whose debugger build then builds (as
     * open does in one call), so that a command can report the scene's
     * warnings before an error of its camera. Until it is built, the
     * state holds the scene's part (file, Tx, Ty, nobjects, nlights,
     * nwarnings) and only warning, the check_* functions and close may be
     * called. NULL with e set on failure. */
    rs_core *(*load)(const rs_core_source *src, rs_error *e);
    rs_status (*build)(rs_core *c, rs_reading r, rs_formula f, rs_error *e);
    /* Runs to the end of pixel (x, y) of a built core and fills o with its
     * derivation (trace_report.h; release with trace_free), the substituted
     * equations' numbers with eq_digits digits (0: every digit of the
     * precision, and at least 17). RS_OK, or RS_ERR_NOMEM with e set. */
    rs_status (*trace_pixel)(rs_core *c, int x, int y, int eq_digits,
                             struct rs_trace_report *o, rs_error *e);
    void (*trace_free)(struct rs_trace_report *o);
    /* One of a report's numbers with `digits` significant digits (0: every
     * digit of the precision), as rs_num_format writes it, into buf. */
    const char *(*num_format)(const struct rs_tnum *v, int digits, char *buf, size_t n);
    /* The scene as a student's functions see it (check_rec.h): RS_CHK_SCENE_OK,
     * or why it cannot be checked (the camera's error in e, the object in m). */
    int (*check_scene)(const rs_core *c, struct rs_chk_scene *sc, int *kinds,
                       struct rs_chk_misfit *m, rs_error *e);
    /* A comparison of a student's records with this core's reference, every
     * reading at once; `loose` (a values file) takes them in any order.
     * NULL if memory is short. take returns 1 once every reading has
     * diverged (it is rs_chk_run's take, cmp its ctx); follow keeps one
     * reading going past its divergences, telling seen of each (call it
     * before the first record). */
    struct rs_chk_cmp *(*check_new)(const rs_core *c, int loose);
    int (*check_take)(void *cmp, const struct rs_chk_rec *r);
    void (*check_follow)(struct rs_chk_cmp *cmp, const struct rs_chk_reading *r,
                         void (*seen)(void *ctx, const struct rs_chk_div *d, const double *V),
                         void *ctx);
    void (*check_result)(const struct rs_chk_cmp *cmp, struct rs_chk_result *out);
    void (*check_free)(struct rs_chk_cmp *cmp);

    /* ---- what a frame cost (cost_map.h) ---- */
    /* The frame's work counted pixel by pixel in a pass of its own (the
     * render itself counts nothing more): of a shot whose camera is built,
     * with formula f, for render --cost-map and --stats; of a core, in its
     * reading and formula, for the window's cost view and the lessons.
     * RS_OK, or RS_ERR_NOMEM with e set and *m holding nothing. */
    rs_status (*shot_cost)(const rs_shot *s, rs_formula f, rs_cost_map *m, rs_error *e);
    rs_status (*cost)(const rs_core *c, rs_cost_map *m, rs_error *e);
    /* The same count of a core, off the window's thread: cost_job_new takes
     * what it reads of c (its camera and formula, copied, and its scene,
     * which must not change until the job is freed; NULL if memory is
     * short); cost_job_run counts on o's threads, from any thread, and may
     * be run once; RS_ERR_STOPPED once o->cancel is set. */
    rs_cost_job *(*cost_job_new)(const rs_core *c);
    rs_status (*cost_job_run)(const rs_cost_job *j, const rs_cost_opts *o, rs_cost_map *m,
                              rs_error *e);
    void (*cost_job_free)(rs_cost_job *j);
    /* ---- for compare ---- */
    /* c's whole frame at full speed in c's reading and formula, row by row:
     * each pixel's colour (0x00RRGGBB, as render writes it) into px and the
     * ray the scan builds for it, its nearest object and hit point
     * (precision.h's rs_sample) into smp, Tx·Ty of each; the colours on
     * `threads` threads (≤ 1: the calling thread). c does not move; it
     * reads only c's scene, camera and formula, so it may run on another
     * thread while c steps, but not across a change of reading. RS_OK, or
     * RS_ERR_NOMEM with e set. */
    rs_status (*frame_pixels)(const rs_core *c, int threads, uint32_t *px, rs_sample *smp,
                              rs_error *e);
} rs_door;

/* The door of precision p, or NULL if the program holds no core of that
 * precision (a test links one precision's core alone). */
const rs_door *rs_door_of(int p);

/* The doors the program holds, indexed by rs_precision. Each precision's
 * door.c enrols its own before main runs (a constructor), so the program,
 * which links four, and a test, which links one, need no list of them. */
extern const rs_door *rs_doors[RS_PREC_COUNT];

/* The precision a command opens when its options name none (rs_options'
 * precision −1): the program's main sets it (RS_PREC_DOUBLE until then). */
extern int rs_precision_default;

/* This build's own door: only the core, compiled per precision, names it. */
extern const rs_door rs_door_this;

#endif
