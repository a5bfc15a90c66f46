/*
 * check.h — front: what the parts of `raystep check` share. A student's
 * numbers travel as records, one quantity each, from the child process that
 * runs the submission (check_child.c, check_run.c) or from a values file
 * (check_values.c) to the comparison with the lecture's reference
 * (check_compare.c), which cmd_check.c reports.
 */
#ifndef RS_FRONT_CHECK_H
#define RS_FRONT_CHECK_H

#include <stddef.h>
#include <stdint.h>

/* The quantities, in the lecture's order: the camera, then per pixel the
 * ray, each object's equation, roots, chosen s and point, and intersec's
 * choice. */
typedef enum rs_chk_q {
    RS_Q_VV, RS_Q_DXTV, RS_Q_DYTV, RS_Q_W, RS_Q_H, RS_Q_RX, RS_Q_RY, RS_Q_DXTF, RS_Q_DYTF,
    RS_Q_VV1, RS_Q_VV0,
    RS_Q_V,       /* the ray of pixel (x, y) */
    RS_Q_A, RS_Q_B, RS_Q_C, RS_Q_DELTA, /* an object's equation (c and Δ: spheres only) */
    RS_Q_ROOTS,   /* n real roots in v[0], v[1] */
    RS_Q_S,       /* nearest_s: n = 1 and v[0], or n = 0 for none */
    RS_Q_POINT,   /* hit_point at that s */
    RS_Q_NEAREST, /* intersec: n the object's index or −1, v[0] its s */
    RS_Q_END,     /* the child got to the end */
    RS_Q_COUNT
} rs_chk_q;

/* One quantity of the student's. */
typedef struct rs_chk_rec {
    int32_t q;      /* rs_chk_q */
    int32_t x, y;   /* the pixel (−1 for the camera) */
    int32_t obj;    /* the object's index (−1 if none) */
    int32_t n;      /* a count, a flag or an index, as q says */
    int32_t line;   /* values file: its line, 0 otherwise */
    double v[3];    /* a vector, or scalars from v[0] */
    double printed; /* values file: half a unit in the last digit written, 0 otherwise */
} rs_chk_rec;

/* A scene as the student's functions see it: doubles only. */
#define RS_CHK_OBJECTS 256
typedef struct rs_chk_scene {
    double Po[3], Pa[3], UP[3], alpha;
    int Tx, Ty;
    int nobjects;
    struct {
        int kind;          /* 0 sphere, 1 plane (student.h's OBJ_*) */
        double C[3], r;    /* sphere */
        double Q[3], N[3]; /* plane */
    } o[RS_CHK_OBJECTS];
} rs_chk_scene;

/* Where the child was when it stopped, kept in memory it shares with raystep. */
typedef struct rs_chk_where {
    int32_t q, x, y, obj; /* the quantity being computed, or −1 before any */
    int32_t syscall;      /* the forbidden system call it made, or −1 */
    int32_t filtered;     /* 1 once the system-call filter is in force */
    int32_t exit_status;  /* the status the submission gave exit(), or −1 */
    char msg[256];        /* why the shared object would not load */
} rs_chk_where;

/* What became of a run. */
typedef enum rs_chk_end {
    RS_END_DONE,      /* every quantity came back */
    RS_END_STOPPED,   /* raystep stopped it at a divergence */
    RS_END_SIGNAL,    /* killed by a signal (a crash) */
    RS_END_CPU,       /* over its CPU time */
    RS_END_WALL,      /* over its wall-clock time (a loop that waits or sleeps) */
    RS_END_FORBIDDEN, /* a forbidden system call (files, processes) */
    RS_END_EXIT,      /* it ended the process itself (exit) before the end */
    RS_END_LOAD,      /* the shared object would not load, or lacks a function */
    RS_END_SETUP      /* raystep could not start it (fork, pipe) */
} rs_chk_end;

typedef struct rs_chk_limits {
    int cpu_s;   /* CPU seconds (RLIMIT_CPU) */
    int wall_s;  /* seconds of wall-clock time */
    int mem_mib; /* address space the submission may add (RLIMIT_AS) */
    int quiet;   /* 1: the submission's own output goes to /dev/null, else to stderr */
} rs_chk_limits;

typedef struct rs_chk_outcome {
    rs_chk_end end;
    int sig;          /* RS_END_SIGNAL: the signal; RS_END_EXIT: the status */
    rs_chk_where at;  /* where it was */
    char msg[512];    /* RS_END_LOAD, RS_END_SETUP: what went wrong */
    int contained;    /* 1 if the system-call filter was in force */
} rs_chk_outcome;

/* Runs the shared object `so` in a contained child whose working folder is
 * `dir`, on scene sc, passing every record to take(ctx, rec) as it comes;
 * take returns 0 to go on, 1 to stop the child. The child and every process
 * it made are gone when this returns. */
void rs_chk_run(const char *so, const char *dir, const rs_chk_scene *sc,
                const rs_chk_limits *lim, int (*take)(void *ctx, const rs_chk_rec *r), void *ctx,
                rs_chk_outcome *out);

/* The child's side: loads `so`, runs the student's functions on sc, writes
 * the records to fd; `at` is the shared record of where it is. Returns the
 * exit status for _exit: 0 done, 3 not loaded, 5 a function missing (the
 * reason in at->msg). */
int rs_chk_child(const char *so, const rs_chk_scene *sc, int fd, rs_chk_where *at);

