/*
 * sphere.c — core: the sphere, |X − C|² = r², and the line P + s·V.
 *
 * Substituting X = P + s·V gives a·s² + b·s + c = 0 with f = P − C,
 * a = V·V, b = 2·V·f, c = f·f − r² (docs/objects.md, "Sphere").
 * Stable: c and b by the compensated dot product (rs_dot2), since c is the
 * difference of two nearly equal numbers whenever the observer is close to
 * the surface of a large sphere (|f| ≈ r); Δ from the offset l.
 */
#include "solve.h"
#include "kernel.h"
#include "msg.h"
#include "num.h"

static const rs_attr attrs[] = {
    {"center", RS_ATTR_VEC3, offsetof(rs_object, u.sphere.center)},
    {"radius", RS_ATTR_REAL, offsetof(rs_object, u.sphere.radius)},
};

/* A sphere needs a positive, finite radius; the centre can be anything. */
static rs_status validate(rs_object *o, int *bad_attr, rs_error *e)
{
    real r = o->u.sphere.radius;
    if (!(r > 0) || !isfinite(r)) {
        *bad_attr = 1;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "sphere radius must be positive (got %s)", RS_G(r));
    }
    *bad_attr = -1;
    return RS_OK;
}

/* How a, b, c and Δ come from the inputs (step.h's rs_derive_line): the
 * textbook's in the naive family; the stable one shows the textbook's Δ
 * beside the form it computes, and why. The roots' formulas are the
 * method's (the q-form, solve.c). */
#define F_LINE {"f = P − C = {P} − {C} = {f}", N_("f: the vector from the centre C to the ray's origin P")}
#define EXPAND {"|f + s·V|² = r²  ⇒  (V·V)·s² + 2·(V·f)·s + f·f − r² = 0", NULL}
#define ABC {"a = V·V = {V}·{V} = {a}", NULL}, {"b = 2·V·f = 2·{V}·{f} = {b}", NULL}, \
            {"c = f·f − r² = {f}·{f} − {r}² = {c}", NULL}
static const rs_derive_line derive_naive[] = {
    F_LINE, EXPAND, ABC,
    {"Δ = b² − 4ac = {b}² − 4·{a}·{c} = {Δ}", NULL},
    {NULL, NULL}};
static const rs_derive_line derive_stable[] = {
    F_LINE, EXPAND, ABC,
    {"l = f − (b/2a)·V = {l}",
     N_("l: the part of f perpendicular to V, from C to the line")},
    {"Δ = b² − 4ac = 4a·(r² − |l|²) = 4·{a}·({r}² − |{l}|²) = {Δ}",
     N_("rearranged: b² and 4ac nearly cancel, r² − |l|² does not")},
    {NULL, NULL}};

/*
 * The discriminant Δ = b² − 4ac. Naive: as written, which cancels
 * catastrophically when the sphere is small and far (b² ≈ 4ac, and c itself
 * has already lost r² against f·f). Stable (Haines et al., Ray Tracing Gems,
 * ch. 7): Δ = 4a·(r² − |l|²) where l = f − (V·f / V·V)·V is the vector from
 * C to the point of the line nearest to it, so Δ is formed from the small
 * quantities that decide a hit, never from the difference of two large ones
 * (rs_sphere_disc, kernel.h, which the packet lanes run too).
 */
static real discriminant(vec3 f, vec3 V, real a, real b, real c, real r, rs_formula fm,
                         rs_trace_object *tr)
{
    if (fm == RS_FORMULA_NAIVE)
        return b * b - 4 * a * c;
    vec3 l;
    const real disc =
        rs_sphere_disc(f.x, f.y, f.z, V.x, V.y, V.z, a, v3_dot(V, f), r, &l.x, &l.y, &l.z);
    if (tr)
        rs_trace_vector(tr, "l", l);
    return disc;
}

