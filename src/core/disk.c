/*
 * disk.c — core: the flat disk, (X − C)·N = 0 with |X − C| ≤ r, and the
 * line P + s·V.
 *
 * The plane's linear a·s + b = 0 (a = N·V, b = N·(P − C)), then the root is
 * kept only if its point lies within r of C (docs/objects.md, "Disk"). The
 * normal of the hit is N as given, whichever side the ray comes from.
 */
#include "solve.h"
#include "msg.h"
#include "num.h"

static const rs_attr attrs[] = {
    {"center", RS_ATTR_VEC3, offsetof(rs_object, u.disk.center)},
    {"normal", RS_ATTR_VEC3, offsetof(rs_object, u.disk.normal)},
    {"radius", RS_ATTR_REAL, offsetof(rs_object, u.disk.radius)},
};

/* The normal must have a direction (it is stored unit length) and the
 * radius must be positive. */
static rs_status validate(rs_object *o, int *bad_attr, rs_error *e)
{
    vec3 N = o->u.disk.normal;
    real r = o->u.disk.radius;
    if (!(v3_dot(N, N) > 0) || !v3_isfinite(N)) {
        *bad_attr = 1;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0, "disk normal must not be the zero vector");
    }
    if (!(r > 0) || !isfinite(r)) {
        *bad_attr = 2;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "disk radius must be positive (got %s)", RS_G(r));
    }
    o->u.disk.normal = v3_norm(N);
    *bad_attr = -1;
    return RS_OK;
}

/* How a, b and the plane's root come from the inputs (step.h's rs_derive_line). */
static const rs_derive_line derive_naive[] = {
    {"d = −N·C = −{N}·{C} = {d}", N_("d: the textbook plane N·X + d = 0 through C")},
    {"a = N·V = {N}·{V} = {a}", NULL},
    {"b = N·P + d = {N}·{P} + {d} = {b}", NULL},
    {"s_plane = −b/a = −{b}/{a} = {s_plane}", N_("the plane's root: kept if its point X lies within r of C")},
    {"|X − C|² = |P + s·V − C|² = {|X − C|²},  r² = {r}²", NULL},
    {NULL, NULL}};
static const rs_derive_line derive_stable[] = {
    {"a = N·V = {N}·{V} = {a}", NULL},
    {"b = N·P + d = N·(P − C) = {N}·({P} − {C}) = {b}",
     N_("the textbook's N·P + d (d = −N·C), rearranged: N·P and N·C nearly cancel when P and C are far from the origin, P − C does not")},
    {"s_plane = −b/a = −{b}/{a} = {s_plane}", N_("the plane's root: kept if its point X lies within r of C")},
    {"|X − C|² = |P + s·V − C|² = {|X − C|²},  r² = {r}²", NULL},
    {NULL, NULL}};

/* As the plane (plane.c): the naive b = N·P + d, d = −N·C, cancels far from
 * the origin; the stable b = N·(P − C) does not. The plane's root is a term
 * "s_plane"; it becomes a root of the record only if it falls on the disk,
 * so that the roots are always points of the object itself. */
static int intersect(const rs_object *o, vec3 P, vec3 V, real smin, rs_formula fm, rs_hit *hit,
                     rs_trace_object *tr)
{
    vec3 C = o->u.disk.center, N = o->u.disk.normal;
    real r = o->u.disk.radius;
    real a = v3_dot(N, V), b;
    if (tr) {
        tr->method = fm == RS_FORMULA_NAIVE
                         ? N_("naive linear: N·X + d = 0, s = −(N·P + d)/(N·V), then |X − C|² ≤ r²")
                         : N_("stable linear: s = −N·(P − C)/(N·V), then |X − C|² ≤ r²");
        tr->substituted = "{a}·s + {b} = 0";
        tr->derive = fm == RS_FORMULA_NAIVE ? derive_naive : derive_stable;
        rs_trace_vector(tr, "P", P);
        rs_trace_vector(tr, "V", V);
        rs_trace_vector(tr, "C", C);
        rs_trace_vector(tr, "N", N);
        rs_trace_scalar(tr, "r", r);
    }
    if (fm == RS_FORMULA_NAIVE) {
        real d = -v3_dot(N, C);
        b = v3_dot(N, P) + d;
        if (tr)
            rs_trace_scalar(tr, "d", d);
    } else {
        b = v3_dot(N, v3_sub(P, C));
    }
    if (tr) {
        rs_trace_scalar(tr, "a", a);
        rs_trace_scalar(tr, "b", b);
    }
    if (a == 0) {
        if (tr)
            rs_record_miss(tr, N_("V ∥ disk: no intersection"));
        return 0;
    }
    real s = -b / a;
    vec3 X = v3_at(P, V, s);
    vec3 w = v3_sub(X, C);
    real d2 = v3_dot(w, w);
    int on = d2 <= r * r;
    if (tr) {
        rs_trace_scalar(tr, "s_plane", s);
        rs_trace_scalar(tr, "|X − C|²", d2);
        if (on)
            rs_trace_root(tr, s);
    }
    if (!on) {
        if (tr)
            rs_record_miss(tr, N_("outside the disk: |X − C|² > r²"));
        return 0;
    }
    if (!(s > smin)) {
        if (tr)
            rs_record_miss(tr, isnan(s) ? N_("s is NaN: no intersection")
                                        : s > 0 ? RS_WHY_CUT : N_("s ≤ 0: the disk is behind the observer"));
        return 0;
    }
    hit->s = s;
    hit->point = X;
    hit->normal = N;
    if (tr)
        rs_record_hit(tr, hit, N_("the one root, s > 0, inside the disk"));
    return 1;
}

/* Half the extent, along each axis, of a circle of radius r about unit axis A. */
static vec3 disc_extent(vec3 A, real r)
{
    return v3(r * r_sqrt(r_fabs(1 - A.x * A.x)), r * r_sqrt(r_fabs(1 - A.y * A.y)),
              r * r_sqrt(r_fabs(1 - A.z * A.z)));
}

static int bounds(const rs_object *o, rs_bounds *b)
{
    const vec3 e = disc_extent(o->u.disk.normal, o->u.disk.radius);
    b->min = v3_sub(o->u.disk.center, e);
    b->max = v3_add(o->u.disk.center, e);
    return 1;
}

/* A filled disc, its number at its centre. */
static void outline(const rs_object *o, const rs_outline *out)
{
    out->anchor(out->ctx, o->u.disk.center);
    out->disc(out->ctx, o->u.disk.center, o->u.disk.normal, o->u.disk.radius);
}

const rs_kind_info rs_kind_disk = {
    .name = N_("disk"), /* the statement, and the kind's name shown (translated there) */
    .attrs = attrs,
    .nattrs = 3,
    .validate = validate,
    .intersect = intersect,
    .bounds = bounds,
    .equation = "(P + s·V − C)·N = 0,  |P + s·V − C|² ≤ r²",
    .outline = outline,
};
