/*
 * box.c — core: the axis-aligned box min ≤ X ≤ max, and the line P + s·V.
 *
 * Each axis is a slab min ≤ X ≤ max, crossed where Xp + s·Xv equals min and
 * max; the line is inside the box on the overlap [s_near, s_far] of the
 * three intervals (Kay and Kajiya 1986). The normal is that of the face
 * crossed (docs/objects.md, "Box").
 */
#include "solve.h"
#include "msg.h"
#include "num.h"

static const rs_attr attrs[] = {
    {"min", RS_ATTR_VEC3, offsetof(rs_object, u.box.min)},
    {"max", RS_ATTR_VEC3, offsetof(rs_object, u.box.max)},
};

static real comp(vec3 v, int i) { return i == 0 ? v.x : i == 1 ? v.y : v.z; }

/* A box must have a positive extent on every axis: min < max, which also
 * rules out NaN corners. The fault is blamed on max. */
static rs_status validate(rs_object *o, int *bad_attr, rs_error *e)
{
    static const char axis[] = "xyz";
    for (int i = 0; i < 3; i++) {
        real lo = comp(o->u.box.min, i), hi = comp(o->u.box.max, i);
        if (!(lo < hi) || !isfinite(lo) || !isfinite(hi)) {
            *bad_attr = 1;
            return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                                "box is degenerate: min.%c (%s) must be less than max.%c (%s)",
                                axis[i], RS_G(lo), axis[i], RS_G(hi));
        }
    }
    *bad_attr = -1;
    return RS_OK;
}

/* The names of the six slab crossings, for the record. */
static const char *const slab_names[3][2] = {
    {"sx_min", "sx_max"}, {"sy_min", "sy_max"}, {"sz_min", "sz_max"}};

/* How each slab's crossings and the overlap come from the inputs (step.h's
 * rs_derive_line); an axis the stable family does not divide by records no
 * crossings, and its lines are left out. */
#define SLABS {"sx_min = (min.x − P.x)/V.x = ({min.x} − {P.x})/{V.x} = {sx_min}", NULL}, \
    {"sx_max = (max.x − P.x)/V.x = ({max.x} − {P.x})/{V.x} = {sx_max}", NULL}, \
    {"sy_min = (min.y − P.y)/V.y = ({min.y} − {P.y})/{V.y} = {sy_min}", NULL}, \
    {"sy_max = (max.y − P.y)/V.y = ({max.y} − {P.y})/{V.y} = {sy_max}", NULL}, \
    {"sz_min = (min.z − P.z)/V.z = ({min.z} − {P.z})/{V.z} = {sz_min}", NULL}, \
    {"sz_max = (max.z − P.z)/V.z = ({max.z} − {P.z})/{V.z} = {sz_max}", NULL}
#define OVERLAP {"s_near = {s_near}", N_("s_near: the last of the three entries, the nearer crossing of each slab")}, \
    {"s_far = {s_far}", N_("s_far: the first of the three exits, the farther crossing of each slab")}
static const rs_derive_line derive_naive[] = {SLABS, OVERLAP, {NULL, NULL}};
static const rs_derive_line derive_stable[] = {
    {"s = (min − Xp)/Xv, (max − Xp)/Xv", N_("the textbook's slabs, except that an axis with Xv = 0 is tested without dividing: P between its faces or not")},
    SLABS, OVERLAP, {NULL, NULL}};

/*
 * Naive: s = (min − Xp)/Xv straight, trusting IEEE infinities when Xv = 0.
 * That fails when P lies on a face plane: 0/0 is NaN, and with Xv = −0 the
 * other crossing is +∞ and the slab comes out empty. Stable: a slab with
 * Xv = 0 (either sign) is tested directly, P inside it or not, and never
 * divided by (Williams et al., 2005).
 */