static int intersect(const rs_object *o, vec3 P, vec3 V, real smin, rs_formula fm, rs_hit *hit,
                     rs_trace_object *tr)
{
    vec3 C = o->u.sphere.center;
    real r = o->u.sphere.radius;
    vec3 f = v3_sub(P, C);
    real a = v3_dot(V, V), b, c;
    if (fm == RS_FORMULA_NAIVE) {
        b = 2 * v3_dot(V, f);
        c = v3_dot(f, f) - r * r;
    } else {
        const real fx[4] = {f.x, f.y, f.z, r}, fy[4] = {f.x, f.y, f.z, -r};
        const real vx[3] = {V.x, V.y, V.z};
        b = 2 * rs_dot2(vx, fx, 3);
        c = rs_dot2(fx, fy, 4);
    }
    if (tr) {
        tr->method = fm == RS_FORMULA_NAIVE
                         ? N_("naive quadratic: s = (−b ± √Δ)/2a, Δ = b² − 4ac")
                         : N_("stable quadratic: b, c by compensated dot products, "
                           "Δ = b² − 4ac as 4a·(r² − |l|²), q = −(b + sign(b)·√Δ)/2, s = q/a and c/q");
        tr->substituted = "{a}·s² + {b}·s + {c} = 0";
        tr->derive = fm == RS_FORMULA_NAIVE ? derive_naive : derive_stable;
        rs_trace_vector(tr, "P", P);
        rs_trace_vector(tr, "V", V);
        rs_trace_vector(tr, "C", C);
        rs_trace_scalar(tr, "r", r);
        rs_trace_vector(tr, "f", f);
    }
    if (a == 0) {
        if (tr)
            rs_record_miss(tr, N_("V = 0: no line to intersect"));
        return 0;
    }
    real disc = discriminant(f, V, a, b, c, r, fm, tr);
    if (tr) {
        rs_trace_scalar(tr, "a", a);
        rs_trace_scalar(tr, "b", b);
        rs_trace_scalar(tr, "c", c);
        rs_trace_scalar(tr, "Δ", disc);
    }
    if (!(disc >= 0)) {
        if (tr)
            rs_record_miss(tr, isnan(disc) ? N_("Δ is NaN: no intersection")
                                           : N_("Δ < 0: the line misses the sphere"));
        return 0;
    }
    real s[2];
    int n = rs_quadratic_roots(a, b, c, disc, fm, s);
    if (tr)
        for (int i = 0; i < n; i++)
            rs_trace_root(tr, s[i]);
    const char *why;
    if (s[0] > smin)
        why = n == 1 ? N_("Δ = 0: the line touches the sphere (one double root)")
                     : N_("nearest root with s > 0");
    else if (s[n - 1] > smin)
        why = N_("origin inside: the far root");
    else if (s[n - 1] > 0)
        why = RS_WHY_CUT;
    else
        why = n == 1 ? N_("Δ = 0: the line touches the sphere behind the observer")
                     : N_("both roots negative: the sphere is behind the observer");
    real sh = rs_sphere_root(s[0], s[1], disc, smin);
    if (!(sh > smin)) {
        if (tr)
            rs_record_miss(tr, why);
        return 0;
    }
    hit->s = sh;
    hit->point = v3_at(P, V, sh);
    const vec3 d = v3_sub(hit->point, C);
    real len;
    rs_unit(d.x, d.y, d.z, &len, &hit->normal.x, &hit->normal.y, &hit->normal.z);
    if (tr)
        rs_record_hit(tr, hit, why);
    return 1;
}

/* The box of side 2r about C. */
static int bounds(const rs_object *o, rs_bounds *b)
{
    const vec3 r = v3(o->u.sphere.radius, o->u.sphere.radius, o->u.sphere.radius);
    b->min = v3_sub(o->u.sphere.center, r);
    b->max = v3_add(o->u.sphere.center, r);
    return 1;
}

/* The shadow ray's test: the same stable roots as intersect, without the
 * normal or a record; any root in (RS_S_MIN, smax) blocks. */
static int any_hit(const rs_object *o, vec3 P, vec3 V, real smax, rs_formula fm)
{
    vec3 f = v3_sub(P, o->u.sphere.center);
    real r = o->u.sphere.radius;
    real a = v3_dot(V, V), b = 2 * v3_dot(V, f), c = v3_dot(f, f) - r * r;
    if (a == 0)
        return 0;
    real disc = discriminant(f, V, a, b, c, r, fm, NULL);
    if (!(disc >= 0))
        return 0;
    real s[2];
    rs_quadratic_roots(a, b, c, disc, fm, s);
    return rs_sphere_blocks(s[0], s[1], disc, RS_S_MIN, smax);
}

/* A solid ball, its number above its top. */
static void outline(const rs_object *o, const rs_outline *out)
{
    out->anchor(out->ctx, v3_add(o->u.sphere.center, v3(0, o->u.sphere.radius, 0)));
    out->ball(out->ctx, o->u.sphere.center, o->u.sphere.radius);
}

const rs_kind_info rs_kind_sphere = {
    .name = N_("sphere"), /* the statement, and the kind's name shown (translated there) */
    .attrs = attrs,
    .nattrs = 2,
    .validate = validate,
    .intersect = intersect,
    .bounds = bounds,
    .any_hit = any_hit,
    .equation = "|P + s·V − C|² = r²",
    .outline = outline,
};
