/*
 * render.c — core/fast: the scan loop at full speed ("Algoritmo de Varredura da Tela"),
 * on as many threads as asked.
 *
 * A frame is cut into rows; each thread takes the next few rows not yet taken
 * (an atomic counter), so a thread that drew cheap rows (sky) takes more and
 * none waits for the slowest share. Every pixel is computed exactly as on one
 * thread: rows are independent in the direct reading, and in the printed
 * reading (V = V + DXTF) each row's starting V is first found by the printed
 * loop's own additions, so a row drawn out of order starts where it would.
 */
#include "core/render.h"

#include <stdlib.h>

#include "core/effects.h"
#include "core/pool.h"
#include "fast.h"
#include "packet.h"
#include "packet_fx.h"

int rs_scene_nearest(const rs_scene *s, vec3 P, vec3 V, real smin, rs_formula f, rs_hit *hit)
{
    int best = -1;
    rs_hit h;
    for (int k = 0; k < s->nobjects; k++)
        if (rs_object_intersect_from(&s->objects[k], k, P, V, smin, f, &h, NULL) &&
            (best < 0 || h.s < hit->s)) {
            best = k;
            *hit = h;
        }
    if (best >= 0) {
        hit->object = best;
        hit->mat = &s->objects[best].mat;
    }
    return best;
}

/* Rows a thread takes at a time: few enough to share a frame's uneven rows
 * out evenly, enough that the counter is touched rarely. */
#define ROWS 2

/* What all threads of one frame share. */
typedef struct frame {
    const rs_scene *s;
    const rs_camera *c;
    const rs_accel *A;
    rs_formula f;
    rs_image *im;
    const vec3 *row_start;    /* incremental stepping: V at the start of each row */
    const rs_packet_frame *packet; /* if not NULL: rows are drawn in packets (packet.h) */
    const rs_packet_fx *fx;   /* if not NULL too: with their effects (packet_fx.h) */
    const uint32_t *packed;   /* flat: object k's cor [2k] and checker colour [2k + 1], packed once */
    uint32_t background;      /* flat: the background, packed */
    int effects;              /* 0: the lecture's flat loop; 1: the effects path */
    rs_fx_trace_fn trace;     /* effects: the frame's tracer */
    int lit;                  /* effects: 1 if the tracer returns linear light */
    atomic_int next;          /* first row no thread has taken yet */
    atomic_int *rows_done;
    const atomic_int *cancel;
} frame;

/* One thread's share: its own copy of the effects context, so that the ray
 * counters it adds to are its own. */
typedef struct worker {
    frame *fr;
    rs_fx_ctx t;
    rs_fx_scratch fx;                  /* the effects packets' room for a row's rays */
    _Alignas(64) rs_ray_counts counts; /* a cache line of its own: the threads add to theirs */
} worker;

/* The flat colour as written (cor or the background) of the ray P + s·V:
 * what an antialiased flat scene averages, in a tracer's shape. */
static rs_color flat_written(const rs_fx_ctx *t, vec3 P, vec3 V, int dr, int dt, const rs_media *m)
{
    (void)dr;
    (void)dt;
    (void)m;
    rs_hit h;
    const int k = rs_accel_nearest(t->accel, t->s, P, V, RS_S_EYE, t->f, &h);
    return k >= 0 ? rs_object_color_at(&t->s->objects[k], h.point) : t->s->background;
}

/* Row y of the lecture's flat loop. */
static void flat_row(const frame *fr, int y)
{
    const rs_camera *c = fr->c;
    const int Tx = c->d.Tx, incremental = fr->row_start != NULL;
    uint32_t *px = fr->im->px + (size_t)y * (size_t)Tx;
    vec3 V = incremental ? fr->row_start[y] : c->S, comp = {0, 0, 0};
    rs_hit hit;
    for (int x = 0; x < Tx; x++) {
        if (!incremental)
            V = rs_camera_ray(c, x, y);
        /* if (intersec(V)) putpixel(x,y,cor); */
        const int k = rs_accel_nearest(fr->A, fr->s, c->d.Po, V, RS_S_EYE, fr->f, &hit);
        px[x] = k >= 0 ? fr->packed[2 * k + rs_object_odd(&fr->s->objects[k], hit.point)]
                       : fr->background;
        /* V = V + DXTF: one point to the right (Kahan-compensated under kahan) */
        if (incremental)
            V = rs_camera_step(c, V, &comp);
    }
}

