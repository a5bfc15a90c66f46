/*
 * accel.c — core/fast: the full-speed questions "which object does this ray meet
 * first?" and "does anything block this shadow ray?", asked of the scene laid
 * out by kind (accel.h).
 *
 * Every answer is the lecture's loop's answer: a sphere is left out only when
 * it certainly misses (sphere_filter), and every other one is asked through
 * its kind's own routine (rs_object_intersect, rs_object_any_hit).
 */
#include "core/accel.h"

#include <stdlib.h>
#include <string.h>

#include "core/render.h"
#include "core/shade.h"
#include "fast.h"

/* Spheres filtered in one pass; a multiple of every vector width. */
#define CHUNK 64

/* The filter works in whole blocks of LANES spheres (one AVX-512 vector of
 * doubles, two AVX2 ones), reading past the last sphere into the arrays'
 * zeroed tail (rs_accel_build) and leaving those answers unread: a loop of
 * a known count has no scalar prologue or epilogue, which for a scene of
 * four spheres cost more than the tests themselves. Types no vector unit
 * holds (long double, __float128) take one sphere at a time. */
#if defined(RS_REAL_LONG) || defined(RS_REAL_QUAD)
#define LANES 1
#else
#define LANES 8
#endif

/*
 * The certain-miss filter for spheres i0 .. i0 + n − 1 (n ≤ CHUNK): d[i] > 0
 * means the line P + s·V surely misses sphere i0 + i, so neither its nearest
 * hit nor its shadow test can find anything; d[i] ≤ 0 (or NaN) means "ask the
 * sphere". With f = P − C, a = V·V and |l|² = |f|² − (V·f)²/a the squared
 * distance from C to the line, the sphere is missed when
 *     M = a·|f|² − (V·f)² − a·r²  =  a·(|l|² − r²)  >  0.
 * Computed in floating point, M is within about 25ε·(a|f|² + a r²) of its true
 * value, and the stable discriminant of sphere.c decides a hit only when
 * a·(|l|² − r²) ≤ 7ε·a(|f|² + r²) (docs/performance.md derives both bounds),
 * so a margin of 512ε·(a|f|² + a r²) is far beyond what rounding can cross.
 * Second, a sphere wholly behind the origin (c = |f|² − r² > 0 and V·f > 0:
 * both roots negative, whatever their rounding) is missed: d gets 10³⁰
 * added, a select written as arithmetic because without -ffast-math gcc will
 * not turn a comparison that may trap into a blend. The loop holds neither a
 * square root nor a division nor a branch, so gcc vectorises it
 * (-fopt-info-vec reports it) at the widest width the CPU has (RS_CLONES).
 */
RS_CLONES
static void sphere_filter(const rs_accel *A, int i0, int n, vec3 P, vec3 V, real a,
                          real *restrict d)
{
    const real *restrict cx = A->cx + i0, *restrict cy = A->cy + i0, *restrict cz = A->cz + i0;
    const real *restrict r2 = A->r2 + i0;
    const real margin = 512 * RS_REAL_EPS;
    const int whole = (n + LANES - 1) & -LANES;
    for (int i = 0; i < whole; i++) {
        const real fx = P.x - cx[i], fy = P.y - cy[i], fz = P.z - cz[i];
        const real vf = V.x * fx + V.y * fy + V.z * fz;
        const real ff = fx * fx + fy * fy + fz * fz;
        const real aff = a * ff, ar2 = a * r2[i];
        const real M = aff - vf * vf - ar2;
        const real far = M - margin * (aff + ar2);
        const int behind = (vf > 0) & (ff - r2[i] > 0);
        d[i] = far + (real)behind * (real)1e30;
    }
}

/* Takes hit h of object k if it is nearer than the best so far, or as near
 * with a lower index: the lecture's loop, which keeps the first of equal
 * hits, whatever order the objects are asked in. */
static void keep(int k, const rs_hit *h, int *best, rs_hit *hit)
{
    if (*best < 0 || h->s < hit->s || (h->s == hit->s && k < *best)) {
        *best = k;
        *hit = *h;
    }
}

