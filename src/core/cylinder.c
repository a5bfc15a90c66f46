/*
 * cylinder.c — core: the finite capped cylinder of base centre C, unit axis
 * A, radius r and height h, and the line P + s·V.
 *
 * Side: |Y − (Y·A)·A|² = r² with Y = X − C and 0 ≤ Y·A ≤ h. Caps: the disks
 * Y·A = 0 and Y·A = h of radius r. Substituting X = P + s·V into the side
 * with f = P − C and the parts across the axis V⊥ = V − (V·A)·A,
 * f⊥ = f − (f·A)·A gives a·s² + b·s + c = 0, a = V⊥·V⊥, b = 2·V⊥·f⊥,
 * c = f⊥·f⊥ − r² (docs/objects.md, "Cylinder").
 */
#include "solve.h"
#include "msg.h"
#include "num.h"

static const rs_attr attrs[] = {
    {"base", RS_ATTR_VEC3, offsetof(rs_object, u.cylinder.base)},
    {"axis", RS_ATTR_VEC3, offsetof(rs_object, u.cylinder.axis)},
    {"radius", RS_ATTR_REAL, offsetof(rs_object, u.cylinder.radius)},
    {"height", RS_ATTR_REAL, offsetof(rs_object, u.cylinder.height)},
};

/* A direction for the axis (stored unit), and a positive radius and height. */
static rs_status validate(rs_object *o, int *bad_attr, rs_error *e)
{
    vec3 A = o->u.cylinder.axis;
    real r = o->u.cylinder.radius, h = o->u.cylinder.height;
    if (!(v3_dot(A, A) > 0) || !v3_isfinite(A)) {
        *bad_attr = 1;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0, "cylinder axis must not be the zero vector");
    }
    if (!(r > 0) || !isfinite(r)) {
        *bad_attr = 2;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "cylinder radius must be positive (got %s)", RS_G(r));
    }
    if (!(h > 0) || !isfinite(h)) {
        *bad_attr = 3;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "cylinder height must be positive (got %s)", RS_G(h));
    }
    o->u.cylinder.axis = v3_norm(A);
    *bad_attr = -1;
    return RS_OK;
}

/*
 * The side's Δ. Naive: b² − 4ac. Stable: as for the sphere (Haines et al.),
 * but across the axis: l = f⊥ − (V⊥·f⊥ / a)·V⊥ is the offset from the axis
 * of the line's point nearest to it, Δ = 4a·(r − |l|)·(r + |l|).
 */
static real side_discriminant(vec3 fp, vec3 Vp, real a, real b, real c, real r, rs_formula fm,
                              rs_trace_object *tr)
{
    if (fm == RS_FORMULA_NAIVE)
        return b * b - 4 * a * c;
    const vec3 lv = v3_sub(fp, v3_scale(Vp, v3_dot(Vp, fp) / a));
    if (tr)
        rs_trace_vector(tr, "l", lv);
    real l = v3_len(lv);
    return 4 * a * (r - l) * (r + l);
}

/* How the side's a, b, c and Δ and the caps' roots come from the inputs
 * (step.h's rs_derive_line). */
#define PERP {"f = P − C = {P} − {C} = {f}", N_("f: the vector from the base's centre C to the ray's origin P")}, \
             {"f⊥ = f − (f·A)·A = {f⊥}", N_("f⊥, V⊥: the parts of f and V across the axis A")}, \
             {"V⊥ = V − (V·A)·A = {V⊥}", NULL}, \
             {"|f⊥ + s·V⊥|² = r²  ⇒  (V⊥·V⊥)·s² + 2·(V⊥·f⊥)·s + f⊥·f⊥ − r² = 0", NULL}, \
             {"a = V⊥·V⊥ = {V⊥}·{V⊥} = {a}", NULL}, {"b = 2·V⊥·f⊥ = 2·{V⊥}·{f⊥} = {b}", NULL}, \
             {"c = f⊥·f⊥ − r² = {f⊥}·{f⊥} − {r}² = {c}", NULL}
#define CAPS {"s_base = −(f·A)/(V·A) = −({f}·{A})/({V}·{A}) = {s_base}", NULL}, \
             {"s_top = (h − f·A)/(V·A) = ({h} − {f}·{A})/({V}·{A}) = {s_top}", NULL}
static const rs_derive_line derive_naive[] = {
    PERP,
    {"Δ = b² − 4ac = {b}² − 4·{a}·{c} = {Δ}", NULL},
    CAPS,
    {NULL, NULL}};
static const rs_derive_line derive_stable[] = {
    PERP,
    {"l = f⊥ − (b/2a)·V⊥ = {l}", N_("l: from the axis to the line's point nearest it")},
    {"Δ = b² − 4ac = 4a·(r − |l|)·(r + |l|) = 4·{a}·({r} − |{l}|)·({r} + |{l}|) = {Δ}",
     N_("rearranged: b² and 4ac nearly cancel, r − |l| does not")},
    CAPS,
    {NULL, NULL}};

