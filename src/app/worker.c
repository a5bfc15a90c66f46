/*
 * worker.c — app: the window's full-speed renders, on a thread of their own.
 *
 * See worker.h for who may touch what while a job runs.
 */
#include "app/worker.h"

#include <string.h>
#include <unistd.h>

/* The cores the system has online: the render's threads. */
static int cores(void)
{
    const long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > 64 ? 64 : (int)n;
}

int rs_worker_long(const rs_debugger *d)
{
    const int N = rs_fx_samples(&d->scene->effects);
    return (long long)d->st.cam.d.Tx * d->st.cam.d.Ty * N * N > RS_WORKER_INLINE;
}

int rs_worker_wants(const rs_debugger *d, const rs_action *a)
{
    const rs_stepper *st = &d->st;
    switch (a->kind) {
    case RS_ACT_TOGGLE_SLIP:
    case RS_ACT_TOGGLE_STEPPING:
    case RS_ACT_TOGGLE_FORMULA: return 1;
    case RS_ACT_RUN_TO_END: return !d->frame && st->pos < st->total;
    case RS_ACT_RUN_TO_PIXEL:
        return !d->frame && a->x >= 0 && a->y >= 0 && a->x < st->cam.d.Tx && a->y < st->cam.d.Ty &&
               rs_stepper_pixel_end(st, a->x, a->y) > st->pos;
    default: return 0;
    }
}

/* The job: the new reading's stepper if asked (its counting pass is the
 * long part of a toggle in a scene with effects), then the frame. */
static int job(void *arg)
{
    rs_worker *w = arg;
    const rs_camera *cam = &w->cam;
    w->status = RS_OK;
    if (w->rebuild) {
        w->status = rs_stepper_init(&w->fresh, w->scene, w->reading, w->formula, &w->error);
        cam = &w->fresh.cam;
    }
    if (w->status == RS_OK && !atomic_load(&w->cancel)) {
        w->status = rs_image_init(&w->image, cam->d.Tx, cam->d.Ty, &w->error);
        if (w->status == RS_OK) {
            const rs_render_opts o = {w->threads, &w->rows_done, &w->cancel};
            w->status = rs_render_with(w->scene, cam, w->formula, &w->image, NULL, &o);
            if (w->status != RS_OK)
                rs_error_set(&w->error, w->status, NULL, 0, 0, "out of memory for the render");
        }
        if (w->status != RS_OK && w->rebuild)
            rs_stepper_free(&w->fresh); /* a failed job leaves nothing to free */
    }
    atomic_store(&w->done, 1);
    return 0;
}

rs_status rs_worker_start(rs_worker *w, const rs_debugger *d, const rs_action *a, int threads,
                          int here, rs_error *e)
{
    memset(w, 0, sizeof *w);
    w->act = *a;
    w->scene = d->scene;
    w->cam = d->st.cam;
    w->reading = d->reading;
    w->formula = d->formula;
    w->rebuild = a->kind == RS_ACT_TOGGLE_SLIP || a->kind == RS_ACT_TOGGLE_STEPPING ||
                 a->kind == RS_ACT_TOGGLE_FORMULA;
    if (w->rebuild) {
        const rs_status st = rs_debugger_reading_for(d, a, &w->reading, &w->formula, e);
        if (st != RS_OK)
            return st;
    }
    w->threads = threads > 0 ? threads : cores();
    w->rows = w->cam.d.Ty; /* a reading changes no screen size */
    atomic_init(&w->rows_done, 0);
    atomic_init(&w->cancel, 0);
    atomic_init(&w->done, 0);
    w->active = 1;
    if (!here && rs_worker_long(d) && thrd_create(&w->th, job, w) == thrd_success) {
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

rs_status rs_worker_collect(rs_worker *w, rs_debugger *d, rs_image *frame, rs_error *e)
{
    join(w);
    if (w->status != RS_OK) {
        rs_image_free(&w->image);
        *e = w->error;
        return w->status;
    }
    rs_image_free(frame);
    *frame = w->image;
    w->image = (rs_image){0, 0, NULL};
    if (w->rebuild)
        rs_debugger_adopt(d, &w->fresh, frame);
    else
        d->frame = frame;
    return RS_OK;
}

void rs_worker_cancel(rs_worker *w)
{
    if (!w->active)
        return;
    atomic_store(&w->cancel, 1);
    join(w);
    if (w->rebuild && w->status == RS_OK)
        rs_stepper_free(&w->fresh);
    rs_image_free(&w->image);
}
