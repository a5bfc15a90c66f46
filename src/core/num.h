/*
 * num.h — core: every printing and parsing of a `real`, at the precision the
 * core was built in.
 *
 * float, double and long double print with printf's %g family and parse
 * with strtof, strtod and strtold; quad needs libquadmath's
 * quadmath_snprintf and strtoflt128. Keeping the four behind one pair of
 * functions is what lets a message, a trace or a scene read the same in
 * every precision, and lets the full-precision digits (RS_REAL_DIG, enough
 * to read the same number back) be asked for by name.
 */
#ifndef RS_NUM_H
#define RS_NUM_H

#include <stddef.h>

#include "vec3.h"

#define RS_NUM_FULL 0   /* digits: as many as round-trip the type (RS_REAL_DIG) */
#define RS_NUM_BUF 64   /* enough for any number in any precision */

/* Writes v with `digits` significant digits (RS_NUM_FULL: RS_REAL_DIG) in
 * the %g style, "nan"/"inf"/"-inf" for the non-finite, into buf (n bytes,
 * always NUL-terminated). Returns buf, so it can be an argument of printf. */
const char *rs_num_format(real v, int digits, char *buf, size_t n);

/* The same for a vector: "(x, y, z)". */
const char *rs_num_format_vec(vec3 v, int digits, char *buf, size_t n);

/* Reads a number from s as the C library's strto* family does (leading
 * blanks, sign, decimal or hexadecimal, "inf", "nan"), rounded once to real.
 * *end is set past the last character used (s if none). */
real rs_num_parse(const char *s, char **end);

/* A number with %g's six digits in a temporary buffer, for messages:
 * rs_error_set(e, ..., "radius %s", RS_G(r)). Valid to the end of the
 * enclosing full expression's block. */
#define RS_G(v) rs_num_format((v), 6, (char[RS_NUM_BUF]){0}, RS_NUM_BUF)

#endif
