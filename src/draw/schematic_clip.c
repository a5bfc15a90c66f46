/*
 * schematic_clip.c — draw: every shape of the schematic bounded to a guard
 * box around its panel before cairo sees it: segments, polygons and discs.
 *
 * A scene may hold a sphere of radius 1e300, a plane far out or an object
 * the fit leaves out (past its first points), and a zoom magnifies them all:
 * their panel coordinates can be anything up to infinity. cairo takes
 * coordinates as 24.8 fixed-point numbers and flattens an arc into pieces
 * by its radius, so a radius of 1e30 never returns. Here a shape is cut to
 * the guard box f->guard, the panel widened by its larger side on every
 * side (so a line's width, a cap or an arrowhead at the panel's edge are
 * whole), and what lies outside it is never drawn: the panel's clip hides
 * it anyway. A shape with a coordinate that is not a number at all is left
 * out.
 *
 * The arithmetic is done on half coordinates (a/2 + b/2, b/2 − a/2), which
 * cannot overflow for any finite input; where two astronomically large
 * numbers cancel, the result is as good as the input allows, and clamped to
 * the guard box so that it stays bounded.
 */
#include <math.h>

#include "draw/schematic_internal.h"

static int finite_pt(pt p) { return isfinite(p.x) && isfinite(p.y); }

