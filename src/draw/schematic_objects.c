/*
 * schematic_objects.c — draw: the scene's objects in the schematic, and
 * what they hide: each object drawn as its kind outlines it, in depth order
 * on either side of the virtual screen, with its number; the segments and
 * points that a ball hides are told apart.
 *
 * Each object is drawn as its kind outlined it (edges, rings, faces, a
 * ball, a plane: the strokes the snapshot recorded from its kind's outline),
 * so a new kind needs nothing here.
 */
#include <math.h>
#include <stdio.h>

#include "draw/layout_report.h"
#include "draw/schematic_internal.h"

static double larger(double a, double b) { return a > b ? a : b; }
static double smaller(double a, double b) { return a < b ? a : b; }

/* A finite patch of an infinite plane: a square around the point of the plane
 * nearest the figure's centre, as wide as the figure, with grid lines. */
static void draw_plane(cairo_t *cr, const rs_figure *f, dvec3 Q, dvec3 N, dcolor color)
{
    dvec3 C = d3_sub(f->centre, d3_scale(N, d3_dot(d3_sub(f->centre, Q), N)));
    dvec3 a = d3_norm(d3_cross(N, fabs(N.x) < 0.9 ? d3(1, 0, 0) : d3(0, 0, 1)));
    dvec3 b = d3_cross(N, a);
    double h = f->extent * 0.8;
    /* a hit far out on the plane lies on the patch, not in the air beyond
     * it: the patch reaches where the current pixel's ray meets the plane,
     * at every sub-step (so that the labels placed against its outline keep
     * their places while the objects are tested) */
    const dvec3 Po = f->s->scene->cam.Po;
    const double along = f->have_pixel ? d3_dot(f->Vpix, N) : 0;
    const double t = along != 0 ? d3_dot(d3_sub(Q, Po), N) / along : -1;
    if (t > 0 && isfinite(t)) {
        const dvec3 d = d3_sub(d3_at(Po, f->Vpix, t), C);
        const double far = larger(fabs(d3_dot(d, a)), fabs(d3_dot(d, b))) * 1.1;
        h = smaller(larger(h, far), f->extent * 6);
    }
    dvec3 q[4] = {d3_add(C, d3_add(d3_scale(a, -h), d3_scale(b, -h))),
                  d3_add(C, d3_add(d3_scale(a, h), d3_scale(b, -h))),
                  d3_add(C, d3_add(d3_scale(a, h), d3_scale(b, h))),
                  d3_add(C, d3_add(d3_scale(a, -h), d3_scale(b, h)))};
    rs_sch_poly3(cr, f, q, 4);
    rs_sch_set_rgb(cr, color, 0.18);
    rs_sch_ink(cr, f, 0);
    cairo_fill_preserve(cr);
    rs_sch_set_rgb(cr, color, 0.7);
    cairo_set_line_width(cr, f->lw);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_stroke(cr);
    rs_sch_set_rgb(cr, color, 0.3);
    cairo_set_line_width(cr, f->lw * 0.7);
    for (int i = 1; i < 8 && !(f->v->hide & RS_HIDE_GRID); i++) {
        double s = -h + 2 * h * (double)i / 8;
        rs_sch_line3(cr, f, d3_add(C, d3_add(d3_scale(a, s), d3_scale(b, -h))),
                     d3_add(C, d3_add(d3_scale(a, s), d3_scale(b, h))));
        cairo_stroke(cr);
        rs_sch_line3(cr, f, d3_add(C, d3_add(d3_scale(a, -h), d3_scale(b, s))),
                     d3_add(C, d3_add(d3_scale(a, h), d3_scale(b, s))));
        cairo_stroke(cr);
    }
}

/* The shading's gradient (below) runs from the lit circle about
 * c − (0.35, 0.4)·r of radius 0.1·r to the rim; the fraction t (0 to 1) of
 * it at point q is where the circle interpolated between the two passes
 * through q: |p − t·e| = 0.1 + 0.9·t with p = (q − c)/r + (0.35, 0.4) and
 * e = (0.35, 0.4), the larger root (as cairo takes it), in units of r so
 * that it holds for any radius. */
static double shade_at(pt q, pt c, double r)
{
    const double px = (q.x / 2 - c.x / 2) * 2 / r + 0.35, py = (q.y / 2 - c.y / 2) * 2 / r + 0.4;
    const double a = 0.35 * 0.35 + 0.4 * 0.4 - 0.81, b = -2 * (px * 0.35 + py * 0.4 + 0.09);
    const double k = px * px + py * py - 0.01, disc = b * b - 4 * a * k;
    if (!(disc >= 0))
        return 1;
    return fmax(0, fmin(1, (-b - sqrt(disc)) / (2 * a))); /* a < 0: the larger root */
}

/* A sphere is a circle in orthographic projection; the radial fill, lit from
 * the top left of the view, says it is round. A circle far larger than the
 * guard box varies by less than a 64th of its gradient across the panel: it
 * is filled with the gradient's colour at the box's centre. */