/* Installs the system-call filter (check_filter.c): no file written, made or
 * removed, no process or thread made, no signal to another process, no
 * limit raised. Returns 1 if in force, 0 where the system has none. */
int rs_chk_filter(rs_chk_where *at);

/* The name of a system call the filter forbids, or NULL. */
const char *rs_chk_syscall_name(int nr);

#endif

/* ---- the comparison (check_compare.c) ------------------------------------- */

/* One divergence: the quantity, where, what was expected and what came. */
typedef struct rs_chk_div {
    int q, x, y, obj, line; /* as in the record; line for a values file */
    int dim;                /* 1 or 3 numbers in exp and got; 0: only the counts */
    double exp[3], got[3];
    int exp_n, got_n;       /* roots, found or not, object index: as q says */
    int order;              /* 1: the scan skipped or repeated a pixel, (x, y) expected */
    double tol;             /* the tolerance that was exceeded */
} rs_chk_div;

/* A reading of the lecture as the comparison tries it. */
typedef struct rs_chk_reading {
    unsigned slips; /* RS_SLIP_* bits */
    int stepping;   /* rs_stepping: direct or incremental */
    int formula;    /* rs_formula: stable or naive */
} rs_chk_reading;

/* What the comparison found. */
typedef struct rs_chk_result {
    int agrees;          /* 1: every quantity agreed on the reading below */
    rs_chk_reading reading; /* the reading the numbers follow furthest */
    rs_chk_div div;      /* the first divergence on that reading (agrees = 0) */
    long compared;       /* quantities compared before it, or in all */
    int pixels;          /* pixels whose ray was compared */
} rs_chk_result;

struct rs_scene;
struct rs_chk_cmp;

/* A comparison against the reference of scene s (which it does not own).
 * `loose` (a values file) compares what is given, in any order, instead of
 * demanding every pixel in the scan's order. NULL if memory is short. */
struct rs_chk_cmp *rs_chk_cmp_new(const struct rs_scene *s, int loose);
int rs_chk_cmp_take(void *cmp, const rs_chk_rec *r); /* 1 once every reading has diverged */
void rs_chk_cmp_result(const struct rs_chk_cmp *c, rs_chk_result *out);
void rs_chk_cmp_free(struct rs_chk_cmp *c);

/* Follows reading r alone past each of its divergences (`check --debug`):
 * seen(ctx, d, V) is told of every one as it comes, with the student's V
 * of its pixel (NULL for the camera's, or before a pixel's V), and the
 * comparison goes on to the end. Call before the first record. */
void rs_chk_cmp_follow(struct rs_chk_cmp *c, const rs_chk_reading *r,
                       void (*seen)(void *ctx, const rs_chk_div *d, const double *V), void *ctx);

/* ---- the report (check_report.c) ------------------------------------------ */

/* The lecture's step a quantity belongs to, its name, its formula and a
 * hint at the usual mistakes, in the current language. kind is the
 * object's (0 sphere, 1 plane) for the intersection's quantities. */
const char *rs_chk_step(int q, int kind);
const char *rs_chk_name(int q);
const char *rs_chk_formula(int q, int kind);
const char *rs_chk_hint(int q, int kind, int x, int y);

/* The student's function that computes quantity q (for "stopped in ..."). */
const char *rs_chk_function(int q, int kind);

/* The reading's name ("the fixed reading (the default)", "--errata
 * upside-down --stepping incremental", ...) into buf, in the current language. */
void rs_chk_reading_name(const rs_chk_reading *r, char *buf, size_t n);

/* Why a run stopped, one line in the current language, into buf
 * ("segmentation fault (SIGSEGV) at pixel (3, 0), in intersec_sphere"). */
void rs_chk_stop_text(const rs_chk_outcome *o, const int *kinds, const rs_chk_limits *lim,
                      char *buf, size_t n);

/* Prints the comparison's finding for `who` (a file) on scene to stdout. */
void rs_chk_print(const char *who, const char *scene, const rs_chk_result *res,
                  const int *kinds);

/* ---- the window (check_debug.c) -------------------------------------------- */

/* Every pixel's first divergence on one reading, for the window. */
typedef struct rs_chk_debug rs_chk_debug;
rs_chk_debug *rs_chk_debug_new(void); /* NULL if memory is short */
void rs_chk_debug_free(rs_chk_debug *d);

/* A comparison of scene s that follows res's reading past its divergences
 * into d (rs_chk_cmp_follow). NULL if memory is short. */
struct rs_chk_cmp *rs_chk_debug_cmp(const struct rs_scene *s, int loose, const rs_chk_result *res,
                                    rs_chk_debug *d);

/* Opens the debugger window on scene (Tx pixels a row) at res's first
 * divergence, on its reading, with d's numbers beside the reference; win
 * holds the window's own options (--screenshot, --actions, ...). Returns the
 * window's exit status. */
int rs_chk_debug_open(const char *who, const char *scene, int Tx, const rs_chk_result *res,
                      rs_chk_debug *d, int nwin, char **win);

/* ---- values files (check_values.c) ----------------------------------------- */

/* Reads the values file at path (docs/students.md, "A values file") and
 * passes each line's record to take(ctx, rec) in the file's order, stopping
 * when take returns 1. Returns 0, or 2 with the problem reported
 * (file:line: ...) on stderr. */
int rs_chk_values(const char *path, int (*take)(void *ctx, const rs_chk_rec *r), void *ctx);
