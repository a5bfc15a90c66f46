/*
 * cost.c — core: what a frame cost, counted ray by ray in a pass of its own.
 *
 * The full-speed render (core/fast/) counts only its rays by kind; counting
 * its tests there would cost every frame something. This pass casts the
 * same rays again, by the same rules (effects_path.h: a shadow ray per light
 * a lit hit faces, a mirror ray per reflecting hit and a refracted one per
 * transmitting hit while the path has depth left) and asks the objects as
 * the per-ray engine asks them (accel.c): the hierarchy's walk, nearer child
 * first and a box skipped beyond the best hit, then the planes and the other
 * objects; a shadow ray stops at its first blocker, the planes and others
 * first. A test is one object asked about one ray, the certain-miss
 * filter's question included. Without a hierarchy every nearest-hit ray
 * tests all N objects, as in the lecture's loop.
 *
 * The rows are shared out as render.c shares them, among the render's
 * pool threads (core/pool.h), each row counted whole by one thread from
 * the V the reading gives its start; each thread sums its own rows, and the
 * sums are added once all are done: every count is the one thread's.
 */
#include "cost.h"

#include <math.h>
#include <string.h>

#include "accel.h"
#include "effects.h"
#include "pool.h"
#include "render.h"
#include "shade.h"

/* What one pass shares, and what one pixel has counted so far. */
typedef struct cost_ctx {
    const rs_scene *s;
    const rs_accel *A;
    rs_formula f;
    int lit, shadows, reflect, refract;
    unsigned long long tests, boxes; /* the pixel's */
    rs_ray_counts rays;              /* the pixel's secondary rays (primary: the caller's) */
    /* the thread's rows' sums, added into the map's once every thread is done */
    unsigned long long tests_total, boxes_total, lecture_tests;
    rs_ray_counts rays_total;
} cost_ctx;

/* ---- the hierarchy's walk, counted ------------------------------------------ */

/* accel.c's slab test, asked again here so that the engine's own stays
 * uncounted: the entry parameter of P + s·V into box b within [0, smax], or
 * −1. inv holds 1/V per axis (0 where V is 0). */
static real box_entry(const rs_bvh_node *b, const real p[3], const real v[3], const real inv[3],
                      real smax)
{
    real t0 = 0, t1 = smax;
    for (int i = 0; i < 3; i++) {
        if (v[i] == 0) {
            if (p[i] < b->lo[i] || p[i] > b->hi[i])
                return -1;
            continue;
        }
        real u = (b->lo[i] - p[i]) * inv[i], w = (b->hi[i] - p[i]) * inv[i];
        if (u > w) {
            const real t = u;
            u = w;
            w = t;
        }
        t0 = u > t0 ? u : t0;
        t1 = w < t1 ? w : t1;
    }
    return t0 <= t1 ? t0 : -1;
}

/* Takes hit h of object k if it is nearer, or as near with a lower index:
 * the lecture's winner in any order of asking (accel.c's keep). */
static void keep(int k, const rs_hit *h, int *best, rs_hit *hit)
{
    if (*best < 0 || h->s < hit->s || (h->s == hit->s && k < *best)) {
        *best = k;
        *hit = *h;
    }
}

static void ask(cost_ctx *t, int k, vec3 P, vec3 V, real smin, int *best, rs_hit *hit)
{
    rs_hit h;
    t->tests++;
    if (rs_object_intersect_from(&t->s->objects[k], k, P, V, smin, t->f, &h, NULL))
        keep(k, &h, best, hit);
}

#define STACK 64 /* as accel.c: deeper than any hierarchy bvh.c builds */

/* The nearest-hit walk of accel.c's bvh_nearest, every leaf's spheres asked
 * (the filter drops only certain misses, so the best hit, and with it the
 * boxes skipped, are the engine's). */
