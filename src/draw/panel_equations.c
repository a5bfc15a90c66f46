/*
 * panel_equations.c — draw: the equations panel, the current pixel's maths.
 *
 * The intersection equations of the pixel the loop is on, with the live
 * numbers substituted: the text is built first (rs_equations_build, in
 * equations_build.c) so it can be checked without drawing. This file fits
 * its lines to the panel, scrolls them, pins the outcome at the bottom, and
 * shows all 17 digits of the rounded number under the pointer.
 */
#include <math.h>
#include <stdio.h>

#include "draw/equations_internal.h"
#include "draw/layout_report.h"

/* The first line shown when lines 0..n−1 (heights box) do not all fit in
 * height room: the user's scroll, counted in lines from the place where the
 * line being worked on (`focus`) ends at the bottom, within the lines. *more
 * gets the room one "more" line takes at each end. */
static int first_shown(const eq_box *box, int n, int focus, double room, double more, double scroll)
{
    /* the lowest first line that still shows line `focus` whole */
    int auto_first = 0;
    double h = 0;
    for (int i = focus; i >= 0; i--) {
        h += box[i].h + (i < focus ? box[i + 1].gap : 0);
        if (h > room - 2 * more) {
            auto_first = i + 1;
            break;
        }
    }
    /* the last first line worth scrolling to: the end of the lines shows */
    int max_first = 0;
    h = 0;
    for (int i = n - 1; i >= 0; i--) {
        h += box[i].h + (i < n - 1 ? box[i + 1].gap : 0);
        if (h > room - more) {
            max_first = i + 1;
            break;
        }
    }
    int first = auto_first + (int)lround(scroll);
    if (first > max_first)
        first = max_first;
    return first < 0 ? 0 : first;
}

/* A muted "more lines" note, in one line's height. */
static void more_note(cairo_t *cr, rs_rect in, double y, double px, const rs_view *v, int up, int count)
{
    char b[160], esc[200];
    if (v->page) /* a file has no wheel and no keys: it says how to have every line */
        snprintf(b, sizeof b, up ? RS_TR(v, "▲ %d more lines (export --panel equations shows them)")
                                 : RS_TR(v, "▼ %d more lines (export --panel equations shows them)"),
                 count);
    else
        snprintf(b, sizeof b, up ? RS_TR(v, "▲ %d more lines (wheel, Ctrl+PgUp)")
                                 : RS_TR(v, "▼ %d more lines (wheel, Ctrl+PgDn)"),
                 count);
    rs_text_escape(b, esc, sizeof esc);
    /* at the body's size, and on one line (the one kept for it): a longer
     * note ends in an ellipsis rather than running over the next line */
    PangoLayout *lay = rs_text_layout(cr, RS_FONT_SANS, px, esc, 1);
    if (!lay)
        return;
    pango_layout_set_width(lay, (int)(fmax(in.w - px * 0.8, px * 4) * PANGO_SCALE));
    pango_layout_set_ellipsize(lay, PANGO_ELLIPSIZE_END);
    rs_theme_rgb(cr, rs_theme_get(v->theme)->muted);
    cairo_move_to(cr, in.x + px * 0.4, y);
    const rs_text_role was = rs_layout_report_role(cr, RS_TEXT_HINT);
    rs_text_show(cr, lay);
    rs_layout_report_role(cr, was);
}

/*
 * The panel: the lines in a scrolling area, and the outcome (which object
 * gives the colour, or that the ray hit nothing) pinned in its box at the
 * bottom, so the result never scrolls away. Missed objects other than the
 * one just tested take one line each unless v->eq_expand; if the lines still
 * do not fit, objects hit but not the nearest shrink to their heading too,
 * then the area scrolls by whole lines (v->eq_scroll), following the object
 * being worked on. Lines wrap at the panel's width: none is ever cut.
 */
