/*
 * conceal.c — draw: what a lesson's prediction hides until its reveal
 * (rs_view.conceal): the names it hides and the card a hidden panel shows.
 *
 * A prediction must not show its answer before the class has given one, so
 * the panels that show a named value (the code panel's vectors, the
 * equations panel's numbers) ask rs_conceals first and draw "?" instead; a
 * panel hidden whole is drawn as this card, and the status bar reads "?"
 * for a hidden field (layout.c).
 */
#include <string.h>

#include "draw/layout.h"
#include "draw/layout_report.h"
#include "draw/text.h"

int rs_conceals(const rs_conceal *c, const char *name)
{
    if (!c || !name)
        return 0;
    size_t len = strlen(name);
    while (len && name[len - 1] == ' ')
        len--;
    if (len == 0)
        return 0;
    for (int i = 0; i < c->n && i < RS_CONCEAL_NAMES; i++) {
        const char *h = c->names[i];
        const size_t hl = strlen(h);
        if (hl == len && strncmp(h, name, len) == 0)
            return 1;
        if (hl > len && h[hl - len - 1] == '.' && strncmp(h + hl - len, name, len) == 0)
            return 1;
    }
    return 0;
}

void rs_draw_concealed(cairo_t *cr, rs_rect r, const rs_view *v)
{
    const rs_theme *t = rs_theme_get(v->theme);
    rs_theme_rgb(cr, t->panel);
    cairo_rectangle(cr, r.x, r.y, r.w, r.h);
    cairo_fill(cr);
    rs_theme_rgb(cr, t->border);
    cairo_set_line_width(cr, 1.0 / (v->device_scale > 0 ? v->device_scale : 1));
    cairo_rectangle(cr, r.x + 0.5, r.y + 0.5, r.w - 1, r.h - 1);
    cairo_stroke(cr);
    const double px = rs_text_body(r, v) * 1.2;
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, RS_TR(v, "answer hidden until the reveal"), 0);
    if (!l)
        return;
    pango_layout_set_width(l, (int)((r.w - 2 * px) * PANGO_SCALE));
    pango_layout_set_wrap(l, PANGO_WRAP_WORD);
    pango_layout_set_alignment(l, PANGO_ALIGN_CENTER);
    double w, h;
    rs_text_extent(l, &w, &h);
    cairo_save(cr);
    cairo_rectangle(cr, r.x, r.y, r.w, r.h);
    cairo_clip(cr);
    rs_theme_rgb(cr, t->muted);
    cairo_move_to(cr, r.x + px, r.y + (r.h - h) / 2);
    rs_text_show(cr, l);
    cairo_restore(cr);
}
