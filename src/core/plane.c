/*
 * plane.c — core: the infinite plane, (X − Q)·N = 0, and the line P + s·V.
 *
 * Substituting X = P + s·V gives the linear a·s + b = 0 with a = N·V and
 * b = N·(P − Q) (docs/objects.md, "Plane"). The normal of the hit is N as
 * given, whichever side the ray comes from.
 */
#include "solve.h"
#include "msg.h"

static const rs_attr attrs[] = {
    {"point", RS_ATTR_VEC3, offsetof(rs_object, u.plane.point)},
    {"normal", RS_ATTR_VEC3, offsetof(rs_object, u.plane.normal)},
};

/* The normal must have a direction; it is stored unit length. */
static rs_status validate(rs_object *o, int *bad_attr, rs_error *e)
{
    vec3 N = o->u.plane.normal;
    if (!(v3_dot(N, N) > 0) || !v3_isfinite(N)) {
        *bad_attr = 1;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "plane normal must not be the zero vector");
    }
    o->u.plane.normal = v3_norm(N);
    *bad_attr = -1;
    return RS_OK;
}

/* How a and b come from the inputs (step.h's rs_derive_line). */
static const rs_derive_line derive_naive[] = {
    {"(P + s·V − Q)·N = 0  ⇒  (N·V)·s + N·P + d = 0,  d = −N·Q", NULL},
    {"d = −N·Q = −{N}·{Q} = {d}", N_("d: the textbook plane N·X + d = 0 through Q")},
    {"a = N·V = {N}·{V} = {a}", NULL},
    {"b = N·P + d = {N}·{P} + {d} = {b}", NULL},
    {"s = −b/a = −{b}/{a}", NULL},
    {NULL, NULL}};
static const rs_derive_line derive_stable[] = {
    {"(P + s·V − Q)·N = 0  ⇒  (N·V)·s + N·(P − Q) = 0", NULL},
    {"a = N·V = {N}·{V} = {a}", NULL},
    {"b = N·P + d = N·(P − Q) = {N}·({P} − {Q}) = {b}",
     N_("the textbook's N·P + d (d = −N·Q), rearranged: N·P and N·Q nearly cancel when P and Q are far from the origin, P − Q does not")},
    {"s = −b/a = −{b}/{a}", NULL},
    {NULL, NULL}};

/*
 * b = N·(P − Q). Naive: the textbook plane N·X + d = 0 with d = −N·Q, so
 * b = N·P + d, a difference of two large numbers when P and Q are far from
 * the origin but near each other. Stable: P − Q first, a small vector formed
 * exactly when P and Q are close, then its dot product with N.
 */
static int intersect(const rs_object *o, vec3 P, vec3 V, real smin, rs_formula fm, rs_hit *hit,
                     rs_trace_object *tr)
{
    vec3 Q = o->u.plane.point, N = o->u.plane.normal;
    if (!tr && fm == RS_FORMULA_STABLE)
        return rs_plane_hit(Q, N, P, V, smin, hit);
    real a = v3_dot(N, V), b;
    if (tr) {
        tr->method = fm == RS_FORMULA_NAIVE ? N_("naive linear: N·X + d = 0, s = −(N·P + d)/(N·V)")
                                            : N_("stable linear: s = −N·(P − Q)/(N·V)");
        tr->substituted = "{a}·s + {b} = 0";
        tr->derive = fm == RS_FORMULA_NAIVE ? derive_naive : derive_stable;
        rs_trace_vector(tr, "P", P);
        rs_trace_vector(tr, "V", V);
        rs_trace_vector(tr, "Q", Q);
        rs_trace_vector(tr, "N", N);
    }
    if (fm == RS_FORMULA_NAIVE) {
        real d = -v3_dot(N, Q);
        b = v3_dot(N, P) + d;
        if (tr)
            rs_trace_scalar(tr, "d", d);
    } else {
        b = v3_dot(N, v3_sub(P, Q));
    }
    if (tr) {
        rs_trace_scalar(tr, "a", a);
        rs_trace_scalar(tr, "b", b);
    }
    if (a == 0) {
        if (tr)
            rs_record_miss(tr, N_("V ∥ plane: no intersection"));
        return 0;
    }
    real s = -b / a;
    if (tr)
        rs_trace_root(tr, s);
    if (!(s > smin)) {
        if (tr)
            rs_record_miss(tr, isnan(s) ? N_("s is NaN: no intersection")
                                        : s > 0 ? RS_WHY_CUT : N_("s ≤ 0: the plane is met behind the observer"));
        return 0;
    }
    hit->s = s;
    hit->point = v3_at(P, V, s);
    hit->normal = N;
    if (tr)
        rs_record_hit(tr, hit, N_("the one root, s > 0"));
    return 1;
}

/* The plane itself, without a number: the schematic draws a patch of it. */
static void outline(const rs_object *o, const rs_outline *out)
{
    out->plane(out->ctx, o->u.plane.point, o->u.plane.normal);
}

const rs_kind_info rs_kind_plane = {
    .name = N_("plane"), /* the statement, and the kind's name shown (translated there) */
    .attrs = attrs,
    .nattrs = 2,
    .validate = validate,
    .intersect = intersect,
    .equation = "(P + s·V − Q)·N = 0",
    .outline = outline,
};
