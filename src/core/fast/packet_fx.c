/*
 * packet_fx.c — core/fast: a row drawn with its effects in packets
 * (packet_fx.h): the row's ray tree, traced a generation at a time, RS_PW
 * rays side by side, then summed from its leaves to the pixels.
 *
 * What each ray does at its hit is the tracer's (effects_path.h) in lanes
 * (packet_shade.c, packet_fx_hit.c): its colour, and the directions and
 * origins of the mirror and refracted rays it may cast. Which it casts,
 * and the media a refracted ray travels in (rs_transmit's stack of
 * indices), is decided here ray by ray, as are the hits on kinds other
 * than spheres, planes and boxes (rs_object_intersect_from).
 */
#include "packet_fx.h"

#include <stdlib.h>
#include <string.h>

#include "core/render.h"
#include "core/shade.h"

#define W RS_PW

int rs_packet_fx_serves(const rs_scene *s, const rs_accel *A, const rs_camera *c, rs_formula f)
{
#if defined(RS_REAL_LONG) || defined(RS_REAL_QUAD)
    (void)s, (void)A, (void)c, (void)f;
    return 0;
#else
    (void)c;
    return f == RS_FORMULA_STABLE && A->nnodes == 0 && A->nsph < RS_BVH_MIN &&
           rs_fx_tracer(&s->effects) != NULL;
#endif
}

rs_status rs_packet_fx_prepare(rs_packet_fx *X, const rs_packet_frame *F)
{
    memset(X, 0, sizeof *X);
    const rs_effects *fx = &F->s->effects;
    X->F = F;
    X->model = fx->on & RS_FX_PHONG ? 2 : fx->on & RS_FX_LAMBERT ? 1 : 0;
    X->shadows = (fx->on & RS_FX_SHADOWS) != 0;
    X->rdepth = fx->on & RS_FX_REFLECTION ? fx->reflection_depth : 0;
    X->tdepth = fx->on & RS_FX_REFRACTION ? fx->refraction_depth : 0;
    X->N = rs_fx_samples(fx);
    X->shade = rs_packet_fx_shader(X->model, X->shadows);
    X->all = malloc(((size_t)F->nsph + 1) * sizeof *X->all);
    if (!X->all)
        return RS_ERR_NOMEM;
    for (int i = 0; i < F->nsph; i++)
        X->all[i] = i;
    X->block = X->all;
    return RS_OK;
}

void rs_packet_fx_release(rs_packet_fx *X)
{
    free(X->block);
    memset(X, 0, sizeof *X);
}

/* A row's rays, in the order they are traced, and what each brings back. */
typedef struct rs_fx_tree {
    int n, cap;
    real *px, *py, *pz, *vx, *vy, *vz;
    int *dr, *dt;    /* mirror and refracted rays on the path so far */
    int *m;          /* the media it travels in: an index into media */
    int *up;         /* staged rays: the ray that cast it */
    real *cr, *cg, *cb; /* its colour: at its hit, then with what it cast */
    int *kr, *kt;    /* the mirror and the refracted ray it cast, or −1 */
    real *wr, *wt;   /* their shares, the material's reflect and transmit */
    int nm, mcap;
    rs_media *media;
} tree;

static void tree_free(tree *t)
{
    void *p[] = {t->px, t->py, t->pz, t->vx, t->vy, t->vz, t->dr, t->dt, t->m, t->up,
                 t->cr, t->cg, t->cb, t->kr, t->kt, t->wr, t->wt, t->media};
    for (size_t i = 0; i < sizeof p / sizeof *p; i++)
        free(p[i]);
}

void rs_fx_scratch_free(rs_fx_scratch *sc)
{
    tree *p[] = {sc->t, sc->st};
    for (int i = 0; i < 2; i++)
        if (p[i]) {
            tree_free(p[i]);
            free(p[i]);
        }
    free(sc->lin);
    memset(sc, 0, sizeof *sc);
}


/* Room for n more rays past the cap: the arrays grown; 0 if memory runs out. */
static int grow(tree *t, int n)
{
    int cap = t->cap ? t->cap : 256;
    while (cap < t->n + n)
        cap *= 2;
    real **r[] = {&t->px, &t->py, &t->pz, &t->vx, &t->vy, &t->vz, &t->cr, &t->cg, &t->cb,
                  &t->wr, &t->wt};
    int **k[] = {&t->dr, &t->dt, &t->m, &t->up, &t->kr, &t->kt};
    for (size_t i = 0; i < sizeof r / sizeof *r; i++) {
        real *p = realloc(*r[i], (size_t)cap * sizeof *p);
        if (!p)
            return 0;
        *r[i] = p;
    }
    for (size_t i = 0; i < sizeof k / sizeof *k; i++) {
        int *p = realloc(*k[i], (size_t)cap * sizeof *p);
        if (!p)
            return 0;
        *k[i] = p;
    }
    t->cap = cap;
    return 1;
}

