/*
 * equations_lines.c — draw: the lines of the equations panel laid out and
 * drawn one at a time: tab stops by kind of line, colour and indent, the
 * height each takes once wrapped, and which number lies under the pointer.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw/equations_internal.h"

/* How a line of kind `kind` is set at px: its tab stops, in units of the
 * text size, on one line. A parametric line's "4⇥+ s·..." keeps a space's
 * width (0.35 em) between its two columns, as columns_collide asks of
 * every column. */
static rs_text_set tab_set(rs_eq_tabs kind, double px)
{
    static const struct { int n; PangoTabAlign a[4]; double at[4]; } tabs[] = {
        [RS_EQ_TABS_NONE] = {0, {PANGO_TAB_LEFT}, {0}},
        [RS_EQ_TABS_VECTOR] = {4, {PANGO_TAB_LEFT, PANGO_TAB_RIGHT, PANGO_TAB_RIGHT, PANGO_TAB_RIGHT}, {3.0, 8.6, 14.2, 19.8}},
        [RS_EQ_TABS_SCALAR] = {2, {PANGO_TAB_LEFT, PANGO_TAB_LEFT}, {8.0, 16.0}},
        [RS_EQ_TABS_LINE] = {2, {PANGO_TAB_RIGHT, PANGO_TAB_LEFT}, {9.6, 9.95}},
    };
    rs_text_set how = rs_text_defaults;
    how.ntabs = tabs[kind].n;
    for (int i = 0; i < tabs[kind].n; i++) {
        how.tab_align[i] = tabs[kind].a[i];
        how.tab_at[i] = (int)(tabs[kind].at[i] * px * PANGO_SCALE);
    }
    return how;
}

/* How a line is set: its colour and its indent under its heading. */
static uint32_t line_colour(const rs_eq_line *l, const rs_theme *t)
{
    return l->kind == RS_EQ_NOTE ? (l->missed ? t->role[RS_ROLE_MISS].rgb : t->muted)
         : l->kind == RS_EQ_WINNER ? t->role[RS_ROLE_WINNER].rgb
         : l->kind == RS_EQ_MISS ? t->role[RS_ROLE_MISS].rgb
         : l->kind == RS_EQ_HEAD && l->missed ? t->role[RS_ROLE_MISS].rgb
         : l->kind == RS_EQ_HEAD && l->object >= 0 ? t->title : t->fg;
}

static double line_indent(const rs_eq_line *l, double px)
{
    const int body = l->kind != RS_EQ_HEAD && l->kind != RS_EQ_WINNER && l->kind != RS_EQ_MISS;
    return body && (l->object >= 0 || l->tabs == RS_EQ_TABS_LINE) ? px * 1.3 : 0;
}

/* The layout of markup m at px, tab stops `tabs`, wrapped at width w. */
static PangoLayout *wrapped(cairo_t *cr, const char *m, rs_eq_tabs tabs, double px, double w)
{
    rs_text_set how = tab_set(tabs, px);
    how.width = (int)(fmax(w, px * 4) * PANGO_SCALE);
    how.wrap = PANGO_WRAP_WORD_CHAR;
    how.indent = -(int)(px * 1.5 * PANGO_SCALE); /* continuations hang under the start */
    return rs_text_layout_set(cr, RS_FONT_SANS, px, m, 1, &how);
}

/* A layout of markup m on one line at px with tab stops `tabs`, measured
 * without hinting (rs_text_layout_unhinted: metrics not rounded to the
 * device's pixels): whether a line keeps its columns is decided alike on
 * every surface and at every scale, so a PNG and its 2× copy, a PDF and
 * the window set it the same way. NULL if pango cannot make one. */
static PangoLayout *measured(const char *m, rs_eq_tabs tabs, double px)
{
    const rs_text_set how = tab_set(tabs, px);
    return rs_text_layout_unhinted(RS_FONT_SANS, px, m, 1, &how);
}

/* Width of markup m on one line at px with tab stops `tabs`. */
static double one_line_width(const char *m, rs_eq_tabs tabs, double px)
{
    double lw = 0;
    rs_text_extent(measured(m, tabs, px), &lw, NULL);
    return lw;
}

/* 1 if markup m on one line at px with tab stops `tabs` has a column that
 * runs into the one before it: the text after a tab starts less than a
 * space's width (DejaVu Sans's is 0.32 em; 0.3 leaves hinting its rounding)
 * after the text ahead of it ends: a right-aligned 1000000.5 wider than its
 * column is pushed on by pango, touching its neighbour, and a −0.05362 that
 * fills its column leaves the comma before it close against its minus. */
static int columns_collide(const char *m, rs_eq_tabs tabs, double px)
{
    PangoLayout *lay = measured(m, tabs, px);
    if (!lay)
        return 0;
    const char *text = pango_layout_get_text(lay);
    int touch = 0;
    for (const char *t = strchr(text, '\t'); t && !touch; t = strchr(t + 1, '\t')) {
        if (t == text || !t[1] || t[1] == '\t')
            continue;
        PangoRectangle before, after;
        pango_layout_index_to_pos(lay, (int)(g_utf8_prev_char(t) - text), &before);
        pango_layout_index_to_pos(lay, (int)(t + 1 - text), &after);
        touch = (double)after.x / PANGO_SCALE < (double)(before.x + before.width) / PANGO_SCALE + px * 0.3;
    }
    return touch;
}

