/*
 * schematic_student.c — draw: a student's ray V beside the reference ray
 * in the figure (`raystep check --debug`).
 *
 * Drawn at a pixel whose V diverges: an arrow from Po to Po + V in
 * vermillion (what is wrong, as in the other panels) and dashed, so that it
 * stays apart from the current ray's solid line where the two lie close,
 * labelled "your V"; at one whose s diverges (the root taken, the object
 * chosen), the student's point Po + s·V as a vermillion ring, "your X".
 */
#include "draw/layout_report.h"
#include "draw/schematic_internal.h"
#include <stdio.h>

#include "draw/student.h"

void rs_sch_draw_student(cairo_t *cr, rs_figure *f, rs_progress pr)
{
    const rs_student_div *d = pr.x >= 0 ? rs_student_at(f->v->student, pr.x, pr.y) : NULL;
    if (!d || !d->have_V || (!d->V_differs && !d->have_s))
        return;
    const dvec3 Po = f->s->scene->cam.Po, V = d3(d->V[0], d->V[1], d->V[2]);
    const pt po = panel_point(f, Po), ps = panel_point(f, d3_add(Po, V));
    char m[96];
    if (d->V_differs) {
        const double dash[2] = {f->lw * 4, f->lw * 3};
        rs_theme_rgb(cr, RS_OI_VERMILLION);
        cairo_set_line_width(cr, f->lw);
        cairo_set_dash(cr, dash, 2, 0);
        const int mark = rs_sch_arrow(cr, f, po, ps, f->em * 0.7);
        cairo_set_dash(cr, NULL, 0, 0);
        snprintf(m, sizeof m, "<span foreground=\"#D55E00\"><b>%s</b></span>", RS_TR(f->v, "your V"));
        rs_sch_label(f, ps, po, RS_ROLE_MISS, m);
        rs_sch_names(f, mark);
        rs_sch_round(f, 1);
        return;
    }
    /* V agrees (intersec is compared on the student's own V): their point
     * X = Po + s·V at their s, a ring beside the reference's */
    const pt x = panel_point(f, d3_at(Po, V, d->s));
    rs_theme_rgb(cr, RS_OI_VERMILLION);
    cairo_set_line_width(cr, f->lw);
    cairo_new_sub_path(cr);
    cairo_arc(cr, x.x, x.y, f->em * 0.35, 0, 2 * RS_DRAW_PI);
    rs_sch_begin(cr, f, RS_MARK_POINT);
    rs_sch_ink(cr, f, 0);
    const int mark = rs_sch_end(cr, f);
    cairo_stroke(cr);
    snprintf(m, sizeof m, "<span foreground=\"#D55E00\"><b>%s</b></span>", RS_TR(f->v, "your X"));
    rs_sch_label(f, x, po, RS_ROLE_MISS, m);
    rs_sch_names(f, mark);
    rs_sch_round(f, 2);
}
