/*
 * check.h — front: what the parts of `raystep check` share. A student's
 * numbers travel as records, one quantity each, from the child process that
 * runs the submission (check_child.c, check_run.c) or from a values file
 * (check_values.c) to the comparison with the lecture's reference (the
 * core's, core/check_rec.h, reached through the door), which cmd_check.c
 * reports.
 */
#ifndef RS_FRONT_CHECK_H
#define RS_FRONT_CHECK_H

#include <stddef.h>
#include <stdint.h>

#include "core/check_rec.h"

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

/* A comparison of core's scene (door's precision) that follows res's
 * reading past its divergences into d (the door's check_follow). NULL if
 * memory is short. */
struct rs_door;
struct rs_core;
struct rs_chk_cmp *rs_chk_debug_cmp(const struct rs_door *door, const struct rs_core *core,
                                    int loose, const rs_chk_result *res, rs_chk_debug *d);

/* Opens the debugger window on scene (Tx pixels a row) at res's first
 * divergence, on its reading and in the precision the check ran in (as
 * --precision names it), with d's numbers beside the reference; win holds
 * the window's own options (--screenshot, --actions, ...). Returns the
 * window's exit status. */
int rs_chk_debug_open(const char *who, const char *scene, int Tx, const char *precision,
                      const rs_chk_result *res, rs_chk_debug *d, int nwin, char **win);

/* ---- values files (check_values.c) ----------------------------------------- */

/* Reads the values file at path (docs/students.md, "A values file") and
 * passes each line's record to take(ctx, rec) in the file's order, stopping
 * when take returns 1. Returns 0, or 2 with the problem reported
 * (file:line: ...) on stderr. */
int rs_chk_values(const char *path, int (*take)(void *ctx, const rs_chk_rec *r), void *ctx);

#endif
