/*
 * panel_schematic.c — draw: the lecture's missing figure, in 3D.
 *
 * The observer Po, the target Pa, UP, the view vector VV, the virtual screen
 * as Tx × Ty cells (with the picture so far painted on it), VV1 and VV0,
 * DXTF and DYTF at the current pixel, the current ray V and where it hits,
 * and the objects, seen through an orthographic orbit camera fitted to the
 * figure. This file works out the frame's record once and draws the layers
 * back to front; the labels are placed last, over everything.
 */
#include <math.h>
#include <string.h>

#include "draw/schematic_internal.h"
#include "draw/text.h"

/* Draws the schematic into panel r; its labels' boxes go to out (up to max). */
static int draw(cairo_t *cr, rs_rect r, const rs_view *v, rs_label_box *out, int max)
{
    static rs_figure f; /* large; drawing is single-threaded per process */
    static rs_sch_inks ink;
    memset(&f, 0, sizeof f);
    ink.n = ink.ngroups = ink.indexed = 0;
    ink.open = -1;
    ink.kind = RS_INK_FIXED;
    f.ink = &ink;
    f.v = v;
    f.t = rs_theme_highlight(rs_theme_get(v->theme), v->highlight, &f.emphasis);
    const rs_rect content = rs_panel_frame(cr, r, v, RS_TR(v, "Observer, virtual screen and objects"));
    f.s = rs_view_snap(v);
    if (!rs_sch_proj(v, f.s, r, &f.p))
        return 0;
    f.em = rs_text_em(r, v) * 0.8;
    f.body = v->figure ? f.em : rs_text_body(r, v); /* a figure's text is all one size, its own */
    if (v->hide & RS_HIDE_CAPTIONS) /* no legend: the figure takes the strip kept for it */
        f.in = content, f.strip = (rs_rect){content.x, content.y + content.h, content.w, 0};
    else
        f.in = rs_sch_area(content, f.em, f.body, &f.strip);
    const double side = fmax(f.in.w, f.in.h);
    f.guard = (rs_rect){f.in.x - side, f.in.y - side, f.in.w + 2 * side, f.in.h + 2 * side};
    f.lw = fmax(1, f.em / 12) * (v->line_scale > 0 ? v->line_scale : 1);
    f.k = rs_sch_magnify(&f.s->scene->cam);
    rs_sch_measure(&f);
    rs_sch_survey_objects(&f);

    cairo_save(cr);
    cairo_rectangle(cr, f.in.x, f.in.y, f.in.w, f.in.h);
    cairo_clip(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

    const rs_progress pr = rs_progress_of(f.s);
    const int have_ray = pr.built && pr.x >= 0;
    /* the pixel whose ray the labels keep room for: the current one, or at
     * the scan's start (and while the camera is built) pixel (0, 0), the
     * first the scan takes, so that the labels stay put into the scan */
    const int px = pr.x >= 0 && pr.y >= 0 ? pr.x : 0, py = pr.x >= 0 && pr.y >= 0 ? pr.y : 0;
    if ((pr.x >= 0 && pr.y >= 0) || f.s->pos == 0) {
        const rs_snap_camera *c = &f.s->scene->cam;
        f.have_pixel = 1;
        f.Vpix = d3_add(c->VV0, d3_add(d3_scale(c->DXTF, px + 0.5), d3_scale(c->DYTF, py + 0.5)));
    }
    /* the screen between the objects behind it and those before it */
    rs_sch_draw_objects(cr, &f, 1);
    /* while the camera is built, what it has not built yet is a ghost */
    cairo_surface_t *nowhere = NULL;
    if (f.s->pos == 0 && f.s->camera < RS_CAM_STEPS) {
        nowhere = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
        f.ghost = cairo_create(nowhere);
        cairo_matrix_t m;
        cairo_get_matrix(cr, &m);
        cairo_set_matrix(f.ghost, &m);
        cairo_set_line_cap(f.ghost, CAIRO_LINE_CAP_ROUND);
        cairo_set_line_join(f.ghost, CAIRO_LINE_JOIN_ROUND);
    }
    rs_sch_draw_screen(rs_sch_pen(cr, &f, RS_CAM_RX), &f, pr.x, pr.y); /* its size from that step on */
    f.ghosting = 0;
    rs_sch_draw_objects(cr, &f, 0);
    rs_sch_draw_camera(cr, &f);
    rs_sch_draw_construction(cr, &f);
    if (have_ray)
        rs_sch_draw_ray(cr, &f, pr);
    if (have_ray)
        rs_sch_draw_student(cr, &f, pr);
    rs_sch_draw_secondary(cr, &f);
    rs_sch_draw_tree(cr, &f); /* Y: the pixel's ray tree, the rest dimmed */
    if (v->show_boxes && have_ray)
        rs_sch_draw_boxes(cr, &f, v);

    if (f.have_pixel)
        rs_sch_reserve_ray(cr, &f, px, py);

    /* Points and labels last, over everything, in their rounds
     * (schematic_internal.h); the normal between the ray's and the hit's. */
    rs_sch_label_objects(&f);
    rs_sch_name_camera(cr, &f);
    rs_sch_place_labels(cr, &f, 0);
    rs_sch_place_labels(cr, &f, 1);
    rs_sch_draw_normal(cr, &f);
    rs_sch_place_labels(cr, &f, 2);
    cairo_restore(cr);
    rs_sch_draw_legend(cr, &f);
    if (f.ghost) {
        cairo_destroy(f.ghost);
        cairo_surface_destroy(nowhere);
    }
    int n = 0; /* the labels drawn: a ghost's are not */
    for (int i = 0; i < f.np; i++)
        if (!f.placed_ghost[i] && out && n < max)
            out[n++] = f.placed[i];
        else if (!f.placed_ghost[i])
            n++;
    return n;
}

void rs_draw_schematic(cairo_t *cr, rs_rect r, const rs_view *v) { draw(cr, r, v, NULL, 0); }

int rs_schematic_labels(cairo_t *cr, rs_rect r, const rs_view *v, rs_label_box *out, int max)
{
    return draw(cr, r, v, out, max);
}
