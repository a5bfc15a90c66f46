/*
 * stepper.c — core: the stepper's frame and its positions. Building it,
 * where each pixel starts, and going to any position; what one sub-step
 * does is stepper_step.c's, one machine for flat scenes and for effects.
 *
 * Positions are counted in sub-steps. When every pixel has the same list
 * (st->uniform), the pixel of any position is arithmetic; otherwise st->start
 * holds each pixel's first position and a binary search finds it. Going back
 * is replaying forwards from the start of the target's pixel: V there is
 * rebuilt from the row start the reading's stepping produced (st->rows), by
 * the same additions in the same order, so it is bit for bit what the forward
 * run had.
 */
#include "stepper.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "msg.h"

static void restart_at_pixel(rs_stepper *st, long long p);

/*
 * The counting pass of a scene with effects: one forward run of the whole
 * frame that notes where each pixel starts and the ray counts there. Its
 * sub-steps are the ones a host will step through, so the table is exact;
 * afterwards any position is one pixel's replay away.
 */
static rs_status count_pass(rs_stepper *st)
{
    long long slice = 0;
    const long long n = (long long)st->cam.d.Tx * st->cam.d.Ty;
    st->start = calloc((size_t)n + 1, sizeof *st->start);
    st->pixel_counts = calloc((size_t)n + 1, sizeof *st->pixel_counts);
    if (!st->start || !st->pixel_counts)
        return RS_ERR_NOMEM;
    st->uniform = 0;
    st->total = LLONG_MAX;
    restart_at_pixel(st, 0);
    for (long long p = 0; p < n;) {
        if (++slice % RS_CANCEL_SLICE == 0 && rs_cancel_asked(st->cancel))
            return RS_ERR_STOPPED;
        if (rs_stepper_step(st) & RS_EV_PIXEL) {
            st->start[++p] = st->pos;
            st->pixel_counts[p] = st->counts;
        }
    }
    st->total = st->start[n];
    return RS_OK;
}

rs_status rs_stepper_init(rs_stepper *st, const rs_scene *scene, rs_reading r, rs_formula f,
                          rs_error *e)
{
    return rs_stepper_init_cancel(st, scene, r, f, NULL, e);
}

/* The stepper's stop, as rs_stepper_init_cancel reports it. */
static rs_status stopped(rs_stepper *st, rs_error *e)
{
    const char *file = st->scene->file;
    rs_stepper_free(st);
    return rs_error_set(e, RS_ERR_STOPPED, file, 0, 0, "stopped before the frame was ready");
}

rs_status rs_stepper_init_cancel(rs_stepper *st, const rs_scene *scene, rs_reading r, rs_formula f,
                                 const rs_cancel *cancel, rs_error *e)
{
    memset(st, 0, sizeof *st);
    st->cancel = cancel;
    rs_status status = rs_scene_camera(scene, r, &st->cam, e);
    if (status != RS_OK)
        return status;
    const int Tx = st->cam.d.Tx, Ty = st->cam.d.Ty;
    st->scene = scene;
    st->formula = f;
    st->uniform = scene->nobjects + 3;
    st->total = st->uniform * Tx * Ty;
    st->fx = !rs_effects_flat(&scene->effects);
    st->samples = rs_fx_samples(&scene->effects);
    st->linear = rs_fx_tracer(&scene->effects) != NULL;
    const size_t levels = st->fx ? RS_RAY_STACK : 1;
    st->trace = calloc(levels * (size_t)scene->nobjects + 1, sizeof *st->trace);
    st->rows = calloc((size_t)Ty, sizeof *st->rows);
    /* a flat scene's one ray needs no decoded colours: its fxc stays empty */
    if (!st->trace || !st->rows || rs_image_init(&st->image, Tx, Ty, e) != RS_OK ||
        (st->fx && rs_fx_prepare(&st->fxc, scene, f, &st->counts) != RS_OK)) {
        rs_stepper_free(st);
        return rs_error_set(e, RS_ERR_NOMEM, scene->file, 0, 0, "out of memory for a %d×%d screen",
                            Tx, Ty);
    }

    /* Row starts, as the scan loop reaches them: incrementally after Tx
     * additions of DXTF and the end-of-row code, or directly. */
    if (r.stepping != RS_STEPPING_DIRECT) {
        vec3 start = st->cam.S, comp_row = {0, 0, 0};
        for (int y = 0; y < Ty; y++) {
            if (rs_cancel_asked(cancel))
                return stopped(st, e);
            st->rows[y] = start;
            vec3 V = start, comp = {0, 0, 0};
            for (int x = 0; x < Tx; x++)
                V = rs_camera_step(&st->cam, V, &comp);
            start = rs_camera_next_row_step(&st->cam, V, start, &comp_row);
        }
    } else {
        for (int y = 0; y < Ty; y++)
            st->rows[y] = rs_camera_ray(&st->cam, 0, y);
    }
    const rs_status counted = st->fx ? count_pass(st) : RS_OK;
    if (counted == RS_ERR_STOPPED)
        return stopped(st, e);
    if (counted != RS_OK) {
        rs_stepper_free(st);
        return rs_error_set(e, RS_ERR_NOMEM, scene->file, 0, 0,
                            "out of memory for the sub-steps of a %d×%d screen", Tx, Ty);
    }
    rs_stepper_seek(st, 0);
    return RS_OK;
}