static void draw_sphere(cairo_t *cr, const rs_figure *f, dvec3 centre, double radius, dcolor color)
{
    pt c = panel_point(f, centre);
    double r = radius * f->p.scale;
    const int shape = rs_sch_disc(cr, f, c, r);
    if (shape == RS_SCH_DISC_NONE)
        return;
    const double lit[4] = {fmin(1, color.r + 0.35), fmin(1, color.g + 0.35), fmin(1, color.b + 0.35), 0.85};
    const double dark[4] = {color.r * 0.55, color.g * 0.55, color.b * 0.55, 0.75};
    rs_sch_ink(cr, f, 1);
    if (shape == RS_SCH_DISC_WHOLE) {
        cairo_pattern_t *g = cairo_pattern_create_radial(c.x - r * 0.35, c.y - r * 0.4, r * 0.1, c.x, c.y, r);
        cairo_pattern_add_color_stop_rgba(g, 0, lit[0], lit[1], lit[2], lit[3]);
        cairo_pattern_add_color_stop_rgba(g, 1, dark[0], dark[1], dark[2], dark[3]);
        cairo_set_source(cr, g);
        cairo_fill_preserve(cr);
        cairo_pattern_destroy(g);
    } else {
        const rs_rect b = f->guard;
        const double t = shade_at((pt){b.x + b.w / 2, b.y + b.h / 2}, c, r);
        cairo_set_source_rgba(cr, lit[0] + (dark[0] - lit[0]) * t, lit[1] + (dark[1] - lit[1]) * t,
                              lit[2] + (dark[2] - lit[2]) * t, lit[3] + (dark[3] - lit[3]) * t);
        cairo_fill_preserve(cr);
    }
    rs_theme_stroke_style(cr, f->t, RS_ROLE_OBJECT, f->lw);
    cairo_stroke(cr);
}

/* Draws object o by replaying its outline's strokes (snap.h), in the order
 * its kind's outline made them: edges, rings and the outlines of flat faces
 * gather into one path, stroked in the object's colour once the outline is
 * done; faces are filled lightly as they come, a ball is shaded and the
 * plane gets a patch at once. */
static int draw_object(cairo_t *cr, const rs_figure *f, const rs_snap_object *o)
{
    const rs_snap_scene *sc = f->s->scene;
    int wire = 0; /* 1 once the path holds something to stroke */
    rs_sch_begin(cr, f, RS_MARK_DISC); /* the outline, whatever its strokes */
    for (int i = o->first; i < o->first + o->nstrokes; i++) {
        const rs_snap_stroke *k = &sc->strokes[i];
        switch (k->pen) {
        case RS_PEN_ANCHOR:
            break;
        case RS_PEN_SEGMENT:
            rs_sch_line3(cr, f, k->a, k->b);
            wire = 1;
            break;
        case RS_PEN_CIRCLE:
            rs_sch_circle3(cr, f, k->a, k->b, k->r);
            wire = 1;
            break;
        case RS_PEN_DISC:
            rs_sch_circle3(cr, f, k->a, k->b, k->r);
            rs_sch_set_rgb(cr, o->color, 0.35);
            rs_sch_ink(cr, f, 1);
            cairo_fill_preserve(cr);
            wire = 1;
            break;
        case RS_PEN_POLYGON:
            rs_sch_poly3(cr, f, &sc->corners[k->first], k->n);
            rs_sch_set_rgb(cr, o->color, 0.4);
            rs_sch_ink(cr, f, 1);
            cairo_fill_preserve(cr);
            wire = 1;
            break;
        case RS_PEN_BALL:
            draw_sphere(cr, f, k->a, k->r, o->color);
            break;
        case RS_PEN_PLANE:
            if (!(f->v->hide & RS_HIDE_GROUND))
                draw_plane(cr, f, k->a, k->b, o->color);
            break;
        }
    }
    if (!wire)
        return rs_sch_end(cr, f);
    cairo_set_line_width(cr, f->lw * 1.4);
    cairo_set_dash(cr, NULL, 0, 0);
    rs_sch_set_rgb(cr, o->color, 1);
    rs_sch_ink(cr, f, 0);
    cairo_stroke(cr);
    return rs_sch_end(cr, f);
}

/* The survey: each object's outline read once per frame for its anchor and
 * its balls, which the depth order, the numbers and rs_sch_hidden use. */