/*
 * The layout of line l wrapped at width w (units), at text size px. Columns
 * that do not fit the width (a narrow panel, a large font) or their numbers
 * (1000000.5 is wider than a column) are given up: the
 * tabs become spaces, and if the line is still too wide its first tab (after
 * "V⃗ =") starts a new line, so that a tuple wraps whole rather than
 * between two components, and no tab stop lies past the panel's edge. Each
 * tab is replaced by one byte, so the values' byte columns (the tooltips')
 * still hold.
 */
PangoLayout *rs_eq_line_layout(cairo_t *cr, const rs_eq_line *l, double px, double w)
{
    if (l->tabs == RS_EQ_TABS_NONE || !strchr(l->markup, '\t'))
        return wrapped(cr, l->markup, l->tabs, px, w);
    char m[sizeof l->markup];
    snprintf(m, sizeof m, "%s", l->markup);
    char *first = strchr(m, '\t');
    for (char *p = first; p; p = strchr(p + 1, '\t'))
        *p = ' ';
    /* the columns hold when the line fits and no column runs into another */
    if (one_line_width(l->markup, l->tabs, px) <= w && !columns_collide(l->markup, l->tabs, px))
        return wrapped(cr, l->markup, l->tabs, px, w);
    if (one_line_width(m, RS_EQ_TABS_NONE, px) > w)
        *first = '\n';
    return wrapped(cr, m, RS_EQ_TABS_NONE, px, w);
}

/* Lays out the lines of eq at size px in width w, into box[]; returns the
 * height of lines 0..n−1 with their gaps. */
double rs_eq_measure(cairo_t *cr, const rs_eq_text *eq, int n, double px, double w, eq_box *box)
{
    double sum = 0;
    for (int i = 0; i < n; i++) {
        const rs_eq_line *l = &eq->lines[i];
        double lw, h;
        rs_text_extent(rs_eq_line_layout(cr, l, px, w - line_indent(l, px)), &lw, &h);
        box[i].gap = l->kind == RS_EQ_HEAD && i > 0 ? px * 0.42 : 0;
        box[i].h = fmax(h, px * 1.42);
        sum += box[i].gap + box[i].h;
    }
    return sum;
}

/* raystep compare: the numbers of line i that differ from the other
 * column's (rs_eq_versus) underlined in vermillion, and their characters
 * after the first the two disagree on in vermillion, as panel_compare.c
 * sets two precisions apart. A number printed alike in both, whose
 * difference lies past the digits shown, is underlined alone. */
static void mark_differences(PangoLayout *lay, const rs_eq_text *eq, int i)
{
    PangoAttrList *was = pango_layout_get_attributes(lay);
    PangoAttrList *al = was ? pango_attr_list_copy(was) : pango_attr_list_new();
    const guint16 r = (RS_OI_VERMILLION >> 16 & 0xff) * 257, g = (RS_OI_VERMILLION >> 8 & 0xff) * 257,
                  b = (RS_OI_VERMILLION & 0xff) * 257;
    int any = 0;
    for (int j = 0; j < eq->nvalues; j++) {
        const rs_eq_value *x = &eq->values[j];
        if (x->line != i || !x->differs)
            continue;
        PangoAttribute *u = pango_attr_underline_new(PANGO_UNDERLINE_SINGLE);
        PangoAttribute *uc = pango_attr_underline_color_new(r, g, b);
        PangoAttribute *fg = pango_attr_foreground_new(r, g, b);
        u->start_index = uc->start_index = (guint)x->start;
        u->end_index = uc->end_index = fg->end_index = (guint)x->end;
        fg->start_index = (guint)(x->start + x->agree);
        pango_attr_list_insert(al, u);
        pango_attr_list_insert(al, uc);
        pango_attr_list_insert(al, fg);
        any = 1;
    }
    if (any)
        pango_layout_set_attributes(lay, al);
    pango_attr_list_unref(al);
}

/* One line of the panel at (x, y), wrapped in width w: its band if it is
 * the winner's heading, its text, and the value under the pointer. */
void rs_eq_show_line(cairo_t *cr, const rs_eq_text *eq, int i, rs_rect in, double y, double h,
                     double px, const rs_view *v, const rs_eq_value **tip)
{
    const rs_theme *t = rs_theme_get(v->theme);
    const rs_eq_line *l = &eq->lines[i];
    if (l->winner && l->kind == RS_EQ_HEAD) {
        rs_theme_rgb(cr, t->hl_bg);
        cairo_rectangle(cr, in.x, y, in.w, h);
        cairo_fill(cr);
        rs_theme_rgb(cr, t->role[RS_ROLE_WINNER].rgb);
        cairo_rectangle(cr, in.x, y, px * 0.25, h);
        cairo_fill(cr);
    }
    const double lx = in.x + px * 0.4 + line_indent(l, px);
    PangoLayout *lay = rs_eq_line_layout(cr, l, px, in.x + in.w - px * 0.3 - lx);
    if (!lay)
        return;
    rs_theme_rgb(cr, line_colour(l, t));
    cairo_move_to(cr, lx, y);
    if (v->versus)
        mark_differences(lay, eq, i);
    rs_text_show(cr, lay);
    if (v->hover && !*tip && v->mouse_y >= y && v->mouse_y < y + h && v->mouse_x >= lx) {
        int index, trailing;
        if (pango_layout_xy_to_index(lay, (int)((v->mouse_x - lx) * PANGO_SCALE),
                                     (int)((v->mouse_y - y) * PANGO_SCALE), &index, &trailing))
            for (int j = 0; j < eq->nvalues && !*tip; j++)
                if (eq->values[j].line == i && index >= eq->values[j].start && index < eq->values[j].end)
                    *tip = &eq->values[j];
    }
}