void rs_stepper_free(rs_stepper *st)
{
    free(st->trace);
    free(st->rows);
    free(st->start);
    free(st->pixel_counts);
    rs_fx_release(&st->fxc);
    st->start = NULL;
    st->pixel_counts = NULL;
    rs_image_free(&st->image);
    st->trace = NULL;
    st->rows = NULL;
}

/* Puts the loop at the first sub-step of pixel p, with every variable as a
 * forward run would have it there. */
static void restart_at_pixel(rs_stepper *st, long long p)
{
    const int Tx = st->cam.d.Tx;
    st->x = (int)(p % Tx);
    st->y = (int)(p / Tx);
    st->pos = rs_stepper_pixel_start(st, p);
    st->phase = RS_PHASE_BUILD_V;
    st->last = (rs_substep){RS_PHASE_BUILD_V, RS_RAY_PRIMARY, -1, 0, -1};
    st->k = 0;
    st->best = st->winner = -1;
    memset(&st->best_hit, 0, sizeof st->best_hit);
    st->chosen = st->written = 0;
    st->color = 0;
    st->sample = st->nrays = st->nsec = 0;
    st->sum = (rs_color){0, 0, 0};
    /* one primary ray a pixel and nothing else, or the counting pass's figures */
    memset(&st->counts, 0, sizeof st->counts);
    st->counts.primary = (unsigned long long)p;
    if (st->pixel_counts)
        st->counts = st->pixel_counts[p];
    if (st->y >= st->cam.d.Ty)
        return;
    st->row_start = st->rows[st->y];
    /* V of the previous pixel, which BUILD_V advances by DXTF. */
    st->V = st->row_start;
    st->Vc = (vec3){0, 0, 0};
    for (int x = 1; x < st->x; x++)
        st->V = rs_camera_step(&st->cam, st->V, &st->Vc);
}

unsigned rs_stepper_run(rs_stepper *st, long long n, unsigned stop_mask)
{
    unsigned all = 0;
    for (long long i = 0; i < n; i++) {
        if (i % RS_CANCEL_SLICE == RS_CANCEL_SLICE - 1 && rs_cancel_asked(st->cancel))
            break;
        unsigned ev = rs_stepper_step(st);
        if (!ev)
            break;
        all |= ev;
        if (ev & stop_mask)
            break;
    }
    return all;
}

void rs_stepper_seek(rs_stepper *st, long long pos)
{
    if (pos < 0)
        pos = 0;
    if (pos > st->total)
        pos = st->total;
    if (pos < st->pos || pos == 0) {
        /* Replay the pixel that pos lies in; at a pixel boundary that is the
         * pixel just finished, so its records are there to be shown. */
        long long p = rs_stepper_pixel_at(st, pos);
        if (p > 0 && rs_stepper_pixel_start(st, p) == pos)
            p--;
        restart_at_pixel(st, p);
    }
    rs_stepper_run(st, pos - st->pos, 0);
}

void rs_stepper_seek_with(rs_stepper *st, long long pos, const rs_image *frame)
{
    if (pos > st->total)
        pos = st->total;
    if (!frame || frame->w != st->cam.d.Tx || frame->h != st->cam.d.Ty || pos <= st->pos) {
        rs_stepper_seek(st, pos);
        return;
    }
    /* The pixel pos lies in (at a boundary, the one just finished) is
     * replayed; every pixel before it is final, and equal to the frame's. */
    long long p = rs_stepper_pixel_at(st, pos);
    if (p > 0 && rs_stepper_pixel_start(st, p) == pos)
        p--;
    if (rs_stepper_pixel_start(st, p) > st->pos) {
        const long long done = rs_stepper_pixels_written(st);
        memcpy(st->image.px + done, frame->px + done, (size_t)(p - done) * sizeof *st->image.px);
        restart_at_pixel(st, p);
    }
    rs_stepper_run(st, pos - st->pos, 0);
}

