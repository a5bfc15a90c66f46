/*
 * packet.c — core/fast: a row of the frame drawn RS_PW pixels at a time
 * (packet.h), and what the lanes read, laid out once per frame.
 *
 * The rays of a packet are aimed exactly as the lecture's loop aims them
 * (V = V + DXTF in order under the incremental steppings, rs_camera_ray
 * under direct stepping); only then are they traced side by side.
 */
#include "packet.h"

#include <stdlib.h>
#include <string.h>

#include "core/render.h"
#include "core/shade.h"
#include "core/solve.h"

#define W RS_PW

int rs_packet_serves(const rs_scene *s, const rs_accel *A, const rs_camera *c, rs_formula f)
{
#if defined(RS_REAL_LONG) || defined(RS_REAL_QUAD)
    /* no vector unit holds these: the per-ray engine is as quick */
    (void)s, (void)A, (void)c, (void)f;
    return 0;
#else
    (void)c;
    const rs_effects *fx = &s->effects;
    const int lambert = (fx->on & ~(unsigned)RS_FX_SHADOWS) == RS_FX_LAMBERT;
    /* fewer spheres than a hierarchy is built for: a row lists them on the stack */
    return f == RS_FORMULA_STABLE && A->nnodes == 0 && A->nsph < RS_BVH_MIN && A->nrest == 0 &&
           fx->antialias <= 1 && (fx->on == 0 || lambert);
#endif
}

/* Carves n elements of size sz at offset *at of base (the offset kept aligned
 * for vectors). base NULL only counts: the offset is a number, never a
 * pointer past NULL, which C leaves undefined. */
static void *carve(char *base, size_t *at, size_t n, size_t sz)
{
    void *p = base ? base + *at : NULL;
    *at += (n * sz + 63) & ~(size_t)63;
    return p;
}

/* The frame's arrays, carved from one block of the bytes it returns (base
 * NULL: just count them). */
static size_t layout(rs_packet_frame *F, char *base, int ns, int np, int no, int nl)
{
    size_t at = 0;
    const size_t S = (size_t)ns + 1, P = (size_t)np + 1, O = (size_t)no + 1, L = (size_t)nl + 1;
    F->sk = carve(base, &at, S, sizeof(int));
    real **sr[] = {&F->cx, &F->cy, &F->cz, &F->r, &F->r2, &F->fx, &F->fy, &F->fz, &F->ff,
                   &F->c0, &F->ffr, &F->kmiss, &F->lo[0], &F->lo[1], &F->lo[2], &F->hi[0], &F->hi[1],
                   &F->hi[2]};
    for (size_t i = 0; i < sizeof sr / sizeof *sr; i++)
        *sr[i] = carve(base, &at, S, sizeof(real));
    F->pk = carve(base, &at, P, sizeof(int));
    real **pr[] = {&F->qx, &F->qy, &F->qz, &F->nx, &F->ny, &F->nz, &F->bq};
    for (size_t i = 0; i < sizeof pr / sizeof *pr; i++)
        *pr[i] = carve(base, &at, P, sizeof(real));
    F->sphere = carve(base, &at, O, sizeof(int));
    F->checker = carve(base, &at, O, sizeof(int));
    F->packed = carve(base, &at, 2 * O, sizeof(uint32_t));
    real **orr[] = {&F->ox, &F->oy, &F->oz, &F->square, &F->per_square, &F->diffuse};
    for (size_t i = 0; i < sizeof orr / sizeof *orr; i++)
        *orr[i] = carve(base, &at, O, sizeof(real));
    real **al[] = {&F->alr, &F->alg, &F->alb};
    for (size_t i = 0; i < sizeof al / sizeof *al; i++)
        *al[i] = carve(base, &at, 2 * O, sizeof(real));
    real **lr[] = {&F->lpx, &F->lpy, &F->lpz, &F->lr, &F->lg, &F->lb};
    for (size_t i = 0; i < sizeof lr / sizeof *lr; i++)
        *lr[i] = carve(base, &at, L, sizeof(real));
    return at;
}

