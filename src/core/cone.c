/*
 * cone.c — core: the finite cone of apex C, unit axis A (apex → base),
 * base radius r and height h, capped at the base, and the line P + s·V.
 *
 * Side: with Y = X − C and k = r/h, the radius at height Y·A is k·(Y·A), so
 * |Y|² − (Y·A)² = k²·(Y·A)², i.e. |Y|² = m·(Y·A)² with m = 1 + k², and
 * 0 ≤ Y·A ≤ h. Cap: the disk Y·A = h of radius r. Substituting X = P + s·V
 * with f = P − C gives a·s² + b·s + c = 0 with a = V·V − m·(V·A)²,
 * b = 2·(V·f − m·(V·A)(f·A)), c = f·f − m·(f·A)² (docs/objects.md, "Cone").
 *
 * Stable: an observer far from the cone (|f| > 2(h + r)) first moves the
 * line's origin to its point nearest the apex, P' = P + s0·V, as the torus
 * does, so the coefficients are of the cone's size and not of |f|²; the
 * coefficients are compensated dot products (rs_dot2); a line that passes
 * the apex within the rounding of P' goes through it (f' = 0); and a Δ
 * rounded just below zero is the apex's double root (rs_discriminant_clamped).
 */
#include "solve.h"
#include "msg.h"
#include "num.h"

static const rs_attr attrs[] = {
    {"apex", RS_ATTR_VEC3, offsetof(rs_object, u.cone.apex)},
    {"axis", RS_ATTR_VEC3, offsetof(rs_object, u.cone.axis)},
    {"radius", RS_ATTR_REAL, offsetof(rs_object, u.cone.radius)},
    {"height", RS_ATTR_REAL, offsetof(rs_object, u.cone.height)},
};

/* A direction for the axis (stored unit), and a positive radius and height. */
static rs_status validate(rs_object *o, int *bad_attr, rs_error *e)
{
    vec3 A = o->u.cone.axis;
    real r = o->u.cone.radius, h = o->u.cone.height;
    if (!(v3_dot(A, A) > 0) || !v3_isfinite(A)) {
        *bad_attr = 1;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0, "cone axis must not be the zero vector");
    }
    if (!(r > 0) || !isfinite(r)) {
        *bad_attr = 2;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "cone radius must be positive (got %s)", RS_G(r));
    }
    if (!(h > 0) || !isfinite(h)) {
        *bad_attr = 3;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "cone height must be positive (got %s)", RS_G(h));
    }
    o->u.cone.axis = v3_norm(A);
    *bad_attr = -1;
    return RS_OK;
}

/* The outward normal of the side at Y = X − C: the gradient of
 * |Y|² − m·(Y·A)², which vanishes only at the apex; there the axis
 * pointing away from the base is used. */
static vec3 side_normal(vec3 Y, vec3 A, real m)
{
    vec3 g = v3_sub(Y, v3_scale(A, m * v3_dot(Y, A)));
    return v3_dot(g, g) > 0 ? v3_norm(g) : v3_neg(A);
}

/*
 * Stable: Kahan's compensated discriminant, clamped at a double root
 * (solve.c), and the q-form roots, which keep the near root accurate when a
 * is tiny, i.e. when V is almost parallel to a line of the cone: the naive
 * (−b + √Δ)/2a then divides a difference of two nearly equal numbers by a
 * number near zero. When a is exactly 0 the equation is linear, b·s + c = 0,
 * in both families.
 */
static int side_roots(real a, real b, real c, rs_formula fm, real s[2], rs_trace_object *tr)
{
    if (a == 0) {
        if (tr)
            rs_trace_scalar(tr, "Δ", b * b);
        if (b == 0)
            return 0;
        s[0] = -c / b;
        return 1;
    }
    real disc = rs_discriminant_clamped(a, b, c, fm);
    if (tr)
        rs_trace_scalar(tr, "Δ", disc);
    if (!(disc >= 0))
        return 0;
    return rs_quadratic_roots(a, b, c, disc, fm, s);
}

/* The coefficients of the side's quadratic for the line f + t·V (f relative
 * to the apex): as written (naive) or by compensated dot products. */
static void coefficients(vec3 f, vec3 V, vec3 A, real m, rs_formula fm, real q[3])
{
    real fa = v3_dot(f, A), va = v3_dot(V, A);
    if (fm == RS_FORMULA_NAIVE) {
        q[0] = v3_dot(V, V) - m * va * va;
        q[1] = 2 * (v3_dot(V, f) - m * va * fa);
        q[2] = v3_dot(f, f) - m * fa * fa;
        return;
    }
    const real vx[4] = {V.x, V.y, V.z, m * va}, vy[4] = {V.x, V.y, V.z, -va};
    const real fx[4] = {f.x, f.y, f.z, m * fa}, fy[4] = {f.x, f.y, f.z, -fa};
    q[0] = rs_dot2(vx, vy, 4);
    q[1] = 2 * rs_dot2(fx, vy, 4);
    q[2] = rs_dot2(fx, fy, 4);
}

