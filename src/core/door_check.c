/*
 * door_check.c — core: a student's numbers (`raystep check`) against the
 * lecture's reference in this precision, every reading of the lecture at
 * once; and the scene as the student's functions see it.
 *
 * The reference is raystep's own core: the camera of each reading
 * (rs_camera_build), the rays of its stepping (rs_camera_ray, rs_walk), and
 * each object's intersection with its derivation record
 * (rs_object_intersect), computed on the very ray the student's scan made,
 * in either family of formulas. A reading is a camera (the four slips and
 * the stepping: 32) and a formula (2): 64, each alive until a quantity
 * disagrees with it. The reading reported is the one that agreed longest,
 * ties going to the more usual one (the fixed reading, then the lecture as
 * printed, then fewer slips).
 *
 * Tolerances (docs/students.md, "How the numbers are compared"): with u the
 * larger unit roundoff of double and of this build's precision, k = 16u
 * bounds the rounding of the few operations behind each quantity, taken
 * relative to the magnitudes the quantity is formed from (as in
 * docs/accuracy.md), plus what the quantity's inputs may already carry
 * (first-order propagation), so that a student who evaluates the same
 * formula in another order always agrees and a wrong formula does not.
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "door_check.h"

#include "camera.h"
#include "object.h"
#include "trace.h"

#define NCAM 32        /* 16 slip sets × direct, incremental */
#define NREAD (2 * NCAM)
#define ROUNDINGS 16.0 /* k = 16u */

/* One object's reference on the current ray, for one formula. */
typedef struct obj_ref {
    int done;        /* computed for this ray */
    real a, b, c, delta;
    int n;           /* real roots */
    real roots[RS_TRACE_ROOTS];
    int hit;         /* hit with s > RS_S_MIN */
    real s;
    real ta, tb, tc, tdelta, ts; /* their tolerances */
    int unsure_n;    /* Δ or a within tolerance of 0: the count of roots may go either way */
    int unsure_hit;  /* a root within tolerance of 0: in front or behind may go either way */
} obj_ref;

/* The camera tolerances of one reading. */
typedef struct cam_tol {
    real VV, DXTV, DYTV, W, H, RX, RY, DXTF, DYTF, VV1, VV0;
} cam_tol;

struct rs_chk_cmp {
    const rs_scene *s;
    int loose;
    real k;                     /* 16u */
    int ok[NCAM];               /* the camera of this reading could be built */
    rs_camera cam[NCAM];
    cam_tol tol[NCAM];
    rs_walk walk[NCAM];         /* incremental readings: the walk to the current pixel */
    int order[NREAD];           /* reading indices, the most usual first */
    unsigned long long alive;   /* bit i: reading i has agreed so far */
    long died[NREAD];           /* records taken before reading i diverged */
    rs_chk_div div[NREAD];
    long taken;                 /* records compared */
    int pixels;
    int ex, ey;                 /* the pixel the scan should give next */
    int have_V, vx, vy;         /* the student's ray of pixel (vx, vy) */
    vec3 V;
    obj_ref *ref[2];            /* [formula][object] */
    real s_got;                 /* the student's last nearest s, where hit_point is taken */
    real dV, ds;                /* values file: what the printed digits of V and of s_got may
                                   be off by, carried into the references computed from them */
    int follow;                 /* rs_door_check_follow: the reading followed past its divergences, */
    int pending;                /* which diverged at the record being taken */
    void (*seen)(void *ctx, const rs_chk_div *d, const double *V);
    void *seen_ctx;
};

static int cam_index(unsigned slips, int incremental) { return (int)slips * 2 + incremental; }
static real r_abs(real a) { return a < 0 ? -a : a; }
static vec3 to_v(const double *a) { return v3((real)a[0], (real)a[1], (real)a[2]); }

/* The tolerances of the camera c, per the header's rule: rounding k of the
 * quantity's own magnitude, plus what its inputs carry. */
