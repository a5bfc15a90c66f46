/*
 * schematic_screen.c — draw: the virtual screen in the schematic: Tx × Ty
 * cells from Po + VV0 along DXTF and DYTF, the picture so far painted on
 * them, the grid, and the current row and pixel.
 */
#include <math.h>
#include <stdio.h>

#include "draw/layout_report.h"
#include "draw/schematic_internal.h"
#include "draw/text.h"

/* The map from pixel space (x right, y down, one unit per pixel) to the panel:
 * orthographic projection is affine, so a cairo matrix does it exactly.
 * Returns 0 when the screen is seen edge-on and the map cannot be inverted,
 * or lies out of the numbers cairo holds. */
static int screen_matrix(const rs_figure *f, cairo_matrix_t *m)
{
    const rs_snap_camera *c = &f->s->scene->cam;
    dvec3 o = d3_add(c->Po, c->VV0);
    pt O = panel_point(f, o), X = panel_point(f, d3_add(o, c->DXTF)), Y = panel_point(f, d3_add(o, c->DYTF));
    cairo_matrix_init(m, X.x - O.x, X.y - O.y, Y.x - O.x, Y.y - O.y, O.x, O.y);
    double det = m->xx * m->yy - m->xy * m->yx;
    double area = (double)c->Tx * c->Ty * fabs(det);
    /* cairo and pixman hold coordinates in fixed point: a map that puts the
     * screen's corner or a pixel's side beyond ±2²² panel units (only where
     * the figure overflowed its fit) is not painted */
    const double big = 4194304;
    if (!(fabs(O.x) < big && fabs(O.y) < big && fabs(m->xx) < big && fabs(m->yx) < big &&
          fabs(m->xy) < big && fabs(m->yy) < big))
        return 0;
    return area > 4.0; /* at least a few square panel units, or it is a line */
}

/* The block of cells x0..x1 × y0..y1 (in pixels) as a closed path. */
static void screen_path(cairo_t *cr, const rs_figure *f, double x0, double y0, double x1, double y1)
{
    const rs_snap_camera *c = &f->s->scene->cam;
    dvec3 o = d3_add(c->Po, c->VV0);
    dvec3 q[4] = {d3_add(o, d3_add(d3_scale(c->DXTF, x0), d3_scale(c->DYTF, y0))),
                  d3_add(o, d3_add(d3_scale(c->DXTF, x1), d3_scale(c->DYTF, y0))),
                  d3_add(o, d3_add(d3_scale(c->DXTF, x1), d3_scale(c->DYTF, y1))),
                  d3_add(o, d3_add(d3_scale(c->DXTF, x0), d3_scale(c->DYTF, y1)))};
    rs_sch_poly3(cr, f, q, 4);
}

/* Grid lines: every k-th, so at most ~24 lines each way; the current row and
 * cell are always outlined, whatever the thinning, and the caption under
 * the figure says how thin the grid is so no one counts its cells as
 * pixels. */
void rs_sch_draw_screen(cairo_t *cr, rs_figure *f, int cx, int cy)
{
    const rs_snap *s = f->s;
    const rs_snap_camera *c = &s->scene->cam;
    const int Tx = c->Tx, Ty = c->Ty;
    cairo_matrix_t m;
    screen_path(cr, f, 0, 0, Tx, Ty);
    rs_theme_rgba(cr, f->t->panel, 0.35);
    cairo_fill(cr);

    /* The picture so far, painted onto the screen through the affine map. */
    long long written = s->written_pixels;
    if (written > 0 && screen_matrix(f, &m)) {
        cairo_surface_t *src = cairo_image_surface_create_for_data((unsigned char *)s->px,
                                                                   CAIRO_FORMAT_RGB24, Tx, Ty, Tx * 4);
        cairo_save(cr);
        int fy = (int)(written / Tx), fx = (int)(written % Tx);
        screen_path(cr, f, 0, 0, Tx, fy);
        if (fx > 0 && fy < Ty)
            screen_path(cr, f, 0, fy, fx, fy + 1);
        cairo_clip(cr);
        cairo_transform(cr, &m);
        /* On a vector page the cells go as blocks with the 0.8 in their
         * alpha: painted with no mask or filter, which importers (Inkscape,
         * office suites) mishandle, and crisp where a viewer smooths. */
        int k = 1;
        cairo_surface_t *blocks =
            rs_image_vector_target(cr)
                ? rs_image_blocks(src, fmax(hypot(m.xx, m.yx), hypot(m.xy, m.yy)), 0.8, &k)
                : NULL;
        cairo_scale(cr, 1.0 / k, 1.0 / k);
        cairo_set_source_surface(cr, blocks ? blocks : src, 0, 0);
        cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
        if (blocks)
            cairo_paint(cr);
        else
            cairo_paint_with_alpha(cr, 0.8);
        cairo_restore(cr);
        if (blocks)
            cairo_surface_destroy(blocks);
        cairo_surface_destroy(src);
    }

    const int kx = Tx > 24 ? (Tx + 23) / 24 : 1, ky = Ty > 24 ? (Ty + 23) / 24 : 1;
    dvec3 o = d3_add(c->Po, c->VV0);
    dvec3 X = d3_scale(c->DXTF, (double)Tx), Y = d3_scale(c->DYTF, (double)Ty);
    /* One stroke per line: cairo rasterises many short strokes faster than
     * one path of crossing lines. */
    rs_theme_stroke_style(cr, f->t, RS_ROLE_GRID, f->lw);
    for (int i = 0; i <= Tx && !(f->v->hide & RS_HIDE_GRID); i += kx) {
        dvec3 a = d3_add(o, d3_scale(c->DXTF, (double)i));
        rs_sch_line3(cr, f, a, d3_add(a, Y));
        cairo_stroke(cr);
    }
    for (int j = 0; j <= Ty && !(f->v->hide & RS_HIDE_GRID); j += ky) {
        dvec3 a = d3_add(o, d3_scale(c->DYTF, (double)j));
        rs_sch_line3(cr, f, a, d3_add(a, X));
        cairo_stroke(cr);
    }
    f->kx = kx, f->ky = ky; /* said under the figure (rs_sch_draw_legend) */
    screen_path(cr, f, 0, 0, Tx, Ty);
    rs_theme_stroke_style(cr, f->t, RS_ROLE_OBJECT, f->lw);
    /* the screen's cells, the picture on them included: its whole face,
     * which labels keep off */
    rs_sch_begin(cr, f, RS_MARK_GRID);
    rs_sch_ink(cr, f, 1);
    rs_sch_ink(cr, f, 0);
    rs_sch_end(cr, f);
    cairo_stroke(cr);
    if (cy >= 0 && cy < Ty) {
        screen_path(cr, f, 0, cy, Tx, cy + 1);
        rs_theme_stroke_style(cr, f->t, RS_ROLE_CURRENT, f->lw * 0.5);
        cairo_stroke(cr);
        screen_path(cr, f, cx, cy, cx + 1, cy + 1);
        rs_theme_rgba(cr, f->t->role[RS_ROLE_CURRENT].rgb, 0.55);
        cairo_fill_preserve(cr);
        rs_theme_stroke_style(cr, f->t, RS_ROLE_CURRENT, f->lw);
        rs_sch_begin(cr, f, RS_MARK_POINT); /* the current pixel's cell */
        rs_sch_ink(cr, f, 0);
        rs_sch_end(cr, f);
        cairo_stroke(cr);
    }
}
