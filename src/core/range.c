/*
 * range.c — core: marks and ranges of the scan, as stepper positions.
 */
#include "range.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Reads a decimal integer of at most 9 digits at *p, advancing *p. */
static int number(const char **p, const char *end, int *v)
{
    long n = 0;
    int digits = 0;
    while (*p < end && **p >= '0' && **p <= '9' && digits < 10) {
        n = n * 10 + (**p - '0');
        (*p)++;
        digits++;
    }
    if (digits == 0 || digits > 9)
        return 0;
    *v = (int)n;
    return 1;
}

rs_status rs_mark_parse(const char *text, size_t len, rs_mark *m, rs_error *e)
{
    const char *p = text, *end = text + len;
    rs_mark r = {0, 0, -1};
    int ok = number(&p, end, &r.x) && p < end && *p++ == ',' && number(&p, end, &r.y);
    if (ok && p < end && *p == ':') {
        p++;
        ok = number(&p, end, &r.sub) && r.sub >= 1;
    }
    if (!ok || p != end)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0,
                            "'%.*s' is not a step (X,Y for a pixel, X,Y:N for its first N sub-steps, N >= 1)",
                            (int)(len > 60 ? 60 : len), text);
    *m = r;
    return RS_OK;
}

rs_status rs_range_parse(const char *text, rs_mark *a, rs_mark *b, rs_error *e)
{
    const char *dots = strstr(text, "..");
    if (!dots)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0,
                            "'%.60s' is not a range (FROM..TO, each X,Y or X,Y:N)", text);
    rs_status st = rs_mark_parse(text, (size_t)(dots - text), a, e);
    if (st == RS_OK)
        st = rs_mark_parse(dots + 2, strlen(dots + 2), b, e);
    return st;
}

int rs_every_parse(const char *name)
{
    static const char *const names[] = {"sub", "pixel", "row"};
    for (int i = 0; name && i < 3; i++)
        if (strcmp(name, names[i]) == 0)
            return i;
    return -1;
}

rs_status rs_mark_pos(rs_stepper *st, const rs_mark *m, long long *pos, rs_error *e)
{
    const int Tx = st->cam.d.Tx, Ty = st->cam.d.Ty;
    if (m->x < 0 || m->y < 0 || m->x >= Tx || m->y >= Ty)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0,
                            "pixel (%d, %d) is off the screen (x in 0..%d, y in 0..%d)", m->x, m->y,
                            Tx - 1, Ty - 1);
    if (m->sub < 0) {
        *pos = rs_stepper_pixel_end(st, m->x, m->y);
        rs_stepper_seek(st, *pos);
        return RS_OK;
    }
    const long long steps = rs_stepper_pixel_steps(st, m->x, m->y);
    if (m->sub > steps)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "pixel (%d, %d) has %lld sub-steps, not %d",
                            m->x, m->y, steps, m->sub);
    rs_stepper_seek(st, rs_stepper_pixel_begin(st, m->x, m->y) + m->sub);
    *pos = st->pos;
    return RS_OK;
}

rs_status rs_range_positions(rs_stepper *st, long long from, long long to, rs_every every,
                             long long **out, long *n, rs_error *e)
{
    if (to < from)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "the range runs backwards: its end comes before its start");
    const rs_step_size size = every == RS_EVERY_SUB ? RS_SIZE_SUB
                            : every == RS_EVERY_ROW ? RS_SIZE_ROW : RS_SIZE_PIXEL;
    long cap = 64, k = 0;
    long long *p = malloc((size_t)cap * sizeof *p);
    if (!p)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
    long long at = from;
    for (;;) {
        if (k == cap) {
            long long *grown = realloc(p, (size_t)(cap *= 2) * sizeof *p);
            if (!grown) {
                free(p);
                return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
            }
            p = grown;
        }
        p[k++] = at;
        rs_stepper_seek(st, at);
        const long long next = rs_stepper_target(st, size, +1);
        if (next <= at || next > to)
            break;
        at = next;
    }
    *out = p;
    *n = k;
    return RS_OK;
}