static void walk_nearest(cost_ctx *t, vec3 P, vec3 V, real smin, int *best, rs_hit *hit)
{
    const rs_accel *A = t->A;
    const real p[3] = {P.x, P.y, P.z}, v[3] = {V.x, V.y, V.z};
    real inv[3];
    for (int i = 0; i < 3; i++)
        inv[i] = v[i] != 0 ? 1 / v[i] : 0;
    int stack[STACK], sp = 0;
    if (box_entry(&A->nodes[0], p, v, inv, (real)INFINITY) >= 0)
        stack[sp++] = 0;
    while (sp > 0) {
        const rs_bvh_node *b = &A->nodes[stack[--sp]];
        if (*best >= 0 && box_entry(b, p, v, inv, hit->s) < 0)
            continue;
        t->boxes++;
        if (b->count > 0) {
            for (int i = b->start; i < b->start + b->count; i++)
                ask(t, A->sk[i], P, V, smin, best, hit);
            continue;
        }
        const real smax = *best >= 0 ? hit->s : (real)INFINITY;
        const real tl = box_entry(&A->nodes[b->first], p, v, inv, smax);
        const real tr = box_entry(&A->nodes[b->first + 1], p, v, inv, smax);
        if (tl >= 0 && tr >= 0) {
            stack[sp++] = tl <= tr ? b->first + 1 : b->first;
            stack[sp++] = tl <= tr ? b->first : b->first + 1;
        } else if (tl >= 0) {
            stack[sp++] = b->first;
        } else if (tr >= 0) {
            stack[sp++] = b->first + 1;
        }
    }
}

/* The nearest hit of P + s·V, s > smin, as rs_accel_nearest finds it, with
 * its tests and boxes counted: the object's index and *hit, or −1. */
static int nearest(cost_ctx *t, vec3 P, vec3 V, real smin, rs_hit *hit)
{
    const rs_accel *A = t->A;
    const real a = v3_dot(V, V);
    int best = -1;
    if (A->nnodes == 0 || a == 0 || !isfinite(a)) {
        /* every sphere in one pass, or (no line) every object in turn */
        for (int i = 0; i < A->nsph; i++)
            ask(t, A->sk[i], P, V, smin, &best, hit);
    } else {
        walk_nearest(t, P, V, smin, &best, hit);
    }
    for (int i = 0; i < A->nplane; i++)
        ask(t, A->pk[i], P, V, smin, &best, hit);
    for (int i = 0; i < A->nrest; i++)
        ask(t, A->rk[i], P, V, smin, &best, hit);
    if (best >= 0) {
        hit->object = best;
        hit->mat = &t->s->objects[best].mat;
    }
    return best;
}

/* 1 if object k blocks P + s·L, s in (RS_S_MIN, dist), counted. */
static int blocks(cost_ctx *t, int k, vec3 P, vec3 L, real dist)
{
    t->tests++;
    return rs_object_any_hit(&t->s->objects[k], P, L, dist, t->f);
}

/* 1 if something blocks the shadow ray, asked in rs_accel_blocked's order
 * (planes, other objects, then the spheres or the hierarchy's walk, whose
 * children go left first), stopping at the first blocker. */
static int blocked(cost_ctx *t, vec3 P, vec3 L, real dist)
{
    const rs_accel *A = t->A;
    for (int i = 0; i < A->nplane; i++)
        if (blocks(t, A->pk[i], P, L, dist))
            return 1;
    for (int i = 0; i < A->nrest; i++)
        if (blocks(t, A->rk[i], P, L, dist))
            return 1;
    const real a = v3_dot(L, L);
    if (A->nnodes == 0 || a == 0 || !isfinite(a)) {
        for (int i = 0; i < A->nsph; i++)
            if (blocks(t, A->sk[i], P, L, dist))
                return 1;
        return 0;
    }
    const real p[3] = {P.x, P.y, P.z}, v[3] = {L.x, L.y, L.z};
    real inv[3];
    for (int i = 0; i < 3; i++)
        inv[i] = v[i] != 0 ? 1 / v[i] : 0;
    int stack[STACK], sp = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        const rs_bvh_node *b = &A->nodes[stack[--sp]];
        if (box_entry(b, p, v, inv, dist) < 0)
            continue;
        t->boxes++;
        if (b->count > 0) {
            for (int i = b->start; i < b->start + b->count; i++)
                if (blocks(t, A->sk[i], P, L, dist))
                    return 1;
            continue;
        }
        stack[sp++] = b->first + 1;
        stack[sp++] = b->first;
    }
    return 0;
}

/* ---- one ray and what it casts ----------------------------------------------- */

