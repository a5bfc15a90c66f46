/*
 * torus.c — core: the torus of centre C, unit axis A, major radius R and
 * minor radius r, and the line P + s·V.
 *
 * With Y = X − C: (|Y|² + R² − r²)² = 4R²·(|Y|² − (Y·A)²). Substituting
 * Y = f + s·V (f = P − C) gives a quartic in s (docs/objects.md, "Torus").
 * Naive: the quartic from P itself, by Ferrari's formula. Stable: the
 * line's origin is first moved to its point nearest C, and the quartic's
 * roots are found as those of the tube's distance form, which does not
 * cancel on a thin tube as the quartic does, isolated between its critical
 * points.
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

/*
 * The stable family solves the torus on its distance form. Relative to C,
 * the line is Y(t) = f' + t·V; across the axis it is Y⊥(t) = p + t·w
 * (p = f' − z0·A, w = V − vz·A), along it Y·A = z0 + t·vz. With ρ = |Y⊥|
 * the distance of Y from the circle of the tube's centres is
 * √((ρ − R)² + (Y·A)²), and the roots of the quartic are those of
 *     h(t) = (ρ − R)² + (Y·A)² − r²,
 * the quartic's F being h·((ρ + R)² + (Y·A)² − r²), whose second factor is
 * near 4R² and never 0 on the tube. F's two terms are of size R⁴ where the
 * tube is r thin, so F at a point of the tube is a cancellation of R²/r² of
 * its digits; h has none beyond ρ − R (docs/objects.md, "Torus").
 */
typedef struct tube_line {
    vec3 p, w;     /* Y⊥(t) = p + t·w */
    real z0, vz;   /* Y·A = z0 + t·vz */
    real aw, al;   /* w·w and V·V */
    real pn, wn;   /* |p| and |w|, for the rounding bound */
    real R, r;
} tube_line;

/* h(t), with h'(t) in *dh, h''(t) in *ddh and in bound[0] and bound[1]
 * bounds on the rounding errors of h and h': ρ − R and Y·A are each good to
 * δ, a few ε of the numbers they are formed from, so h is good to
 * 2(|ρ − R| + |Y·A|)·δ + δ² and the rounding of its own sum, and
 * h' = 2((ρ − R)·ρ' + (Y·A)·vz) to 2(|ρ'| + |vz|)·δ and a few roundings.
 * ρ' = (Y⊥·w)/ρ and ρ'' = (w·w − ρ'²)/ρ; on the axis (ρ = 0), where ρ has a
 * kink, ρ' is its limit from the side `side` (−1 before, +1 after). */
static real tube_h(const tube_line *L, real t, int side, real *dh, real *ddh, real bound[2])
{
    const vec3 y = v3_add(L->p, v3_scale(L->w, t));
    const real rho = v3_len(y), z = L->z0 + t * L->vz, d = rho - L->R;
    const real drho = rho > 0 ? v3_dot(y, L->w) / rho : side * r_sqrt(L->aw);
    *dh = 2 * (d * drho + z * L->vz);
    *ddh = 2 * L->al - (rho > 0 ? 2 * L->R * (L->aw - drho * drho) / rho : 0);
    const real del = 2 * RS_REAL_EPS * (L->pn + r_fabs(t) * L->wn + r_fabs(L->z0) + r_fabs(t * L->vz) + L->R);
    bound[0] = 2 * (r_fabs(d) + r_fabs(z)) * del + del * del + 2 * RS_REAL_EPS * (d * d + z * z + L->r * L->r);
    bound[1] = 2 * (r_fabs(drho) + r_fabs(L->vz)) * del + 8 * RS_REAL_EPS * (r_fabs(d * drho) + r_fabs(z * L->vz));
    return d * d + (z - L->r) * (z + L->r);
}

