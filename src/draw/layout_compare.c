/* layout_compare.c — draw: the compare window (raystep compare): two columns
 * side by side, each a whole debugger window of its own settings (picture,
 * figure, code, equations and status bar, laid out as rs_draw_window lays
 * out a window of the column's size), under a heading that names the
 * column's settings and counts the pixels where the two differ.
 *
 * The columns' text is sized from a window somewhat wider than a column
 * (rs_compare_em): a column is half the window, and text sized from half a
 * window would be too small to read from the back of a room, while panels
 * about 30 em across (rs_text_em) still hold their lines.
 */
#include <math.h>
#include <stdio.h>

#include "draw/layout.h"
#include "draw/layout_report.h"
#include "draw/text.h"

#define COLUMN_EM_WIDTH 0.7 /* the columns' text: a window this part of the whole's width */

double rs_compare_em(double w, double h) { return rs_text_em_of_window(w * COLUMN_EM_WIDTH, h); }

/* The gap between the columns and around them. */
static double gap_of(double w, double h) { return fmax(4, fmin(w, h) / 160); }

/* The heading band's height: one line of title text and its margins. */
static double heading_height(const rs_view *v, double w, double h)
{
    const double fs = v && v->font_scale > 0 ? v->font_scale : 1;
    return rs_compare_em(w, h) * fs * 1.75;
}

rs_rect rs_compare_column(const rs_view *v, double w, double h, int side)
{
    /* whole units, so that a pointer's point moves into a column exactly */
    const double g = round(gap_of(w, h)), top = round(heading_height(v, w, h) + 2 * g);
    const double cw = floor((w - g) / 2);
    return (rs_rect){side ? w - cw : 0, top, cw, h - top};
}

int rs_compare_hit(const rs_view *v, double w, double h, double mx, double my)
{
    for (int side = 0; side < 2; side++) {
        const rs_rect c = rs_compare_column(v, w, h, side);
        if (mx >= c.x && mx < c.x + c.w && my >= c.y && my < c.y + c.h)
            return side;
    }
    return -1;
}

/* Column `side`'s heading: its letter and settings on the left, the count
 * of the pixels that differ on the right; the settings, which the column's
 * status bar says again, are ellipsised first when the two do not fit. */
static void heading(cairo_t *cr, rs_rect col, double g, double hh, const rs_view *v, int side)
{
    const rs_theme *t = rs_theme_get(v->theme);
    const double em = v->window_em * (v->font_scale > 0 ? v->font_scale : 1), px = em * 0.95;
    const rs_rect band = {col.x, g, col.w, hh};
    rs_theme_rgb(cr, t->panel);
    cairo_rectangle(cr, band.x, band.y, band.w, band.h);
    cairo_fill(cr);
    char count[160] = "", esc[640], m[700];
    if (v->differ)
        snprintf(count, sizeof count,
                 RS_NTR(v, "%ld pixel differs (G: the next)", "%ld pixels differ (G: the next)", v->ndiffer),
                 v->ndiffer);
    const rs_text_role was = rs_layout_report_role(cr, RS_TEXT_TITLE);
    double cw = 0, th = px * 1.2;
    if (count[0]) {
        rs_text_escape(count, esc, sizeof esc);
        rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, esc, 1), &cw, &th);
        rs_text(cr, RS_FONT_SANS, px, band.x + band.w - em * 0.5, band.y + (band.h - th) / 2, 1, t->fg, esc);
        cw += em;
    }
    rs_text_escape(v->column ? v->column : "", esc, sizeof esc);
    snprintf(m, sizeof m, "<b>%s</b>   %s", side ? "B" : "A", esc);
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, m, 1);
    if (l) {
        pango_layout_set_width(l, (int)(fmax(band.w - em - cw, em * 4) * PANGO_SCALE));
        pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
        rs_theme_rgb(cr, t->title);
        cairo_move_to(cr, band.x + em * 0.5, band.y + (band.h - th) / 2);
        rs_text_show(cr, l);
    }
    rs_layout_report_role(cr, was);
    /* the column's colour under its heading, as the two are told apart */
    rs_theme_rgb(cr, side ? RS_OI_BLUE : RS_OI_ORANGE);
    cairo_rectangle(cr, band.x, band.y + band.h - em * 0.12, band.w, em * 0.12);
    cairo_fill(cr);
}

/* The panels and status bar of one column, in its rectangle, as a window of
 * that size draws them. */
static void column(cairo_t *cr, rs_rect col, const rs_view *v)
{
    static void (*const draw[RS_PANEL_COUNT])(cairo_t *, rs_rect, const rs_view *) = {
        [RS_PANEL_IMAGE] = rs_draw_image,
        [RS_PANEL_SCHEMATIC] = rs_draw_schematic,
        [RS_PANEL_CODE] = rs_draw_code,
        [RS_PANEL_EQUATIONS] = rs_draw_equations,
        [RS_PANEL_STATUS] = rs_draw_status,
    };
    cairo_save(cr);
    cairo_translate(cr, col.x, col.y);
    for (int p = 0; p < RS_PANEL_COUNT; p++) {
        const rs_rect r = rs_layout_view_panel(v, col.w, col.h, p);
        if (r.w <= 0 || r.h <= 0)
            continue;
        cairo_save(cr);
        rs_layout_report_panel(cr, rs_layout_panel_name(p), (rs_rect){r.x + col.x, r.y + col.y, r.w, r.h});
        draw[p](cr, r, v);
        cairo_restore(cr);
    }
    cairo_restore(cr);
}

/* Each view draws from its own snapshot (v->snap, or the one its filler
 * fills): a host whose two views both fill theirs would have them share the
 * one thread's snapshot (rs_view_snap), so it hands at least one over filled. */
void rs_draw_compare_window(cairo_t *cr, double w, double h, const rs_view *left, const rs_view *right)
{
    rs_view side[2] = {rs_view_snapped(left), rs_view_snapped(right)};
    const rs_theme *t = rs_theme_get(side[0].theme);
    cairo_save(cr);
    rs_theme_rgb(cr, t->bg);
    cairo_rectangle(cr, 0, 0, w, h);
    cairo_fill(cr);
    for (int i = 0; i < 2; i++) {
        side[i].window_em = rs_compare_em(w, h);
        const rs_rect col = rs_compare_column(&side[i], w, h, i);
        heading(cr, col, gap_of(w, h), heading_height(&side[i], w, h), &side[i], i);
        column(cr, col, &side[i]);
    }
    const rs_view *v = &side[0];
    if (v->confirm_quit) {
        rs_layout_report_panel(cr, "question", (rs_rect){0, 0, w, h});
        rs_draw_question(cr, (rs_rect){0, 0, w, h}, v,
                         RS_TR(v, "Quit raystep? Esc again quits; any other key stays."));
    }
    if (v->show_help) {
        rs_layout_report_panel(cr, "help", (rs_rect){0, 0, w, h});
        rs_draw_help(cr, (rs_rect){0, 0, w, h}, v);
    }
    cairo_restore(cr);
}
