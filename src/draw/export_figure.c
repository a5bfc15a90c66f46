/*
 * export_figure.c — draw: one panel as a figure for a slide: its size on
 * the page and its text size worked out before it is drawn.
 *
 * A figure is the panel without its card, frame or title (rs_view.figure),
 * in points at the size it will be shown at, so that its text and lines
 * have absolute sizes. It is drawn first onto recording surfaces, which
 * measure it: once to find the factor that brings its smallest text to
 * the size asked for, once (or twice) to find its ink, to which the page
 * is then cropped with a small margin. The page is drawn from that fit by
 * export.c, the same for PNG, SVG and PDF.
 */
#include "draw/export_figure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw/layout.h"
#include "draw/layout_report.h"
#include "draw/text.h"

#define MARGIN_EM 0.4  /* the margin round the ink, in the smallest text's size */
#define MAX_GROW 4.0   /* the panel grows at most this much to fill the width */

int rs_export_length_parse(const char *s, double *pt)
{
    static const struct { const char *unit; double pt; } units[] = {
        {"pt", 1}, {"in", 72}, {"cm", 72 / 2.54}, {"mm", 72 / 25.4}, {"", 1},
    };
    char *end;
    const double x = s ? strtod(s, &end) : NAN;
    if (!s || end == s || !isfinite(x))
        return 0;
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (strcmp(end, units[i].unit) == 0) {
            const double p = x * units[i].pt;
            if (!(p >= 72 / 2.54 && p <= 7200 / 2.54))
                return 0;
            *pt = p;
            return 1;
        }
    return 0;
}

int rs_export_hide_parse(const char *s, unsigned *bits, char *bad, size_t n)
{
    static const struct { const char *name; unsigned bit; } names[] = {
        {"captions", RS_HIDE_CAPTIONS}, {"numbers", RS_HIDE_NUMBERS}, {"grid", RS_HIDE_GRID},
        {"ground", RS_HIDE_GROUND},     {"names", RS_HIDE_NAMES},
    };
    *bits = 0;
    if (bad && n)
        bad[0] = '\0';
    do {
        const size_t len = strcspn(s, ",");
        size_t k = 0;
        while (k < sizeof names / sizeof names[0] &&
               !(strlen(names[k].name) == len && strncmp(names[k].name, s, len) == 0))
            k++;
        if (k == sizeof names / sizeof names[0]) {
            if (bad && n)
                snprintf(bad, n, "%.*s", (int)len, s);
            return 0;
        }
        *bits |= names[k].bit;
        s += len;
    } while (*s++ == ',');
    return 1;
}

void rs_export_figure_view(rs_view *v, const rs_figure_opts *g, double em)
{
    v->figure = 1;
    v->figure_em = em;
    v->hide = (v->hide | g->hide) & ~g->show;
    v->line_scale = g->line_width > 0 ? g->line_width : 1;
}

void rs_export_figure_draw(cairo_t *cr, int panel, rs_rect r, const rs_view *v)
{
    switch (panel) {
    case RS_PANEL_IMAGE: rs_draw_image(cr, r, v); break;
    case RS_PANEL_SCHEMATIC: rs_draw_schematic(cr, r, v); break;
    case RS_PANEL_CODE: rs_draw_code(cr, r, v); break;
    default: rs_draw_equations(cr, r, v); break;
    }
}

/* Draws the figure of v at em into panel r on a recording surface: its ink
 * (the extents of what it drew, in points) in *ink, and the glyph height of
 * its smallest text in *small (0 if it has none). 0 if nothing was drawn. */
static int measure(const rs_export_opts *o, const rs_figure_opts *g, const rs_view *v0, rs_rect r,
                   double em, rs_rect *ink, double *small)
{
    rs_view v = *v0;
    rs_export_figure_view(&v, g, em);
    cairo_surface_t *s = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, NULL);
    cairo_t *cr = cairo_create(s);
    rs_text_unhinted(cr); /* as the page is drawn */
    rs_layout_report *rep = small ? rs_layout_report_new(r.w, r.h) : NULL;
    rs_layout_report_attach(cr, rep);
    rs_export_figure_draw(cr, o->panel, r, &v);
    rs_layout_report_attach(cr, NULL);
    cairo_destroy(cr);
    if (small)
        *small = rep ? rs_layout_report_smallest(rep) : 0;
    rs_layout_report_free(rep);
    double x, y, w, h;
    cairo_recording_surface_ink_extents(s, &x, &y, &w, &h);
    cairo_surface_destroy(s);
    *ink = (rs_rect){x, y, w, h};
    return w > 0 && h > 0;
}

void rs_export_figure_fit(const rs_export_opts *o, const rs_figure_opts *g, const rs_view *v,
                          rs_figure_fit *fit)
{
    const double W = g->width, text = g->text > 0 ? g->text : RS_FIGURE_TEXT_PT;
    const double margin = text * MARGIN_EM;
    rs_rect r = {0, 0, W, W * (o->w > 0 && o->h > 0 ? o->h / o->w : 0.75)}, ink;
    /* Every text is a fixed fraction of the em (the schematic's, all 0.8
     * of it in a figure), so one measure tells the em whose smallest text
     * is `text`; the font scale is the view's and is measured with it. */
    double small = 0, em = text;
    measure(o, g, v, r, em, &ink, &small);
    const double fs = v->font_scale > 0 ? v->font_scale : 1;
    if (small > 0)
        em = text * (em * fs / small) / fs;
    fit->g = g;
    fit->transparent = g->transparent;
    fit->em = em;
    if (o->sequence) { /* every frame the same page: the panel, W wide, uncropped */
        r.h = ceil(r.h);
        fit->panel = r;
        fit->x = fit->y = 0;
        fit->w = floor(W);
        fit->h = r.h;
        return;
    }
    /* The figure's drawing (not its text) scales with the panel: the panel
     * grows until the ink fills the width asked for, so that the figure is
     * as large as the slide allows and its text no larger than asked. */
    int have = measure(o, g, v, r, em, &ink, NULL);
    const double room = floor(W) - 2; /* the page's width is the ink's rounded out to whole points */
    for (int i = 0; i < 3 && have; i++) {
        const double wide = ink.w + 2 * margin;
        if (wide <= room && wide >= room * 0.97)
            break;
        /* a little short of the width, since the labels move as it grows */
        const double k = fmin(MAX_GROW * W / r.w, (room - 2 * margin) * (i ? 0.985 : 1) / ink.w);
        r.w *= k;
        r.h *= k;
        have = measure(o, g, v, r, em, &ink, NULL);
    }
    /* never wider than asked: labels that move as the panel grows can push
     * the ink past the width, so it shrinks again, a little at a time,
     * until they do not */
    for (int i = 0; i < 24 && have && ink.w + 2 * margin > room; i++) {
        r.w *= 0.985;
        r.h *= 0.985;
        have = measure(o, g, v, r, em, &ink, NULL);
    }
    if (!have) /* nothing drawn: an empty page of the width asked for */
        ink = (rs_rect){r.x + margin, r.y + margin, W - 2 * margin, r.h - 2 * margin};
    fit->panel = r;
    fit->x = floor(ink.x - margin);
    fit->y = floor(ink.y - margin);
    fit->w = ceil(ink.x + ink.w + margin) - fit->x;
    fit->h = ceil(ink.y + ink.h + margin) - fit->y;
}