/* The root of h (deriv 0) or of h' (deriv 1) in the bracket (lo, hi), at
 * whose ends it has opposite signs, from the guess x: Newton steps that
 * stay inside the bracket, bisection when one would leave it (Press et al.,
 * §9.4); done where the function is zero to its rounding, beyond which no
 * step can see, or when a step no longer moves x by more than its own. */
static real tube_root(const tube_line *L, int deriv, real lo, real hi, real x)
{
    real dh, ddh, bound[2];
    const real hl = tube_h(L, lo, 1, &dh, &ddh, bound);
    const int neg_lo = (deriv ? dh : hl) < 0;
    if (!(x > lo && x < hi))
        x = lo + (hi - lo) / 2;
    for (int it = 0; it < 256; it++) {
        const real h = tube_h(L, x, 1, &dh, &ddh, bound);
        const real g = deriv ? dh : h, dg = deriv ? ddh : dh;
        if (r_fabs(g) <= bound[deriv])
            return x;
        if ((g < 0) == neg_lo)
            lo = x;
        else
            hi = x;
        real nx = dg != 0 ? x - g / dg : lo;
        if (!(nx > lo && nx < hi))
            nx = lo + (hi - lo) / 2;
        else if (r_fabs(nx - x) <= RS_REAL_EPS * r_fabs(nx))
            return nx;
        if (nx == x || hi - lo <= RS_REAL_EPS * (r_fabs(lo) + r_fabs(hi)))
            return nx;
        x = nx;
    }
    return x;
}

/* The guess for a root of g between a and b, where g is ga and gb: where the
 * chord crosses 0 (regula falsi). */
static real chord(real a, real b, real ga, real gb)
{
    return a + ga / (ga - gb) * (b - a);
}

/* The points that cut [lo, hi] into pieces on which h' is monotonic, into
 * x[] after lo (ascending; returns how many). With ρm the line's least
 * distance from the axis, at t = tm, h'' = 2V·V − 2R·(w·w)·ρm²/ρ³ grows
 * with |t − tm|: h is concave where ρ < ρ* = (R·(w·w)·ρm²/V·V)^(1/3) and
 * convex outside, so h' falls on [tm − u, tm + u] (ρ = ρ* at its ends) and
 * rises on either side; tm itself is cut too, for the kink of ρ on the axis. */
static int tube_cuts(const tube_line *L, real lo, real hi, real *x)
{
    if (!(L->aw > 0))
        return 0;
    const real tm = -v3_dot(L->p, L->w) / L->aw;
    const real rm = v3_len(v3_add(L->p, v3_scale(L->w, tm)));
    const real rs = r_cbrt(L->R * (L->aw / L->al) * rm * rm);
    const real u = rs > rm ? r_sqrt((rs - rm) * (rs + rm) / L->aw) : 0;
    const real c[3] = {tm - u, tm, tm + u};
    int n = 0;
    for (int i = 0; i < 3; i++)
        if (c[i] > lo && c[i] < hi && (n == 0 || c[i] > x[n - 1]))
            x[n++] = c[i];
    return n;
}

/*
 * The roots t of h, ascending, into t[] (at most 4; returns how many), and
 * the critical points of h between them into crit[] (*ncrit of them).
 * Outside the ball |Y| ≤ R + 2r and the slab |Y·A| ≤ 2r the line is at
 * least 2r from the tube's circle, h ≥ 3r², so the roots lie in that
 * interval [lo, hi], at whose ends h is clearly positive. Its pieces
 * (tube_cuts) hold one critical point each at most, where h' changes sign;
 * between consecutive critical points and cuts h is monotonic and holds a
 * root exactly when its ends differ in sign. A critical point or cut where
 * h is zero to rounding is a root touched, not crossed: a grazing line,
 * kept once.
 */
