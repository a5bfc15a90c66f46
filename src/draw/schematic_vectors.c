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
#include "draw/text.h"

/* UP as drawn at Po: one tenth of the figure long. */
static dvec3 up_of(const rs_figure *f)
{
    return d3_scale(d3_norm(f->s->scene->cam.UP), f->extent * 0.22);
}

/* 1 if the camera's construction has built what step `step` builds (step.h):
 * always once the scan is under way. */
static int built(const rs_figure *f, int step) { return f->s->camera >= step; }

cairo_t *rs_sch_pen(cairo_t *cr, rs_figure *f, int step)
{
    f->ghosting = !built(f, step) && f->ghost;
    return f->ghosting ? f->ghost : cr;
}

void rs_sch_draw_camera(cairo_t *cr, rs_figure *f)
{
    const rs_snap_camera *c = &f->s->scene->cam;
    const dvec3 Po = c->Po;
    const pt po = panel_point(f, Po);
    cairo_t *p = rs_sch_pen(cr, f, RS_CAM_VV1);
    rs_theme_stroke_style(p, f->t, RS_ROLE_CORNER, f->lw);
    f->mark_VV1 = rs_sch_arrow(p, f, po, panel_point(f, d3_add(Po, c->VV1)), f->em * 0.5);
    p = rs_sch_pen(cr, f, RS_CAM_VV0);
    rs_theme_stroke_style(p, f->t, RS_ROLE_CORNER, f->lw);
    f->mark_VV0 = rs_sch_arrow(p, f, po, panel_point(f, d3_add(Po, c->VV0)), f->em * 0.5);
    p = rs_sch_pen(cr, f, RS_CAM_VV);
    rs_theme_stroke_style(p, f->t, RS_ROLE_VV, f->lw);
    f->mark_VV = rs_sch_arrow(p, f, po, panel_point(f, c->Pa), f->em * 0.7);
    f->ghosting = 0;
    rs_theme_stroke_style(cr, f->t, RS_ROLE_UP, f->lw);
    f->mark_UP = rs_sch_arrow(cr, f, po, panel_point(f, d3_add(Po, up_of(f))), f->em * 0.6);
}

/* The factor of the ladder 1, 2, 5, 10, 20, ... that draws a vector `len`
 * long at least `want` long. */
static double ladder(double len, double want)
{
    if (!(len > 0 && isfinite(want)) || len >= want)
        return 1;
    double k = 1;
    static const double rungs[3] = {2, 5, 10};
    for (double decade = 1; k * len < want && decade < 1e12; decade *= 10)
        for (int i = 0; i < 3 && k * len < want; i++)
            k = rungs[i] * decade;
    return k;
}

double rs_sch_magnify(const rs_snap_camera *c)
{
    const double dx = d3_len(c->DXTF), dy = d3_len(c->DYTF);
    return ladder(fmin(dx, dy), fmax(dx * c->Tx, dy * c->Ty) / 6);
}

static int inside(pt q, rs_rect r) { return q.x >= r.x && q.y >= r.y && q.x <= r.x + r.w && q.y <= r.y + r.h; }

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


/* A vector d drawn from scene point from, magnified by the figure's one
 * factor f->k and labelled with its name and the factor, the label looked
 * for at scene point edge (just past the virtual screen's side the vector
 * runs to, at the pixel's row or column) if its tip falls short of it, so
 * that it keeps its place along a row (DXTF) or a column (DYTF). One that
 * runs past the figure stops at its edge, crossed by two short strokes that
 * say it is cut. Returns its tip as drawn, in the panel. */