static void ask(const rs_scene *s, int k, vec3 P, vec3 V, real smin, rs_formula f, int *best,
                rs_hit *hit)
{
    rs_hit h;
    if (rs_object_intersect_from(&s->objects[k], k, P, V, smin, f, &h, NULL))
        keep(k, &h, best, hit);
}

/* Nearest hits among the planes and the other objects that are not
 * spheres. A plane's stable test is inlined here: the call through the
 * kind table, and the copies of P and V it makes, cost more than the test. */
static void rest_nearest(const rs_accel *A, const rs_scene *s, vec3 P, vec3 V, real smin,
                         rs_formula f, int *best, rs_hit *hit)
{
    for (int i = 0; i < A->nplane; i++) {
        const int k = A->pk[i];
        const rs_object *o = &s->objects[k];
        rs_hit h;
        if (f != RS_FORMULA_STABLE)
            ask(s, k, P, V, smin, f, best, hit);
        else if (rs_plane_hit(o->u.plane.point, o->u.plane.normal, P, V, smin, &h))
            keep(k, &h, best, hit);
    }
    for (int i = 0; i < A->nrest; i++)
        ask(s, A->rk[i], P, V, smin, f, best, hit);
}

/* 1 if a plane or another object that is not a sphere blocks P + s·L for
 * s in (RS_S_MIN, dist). */
static int rest_blocked(const rs_accel *A, const rs_scene *s, vec3 P, vec3 L, real dist,
                        rs_formula f)
{
    for (int i = 0; i < A->nplane; i++) {
        const rs_object *o = &s->objects[A->pk[i]];
        rs_hit h;
        if (f != RS_FORMULA_STABLE) {
            if (rs_object_any_hit(o, P, L, dist, f))
                return 1;
        } else if (rs_plane_hit(o->u.plane.point, o->u.plane.normal, P, L, RS_S_MIN, &h) && h.s < dist) {
            return 1;
        }
    }
    for (int i = 0; i < A->nrest; i++)
        if (rs_object_any_hit(&s->objects[A->rk[i]], P, L, dist, f))
            return 1;
    return 0;
}

/* Nearest hits among spheres i0 .. i0 + n − 1. The naive formulas are asked
 * of every sphere: their own rounding is what they are kept to show, so no
 * filter can be sure of them. */
static void spheres_nearest(const rs_accel *A, const rs_scene *s, int i0, int n, vec3 P, vec3 V,
                            real a, real smin, rs_formula f, int *best, rs_hit *hit)
{
    real d[CHUNK];
    for (int c = 0; c < n; c += CHUNK) {
        const int m = n - c < CHUNK ? n - c : CHUNK;
        if (f == RS_FORMULA_STABLE) {
            sphere_filter(A, i0 + c, m, P, V, a, d);
            for (int i = 0; i < m; i++)
                if (!(d[i] > 0))
                    ask(s, A->sk[i0 + c + i], P, V, smin, f, best, hit);
        } else {
            for (int i = 0; i < m; i++)
                ask(s, A->sk[i0 + c + i], P, V, smin, f, best, hit);
        }
    }
}

static int spheres_blocked(const rs_accel *A, const rs_scene *s, int i0, int n, vec3 P, vec3 L,
                           real a, real dist, rs_formula f)
{
    real d[CHUNK];
    for (int c = 0; c < n; c += CHUNK) {
        const int m = n - c < CHUNK ? n - c : CHUNK;
        if (f == RS_FORMULA_STABLE)
            sphere_filter(A, i0 + c, m, P, L, a, d);
        for (int i = 0; i < m; i++)
            if ((f != RS_FORMULA_STABLE || !(d[i] > 0)) &&
                rs_object_any_hit(&s->objects[A->sk[i0 + c + i]], P, L, dist, f))
                return 1;
    }
    return 0;
}

/* ---- the hierarchy's walk ---------------------------------------------------- */

/* A ray readied for box tests: origin, direction and its reciprocals. */
typedef struct box_ray {
    real p[3], v[3], inv[3];
} box_ray;