/* Room for n more rays; 0 if memory runs out. */
static inline int room(tree *t, int n)
{
    return t->n + n <= t->cap || grow(t, n);
}

/* Appends the ray P + s·V; its index, or −1 if memory runs out. */
static inline int push(tree *t, vec3 P, vec3 V, int dr, int dt, int m, int up)
{
    if (!room(t, 1))
        return -1;
    const int i = t->n++;
    t->px[i] = P.x;
    t->py[i] = P.y;
    t->pz[i] = P.z;
    t->vx[i] = V.x;
    t->vy[i] = V.y;
    t->vz[i] = V.z;
    t->dr[i] = dr;
    t->dt[i] = dt;
    t->m[i] = m;
    t->up[i] = up;
    t->kr[i] = t->kt[i] = -1;
    return i;
}

/* A new media entry; its index, or −1. */
static int push_media(tree *t, const rs_media *m)
{
    if (t->nm == t->mcap) {
        const int cap = t->mcap ? 2 * t->mcap : 64;
        rs_media *p = realloc(t->media, (size_t)cap * sizeof *p);
        if (!p)
            return -1;
        t->media = p;
        t->mcap = cap;
    }
    t->media[t->nm] = *m;
    return t->nm++;
}

/* Lane l's nearest hit becomes object k's, h, with its record. */
static void take(rs_fx_lanes *q, int l, int k, const rs_hit *h)
{
    q->best[l] = k;
    q->bs[l] = h->s;
    q->rec[l] = 1;
    q->x[l] = h->point.x;
    q->y[l] = h->point.y;
    q->z[l] = h->point.z;
    q->nx[l] = h->normal.x;
    q->ny[l] = h->normal.y;
    q->nz[l] = h->normal.z;
    q->err[l] = h->err;
    q->recs = 1;
}

/* The nearest hits of a packet's lanes among the kinds that are neither
 * spheres nor planes, kept by accel.c's rule: boxes in lanes, the others
 * by their own routines, a ray at a time; a lane's hit on one records its
 * point and normal. */
static void rest_hits(const rs_packet_frame *F, rs_fx_lanes *q, real smin)
{
    const rs_accel *A = F->A;
    for (int i = 0; i < A->nrest; i++) {
        const int k = A->rk[i];
        const rs_object *o = &F->s->objects[k];
        if (o->kind == RS_BOX) {
            rs_packet_fx_box(o, k, smin, q);
            continue;
        }
        for (int l = 0; l < q->n; l++) {
            rs_hit h;
            if (!rs_object_intersect_from(o, k, v3(q->p.px[l], q->p.py[l], q->p.pz[l]),
                                          v3(q->p.vx[l], q->p.vy[l], q->p.vz[l]), smin,
                                          RS_FORMULA_STABLE, &h, NULL))
                continue;
            if (q->best[l] < 0 || h.s < q->bs[l] || (h.s == q->bs[l] && k < q->best[l]))
                take(q, l, k, &h);
        }
    }
}

/* Every lane by rs_accel_nearest, for a packet the lanes leave to it. */
static void scalar_hits(const rs_packet_frame *F, rs_fx_lanes *q, real smin)
{
    for (int l = 0; l < W; l++) {
        rs_hit h;
        q->best[l] = rs_accel_nearest(F->A, F->s, v3(q->p.px[l], q->p.py[l], q->p.pz[l]),
                                      v3(q->p.vx[l], q->p.vy[l], q->p.vz[l]), smin,
                                      RS_FORMULA_STABLE, &h);
        q->bs[l] = 0;
        if (q->best[l] >= 0)
            take(q, l, q->best[l], &h);
    }
}

/* Rays [i0, i0 + q->n) of t, shaded: their colours, and the rays they
 * cast (mirror rays appended to t, refracted ones to st). 0 if memory
 * runs out. */
