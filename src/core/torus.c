/*
 * torus.c — core: the torus of centre C, unit axis A, major radius R and
 * minor radius r, and the line P + s·V.
 *
 * Layer: core (C11 + libm). Depends on object.h, solve.h, trace.h.
 *
 * With Y = X − C: (|Y|² + R² − r²)² = 4R²·(|Y|² − (Y·A)²). Substituting
 * Y = f + s·V (f = P − C) gives a quartic in s (docs/objects.md, "Torus").
 * Stable: the line's origin is first moved to its point nearest C, the
 * quartic is solved there by isolating its roots between the critical
 * points, and every root is polished by Newton on the torus's own equation.
 * Naive: the quartic from P itself, by Ferrari's formula.
 */
#include "solve.h"
#include "msg.h"
#include "num.h"

static const rs_attr attrs[] = {
    {"center", RS_ATTR_VEC3, offsetof(rs_object, u.torus.center)},
    {"axis", RS_ATTR_VEC3, offsetof(rs_object, u.torus.axis)},
    {"major", RS_ATTR_REAL, offsetof(rs_object, u.torus.major)},
    {"minor", RS_ATTR_REAL, offsetof(rs_object, u.torus.minor)},
};

/* A direction for the axis (stored unit), 0 < r ≤ R: with r > R the tube
 * passes through the axis and the surface intersects itself. */
static rs_status validate(rs_object *o, int *bad_attr, rs_error *e)
{
    vec3 A = o->u.torus.axis;
    real R = o->u.torus.major, r = o->u.torus.minor;
    if (!(v3_dot(A, A) > 0) || !v3_isfinite(A)) {
        *bad_attr = 1;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0, "torus axis must not be the zero vector");
    }
    if (!(R > 0) || !isfinite(R)) {
        *bad_attr = 2;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "torus major radius must be positive (got %s)", RS_G(R));
    }
    if (!(r > 0) || !isfinite(r)) {
        *bad_attr = 3;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "torus minor radius must be positive (got %s)", RS_G(r));
    }
    if (r > R) {
        *bad_attr = 3;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "torus minor radius %s must not exceed the major radius %s",
                            RS_G(r), RS_G(R));
    }
    o->u.torus.axis = v3_norm(A);
    *bad_attr = -1;
    return RS_OK;
}

/*
 * Coefficients c[0..4] of the quartic in s for the line f + s·V (f relative
 * to C). With α = V·V, β = 2·f·V, γ = f·f, e = γ + R² − r², va = V·A,
 * fa = f·A, expanding (α·s² + β·s + e)² − 4R²·((α − va²)·s² +
 * (β − 2·va·fa)·s + γ − fa²) gives the five below.
 */
static void quartic(vec3 f, vec3 V, vec3 A, real R, real r, real c[5])
{
    real al = v3_dot(V, V), be = 2 * v3_dot(f, V), ga = v3_dot(f, f);
    real e = ga + R * R - r * r, va = v3_dot(V, A), fa = v3_dot(f, A), R4 = 4 * R * R;
    c[4] = al * al;
    c[3] = 2 * al * be;
    c[2] = be * be + 2 * al * e - R4 * (al - va * va);
    c[1] = 2 * be * e - R4 * (be - 2 * va * fa);
    c[0] = e * e - R4 * (ga - fa * fa);
}

/* The torus function F(Y) = (|Y|² + R² − r²)² − 4R²·(|Y|² − (Y·A)²) at
 * Y = f + s·V, and its derivative in s in *dF. Evaluated from Y itself, not
 * from the coefficients, so it carries none of their cancellation. */
static real torus_F(vec3 f, vec3 V, vec3 A, real R, real r, real s, real *dF)
{
    vec3 Y = v3_add(f, v3_scale(V, s));
    real yy = v3_dot(Y, Y), ya = v3_dot(Y, A), yv = v3_dot(Y, V), va = v3_dot(V, A);
    real g = yy + R * R - r * r;
    *dF = 4 * g * yv - 8 * R * R * (yv - ya * va);
    return g * g - 4 * R * R * (yy - ya * ya);
}