/* 1 if S is 2ⁿ for some whole n (halving and doubling are exact). */
static int power_of_two(real S)
{
    if (!(S > 0) || !isfinite(S))
        return 0;
    while (S >= 2)
        S /= 2;
    while (S < 1)
        S *= 2;
    return S == 1;
}

rs_status rs_packet_prepare(rs_packet_frame *F, const rs_scene *s, const rs_accel *A,
                            const rs_camera *c)
{
    memset(F, 0, sizeof *F);
    rs_packet_frame count;
    const size_t bytes = layout(&count, NULL, A->nsph, A->nplane, s->nobjects, s->nlights);
    /* 64 bytes more, to start the arrays on a vector's boundary */
    char *block = calloc(1, bytes + 64);
    if (!block)
        return RS_ERR_NOMEM;
    F->block = block;
    layout(F, block + (64 - (uintptr_t)block % 64) % 64, A->nsph, A->nplane, s->nobjects,
           s->nlights);
    F->s = s;
    F->A = A;
    F->c = c;
    F->lit = rs_effects_lit(&s->effects);
    F->shadows = (s->effects.on & RS_FX_SHADOWS) != 0;
    F->nsph = A->nsph;
    F->nplane = A->nplane;
    F->nlights = s->nlights;
    const vec3 Po = c->d.Po;
    for (int i = 0; i < A->nsph; i++) {
        const rs_object *o = &s->objects[A->sk[i]];
        const vec3 C = o->u.sphere.center, f = v3_sub(Po, C);
        const real r = o->u.sphere.radius;
        F->sk[i] = A->sk[i];
        F->cx[i] = C.x;
        F->cy[i] = C.y;
        F->cz[i] = C.z;
        F->r[i] = r;
        F->r2[i] = A->r2[i];
        F->fx[i] = f.x;
        F->fy[i] = f.y;
        F->fz[i] = f.z;
        F->ff[i] = f.x * f.x + f.y * f.y + f.z * f.z;
        F->ffr[i] = F->ff[i] - F->r2[i];
        F->kmiss[i] = F->ffr[i] - 512 * RS_REAL_EPS * (F->ff[i] + F->r2[i]);
        /* sphere.c's c = f·f − r², compensated, for rays from Po */
        const real fa[4] = {f.x, f.y, f.z, r}, fb[4] = {f.x, f.y, f.z, -r};
        F->c0[i] = rs_dot2(fa, fb, 4);
        /* rs_object_any_hit's box: the sphere's bounds, widened */
        const vec3 rv = v3(r, r, r);
        vec3 lo = v3_sub(C, rv), hi = v3_add(C, rv);
        const vec3 pad = v3_scale(v3(1, 1, 1), 64 * RS_REAL_EPS *
                                                   (r_fabs(lo.x) + r_fabs(lo.y) + r_fabs(lo.z) +
                                                    r_fabs(hi.x) + r_fabs(hi.y) + r_fabs(hi.z) + 1));
        lo = v3_sub(lo, pad);
        hi = v3_add(hi, pad);
        F->lo[0][i] = lo.x;
        F->lo[1][i] = lo.y;
        F->lo[2][i] = lo.z;
        F->hi[0][i] = hi.x;
        F->hi[1][i] = hi.y;
        F->hi[2][i] = hi.z;
    }
    for (int i = 0; i < A->nplane; i++) {
        const rs_object *o = &s->objects[A->pk[i]];
        const vec3 Q = o->u.plane.point, N = o->u.plane.normal;
        F->pk[i] = A->pk[i];
        F->qx[i] = Q.x;
        F->qy[i] = Q.y;
        F->qz[i] = Q.z;
        F->nx[i] = N.x;
        F->ny[i] = N.y;
        F->nz[i] = N.z;
        F->bq[i] = v3_dot(N, v3_sub(Po, Q));
    }
    /* entry 0: a miss, with numbers that keep its lanes' arithmetic quiet */
    F->square[0] = F->per_square[0] = 1;
    F->checkers = RS_CHECKERS_NONE;
    for (int k = 0; k < s->nobjects; k++) {
        const rs_object *o = &s->objects[k];
        const int j = k + 1;
        F->sphere[j] = o->kind == RS_SPHERE;
        const vec3 q = o->kind == RS_SPHERE ? o->u.sphere.center : o->u.plane.normal;
        F->ox[j] = q.x;
        F->oy[j] = q.y;
        F->oz[j] = q.z;
        F->checker[j] = o->checker != 0;
        F->square[j] = o->checker ? o->square : 1;
        F->per_square[j] = 1 / F->square[j];
        if (o->checker)
            F->checkers = power_of_two(o->square) && F->checkers != RS_CHECKERS_ANY
                              ? RS_CHECKERS_POW2
                              : RS_CHECKERS_ANY;
        F->diffuse[j] = o->mat.diffuse;
        F->packed[2 * j] = rs_color_pack(o->color);
        F->packed[2 * j + 1] = rs_color_pack(o->color2);
        const rs_color a = rs_color_linear(o->color), b = rs_color_linear(o->color2);
        F->alr[2 * j] = a.r;
        F->alg[2 * j] = a.g;
        F->alb[2 * j] = a.b;
        F->alr[2 * j + 1] = b.r;
        F->alg[2 * j + 1] = b.g;
        F->alb[2 * j + 1] = b.b;
    }
    for (int i = 0; i < s->nlights; i++) {
        const rs_color lc = rs_color_linear(s->lights[i].color);
        F->lpx[i] = s->lights[i].position.x;
        F->lpy[i] = s->lights[i].position.y;
        F->lpz[i] = s->lights[i].position.z;
        F->lr[i] = lc.r;
        F->lg[i] = lc.g;
        F->lb[i] = lc.b;
    }
    F->ambient = s->effects.ambient;
    F->po_scale = rs_max3(Po.x, Po.y, Po.z);
    const rs_color bg = rs_color_linear(s->background);
    F->bgr = bg.r;
    F->bgg = bg.g;
    F->bgb = bg.b;
    F->background = rs_color_pack(s->background);
    F->lit_background = rs_accel_pack_linear(A, bg);
    return RS_OK;
}

