/*
 * mark.c — core, precision-neutral: marks, ranges and their spacing read
 * from the command line (mark.h); range.c turns them into positions.
 */
#include "mark.h"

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