static int shade_packet(const rs_packet_fx *X, tree *t, tree *st, int i0, rs_fx_lanes *q,
                        int primary, rs_ray_counts *counts)
{
    const rs_packet_frame *F = X->F;
    const rs_scene *s = F->s;
    const int n = q->n;
    /* a whole packet by copies of known size; a short one's lanes past its
     * end repeat its last ray */
    real *const to[6] = {q->p.px, q->p.py, q->p.pz, q->p.vx, q->p.vy, q->p.vz};
    const real *const from[6] = {t->px, t->py, t->pz, t->vx, t->vy, t->vz};
    for (int c = 0; c < 6; c++) {
        if (n == W) {
            memcpy(to[c], from[c] + i0, sizeof q->p.px);
            continue;
        }
        for (int l = 0; l < W; l++)
            to[c][l] = from[c][i0 + (l < n ? l : n - 1)];
    }
    memset(q->rec, 0, sizeof q->rec);
    q->recs = 0;
    /* a ray from the observer (no bounce yet) leaves no surface */
    const real smin = primary ? RS_S_EYE : RS_S_MIN;
    const int lanes = primary ? rs_packet_nearest(F, &q->p, X->all, F->nsph, q->best, q->bs)
                              : rs_packet_fx_nearest(F, q);
    if (!lanes)
        scalar_hits(F, q, smin);
    else if (F->A->nrest)
        rest_hits(F, q, smin);
    X->shade(X, q, primary, &counts->shadow);
    /* the refracted rays' indices on either side (rs_transmit): entering,
     * from the medium here into the object's; leaving, back to the one
     * around it; then their directions and origins in the lanes */
    real n1[W], n2[W], tx[W], ty[W], tz[W], ox[W], oy[W], oz[W];
    rs_lane_bool tir[W];
    int glass[W], some = 0;
    for (int l = 0; l < W; l++) {
        const int k = q->best[l], i = i0 + l;
        const rs_material *mat = k >= 0 ? &s->objects[k].mat : NULL;
        glass[l] = l < n && mat && mat->transmit > 0 && t->dt[i] < X->tdepth;
        n1[l] = n2[l] = 1;
        if (!glass[l])
            continue;
        some = 1;
        const rs_media *in = &t->media[t->m[i]];
        if (!q->inside[l]) {
            n1[l] = rs_media_here(in);
            n2[l] = mat->ior;
        } else {
            n1[l] = mat->ior;
            n2[l] = in->n > 1 ? in->ior[in->n - 2] : 1;
        }
    }
    if (some)
        rs_packet_fx_refract(q, n1, n2, tx, ty, tz, ox, oy, oz, tir);
    for (int l = 0; l < n; l++) {
        const int i = i0 + l;
        t->cr[i] = q->r[l];
        t->cg[i] = q->g[l];
        t->cb[i] = q->b[l];
        const int k = q->best[l];
        if (k < 0)
            continue;
        const rs_material *mat = &s->objects[k].mat;
        const int dr = t->dr[i], dt = t->dt[i];
        /* R = V − 2(V·N)N, from objects that reflect, while the path has room:
         * its direction and origin formed in the lanes (rs_reflect, rs_ray_origin) */
        if (mat->reflect > 0 && dr < X->rdepth) {
            counts->reflection++;
            const int c = push(t, v3(q->ox[l], q->oy[l], q->oz[l]), v3(q->rx[l], q->ry[l], q->rz[l]),
                               dr + 1, dt, t->m[i], i);
            if (c < 0)
                return 0;
            t->kr[i] = c;
            t->wr[i] = mat->reflect;
        }
        /* Snell's law, or the mirror ray on total internal reflection, which
         * stays in the media it met */
        if (glass[l]) {
            counts->refraction++;
            int m = t->m[i];
            if (!tir[l]) {
                rs_media mi = t->media[m];
                if (!q->inside[l] && mi.n < RS_MEDIA_MAX)
                    mi.ior[mi.n++] = mat->ior;
                else if (q->inside[l] && mi.n > 0)
                    mi.n--;
                m = push_media(t, &mi);
            }
            if (m < 0 || push(st, v3(ox[l], oy[l], oz[l]), v3(tx[l], ty[l], tz[l]), dr, dt + 1, m, i) < 0)
                return 0;
            t->wt[i] = mat->transmit;
        }
    }
    return 1;
}

/* The row's primary rays: every sample of every pixel, in the order the
 * tracer's loop casts them (render.c, effects_row). */
static int primaries(const rs_packet_fx *X, tree *t, int y, vec3 V0)
{
    const rs_camera *c = X->F->c;
    const int Tx = c->d.Tx, N = X->N, incremental = c->reading.stepping != RS_STEPPING_DIRECT;
    if (!room(t, Tx * N * N))
        return 0;
    vec3 V = V0, comp = {0, 0, 0};
    for (int x = 0; x < Tx; x++) {
        if (!incremental)
            V = rs_camera_ray(c, x, y);
        for (int j = 0; j < N; j++)
            for (int i = 0; i < N; i++)
                push(t, c->d.Po, rs_fx_sample(c, V, i, j, N), 0, 0, 0, -1);
        if (incremental)
            V = rs_camera_step(c, V, &comp);
    }
    return 1;
}