void rs_packet_release(rs_packet_frame *F)
{
    free(F->block);
    memset(F, 0, sizeof *F);
}

static real norm1(vec3 a)
{
    return r_fabs(a.x) + r_fabs(a.y) + r_fabs(a.z);
}

/* A row's rays lie in the plane through Po spanned by S and DXTF, but for
 * their rounding: each component of a computed V is off S + x·DXTF by at
 * most 2ε(|S|₁ + Tx|DXTF|₁) under direct stepping, and by Tx times that
 * after Tx sums (Kahan's compensation only makes it less). So a ray's
 * direction leaves the plane by an angle θ ≤ that, times √3 < 2, over the
 * least |V| of the row. Where a ray meets a sphere it is within |f| + r of
 * Po, hence within (|f| + r)·θ of the plane, and the sphere's centre C is
 * within r of it: a sphere with dist(C, plane) > r + 2(|f| + r)·θ is met by
 * no ray of the row. The distance is computed as |n·f|/|n|, n = S × DXTF,
 * within 64ε·|S||DXTF|/|n|·|f| of its value, which the margin adds. */
int rs_packet_row_spheres(const rs_packet_frame *F, vec3 S, int incremental, int *list)
{
    const rs_camera *c = F->c;
    const vec3 D = c->DXTF;
    const real Tx = (real)c->d.Tx;
    const vec3 n = v3_cross(S, D);
    const real nl = v3_len(n), sl = v3_len(S), dl = v3_len(D);
    /* the least |S + x·DXTF| for x in [0, Tx]: from Po to the row's segment */
    real x = -v3_dot(S, D) / v3_dot(D, D);
    x = x > 0 ? (x < Tx ? x : Tx) : 0;
    const real vmin = v3_len(v3_add(S, v3_scale(D, x)));
    const real off = 2 * (incremental ? Tx + 1 : 1) * RS_REAL_EPS * (norm1(S) + Tx * norm1(D));
    const real theta = 2 * off / (vmin - off) + 64 * RS_REAL_EPS * sl * dl / nl;
    int k = 0;
    if (!(vmin > 2 * off) || !(theta < (real)1e-3) || !(nl > 0)) {
        /* a degenerate or far-from-ordinary row: ask every sphere */
        for (int i = 0; i < F->nsph; i++)
            list[k++] = i;
        return k;
    }
    for (int i = 0; i < F->nsph; i++) {
        const real fl = r_sqrt(F->ff[i]), r = F->r[i];
        const real h = r_fabs(n.x * F->fx[i] + n.y * F->fy[i] + n.z * F->fz[i]) / nl;
        if (!(h > r + 2 * (fl + r) * theta))
            list[k++] = i;
    }
    return k;
}

