/*
 * prec.h — tests: tolerances derived from the precision the core was built
 * in (`make test PREC=float|double|long|quad`), and decimals read as the
 * scene parser reads them.
 *
 * Layer: tests. Depends on core/real.h, core/num.h.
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

#include "core/num.h"
#include "core/real.h"

#define EPS_R ((double)RS_REAL_EPS)                            /* ε of real, as a double */
#define TOL(k) ((k) * EPS_R)                                   /* k units of real's rounding */
#define TOL_D(k) ((k) * (EPS_R > DBL_EPSILON ? EPS_R : DBL_EPSILON)) /* against a double-worked value */
#define R(text) rs_num_parse((text), NULL) /* the real nearest a decimal, as a scene reads it */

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