static int intersect(const rs_object *o, vec3 P, vec3 V, real smin, rs_formula fm, rs_hit *hit,
                     rs_trace_object *tr)
{
    vec3 C = o->u.cylinder.base, A = o->u.cylinder.axis;
    real r = o->u.cylinder.radius, h = o->u.cylinder.height;
    vec3 f = v3_sub(P, C);
    real fa = v3_dot(f, A), va = v3_dot(V, A);
    vec3 fp = v3_sub(f, v3_scale(A, fa)), Vp = v3_sub(V, v3_scale(A, va));
    real a = v3_dot(Vp, Vp), b, c;
    if (fm == RS_FORMULA_NAIVE) {
        b = 2 * v3_dot(Vp, fp);
        c = v3_dot(fp, fp) - r * r;
    } else { /* c cancels when the observer is near the side of a wide cylinder */
        const real fx[4] = {fp.x, fp.y, fp.z, r}, fy[4] = {fp.x, fp.y, fp.z, -r};
        const real vx[3] = {Vp.x, Vp.y, Vp.z};
        b = 2 * rs_dot2(vx, fx, 3);
        c = rs_dot2(fx, fy, 4);
    }
    if (tr) {
        tr->method = fm == RS_FORMULA_NAIVE
                         ? N_("naive quadratic for the side, (−b ± √Δ)/2a; caps as planes")
                         : N_("stable quadratic for the side, compensated b and c, "
                           "Δ = b² − 4ac as 4a·(r − |l|)·(r + |l|), s = q/a and c/q; caps as planes");
        tr->substituted = "{a}·s² + {b}·s + {c} = 0";
        tr->derive = fm == RS_FORMULA_NAIVE ? derive_naive : derive_stable;
        rs_trace_vector(tr, "P", P);
        rs_trace_vector(tr, "V", V);
        rs_trace_vector(tr, "C", C);
        rs_trace_vector(tr, "A", A);
        rs_trace_scalar(tr, "r", r);
        rs_trace_scalar(tr, "h", h);
        rs_trace_vector(tr, "f", f);
        rs_trace_vector(tr, "f⊥", fp);
        rs_trace_vector(tr, "V⊥", Vp);
        rs_trace_scalar(tr, "a", a);
        rs_trace_scalar(tr, "b", b);
        rs_trace_scalar(tr, "c", c);
    }
    if (v3_dot(V, V) == 0) {
        if (tr)
            rs_record_miss(tr, N_("V = 0: no line to intersect"));
        return 0;
    }
    rs_cand l[RS_CAND_MAX];
    int n = 0;
    /* The side, unless V ∥ A (a = 0): then the line never crosses it. */
    if (a > 0) {
        real disc = side_discriminant(fp, Vp, a, b, c, r, fm, tr);
        if (tr)
            rs_trace_scalar(tr, "Δ", disc);
        if (disc >= 0) {
            real s[2];
            int m = rs_quadratic_roots(a, b, c, disc, fm, s);
            for (int i = 0; i < m; i++) {
                real y = fa + s[i] * va; /* height of the point above the base */
                if (y >= 0 && y <= h)
                    rs_cand_insert(l, &n, (rs_cand){s[i], v3_norm(v3_add(fp, v3_scale(Vp, s[i])))});
            }
        }
    }
    /* The caps Y·A = 0 and Y·A = h, unless V ⊥ A. */
    if (va != 0) {
        real sc[2] = {-fa / va, (h - fa) / va};
        if (tr) {
            rs_trace_scalar(tr, "s_base", sc[0]);
            rs_trace_scalar(tr, "s_top", sc[1]);
        }
        for (int i = 0; i < 2; i++) {
            vec3 w = v3_add(fp, v3_scale(Vp, sc[i]));
            if (v3_dot(w, w) <= r * r)
                rs_cand_insert(l, &n, (rs_cand){sc[i], i == 0 ? v3_neg(A) : A});
        }
    }
    return rs_cand_close(l, n, P, V, smin,
                         N_("all roots negative: the cylinder is behind the observer"),
                         N_("the line misses the cylinder"), hit, tr);
}

/* Half the extent, along each axis, of a circle of radius r about unit axis A. */
static vec3 disc_extent(vec3 A, real r)
{
    return v3(r * r_sqrt(r_fabs(1 - A.x * A.x)), r * r_sqrt(r_fabs(1 - A.y * A.y)),
              r * r_sqrt(r_fabs(1 - A.z * A.z)));
}

/* The boxes of the two end circles, joined. */
static int bounds(const rs_object *o, rs_bounds *b)
{
    const vec3 A = o->u.cylinder.axis, e = disc_extent(A, o->u.cylinder.radius);
    const vec3 p = o->u.cylinder.base, q = v3_at(p, A, o->u.cylinder.height);
    b->min = v3_sub(v3(rs_rmin(p.x, q.x), rs_rmin(p.y, q.y), rs_rmin(p.z, q.z)), e);
    b->max = v3_add(v3(rs_rmax(p.x, q.x), rs_rmax(p.y, q.y), rs_rmax(p.z, q.z)), e);
    return 1;
}

/* The two rims and eight lines along the side, its number at the base. */
static void outline(const rs_object *o, const rs_outline *out)
{
    const vec3 B = o->u.cylinder.base, A = o->u.cylinder.axis, T = v3_add(B, v3_scale(A, o->u.cylinder.height));
    const real r = o->u.cylinder.radius;
    out->anchor(out->ctx, B);
    out->circle(out->ctx, B, A, r);
    out->circle(out->ctx, T, A, r);
    vec3 b;
    const vec3 a = rs_outline_across(A, &b);
    for (int i = 0; i < 8; i++) {
        const real th = (real)i / 8 * 2 * RS_PI;
        const vec3 d = v3_add(v3_scale(a, r * r_cos(th)), v3_scale(b, r * r_sin(th)));
        out->segment(out->ctx, v3_add(B, d), v3_add(T, d));
    }
}

const rs_kind_info rs_kind_cylinder = {
    .name = N_("cylinder"), /* the statement, and the kind's name shown (translated there) */
    .attrs = attrs,
    .nattrs = 4,
    .validate = validate,
    .intersect = intersect,
    .bounds = bounds,
    .equation = N_("|Y − (Y·A)·A|² = r², 0 ≤ Y·A ≤ h, caps Y·A ∈ {0, h}; Y = P + s·V − C"), /* words in it: a message */
    .outline = outline,
};