static int tube_roots(const tube_line *L, real ff, real t[4], real crit[3], int *ncrit)
{
    *ncrit = 0;
    const real R2 = L->R + 2 * L->r;
    if (!(ff < R2))
        return 0;
    real lo, hi;
    lo = -(hi = r_sqrt((R2 - ff) * (R2 + ff) / L->al));
    if (L->vz != 0) {
        real a = (-2 * L->r - L->z0) / L->vz, b = (2 * L->r - L->z0) / L->vz;
        if (a > b) {
            const real x = a;
            a = b;
            b = x;
        }
        lo = a > lo ? a : lo;
        hi = b < hi ? b : hi;
    } else if (!(r_fabs(L->z0) <= 2 * L->r)) {
        return 0;
    }
    if (!(lo < hi))
        return 0;
    real cut[5], x[9], v[9], k2[9], before[5], after[5], dd, bound[2];
    int nc = 0, np = 0, zero[9], ext[9];
    cut[nc++] = lo;
    nc += tube_cuts(L, lo, hi, cut + 1);
    cut[nc++] = hi;
    for (int i = 0; i < nc; i++) { /* h' on either side of each cut: the kink */
        (void)tube_h(L, cut[i], -1, &before[i], &dd, bound);
        (void)tube_h(L, cut[i], 1, &after[i], &dd, bound);
    }
    for (int i = 0; i < nc; i++) {
        ext[np] = 0;
        x[np++] = cut[i];
        const real a = after[i], b = i + 1 < nc ? before[i + 1] : 0;
        if ((a < 0 && b > 0) || (a > 0 && b < 0)) {
            x[np] = tube_root(L, 1, cut[i], cut[i + 1], chord(cut[i], cut[i + 1], a, b));
            ext[np] = 1;
            if (*ncrit < 3)
                crit[(*ncrit)++] = x[np];
            np++;
        }
    }
    for (int i = 0; i < np; i++) {
        real dh;
        v[i] = tube_h(L, x[i], 1, &dh, &k2[i], bound);
        zero[i] = i > 0 && i < np - 1 && r_fabs(v[i]) <= bound[0];
    }
    int k = 0;
    for (int i = 0; i < np && k < 4; i++) {
        if (zero[i])
            t[k++] = x[i];
        if (k < 4 && i + 1 < np && !zero[i] && !zero[i + 1] && (v[i] < 0) != (v[i + 1] < 0)) {
            /* Beside an extremum h is nearly its parabola, whose root is the
             * guess; elsewhere the chord's. */
            const int e = ext[i] && v[i] * k2[i] < 0 ? i : ext[i + 1] && v[i + 1] * k2[i + 1] < 0 ? i + 1 : -1;
            const real g = e < 0 ? chord(x[i], x[i + 1], v[i], v[i + 1])
                                 : x[e] + (e == i ? 1 : -1) * r_sqrt(-2 * v[e] / k2[e]);
            t[k++] = tube_root(L, 0, x[i], x[i + 1], g);
        }
    }
    return k;
}

/* The outward normal at Y on the tube: from the circle of the tube's
 * centres to Y, (ρ − R)·Y⊥/ρ + (Y·A)·A, normalised. On the torus it is the
 * direction of F's gradient 4g·Y − 8R²·Y⊥ (g = |Y|² + R² − r² = 2Rρ there),
 * without that form's cancellation of 4g − 8R², whose digits a thin tube
 * loses as F's. On the axis (a horn torus's centre) ±A. */
static vec3 torus_normal(vec3 Y, vec3 A, real R)
{
    const real z = v3_dot(Y, A);
    const vec3 radial = v3_sub(Y, v3_scale(A, z));
    const real rho = v3_len(radial);
    if (!(rho > 0))
        return z < 0 ? v3_neg(A) : A;
    return v3_norm(v3_add(v3_scale(radial, (rho - R) / rho), v3_scale(A, z)));
}

static const char *const t_names[4] = {"t1", "t2", "t3", "t4"};
static const char *const crit_names[3] = {"τ1", "τ2", "τ3"};

