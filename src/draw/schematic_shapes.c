/*
 * schematic_shapes.c — draw: the schematic's primitives: arrows and dots in
 * the panel, and the paths of scene-space segments, circles and polygons
 * through the fitted projection, each cut to the guard box around the panel
 * (schematic_clip.c) before cairo sees it.
 */
#include <math.h>

#include "draw/layout_report.h"
#include "draw/schematic_internal.h"

/* A line from a to b with an arrowhead at b (size in panel units); the head
 * only if b lies in the guard box, for outside it nothing shows. */
int rs_sch_arrow(cairo_t *cr, const rs_figure *f, pt a, pt b, double head)
{
    rs_sch_begin(cr, f, RS_MARK_ARROW);
    rs_sch_segment(cr, f, a, b);
    rs_sch_ink(cr, f, 0);
    cairo_stroke(cr);
    /* a far away (or not a number) is brought in along the line, so the
     * head's direction comes from coordinates that cannot overflow */
    if (!rs_sch_in_guard(f, b) || !rs_sch_clip_segment(f, &a, &b))
        return rs_sch_end(cr, f);
    double dx = b.x - a.x, dy = b.y - a.y, len = hypot(dx, dy);
    if (len < 1e-9)
        return rs_sch_end(cr, f);
    head = fmin(head, len * 0.6);
    double ux = dx / len, uy = dy / len;
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_move_to(cr, b.x, b.y);
    cairo_line_to(cr, b.x - head * ux + head * 0.45 * uy, b.y - head * uy - head * 0.45 * ux);
    cairo_line_to(cr, b.x - head * ux - head * 0.45 * uy, b.y - head * uy + head * 0.45 * ux);
    cairo_close_path(cr);
    rs_sch_ink(cr, f, 1);
    cairo_fill(cr);
    cairo_restore(cr);
    return rs_sch_end(cr, f);
}

void rs_sch_dot(cairo_t *cr, const rs_figure *f, pt q, double r)
{
    if (!rs_sch_in_guard(f, q))
        return;
    cairo_new_sub_path(cr);
    cairo_arc(cr, q.x, q.y, r, 0, 2 * RS_DRAW_PI);
    rs_sch_ink(cr, f, 1);
    cairo_fill(cr);
}

int rs_sch_point(cairo_t *cr, const rs_figure *f, pt q, double r)
{
    rs_sch_begin(cr, f, RS_MARK_POINT);
    rs_sch_dot(cr, f, q, r);
    return rs_sch_end(cr, f);
}

/* A circle in 3D (centre, unit normal, radius) as a polyline, from the two
 * unit vectors across the normal that the core's outlines use
 * (rs_outline_across): a = normalised n × (x, or y when n is near x),
 * b = n × a. */
void rs_sch_circle3(cairo_t *cr, const rs_figure *f, dvec3 ctr, dvec3 nrm, double rad)
{
    const dvec3 a = d3_norm(d3_cross(nrm, fabs(nrm.x) < 0.9 ? d3(1, 0, 0) : d3(0, 1, 0)));
    const dvec3 b = d3_cross(nrm, a);
    pt q[48];
    for (int i = 0; i < 48; i++) {
        double th = (double)i / 48 * 2 * RS_DRAW_PI;
        q[i] = panel_point(f, d3_add(ctr, d3_add(d3_scale(a, rad * cos(th)), d3_scale(b, rad * sin(th)))));
    }
    rs_sch_polygon(cr, f, q, 48);
}

void rs_sch_line3(cairo_t *cr, const rs_figure *f, dvec3 a, dvec3 b)
{
    rs_sch_segment(cr, f, panel_point(f, a), panel_point(f, b));
}

/* The polygon q[0..n) in scene space as one closed sub-path: a flat face, a
 * plane's patch, a block of the virtual screen's cells. */
void rs_sch_poly3(cairo_t *cr, const rs_figure *f, const dvec3 *q, int n)
{
    pt p[RS_SCH_POLY_MAX];
    if (n > RS_SCH_POLY_MAX)
        n = RS_SCH_POLY_MAX;
    for (int i = 0; i < n; i++)
        p[i] = panel_point(f, q[i]);
    rs_sch_polygon(cr, f, p, n);
}

void rs_sch_set_rgb(cairo_t *cr, dcolor c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }
