/*
 * num.c — core: printing and parsing a `real` (see num.h).
 */
#include "num.h"

#include <stdio.h>
#include <stdlib.h>

#if defined(RS_REAL_QUAD)
/* libquadmath's API (see real.h for why it is declared here). */
int quadmath_snprintf(char *s, size_t size, const char *format, ...);
real strtoflt128(const char *s, char **sp);
#endif

const char *rs_num_format(real v, int digits, char *buf, size_t n)
{
    if (n == 0)
        return buf;
    if (digits <= 0)
        digits = RS_REAL_DIG;
    if (isnan(v)) {
        snprintf(buf, n, "nan");
        return buf;
    }
    if (isinf(v)) {
        snprintf(buf, n, v < 0 ? "-inf" : "inf");
        return buf;
    }
#if defined(RS_REAL_QUAD)
    quadmath_snprintf(buf, n, "%.*Qg", digits, v);
#elif defined(RS_REAL_LONG)
    snprintf(buf, n, "%.*Lg", digits, v);
#else
    snprintf(buf, n, "%.*g", digits, (double)v);
#endif
    return buf;
}

const char *rs_num_format_vec(vec3 v, int digits, char *buf, size_t n)
{
    char x[RS_NUM_BUF], y[RS_NUM_BUF], z[RS_NUM_BUF];
    if (n > 0)
        snprintf(buf, n, "(%s, %s, %s)", rs_num_format(v.x, digits, x, sizeof x),
                 rs_num_format(v.y, digits, y, sizeof y), rs_num_format(v.z, digits, z, sizeof z));
    return buf;
}

real rs_num_parse(const char *s, char **end)
{
#if defined(RS_REAL_QUAD)
    return strtoflt128(s, end);
#elif defined(RS_REAL_LONG)
    return strtold(s, end);
#elif defined(RS_REAL_FLOAT)
    return strtof(s, end);
#else
    return strtod(s, end);
#endif
}
