/*
 * api_compare.c — lesson: how an expectation compares a value with the one
 * expected, to which tolerance, and how a difference reads, in the lesson's
 * language.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "lesson/api_internal.h"

/* The tolerance as an author writes it: "1e-4" rather than "0.0001". */
static void tol_text(double tol, char *b, size_t n)
{
    if (tol > 0 && tol <= 1e-3) {
        const int ex = (int)floor(log10(tol));
        const double m = tol / pow(10, ex);
        if (fabs(m - floor(m + 0.5)) < 1e-9) {
            snprintf(b, n, "%de%d", (int)floor(m + 0.5), ex);
            return;
        }
    }
    snprintf(b, n, "%g", tol);
}

/* printf's number text in language lang: "0,9285" in Portuguese. */
static void number(rs_lang lang, char *b, size_t n, const char *fmt, int prec, double v)
{
    if (isnan(v)) { /* printf's "-nan" has a sign NaN does not have */
        snprintf(b, n, "nan");
        return;
    }
    snprintf(b, n, fmt, prec, v);
    rs_lang_localize_number(lang, b, n);
}

/* Compares got with want to tolerance tol; on a difference writes
 * "NAME = WANT ± TOL, got GOT" (the component's name for a vector) into m,
 * in language lang, its numbers with that language's decimal separator,
 * with " in float" after the tolerance when the lesson computes in a
 * precision (prec, as --precision names it) other than double, the one its
 * values are usually worked out in. */
int rs_api_same(rs_lang lang, const rs_quantity *got, const rs_quantity *want, double tol,
                const char *prec, const char *name, char *m, size_t n)
{
    static const char xyz[] = "xyz";
    static const char *const kinds[] = {N_("a text"), N_("a number"), N_("a vector")};
    if (got->dim != want->dim) {
        snprintf(m, n, rs_tr_in(lang, N_("%s is %s, not %s")), name,
                 rs_tr_in(lang, kinds[got->dim == 3 ? 2 : got->dim]),
                 rs_tr_in(lang, kinds[want->dim == 3 ? 2 : want->dim]));
        return 0;
    }
    if (got->dim == 0) {
        if (strcasecmp(got->text, want->text) == 0)
            return 1;
        snprintf(m, n, rs_tr_in(lang, N_("%s = %s, got %s")), name, want->text, got->text);
        return 0;
    }
    for (int i = 0; i < got->dim; i++)
        if (!(fabs(got->v[i] - want->v[i]) <= tol) &&
            !(isnan(got->v[i]) && isnan(want->v[i]))) {
            char comp[120], w[40], g[40];
            if (got->dim == 3)
                snprintf(comp, sizeof comp, "%s.%c", name, xyz[i]);
            else
                snprintf(comp, sizeof comp, "%s", name);
            /* got to the tolerance's decimals: as many as the author asked
             * for; every digit for a tolerance of 0 */
            const int dec = tol > 0 ? (int)fmin(12, fmax(0, ceil(-log10(tol)))) : 17;
            char t[32];
            tol_text(tol, t, sizeof t);
            rs_lang_localize_number(lang, t, sizeof t);
            const int count = want->v[i] == floor(want->v[i]) && got->v[i] == floor(got->v[i]) &&
                              tol < 0.5; /* counts, signs: whole numbers, said whole */
            number(lang, w, sizeof w, "%.*g", count || !(tol > 0) ? 17 : 10, want->v[i]);
            if (count || !(tol > 0))
                number(lang, g, sizeof g, "%.*g", 17, got->v[i]);
            else
                number(lang, g, sizeof g, "%.*f", dec, got->v[i]);
            if (count)
                snprintf(m, n, rs_tr_in(lang, N_("%s = %s, got %s")), comp, w, g);
            else if (prec && strcmp(prec, "double") != 0)
                snprintf(m, n, rs_tr_in(lang, N_("%s = %s ± %s in %s, got %s")), comp, w, t, prec, g);
            else
                snprintf(m, n, rs_tr_in(lang, N_("%s = %s ± %s, got %s")), comp, w, t, g);
            return 0;
        }
    return 1;
}

/* The tolerance an expectation is checked with: the author's, but never
 * less than the lesson's precision can hold, 64ε (ε = eps, its machine
 * epsilon) times the largest of the expected value's components. A lesson's
 * expected values are worked out by hand or in double; run in float (--precision float) the same traced value is off by
 * rounding alone: the camera's vectors are some twenty roundings from the
 * scene's numbers (a normalisation, tan(α/2), cross products), the first rows
 * of a scan a few dozen more, each relative to the vector's size. 64ε bounds
 * those, and in double, long and quad it is below every tolerance the
 * lessons write (1.4·10⁻¹⁴ of the value in double), so there the author's
 * stands. A tolerance of 0 asks for an exact value and stays exact. */
double rs_api_held(double tol, double eps, const rs_quantity *want)
{
    double m = 0;
    for (int i = 0; i < want->dim; i++)
        m = fmax(m, fabs(want->v[i]));
    return tol > 0 ? fmax(tol, 64 * eps * m) : tol;
}