/* Cloned for the vector widths too: its lane loops (the rays of direct
 * stepping, the test for a packet of sky) are vectorised like the others. */
RS_PACKET_CLONES
void rs_packet_row(const rs_packet_frame *F, int y, vec3 V0, uint32_t *px,
                   unsigned long long *shadow_rays)
{
    const rs_camera *c = F->c;
    const int Tx = c->d.Tx, incremental = c->reading.stepping != RS_STEPPING_DIRECT;
    const vec3 Po = c->d.Po;
    const vec3 S = rs_camera_row_start(c, y), D = c->DXTF;
    vec3 V = V0, comp = {0, 0, 0};
    unsigned long long cast = 0; /* shadow rays, added to *shadow_rays once, at the row's end */
    /* the spheres this row's rays can meet: a sphere above or below the
     * row is asked by none of its packets */
    int sph[RS_BVH_MIN];
    const int nsph = rs_packet_row_spheres(F, incremental ? V0 : S, incremental, sph);
    rs_packet p;
    for (int l = 0; l < W; l++) {
        p.px[l] = Po.x;
        p.py[l] = Po.y;
        p.pz[l] = Po.z;
    }
    for (int x0 = 0; x0 < Tx; x0 += W) {
        const int n = Tx - x0 < W ? Tx - x0 : W;
        /* the lecture's rays for pixels x0 .. x0 + n − 1, in scan order */
        if (incremental) {
            for (int l = 0; l < n; l++) {
                p.vx[l] = V.x;
                p.vy[l] = V.y;
                p.vz[l] = V.z;
                /* V = V + DXTF: one point to the right (Kahan-compensated under kahan) */
                V = rs_camera_step(c, V, &comp);
            }
        } else {
            /* rs_camera_ray: the row's start + x·DXTF */
            for (int l = 0; l < n; l++) {
                const real x = (real)(x0 + l);
                p.vx[l] = S.x + D.x * x;
                p.vy[l] = S.y + D.y * x;
                p.vz[l] = S.z + D.z * x;
            }
        }
        /* lanes past the row's end repeat its last ray; their answers are not kept */
        for (int l = n; l < W; l++) {
            p.vx[l] = p.vx[n - 1];
            p.vy[l] = p.vy[n - 1];
            p.vz[l] = p.vz[n - 1];
        }
        real bs[W];
        int best[W];
        if (!rs_packet_nearest(F, &p, sph, nsph, best, bs)) {
            for (int l = 0; l < W; l++) {
                rs_hit h;
                best[l] = rs_accel_nearest(F->A, F->s, Po, v3(p.vx[l], p.vy[l], p.vz[l]),
                                           RS_S_EYE, RS_FORMULA_STABLE, &h);
                bs[l] = best[l] >= 0 ? h.s : 0;
            }
        }
        uint32_t out[W];
        int sky = 1;
        for (int l = 0; l < W; l++)
            sky &= best[l] < 0;
        if (sky) {
            /* every ray missed: the background, as each would have packed it */
            for (int l = 0; l < W; l++)
                out[l] = F->lit ? F->lit_background : F->background;
        } else if (F->lit) {
            real r[W], g[W], b[W];
            rs_packet_lambert(F, &p, n, best, bs, r, g, b, &cast);
            rs_packet_pack(F->A, r, g, b, out);
        } else {
            rs_packet_flat(F, &p, best, bs, out);
        }
        /* a whole packet by a copy of known size: a few vector moves, where
         * one of n elements was a string instruction slow to start */
        if (n == W)
            memcpy(px + x0, out, sizeof out);
        else
            memcpy(px + x0, out, (size_t)n * sizeof *out);
    }
    *shadow_rays += cast;
}
