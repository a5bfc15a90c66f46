/*
 * schematic_student.c — draw: a student's ray V beside the reference ray
 * in the figure (`raystep check --debug`).
 *
 * Layer: draw (cairo + pango). Depends on schematic_internal.h, student.h.
 *
 * Drawn at a pixel whose numbers diverge, when the student's scan gave it a
 * V: an arrow from Po to Po + V in vermillion (what is wrong, as in the
 * other panels) and dashed, so that it stays apart from the current ray's
 * solid line where the two lie close, labelled "your V".
 */
#include "draw/schematic_internal.h"
#include <stdio.h>

#include "draw/student.h"

void rs_sch_draw_student(cairo_t *cr, fig *f, rs_progress pr)
{
    const rs_student_div *d = pr.x >= 0 ? rs_student_at(f->v->student, pr.x, pr.y) : NULL;
    if (!d || !d->have_V)
        return;
    const vec3 Po = f->c->d.Po, V = v3((real)d->V[0], (real)d->V[1], (real)d->V[2]);
    const pt po = at(f, Po), ps = at(f, v3_add(Po, V));
    const double dash[2] = {f->lw * 4, f->lw * 3};
    rs_theme_rgb(cr, RS_OI_VERMILLION);
    cairo_set_line_width(cr, f->lw);
    cairo_set_dash(cr, dash, 2, 0);
    rs_sch_arrow(cr, f, po, ps, f->em * 0.7);
    cairo_set_dash(cr, NULL, 0, 0);
    char m[96];
    snprintf(m, sizeof m, "<span foreground=\"#D55E00\"><b>%s</b></span>", RS_TR(f->v, "your V"));
    rs_sch_label(f, ps, po, RS_ROLE_MISS, m);
}