static pt vector_at(cairo_t *cr, rs_figure *f, dvec3 from, dvec3 d, double k, dvec3 edge, rs_role role,
                    const char *nm)
{
    const pt a = panel_point(f, from);
    pt b = panel_point(f, d3_add(from, d3_scale(d, k)));
    const double in = f->em * 0.4; /* the cut end keeps this far inside */
    const rs_rect keep = {f->in.x + in, f->in.y + in, f->in.w - 2 * in, f->in.h - 2 * in};
    const int cut = inside(a, keep) && !inside(b, keep);
    if (cut)
        b = exit_point(a, b, keep);
    rs_theme_stroke_style(cr, f->t, role, f->lw);
    int mark;
    if (!cut) {
        mark = rs_sch_arrow(cr, f, a, b, f->em * 0.6);
    } else {
        const double len = hypot(b.x - a.x, b.y - a.y);
        const double ux = len > 0 ? (b.x - a.x) / len : 0, uy = len > 0 ? (b.y - a.y) / len : 0;
        const double h = f->em * 0.3, gap = f->lw * 2.5;
        rs_sch_begin(cr, f, RS_MARK_ARROW);
        rs_sch_segment(cr, f, a, b);
        for (int i = 0; i < 2; i++) { /* the cut: two strokes across the end */
            const double cx = b.x - ux * gap * i, cy = b.y - uy * gap * i;
            cairo_move_to(cr, cx - uy * h - ux * h * 0.4, cy + ux * h - uy * h * 0.4);
            cairo_line_to(cr, cx + uy * h + ux * h * 0.4, cy - ux * h + uy * h * 0.4);
        }
        rs_sch_ink(cr, f, 0);
        cairo_stroke(cr);
        mark = rs_sch_end(cr, f);
    }
    char m[64];
    if (k >= 1e4) { /* DXTV on a screen thousands of units wide: ×5×10⁴, as the axes write it */
        const int e = (int)floor(log10(k) + 1e-9);
        char p[32];
        rs_text_pow10(e, p, sizeof p);
        const double lead = k / pow(10, e);
        if (lead > 1.5)
            snprintf(m, sizeof m, "<b>%s</b> ×%.0f×%s", nm, lead, p);
        else
            snprintf(m, sizeof m, "<b>%s</b> ×%s", nm, p);
    } else if (k > 1) {
        snprintf(m, sizeof m, "<b>%s</b> ×%.0f", nm, k);
    } else {
        snprintf(m, sizeof m, "<b>%s</b>", nm);
    }
    rs_sch_label(f, b, a, role, m);
    /* named beyond the screen's edge it runs to, unless its tip is past it */
    const pt e = panel_point(f, edge);
    if (hypot(e.x - a.x, e.y - a.y) > hypot(b.x - a.x, b.y - a.y))
        rs_sch_seek(f, e, a);
    rs_sch_names(f, mark);
    rs_sch_round(f, 1);
    return b;
}

/* While the camera is built (position 0), the displacement vectors at
 * their places as each is made: DXTV and DYTV at the centre of the virtual
 * screen, Pa; DXTF at the middle of the screen's left edge, where VV1 is
 * about to point, and DYTF at its top-left corner, VV0's, where the scan
 * starts. DXTV and DYTV, unit vectors, are magnified as DXTF and DYTF are,
 * by their own factor. */
void rs_sch_draw_construction(cairo_t *cr, rs_figure *f)
{
    const rs_snap_camera *c = &f->s->scene->cam;
    if (f->s->pos != 0)
        return;
    const double kv = ladder(1, fmax(c->W, c->H) / 6);
    const dvec3 p1 = d3_add(c->Po, c->VV1), p0 = d3_add(c->Po, c->VV0);
    vector_at(rs_sch_pen(cr, f, RS_CAM_DXTV), f, c->Pa, c->DXTV, kv, c->Pa, RS_ROLE_DXTF, "DXTV");
    vector_at(rs_sch_pen(cr, f, RS_CAM_DYTV), f, c->Pa, c->DYTV, kv, c->Pa, RS_ROLE_DYTF, "DYTV");
    /* named beyond the screen's edge they run to, as the scan names them:
     * DXTF at its middle row, DYTF at column 0, pixel (0, 0)'s */
    const dvec3 right = d3_add(p0, d3_add(d3_scale(c->DXTF, c->Tx + 1.0), d3_scale(c->DYTF, c->Ty / 2.0)));
    const dvec3 below = d3_add(p0, d3_add(d3_scale(c->DXTF, 0.5), d3_scale(c->DYTF, c->Ty + 1.0)));
    vector_at(rs_sch_pen(cr, f, RS_CAM_DXTF), f, p1, c->DXTF, f->k, right, RS_ROLE_DXTF, "DXTF");
    vector_at(rs_sch_pen(cr, f, RS_CAM_DYTF), f, p0, c->DYTF, f->k, below, RS_ROLE_DYTF, "DYTF");
    f->ghosting = 0;
}