void rs_sch_survey_objects(rs_figure *f)
{
    const rs_snap_scene *sc = f->s->scene;
    f->ndrawn = sc->nobjects < MAX_DRAWN ? sc->nobjects : MAX_DRAWN;
    f->nball = 0;
    for (int k = 0; k < f->ndrawn; k++) {
        const rs_snap_object *o = &sc->objects[k];
        f->anchored[k] = 0;
        f->mark[k] = -1;
        if (f->nball >= MAX_DRAWN)
            continue;
        for (int i = o->first; i < o->first + o->nstrokes; i++) {
            const rs_snap_stroke *t = &sc->strokes[i];
            if (t->pen == RS_PEN_ANCHOR) {
                f->anchor[k] = t->a;
                f->anchored[k] = 1;
            } else if (t->pen == RS_PEN_BALL && f->nball < MAX_DRAWN) {
                f->ball[f->nball].c = t->a;
                f->ball[f->nball].r = t->r;
                f->nball++;
            }
        }
    }
}

/* Draws the objects on one side of the virtual screen's depth (behind: 1
 * for those farther from the viewer than Pa, planes included), far to near,
 * so that the screen can be drawn between the two halves. */
void rs_sch_draw_objects(cairo_t *cr, rs_figure *f, int behind)
{
    const rs_snap_scene *s = f->s->scene;
    int order[MAX_DRAWN], n = f->ndrawn;
    double depth[MAX_DRAWN];
    for (int k = 0; k < n; k++) {
        order[k] = k;
        depth[k] = f->anchored[k] ? rs_proj_depth(&f->p, f->anchor[k]) : INFINITY;
    }
    /* Far to near (what has no anchor, the planes, first), insertion sort:
     * scenes have few objects. */
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && depth[order[j]] > depth[order[j - 1]]; j--) {
            int tmp = order[j];
            order[j] = order[j - 1];
            order[j - 1] = tmp;
        }
    const double screen = rs_proj_depth(&f->p, s->cam.Pa);
    for (int i = 0; i < n; i++) {
        const rs_snap_object *o = &s->objects[order[i]];
        if ((depth[order[i]] >= screen) != behind)
            continue;
        f->mark[order[i]] = draw_object(cr, f, o);
    }
}

/* Each object's number, the least important labels, above its anchor. */
void rs_sch_label_objects(rs_figure *f)
{
    char m[64];
    for (int k = 0; k < f->ndrawn && f->nlab < RS_SCHEMATIC_MAX_LABELS; k++) {
        if (!f->anchored[k] || (f->v->hide & RS_HIDE_NUMBERS))
            continue;
        pt q = panel_point(f, f->anchor[k]);
        snprintf(m, sizeof m, "%d", k);
        rs_sch_label(f, q, (pt){q.x, q.y + 1}, RS_ROLE_OBJECT, m);
        f->lab[f->nlab - 1].tag = 1;
        f->lab[f->nlab - 1].size = f->v->figure ? 1 : 0.8; /* a figure's text is all one size */
        f->lab[f->nlab - 1].prio = 0;
        rs_sch_names(f, f->mark[k]);
    }
}

/* ---- what hides what ------------------------------------------------------------------ */

/* 1 if scene point q is hidden from the viewer by a ball of an outline (the
 * one shape the schematic fills opaquely): q's projection falls on the
 * ball's disc and q lies behind the ball's near surface there. */
int rs_sch_hidden(const rs_figure *f, dvec3 q)
{
    const pt p = panel_point(f, q);
    const double dq = rs_proj_depth(&f->p, q);
    for (int k = 0; k < f->nball; k++) {
        const pt c = panel_point(f, f->ball[k].c);
        const double r = f->ball[k].r * f->p.scale, d = hypot(p.x - c.x, p.y - c.y);
        if (d >= r * 0.999)
            continue;
        const double front = rs_proj_depth(&f->p, f->ball[k].c) - sqrt(r * r - d * d) / f->p.scale;
        if (dq > front + 1e-9 * (1 + fabs(front)))
            return 1;
    }
    return 0;
}

/* The segment from scene point a to b, solid where it is seen and dashed
 * where a sphere hides it, in pieces. The caller sets the colour and width. */
void rs_sch_seen_segment(cairo_t *cr, const rs_figure *f, dvec3 a, dvec3 b)
{
    enum { PIECES = 40 };
    const double dash[2] = {f->lw * 2.5, f->lw * 2.5};
    int i = 0;
    while (i < PIECES) {
        const int hid = rs_sch_hidden(f, d3_add(a, d3_scale(d3_sub(b, a), ((i + 0.5) / PIECES))));
        int j = i + 1;
        while (j < PIECES && rs_sch_hidden(f, d3_add(a, d3_scale(d3_sub(b, a), ((j + 0.5) / PIECES)))) == hid)
            j++;
        const pt p = panel_point(f, d3_add(a, d3_scale(d3_sub(b, a), ((double)i / PIECES))));
        const pt q = panel_point(f, d3_add(a, d3_scale(d3_sub(b, a), ((double)j / PIECES))));
        cairo_set_dash(cr, hid ? dash : NULL, hid ? 2 : 0, 0);
        rs_sch_segment(cr, f, p, q);
        rs_sch_ink(cr, f, 0);
        cairo_stroke(cr);
        i = j;
    }
    cairo_set_dash(cr, NULL, 0, 0);
}
