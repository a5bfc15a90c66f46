/*
 * schematic_shapes.c — draw: the schematic's primitives: arrows and dots in
 * the panel, and the paths of scene-space segments, circles and polygons
 * through the fitted projection.
 */
#include <math.h>

#include "draw/schematic_internal.h"

/* A line from a to b with an arrowhead at b (size in panel units). */
void rs_sch_arrow(cairo_t *cr, pt a, pt b, double head)
{
    double dx = b.x - a.x, dy = b.y - a.y, len = hypot(dx, dy);
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
    cairo_stroke(cr);
    if (len < 1e-9)
        return;
    head = fmin(head, len * 0.6);
    double ux = dx / len, uy = dy / len;
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_move_to(cr, b.x, b.y);
    cairo_line_to(cr, b.x - head * ux + head * 0.45 * uy, b.y - head * uy - head * 0.45 * ux);
    cairo_line_to(cr, b.x - head * ux - head * 0.45 * uy, b.y - head * uy + head * 0.45 * ux);
    cairo_close_path(cr);
    cairo_fill(cr);
    cairo_restore(cr);
}

void rs_sch_dot(cairo_t *cr, pt q, double r)
{
    cairo_new_sub_path(cr);
    cairo_arc(cr, q.x, q.y, r, 0, 2 * RS_DRAW_PI);
    cairo_fill(cr);
}

/* A circle in 3D (centre, unit normal, radius) as a polyline. */
void rs_sch_circle3(cairo_t *cr, const fig *f, vec3 ctr, vec3 nrm, real rad)
{
    vec3 b;
    const vec3 a = rs_outline_across(nrm, &b);
    for (int i = 0; i <= 48; i++) {
        real th = (real)i / 48 * 2 * RS_PI;
        pt q = at(f, v3_add(ctr, v3_add(v3_scale(a, rad * r_cos(th)), v3_scale(b, rad * r_sin(th)))));
        if (i == 0)
            cairo_move_to(cr, q.x, q.y);
        else
            cairo_line_to(cr, q.x, q.y);
    }
}

void rs_sch_line3(cairo_t *cr, const fig *f, vec3 a, vec3 b)
{
    pt p = at(f, a), q = at(f, b);
    cairo_move_to(cr, p.x, p.y);
    cairo_line_to(cr, q.x, q.y);
}

/* The polygon q[0..n) in scene space as one closed sub-path: a flat face, a
 * plane's patch, a block of the virtual screen's cells. */
void rs_sch_poly3(cairo_t *cr, const fig *f, const vec3 *q, int n)
{
    for (int i = 0; i < n; i++) {
        const pt p = at(f, q[i]);
        if (i == 0)
            cairo_move_to(cr, p.x, p.y);
        else
            cairo_line_to(cr, p.x, p.y);
    }
    cairo_close_path(cr);
}

void rs_sch_set_rgb(cairo_t *cr, rs_color c, double alpha)
{
    cairo_set_source_rgba(cr, (double)c.r, (double)c.g, (double)c.b, alpha);
}