/* The current ray's hit X (the winner's if chosen, else the nearest so far,
 * marked "X?"): a ring rather than a dot when a ball hides it; the normal N
 * there is kept for rs_sch_draw_normal. */
static void draw_hit(cairo_t *cr, rs_figure *f, dvec3 X, dvec3 N, int chosen)
{
    const int hid = rs_sch_hidden(f, X);
    pt px = panel_point(f, X);
    f->normal = (struct normal){1, hid, px, panel_point(f, d3_add(X, d3_scale(N, f->extent * 0.18)))};
    rs_theme_rgb(cr, f->t->role[RS_ROLE_CURRENT].rgb);
    rs_sch_begin(cr, f, RS_MARK_POINT);
    if (hid && rs_sch_in_guard(f, px)) { /* hidden behind a sphere: a ring, not a dot */
        cairo_new_sub_path(cr);
        cairo_arc(cr, px.x, px.y, f->em * 0.28, 0, 2 * RS_DRAW_PI);
        cairo_set_line_width(cr, f->lw);
        rs_sch_ink(cr, f, 0);
        cairo_stroke(cr);
    } else if (!hid) {
        rs_sch_dot(cr, f, px, f->em * 0.28);
        rs_theme_rgb(cr, f->t->panel);
        rs_sch_dot(cr, f, px, f->em * 0.12);
    }
    const int x = rs_sch_end(cr, f);
    rs_sch_label(f, px, f->normal.to, RS_ROLE_CURRENT, chosen ? "<b>X</b>" : "<b>X</b>?");
    /* on a ball's disc: named just outside its rim, straight out from its
     * centre, which moves little as X does */
    for (int k = 0; k < f->nball; k++) {
        const pt c = panel_point(f, f->ball[k].c);
        const double r = f->ball[k].r * f->p.scale, d = hypot(px.x - c.x, px.y - c.y);
        if (d < r && r < f->in.w / 3) {
            const double ux = d > 1e-9 ? (px.x - c.x) / d : 0, uy = d > 1e-9 ? (px.y - c.y) / d : -1;
            rs_sch_seek(f, (pt){c.x + ux * (r + f->em * 0.3), c.y + uy * (r + f->em * 0.3)}, c);
            break;
        }
    }
    rs_sch_names(f, x);
    rs_sch_round(f, 2);
}

/* The first fraction of the segment a–b (drawn hw wide) that enters a
 * label placed so far, 1 if none: where N must stop. */
static double free_run(const rs_figure *f, pt a, pt b, double hw)
{
    enum { STEPS = 64 };
    for (int i = 1; i <= STEPS; i++) {
        const double t = (double)i / STEPS;
        const double x = a.x + (b.x - a.x) * t, y = a.y + (b.y - a.y) * t;
        for (int j = 0; j < f->np; j++) {
            const rs_label_box *l = &f->placed[j];
            if (x + hw > l->x && x - hw < l->x + l->w && y + hw > l->y && y - hw < l->y + l->h)
                return (double)(i - 1) / STEPS;
        }
    }
    return 1;
}

/* N from X, dashed when X is hidden, as long as the labels already placed
 * let it be (it points anywhere, and they were placed without it); at
 * least a third of it, or it is left out with its label. */
