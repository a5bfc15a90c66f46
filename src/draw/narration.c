/*
 * narration.c — draw: a lesson's narration, large enough to read from the
 * back of a classroom, in a band across the foot of the window.
 *
 * The text is set at a twenty-second of the window's height (33 units on a
 * 720-unit window), wrapped to its width, and shrinks only if the narration
 * would otherwise take more than a third of the window. rs_draw_window
 * gives the panels the height that is left, so the band hides nothing.
 * The lecture's names of more than one word are kept whole on a line.
 */
#include <math.h>
#include <stdlib.h>

#include "draw/layout.h"
#include "draw/layout_report.h"
#include "draw/text.h"

/* The text size for the narration text in a w × h window, and the band's height. */
static double fit(cairo_t *cr, double w, double h, const rs_view *v, const char *text, double *band)
{
    double px = fmax(14, h / 22) * (v->font_scale > 0 ? fmin(v->font_scale, 1.5) : 1);
    for (int i = 0; i < 8; i++) {
        PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, text, 0);
        if (!l)
            break;
        pango_layout_set_width(l, (int)((w - 1.6 * px) * PANGO_SCALE));
        pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
        double tw, th;
        rs_text_extent(l, &tw, &th);
        *band = th + px;
        if (*band <= h / 3)
            break;
        px *= 0.85;
    }
    return px;
}

double rs_narration_height(cairo_t *cr, double w, double h, const rs_view *v)
{
    double band = 0;
    if (v->narration && v->narration[0]) {
        char *text = rs_text_keep_terms(v->lang, v->narration);
        fit(cr, w, h, v, text ? text : v->narration, &band);
        free(text);
    }
    return band;
}

void rs_draw_narration(cairo_t *cr, double w, double h, const rs_view *v)
{
    if (!v->narration || !v->narration[0])
        return;
    double band = 0;
    char *text = rs_text_keep_terms(v->lang, v->narration);
    const char *shown = text ? text : v->narration;
    const double px = fit(cr, w, h, v, shown, &band);
    const rs_theme *t = rs_theme_get(v->theme);
    const double by = h - band;
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, shown, 0);
    free(text); /* the layout keeps its own copy */
    if (!l)
        return;
    pango_layout_set_width(l, (int)((w - 1.6 * px) * PANGO_SCALE));
    pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
    cairo_save(cr);
    rs_layout_report_panel(cr, "narration", (rs_rect){0, by, w, band});
    rs_theme_rgb(cr, t->panel);
    cairo_rectangle(cr, 0, by, w, band);
    cairo_fill(cr);
    rs_theme_stroke_style(cr, t, RS_ROLE_VV, 2 / (v->device_scale > 0 ? v->device_scale : 1));
    cairo_move_to(cr, 0, by + 1);
    cairo_line_to(cr, w, by + 1);
    cairo_stroke(cr);
    rs_theme_rgb(cr, t->fg);
    cairo_move_to(cr, px * 0.8, by + px * 0.5);
    rs_text_show(cr, l);
    cairo_restore(cr);
}