void rs_draw_equations(cairo_t *cr, rs_rect r, const rs_view *v)
{
    if (v->show_tree) { /* Y: why this colour, in the equations' place */
        rs_draw_tree(cr, r, v);
        return;
    }
    const rs_theme *t = rs_theme_get(v->theme);
    rs_rect in = rs_panel_frame(cr, r, v, RS_TR(v, "The ray and the objects"));
    const double cmp_h = rs_compare_height(r, v); /* C: two precisions side by side, on top */
    rs_draw_compare(cr, r, in, v);
    in.y += cmp_h;
    in.h -= cmp_h;
    const double stu_h = rs_student_height(r, v); /* raystep check --debug: the student's value */
    rs_draw_student(cr, r, in, v);
    in.y += stu_h;
    in.h -= stu_h;
    const rs_snap *s = rs_view_snap(v);
    static rs_eq_text eq; /* large; drawing is single-threaded per process */
    eq_box box[RS_EQ_MAX_LINES];
    const double px = rs_text_body(r, v), lh = px * 1.42;
    const double w = in.w - px * 0.7;
    /* the outcome is the last line, when there is one */
    int level = v->eq_expand ? 0 : 1, n, pinned;
    double need, pin_h = 0;
    for (;; level++) {
        rs_eq_build(s, v->lang, 4, level, &v->conceal, &eq);
        pinned = eq.n > 0 && (eq.lines[eq.n - 1].kind == RS_EQ_WINNER || eq.lines[eq.n - 1].kind == RS_EQ_MISS);
        n = eq.n - pinned;
        need = rs_eq_measure(cr, &eq, n, px, w, box);
        if (pinned) {
            double lw, h;
            rs_text_extent(rs_eq_line_layout(cr, &eq.lines[eq.n - 1], px, w), &lw, &h);
            pin_h = fmax(h, lh) + px * 0.6;
        }
        if (need + pin_h + px * 0.6 <= in.h || level >= 2 || v->eq_expand)
            break;
    }
    if (v->versus) { /* raystep compare: what the other column has at this pixel */
        static rs_eq_text other;
        rs_eq_build(v->versus, v->lang, 4, level, &v->conceal, &other);
        rs_eq_versus(&eq, &other);
    }
    const double room = in.h - px * 0.2 - (pinned ? pin_h + px * 0.4 : 0);
    /* the object being worked on: the winner once chosen, else the last tested */
    const rs_progress pr = rs_progress_of(s);
    const int fo = pr.chosen && s->scene ? s->winner : pr.tested - 1;
    int focus = n - 1;
    for (int i = 0, seen = 0; i < n && fo >= 0; i++)
        if (eq.lines[i].object == fo)
            focus = i, seen = 1;
        else if (seen)
            break;
    const int first = need <= room ? 0 : first_shown(box, n, focus, room, lh, v->eq_scroll);

    cairo_save(cr);
    cairo_rectangle(cr, in.x, in.y, in.w, in.h);
    cairo_clip(cr);
    const rs_eq_value *tip = NULL;
    double y = in.y + px * 0.2;
    const double bottom = in.y + px * 0.2 + room;
    if (first > 0) {
        more_note(cr, in, y, px, v, 1, first);
        y += lh;
    }
    int i = first;
    for (; i < n; i++) {
        const double gap = i > first ? box[i].gap : 0;
        /* keep a line for the "more" note unless this is the last line */
        const double reserve = i < n - 1 ? lh : 0;
        if (y + gap + box[i].h > bottom - reserve + 0.01 && !(i == n - 1 && y + gap + box[i].h <= bottom + 0.01))
            break;
        y += gap;
        rs_eq_show_line(cr, &eq, i, in, y, box[i].h, px, v, &tip);
        y += box[i].h;
    }
    if (i < n)
        more_note(cr, in, y, px, v, 0, n - i);
    if (pinned) {
        /* the outcome, boxed in its colour and line style, at the bottom */
        const rs_eq_line *l = &eq.lines[eq.n - 1];
        const double by = in.y + in.h - pin_h - px * 0.1;
        rs_theme_rgb(cr, t->panel);
        cairo_rectangle(cr, in.x, by - px * 0.2, in.w, pin_h + px * 0.3);
        cairo_fill(cr);
        rs_theme_stroke_style(cr, t, l->kind == RS_EQ_WINNER ? RS_ROLE_WINNER : RS_ROLE_MISS, 1);
        cairo_rectangle(cr, in.x + px * 0.15, by, in.w - px * 0.3, pin_h);
        cairo_stroke(cr);
        rs_eq_show_line(cr, &eq, eq.n - 1, (rs_rect){in.x, by + px * 0.3, in.w, pin_h}, by + px * 0.3,
                  pin_h - px * 0.6, px, v, &tip);
    }
    cairo_restore(cr);
    if (tip) {
        char m[160], esc[240], raw[40], full[80];
        snprintf(raw, sizeof raw, "%.17g", tip->v);
        rs_text_digits(v->lang, raw, full, sizeof full);
        snprintf(m, sizeof m, "%s = %s", tip->name ? tip->name : "", full);
        rs_text_escape(m, esc, sizeof esc);
        rs_draw_tooltip(cr, r, v->mouse_x, v->mouse_y, px, v, esc);
    }
}