static cam_tol camera_tol(const rs_camera *c, real k)
{
    cam_tol t;
    const real vv = v3_len(c->VV), up = v3_len(c->d.UP);
    const real cond = vv * up / v3_len(v3_cross(c->VV, c->d.UP)); /* |VV||UP|/|VV × UP| ≥ 1 */
    const real a = c->d.alpha * (real)acos(-1.0) / 180;
    t.VV = k * (v3_len(c->d.Po) + v3_len(c->d.Pa));
    t.DXTV = cond * (k + t.VV / vv);
    t.DYTV = t.DXTV + k + t.VV / vv;
    t.W = c->W * (k * (2 + a / r_sin(a)) + t.VV / vv); /* tan's condition at α/2 is α/sin α */
    t.H = c->H * (t.W / c->W + k);
    t.RX = c->RX * (t.W / c->W + k);
    t.RY = c->RY * (t.H / c->H + k);
    t.DXTF = c->RX * t.DXTV + t.RX + k * v3_len(c->DXTF);
    t.DYTF = c->RY * t.DYTV + t.RY + k * v3_len(c->DYTF);
    const real hx = (real)c->d.Tx / 2, hy = (real)c->d.Ty / 2;
    t.VV1 = t.VV + hx * t.DXTF + k * (vv + hx * v3_len(c->DXTF));
    t.VV0 = t.VV1 + hy * t.DYTF + k * (v3_len(c->VV1) + hy * v3_len(c->DYTF));
    return t;
}

/* The readings in the order ties go: fixed, as printed, fixed stepped,
 * every slip computed directly, then by the number of slips. */
static void make_order(int *order)
{
    int n = 0, used[NCAM] = {0};
    const int first[] = {cam_index(0, 0), cam_index(RS_SLIP_ALL, 1), cam_index(0, 1),
                         cam_index(RS_SLIP_ALL, 0)};
    for (int i = 0; i < 4; i++) {
        used[first[i]] = 1;
        order[n++] = first[i] * 2, order[n++] = first[i] * 2 + 1;
    }
    for (int bits = 1; bits <= 4; bits++)
        for (int inc = 0; inc < 2; inc++)
            for (unsigned sl = 0; sl < 16; sl++) {
                const int c = cam_index(sl, inc);
                if (used[c] || __builtin_popcount(sl) != bits)
                    continue;
                used[c] = 1;
                order[n++] = c * 2, order[n++] = c * 2 + 1;
            }
}

int rs_door_check_scene(const rs_core *c, rs_chk_scene *sc, int *kinds, rs_chk_misfit *m,
                        rs_error *e)
{
    const rs_scene *s = &c->scene;
    rs_camera cam;
    if (rs_scene_camera(s, rs_reading_fixed(), &cam, e) != RS_OK)
        return RS_CHK_SCENE_CAMERA;
    if (s->nobjects > RS_CHK_OBJECTS)
        return RS_CHK_SCENE_MANY;
    memset(sc, 0, sizeof *sc);
    const rs_camera_data *d = &s->camera;
    const vec3 *v[3] = {&d->Po, &d->Pa, &d->UP};
    double *to[3] = {sc->Po, sc->Pa, sc->UP};
    for (int i = 0; i < 3; i++)
        to[i][0] = (double)v[i]->x, to[i][1] = (double)v[i]->y, to[i][2] = (double)v[i]->z;
    sc->alpha = (double)d->alpha;
    sc->Tx = d->Tx, sc->Ty = d->Ty;
    sc->nobjects = s->nobjects;
    for (int k = 0; k < s->nobjects; k++) {
        const rs_object *o = &s->objects[k];
        if (o->kind != RS_SPHERE && o->kind != RS_PLANE) {
            m->line = o->line;
            m->kind = rs_kinds[o->kind]->name;
            return RS_CHK_SCENE_KIND;
        }
        kinds[k] = o->kind == RS_PLANE;
        sc->o[k].kind = kinds[k];
        const vec3 a = o->kind == RS_SPHERE ? o->u.sphere.center : o->u.plane.point;
        const vec3 n = o->kind == RS_SPHERE ? v3(0, 0, 0) : o->u.plane.normal;
        double *p = o->kind == RS_SPHERE ? sc->o[k].C : sc->o[k].Q;
        p[0] = (double)a.x, p[1] = (double)a.y, p[2] = (double)a.z;
        sc->o[k].N[0] = (double)n.x, sc->o[k].N[1] = (double)n.y, sc->o[k].N[2] = (double)n.z;
        sc->o[k].r = o->kind == RS_SPHERE ? (double)o->u.sphere.radius : 0;
    }
    return RS_CHK_SCENE_OK;
}

