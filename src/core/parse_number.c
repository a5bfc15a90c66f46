/*
 * parse_number.c — core: the numbers after a statement or attribute name in
 * a scene text: one number, X Y Z, a colour R G B, a screen Tx Ty.
 *
 * A word that is not the number expected is reported with what was
 * expected after which name; a Portuguese decimal comma ("0,5") gets the
 * number written with a point.
 */
#include <stdio.h>

#include "parse_internal.h"
#include "precision.h"

/* The first precision wider than real's that holds a number of magnitude m
 * (beyond real's limit if big, below its smallest normal if not), or -1. */
static int wider_holds(long double m, int big)
{
    for (int q = RS_REAL_PREC + 1; q < RS_PREC_COUNT; q++)
        if (big ? m <= rs_precision_limit(q) : m >= rs_precision_tiny(q))
            return q;
    return -1;
}

/* Reports the number word w, out of real's range: too large to be written
 * in it or to be raised to the fourth power in it (big), or so small that it
 * underflows. Names the limit, and the precision that can hold it if any. */
static rs_status range_error(parser *p, const rs_word *w, const char *what, int big)
{
    const int q = wider_holds(rs_lex_magnitude(w), big);
    const long double lim = big ? rs_precision_limit(RS_REAL_PREC) : rs_precision_tiny(RS_REAL_PREC);
    if (big && q >= 0)
        return rs_parse_fail(p, w->line, w->col,
                             "number %s is beyond ±%.2Lg, the largest a scene's number can be in "
                             "%s (the intersections raise lengths to the fourth power); "
                             "--precision %s can hold it",
                             what, lim, RS_REAL_NAME, rs_precision_name(q));
    if (big)
        return rs_parse_fail(p, w->line, w->col,
                             "number %s is beyond ±%.2Lg, the largest a scene's number can be in "
                             "%s (the intersections raise lengths to the fourth power)",
                             what, lim, RS_REAL_NAME);
    if (q >= 0)
        return rs_parse_fail(p, w->line, w->col,
                             "number %s underflows in %s: its smallest normal number is %.2Lg; "
                             "--precision %s can hold it",
                             what, RS_REAL_NAME, lim, rs_precision_name(q));
    return rs_parse_fail(p, w->line, w->col,
                         "number %s underflows in %s: its smallest normal number is %.2Lg", what,
                         RS_REAL_NAME, lim);
}

/* The number a word means when it is written with a decimal comma, as in
 * Portuguese ("0,5" gives "0.5" in buf): digits, one comma, digits. Returns
 * 0 for any other word. */
static int comma_number(const rs_word *w, char *buf, size_t n)
{
    size_t digits = 0, commas = 0, at = 0;
    if (!w->p || w->len >= 40)
        return 0;
    for (size_t i = 0; i < w->len; i++) {
        const char c = w->p[i];
        if (c == ',')
            commas++, at = i;
        else if ((c >= '0' && c <= '9') || (i == 0 && (c == '-' || c == '+')))
            digits += c >= '0' && c <= '9';
        else
            return 0;
    }
    if (commas != 1 || digits == 0 || at == 0 || at + 1 == w->len)
        return 0;
    snprintf(buf, n, "%.*s.%.*s", (int)at, w->p, (int)(w->len - at - 1), w->p + at + 1);
    return 1;
}

/* Reports a word that should have been a number. `after` is the statement or
 * attribute name it follows; `count` and `names` say what was expected. */
static rs_status number_error(parser *p, const rs_word *w, rs_num r, const rs_word *after,
                              int count, const char *names)
{
    char what[80], a[64];
    rs_parse_found(w, what, sizeof what);
    rs_lex_quote(after, a, sizeof a);
    switch (r) {
    case RS_NUM_NONFINITE:
        return rs_parse_fail(p, w->line, w->col, "non-finite number %s", what);
    case RS_NUM_OVERFLOW:
    case RS_NUM_UNDERFLOW:
        return range_error(p, w, what, r == RS_NUM_OVERFLOW);
    case RS_NUM_TOO_LONG:
        return rs_parse_fail(p, w->line, w->col, "number %s has more than %d characters", what,
                             RS_NUM_MAX);
    default: {
        char fix[48];
        if (comma_number(w, fix, sizeof fix)) {
            if (count == 1)
                return rs_parse_fail(p, w->line, w->col,
                                     "expected a number after '%s', found %s; write %s (a decimal "
                                     "point, not a comma)",
                                     a, what, fix);
            return rs_parse_fail(p, w->line, w->col,
                                 "expected %d numbers after '%s' (%s), found %s; write %s (a "
                                 "decimal point, not a comma)",
                                 count, a, names, what, fix);
        }
        if (count == 1)
            return rs_parse_fail(p, w->line, w->col, "expected a number after '%s', found %s", a,
                                 what);
        return rs_parse_fail(p, w->line, w->col, "expected %d numbers after '%s' (%s), found %s",
                             count, a, names, what);
    }
    }
}