/* Row y under effects: N × N samples about each pixel's V, averaged. */
static void effects_row(const frame *fr, const rs_fx_ctx *t, int y)
{
    const rs_camera *c = fr->c;
    const int Tx = c->d.Tx, incremental = fr->row_start != NULL;
    const int N = rs_fx_samples(&fr->s->effects);
    const real inv = 1 / (real)(N * N);
    const rs_media air = {0, {0}};
    uint32_t *px = fr->im->px + (size_t)y * (size_t)Tx;
    vec3 V = incremental ? fr->row_start[y] : c->S, comp = {0, 0, 0};
    for (int x = 0; x < Tx; x++) {
        if (!incremental)
            V = rs_camera_ray(c, x, y);
        rs_color sum = {0, 0, 0};
        if (N == 1) {
            /* one sample, as it is: adding it to 0 and scaling by 1 would
             * change no bit that packing keeps (−0 packs as +0 does) */
            sum = fr->trace(t, c->d.Po, V, 0, 0, &air);
        } else {
            for (int j = 0; j < N; j++)
                for (int i = 0; i < N; i++) {
                    const vec3 Vs = rs_fx_sample(c, V, i, j, N);
                    sum = rs_rgb_add(sum, fr->trace(t, c->d.Po, Vs, 0, 0, &air));
                }
            sum = rs_rgb_scale(sum, inv);
        }
        px[x] = fr->lit ? rs_accel_pack_linear(fr->A, sum) : rs_color_pack(sum);
        if (incremental)
            V = rs_camera_step(c, V, &comp);
    }
}

static int work(void *arg)
{
    worker *w = arg;
    frame *fr = w->fr;
    const int Ty = fr->c->d.Ty;
    for (;;) {
        if (fr->cancel && atomic_load(fr->cancel))
            break;
        const int y0 = atomic_fetch_add(&fr->next, ROWS);
        if (y0 >= Ty)
            break;
        const int y1 = y0 + ROWS < Ty ? y0 + ROWS : Ty;
        for (int y = y0; y < y1; y++) {
            if (fr->fx) {
                /* a row without memory for its rays takes the tracers' way */
                if (rs_packet_fx_row(fr->fx, &w->fx, y, fr->row_start ? fr->row_start[y] : fr->c->S,
                                     fr->im->px + (size_t)y * (size_t)fr->c->d.Tx,
                                     &w->counts) != RS_OK)
                    effects_row(fr, &w->t, y);
            } else if (fr->packet)
                rs_packet_row(fr->packet, y, fr->row_start ? fr->row_start[y] : fr->c->S,
                              fr->im->px + (size_t)y * (size_t)fr->c->d.Tx, &w->counts.shadow);
            else if (fr->effects)
                effects_row(fr, &w->t, y);
            else
                flat_row(fr, y);
        }
        if (fr->rows_done)
            atomic_fetch_add(fr->rows_done, y1 - y0);
    }
    return 0;
}

/* V at the start of every row under the incremental steppings: the printed
 * loop's own additions (Tx times V = V + DXTF, then its end-of-row code), in
 * order, compensated as the stepping says. */
static vec3 *row_starts(const rs_camera *c)
{
    vec3 *r = malloc((size_t)c->d.Ty * sizeof *r);
    if (!r)
        return NULL;
    vec3 start = c->S, comp_row = {0, 0, 0};
    for (int y = 0; y < c->d.Ty; y++) {
        r[y] = start;
        vec3 V = start, comp = {0, 0, 0};
        for (int x = 0; x < c->d.Tx; x++)
            V = rs_camera_step(c, V, &comp);
        start = rs_camera_next_row_step(c, V, start, &comp_row);
    }
    return r;
}

#define THREADS_MAX 256

int rs_render_threads(int asked, const rs_camera *c, int N, int per_thread)
{
    const double samples = (double)c->d.Tx * (double)c->d.Ty * (double)N * (double)N;
    const double most = samples / (per_thread > 0 ? per_thread : RS_SAMPLES_PER_THREAD);
    int n = asked > THREADS_MAX ? THREADS_MAX : asked;
    if (n > c->d.Ty)
        n = c->d.Ty;
    if (n > most)
        n = most >= 1 ? (int)most : 1;
    return n > 1 ? n : 1;
}

