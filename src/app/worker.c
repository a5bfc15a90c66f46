/*
 * worker.c — app: the window's full-speed renders, on a thread of their own.
 *
 * See worker.h for who may touch what while a job runs.
 */
#include "app/worker.h"

#include <string.h>
#include <unistd.h>

int rs_worker_cores(void)
{
    const long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > 64 ? 64 : (int)n;
}

int rs_worker_long(const rs_door *door, const rs_core *c)
{
    return door->frame_samples(c) > RS_WORKER_INLINE;
}

/* The job's thread: the core's job, then the flag the window waits for. */
static int job(void *arg)
{
    rs_worker *w = arg;
    w->door->job_run(w->job, w->threads, &w->rows_done, &w->cancel);
    atomic_store(&w->done, 1);
    return 0;
}

rs_status rs_worker_start(rs_worker *w, const rs_door *door, rs_core *c, const rs_action *a,
                          int threads, int here, rs_error *e)
{
    memset(w, 0, sizeof *w);
    w->act = *a;
    w->door = door;
    w->rebuild = a->kind == RS_ACT_TOGGLE_SLIP || a->kind == RS_ACT_TOGGLE_STEPPING ||
                 a->kind == RS_ACT_TOGGLE_FORMULA;
    const rs_status st = door->job_new(c, a, &w->job, e);
    if (st != RS_OK)
        return st;
    w->threads = threads > 0 ? threads : rs_worker_cores();
    w->rows = door->state(c)->Ty; /* a reading changes no screen size */
    atomic_init(&w->rows_done, 0);
    atomic_init(&w->cancel, 0);
    atomic_init(&w->done, 0);
    w->active = 1;
    if (!here && rs_worker_long(door, c) && thrd_create(&w->th, job, w) == thrd_success) {
        w->threaded = 1;
        return RS_OK;
    }
    job(w);
    return RS_OK;
}

int rs_worker_ready(rs_worker *w)
{
    return w->active && atomic_load(&w->done);
}

int rs_worker_rows_done(rs_worker *w)
{
    return atomic_load(&w->rows_done);
}

/* Waits for the job's thread, if it has one. */
static void join(rs_worker *w)
{
    if (w->threaded)
        thrd_join(w->th, NULL);
    w->threaded = 0;
    w->active = 0;
}

rs_status rs_worker_collect(rs_worker *w, rs_core *c, rs_error *e)
{
    join(w);
    rs_core_job *j = w->job;
    w->job = NULL;
    return w->door->job_adopt(c, j, e);
}

void rs_worker_cancel(rs_worker *w)
{
    if (!w->active)
        return;
    atomic_store(&w->cancel, 1);
    join(w);
    w->door->job_free(w->job);
    w->job = NULL;
}