struct rs_chk_cmp *rs_door_check_new(const rs_core *core, int loose)
{
    const rs_scene *s = &core->scene;
    struct rs_chk_cmp *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    c->ref[0] = calloc((size_t)s->nobjects + 1, sizeof(obj_ref));
    c->ref[1] = calloc((size_t)s->nobjects + 1, sizeof(obj_ref));
    if (!c->ref[0] || !c->ref[1]) {
        rs_door_check_free(c);
        return NULL;
    }
    c->s = s;
    c->loose = loose;
    const real u = (real)DBL_EPSILON / 2 > RS_REAL_EPS / 2 ? (real)DBL_EPSILON / 2 : RS_REAL_EPS / 2;
    c->k = (real)ROUNDINGS * u;
    for (int i = 0; i < NCAM; i++) {
        rs_reading r = {(unsigned)(i / 2), i % 2 ? RS_STEPPING_INCREMENTAL : RS_STEPPING_DIRECT};
        rs_error e;
        c->ok[i] = rs_camera_build(&c->cam[i], &s->camera, r, &e) == RS_OK;
        if (c->ok[i]) {
            c->tol[i] = camera_tol(&c->cam[i], c->k);
            c->alive |= 3ull << (2 * i);
        }
    }
    for (int i = 0; i < NCAM; i++)
        if (c->ok[i])
            rs_walk_begin(&c->walk[i], &c->cam[i]);
    make_order(c->order);
    return c;
}

void rs_door_check_free(struct rs_chk_cmp *c)
{
    if (!c)
        return;
    free(c->ref[0]);
    free(c->ref[1]);
    free(c);
}

/* Reading i diverges at record r: expected e (dim numbers), got g. */
static void diverge(struct rs_chk_cmp *c, int i, const rs_chk_rec *r, int dim, const real *e,
                    real tol)
{
    rs_chk_div *d = &c->div[i];
    memset(d, 0, sizeof *d);
    d->q = r->q, d->x = r->x, d->y = r->y, d->obj = r->obj, d->line = r->line;
    d->dim = dim;
    d->got_n = r->n;
    for (int j = 0; j < dim; j++)
        d->exp[j] = (double)e[j], d->got[j] = r->v[j];
    d->tol = (double)tol;
    c->died[i] = c->taken;
    c->alive &= ~(1ull << i);
    if (c->seen && i == c->follow)
        c->pending = 1; /* told, and the reading revived, once the record is done */
}

/* |got − expected| ≤ tol, for dim numbers (Euclidean for vectors); false for
 * a NaN. The printed digits of a values file widen tol. */
static int near(const rs_chk_rec *r, const real *e, int dim, real tol)
{
    real d2 = 0;
    for (int j = 0; j < dim; j++) {
        const real d = (real)r->v[j] - e[j];
        d2 += d * d;
    }
    tol += (real)r->printed * (dim == 3 ? (real)1.7320508075688772 : 1);
    return r_sqrt(d2) <= tol;
}

/* The camera quantity q of camera i and its tolerance. */
static void camera_value(const struct rs_chk_cmp *c, int i, int q, real *e, real *t)
{
    const rs_camera *m = &c->cam[i];
    const cam_tol *tl = &c->tol[i];
    vec3 v = v3(0, 0, 0);
    switch (q) {
    case RS_Q_VV: v = m->VV, *t = tl->VV; break;
    case RS_Q_DXTV: v = m->DXTV, *t = tl->DXTV; break;
    case RS_Q_DYTV: v = m->DYTV, *t = tl->DYTV; break;
    case RS_Q_W: v.x = m->W, *t = tl->W; break;
    case RS_Q_H: v.x = m->H, *t = tl->H; break;
    case RS_Q_RX: v.x = m->RX, *t = tl->RX; break;
    case RS_Q_RY: v.x = m->RY, *t = tl->RY; break;
    case RS_Q_DXTF: v = m->DXTF, *t = tl->DXTF; break;
    case RS_Q_DYTF: v = m->DYTF, *t = tl->DYTF; break;
    case RS_Q_VV1: v = m->VV1, *t = tl->VV1; break;
    default: v = m->VV0, *t = tl->VV0; break;
    }
    e[0] = v.x, e[1] = v.y, e[2] = v.z;
}