/* A few Newton steps on F, each kept only if it lowers |F|. */
static real polish(vec3 f, vec3 V, vec3 A, real R, real r, real s)
{
    real dF, F = torus_F(f, V, A, R, r, s, &dF);
    for (int it = 0; it < 4 && F != 0 && dF != 0; it++) {
        real ns = s - F / dF, ndF;
        real nF = torus_F(f, V, A, R, r, ns, &ndF);
        if (!(r_fabs(nF) < r_fabs(F)))
            break;
        s = ns;
        F = nF;
        dF = ndF;
    }
    return s;
}

/* The gradient of F at Y, normalised: 4g·Y − 8R²·(Y − (Y·A)·A). */
static vec3 torus_normal(vec3 Y, vec3 A, real R, real r)
{
    real g = v3_dot(Y, Y) + R * R - r * r;
    vec3 radial = v3_sub(Y, v3_scale(A, v3_dot(Y, A)));
    return v3_norm(v3_sub(v3_scale(Y, 4 * g), v3_scale(radial, 8 * R * R)));
}

static const char *const t_names[4] = {"t1", "t2", "t3", "t4"};
static const char *const crit_names[3] = {"τ1", "τ2", "τ3"};

/* Records the root-finding steps of the quartic. */
static void record_steps(rs_trace_object *tr, rs_formula fm, const rs_quartic_steps *st,
                         const real *t, int n)
{
    if (fm == RS_FORMULA_NAIVE) {
        rs_trace_scalar(tr, "p", st->p);
        rs_trace_scalar(tr, "q", st->q);
        rs_trace_scalar(tr, "r0", st->r0);
        rs_trace_scalar(tr, "m", st->m);
        return;
    }
    for (int i = 0; i < st->ncrit; i++)
        rs_trace_scalar(tr, crit_names[i], st->crit[i]);
    for (int i = 0; i < n; i++)
        rs_trace_scalar(tr, t_names[i], t[i]);
}

