/*
 * schematic_vectors.c — draw: the lecture's vectors in the schematic: VV from
 * Po to Pa, UP, VV1 and VV0 to the virtual screen's corners, the current ray
 * V along the line Po + s·V to its hit X and the normal there, DXTF and DYTF
 * at the current pixel, and the names of them all.
 *
 * Vectors too short to see (DXTF is one pixel of the virtual screen) are
 * drawn longer and say by how much, so the labels stay honest.
 */
#include <math.h>
#include <stdio.h>

#include "draw/layout_report.h"
#include "draw/schematic_internal.h"

/* UP as drawn at Po: one tenth of the figure long. */
static dvec3 up_of(const rs_figure *f)
{
    return d3_scale(d3_norm(f->s->scene->cam.UP), f->extent * 0.22);
}

void rs_sch_draw_camera(cairo_t *cr, rs_figure *f)
{
    const rs_snap_camera *c = &f->s->scene->cam;
    const dvec3 Po = c->Po;
    const pt po = panel_point(f, Po);
    rs_theme_stroke_style(cr, f->t, RS_ROLE_CORNER, f->lw);
    f->mark_VV1 = rs_sch_arrow(cr, f, po, panel_point(f, d3_add(Po, c->VV1)), f->em * 0.5);
    f->mark_VV0 = rs_sch_arrow(cr, f, po, panel_point(f, d3_add(Po, c->VV0)), f->em * 0.5);
    rs_theme_stroke_style(cr, f->t, RS_ROLE_VV, f->lw);
    f->mark_VV = rs_sch_arrow(cr, f, po, panel_point(f, c->Pa), f->em * 0.7);
    rs_theme_stroke_style(cr, f->t, RS_ROLE_UP, f->lw);
    f->mark_UP = rs_sch_arrow(cr, f, po, panel_point(f, d3_add(Po, up_of(f))), f->em * 0.6);
}

/* A factor 1, 2, 5, 10, 20, ... that makes a vector of panel length len at
 * least `want` long. */
static double magnify(double len, double want)
{
    if (!(len > 0) || len >= want)
        return 1;
    double k = 1;
    static const double ladder[3] = {2, 5, 10};
    for (double decade = 1; k * len < want && decade < 1e12; decade *= 10)
        for (int i = 0; i < 3 && k * len < want; i++)
            k = ladder[i] * decade;
    return k;
}

/* A vector d drawn from scene point from, magnified to be visible, labelled
 * with its name and the magnification. The factor is chosen from d's true
 * length, not its projection, so a vector seen end-on stays short rather than
 * being stretched a billion times. Returns its tip, in the panel. */
static pt vector_at(cairo_t *cr, rs_figure *f, dvec3 from, dvec3 d, rs_role role, const char *nm)
{
    pt a = panel_point(f, from), b;
    double k = magnify(d3_len(d) * f->p.scale, f->em * 2.6);
    b = panel_point(f, d3_add(from, d3_scale(d, k)));
    rs_theme_stroke_style(cr, f->t, role, f->lw);
    const int mark = rs_sch_arrow(cr, f, a, b, f->em * 0.6);
    char m[64];
    if (k > 1)
        snprintf(m, sizeof m, "<b>%s</b> ×%g", nm, k);
    else
        snprintf(m, sizeof m, "<b>%s</b>", nm);
    rs_sch_label(f, b, a, role, m);
    rs_sch_names(f, mark);
    return b;
}

/* Where the segment from panel point a (inside r) to b (outside) leaves r. */
static pt exit_point(pt a, pt b, rs_rect r)
{
    double t = 1;
    const double dx = b.x - a.x, dy = b.y - a.y;
    if (dx > 0) t = fmin(t, (r.x + r.w - a.x) / dx);
    if (dx < 0) t = fmin(t, (r.x - a.x) / dx);
    if (dy > 0) t = fmin(t, (r.y + r.h - a.y) / dy);
    if (dy < 0) t = fmin(t, (r.y - a.y) / dy);
    t = fmax(0, t);
    return (pt){a.x + dx * t, a.y + dy * t};
}

static int inside(pt q, rs_rect r) { return q.x >= r.x && q.y >= r.y && q.x <= r.x + r.w && q.y <= r.y + r.h; }

