/*
 * solve.c — core (private to the object kinds): quadratic root finders in
 * the stable and naive formula families, the naive quartic's closed form,
 * record closers, and the candidate list of the piecewise surfaces (side
 * and caps).
 *
 * The derivations and the references for every method are in docs/objects.md.
 */
#include "solve.h"
#include "kernel.h"
#include "msg.h"

real rs_discriminant(real a, real b, real c, rs_formula f)
{
    if (f == RS_FORMULA_NAIVE)
        return b * b - 4 * a * c;
    /* p + dp is b² exactly and q + dq is 4ac exactly (fma rounds once), so
     * the cancellation in p − q loses nothing the low parts cannot restore. */
    real p = b * b;
    real dp = rs_product_error(b, b, p);
    real q = 4 * a * c;
    real dq = rs_product_error(4 * a, c, q);
    return (p - q) + (dp - dq);
}

real rs_dot2(const real *x, const real *y, int n)
{
    real p = 0, comp = 0;
    for (int i = 0; i < n; i++)
        rs_dot2_term(&p, &comp, x[i], y[i]);
    return p + comp;
}

real rs_discriminant_clamped(real a, real b, real c, rs_formula f)
{
    real d = rs_discriminant(a, b, c, f);
    if (f != RS_FORMULA_NAIVE && d < 0 && -d <= 16 * RS_REAL_EPS * (b * b + 4 * r_fabs(a * c)))
        return 0;
    return d;
}

int rs_quadratic_roots(real a, real b, real c, real disc, rs_formula f, real s[2])
{
    if (f == RS_FORMULA_NAIVE) {
        const real sq = r_sqrt(disc);
        rs_roots_ordered((-b - sq) / (2 * a), (-b + sq) / (2 * a), disc, &s[0], &s[1]);
    } else {
        rs_roots_stable(a, b, c, disc, &s[0], &s[1]);
    }
    return disc == 0 ? 1 : 2;
}

/* ---- naive quartic: Ferrari's closed form --------------------------------- */

/* The one real root of m³ + e2·m² + e1·m + e0 = 0 that Ferrari needs, the
 * largest, by Cardano's formula (or its trigonometric form when there are
 * three real roots). */
static real cubic_largest_root(real e2, real e1, real e0)
{
    real P = e1 - e2 * e2 / 3;
    real Q = 2 * e2 * e2 * e2 / 27 - e2 * e1 / 3 + e0;
    real D = Q * Q / 4 + P * P * P / 27;
    real z;
    if (D >= 0) {
        real sq = r_sqrt(D);
        z = r_cbrt(-Q / 2 + sq) + r_cbrt(-Q / 2 - sq);
    } else {
        real k = 3 * Q / (2 * P) * r_sqrt(-3 / P);
        if (k > 1)
            k = 1;
        if (k < -1)
            k = -1;
        z = 2 * r_sqrt(-P / 3) * r_cos(r_acos(k) / 3);
    }
    return z - e2 / 3;
}

/* Appends the real roots of y² + b·y + c = 0, as the textbook writes them. */
static int naive_quadratic(real b, real c, real shift, real *out)
{
    real d = b * b - 4 * c;
    if (d < 0)
        return 0;
    real sq = r_sqrt(d);
    out[0] = (-b - sq) / 2 + shift;
    out[1] = (-b + sq) / 2 + shift;
    return 2;
}