/* How m, the side's a, b, c and Δ and the cap's root come from the inputs
 * (step.h's rs_derive_line). */
#define CONE_M {"m = 1 + r²/h² = 1 + {r}²/{h}² = {m}", N_("m: the cone's slope, from |Y|² = m·(Y·A)², Y = f + s·V")}
#define CONE_ABC {"a = V·V − m·(V·A)² = {V}·{V} − {m}·({V}·{A})² = {a}", NULL}, \
    {"b = 2·(V·f − m·(V·A)·(f·A)) = 2·({V}·{f} − {m}·({V}·{A})·({f}·{A})) = {b}", NULL}, \
    {"c = f·f − m·(f·A)² = {f}·{f} − {m}·({f}·{A})² = {c}", NULL}
static const rs_derive_line derive_naive[] = {
    CONE_M,
    {"f = P − C = {P} − {C} = {f}", N_("f: the vector from the apex C to the ray's origin P")},
    CONE_ABC,
    {"Δ = b² − 4ac = {b}² − 4·{a}·{c} = {Δ}", NULL},
    {"s_base = (h − f·A)/(V·A) = ({h} − {f}·{A})/({V}·{A}) = {s_base}", NULL},
    {NULL, NULL}};
static const rs_derive_line derive_stable[] = {
    CONE_M,
    {"f = P + s0·V − C = {P} + {s0}·{V} − {C} = {f}",
     N_("f: from the apex C to the line's origin, moved by s0 to the point nearest C when P is far, so that a, b, c are of the cone's size (s = t + s0)")},
    CONE_ABC,
    {"Δ = b² − 4ac = {b}² − 4·{a}·{c} = {Δ}",
     N_("the textbook's Δ, each product compensated (Kahan); a Δ just below 0 is the apex's double root")},
    {"s_base = s0 + (h − f·A)/(V·A) = {s0} + ({h} − {f}·{A})/({V}·{A}) = {s_base}", NULL},
    {NULL, NULL}};