static box_ray box_ray_of(vec3 P, vec3 V)
{
    box_ray r = {{P.x, P.y, P.z}, {V.x, V.y, V.z}, {0, 0, 0}};
    for (int i = 0; i < 3; i++)
        r.inv[i] = r.v[i] != 0 ? 1 / r.v[i] : 0;
    return r;
}

/* The slab test: the entry parameter of the ray into node b's box within
 * [0, smax], or −1 if it does not enter. The boxes are widened (bvh.c), so
 * the rounding of this test never loses a sphere the ray meets. */
static real box_entry(const rs_bvh_node *b, const box_ray *r, real smax)
{
    real t0 = 0, t1 = smax;
    for (int i = 0; i < 3; i++) {
        if (r->v[i] == 0) {
            if (r->p[i] < b->lo[i] || r->p[i] > b->hi[i])
                return -1;
            continue;
        }
        real u = (b->lo[i] - r->p[i]) * r->inv[i], w = (b->hi[i] - r->p[i]) * r->inv[i];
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

#define STACK 64 /* deeper than any hierarchy bvh.c builds (it halves each level) */

/* The nearest-hit walk: children nearer first, a box skipped when its entry
 * lies beyond the best hit so far. A box entered exactly at the best hit is
 * still opened, so an equally near sphere with a lower index is found. When
 * out is not NULL, the boxes opened are listed in it (the debugger's view). */
static int bvh_nearest(const rs_accel *A, const rs_scene *s, vec3 P, vec3 V, real a, real smin,
                       rs_formula f, int *best, rs_hit *hit, int *out, int nout)
{
    const box_ray r = box_ray_of(P, V);
    int stack[STACK], sp = 0, visited = 0;
    if (box_entry(&A->nodes[0], &r, (real)INFINITY) >= 0)
        stack[sp++] = 0;
    while (sp > 0) {
        const rs_bvh_node *b = &A->nodes[stack[--sp]];
        if (*best >= 0 && box_entry(b, &r, hit->s) < 0)
            continue;
        if (out && visited < nout)
            out[visited] = (int)(b - A->nodes);
        visited++;
        if (b->count > 0) {
            spheres_nearest(A, s, b->start, b->count, P, V, a, smin, f, best, hit);
            continue;
        }
        const real smax = *best >= 0 ? hit->s : (real)INFINITY;
        const real tl = box_entry(&A->nodes[b->first], &r, smax);
        const real tr = box_entry(&A->nodes[b->first + 1], &r, smax);
        /* the nearer child goes on the stack last, so it is opened first */
        if (tl >= 0 && tr >= 0) {
            stack[sp++] = tl <= tr ? b->first + 1 : b->first;
            stack[sp++] = tl <= tr ? b->first : b->first + 1;
        } else if (tl >= 0) {
            stack[sp++] = b->first;
        } else if (tr >= 0) {
            stack[sp++] = b->first + 1;
        }
    }
    return visited;
}

static int bvh_blocked(const rs_accel *A, const rs_scene *s, vec3 P, vec3 L, real a, real dist,
                       rs_formula f)
{
    const box_ray r = box_ray_of(P, L);
    int stack[STACK], sp = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        const rs_bvh_node *b = &A->nodes[stack[--sp]];
        if (box_entry(b, &r, dist) < 0)
            continue;
        if (b->count > 0) {
            if (spheres_blocked(A, s, b->start, b->count, P, L, a, dist, f))
                return 1;
            continue;
        }
        stack[sp++] = b->first + 1;
        stack[sp++] = b->first;
    }
    return 0;
}

/* ---- the questions ---------------------------------------------------------- */

int rs_accel_nearest(const rs_accel *A, const rs_scene *s, vec3 P, vec3 V, real smin,
                     rs_formula f, rs_hit *hit)
{
    int best = -1;
    const real a = v3_dot(V, V);
    /* a = 0 is no line: every sphere says so itself, so only real lines are filtered */
    if (a == 0 || !isfinite(a))
        return rs_scene_nearest(s, P, V, smin, f, hit);
    if (A->nnodes > 0)
        bvh_nearest(A, s, P, V, a, smin, f, &best, hit, NULL, 0);
    else
        spheres_nearest(A, s, 0, A->nsph, P, V, a, smin, f, &best, hit);
    rest_nearest(A, s, P, V, smin, f, &best, hit);
    if (best >= 0) {
        hit->object = best;
        hit->mat = &s->objects[best].mat;
    }
    return best;
}

int rs_accel_blocked(const rs_accel *A, const rs_scene *s, vec3 P, vec3 L, real dist,
                     rs_formula f)
{
    if (rest_blocked(A, s, P, L, dist, f))
        return 1;
    const real a = v3_dot(L, L);
    if (a == 0 || !isfinite(a)) {
        for (int i = 0; i < A->nsph; i++)
            if (rs_object_any_hit(&s->objects[A->sk[i]], P, L, dist, f))
                return 1;
        return 0;
    }
    if (A->nnodes > 0)
        return bvh_blocked(A, s, P, L, a, dist, f);
    return spheres_blocked(A, s, 0, A->nsph, P, L, a, dist, f);
}

int rs_accel_boxes_visited(const rs_accel *A, const rs_scene *s, vec3 P, vec3 V, rs_formula f,
                           int *out, int n)
{
    const real a = v3_dot(V, V);
    if (A->nnodes == 0 || a == 0 || !isfinite(a))
        return 0;
    int best = -1;
    rs_hit hit;
    rest_nearest(A, s, P, V, RS_S_EYE, f, &best, &hit);
    return bvh_nearest(A, s, P, V, a, RS_S_EYE, f, &best, &hit, out, n);
}

/* ---- building --------------------------------------------------------------- */

rs_status rs_bvh_build(rs_accel *A); /* bvh.c */

rs_status rs_accel_build(rs_accel *A, const rs_scene *s)
{
    memset(A, 0, sizeof *A);
    A->objects = s->objects;
    A->nobjects = s->nobjects;
    int nsph = 0;
    for (int k = 0; k < s->nobjects; k++)
        nsph += s->objects[k].kind == RS_SPHERE;
    /* room for the filter's last block (LANES) */
    const size_t ns = (size_t)nsph + LANES, nr = (size_t)(s->nobjects - nsph) + 1;
    A->pk = malloc(nr * sizeof *A->pk);
    A->cx = calloc(ns, sizeof *A->cx);
    A->cy = calloc(ns, sizeof *A->cy);
    A->cz = calloc(ns, sizeof *A->cz);
    A->r2 = calloc(ns, sizeof *A->r2);
    A->sk = malloc(ns * sizeof *A->sk);
    A->rk = malloc(nr * sizeof *A->rk);
    if (!A->cx || !A->cy || !A->cz || !A->r2 || !A->sk || !A->rk || !A->pk) {
        rs_accel_free(A);
        return RS_ERR_NOMEM;
    }
    for (int k = 0; k < s->nobjects; k++) {
        const rs_object *o = &s->objects[k];
        if (o->kind == RS_SPHERE) {
            A->cx[A->nsph] = o->u.sphere.center.x;
            A->cy[A->nsph] = o->u.sphere.center.y;
            A->cz[A->nsph] = o->u.sphere.center.z;
            /* r·r as sphere.c forms c = f·f − r·r */
            A->r2[A->nsph] = o->u.sphere.radius * o->u.sphere.radius;
            A->sk[A->nsph++] = k;
        } else if (o->kind == RS_PLANE) {
            A->pk[A->nplane++] = k;
        } else {
            A->rk[A->nrest++] = k;
        }
    }
    rs_srgb8_table(A->srgb8, A->srgb8_bin);
    if (A->nsph >= RS_BVH_MIN && rs_bvh_build(A) != RS_OK) {
        rs_accel_free(A);
        return RS_ERR_NOMEM;
    }
    return RS_OK;
}

void rs_accel_free(rs_accel *A)
{
    free(A->cx);
    free(A->cy);
    free(A->cz);
    free(A->r2);
    free(A->sk);
    free(A->rk);
    free(A->pk);
    free(A->nodes);
    memset(A, 0, sizeof *A);
}

int rs_accel_fits(const rs_accel *A, const rs_scene *s)
{
    return A->objects == s->objects && A->nobjects == s->nobjects;
}
