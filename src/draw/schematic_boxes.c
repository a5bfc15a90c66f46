/*
 * schematic_boxes.c — draw: the bounding volume hierarchy in the schematic
 * (H): the boxes the current ray enters, in the order the nearest-hit search
 * opens them, and how many there are.
 */
#include <stdio.h>

#include "core/accel.h"
#include "draw/schematic_internal.h"

#define BOXES_SHOWN 64 /* boxes drawn for one ray; a deep walk's count is still told in full */

/* The box lo..hi as its twelve edges. */
static void box_edges(cairo_t *cr, const fig *f, const real lo[3], const real hi[3])
{
    for (int i = 0; i < 4; i++) {
        const int u = i & 1, w = i >> 1; /* which side of the two other axes */
        const real x = u ? hi[0] : lo[0], y = w ? hi[1] : lo[1];
        const real y2 = u ? hi[1] : lo[1], z = w ? hi[2] : lo[2];
        rs_sch_line3(cr, f, v3(x, y, lo[2]), v3(x, y, hi[2]));   /* along z */
        rs_sch_line3(cr, f, v3(lo[0], y2, z), v3(hi[0], y2, z)); /* along x */
        rs_sch_line3(cr, f, v3(x, lo[1], z), v3(x, hi[1], z));   /* along y */
    }
}

/* With v->show_boxes, the boxes of the bounding volume hierarchy that the
 * current ray enters, in the order the nearest-hit search opens them
 * (rs_accel_boxes_visited): inner boxes dashed, leaves (their spheres are
 * the ones asked) solid and wider, and how many there were. A scene without
 * a hierarchy says why. */
void rs_sch_draw_boxes(cairo_t *cr, fig *f, const rs_view *v)
{
    const rs_stepper *st = f->st;
    const rs_scene *s = st->scene;
    const rs_accel *A = s->accel;
    const pt po = at(f, f->c->d.Po);
    char m[96];
    if (!A || !rs_accel_fits(A, s) || A->nnodes == 0) {
        snprintf(m, sizeof m, RS_TR(v, "no hierarchy: fewer than %d spheres"), RS_BVH_MIN);
        rs_sch_label(f, (pt){po.x, po.y + 2 * f->em}, po, RS_ROLE_GRID, m);
        return;
    }
    int idx[BOXES_SHOWN];
    const int n = rs_accel_boxes_visited(A, s, f->c->d.Po, st->V, st->formula, idx, BOXES_SHOWN);
    for (int i = 0; i < n && i < BOXES_SHOWN; i++) {
        const rs_bvh_node *b = &A->nodes[idx[i]];
        rs_theme_stroke_style(cr, f->t, b->count ? RS_ROLE_WINNER : RS_ROLE_GRID,
                              b->count ? 2 * f->lw : f->lw);
        if (!b->count) {
            const double dash[2] = {f->lw * 3, f->lw * 2};
            cairo_set_dash(cr, dash, 2, 0);
        }
        box_edges(cr, f, b->lo, b->hi);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
    }
    snprintf(m, sizeof m, RS_TR(v, "<b>BVH</b>: the ray enters %d of %d boxes"), n, A->nnodes);
    rs_sch_label(f, (pt){po.x, po.y + 2 * f->em}, po, RS_ROLE_GRID, m);
}