/* The ray P + s·V at reflection depth dr and refraction depth dt, and the
 * rays its hit casts, counted as effects_path.h casts them. */
static void ray(cost_ctx *t, vec3 P, vec3 V, int dr, int dt, const rs_media *m)
{
    rs_hit h;
    const real smin = dr + dt == 0 ? RS_S_EYE : RS_S_MIN;
    if (nearest(t, P, V, smin, &h) < 0 || !(t->lit || t->reflect || t->refract))
        return;
    rs_surface sf;
    rs_surface_at(&sf, P, V, &h);
    const rs_effects *fx = &t->s->effects;
    if (t->lit && t->shadows)
        for (int j = 0; j < t->s->nlights; j++) {
            rs_light_geom g;
            if (!rs_light_at(&g, &sf, &t->s->lights[j]))
                continue;
            t->rays.shadow++;
            blocked(t, rs_ray_origin(&sf, g.L), g.L, g.dist);
        }
    if (t->reflect && h.mat->reflect > 0 && dr < fx->reflection_depth) {
        t->rays.reflection++;
        const vec3 R = rs_reflect(sf.D, sf.N);
        ray(t, rs_ray_origin(&sf, R), R, dr + 1, dt, m);
    }
    if (t->refract && h.mat->transmit > 0 && dt < fx->refraction_depth) {
        t->rays.refraction++;
        vec3 T;
        rs_media mi;
        real n1, n2;
        int tir;
        rs_transmit(&sf, h.mat->ior, m, &T, &mi, &n1, &n2, &tir);
        ray(t, rs_ray_origin(&sf, T), T, dr, dt + 1, &mi);
    }
}

static uint32_t saturated(unsigned long long n) { return n > UINT32_MAX ? UINT32_MAX : (uint32_t)n; }

/* ---- the frame --------------------------------------------------------------- */

/* Pixel (x, y), whose V the render aims as V: its samples and their rays,
 * into the map and its totals. */
static void pixel(cost_ctx *t, const rs_camera *c, vec3 V, int x, int y, int n, rs_cost_map *m)
{
    const rs_media air = {0, {0}};
    t->tests = t->boxes = 0;
    t->rays = (rs_ray_counts){0, 0, 0, 0};
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
            ray(t, c->d.Po, rs_fx_sample(c, V, i, j, n), 0, 0, &air);
    const size_t at = (size_t)y * (size_t)c->d.Tx + (size_t)x;
    const unsigned long long rays = (unsigned long long)n * (unsigned long long)n + t->rays.shadow +
                                    t->rays.reflection + t->rays.refraction;
    m->tests[at] = saturated(t->tests);
    m->boxes[at] = saturated(t->boxes);
    m->rays[at] = saturated(rays);
    t->tests_total += t->tests;
    t->boxes_total += t->boxes;
    t->rays_total.shadow += t->rays.shadow;
    t->rays_total.reflection += t->rays.reflection;
    t->rays_total.refraction += t->rays.refraction;
    t->lecture_tests += rays * (unsigned long long)t->s->nobjects;
}

#define ROWS 2           /* rows a thread takes at a time, as render.c */
#define THREADS_MAX 256  /* as render.c */

/* What the threads of one count share: each row is counted by one thread,
 * whole, so its pixels' counts are those of one thread's pass. */
typedef struct frame {
    const rs_camera *c;
    const vec3 *row_start; /* incremental stepping: V at the start of each row */
    int n;                 /* samples a side */
    rs_cost_map *m;
    atomic_int next;       /* the first row no thread has taken */
    atomic_int *rows_done;
    const atomic_int *cancel;
} frame;

typedef struct worker {
    frame *fr;
    cost_ctx t;
} worker;

/* Row y, its V aimed as render.c aims it: directly, or from the row's
 * start by the printed loop's additions (V = V + DXTF). */
static void row(cost_ctx *t, const frame *fr, int y)
{
    const rs_camera *c = fr->c;
    vec3 V = fr->row_start ? fr->row_start[y] : c->S, comp = {0, 0, 0};
    for (int x = 0; x < c->d.Tx; x++) {
        pixel(t, c, fr->row_start ? V : rs_camera_ray(c, x, y), x, y, fr->n, fr->m);
        if (fr->row_start)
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
        for (int y = y0; y < y1; y++)
            row(&w->t, fr, y);
        if (fr->rows_done)
            atomic_fetch_add(fr->rows_done, y1 - y0);
    }
    return 0;
}

