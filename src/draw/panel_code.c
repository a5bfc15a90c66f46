/*
 * panel_code.c — draw: the code panel, the lecture's scan loop with the line
 * the next sub-step executes highlighted and the loop's live variables.
 *
 * The listing is the code that is running (code_listing.c); this file
 * frames it under the reading's title, lights the statement the last
 * sub-step ran (code_mark.c) with the part it is about boxed, and numbers
 * the other lines.
 */
#include <math.h>
#include <stdio.h>

#include "draw/code_internal.h"

/* The panel's title: which reading the listing is. */
static const char *reading_title(const rs_code *c, rs_reading r, const rs_view *v)
{
    if (c->verbatim)
        return RS_TR(v, "Scan loop — as printed in the notes");
    if (r.errata == 0)
        return RS_TR(v, "Scan loop — fixed");
    return RS_TR(v, "Scan loop — some readings of the text");
}

/* Boxes the part of listing line `it` that the sub-step is about (byte
 * columns col0..col1), on each visual line it spans once wrapped. */
static void box_part(cairo_t *cr, PangoLayout *l, double x0, double y, rs_rect in, double px, int col0,
                     int col1, const rs_theme *t)
{
    PangoRectangle a, b;
    pango_layout_index_to_pos(l, col0, &a);
    pango_layout_index_to_pos(l, col1 - 1, &b);
    rs_theme_stroke_style(cr, t, RS_ROLE_CURRENT, px / 10);
    const double lh = (double)a.height / PANGO_SCALE;
    double ax = x0 + (double)a.x / PANGO_SCALE, ay = y + (double)a.y / PANGO_SCALE;
    double bx = x0 + (double)(b.x + b.width) / PANGO_SCALE, by = y + (double)b.y / PANGO_SCALE;
    const double left = in.x + 1, right = in.x + in.w - 1.5;
    if (a.y == b.y) {
        cairo_rectangle(cr, fmax(left, ax - px * 0.15), ay + lh * 0.04, fmin(right, bx + px * 0.15) - fmax(left, ax - px * 0.15), lh * 0.92);
    } else { /* split by the wrap: the end of one visual line, the start of the next */
        cairo_rectangle(cr, fmax(left, ax - px * 0.15), ay + lh * 0.04, right - fmax(left, ax - px * 0.15), lh * 0.92);
        cairo_rectangle(cr, x0 + px * 0.602 * 4 - px * 0.15, by + lh * 0.04, fmin(right, bx + px * 0.15) - (x0 + px * 0.602 * 4 - px * 0.15), lh * 0.92);
    }
    cairo_stroke(cr);
}

void rs_draw_code(cairo_t *cr, rs_rect r, const rs_view *v)
{
    const rs_theme *t = rs_theme_get(v->theme);
    const rs_stepper *st = v->st;
    rs_code c;
    rs_code_listing(st ? st->cam.reading : rs_reading_fixed(), v->lang, &c);
    if (st)
        rs_code_listing_effects(&st->scene->effects, &c);
    rs_rect in = rs_panel_frame(cr, r, v, reading_title(&c, st ? st->cam.reading : rs_reading_fixed(), v));
    cairo_save(cr);
    cairo_rectangle(cr, in.x, in.y, in.w, in.h);
    cairo_clip(cr);

    /* What the panel shows: the listing, then the loop's variables as C
     * holds them once the lit statement has run, and the camera's vectors
     * the loop adds, like a debugger's watch window. */
    static code_item it[RS_CODE_MAX_LINES + 8];
    int n = 0;
    for (int i = 0; i < c.n; i++, n++) {
        rs_code_markup(c.line[i], t, it[n].markup, sizeof it[n].markup);
        it[n].font = RS_FONT_MONO, it[n].size = 1, it[n].rgb = t->fg, it[n].line = i, it[n].gap = 0;
    }
    if (st)
        n += rs_code_watch(v, t, it + n);
    const code_fit f = rs_code_fit(cr, r, in, v, t, &c, it, n);
    const double px = f.px, x0 = f.x0, w = f.w;
    const double lh = px * 1.3;

    rs_code_mark m = rs_code_done(st, &c);
    double y = in.y + px * 0.3;
    char num[16];
    for (int i = 0; i < n; i++) {
        const int line = it[i].line;
        y += it[i].gap * lh;
        if (i == c.n) { /* the rule between the listing and the watch lines */
            rs_theme_rgb(cr, t->border);
            cairo_set_line_width(cr, 1.0 / (v->device_scale > 0 ? v->device_scale : 1));
            cairo_move_to(cr, in.x + px * 0.3, y - lh * 0.25);
            cairo_line_to(cr, in.x + in.w - px * 0.3, y - lh * 0.25);
            cairo_stroke(cr);
        }
        const int cur = line >= 0 && m.line >= 0 && line >= m.line && line < m.line + m.nlines;
        if (cur) {
            rs_theme_rgb(cr, t->hl_bg);
            cairo_rectangle(cr, in.x, y, in.w, it[i].h);
            cairo_fill(cr);
            PangoLayout *l = rs_code_item_layout(cr, &it[i], px, w);
            if (l && m.nlines == 1 && m.col1 >= 0)
                box_part(cr, l, x0, y + (lh - px * 1.17) / 2, in, px, m.col0, m.col1, t);
            if (line == m.line)
                rs_text(cr, RS_FONT_SANS, px * 0.9, in.x + px * 0.25, y + px * 0.1, 0,
                        t->role[RS_ROLE_CURRENT].rgb, "▶");
        } else if (line >= 0) {
            snprintf(num, sizeof num, "%d", line + 1);
            rs_text(cr, RS_FONT_MONO, px * 0.7, x0 - px * 0.5, y + px * 0.25, 1, t->muted, num);
        }
        PangoLayout *l = rs_code_item_layout(cr, &it[i], px, w);
        if (l) {
            rs_theme_rgb(cr, it[i].rgb);
            cairo_move_to(cr, x0, y + (line >= 0 ? (lh - px * 1.17) / 2 : 0));
            rs_text_show(cr, l);
        }
        y += it[i].h;
    }
    cairo_restore(cr);
}