/* The current ray's hit X (the winner's if chosen, else the nearest so far,
 * marked "X?") and the normal N there: dashed, and X a ring rather than a
 * dot, when a ball hides it. */
static void draw_hit(cairo_t *cr, rs_figure *f, dvec3 X, dvec3 N, int chosen)
{
    const int hid = rs_sch_hidden(f, X);
    pt px = panel_point(f, X);
    rs_theme_stroke_style(cr, f->t, RS_ROLE_NORMAL, f->lw);
    pt pn = panel_point(f, d3_add(X, d3_scale(N, f->extent * 0.18)));
    if (hid) {
        const double dash[2] = {f->lw * 2, f->lw * 2};
        cairo_set_dash(cr, dash, 2, 0);
    }
    const int normal = rs_sch_arrow(cr, f, px, pn, f->em * 0.55);
    cairo_set_dash(cr, NULL, 0, 0);
    rs_theme_rgb(cr, f->t->role[RS_ROLE_CURRENT].rgb);
    rs_layout_report_begin(cr, RS_MARK_POINT);
    if (hid && rs_sch_in_guard(f, px)) { /* hidden behind a sphere: a ring, not a dot */
        cairo_new_sub_path(cr);
        cairo_arc(cr, px.x, px.y, f->em * 0.28, 0, 2 * RS_DRAW_PI);
        cairo_set_line_width(cr, f->lw);
        rs_layout_report_path(cr, 0);
        cairo_stroke(cr);
    } else if (!hid) {
        rs_sch_dot(cr, f, px, f->em * 0.28);
        rs_theme_rgb(cr, f->t->panel);
        rs_sch_dot(cr, f, px, f->em * 0.12);
    }
    const int x = rs_layout_report_end(cr);
    rs_sch_label(f, pn, px, RS_ROLE_NORMAL, "<b>N" "\xE2\x83\x97" "</b>");
    rs_sch_names(f, normal);
    rs_sch_label(f, px, pn, RS_ROLE_CURRENT, chosen ? "<b>X</b>" : "<b>X</b>?");
    rs_sch_names(f, x);
}

/* The current ray: V from Po to the screen, then on along the line Po + s·V
 * to the hit (the nearest so far while the objects are being tested, the
 * winner once chosen), or out of the figure on a miss; DXTF and DYTF where
 * V meets the screen. pr must have the ray built. */
void rs_sch_draw_ray(cairo_t *cr, rs_figure *f, rs_progress pr)
{
    const rs_snap_camera *c = &f->s->scene->cam;
    const dvec3 Po = c->Po, V = f->s->V;
    const pt po = panel_point(f, Po);
    const int hit = f->s->hit;
    double s_end;
    if (hit >= 0)
        s_end = f->s->hit_s;
    else
        s_end = 1 + 3 * f->extent / fmax(1e-300, d3_len(V));
    pt ps = panel_point(f, d3_add(Po, V)), pe = panel_point(f, d3_at(Po, V, s_end));
    rs_layout_report_begin(cr, RS_MARK_LINE); /* the line Po + s·V beyond the screen */
    if (hit >= 0) {
        rs_theme_stroke_style(cr, f->t, RS_ROLE_CURRENT, f->lw * 0.6);
        rs_sch_seen_segment(cr, f, d3_add(Po, V), d3_at(Po, V, s_end)); /* dashed behind spheres */
    } else {
        rs_theme_stroke_style(cr, f->t, RS_ROLE_MISS, f->lw * 0.8);
        rs_sch_segment(cr, f, ps, pe);
        rs_layout_report_path(cr, 0);
        cairo_stroke(cr);
    }
    rs_layout_report_end(cr);
    rs_theme_stroke_style(cr, f->t, RS_ROLE_CURRENT, f->lw);
    const int ray = rs_sch_arrow(cr, f, po, ps, f->em * 0.7);
    if (hit >= 0 && !inside(pe, f->in)) {
        /* the hit lies outside the view: an arrowhead where the ray leaves it, and a label that says so */
        const pt e = exit_point(ps, pe, f->in);
        const double d = hypot(pe.x - ps.x, pe.y - ps.y);
        const pt back = {e.x - (pe.x - ps.x) / d * f->em * 1.2, e.y - (pe.y - ps.y) / d * f->em * 1.2};
        rs_theme_stroke_style(cr, f->t, RS_ROLE_CURRENT, f->lw);
        const int off = rs_sch_arrow(cr, f, back, e, f->em * 0.8);
        rs_sch_label(f, back, e, RS_ROLE_CURRENT, RS_TR(f->v, "<b>X</b> off view"));
        rs_sch_names(f, off);
    } else if (hit >= 0) {
        draw_hit(cr, f, d3_at(Po, V, s_end), f->s->hit_normal, pr.chosen);
    }
    const pt tip = vector_at(cr, f, d3_add(Po, V), c->DXTF, RS_ROLE_DXTF, "DXTF");
    vector_at(cr, f, d3_add(Po, V), c->DYTF, RS_ROLE_DYTF, "DYTF");
    rs_sch_legend(f, tip, ps, RS_ROLE_DXTF, RS_TR(f->v, "displacement vectors"), "DXTF, DYTF");
    pt mid = {(po.x + ps.x) / 2, (po.y + ps.y) / 2};
    rs_sch_label(f, mid, (pt){mid.x - (ps.y - po.y), mid.y + (ps.x - po.x)}, RS_ROLE_CURRENT, "<b>V</b>");
    rs_sch_names(f, ray);
}