/* Records the naive solve's intermediate numbers. */
static void record_ferrari(rs_trace_object *tr, const rs_quartic_steps *st)
{
    rs_trace_scalar(tr, "p", st->p);
    rs_trace_scalar(tr, "q", st->q);
    rs_trace_scalar(tr, "r0", st->r0);
    rs_trace_scalar(tr, "m", st->m);
}

/* Records the stable solve's critical points and roots in t. */
static void record_tube(rs_trace_object *tr, const real *crit, int nc, const real *t, int n)
{
    for (int i = 0; i < nc; i++)
        rs_trace_scalar(tr, crit_names[i], crit[i]);
    for (int i = 0; i < n; i++)
        rs_trace_scalar(tr, t_names[i], t[i]);
}

/* The quartic's coefficients a..e (c[4]..c[0]) in the record, as both
 * formulas show them, after the f they are formed from. */
static void trace_quartic(rs_trace_object *tr, vec3 f, const real c[5])
{
    rs_trace_vector(tr, "f", f);
    rs_trace_scalar(tr, "a", c[4]);
    rs_trace_scalar(tr, "b", c[3]);
    rs_trace_scalar(tr, "c", c[2]);
    rs_trace_scalar(tr, "d", c[1]);
    rs_trace_scalar(tr, "e", c[0]);
}

/*
 * The stable roots s of the line f + s·V (f relative to C), ascending, into
 * s[]; returns how many. The origin is moved to the line's point nearest C,
 * f' = f + s0·V, so every number below is of the size of the torus, and h
 * is solved in t = s − s0. Records s0, P' and, for the lecture's view, the
 * quartic's coefficients at P' (the equation whose roots these are).
 */
static int stable_roots(vec3 P, vec3 f, vec3 V, vec3 A, real R, real r, real s[4],
                        rs_trace_object *tr)
{
    const real al = v3_dot(V, V), s0 = -v3_dot(f, V) / al;
    const vec3 f0 = v3_add(f, v3_scale(V, s0));
    if (tr) {
        real c[5];
        quartic(f0, V, A, R, r, c);
        rs_trace_scalar(tr, "s0", s0);
        rs_trace_vector(tr, "P'", v3_add(P, v3_scale(V, s0)));
        trace_quartic(tr, f0, c);
    }
    tube_line L;
    L.z0 = v3_dot(f0, A);
    L.vz = v3_dot(V, A);
    L.p = v3_sub(f0, v3_scale(A, L.z0));
    L.w = v3_sub(V, v3_scale(A, L.vz));
    L.aw = v3_dot(L.w, L.w);
    L.pn = v3_len(L.p);
    L.wn = r_sqrt(L.aw);
    L.al = al;
    L.R = R;
    L.r = r;
    real t[4], crit[3];
    int nc;
    const int n = tube_roots(&L, v3_len(f0), t, crit, &nc);
    if (tr)
        record_tube(tr, crit, nc, t, n);
    for (int i = 0; i < n; i++)
        s[i] = t[i] + s0;
    return n;
}

/* The naive roots: the quartic from P itself, by Ferrari's formula. */
static int naive_roots(vec3 f, vec3 V, vec3 A, real R, real r, real s[4], rs_trace_object *tr)
{
    real c[5];
    quartic(f, V, A, R, r, c);
    if (tr) {
        trace_quartic(tr, f, c);
    }
    rs_quartic_steps st;
    const int n = rs_quartic_roots(c, s, tr ? &st : NULL);
    if (tr)
        record_ferrari(tr, &st);
    return n;
}

/* How the quartic's coefficients come from the inputs (quartic() above;
 * step.h's rs_derive_line). */
