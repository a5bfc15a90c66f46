/*
 * range.c — core: marks and ranges of the scan (mark.h), as stepper positions.
 */
#include "range.h"

#include <stdlib.h>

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