static int ferrari(const real c[5], real t[4], rs_quartic_steps *st)
{
    real a = c[3] / c[4], b = c[2] / c[4], cc = c[1] / c[4], d = c[0] / c[4];
    /* x = y − a/4 removes the cubic term: y⁴ + p·y² + q·y + r = 0. */
    real p = b - 3 * a * a / 8;
    real q = cc - a * b / 2 + a * a * a / 8;
    real r = d - a * cc / 4 + a * a * b / 16 - 3 * a * a * a * a / 256;
    real shift = -a / 4;
    int n = 0;
    if (st) {
        st->p = p;
        st->q = q;
        st->r0 = r;
        st->m = 0;
    }
    if (q == 0) { /* biquadratic: y² = (−p ± √(p² − 4r))/2 */
        real u[2];
        if (naive_quadratic(p, r, 0, u) == 2) {
            for (int i = 0; i < 2; i++)
                if (u[i] >= 0) {
                    t[n++] = -r_sqrt(u[i]) + shift;
                    t[n++] = r_sqrt(u[i]) + shift;
                }
        }
    } else {
        /* (y² + p/2 + m)² = 2m·(y − q/4m)² when m solves the resolvent;
         * m > 0 because the cubic is −q²/8 < 0 at m = 0. */
        real m = cubic_largest_root(p, p * p / 4 - r, -q * q / 8);
        if (st)
            st->m = m;
        real w = r_sqrt(2 * m);
        n += naive_quadratic(w, p / 2 + m - q / (2 * w), shift, t + n);
        n += naive_quadratic(-w, p / 2 + m + q / (2 * w), shift, t + n);
    }
    for (int i = 1; i < n; i++) /* insertion sort: at most four roots */
        for (int j = i; j > 0 && t[j - 1] > t[j]; j--) {
            real x = t[j];
            t[j] = t[j - 1];
            t[j - 1] = x;
        }
    return n;
}

int rs_quartic_roots(const real c[5], real t[4], rs_quartic_steps *st)
{
    return ferrari(c, t, st);
}

int rs_first_ahead(const real *s, int n, real smin)
{
    for (int i = 0; i < n; i++)
        if (s[i] > smin)
            return i;
    return n > 0 && s[n - 1] > 0 ? RS_AHEAD_CUT : -1;
}

const char *rs_why_root(int i, int n, const char *behind, const char *none)
{
    if (i == RS_AHEAD_CUT)
        return RS_WHY_CUT;
    if (i < 0)
        return n > 0 ? behind : none;
    if (i == 0)
        return N_("nearest root with s > 0");
    if (i % 2)
        return N_("origin inside: the nearest root with s > 0");
    return N_("nearest root with s > 0 (the roots behind the observer are skipped)");
}

/* ---- record closers ------------------------------------------------------- */

void rs_record_hit(rs_trace_object *tr, const rs_hit *h, const char *why)
{
    tr->hit = 1;
    tr->s = h->s;
    tr->point = h->point;
    tr->normal = h->normal;
    tr->why = why;
    tr->chosen = -1;
    for (int i = 0; i < tr->nroots; i++)
        if (tr->roots[i] == h->s) {
            tr->chosen = i;
            break;
        }
}

void rs_record_miss(rs_trace_object *tr, const char *why)
{
    tr->hit = 0;
    tr->chosen = -1;
    tr->why = why;
}

/* ---- piecewise surfaces --------------------------------------------------- */

void rs_cand_insert(rs_cand *l, int *n, rs_cand c)
{
    int i = (*n)++;
    for (; i > 0 && l[i - 1].s > c.s; i--)
        l[i] = l[i - 1];
    l[i] = c;
}

int rs_cand_close(const rs_cand *l, int n, vec3 P, vec3 V, real smin, const char *behind,
                  const char *none, rs_hit *hit, rs_trace_object *tr)
{
    real s[RS_CAND_MAX];
    for (int i = 0; i < n; i++) {
        s[i] = l[i].s;
        if (tr)
            rs_trace_root(tr, s[i]);
    }
    int k = rs_first_ahead(s, n, smin);
    if (k < 0) {
        if (tr)
            rs_record_miss(tr, rs_why_root(k, n, behind, none));
        return 0;
    }
    hit->s = s[k];
    hit->point = v3_at(P, V, s[k]);
    hit->normal = l[k].normal;
    if (tr)
        rs_record_hit(tr, hit, rs_why_root(k, n, "", ""));
    return 1;
}
