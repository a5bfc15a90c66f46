/*
 * real.h — core: the one floating type all of raystep's maths is written over.
 *
 * Layer: core (C11 + libm). Every formula in core/ uses `real` and the r_*
 * wrappers below, never a concrete type, so the same source builds once per
 * precision: -DRS_REAL_FLOAT, (default) double, -DRS_REAL_LONG for long double.
 * This is what lets raystep show what accuracy costs without a second copy of
 * any formula.
 */
#ifndef RS_REAL_H
#define RS_REAL_H

#include <float.h>
#include <math.h>

#if defined(RS_REAL_FLOAT)
typedef float real;
#define RS_REAL_NAME "float"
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
#define RS_REAL_NAME "long double"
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

#define RS_PI ((real)3.14159265358979323846264338327950288L)

#endif
