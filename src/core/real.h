/*
 * real.h — core: the one floating type all of raystep's maths is written over.
 *
 * Every formula in core/ uses `real` and the r_* wrappers below, never a
 * concrete type, so the same source builds once per precision:
 * -DRS_REAL_FLOAT, (default) double, -DRS_REAL_LONG for long double,
 * -DRS_REAL_QUAD for IEEE binary128 (__float128, with libquadmath's maths).
 * This is what lets raystep show what accuracy costs without a second copy of
 * any formula. Numbers are printed and parsed only through num.h, which knows
 * each type's full precision. docs/accuracy.md says why quad is __float128.
 */
#ifndef RS_REAL_H
#define RS_REAL_H

#include <float.h>
#include <math.h>

/* The sources compiled once for every precision (the Makefile's ONCE_SRC)
 * are compiled with RS_NEUTRAL: a `real` reaching one of them is an error
 * the compiler reports, not a value read in the wrong precision. */
#ifdef RS_NEUTRAL
#error "real.h in a source compiled once: it may include only precision-neutral headers (step.h, snap.h, error.h, precision.h)"
#endif

#if defined(RS_REAL_QUAD)
/* GCC and Clang both provide __float128 on x86-64; libquadmath's functions
 * are declared here rather than through <quadmath.h>, which only GCC's own
 * include directory holds (Clang links the same library). */
__extension__ typedef __float128 real;
#define RS_REAL_NAME "quad"
#define RS_REAL_PREC 3 /* its rs_precision (precision.h) */
#define RS_REAL_LIMIT ((real)0x1p4090L) /* largest scene number (precision.h) */
#define RS_REAL_TINY ((real)0x1p-16382L) /* smallest normal number */
#define RS_REAL_EPS ((real)1 / ((real)(1ULL << 56) * (real)(1ULL << 56))) /* 2^-112 */
#define RS_REAL_DIG 36
real sqrtq(real), fabsq(real), tanq(real), sinq(real), cosq(real), acosq(real),
    atan2q(real, real), cbrtq(real), fmaq(real, real, real), floorq(real), copysignq(real, real);
#define r_sqrt sqrtq
#define r_fabs fabsq
#define r_tan tanq
#define r_sin sinq
#define r_cos cosq
#define r_acos acosq
#define r_atan2 atan2q
#define r_cbrt cbrtq
#define r_fma fmaq
#define r_floor floorq
#define r_copysign copysignq
#elif defined(RS_REAL_FLOAT)
typedef float real;
#define RS_REAL_NAME "float"
#define RS_REAL_PREC 0
#define RS_REAL_LIMIT 0x1p26f
#define RS_REAL_TINY FLT_MIN
#define RS_REAL_EPS FLT_EPSILON
#define RS_REAL_DIG 9 /* digits that round-trip a float */
#define r_sqrt sqrtf
#define r_fabs fabsf
#define r_tan tanf
#define r_sin sinf
#define r_cos cosf
#define r_acos acosf
#define r_atan2 atan2f
#define r_cbrt cbrtf
#define r_fma fmaf
#define r_floor floorf
#define r_copysign copysignf
#elif defined(RS_REAL_LONG)
typedef long double real;
#define RS_REAL_NAME "long"
#define RS_REAL_PREC 2
#define RS_REAL_LIMIT 0x1p4090L
#define RS_REAL_TINY LDBL_MIN
#define RS_REAL_EPS LDBL_EPSILON
#define RS_REAL_DIG 21
#define r_sqrt sqrtl
#define r_fabs fabsl
#define r_tan tanl
#define r_sin sinl
#define r_cos cosl
#define r_acos acosl
#define r_atan2 atan2l
#define r_cbrt cbrtl
#define r_fma fmal
#define r_floor floorl
#define r_copysign copysignl
#else
typedef double real;
#define RS_REAL_NAME "double"
#define RS_REAL_PREC 1
#define RS_REAL_LIMIT 0x1p250
#define RS_REAL_TINY DBL_MIN
#define RS_REAL_EPS DBL_EPSILON
#define RS_REAL_DIG 17
#define r_sqrt sqrt
#define r_fabs fabs
#define r_tan tan
#define r_sin sin
#define r_cos cos
#define r_acos acos
#define r_atan2 atan2
#define r_cbrt cbrt
#define r_fma fma
#define r_floor floor
#define r_copysign copysign
#endif

/* π to the precision of real. A long double literal holds only 64 bits, so
 * quad adds the remainder π − (long double)π as a second term. */
#if defined(RS_REAL_QUAD)
#define RS_PI ((real)3.14159265358979323851280895940618620L + (real)-5.01655761266833202355732708e-20L)
#else
#define RS_PI ((real)3.14159265358979323846264338327950288L)
#endif

#endif
