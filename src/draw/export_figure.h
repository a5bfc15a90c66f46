/*
 * export_figure.h — draw: private to export.c; one panel laid out as a
 * figure for a slide (export_figure.c).
 */
#ifndef RS_DRAW_EXPORT_FIGURE_H
#define RS_DRAW_EXPORT_FIGURE_H

#include "draw/export.h"

/* Where a figure's page lies: the panel it is drawn in and the part of it
 * the page shows, in points, and the em its text is sized from. */
typedef struct rs_figure_fit {
    rs_rect panel;    /* the panel's rectangle, drawn with its origin at (0, 0) */
    double x, y;      /* the page's top-left corner in the panel's coordinates */
    double w, h;      /* the page's size: the ink and a margin, in whole points */
    double em;        /* the view's figure_em */
    const rs_figure_opts *g; /* what was asked for */
    int transparent;  /* g's */
} rs_figure_fit;

/* Measures the figure g of panel o->panel that v shows and fills *fit:
 * its smallest text g->text points, its drawing as wide as g->width
 * allows, the page cropped to its ink with a margin. For a sequence
 * (o->sequence) the page is the whole panel, g->width wide, uncropped, so
 * that the frames, drawn with the first one's fit, have one size and can
 * be flipped through. */
void rs_export_figure_fit(const rs_export_opts *o, const rs_figure_opts *g, const rs_view *v,
                          rs_figure_fit *fit);

/* Sets the view's figure fields from g, with em as its figure_em. */
void rs_export_figure_view(rs_view *v, const rs_figure_opts *g, double em);

/* Draws panel (an RS_PANEL_*) into r. */
void rs_export_figure_draw(cairo_t *cr, int panel, rs_rect r, const rs_view *v);

#endif
