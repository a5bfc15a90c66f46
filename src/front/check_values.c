/*
 * check_values.c — front: a values file, the numbers of a student's ray
 * caster written in any language, one quantity a line, read into the
 * records a C submission's child sends (check.h).
 *
 *     VV -4 -2 -10                      a camera quantity: VV DXTV DYTV W H
 *                                       RX RY DXTF DYTF VV1 VV0
 *     pixel 160 120 V -0.1 -0.3 -1      the ray of pixel (x, y)
 *     pixel 160 120 object 1 a 1.1      a b c delta: object 1's equation
 *     pixel 160 120 object 1 roots 2 9.1 11.3   how many real roots, then each
 *     pixel 160 120 object 1 s 9.1      the nearest s (or "s none")
 *     pixel 160 120 object 1 point 0.2 1.3 0.4  P + s·V there
 *     pixel 160 120 intersec 1 9.1      the object hit and its s ("intersec none")
 *
 * '#' starts a comment. A number carries the precision it is written with:
 * half a unit in its last digit widens the tolerance (docs/students.md).
 */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "commands.h"

/* Reads a number at *p; *half gets half a unit in its last written digit. */
static int number(char **p, double *v, double *half)
{
    char *s = *p, *end;
    while (*s == ' ' || *s == '\t')
        s++;
    errno = 0;
    *v = strtod(s, &end);
    if (end == s || errno == ERANGE || !isfinite(*v))
        return 0;
    /* the last digit's place: digits after the point, less the exponent */
    int decimals = 0, exp10 = 0;
    const char *dot = memchr(s, '.', (size_t)(end - s));
    const char *e = s;
    while (e < end && *e != 'e' && *e != 'E')
        e++;
    if (dot)
        decimals = (int)(e - dot - 1);
    if (e < end)
        exp10 = atoi(e + 1);
    *half = 0.5 * pow(10, exp10 - decimals);
    *p = end;
    return 1;
}

static int word(char **p, const char *w)
{
    char *s = *p;
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(w);
    if (strncmp(s, w, n) != 0 || (s[n] && !isspace((unsigned char)s[n])))
        return 0;
    *p = s + n;
    return 1;
}

static int integer(char **p, int *v)
{
    char *s = *p, *end;
    errno = 0;
    long l = strtol(s, &end, 10);
    if (end == s || errno || l < INT_MIN || l > INT_MAX)
        return 0;
    *v = (int)l;
    *p = end;
    return 1;
}

/* Reads n numbers into r->v, their widest half-unit into r->printed. */
static int numbers(char **p, rs_chk_rec *r, int n)
{
    for (int i = 0; i < n; i++) {
        double h;
        if (!number(p, &r->v[i], &h))
            return 0;
        if (h > r->printed)
            r->printed = h;
    }
    return 1;
}

static int at_end(char *p)
{
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
        p++;
    return *p == '\0';
}

/* One line into r. Returns 1, 0 for a blank line, -1 malformed. */
static int parse_line(char *p, rs_chk_rec *r)
{
    static const char *const camera[] = {"VV", "DXTV", "DYTV", "W", "H", "RX", "RY",
                                         "DXTF", "DYTF", "VV1", "VV0"};
    char *hash = strchr(p, '#');
    if (hash)
        *hash = '\0';
    if (at_end(p))
        return 0;
    memset(r, 0, sizeof *r);
    r->x = r->y = r->obj = -1;
    for (int q = 0; q < (int)(sizeof camera / sizeof camera[0]); q++)
        if (word(&p, camera[q])) {
            r->q = q;
            const int dim = q >= RS_Q_W && q <= RS_Q_RY ? 1 : 3;
            return numbers(&p, r, dim) && at_end(p) ? 1 : -1;
        }
    if (!word(&p, "pixel") || !integer(&p, &r->x) || !integer(&p, &r->y))
        return -1;
    if (word(&p, "V")) {
        r->q = RS_Q_V;
        return numbers(&p, r, 3) && at_end(p) ? 1 : -1;
    }
    if (word(&p, "intersec")) {
        r->q = RS_Q_NEAREST;
        if (word(&p, "none")) {
            r->n = -1;
            return at_end(p) ? 1 : -1;
        }
        return integer(&p, &r->n) && r->n >= 0 && numbers(&p, r, 1) && at_end(p) ? 1 : -1;
    }
    if (!word(&p, "object") || !integer(&p, &r->obj) || r->obj < 0)
        return -1;
    static const struct { const char *w; int q; } scalars[] = {
        {"a", RS_Q_A}, {"b", RS_Q_B}, {"c", RS_Q_C}, {"delta", RS_Q_DELTA}, {"Δ", RS_Q_DELTA}};
    for (size_t i = 0; i < sizeof scalars / sizeof scalars[0]; i++)
        if (word(&p, scalars[i].w)) {
            r->q = scalars[i].q;
            return numbers(&p, r, 1) && at_end(p) ? 1 : -1;
        }
    if (word(&p, "roots")) {
        r->q = RS_Q_ROOTS;
        return integer(&p, &r->n) && r->n >= 0 && r->n <= 2 && numbers(&p, r, r->n) && at_end(p)
                   ? 1 : -1;
    }
    if (word(&p, "s")) {
        r->q = RS_Q_S;
        if (word(&p, "none"))
            return at_end(p) ? 1 : -1;
        r->n = 1;
        return numbers(&p, r, 1) && at_end(p) ? 1 : -1;
    }
    if (word(&p, "point")) {
        r->q = RS_Q_POINT;
        return numbers(&p, r, 3) && at_end(p) ? 1 : -1;
    }
    return -1;
}

int rs_chk_values(const char *path, int (*take)(void *ctx, const rs_chk_rec *r), void *ctx)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        rs_report("check: cannot read '%s': %s", path, strerror(errno));
        return 2;
    }
    char line[4096];
    int n = 0, vx = -1, vy = -1;
    while (fgets(line, sizeof line, f)) {
        n++;
        rs_chk_rec r;
        const int got = parse_line(line, &r);
        if (got == 0)
            continue;
        if (got < 0) {
            rs_report("%s:%d: not a line of a values file (see docs/students.md, "
                      "\"A values file\")", path, n);
            fclose(f);
            return 2;
        }
        if (r.q == RS_Q_V)
            vx = r.x, vy = r.y;
        else if (r.x >= 0 && (r.x != vx || r.y != vy)) {
            rs_report("%s:%d: pixel %d %d: its V line must come before its other lines",
                      path, n, r.x, r.y);
            fclose(f);
            return 2;
        }
        r.line = n;
        if (take(ctx, &r))
            break;
    }
    fclose(f);
    return 0;
}