static int cam_alive(const struct rs_chk_cmp *c, int i) { return (c->alive >> (2 * i)) & 3; }

/* Kills both formulas of camera i. */
static void diverge_cam(struct rs_chk_cmp *c, int i, const rs_chk_rec *r, int dim, const real *e,
                        real tol)
{
    for (int f = 0; f < 2; f++)
        if ((c->alive >> (2 * i + f)) & 1)
            diverge(c, 2 * i + f, r, dim, e, tol);
}

static void take_camera(struct rs_chk_cmp *c, const rs_chk_rec *r)
{
    const int dim = r->q == RS_Q_W || r->q == RS_Q_H || r->q == RS_Q_RX || r->q == RS_Q_RY ? 1 : 3;
    for (int i = 0; i < NCAM; i++) {
        if (!cam_alive(c, i))
            continue;
        real e[3], t;
        camera_value(c, i, r->q, e, &t);
        if (!near(r, e, dim, t))
            diverge_cam(c, i, r, dim, e, t);
    }
}

/* The reference ray of pixel (x, y) on camera i. */
static vec3 ray_of(struct rs_chk_cmp *c, int i, int x, int y)
{
    const rs_camera *m = &c->cam[i];
    if (m->reading.stepping == RS_STEPPING_DIRECT)
        return rs_camera_ray(m, x, y);
    rs_walk *w = &c->walk[i];
    if ((long)w->y * m->d.Tx + w->x > (long)y * m->d.Tx + x)
        rs_walk_begin(w, m);
    while (w->y < y || (w->y == y && w->x < x))
        rs_walk_next(w);
    return w->V;
}

/* V's tolerance at (x, y) on camera i: VV0's and each of the x + ½ DXTF and
 * y + ½ DYTF added, their rounding, and for a stepped reading one rounding
 * of |V| per addition made. */
static real ray_tol(const struct rs_chk_cmp *c, int i, int x, int y, vec3 V)
{
    const rs_camera *m = &c->cam[i];
    const cam_tol *t = &c->tol[i];
    const real nx = (real)x + 1, ny = (real)y + 1;
    real tol = t->VV0 + nx * t->DXTF + ny * t->DYTF +
               c->k * (v3_len(m->VV0) + nx * v3_len(m->DXTF) + ny * v3_len(m->DYTF));
    if (m->reading.stepping != RS_STEPPING_DIRECT)
        tol += (nx + ny) * c->k / ROUNDINGS * 2 * v3_len(V);
    return tol;
}

static void take_ray(struct rs_chk_cmp *c, const rs_chk_rec *r)
{
    const int Tx = c->s->camera.Tx, Ty = c->s->camera.Ty;
    if (r->x < 0 || r->y < 0 || r->x >= Tx || r->y >= Ty || (!c->loose && (r->x != c->ex || r->y != c->ey))) {
        /* the scan gave another pixel than the next one: every reading at once */
        for (int i = 0; i < NREAD; i++)
            if ((c->alive >> i) & 1) {
                diverge(c, i, r, 0, NULL, 0);
                c->div[i].order = 1, c->div[i].x = c->ex, c->div[i].y = c->ey;
                c->div[i].exp_n = r->x, c->div[i].got_n = r->y;
            }
        return;
    }
    if (++c->ex == Tx)
        c->ex = 0, c->ey++;
    c->pixels++;
    c->have_V = 1, c->vx = r->x, c->vy = r->y;
    c->V = to_v(r->v);
    c->dV = (real)r->printed * (real)1.7320508075688772;
    memset(c->ref[0], 0, sizeof(obj_ref) * (size_t)c->s->nobjects);
    memset(c->ref[1], 0, sizeof(obj_ref) * (size_t)c->s->nobjects);
    for (int i = 0; i < NCAM; i++) {
        if (!cam_alive(c, i))
            continue;
        const vec3 V = ray_of(c, i, r->x, r->y);
        const real e[3] = {V.x, V.y, V.z}, t = ray_tol(c, i, r->x, r->y, V);
        if (!near(r, e, 3, t))
            diverge_cam(c, i, r, 3, e, t);
    }
}

