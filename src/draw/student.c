/*
 * student.c — draw: finding a student's divergences by pixel (student.h).
 *
 * Layer: draw. Depends on student.h only.
 */
#include <stddef.h>

#include "draw/student.h"

static long order_of(const rs_student_view *s, int x, int y) { return (long)y * s->Tx + x; }

/* Index of the first pixel divergence at or after scan position at. */
static int lower(const rs_student_view *s, long at)
{
    int lo = s->n > 0 && s->div[0].x < 0 ? 1 : 0, hi = s->n;
    while (lo < hi) {
        const int mid = lo + (hi - lo) / 2;
        if (order_of(s, s->div[mid].x, s->div[mid].y) < at)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

const rs_student_div *rs_student_camera(const rs_student_view *s)
{
    return s && s->n > 0 && s->div[0].x < 0 ? &s->div[0] : NULL;
}

const rs_student_div *rs_student_at(const rs_student_view *s, int x, int y)
{
    if (!s || x < 0)
        return NULL;
    const int i = lower(s, order_of(s, x, y));
    return i < s->n && s->div[i].x == x && s->div[i].y == y ? &s->div[i] : NULL;
}

const rs_student_div *rs_student_next(const rs_student_view *s, int x, int y, int *rank)
{
    if (!s || rs_student_pixels(s) == 0)
        return NULL;
    const int first = lower(s, -1);
    int i = x < 0 ? first : lower(s, order_of(s, x, y) + 1);
    if (i >= s->n)
        i = first;
    if (rank)
        *rank = i - first + 1;
    return &s->div[i];
}

int rs_student_pixels(const rs_student_view *s)
{
    return s ? s->n - (rs_student_camera(s) != NULL) : 0;
}