rs_status rs_cost_frame_with(const rs_scene *s, const rs_camera *c, rs_formula f, rs_cost_map *m,
                            const rs_cost_opts *o)
{
    memset(m, 0, sizeof *m);
    rs_accel own;
    const rs_accel *A = s->accel;
    if (!A || !rs_accel_fits(A, s)) {
        /* a scene put together by hand: laid out as the render lays it out */
        if (rs_accel_build(&own, s) != RS_OK)
            return RS_ERR_NOMEM;
        A = &own;
    }
    const int Tx = c->d.Tx, Ty = c->d.Ty;
    const size_t np = (size_t)Tx * (size_t)Ty;
    const int incremental = c->reading.stepping != RS_STEPPING_DIRECT;
    vec3 *starts = incremental ? rs_render_row_starts(c) : NULL;
    m->tests = calloc(np, sizeof *m->tests);
    m->boxes = calloc(np, sizeof *m->boxes);
    m->rays = calloc(np, sizeof *m->rays);
    rs_status st = RS_ERR_NOMEM;
    if (!m->tests || !m->boxes || !m->rays || (incremental && !starts))
        goto out;
    const rs_effects *fx = &s->effects;
    /* a flat or only antialiased scene casts primary rays alone, as render.c */
    const int traced = !rs_effects_flat(fx) && rs_fx_tracer(fx) != NULL;
    cost_ctx t = {.s = s, .A = A, .f = f};
    if (traced) {
        t.lit = rs_effects_lit(fx);
        t.shadows = (fx->on & RS_FX_SHADOWS) != 0;
        t.reflect = (fx->on & RS_FX_REFLECTION) != 0;
        t.refract = (fx->on & RS_FX_REFRACTION) != 0;
    }
    const int n = rs_effects_flat(fx) ? 1 : rs_fx_samples(fx);
    m->Tx = Tx;
    m->Ty = Ty;
    m->N = s->nobjects;
    m->bvh = A->nnodes > 0;
    m->samples = n * n;
    frame fr = {.c = c, .row_start = starts, .n = n, .m = m};
    atomic_init(&fr.next, 0);
    fr.rows_done = o ? o->rows_done : NULL;
    fr.cancel = o ? o->cancel : NULL;
    /* as many threads as the render would take for this frame */
    const int threads = rs_render_threads(o && o->threads > 1 ? o->threads : 1, c, n, 0);
    worker ws[THREADS_MAX];
    void *arg[THREADS_MAX];
    for (int i = 0; i < threads; i++) {
        ws[i].fr = &fr;
        ws[i].t = t;
        arg[i] = &ws[i];
    }
    /* a thread that cannot start leaves its rows to the others, its sums 0 */
    (void)rs_pool_run(work, arg, threads);
    if (fr.cancel && atomic_load(fr.cancel)) {
        st = RS_ERR_STOPPED;
        goto out;
    }
    for (int i = 0; i < threads; i++) {
        m->tests_total += ws[i].t.tests_total;
        m->boxes_total += ws[i].t.boxes_total;
        m->lecture_tests += ws[i].t.lecture_tests;
        m->rays_total.shadow += ws[i].t.rays_total.shadow;
        m->rays_total.reflection += ws[i].t.rays_total.reflection;
        m->rays_total.refraction += ws[i].t.rays_total.refraction;
    }
    m->rays_total.primary = (unsigned long long)np * (unsigned long long)m->samples;
    m->lecture_primary = m->rays_total.primary;
    st = RS_OK;
out:
    if (st != RS_OK) {
        rs_cost_map_free(m);
        memset(m, 0, sizeof *m);
    }
    free(starts);
    if (A == &own)
        rs_accel_free(&own);
    return st;
}

rs_status rs_cost_frame(const rs_scene *s, const rs_camera *c, rs_formula f, rs_cost_map *m)
{
    return rs_cost_frame_with(s, c, f, m, NULL);
}