static int intersect(const rs_object *o, vec3 P, vec3 V, real smin, rs_formula fm, rs_hit *hit,
                     rs_trace_object *tr)
{
    vec3 C = o->u.torus.center, A = o->u.torus.axis;
    real R = o->u.torus.major, r = o->u.torus.minor;
    real al = v3_dot(V, V);
    if (tr) {
        tr->method = fm == RS_FORMULA_NAIVE
                         ? N_("naive quartic: coefficients from P, Ferrari's closed form")
                         : N_("stable quartic: origin moved to the point nearest C (s = t + s0), "
                           "roots isolated between critical points, Newton–bisection, "
                           "Newton polish on the torus equation");
        tr->substituted = fm == RS_FORMULA_NAIVE
                              ? "{a}·s⁴ + {b}·s³ + {c}·s² + {d}·s + {e} = 0"
                              : "{a}·t⁴ + {b}·t³ + {c}·t² + {d}·t + {e} = 0,  s = t + {s0}";
        rs_trace_vector(tr, "P", P);
        rs_trace_vector(tr, "V", V);
        rs_trace_vector(tr, "C", C);
        rs_trace_vector(tr, "A", A);
        rs_trace_scalar(tr, "R", R);
        rs_trace_scalar(tr, "r", r);
    }
    if (al == 0) {
        if (tr)
            rs_record_miss(tr, N_("V = 0: no line to intersect"));
        return 0;
    }
    vec3 f = v3_sub(P, C);
    /* Stable: s0 puts the new origin P' = P + s0·V as near C as the line goes,
     * so every coefficient is of the size of the torus, not of |P − C|. */
    real s0 = fm == RS_FORMULA_NAIVE ? 0 : -v3_dot(f, V) / al;
    vec3 f0 = v3_add(f, v3_scale(V, s0));
    real c[5];
    quartic(f0, V, A, R, r, c);
    if (tr) {
        if (fm != RS_FORMULA_NAIVE) {
            rs_trace_scalar(tr, "s0", s0);
            rs_trace_vector(tr, "P'", v3_add(P, v3_scale(V, s0)));
        }
        rs_trace_scalar(tr, "a", c[4]);
        rs_trace_scalar(tr, "b", c[3]);
        rs_trace_scalar(tr, "c", c[2]);
        rs_trace_scalar(tr, "d", c[1]);
        rs_trace_scalar(tr, "e", c[0]);
    }
    real t[4], s[4];
    rs_quartic_steps st;
    int n = rs_quartic_roots(c, fm, t, tr ? &st : NULL);
    if (tr)
        record_steps(tr, fm, &st, t, n);
    for (int i = 0; i < n; i++) {
        s[i] = t[i] + s0;
        if (fm != RS_FORMULA_NAIVE)
            s[i] = polish(f, V, A, R, r, s[i]);
    }
    /* Polishing moves each root by a rounding-sized step, which can swap two
     * nearly equal roots: sort again so the record stays ascending. */
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && s[j - 1] > s[j]; j--) {
            real x = s[j];
            s[j] = s[j - 1];
            s[j - 1] = x;
        }
    if (tr)
        for (int i = 0; i < n; i++)
            rs_trace_root(tr, s[i]);
    int k = rs_first_ahead(s, n, smin);
    if (k < 0) {
        if (tr)
            rs_record_miss(tr, rs_why_root(k, n, N_("all roots negative: the torus is behind the observer"),
                                           N_("no real root: the line misses the torus")));
        return 0;
    }
    hit->s = s[k];
    hit->point = v3_at(P, V, s[k]);
    hit->normal = torus_normal(v3_add(f, v3_scale(V, s[k])), A, R, r);
    if (tr)
        rs_record_hit(tr, hit, rs_why_root(k, n, "", ""));
    return 1;
}

/* The cube of half side R + r about C: loose, but never too small. */
static int bounds(const rs_object *o, rs_bounds *b)
{
    const real k = o->u.torus.major + o->u.torus.minor;
    b->min = v3_sub(o->u.torus.center, v3(k, k, k));
    b->max = v3_add(o->u.torus.center, v3(k, k, k));
    return 1;
}

/* The outer and inner equators, the top and bottom rings, and eight cross
 * sections of the tube; its number at the centre. */
static void outline(const rs_object *o, const rs_outline *out)
{
    const vec3 C = o->u.torus.center, A = o->u.torus.axis;
    const real R = o->u.torus.major, r = o->u.torus.minor;
    out->anchor(out->ctx, C);
    out->circle(out->ctx, C, A, R + r);
    out->circle(out->ctx, C, A, R - r);
    out->circle(out->ctx, v3_add(C, v3_scale(A, r)), A, R);
    out->circle(out->ctx, v3_sub(C, v3_scale(A, r)), A, R);
    vec3 b;
    const vec3 a = rs_outline_across(A, &b);
    for (int i = 0; i < 8; i++) {
        const real th = (real)i / 8 * 2 * RS_PI;
        const vec3 d = v3_add(v3_scale(a, r_cos(th)), v3_scale(b, r_sin(th)));
        out->circle(out->ctx, v3_add(C, v3_scale(d, R)), v3_cross(A, d), r);
    }
}

const rs_kind_info rs_kind_torus = {
    .name = N_("torus"), /* the statement, and the kind's name shown (translated there) */
    .attrs = attrs,
    .nattrs = 4,
    .validate = validate,
    .intersect = intersect,
    .bounds = bounds,
    .equation = "(|Y|² + R² − r²)² = 4R²·(|Y|² − (Y·A)²),  Y = P + s·V − C",
    .outline = outline,
};