/* Object k's reference on the current ray in formula f, with tolerances. */
static const obj_ref *object_ref(struct rs_chk_cmp *c, int f, int k)
{
    obj_ref *o = &c->ref[f][k];
    if (o->done)
        return o;
    o->done = 1;
    const rs_object *ob = &c->s->objects[k];
    const vec3 P = c->s->camera.Po, V = c->V;
    rs_trace_object tr;
    rs_hit hit;
    rs_trace_begin(&tr, k, "", "", "", "");
    o->hit = rs_object_intersect(ob, k, P, V, (rs_formula)f, &hit, &tr);
    const rs_term *a = rs_trace_find(&tr, "a"), *b = rs_trace_find(&tr, "b");
    const rs_term *cc = rs_trace_find(&tr, "c"), *d = rs_trace_find(&tr, "Δ");
    o->a = a ? a->v[0] : 0, o->b = b ? b->v[0] : 0;
    o->c = cc ? cc->v[0] : 0, o->delta = d ? d->v[0] : 0;
    o->n = tr.nroots;
    for (int j = 0; j < tr.nroots; j++)
        o->roots[j] = tr.roots[j];
    o->s = o->hit ? hit.s : 0;
    const real k16 = c->k, lv = v3_len(V);
    if (ob->kind == RS_SPHERE) {
        const vec3 fv = v3_sub(P, ob->u.sphere.center);
        const real r = ob->u.sphere.radius, lf = v3_len(fv), m = lf * lf + r * r;
        o->ta = k16 * lv * lv + 2 * lv * c->dV;
        o->tb = k16 * 2 * lv * lf + 2 * lf * c->dV;
        o->tc = k16 * m;
        o->tdelta = k16 * (o->b * o->b + 4 * r_abs(o->a) * m) + 2 * r_abs(o->b) * o->tb +
                    4 * r_abs(o->a) * o->tc + 4 * r_abs(o->c) * o->ta;
        o->unsure_n = r_abs(o->delta) <= o->tdelta;
        real big = 0;
        for (int j = 0; j < o->n; j++)
            big = rs_rmax(big, r_abs(o->roots[j]));
        /* |√x − √Δ| ≤ √|x − Δ|, and ≤ |x − Δ|/√Δ away from tangency */
        real droot = r_sqrt(o->tdelta);
        if (o->delta > 0)
            droot = rs_rmin(droot, o->tdelta / r_sqrt(o->delta));
        o->ts = o->a > 0 ? (o->tb + droot) / (2 * o->a) + big * (o->ta / o->a + k16) : 0;
    } else {
        const real lp = v3_len(P) + v3_len(ob->u.plane.point);
        o->ta = k16 * lv + c->dV;
        o->tb = k16 * lp;
        o->unsure_n = r_abs(o->a) <= o->ta;
        const real s = o->n ? r_abs(o->roots[0]) : 0;
        o->ts = o->unsure_n ? 0 : (o->tb + s * o->ta) / r_abs(o->a) + k16 * s;
    }
    const real zero = rs_rmax(o->ts, 2 * RS_S_MIN);
    for (int j = 0; j < o->n; j++)
        if (r_abs(o->roots[j]) <= zero)
            o->unsure_hit = 1;
    if (o->unsure_n)
        o->unsure_hit = 1;
    return o;
}

