/*
 * schematic_boxes.c — draw: the bounding volume hierarchy in the schematic
 * (H): the boxes the current ray enters, in the order the nearest-hit search
 * opens them, and how many there are.
 */
#include <stdio.h>

#include "draw/layout_report.h"
#include "draw/schematic_internal.h"

/* The box lo..hi as its twelve edges. */
static void box_edges(cairo_t *cr, const rs_figure *f, dvec3 lo, dvec3 hi)
{
    for (int i = 0; i < 4; i++) {
        const int u = i & 1, w = i >> 1; /* which side of the two other axes */
        const double x = u ? hi.x : lo.x, y = w ? hi.y : lo.y;
        const double y2 = u ? hi.y : lo.y, z = w ? hi.z : lo.z;
        rs_sch_line3(cr, f, d3(x, y, lo.z), d3(x, y, hi.z));   /* along z */
        rs_sch_line3(cr, f, d3(lo.x, y2, z), d3(hi.x, y2, z)); /* along x */
        rs_sch_line3(cr, f, d3(x, lo.y, z), d3(x, hi.y, z));   /* along y */
    }
}

/* With v->show_boxes, the boxes of the bounding volume hierarchy that the
 * current ray enters, in the order the nearest-hit search opens them (the
 * snapshot's boxes, the first RS_SNAP_BOXES of them): inner boxes dashed,
 * leaves (their spheres are the ones asked) solid and wider, and how many
 * there were. A scene without a hierarchy says why. */
void rs_sch_draw_boxes(cairo_t *cr, rs_figure *f, const rs_view *v)
{
    const rs_snap *s = f->s;
    const pt po = panel_point(f, s->scene->cam.Po);
    char m[96];
    if (s->boxes_entered < 0) {
        snprintf(m, sizeof m, RS_TR(v, "no hierarchy: fewer than %d spheres"), s->scene->hierarchy_min);
        rs_sch_label(f, (pt){po.x, po.y + 2 * f->em}, po, RS_ROLE_GRID, m);
        return;
    }
    for (int i = 0; i < s->nboxes; i++) {
        const rs_snap_box *b = &s->boxes[i];
        rs_theme_stroke_style(cr, f->t, b->leaf ? RS_ROLE_WINNER : RS_ROLE_GRID,
                              b->leaf ? 2 * f->lw : f->lw);
        if (!b->leaf) {
            const double dash[2] = {f->lw * 3, f->lw * 2};
            cairo_set_dash(cr, dash, 2, 0);
        }
        box_edges(cr, f, b->lo, b->hi);
        rs_sch_begin(cr, f, RS_MARK_LINE);
        rs_sch_ink(cr, f, 0);
        rs_sch_end(cr, f);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
    }
    snprintf(m, sizeof m, RS_TR(v, "<b>BVH</b>: the ray enters %d of %d boxes"), s->boxes_entered,
             s->scene->hierarchy_boxes);
    rs_sch_label(f, (pt){po.x, po.y + 2 * f->em}, po, RS_ROLE_GRID, m);
}
