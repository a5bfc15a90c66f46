/*
 * worker.h — app: the window's full-speed renders, on a thread of their own,
 * so that the window keeps answering while a long frame is computed.
 *
 * A job (the core's rs_core_job, core/door.h) renders the whole frame at
 * full speed on every core for the debugger's reading, or, for a reading
 * toggle, first builds the new reading's debugger and renders that. The
 * core then adopts the result: the frame becomes its full-speed frame, so
 * the move the user asked for (to the end, to a far pixel, the same
 * position in the new reading) costs one pixel's replay.
 *
 * Threads: every input is written before the job's thread starts, every
 * output is read after the thread has said it is done (an atomic store the
 * window reads with an atomic load, then joins the thread), and the only
 * things both touch meanwhile are the atomic counters and the core's scene,
 * which nobody changes while a job runs (the window cancels the job before
 * it reloads, changes precision or closes).
 */
#ifndef RS_WORKER_H
#define RS_WORKER_H

#include <stdatomic.h>
#include <threads.h>

#include "core/door.h"

typedef struct rs_worker {
    int active;           /* window thread only: a job was started and is not collected */
    int threaded;         /* window thread only: the job runs on `th` (else it ran inline) */
    thrd_t th;
    rs_action act;        /* what the user asked for, applied once the frame is in */
    int rebuild;          /* 1: a reading toggle; the job builds the new reading first */
    int rows;             /* the frame's rows, for the progress */
    /* Inputs, set before the thread starts. */
    const rs_door *door;
    rs_core_job *job;
    int threads;
    /* Shared while the job runs. */
    atomic_int rows_done; /* rows rendered so far */
    atomic_int cancel;    /* set by the window: rows not begun are skipped */
    atomic_int done;      /* set by the job, last */
} rs_worker;

#define RS_WORKER_INLINE (320 * 240) /* the lecture's screen, one sample a pixel */

/* The cores the system has online (1..64): the render's threads. */
int rs_worker_cores(void);

/* 1 if core c's frame has more than RS_WORKER_INLINE samples: its jobs go
 * to a thread, and a full-speed run (F5) with no breakpoint armed is its
 * render. */
int rs_worker_long(const rs_door *door, const rs_core *c);

/* Starts the job for action a with `threads` render threads: on a thread of
 * its own, or here, before returning, when `here` is 1, when the frame is
 * not long (rs_worker_long: done within a frame anyway) or when no thread can be started.
 * threads ≤ 0: every core. A bad slip index is returned at once
 * (RS_ERR_USAGE, in *e and the core's error) and starts nothing. */
rs_status rs_worker_start(rs_worker *w, const rs_door *door, rs_core *c, const rs_action *a,
                          int threads, int here, rs_error *e);

/* 1 once an active job has finished (its output may be collected). */
int rs_worker_ready(rs_worker *w);

/* Rows rendered so far, out of w->rows. */
int rs_worker_rows_done(rs_worker *w);

/* Collects a finished job (waiting for it if need be): on success the core
 * adopts its frame (and a rebuild's debugger), and RS_OK is returned with
 * the job's action left in w->act for the caller to apply (a rebuild's is
 * done). On failure (a camera the new reading cannot build, no memory)
 * the core is as it was and the error is in *e and the core's error. */
rs_status rs_worker_collect(rs_worker *w, rs_core *c, rs_error *e);

/* Stops an active job and waits for it, dropping its output. */
void rs_worker_cancel(rs_worker *w);

#endif