/* Does record r agree with object reference o? Sets e, dim, tol for a report. */
static int object_agrees(const rs_chk_rec *r, const obj_ref *o, real *e,
                         int *dim, real *tol)
{
    *dim = 1;
    switch (r->q) {
    case RS_Q_A: e[0] = o->a, *tol = o->ta; return near(r, e, 1, *tol);
    case RS_Q_B: e[0] = o->b, *tol = o->tb; return near(r, e, 1, *tol);
    case RS_Q_C: e[0] = o->c, *tol = o->tc; return near(r, e, 1, *tol);
    case RS_Q_DELTA: e[0] = o->delta, *tol = o->tdelta; return near(r, e, 1, *tol);
    case RS_Q_ROOTS: {
        *dim = 2;
        e[0] = o->n > 0 ? o->roots[0] : 0, e[1] = o->n > 1 ? o->roots[1] : 0;
        *tol = o->ts;
        if (r->n != o->n)
            return o->unsure_n;
        rs_chk_rec t = *r;
        for (int j = 0; j < o->n && j < 2; j++) {
            t.v[0] = r->v[j];
            if (!near(&t, &e[j], 1, *tol))
                return 0;
        }
        return 1;
    }
    case RS_Q_S: {
        e[0] = o->s, *tol = o->ts;
        if (r->n != o->hit)
            return o->unsure_hit;
        if (!o->hit || near(r, e, 1, *tol))
            return 1;
        if (!o->unsure_hit)
            return 0;
        for (int j = 0; j < o->n; j++) /* a root at 0 may be taken or not */
            if (near(r, &o->roots[j], 1, *tol))
                return 1;
        return 0;
    }
    default:
        return 1;
    }
}

static void take_point(struct rs_chk_cmp *c, const rs_chk_rec *r, real s_got)
{
    const vec3 P = c->s->camera.Po, X = v3_at(P, c->V, s_got);
    const real e[3] = {X.x, X.y, X.z};
    const real tol = c->k * (v3_len(P) + r_abs(s_got) * v3_len(c->V)) + r_abs(s_got) * c->dV +
                     c->ds * v3_len(c->V);
    if (!near(r, e, 3, tol))
        for (int i = 0; i < NREAD; i++)
            if ((c->alive >> i) & 1)
                diverge(c, i, r, 3, e, tol);
}

/* Kills every alive reading of formula f. */
static void diverge_formula(struct rs_chk_cmp *c, int f, const rs_chk_rec *r, int dim,
                            const real *e, real tol, int exp_n)
{
    for (int i = f; i < NREAD; i += 2)
        if ((c->alive >> i) & 1) {
            diverge(c, i, r, dim, e, tol);
            c->div[i].exp_n = exp_n;
        }
}

static unsigned long long formula_mask(int f) { return f ? 0xAAAAAAAAAAAAAAAAull : 0x5555555555555555ull; }

/* intersec's choice: the object hit nearest, by the references of every object. */
static void take_nearest(struct rs_chk_cmp *c, const rs_chk_rec *r)
{
    for (int f = 0; f < 2; f++) {
        if (!(c->alive & formula_mask(f)))
            continue;
        int best = -1;
        for (int k = 0; k < c->s->nobjects; k++) {
            const obj_ref *o = object_ref(c, f, k);
            if (o->hit && (best < 0 || o->s < c->ref[f][best].s))
                best = k;
        }
        real e[1] = {best >= 0 ? c->ref[f][best].s : 0}, tol = best >= 0 ? c->ref[f][best].ts : 0;
        int ok;
        if (r->n == best)
            ok = best < 0 || near(r, e, 1, tol);
        else if (r->n < 0 || r->n >= c->s->nobjects)
            ok = best >= 0 && c->ref[f][best].unsure_hit;
        else {
            /* another object: a tie within both tolerances; or its root at 0,
             * taken as in front; or the nearest one's root at 0, taken as behind */
            const obj_ref *o = object_ref(c, f, r->n);
            const real t2 = rs_rmax(tol, o->ts);
            ok = o->hit && best >= 0 && r_abs(o->s - e[0]) <= t2 && near(r, &o->s, 1, o->ts);
            for (int j = 0; j < o->n && o->unsure_hit; j++)
                ok |= near(r, &o->roots[j], 1, o->ts);
            ok |= best >= 0 && c->ref[f][best].unsure_hit && o->hit && near(r, &o->s, 1, o->ts);
        }
        if (!ok)
            diverge_formula(c, f, r, 1, e, tol, best);
    }
}

static int take_one(struct rs_chk_cmp *c, const rs_chk_rec *r);