rs_status rs_packet_fx_row_linear(const rs_packet_fx *X, rs_fx_scratch *sc, int y, vec3 V0,
                                  real *r, real *g, real *b, rs_ray_counts *total)
{
    /* counted here, and added only for a row drawn whole */
    rs_ray_counts n = {0, 0, 0, 0}, *counts = &n;
    const rs_packet_frame *F = X->F;
    const int Tx = F->c->d.Tx, N = X->N;
    if (!sc->t && !(sc->t = calloc(1, sizeof *sc->t)))
        return RS_ERR_NOMEM;
    if (!sc->st && !(sc->st = calloc(1, sizeof *sc->st)))
        return RS_ERR_NOMEM;
    tree *t = sc->t, *st = sc->st;
    t->n = t->nm = st->n = st->nm = 0;
    const rs_media air = {0, {0}};
    if (push_media(t, &air) < 0 || !primaries(X, t, y, V0))
        return RS_ERR_NOMEM;
    /* a generation at a time: its packets, then the refracted rays it cast
     * after its mirror rays, so that each packet holds rays of one kind */
    rs_fx_lanes q;
    for (int g0 = 0, g1 = t->n, primary = 1; g0 < g1; g0 = g1, g1 = t->n, primary = 0) {
        for (int i0 = g0; i0 < g1; i0 += W) {
            q.n = g1 - i0 < W ? g1 - i0 : W;
            if (!shade_packet(X, t, st, i0, &q, primary, counts))
                return RS_ERR_NOMEM;
        }
        if (!room(t, st->n))
            return RS_ERR_NOMEM;
        for (int k = 0; k < st->n; k++) {
            const int i = push(t, v3(st->px[k], st->py[k], st->pz[k]), v3(st->vx[k], st->vy[k], st->vz[k]),
                               st->dr[k], st->dt[k], st->m[k], st->up[k]);
            t->kt[st->up[k]] = i;
        }
        st->n = 0;
    }
    /* the colours up the tree, each ray's children cast after it: c + mirror·reflect,
     * then + refracted·transmit, as the tracer adds them on its way back */
    for (int i = t->n - 1; i >= 0; i--) {
        rs_color c = {t->cr[i], t->cg[i], t->cb[i]};
        if (t->kr[i] >= 0)
            c = rs_rgb_add(c, rs_rgb_scale((rs_color){t->cr[t->kr[i]], t->cg[t->kr[i]], t->cb[t->kr[i]]},
                                           t->wr[i]));
        if (t->kt[i] >= 0)
            c = rs_rgb_add(c, rs_rgb_scale((rs_color){t->cr[t->kt[i]], t->cg[t->kt[i]], t->cb[t->kt[i]]},
                                           t->wt[i]));
        t->cr[i] = c.r;
        t->cg[i] = c.g;
        t->cb[i] = c.b;
    }
    /* each pixel: its one sample as it is, or the mean of its N × N */
    const int NN = N * N;
    const real inv = 1 / (real)NN;
    for (int x = 0; x < Tx; x++) {
        if (NN == 1) {
            r[x] = t->cr[x];
            g[x] = t->cg[x];
            b[x] = t->cb[x];
            continue;
        }
        rs_color sum = {0, 0, 0};
        for (int k = 0; k < NN; k++)
            sum = rs_rgb_add(sum, (rs_color){t->cr[x * NN + k], t->cg[x * NN + k], t->cb[x * NN + k]});
        sum = rs_rgb_scale(sum, inv);
        r[x] = sum.r;
        g[x] = sum.g;
        b[x] = sum.b;
    }
    total->shadow += n.shadow;
    total->reflection += n.reflection;
    total->refraction += n.refraction;
    return RS_OK;
}

rs_status rs_packet_fx_row(const rs_packet_fx *X, rs_fx_scratch *sc, int y, vec3 V0,
                           uint32_t *px, rs_ray_counts *counts)
{
    const int Tx = X->F->c->d.Tx;
    if (sc->nlin < Tx) {
        real *p = realloc(sc->lin, 3 * (size_t)Tx * sizeof *p);
        if (!p)
            return RS_ERR_NOMEM;
        sc->lin = p;
        sc->nlin = Tx;
    }
    real *r = sc->lin, *g = r + Tx, *b = g + Tx;
    const rs_status st = rs_packet_fx_row_linear(X, sc, y, V0, r, g, b, counts);
    if (st != RS_OK)
        return st;
    /* packed a packet at a time, the last one's lanes past the row repeating its end */
    for (int x0 = 0; x0 < Tx; x0 += W) {
        const int m = Tx - x0 < W ? Tx - x0 : W;
        real pr[W], pg[W], pb[W];
        for (int l = 0; l < W; l++) {
            const int x = x0 + (l < m ? l : m - 1);
            pr[l] = r[x];
            pg[l] = g[x];
            pb[l] = b[x];
        }
        uint32_t out[W];
        rs_packet_pack(X->F->A, pr, pg, pb, out);
        memcpy(px + x0, out, (size_t)m * sizeof *out);
    }
    return RS_OK;
}