void rs_sch_draw_normal(cairo_t *cr, rs_figure *f)
{
    if (!f->normal.have)
        return;
    const pt a = f->normal.from;
    pt b = f->normal.to;
    const double t = free_run(f, a, b, f->em * 0.35);
    if (t < 1.0 / 3)
        return;
    b = (pt){a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
    const int was = f->ink->kind;
    f->ink->kind = RS_INK_HIT;
    rs_theme_stroke_style(cr, f->t, RS_ROLE_NORMAL, f->lw);
    if (f->normal.hidden) {
        const double dash[2] = {f->lw * 2, f->lw * 2};
        cairo_set_dash(cr, dash, 2, 0);
    }
    const int normal = rs_sch_arrow(cr, f, a, b, f->em * 0.55);
    cairo_set_dash(cr, NULL, 0, 0);
    f->ink->kind = was;
    rs_sch_label(f, b, a, RS_ROLE_NORMAL, "<b>N" "\xE2\x83\x97" "</b>");
    rs_sch_names(f, normal);
    rs_sch_round(f, 2);
}

/* How far the ray's line runs on a miss: past the whole figure. */
static double miss_end(const rs_figure *f, dvec3 V) { return 1 + 3 * f->extent / fmax(1e-300, d3_len(V)); }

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
    const double s_end = hit >= 0 ? f->s->hit_s : miss_end(f, V);
    pt ps = panel_point(f, d3_add(Po, V)), pe = panel_point(f, d3_at(Po, V, s_end));
    f->ink->kind = RS_INK_HIT; /* the ray past the screen ends at the hit, which moves */
    rs_sch_begin(cr, f, RS_MARK_LINE); /* the line Po + s·V beyond the screen */
    if (hit >= 0) {
        rs_theme_stroke_style(cr, f->t, RS_ROLE_CURRENT, f->lw * 0.6);
        rs_sch_seen_segment(cr, f, d3_add(Po, V), d3_at(Po, V, s_end)); /* dashed behind spheres */
    } else {
        rs_theme_stroke_style(cr, f->t, RS_ROLE_MISS, f->lw * 0.8);
        rs_sch_segment(cr, f, ps, pe);
        rs_sch_ink(cr, f, 0);
        cairo_stroke(cr);
    }
    rs_sch_end(cr, f);
    f->ink->kind = RS_INK_RAY;
    rs_theme_stroke_style(cr, f->t, RS_ROLE_CURRENT, f->lw);
    const int ray = rs_sch_arrow(cr, f, po, ps, f->em * 0.7);
    f->ink->kind = RS_INK_HIT;
    if (hit >= 0 && !inside(pe, f->in)) {
        /* the hit lies outside the view: an arrowhead where the ray leaves it, and a label that says so */
        const pt e = exit_point(ps, pe, f->in);
        const double d = hypot(pe.x - ps.x, pe.y - ps.y);
        const pt back = {e.x - (pe.x - ps.x) / d * f->em * 1.2, e.y - (pe.y - ps.y) / d * f->em * 1.2};
        rs_theme_stroke_style(cr, f->t, RS_ROLE_CURRENT, f->lw);
        const int off = rs_sch_arrow(cr, f, back, e, f->em * 0.8);
        rs_sch_label(f, back, e, RS_ROLE_CURRENT, RS_TR(f->v, "<b>X</b> off view"));
        rs_sch_names(f, off);
        rs_sch_round(f, 2);
    } else if (hit >= 0) {
        draw_hit(cr, f, d3_at(Po, V, s_end), f->s->hit_normal, pr.chosen);
    }
    f->ink->kind = RS_INK_RAY;
    const dvec3 o = d3_add(Po, c->VV0);
    const dvec3 right = d3_add(o, d3_add(d3_scale(c->DXTF, c->Tx + 1.0), d3_scale(c->DYTF, pr.y + 0.5)));
    const dvec3 below = d3_add(o, d3_add(d3_scale(c->DXTF, pr.x + 0.5), d3_scale(c->DYTF, c->Ty + 1.0)));
    vector_at(cr, f, d3_add(Po, V), c->DXTF, f->k, right, RS_ROLE_DXTF, "DXTF");
    vector_at(cr, f, d3_add(Po, V), c->DYTF, f->k, below, RS_ROLE_DYTF, "DYTF");
    f->ink->kind = RS_INK_FIXED;
    pt mid = {(po.x + ps.x) / 2, (po.y + ps.y) / 2};
    rs_sch_label(f, mid, (pt){mid.x - (ps.y - po.y), mid.y + (ps.x - po.x)}, RS_ROLE_CURRENT, "<b>V</b>");
    rs_sch_names(f, ray);
    rs_sch_round(f, 1);
}

