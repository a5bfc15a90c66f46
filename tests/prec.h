/*
 * prec.h — tests: tolerances derived from the precision the core was built
 * in (`make test PREC=float|double|long|quad`), and decimals read as the
 * scene parser reads them.
 *
 * A test that checks a computed number states its tolerance as k units of
 * rounding, k·ε, with k from the error bound of the computation (a few
 * operations: k of order 10; a formula with cancellation: as docs/objects.md
 * bounds it). Expected values worked out in double by the test itself
 * cannot be better than double's ε, so TOL_D never goes below it.
 */
#ifndef RS_TESTS_PREC_H
#define RS_TESTS_PREC_H

#include <float.h>
#include <math.h>
#include <stddef.h>

#include "core/num.h"
#include "core/real.h"

#define EPS_R ((double)RS_REAL_EPS)                            /* ε of real, as a double */
#define TOL(k) ((k) * EPS_R)                                   /* k units of real's rounding */
#define TOL_D(k) ((k) * (EPS_R > DBL_EPSILON ? EPS_R : DBL_EPSILON)) /* against a double-worked value */
#define R(text) rs_num_parse((text), NULL) /* the real nearest a decimal, as a scene reads it */

/* 1 if the reals at a and b, n bytes of them (a struct of reals only: a
 * vec3, a colour, a union of vectors and reals), are equal one by one.
 * memcmp would also compare long double's six bytes of padding in each,
 * which hold whatever the stack held. */
static inline int same_reals(const void *a, const void *b, size_t n)
{
    const real *x = a, *y = b;
    for (size_t i = 0; i < n / sizeof(real); i++)
        if (!(x[i] == y[i]))
            return 0;
    return 1;
}

/* The real next to x towards y, nextafter in real's precision (tgmath.h
 * knows no __float128; libquadmath's nextafterq is declared here as real.h
 * declares the others). */
#if defined(RS_REAL_QUAD)
real nextafterq(real, real);
#define r_next_after nextafterq
#elif defined(RS_REAL_FLOAT)
#define r_next_after nextafterf
#elif defined(RS_REAL_LONG)
#define r_next_after nextafterl
#else
#define r_next_after nextafter
#endif

/* A number whose square overflows real: "1e30" in float, "1e200" in double,
 * "1e4000" in long double and quad (both reach 1.19e4932). */
#if defined(RS_REAL_FLOAT)
#define HUGE_TEXT "1e30"
#elif defined(RS_REAL_LONG) || defined(RS_REAL_QUAD)
#define HUGE_TEXT "1e4000"
#else
#define HUGE_TEXT "1e200"
#endif

#endif