#define TORUS_COEFFS {"a = (V·V)² = ({V}·{V})² = {a}", NULL}, \
    {"b = 4·(V·V)·(V·f) = 4·({V}·{V})·({V}·{f}) = {b}", NULL}, \
    {"c = 2·(V·V)·(f·f + R² − r²) + 4·(V·f)² − 4R²·(V·V − (V·A)²) = " \
     "2·({V}·{V})·({f}·{f} + {R}² − {r}²) + 4·({V}·{f})² − 4·{R}²·({V}·{V} − ({V}·{A})²) = {c}", NULL}, \
    {"d = 4·(V·f)·(f·f + R² − r²) − 8R²·(V·f − (V·A)·(f·A)) = " \
     "4·({V}·{f})·({f}·{f} + {R}² − {r}²) − 8·{R}²·({V}·{f} − ({V}·{A})·({f}·{A})) = {d}", NULL}, \
    {"e = (f·f + R² − r²)² − 4R²·(f·f − (f·A)²) = " \
     "({f}·{f} + {R}² − {r}²)² − 4·{R}²·({f}·{f} − ({f}·{A})²) = {e}", NULL}
static const rs_derive_line derive_naive[] = {
    {"f = P − C = {P} − {C} = {f}", N_("f: the vector from the centre C to the ray's origin P; Y = f + s·V")},
    TORUS_COEFFS,
    {NULL, NULL}};
static const rs_derive_line derive_stable[] = {
    {"f = P' − C = {P'} − {C} = {f}",
     N_("f: from the centre C to P' = P + s0·V, the line's point nearest C, so that the numbers are of the torus's size (s = t + s0)")},
    TORUS_COEFFS,
    {"(ρ − R)² + (Y·A)² = r²,  ρ = |Y − (Y·A)·A|",
     N_("the quartic, rearranged: its roots are found on this distance form, whose terms a thin tube does not cancel as the quartic's R⁴-sized ones")},
    {NULL, NULL}};

static int intersect(const rs_object *o, vec3 P, vec3 V, real smin, rs_formula fm, rs_hit *hit,
                     rs_trace_object *tr)
{
    vec3 C = o->u.torus.center, A = o->u.torus.axis;
    real R = o->u.torus.major, r = o->u.torus.minor;
    if (tr) {
        tr->method = fm == RS_FORMULA_NAIVE
                         ? N_("naive quartic: coefficients from P, Ferrari's closed form")
                         : N_("stable: origin moved to the point nearest C (s = t + s0), the "
                           "quartic's roots found on the distance form (ρ − R)² + (Y·A)² = r², "
                           "isolated between its critical points, Newton–bisection");
        tr->substituted = fm == RS_FORMULA_NAIVE
                              ? "{a}·s⁴ + {b}·s³ + {c}·s² + {d}·s + {e} = 0"
                              : "{a}·t⁴ + {b}·t³ + {c}·t² + {d}·t + {e} = 0,  s = t + {s0}";
        tr->derive = fm == RS_FORMULA_NAIVE ? derive_naive : derive_stable;
        rs_trace_vector(tr, "P", P);
        rs_trace_vector(tr, "V", V);
        rs_trace_vector(tr, "C", C);
        rs_trace_vector(tr, "A", A);
        rs_trace_scalar(tr, "R", R);
        rs_trace_scalar(tr, "r", r);
    }
    if (v3_dot(V, V) == 0) {
        if (tr)
            rs_record_miss(tr, N_("V = 0: no line to intersect"));
        return 0;
    }
    const vec3 f = v3_sub(P, C);
    real s[4];
    const int n = fm == RS_FORMULA_NAIVE ? naive_roots(f, V, A, R, r, s, tr)
                                         : stable_roots(P, f, V, A, R, r, s, tr);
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
    hit->normal = torus_normal(v3_add(f, v3_scale(V, s[k])), A, R);
    /* The stable root's point lies within a few ε of |P − C| + R + r of the
     * tube (docs/objects.md, "Torus"): the bound a secondary ray's start
     * must clear. The naive one keeps the common offset, and its acne. */
    hit->err = fm == RS_FORMULA_NAIVE ? 0 : 4 * RS_REAL_EPS * (v3_len(f) + 5 * (R + r));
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