/* Reads one number of a `count`-number argument into *out. */
static rs_status read_real(parser *p, const rs_word *after, int count, const char *names,
                           real *out)
{
    rs_word w;
    rs_lex_word(&p->lx, &w);
    rs_num r = rs_lex_real(&w, out);
    if (r != RS_NUM_OK)
        return number_error(p, &w, r, after, count, names);
    if (r_fabs(*out) > RS_REAL_LIMIT) {
        char what[80];
        rs_parse_found(&w, what, sizeof what);
        return range_error(p, &w, what, 1);
    }
    return RS_OK;
}

static rs_status read_vec3(parser *p, const rs_word *after, vec3 *v)
{
    rs_status st;
    if ((st = read_real(p, after, 3, "X Y Z", &v->x)) ||
        (st = read_real(p, after, 3, "X Y Z", &v->y)) ||
        (st = read_real(p, after, 3, "X Y Z", &v->z)))
        return st;
    return RS_OK;
}

/* One colour channel: a number in [0, 1]. A whole number in 2..255 is most
 * likely a 0..255 value, so the message shows the division that converts it. */
static rs_status read_channel(parser *p, const rs_word *after, real *out)
{
    rs_word w;
    rs_lex_word(&p->lx, &w);
    rs_num r = rs_lex_real(&w, out);
    if (r != RS_NUM_OK)
        return number_error(p, &w, r, after, 3, "R G B");
    if (*out >= 0 && *out <= 1)
        return RS_OK;
    char a[64], v[64];
    rs_lex_quote(after, a, sizeof a);
    rs_lex_quote(&w, v, sizeof v);
    if (*out > 1 && *out <= 255 && *out == r_floor(*out))
        return rs_parse_fail(p, w.line, w.col,
                             "'%s' value %s is outside 0..1 (for 0..255 values, divide by 255: "
                             "%s/255 = %.3f)",
                             a, v, v, (double)(*out / 255));
    return rs_parse_fail(p, w.line, w.col, "'%s' value %s is outside 0..1 (each of R G B is 0..1)",
                         a, v);
}

static rs_status read_color(parser *p, const rs_word *after, rs_color *c)
{
    rs_status st;
    if ((st = read_channel(p, after, &c->r)) || (st = read_channel(p, after, &c->g)) ||
        (st = read_channel(p, after, &c->b)))
        return st;
    return RS_OK;
}

/* Tx or Ty: any whole number that fits, so that the camera check, not the
 * parser, explains why 0 or 20000 pixels cannot be a screen. */
static rs_status read_screen_side(parser *p, const char *side, int *out)
{
    rs_word w;
    rs_lex_word(&p->lx, &w);
    rs_num r = rs_lex_whole(&w, -1000000000L, 1000000000L, out);
    char what[80];
    rs_parse_found(&w, what, sizeof what);
    switch (r) {
    case RS_NUM_OK:
        return RS_OK;
    case RS_NUM_NOT_WHOLE:
        return rs_parse_fail(p, w.line, w.col, "screen: %s must be a whole number", side);
    case RS_NUM_RANGE:
        rs_lex_quote(&w, what, sizeof what);
        return rs_parse_fail(p, w.line, w.col,
                             "screen: %s = %s is out of range (a screen has 1..%d pixels a side)",
                             side, what, RS_SCREEN_MAX);
    case RS_NUM_NONFINITE:
        return rs_parse_fail(p, w.line, w.col, "non-finite number %s", what);
    default:
        return rs_parse_fail(p, w.line, w.col,
                             "expected 2 whole numbers after 'screen' (Tx Ty), found %s", what);
    }
}

/* Reads the numbers of one argument of the given type into dest. */
rs_status rs_parse_arg(parser *p, const rs_word *after, arg_type t, void *dest)
{
    switch (t) {
    case ARG_REAL:
        return read_real(p, after, 1, "", dest);
    case ARG_VEC3:
        return read_vec3(p, after, dest);
    case ARG_COLOR:
        return read_color(p, after, dest);
    case ARG_SCREEN: {
        rs_camera_data *d = dest;
        rs_status st = read_screen_side(p, "Tx", &d->Tx);
        return st ? st : read_screen_side(p, "Ty", &d->Ty);
    }
    }
    return RS_OK;
}
