/*
 * code_mark.c — draw: where the stepper stands in the code panel's listing:
 * the part the next sub-step executes, the statement the last one ran, and
 * the loop's variables as C holds them.
 */
#include <string.h>

#include "draw/layout.h"

/* The first run of lines with role `role`. */
static rs_code_mark find_role(const rs_code *c, rs_code_role role)
{
    rs_code_mark m = {-1, 0, 0, -1};
    for (int i = 0; i < c->n; i++)
        if (c->role[i] == role) {
            if (m.line < 0)
                m.line = i;
            m.nlines++;
        } else if (m.line >= 0) {
            break;
        }
    return m;
}

/* Narrows a single-line mark to the columns of `part` within its line. */
static rs_code_mark narrow(rs_code_mark m, const rs_code *c, const char *part)
{
    if (m.line < 0)
        return m;
    const char *at = strstr(c->line[m.line], part);
    if (at) {
        m.col0 = (int)(at - c->line[m.line]);
        m.col1 = m.col0 + (int)strlen(part);
    }
    return m;
}

/*
 * The stepper's next sub-step, as a place in the listing. Building V is the
 * start of the loop for pixel (0,0), the end-of-row code for the first pixel
 * of any other row and the DXTF addition otherwise (with incremental
 * stepping), or the direct formula; testing and choosing are the intersec(V)
 * call; writing is putpixel.
 */
static rs_code_mark mark_at(const rs_stepper *st, const rs_code *c, rs_phase phase, int x, int y)
{
    switch (phase) {
    case RS_PHASE_BUILD_V:
        if (st->cam.reading.stepping == RS_STEPPING_DIRECT)
            return find_role(c, RS_CODE_DIRECT);
        if (x == 0 && y == 0)
            return find_role(c, RS_CODE_START);
        return find_role(c, x == 0 ? RS_CODE_ROW : RS_CODE_STEP);
    case RS_PHASE_TEST:
    case RS_PHASE_CHOOSE:
        if (st->fx) {
            /* the primary ray's tests are the call; a secondary ray's, the hit in trace,
             * and a shadow ray's, the blocked() test */
            const rs_ray_frame *f = rs_stepper_ray(st);
            if (!f || f->kind == RS_RAY_PRIMARY)
                return narrow(find_role(c, RS_CODE_TEST), c, "trace(Po, V, 0)");
            if (f->kind == RS_RAY_SHADOW)
                return narrow(find_role(c, RS_CODE_LIGHT), c, "blocked(X, L)");
            return find_role(c, RS_CODE_HIT);
        }
        return narrow(find_role(c, RS_CODE_TEST), c, "if (intersec(V))");
    case RS_PHASE_WRITE:
        if (st->fx)
            return find_role(c, RS_CODE_WRITE);
        return narrow(find_role(c, RS_CODE_TEST), c, "putpixel(x,y,cor);");
    case RS_PHASE_LIGHT: return find_role(c, RS_CODE_LIGHT);
    case RS_PHASE_REFLECT: return find_role(c, RS_CODE_REFLECT);
    case RS_PHASE_REFRACT: return find_role(c, RS_CODE_REFRACT);
    case RS_PHASE_SHADE: return find_role(c, RS_CODE_SHADE);
    }
    rs_code_mark none = {-1, 0, 0, -1};
    return none;
}

rs_code_mark rs_code_current(const rs_stepper *st, const rs_code *c)
{
    rs_code_mark none = {-1, 0, 0, -1};
    if (!st || st->pos >= st->total || st->y >= st->cam.d.Ty)
        return none;
    return mark_at(st, c, st->phase, st->x, st->y);
}

rs_code_mark rs_code_done(const rs_stepper *st, const rs_code *c)
{
    rs_code_mark m = {-1, 0, 0, -1};
    if (!st || st->pos <= 0)
        return m;
    if (st->pos >= st->total) {
        m.line = c->n - 1; /* the loops' closing brace: both loops have ended */
        m.nlines = 1;
        return m;
    }
    const rs_progress p = rs_progress_of(st);
    if (st->fx)
        return mark_at(st, c, st->last.phase, p.x, p.y); /* what the last sub-step ran */
    const rs_phase ph = p.written ? RS_PHASE_WRITE : p.chosen ? RS_PHASE_CHOOSE
                        : p.tested > 0 ? RS_PHASE_TEST : RS_PHASE_BUILD_V;
    return mark_at(st, c, ph, p.x, p.y);
}

rs_code_vars rs_code_state(const rs_stepper *st)
{
    rs_code_vars s = {0, 0, 0, {0, 0, 0}};
    if (!st || st->pos <= 0)
        return s; /* nothing has run: x, y and V hold no value yet */
    s.set = 1;
    s.V = st->V;
    if (st->pos >= st->total) {
        /* after the loops, as C leaves them: x = TX from the last row, y = TY */
        s.x = st->cam.d.Tx;
        s.y = st->cam.d.Ty;
        return s;
    }
    const rs_progress p = rs_progress_of(st);
    s.x = p.x;
    s.y = p.y;
    return s;
}

int rs_code_current_line(const rs_stepper *st, rs_lang lang)
{
    if (!st)
        return -1;
    rs_code c;
    rs_code_listing(st->cam.reading, lang, &c);
    rs_code_listing_effects(&st->scene->effects, &c);
    return rs_code_current(st, &c).line;
}
