/*
 * schematic_secondary.c — draw: the effects in the schematic: the lights,
 * and the secondary rays of the current pixel's sample (shadow, mirror and
 * refracted rays), told apart by dashes and labels, never by colour alone.
 */
#include <stdio.h>

#include "draw/schematic_internal.h"
#include "draw/text.h"

/* How a secondary ray is drawn: by dashes and a label, never by colour
 * alone (dashes in units of the line width; the body text's colour). */
static const struct {
    double dash[4];
    int ndash;
    const char *label;
} ray_style[RS_RAY_KIND_COUNT] = {
    [RS_RAY_PRIMARY] = {{0}, 0, "V"},
    [RS_RAY_SHADOW] = {{1.5, 2.5}, 2, "L"},
    [RS_RAY_REFLECTION] = {{7, 3}, 2, "R"},
    [RS_RAY_REFRACTION] = {{7, 2.5, 1.5, 2.5}, 4, "T"},
};

/* The lights (with shading), and the secondary rays of the current pixel's
 * sample: each from its origin to what it hits, to its light, or out of the
 * figure, dashed by kind and labelled L (shadow), R (mirror), T (refracted),
 * with the depth as an index beyond the first generation. */
void rs_sch_draw_secondary(cairo_t *cr, rs_figure *f)
{
    const rs_snap *s = f->s;
    if (!s->fx)
        return;
    const rs_snap_scene *sc = s->scene;
    if (sc->effects & (RS_FX_LAMBERT | RS_FX_PHONG)) /* lit: the lights shade */
        for (int j = 0; j < sc->nlights; j++) {
            pt q = panel_point(f, sc->lights[j].position);
            rs_theme_rgb(cr, f->t->fg);
            const int mark = rs_sch_point(cr, f, q, f->em * 0.3);
            char n[40], m[48];
            snprintf(n, sizeof n, RS_TR(f->v, "light %d"), j);
            snprintf(m, sizeof m, "<b>%s</b>", n);
            rs_sch_label(f, q, (pt){q.x, q.y + f->em}, RS_ROLE_OBJECT, m);
            rs_sch_names(f, mark);
        }
    /* with the ray tree shown (Y) its rays are drawn instead (schematic_tree.c) */
    for (int i = 0; i < s->nsec && i < RS_SECONDARY_MAX && !f->v->show_tree; i++) {
        const rs_snap_secondary *r = &s->sec[i];
        if (r->sample != s->sample && s->phase != RS_PHASE_WRITE)
            continue;
        double len;
        if (r->kind == RS_RAY_SHADOW)
            len = r->hit >= 0 && r->done ? r->s : r->smax;
        else if (r->hit >= 0)
            len = r->s;
        else
            len = 2 * f->extent;
        const pt a = panel_point(f, r->origin), b = panel_point(f, d3_at(r->origin, r->dir, len));
        double d[4];
        /* a lesson's highlight = {"shadow"}: as bold as a highlighted role (draw/theme.c) */
        const int bold = r->kind == RS_RAY_SHADOW && (f->v->highlight & RS_HIGHLIGHT_SHADOW);
        const double w = f->lw * 0.8 * (bold ? 3.0 : 1.0);
        for (int k = 0; k < ray_style[r->kind].ndash; k++)
            d[k] = ray_style[r->kind].dash[k] * w;
        rs_theme_rgb(cr, f->t->fg);
        cairo_set_line_width(cr, w);
        cairo_set_dash(cr, d, ray_style[r->kind].ndash, 0);
        const int mark = rs_sch_arrow(cr, f, a, b, f->em * 0.45);
        cairo_set_dash(cr, NULL, 0, 0);
        char m[96]; /* a label's markup, as f->lab[].markup holds it */
        const char *blocked = r->kind == RS_RAY_SHADOW && r->done && r->hit >= 0 ? " ✕" : "";
        if (r->depth > 1)
            snprintf(m, sizeof m, "<b>%s</b>%s%d%s%s", ray_style[r->kind].label, RS_SUB, r->depth, RS_SUB_END,
                     blocked);
        else
            snprintf(m, sizeof m, "<b>%s</b>%s", ray_style[r->kind].label, blocked);
        const pt mid = {(a.x + b.x) / 2, (a.y + b.y) / 2};
        rs_sch_label(f, mid, (pt){mid.x - (b.y - a.y), mid.y + (b.x - a.x)}, RS_ROLE_OBJECT, m);
        rs_sch_names(f, mark);
        rs_sch_round(f, 2);
    }
}