/* Po and Pa as dots, and the names of the camera's points and vectors, with
 * the lecture's own names beside the symbols (OBS and ALVO are its words for
 * Po and Pa). Drawn last, over everything. */
void rs_sch_name_camera(cairo_t *cr, rs_figure *f)
{
    const rs_snap_camera *c = &f->s->scene->cam;
    const dvec3 Po = c->Po;
    const pt po = panel_point(f, Po);
    rs_theme_rgb(cr, f->t->fg);
    const int mpo = rs_sch_point(cr, f, po, f->em * 0.25);
    pt pa = panel_point(f, c->Pa);
    const int mpa = rs_sch_point(cr, f, pa, f->em * 0.2);
    rs_sch_label(f, po, panel_point(f, d3_add(Po, d3_scale(c->VV, 0.3))), RS_ROLE_OBJECT, "<b>Po</b>");
    rs_sch_names(f, mpo);
    rs_sch_label(f, pa, (pt){pa.x + f->em, pa.y + f->em}, RS_ROLE_OBJECT, "<b>Pa</b>");
    rs_sch_names(f, mpa);
    pt vv_mid = panel_point(f, d3_add(Po, d3_scale(c->VV, 0.62)));
    rs_sch_label(f, vv_mid, (pt){vv_mid.x, vv_mid.y + 1}, RS_ROLE_VV, "<b>VV</b>");
    rs_sch_names(f, f->mark_VV);
    pt p1 = panel_point(f, d3_add(Po, c->VV1)), p0 = panel_point(f, d3_add(Po, c->VV0));
    rs_sch_label(f, p1, po, RS_ROLE_CORNER, "<b>VV1</b>");
    rs_sch_names(f, f->mark_VV1);
    rs_sch_label(f, p0, po, RS_ROLE_CORNER, "<b>VV0</b>");
    rs_sch_names(f, f->mark_VV0);
    rs_sch_label(f, panel_point(f, d3_add(Po, up_of(f))), po, RS_ROLE_UP, "<b>UP</b>");
    rs_sch_names(f, f->mark_UP);
    rs_sch_legend(f, vv_mid, (pt){vv_mid.x, vv_mid.y + 1}, RS_ROLE_VV, RS_TR(f->v, "view vector"), "VV");
    rs_sch_names(f, f->mark_VV);
    rs_sch_legend(f, p0, po, RS_ROLE_CORNER, RS_TR(f->v, "initial vector"), "VV0");
    rs_sch_names(f, f->mark_VV0);
    rs_sch_legend(f, po, panel_point(f, d3_add(Po, d3_scale(c->VV, 0.3))), RS_ROLE_OBJECT, "OBS", "Po");
    rs_sch_names(f, mpo);
    rs_sch_legend(f, pa, (pt){pa.x + f->em, pa.y + f->em}, RS_ROLE_OBJECT, "ALVO", "Pa");
    rs_sch_names(f, mpa);
}