long long rs_stepper_pixel_start(const rs_stepper *st, long long p)
{
    const long long n = (long long)st->cam.d.Tx * st->cam.d.Ty;
    p = p < 0 ? 0 : p > n ? n : p;
    return st->uniform ? p * st->uniform : st->start[p];
}

long long rs_stepper_pixel_at(const rs_stepper *st, long long pos)
{
    const long long n = (long long)st->cam.d.Tx * st->cam.d.Ty;
    if (pos >= st->total)
        return n;
    if (pos < 0)
        return 0;
    if (st->uniform)
        return pos / st->uniform;
    /* the last p with start[p] <= pos */
    long long lo = 0, hi = n - 1;
    while (lo < hi) {
        const long long mid = lo + (hi - lo + 1) / 2;
        if (st->start[mid] <= pos)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

long long rs_stepper_pixel_begin(const rs_stepper *st, int x, int y)
{
    return rs_stepper_pixel_start(st, (long long)y * st->cam.d.Tx + x);
}

long long rs_stepper_pixel_end(const rs_stepper *st, int x, int y)
{
    return rs_stepper_pixel_start(st, (long long)y * st->cam.d.Tx + x + 1);
}

long long rs_stepper_pixel_steps(const rs_stepper *st, int x, int y)
{
    return rs_stepper_pixel_end(st, x, y) - rs_stepper_pixel_begin(st, x, y);
}

/* The start of the unit (pixel, row, frame) that the sub-step executed from
 * position q belongs to, and the start of the next one. */
static void unit_bounds(const rs_stepper *st, rs_step_size size, long long q, long long *lo,
                        long long *hi)
{
    const long long Tx = st->cam.d.Tx;
    long long p = rs_stepper_pixel_at(st, q), n = 1;
    if (size == RS_SIZE_ROW) {
        p -= p % Tx;
        n = Tx;
    }
    *lo = rs_stepper_pixel_start(st, p);
    *hi = rs_stepper_pixel_start(st, p + n);
}

long long rs_stepper_target(const rs_stepper *st, rs_step_size size, int dir)
{
    long long lo, hi;
    if (size == RS_SIZE_FRAME)
        return dir > 0 ? st->total : 0;
    if (size == RS_SIZE_SUB)
        return dir > 0 ? (st->pos < st->total ? st->pos + 1 : st->total)
                       : (st->pos > 0 ? st->pos - 1 : 0);
    if (dir > 0) {
        if (st->pos >= st->total)
            return st->total;
        unit_bounds(st, size, st->pos, &lo, &hi);
        return hi;
    }
    if (st->pos <= 0)
        return 0;
    unit_bounds(st, size, st->pos - 1, &lo, &hi);
    return lo;
}

long long rs_stepper_pixels_written(const rs_stepper *st)
{
    /* the pixels before the one whose sub-step comes next */
    return rs_stepper_pixel_at(st, st->pos);
}

int rs_stepper_at_pixel_boundary(const rs_stepper *st)
{
    return st->pos >= st->total || rs_stepper_pixel_start(st, rs_stepper_pixel_at(st, st->pos)) == st->pos;
}

void rs_stepper_current(const rs_stepper *st, int *x, int *y)
{
    if (st->pos == 0) {
        *x = *y = -1;
        return;
    }
    long long p = rs_stepper_pixel_at(st, st->pos - 1);
    *x = (int)(p % st->cam.d.Tx);
    *y = (int)(p / st->cam.d.Tx);
}

rs_progress rs_stepper_progress(const rs_stepper *st)
{
    rs_progress p = {-1, -1, 0, 0, 0, 0};
    if (st->pos <= 0)
        return p;
    rs_stepper_current(st, &p.x, &p.y);
    p.built = 1;
    p.tested = st->k;
    p.chosen = st->chosen;
    p.written = st->written;
    return p;
}

int rs_stepper_written(const rs_stepper *st, int x, int y)
{
    return (long long)y * st->cam.d.Tx + x < rs_stepper_pixels_written(st);
}

const rs_trace_object *rs_stepper_record(const rs_stepper *st, int depth, int k)
{
    return &st->trace[(size_t)depth * (size_t)st->scene->nobjects + (size_t)k];
}

const rs_ray_frame *rs_stepper_ray(const rs_stepper *st)
{
    return st->fx && st->nrays > 0 ? &st->rays[st->nrays - 1] : NULL;
}

