/*
 * schematic_tree.c — draw: with why this colour (Y), the figure draws the
 * current pixel's whole ray tree (core/tree.h) over the rest, which it
 * dims: every primary, shadow, mirror and refracted ray, in its kind's
 * colour (rs_tree_kind_rgb, as the tree panel marks it) and its kind's
 * dashes, so that colour is never the only thing that tells them apart;
 * mirror and refracted rays with their letter and depth (R₂, T₁), shadow
 * rays ending at the lights their labels name.
 */
#include <stdio.h>

#include "draw/schematic_internal.h"
#include "draw/text.h"

/* Dashes per ray kind, in units of the line width (schematic_secondary.c's). */
static const double dash[RS_RAY_KIND_COUNT][4] = {{0}, {1.5, 2.5}, {7, 3}, {7, 2.5, 1.5, 2.5}};
static const int ndash[RS_RAY_KIND_COUNT] = {0, 2, 2, 4};
static const char letter[RS_RAY_KIND_COUNT] = {'V', 'L', 'R', 'T'};

void rs_sch_draw_tree(cairo_t *cr, rs_figure *f)
{
    const rs_tree *t = f->s->tree;
    if (!f->v->show_tree || !t || t->x < 0)
        return;
    /* what is not the tree, dimmed under a wash of the panel's colour */
    rs_theme_rgba(cr, f->t->panel, 0.55);
    cairo_rectangle(cr, f->in.x, f->in.y, f->in.w, f->in.h);
    cairo_fill(cr);
    for (int i = 0; i < t->nnodes; i++) {
        const rs_tree_node *o = &t->nodes[i];
        const dvec3 P = d3(o->origin[0], o->origin[1], o->origin[2]);
        const dvec3 D = d3(o->dir[0], o->dir[1], o->dir[2]);
        if (!d3_isfinite(P) || !d3_isfinite(D) || d3_len(D) == 0)
            continue;
        /* to its hit, its blocker or its light; out of the figure if it escapes */
        const int ends = o->kind == RS_RAY_SHADOW || o->object >= 0;
        const dvec3 Q = ends ? d3_at(P, D, o->s) : d3_at(P, d3_norm(D), 2 * f->extent);
        const double w = f->lw * 1.1;
        double d[4];
        for (int k = 0; k < ndash[o->kind]; k++)
            d[k] = dash[o->kind][k] * w;
        rs_theme_rgb(cr, rs_tree_kind_rgb(f->v, o->kind));
        cairo_set_line_width(cr, w);
        cairo_set_dash(cr, d, ndash[o->kind], 0);
        const pt a = panel_point(f, P), b = panel_point(f, Q);
        const int mark = rs_sch_arrow(cr, f, a, b, f->em * 0.45);
        cairo_set_dash(cr, NULL, 0, 0);
        rs_sch_names(f, mark);
        if (o->kind == RS_RAY_PRIMARY || o->kind == RS_RAY_SHADOW)
            continue; /* V is named by the lecture's ray already, a shadow ray by its light */
        /* its letter, with its depth past the first generation */
        char m[96];
        if (o->depth > 1)
            snprintf(m, sizeof m, "<b>%c</b>%s%d%s", letter[o->kind], RS_SUB, o->depth, RS_SUB_END);
        else
            snprintf(m, sizeof m, "<b>%c</b>", letter[o->kind]);
        const pt mid = {(a.x + b.x) / 2, (a.y + b.y) / 2};
        rs_sch_label(f, mid, (pt){mid.x - (b.y - a.y), mid.y + (b.x - a.x)}, RS_ROLE_OBJECT, m);
        rs_sch_names(f, mark);
        rs_sch_round(f, 2);
    }
}