static rs_status run(frame *fr, rs_ray_counts *counts, int threads)
{
    worker ws[THREADS_MAX];
    rs_fx_ctx base;
    if (fr->effects) {
        if (rs_fx_prepare(&base, fr->s, fr->f, NULL) != RS_OK)
            return RS_ERR_NOMEM;
        base.accel = fr->A;
    }
    void *arg[THREADS_MAX];
    for (int i = 0; i < threads; i++) {
        ws[i].fr = fr;
        ws[i].counts = (rs_ray_counts){0, 0, 0, 0};
        ws[i].fx = (rs_fx_scratch){NULL, NULL, NULL, 0};
        if (fr->effects) {
            ws[i].t = base;
            ws[i].t.counts = &ws[i].counts;
        }
        arg[i] = &ws[i];
    }
    /* thread 0 is the caller; a thread that cannot start, or comes too late
     * to find a row left, leaves its rows to the others and its counts at 0 */
    (void)rs_pool_run(work, arg, threads);
    for (int i = 0; i < threads; i++)
        rs_fx_scratch_free(&ws[i].fx);
    if (counts) {
        const int N = fr->effects || fr->fx ? rs_fx_samples(&fr->s->effects) : 1;
        counts->primary += (unsigned long long)N * (unsigned long long)N *
                           (unsigned long long)fr->c->d.Tx * (unsigned long long)fr->c->d.Ty;
        for (int i = 0; i < threads; i++) {
            counts->shadow += ws[i].counts.shadow;
            counts->reflection += ws[i].counts.reflection;
            counts->refraction += ws[i].counts.refraction;
        }
    }
    if (fr->effects)
        rs_fx_release(&base);
    return RS_OK;
}

rs_status rs_render_with(const rs_scene *s, const rs_camera *c, rs_formula f, rs_image *im,
                         rs_ray_counts *counts, const rs_render_opts *o)
{
    rs_accel own;
    const rs_accel *A = s->accel;
    if (!A || !rs_accel_fits(A, s)) {
        /* a scene put together by hand, or changed since it was loaded */
        if (rs_accel_build(&own, s) != RS_OK)
            return RS_ERR_NOMEM;
        A = &own;
    }
    frame fr = {.s = s, .c = c, .A = A, .f = f, .im = im};
    atomic_init(&fr.next, 0);
    fr.rows_done = o ? o->rows_done : NULL;
    fr.cancel = o ? o->cancel : NULL;
    const int threads = rs_render_threads(o && o->threads > 1 ? o->threads : 1, c,
                                          rs_fx_samples(&s->effects), o ? o->per_thread : 0);

    rs_status st = RS_ERR_NOMEM;
    vec3 *starts = NULL;
    uint32_t *packed = NULL;
    if (c->reading.stepping != RS_STEPPING_DIRECT && !(starts = row_starts(c)))
        goto out;
    fr.row_start = starts;
    rs_packet_frame pf;
    rs_packet_fx pfx;
    if (rs_packet_serves(s, A, c, f)) {
        if (rs_packet_prepare(&pf, s, A, c) != RS_OK)
            goto out;
        fr.packet = &pf;
    } else if (rs_packet_fx_serves(s, A, c, f)) {
        if (rs_packet_prepare(&pf, s, A, c) != RS_OK)
            goto out;
        fr.packet = &pf;
        if (rs_packet_fx_prepare(&pfx, &pf) != RS_OK) {
            rs_packet_release(&pf);
            goto out;
        }
        fr.fx = &pfx;
        /* the tracer too, for a row that finds no memory for its ray tree */
        fr.effects = 1;
        fr.trace = rs_fx_tracer(&s->effects);
        fr.lit = 1;
    } else if (rs_effects_flat(&s->effects)) {
        packed = malloc((2 * (size_t)s->nobjects + 1) * sizeof *packed);
        if (!packed)
            goto out;
        for (int k = 0; k < s->nobjects; k++) {
            packed[2 * k] = rs_color_pack(s->objects[k].color);
            packed[2 * k + 1] = rs_color_pack(s->objects[k].color2);
        }
        fr.packed = packed;
        fr.background = rs_color_pack(s->background);
    } else {
        /* the path, chosen once: a tracer and how its colour becomes a pixel */
        const rs_fx_trace_fn lit = rs_fx_tracer(&s->effects);
        fr.effects = 1;
        fr.trace = lit ? lit : flat_written;
        fr.lit = lit != NULL;
    }
    st = run(&fr, counts, threads);
    if (fr.fx)
        rs_packet_fx_release(&pfx);
    if (fr.packet)
        rs_packet_release(&pf);
out:
    free(starts);
    free(packed);
    if (A == &own)
        rs_accel_free(&own);
    return st;
}

rs_status rs_render(const rs_scene *s, const rs_camera *c, rs_formula f, rs_image *im,
                    rs_ray_counts *counts)
{
    return rs_render_with(s, c, f, im, counts, NULL);
}
