/*
 * code_layout.c — draw: the code panel's blocks laid out: each one wrapped
 * at the panel's width, and the text size at which all of them fit.
 */
#include <math.h>

#include "draw/code_internal.h"

/* Width of the widest line at text size px, measured: the listing mixes
 * bold and regular, and ½ or · may come from a fallback font. */
static double widest(cairo_t *cr, const rs_code *c, const rs_theme *t, double px)
{
    char buf[1024];
    double w = 0, lw;
    for (int i = 0; i < c->n; i++) {
        rs_code_markup(c->line[i], t, buf, sizeof buf);
        rs_text_extent(rs_text_layout(cr, RS_FONT_MONO, px, buf, 1), &lw, NULL);
        w = fmax(w, lw);
    }
    return w;
}

PangoLayout *rs_code_item_layout(cairo_t *cr, const code_item *it, double px, double w)
{
    PangoLayout *l = rs_text_layout(cr, it->font, px * it->size, it->markup, 1);
    if (!l)
        return NULL;
    pango_layout_set_width(l, (int)(fmax(w, px * 4) * PANGO_SCALE));
    pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
    pango_layout_set_indent(l, -(int)(px * 0.602 * 4 * PANGO_SCALE)); /* continuations: 4 characters in */
    return l;
}

/* Height of all items at px in width w, each item's height in it->h. */
static double measure_items(cairo_t *cr, code_item *it, int n, double px, double w)
{
    double sum = 0, lw;
    for (int i = 0; i < n; i++) {
        rs_text_extent(rs_code_item_layout(cr, &it[i], px, w), &lw, &it[i].h);
        it[i].h = fmax(it[i].h, px * 1.3 * (it[i].size < 1 ? 1 : it[i].size));
        sum += it[i].h + it[i].gap * px * 1.3;
    }
    return sum;
}

code_fit rs_code_fit(cairo_t *cr, rs_rect r, rs_rect in, const rs_view *v, const rs_theme *t, const rs_code *c,
                     code_item *it, int n)
{
    /* Size: the panel's em, shrunk so that the widest line fits unwrapped,
     * times the user's font scale; lines wrap past that, and only if the
     * wrapped panel is still too tall does the text shrink to fit. */
    const double gutter_ch = 2.8, ch = 0.602; /* DejaVu Sans Mono advance, in em */
    const double ref = 20; /* text size at which the listing is measured */
    double fit = fmin(in.h / ((c->n + 7) * 1.3), ref * in.w / (widest(cr, c, t, ref) + ref * (gutter_ch + 3.0) * ch));
    double px = fmin(rs_text_em(r, NULL) * 1.3, fit) * (v->font_scale > 0 ? v->font_scale : 1);
    double x0 = 0, w = 0;
    for (int tries = 0; tries < 30; tries++, px *= 0.94) {
        x0 = in.x + px * gutter_ch * ch;
        w = in.x + in.w - px * 0.3 - x0;
        if (measure_items(cr, it, n, px, w) + px * 0.5 <= in.h)
            break;
    }
    const code_fit f = {px, x0, w};
    return f;
}