int rs_door_check_take(void *cmp, const rs_chk_rec *r)
{
    struct rs_chk_cmp *c = cmp;
    const int stop = take_one(c, r);
    if (!c->pending)
        return stop;
    c->pending = 0;
    c->alive |= 1ull << c->follow;
    const int mine = c->have_V && r->x == c->vx && r->y == c->vy;
    const double V[3] = {(double)c->V.x, (double)c->V.y, (double)c->V.z};
    c->seen(c->seen_ctx, &c->div[c->follow], mine ? V : NULL);
    return 0;
}

void rs_door_check_follow(struct rs_chk_cmp *c, const rs_chk_reading *r,
                       void (*seen)(void *ctx, const rs_chk_div *d, const double *V), void *ctx)
{
    c->follow = (int)r->slips * 4 + (r->stepping == RS_STEPPING_INCREMENTAL) * 2 +
                (r->formula == RS_FORMULA_NAIVE);
    c->alive &= 1ull << c->follow;
    c->seen = seen;
    c->seen_ctx = ctx;
}

static int take_one(struct rs_chk_cmp *c, const rs_chk_rec *r)
{
    if (r->q <= RS_Q_VV0 && r->q >= 0) {
        take_camera(c, r);
    } else if (r->q == RS_Q_V) {
        take_ray(c, r);
    } else if (r->q == RS_Q_END) {
        if (!c->loose && c->ey < c->s->camera.Ty)
            for (int i = 0; i < NREAD; i++)
                if ((c->alive >> i) & 1) {
                    diverge(c, i, r, 0, NULL, 0);
                    c->div[i].order = 1, c->div[i].x = c->ex, c->div[i].y = c->ey;
                    c->div[i].exp_n = c->div[i].got_n = -1;
                }
        return c->alive == 0;
    } else if (r->q == RS_Q_NEAREST) {
        if (c->have_V && r->x == c->vx && r->y == c->vy)
            take_nearest(c, r);
    } else if (r->q == RS_Q_POINT) {
        if (c->have_V && r->x == c->vx && r->y == c->vy)
            take_point(c, r, c->s_got);
    } else if (r->q < RS_Q_COUNT && r->obj >= 0 && r->obj < c->s->nobjects && c->have_V &&
               r->x == c->vx && r->y == c->vy) {
        const int sphere = c->s->objects[r->obj].kind == RS_SPHERE;
        if (r->q == RS_Q_S)
            c->s_got = (real)r->v[0], c->ds = (real)r->printed;
        if ((r->q == RS_Q_C || r->q == RS_Q_DELTA) && !sphere)
            return c->alive == 0;
        for (int f = 0; f < 2; f++) {
            if (!(c->alive & formula_mask(f)))
                continue;
            const obj_ref *o = object_ref(c, f, r->obj);
            real e[3] = {0, 0, 0}, tol = 0;
            int dim = 1;
            if (!object_agrees(r, o, e, &dim, &tol))
                diverge_formula(c, f, r, dim, e, tol, r->q == RS_Q_ROOTS ? o->n : o->hit);
        }
    }
    c->taken++;
    return c->alive == 0;
}

void rs_door_check_result(const struct rs_chk_cmp *c, rs_chk_result *out)
{
    memset(out, 0, sizeof *out);
    int best = -1;
    for (int j = 0; j < NREAD; j++) {
        const int i = c->order[j];
        if (!c->ok[i / 2])
            continue;
        const long at = (c->alive >> i) & 1 ? LONG_MAX : c->died[i];
        const long bat = best < 0 ? -1 : (c->alive >> best) & 1 ? LONG_MAX : c->died[best];
        if (at > bat)
            best = i;
    }
    if (best < 0)
        best = 0;
    out->agrees = (int)((c->alive >> best) & 1);
    out->reading.slips = (unsigned)(best / 4);
    out->reading.stepping = (best / 2) % 2 ? RS_STEPPING_INCREMENTAL : RS_STEPPING_DIRECT;
    out->reading.formula = best % 2 ? RS_FORMULA_NAIVE : RS_FORMULA_STABLE;
    if (!out->agrees)
        out->div = c->div[best];
    out->compared = out->agrees ? c->taken : c->died[best];
    out->pixels = c->pixels;
}
