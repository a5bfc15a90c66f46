/*
 * equations_page.c — draw: the equations panel on a page (a file), every
 * line of the derivation and nothing of the window's.
 *
 * The window's panel scrolls and folds the objects that missed into one
 * line each, and says how many lines are out of sight and which keys bring
 * them back. A file has no keys and no wheel: here every object is shown in
 * full, the lines are set in as many columns as the panel's width takes
 * (each at least COL_EM ems wide), and only when they still do not fit is
 * the type made smaller, step by step, down to SMALLEST; a page too small
 * for every line even then ends in a line that says how many are left out. Given one object, the page holds the
 * pixel's own lines (the pixel, V, P) and that object's, with the outcome
 * pinned at the bottom as in the window.
 */
#include <math.h>
#include <stdio.h>

#include "draw/equations_internal.h"

#define MAX_COLS 4       /* columns at most, however wide the page */
#define COL_EM 20.0      /* the narrowest column, in ems: a vector row and its numbers */
#define SMALLEST 8.0     /* the smallest type, in units (pt in a PDF), before lines are cut */

/* Keeps the pixel's own lines, object k's and the outcome; the tooltips'
 * values are dropped (a page has no pointer). */
static void only_object(rs_eq_text *eq, int k)
{
    int kept = 0;
    for (int i = 0; i < eq->n; i++) {
        const rs_eq_line *l = &eq->lines[i];
        if (l->object == k || l->object < 0 || l->kind == RS_EQ_WINNER || l->kind == RS_EQ_MISS)
            eq->lines[kept++] = *l;
    }
    eq->n = kept;
    eq->nvalues = 0;
}

/* Places lines 0..n−1 (box) in `cols` columns of height room, top to
 * bottom and then across; a heading goes to the next column rather than
 * end one. Fills col[] and y[] (from the column's top); a line past the
 * last column gets col = cols (not drawn). Returns 1 if every line fits. */
static int place(const eq_box *box, int n, double room, int cols, int *col, double *y)
{
    int c = 0;
    double at = 0;
    for (int i = 0; i < n; i++) {
        const int head = box[i].gap > 0 && i + 1 < n; /* a heading: its first line goes with it */
        const double gap = at > 0 ? box[i].gap : 0;
        const double need = gap + box[i].h + (head ? box[i + 1].gap + box[i + 1].h : 0);
        if (at > 0 && at + need > room + 0.01 && c < cols) {
            c++;
            at = 0;
        } else {
            at += gap;
        }
        if (c < cols && at + box[i].h > room + 0.01)
            c = cols; /* taller than a column: nothing after it is drawn either */
        col[i] = c;
        y[i] = at;
        at += box[i].h;
    }
    return n == 0 || col[n - 1] < cols;
}

void rs_draw_equations_page(cairo_t *cr, rs_rect r, const rs_view *v, int object)
{
    if (v->show_tree) { /* export --panel tree: why this colour, in the equations' place */
        rs_draw_tree(cr, r, v);
        return;
    }
    const rs_theme *t = rs_theme_get(v->theme);
    rs_rect in = rs_panel_frame(cr, r, v, RS_TR(v, "The ray and the objects"));
    const double cmp_h = rs_compare_height(r, v);
    rs_draw_compare(cr, r, in, v);
    in.y += cmp_h;
    in.h -= cmp_h;
    const double stu_h = rs_student_height(r, v);
    rs_draw_student(cr, r, in, v);
    in.y += stu_h;
    in.h -= stu_h;
    static rs_eq_text eq; /* large; drawing is single-threaded per process */
    static eq_box box[RS_EQ_MAX_LINES];
    static int col[RS_EQ_MAX_LINES];
    static double y[RS_EQ_MAX_LINES];
    rs_eq_build(rs_view_snap(v), v->lang, 4, 0, &v->conceal, &eq); /* every object in full */
    if (object >= 0)
        only_object(&eq, object);
    const int pinned = eq.n > 0 && (eq.lines[eq.n - 1].kind == RS_EQ_WINNER || eq.lines[eq.n - 1].kind == RS_EQ_MISS);
    const int n = eq.n - pinned;
    const double body = rs_text_body(r, v);
    double px = body, pin_h = 0, room = 0, colw = in.w;
    int cols = 1, fits = 0;
    for (;;) {
        if (pinned) {
            double lw, h;
            rs_text_extent(rs_eq_line_layout(cr, &eq.lines[eq.n - 1], px, in.w - px * 0.7), &lw, &h);
            pin_h = fmax(h, px * 1.42) + px * 0.6;
        }
        room = in.h - px * 0.2 - (pinned ? pin_h + px * 0.4 : 0);
        for (int c = 1; c <= MAX_COLS; c++) {
            const double w = (in.w - (c - 1) * px) / c;
            if (c > 1 && w < px * COL_EM)
                break;
            cols = c;
            colw = w;
            rs_eq_measure(cr, &eq, n, px, colw - px * 0.7, box);
            if ((fits = place(box, n, room, cols, col, y)))
                break;
        }
        if (fits || px <= SMALLEST)
            break;
        px = fmax(SMALLEST, px * 0.92);
    }
    int hidden = 0; /* at the smallest type: what does not fit, and a line that says so */
    if (!fits) {
        place(box, n, room - px * 2.84, cols, col, y); /* two lines kept for the note */
        for (int i = 0; i < n; i++)
            hidden += col[i] >= cols;
    }

    cairo_save(cr);
    cairo_rectangle(cr, in.x, in.y, in.w, in.h);
    cairo_clip(cr);
    const rs_eq_value *tip = NULL;
    for (int i = 0; i < n; i++) {
        if (col[i] >= cols)
            continue;
        const rs_rect c = {in.x + col[i] * (colw + px), in.y, colw, in.h};
        rs_eq_show_line(cr, &eq, i, c, in.y + px * 0.2 + y[i], box[i].h, px, v, &tip);
    }
    if (hidden > 0) {
        char b[160], esc[200];
        snprintf(b, sizeof b, RS_TR(v, "… %d more lines: a larger page (--size) shows them"), hidden);
        rs_text_escape(b, esc, sizeof esc);
        PangoLayout *lay = rs_text_layout(cr, RS_FONT_SANS, px, esc, 1);
        if (lay) {
            pango_layout_set_width(lay, (int)((colw - px * 0.7) * PANGO_SCALE));
            pango_layout_set_wrap(lay, PANGO_WRAP_WORD_CHAR);
            rs_theme_rgb(cr, t->muted);
            cairo_move_to(cr, in.x + (cols - 1) * (colw + px) + px * 0.4, in.y + px * 0.2 + room - px * 2.84);
            rs_text_show(cr, lay);
        }
    }
    if (pinned) {
        const rs_eq_line *l = &eq.lines[eq.n - 1];
        const double by = in.y + in.h - pin_h - px * 0.1;
        rs_theme_stroke_style(cr, t, l->kind == RS_EQ_WINNER ? RS_ROLE_WINNER : RS_ROLE_MISS, 1);
        cairo_rectangle(cr, in.x + px * 0.15, by, in.w - px * 0.3, pin_h);
        cairo_stroke(cr);
        rs_eq_show_line(cr, &eq, eq.n - 1, (rs_rect){in.x, by + px * 0.3, in.w, pin_h}, by + px * 0.3,
                        pin_h - px * 0.6, px, v, &tip);
    }
    cairo_restore(cr);
}