/* The room for the ray of pixel (x, y) at every sub-step: the line from Po
 * through the pixel's centre Po + VV0 + (x + ½)·DXTF + (y + ½)·DYTF (and
 * through the V the snapshot holds, when it differs, as a slip makes it)
 * to past the figure, as wide as X's dot and V's head; and DXTF and DYTF
 * there, magnified, with their heads. */
void rs_sch_reserve_ray(cairo_t *cr, rs_figure *f, int x, int y)
{
    const rs_snap_camera *c = &f->s->scene->cam;
    const rs_progress pr = rs_progress_of(f->s);
    dvec3 V[2];
    int n = 0;
    V[n++] = f->Vpix;
    if (pr.built && pr.x == x && pr.y == y && d3_isfinite(f->s->V))
        V[n++] = f->s->V;
    cairo_save(cr);
    cairo_set_line_width(cr, f->em * 0.8);
    for (int i = 0; i < n; i++) {
        const double s_end = fmax(miss_end(f, V[i]), f->s->hit >= 0 ? f->s->hit_s : 0);
        rs_sch_segment(cr, f, panel_point(f, c->Po), panel_point(f, d3_at(c->Po, V[i], s_end)));
        rs_sch_reserve(cr, f, 0, RS_INK_RES_LINE);
    }
    /* DXTF and DYTF at the pixel's centre, as vector_at draws them */
    const dvec3 at = d3_add(c->Po, V[0]);
    const rs_rect keep = {f->in.x + f->em * 0.4, f->in.y + f->em * 0.4, f->in.w - f->em * 0.8, f->in.h - f->em * 0.8};
    cairo_set_line_width(cr, f->em * 0.7);
    for (int i = 0; i < 2; i++) {
        const pt a = panel_point(f, at);
        pt b = panel_point(f, d3_add(at, d3_scale(i ? c->DYTF : c->DXTF, f->k)));
        if (inside(a, keep) && !inside(b, keep))
            b = exit_point(a, b, keep);
        rs_sch_segment(cr, f, a, b);
        rs_sch_reserve(cr, f, 0, RS_INK_RES_VEC);
    }
    cairo_restore(cr);
}

/* Po and Pa as dots, and the names of the camera's points and vectors: one
 * label each, the lecture's symbol (the legend under the figure gives the
 * lecture's words for them). Drawn last, over everything. */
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
    rs_sch_pen(cr, f, RS_CAM_VV);
    rs_sch_label(f, vv_mid, (pt){vv_mid.x, vv_mid.y + 1}, RS_ROLE_VV, "<b>VV</b>");
    rs_sch_names(f, f->mark_VV);
    pt p1 = panel_point(f, d3_add(Po, c->VV1)), p0 = panel_point(f, d3_add(Po, c->VV0));
    rs_sch_pen(cr, f, RS_CAM_VV1);
    rs_sch_label(f, p1, po, RS_ROLE_CORNER, "<b>VV1</b>");
    rs_sch_names(f, f->mark_VV1);
    rs_sch_pen(cr, f, RS_CAM_VV0);
    rs_sch_label(f, p0, po, RS_ROLE_CORNER, "<b>VV0</b>");
    rs_sch_names(f, f->mark_VV0);
    f->ghosting = 0;
    rs_sch_label(f, panel_point(f, d3_add(Po, up_of(f))), po, RS_ROLE_UP, "<b>UP</b>");
    rs_sch_names(f, f->mark_UP);
}