static double clampd(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

static pt clamp_pt(rs_rect g, pt p) { return (pt){clampd(p.x, g.x, g.x + g.w), clampd(p.y, g.y, g.y + g.h)}; }

int rs_sch_in_guard(const rs_figure *f, pt p)
{
    const rs_rect g = f->guard;
    return p.x >= g.x && p.y >= g.y && p.x <= g.x + g.w && p.y <= g.y + g.h;
}

/* Liang–Barsky on the segment m + t·h, t in [−1, 1]: narrows [*t0, *t1] to
 * where coordinate m + t·h lies in [lo, hi]. Returns 0 if nothing is left. */
static int narrow(double m, double h, double lo, double hi, double *t0, double *t1)
{
    if (h == 0)
        return m >= lo && m <= hi;
    double a = (lo - m) / h, b = (hi - m) / h;
    if (a > b) {
        const double t = a;
        a = b, b = t;
    }
    *t0 = fmax(*t0, a);
    *t1 = fmin(*t1, b);
    return *t0 <= *t1;
}

int rs_sch_clip_segment(const rs_figure *f, pt *a, pt *b)
{
    if (!finite_pt(*a) || !finite_pt(*b))
        return 0;
    const rs_rect g = f->guard;
    const pt m = {a->x / 2 + b->x / 2, a->y / 2 + b->y / 2}, h = {b->x / 2 - a->x / 2, b->y / 2 - a->y / 2};
    double t0 = -1, t1 = 1;
    if (!narrow(m.x, h.x, g.x, g.x + g.w, &t0, &t1) || !narrow(m.y, h.y, g.y, g.y + g.h, &t0, &t1))
        return 0;
    *a = clamp_pt(g, (pt){m.x + t0 * h.x, m.y + t0 * h.y});
    *b = clamp_pt(g, (pt){m.x + t1 * h.x, m.y + t1 * h.y});
    return 1;
}

void rs_sch_segment(cairo_t *cr, const rs_figure *f, pt a, pt b)
{
    if (!rs_sch_clip_segment(f, &a, &b))
        return;
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
}

/* One pass of Sutherland–Hodgman: keeps the part of polygon in[0..n) on the
 * inner side of the line `axis` (0: x, 1: y) = at (side +1: coordinate ≥ at,
 * −1: ≤ at) in out; returns its vertex count (at most 2n). The crossing is
 * interpolated as p·(1 − t) + q·t, which cannot overflow. */
static int cut(const pt *in, int n, int axis, double at, int side, pt *out)
{
    int k = 0;
    for (int i = 0; i < n; i++) {
        const pt p = in[i], q = in[(i + 1) % n];
        const double pc = axis ? p.y : p.x, qc = axis ? q.y : q.x;
        const int pin = side > 0 ? pc >= at : pc <= at, qin = side > 0 ? qc >= at : qc <= at;
        if (pin)
            out[k++] = p;
        if (pin != qin) {
            const double t = clampd((at / 2 - pc / 2) / (qc / 2 - pc / 2), 0, 1);
            const double o = axis ? p.x * (1 - t) + q.x * t : p.y * (1 - t) + q.y * t;
            out[k++] = axis ? (pt){o, at} : (pt){at, o};
        }
    }
    return k;
}

void rs_sch_polygon(cairo_t *cr, const rs_figure *f, const pt *q, int n)
{
    enum { MAX = RS_SCH_POLY_MAX };
    pt a[16 * MAX], b[16 * MAX]; /* each pass at most doubles the vertices */
    if (n < 2 || n > MAX)
        return;
    int inside = 1;
    for (int i = 0; i < n; i++) {
        if (!finite_pt(q[i]))
            return;
        inside &= rs_sch_in_guard(f, q[i]);
        a[i] = q[i];
    }
    const rs_rect g = f->guard;
    if (!inside) {
        n = cut(a, n, 0, g.x, 1, b);
        n = cut(b, n, 0, g.x + g.w, -1, a);
        n = cut(a, n, 1, g.y, 1, b);
        n = cut(b, n, 1, g.y + g.h, -1, a);
    }
    if (n < 2)
        return;
    for (int i = 0; i < n; i++) {
        const pt p = clamp_pt(g, a[i]);
        if (i == 0)
            cairo_move_to(cr, p.x, p.y);
        else
            cairo_line_to(cr, p.x, p.y);
    }
    cairo_close_path(cr);
}

/* The guard box's centre and half its diagonal. */
static pt guard_centre(const rs_figure *f, double *R)
{
    const rs_rect g = f->guard;
    *R = hypot(g.w, g.h) / 2;
    return (pt){g.x + g.w / 2, g.y + g.h / 2};
}

int rs_sch_disc(cairo_t *cr, const rs_figure *f, pt c, double r)
{
    if (!(r > 0) || !finite_pt(c))
        return RS_SCH_DISC_NONE;
    double R;
    const pt g = guard_centre(f, &R);
    const double dx = c.x / 2 - g.x / 2, dy = c.y / 2 - g.y / 2, d = 2 * hypot(dx, dy);
    if (d - r >= R) /* it misses the guard box (r may be inf only if d is: not here) */
        return RS_SCH_DISC_NONE;
    if (r - d >= R) { /* the guard box lies inside it: the box is its visible part */
        const rs_rect b = f->guard;
        cairo_rectangle(cr, b.x, b.y, b.w, b.h);
        return RS_SCH_DISC_COVERS;
    }
    if (r <= 64 * R) { /* the circle crosses the box and is small enough for cairo as it is */
        cairo_new_sub_path(cr);
        cairo_arc(cr, c.x, c.y, r, 0, 2 * RS_DRAW_PI);
        return RS_SCH_DISC_WHOLE;
    }
    /* A circle far larger than the box crosses it: the arc around the
     * direction u from c to the box's centre, wide enough (±3R along w)
     * that its ends lie outside the box, closed 4R inside the disc. With
     * r > 64R the disc is locally a half-plane, so the polygon holds all of
     * the disc that the box holds, and nothing outside the disc. A point of
     * the arc at angle θ from u, relative to the box's centre g, is
     * (r·cos θ − d)·u + r·sin θ·w with r·cos θ − d = (r − d) − 2r·sin²(θ/2),
     * which keeps the small difference r − d exact. */
    enum { N = 64 };
    const double ux = -dx * 2 / d, uy = -dy * 2 / d, wx = -uy, wy = ux;
    const double th = asin(3 * R / r);
    pt q[N + 3];
    for (int i = 0; i <= N; i++) {
        const double t = th * (2.0 * i / N - 1), s = sin(t / 2);
        const double along = (r - d) - 2 * r * s * s, across = r * sin(t);
        q[i] = (pt){g.x + along * ux + across * wx, g.y + along * uy + across * wy};
    }
    q[N + 1] = (pt){q[N].x - 4 * R * ux, q[N].y - 4 * R * uy};
    q[N + 2] = (pt){q[0].x - 4 * R * ux, q[0].y - 4 * R * uy};
    cairo_move_to(cr, q[0].x, q[0].y);
    for (int i = 1; i < N + 3; i++)
        cairo_line_to(cr, q[i].x, q[i].y);
    cairo_close_path(cr);
    return RS_SCH_DISC_ARC;
}