static int intersect(const rs_object *o, vec3 P, vec3 V, real smin, rs_formula fm, rs_hit *hit,
                     rs_trace_object *tr)
{
    vec3 lo = o->u.box.min, hi = o->u.box.max;
    if (tr) {
        tr->method = fm == RS_FORMULA_NAIVE
                         ? N_("naive slabs: s = (min − Xp)/Xv, (max − Xp)/Xv per axis")
                         : N_("stable slabs: per axis, Xv = 0 tested without dividing");
        tr->substituted = "{s_near} ≤ s ≤ {s_far}";
        tr->derive = fm == RS_FORMULA_NAIVE ? derive_naive : derive_stable;
        rs_trace_vector(tr, "P", P);
        rs_trace_vector(tr, "V", V);
        rs_trace_vector(tr, "min", lo);
        rs_trace_vector(tr, "max", hi);
    }
    if (v3_dot(V, V) == 0) {
        if (tr)
            rs_record_miss(tr, N_("V = 0: no line to intersect"));
        return 0;
    }
    real s_near = -INFINITY, s_far = INFINITY;
    int in_axis = -1, out_axis = -1;
    real in_sign = 0, out_sign = 0;
    for (int i = 0; i < 3; i++) {
        real p = comp(P, i), v = comp(V, i);
        if (fm == RS_FORMULA_STABLE && v == 0) {
            if (p < comp(lo, i) || p > comp(hi, i)) {
                if (tr)
                    rs_record_miss(tr, N_("V ∥ a slab that P is outside: the line misses the box"));
                return 0;
            }
            continue;
        }
        real s0 = (comp(lo, i) - p) / v, s1 = (comp(hi, i) - p) / v;
        if (tr) {
            rs_trace_scalar(tr, slab_names[i][0], s0);
            rs_trace_scalar(tr, slab_names[i][1], s1);
        }
        real sign = -1; /* entering through the min face: normal −e_i */
        if (s0 > s1) {
            real t = s0;
            s0 = s1;
            s1 = t;
            sign = 1;
        }
        if (s0 > s_near) {
            s_near = s0;
            in_axis = i;
            in_sign = sign;
        }
        if (s1 < s_far) {
            s_far = s1;
            out_axis = i;
            out_sign = -sign;
        }
    }
    if (tr) {
        rs_trace_scalar(tr, "s_near", s_near);
        rs_trace_scalar(tr, "s_far", s_far);
    }
    if (!(s_near <= s_far) || in_axis < 0 || out_axis < 0) {
        if (tr)
            rs_record_miss(tr, in_axis < 0 || out_axis < 0 ? N_("a slab is NaN: no intersection")
                                   : N_("s_near > s_far: the slabs do not overlap, the line misses the box"));
        return 0;
    }
    real roots[2] = {s_near, s_far};
    int n = s_near == s_far ? 1 : 2;
    if (tr)
        for (int i = 0; i < n; i++)
            rs_trace_root(tr, roots[i]);
    int k = rs_first_ahead(roots, n, smin);
    if (k < 0) {
        if (tr)
            rs_record_miss(tr, rs_why_root(k, n, N_("both roots negative: the box is behind the observer"), ""));
        return 0;
    }
    int axis = k == 0 ? in_axis : out_axis;
    real sign = k == 0 ? in_sign : out_sign;
    hit->s = roots[k];
    hit->point = v3_at(P, V, roots[k]);
    hit->normal = v3(axis == 0 ? sign : 0, axis == 1 ? sign : 0, axis == 2 ? sign : 0);
    if (tr)
        rs_record_hit(tr, hit, rs_why_root(k, n, "", ""));
    return 1;
}

static int bounds(const rs_object *o, rs_bounds *b)
{
    b->min = o->u.box.min;
    b->max = o->u.box.max;
    return 1;
}

/* The twelve edges, its number at its centre: from each corner i, the edges
 * to the corners that differ from it in one more bit (x 1, y 2, z 4). */
static void outline(const rs_object *o, const rs_outline *out)
{
    const vec3 lo = o->u.box.min, hi = o->u.box.max;
    out->anchor(out->ctx, v3_scale(v3_add(lo, hi), (real)0.5));
    for (int i = 0; i < 8; i++)
        for (int b = 0; b < 3; b++) {
            const int j = i | (1 << b);
            if (j == i)
                continue;
            out->segment(out->ctx, v3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z),
                         v3(j & 1 ? hi.x : lo.x, j & 2 ? hi.y : lo.y, j & 4 ? hi.z : lo.z));
        }
}

const rs_kind_info rs_kind_box = {
    .name = N_("box"), /* the statement, and the kind's name shown (translated there) */
    .attrs = attrs,
    .nattrs = 2,
    .validate = validate,
    .intersect = intersect,
    .bounds = bounds,
    .equation = "min ≤ P + s·V ≤ max",
    .outline = outline,
};