static int intersect(const rs_object *o, vec3 P, vec3 V, real smin, rs_formula fm, rs_hit *hit,
                     rs_trace_object *tr)
{
    vec3 C = o->u.cone.apex, A = o->u.cone.axis;
    real r = o->u.cone.radius, h = o->u.cone.height;
    real k = r / h, m = 1 + k * k;
    real al = v3_dot(V, V);
    vec3 f = v3_sub(P, C);
    /* s0 = 0 keeps the origin at P; otherwise P' = P + s0·V is the point of
     * the line nearest the apex, and every t below is s − s0. */
    real s0 = 0;
    const real lf = v3_len(f);
    if (fm != RS_FORMULA_NAIVE && al > 0) {
        const real sn = -v3_dot(f, V) / al;
        vec3 f0 = v3_add(f, v3_scale(V, sn));
        const real l0 = v3_len(f0);
        /* Far away, or passing the apex within an eighth of |f|: solved
         * about the point nearest the apex, where the cone is homogeneous
         * (a, b, c scale as 1, |f0|, |f0|²) and the roots near the apex are
         * as exact as f0 itself. f0 carries the rounding of f + s0·V, a few
         * ε of |f|: a line that close to the apex is a line through it. */
        if (lf > 2 * (h + r) || l0 <= lf / 8) {
            s0 = sn;
            f = l0 <= 8 * RS_REAL_EPS * lf ? v3(0, 0, 0) : f0;
        }
    }
    real fa = v3_dot(f, A), va = v3_dot(V, A);
    real q[3];
    coefficients(f, V, A, m, fm, q);
    real a = q[0], b = q[1], c = q[2];
    if (tr) {
        tr->method = fm == RS_FORMULA_NAIVE
                         ? N_("naive quadratic for the side, (−b ± √Δ)/2a, Δ = b² − 4ac; cap as a plane")
                         : N_("stable quadratic for the side: origin moved near the apex when far "
                           "(s = t + s0), compensated coefficients and Δ, s = q/a and c/q; "
                           "cap as a plane");
        tr->substituted = fm == RS_FORMULA_NAIVE ? "{a}·s² + {b}·s + {c} = 0"
                                                 : "{a}·t² + {b}·t + {c} = 0,  s = t + {s0}";
        tr->derive = fm == RS_FORMULA_NAIVE ? derive_naive : derive_stable;
        rs_trace_vector(tr, "P", P);
        rs_trace_vector(tr, "V", V);
        rs_trace_vector(tr, "C", C);
        rs_trace_vector(tr, "A", A);
        rs_trace_scalar(tr, "r", r);
        rs_trace_scalar(tr, "h", h);
        rs_trace_scalar(tr, "m", m);
        if (fm != RS_FORMULA_NAIVE)
            rs_trace_scalar(tr, "s0", s0);
        rs_trace_vector(tr, "f", f);
        rs_trace_scalar(tr, "a", a);
        rs_trace_scalar(tr, "b", b);
        rs_trace_scalar(tr, "c", c);
    }
    if (al == 0) {
        if (tr)
            rs_record_miss(tr, N_("V = 0: no line to intersect"));
        return 0;
    }
    rs_cand l[RS_CAND_MAX];
    int n = 0;
    real t[2];
    int ns = side_roots(a, b, c, fm, t, tr);
    for (int i = 0; i < ns; i++) {
        real y = fa + t[i] * va; /* height along the axis; y < 0 is the mirrored cone */
        if (y >= 0 && y <= h)
            rs_cand_insert(l, &n, (rs_cand){s0 + t[i], side_normal(v3_add(f, v3_scale(V, t[i])), A, m)});
    }
    if (va != 0) { /* the base cap Y·A = h */
        real tc = (h - fa) / va;
        vec3 Y = v3_add(f, v3_scale(V, tc));
        vec3 w = v3_sub(Y, v3_scale(A, v3_dot(Y, A)));
        if (tr)
            rs_trace_scalar(tr, "s_base", s0 + tc);
        if (v3_dot(w, w) <= r * r)
            rs_cand_insert(l, &n, (rs_cand){s0 + tc, A});
    }
    const int got = rs_cand_close(l, n, P, V, smin,
                                  N_("all roots negative: the cone is behind the observer"),
                                  N_("the line misses the cone"), hit, tr);
    /* The stable root's point lies within a few ε of |P − C| + h + r of the
     * surface (docs/objects.md, "Cone"): the bound a secondary ray's start
     * must clear. */
    if (got && fm != RS_FORMULA_NAIVE)
        hit->err = 4 * RS_REAL_EPS * (lf + 5 * (h + r));
    return got;
}

/* Half the extent, along each axis, of a circle of radius r about unit axis A. */
static vec3 disc_extent(vec3 A, real r)
{
    return v3(r * r_sqrt(r_fabs(1 - A.x * A.x)), r * r_sqrt(r_fabs(1 - A.y * A.y)),
              r * r_sqrt(r_fabs(1 - A.z * A.z)));
}

/* The base circle's box, joined with the apex. */
static int bounds(const rs_object *o, rs_bounds *b)
{
    const vec3 A = o->u.cone.axis, e = disc_extent(A, o->u.cone.radius);
    const vec3 p = o->u.cone.apex, q = v3_at(p, A, o->u.cone.height);
    b->min = v3(rs_rmin(p.x, q.x - e.x), rs_rmin(p.y, q.y - e.y), rs_rmin(p.z, q.z - e.z));
    b->max = v3(rs_rmax(p.x, q.x + e.x), rs_rmax(p.y, q.y + e.y), rs_rmax(p.z, q.z + e.z));
    return 1;
}

/* The rim of the base and eight lines from the apex to it, its number at the apex. */
static void outline(const rs_object *o, const rs_outline *out)
{
    const vec3 P = o->u.cone.apex, A = o->u.cone.axis, B = v3_add(P, v3_scale(A, o->u.cone.height));
    const real r = o->u.cone.radius;
    out->anchor(out->ctx, P);
    out->circle(out->ctx, B, A, r);
    vec3 b;
    const vec3 a = rs_outline_across(A, &b);
    for (int i = 0; i < 8; i++) {
        const real th = (real)i / 8 * 2 * RS_PI;
        out->segment(out->ctx, P, v3_add(B, v3_add(v3_scale(a, r * r_cos(th)), v3_scale(b, r * r_sin(th)))));
    }
}

const rs_kind_info rs_kind_cone = {
    .name = N_("cone"), /* the statement, and the kind's name shown (translated there) */
    .attrs = attrs,
    .nattrs = 4,
    .validate = validate,
    .intersect = intersect,
    .bounds = bounds,
    .equation = N_("|Y|² = (1 + r²/h²)·(Y·A)², 0 ≤ Y·A ≤ h, cap Y·A = h; Y = P + s·V − C"), /* words in it: a message */
    .outline = outline,
};
