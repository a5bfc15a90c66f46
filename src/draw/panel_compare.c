/*
 * panel_compare.c — draw: the current pixel's numbers in two precisions side
 * by side (C), at the top of the equations panel.
 *
 * Each precision's build prints its own numbers with every digit it holds
 * (core/num.h: 9 for float, 17 for double, 21 for long, 36 for quad), so the
 * columns are as long as the precisions are deep. The digits after the two
 * first disagree are drawn in vermillion: what the narrower precision got
 * wrong, read off directly.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw/layout.h"
#include "draw/text.h"

#define WRONG_RGB 0xD55E00u /* Okabe-Ito vermillion */
#define ROWS 7               /* V⃗ x y z, s, X⃗ x y z */

size_t rs_compare_common(const char *a, const char *b)
{
    size_t n = 0;
    while (a[n] && a[n] == b[n])
        n++;
    /* a shorter number that stops where the other goes on agrees in all it says */
    return n;
}

/* Row i: its name and its value in numbers p. */
static const char *row(const rs_pixel_numbers *p, int i, const char **name)
{
    static const char *const names[ROWS] = {"V.x", "V.y", "V.z", "s", "X.x", "X.y", "X.z"};
    *name = names[i];
    return i < 3 ? p->V[i] : i == 3 ? p->s : p->X[i - 4];
}

/* How the table is set in a content rectangle: the text size (the body's),
 * the columns side by side when they fit, else each row's second value
 * under its first; a value longer than its column is cut into lines of
 * `cpl` characters (a monospaced font: a column is characters). */
typedef struct table {
    double px, lh, ch; /* text size, line height, a character's advance */
    double x0, x1, x2; /* the name's, the first and the second value's left edges */
    int stacked;       /* 1: the second value under the first */
    int cpl;           /* characters a value's line holds */
    char val[2][ROWS][2 * RS_PIXEL_DIGITS]; /* the values as the panels write numbers */
    int lines;         /* the rows' lines, the header's included */
} table;

static int chars(const char *s) { return s ? (int)g_utf8_strlen(s, -1) : 0; }

static int lines_of(const char *s, int cpl) { return s[0] ? (chars(s) + cpl - 1) / cpl : 1; }

/* The table of v's two precisions in content rectangle in of panel. */
static void plan(rs_rect panel, rs_rect in, const rs_view *v, table *tb)
{
    tb->px = rs_text_body(panel, v);
    tb->lh = tb->px * 1.3;
    tb->ch = tb->px * 0.602; /* DejaVu Sans Mono's advance, in em */
    int wide[2] = {0, 0};
    for (int c = 0; c < 2; c++)
        for (int i = 0; i < ROWS; i++) {
            const char *nm;
            rs_text_digits(v->lang, row(v->compare[c], i, &nm), tb->val[c][i], sizeof tb->val[c][i]);
            wide[c] = fmax(wide[c], chars(tb->val[c][i]));
        }
    for (int c = 0; c < 2; c++) /* the columns' headings: the precisions' names */
        wide[c] = fmax(wide[c], chars(v->compare_name[c]));
    tb->x0 = in.x + tb->px * 0.4;
    tb->x1 = tb->x0 + tb->ch * 4 + tb->px * 0.4;
    const double room = in.x + in.w - tb->px * 0.3 - tb->x1;
    tb->stacked = (wide[0] + wide[1]) * tb->ch + tb->px * 1.2 > room;
    tb->x2 = tb->stacked ? tb->x1 : tb->x1 + wide[0] * tb->ch + tb->px * 1.2;
    tb->cpl = tb->stacked ? (int)fmax(4, floor(room / tb->ch)) : wide[0] + wide[1] + 1;
    tb->lines = tb->stacked ? 2 : 1;
    for (int i = 0; i < ROWS; i++)
        tb->lines += tb->stacked ? lines_of(tb->val[0][i], tb->cpl) + lines_of(tb->val[1][i], tb->cpl) : 1;
}

double rs_compare_height(rs_rect panel, const rs_view *v)
{
    if (!v->compare[0] || !v->compare[1])
        return 0;
    static table tb; /* large; drawing is single-threaded per process */
    plan(panel, rs_panel_content(panel, v), v, &tb);
    return tb.lh * (tb.lines + 2.2);
}

/* Value `mine` at (x, y) in lines of cpl characters, the digits it shares
 * with `other` in the text colour and the rest in WRONG_RGB; returns the
 * lines drawn. */
static int value(cairo_t *cr, const table *tb, double x, double y, const char *mine, const char *other,
                 uint32_t fg)
{
    const int agree = (int)g_utf8_strlen(mine, (gssize)rs_compare_common(mine, other));
    const int len = chars(mine);
    int n = 0;
    for (int at = 0; at < len || n == 0; at += tb->cpl, n++) {
        const char *from = g_utf8_offset_to_pointer(mine, at);
        const int take = len - at < tb->cpl ? len - at : tb->cpl;
        const int same = agree <= at ? 0 : agree - at < take ? agree - at : take;
        const char *mid = g_utf8_offset_to_pointer(from, same), *to = g_utf8_offset_to_pointer(from, take);
        char head[2 * RS_PIXEL_DIGITS], tail[2 * RS_PIXEL_DIGITS], m[8 * RS_PIXEL_DIGITS];
        snprintf(head, sizeof head, "%.*s", (int)(mid - from), from);
        snprintf(tail, sizeof tail, "%.*s", (int)(to - mid), mid);
        if (tail[0])
            snprintf(m, sizeof m, "%s<span foreground=\"#%06X\">%s</span>", head, WRONG_RGB, tail);
        else
            snprintf(m, sizeof m, "%s", head);
        rs_text(cr, RS_FONT_MONO, tb->px, x, y + n * tb->lh, 0, fg, m);
        if (len == 0)
            return 1;
    }
    return n;
}

void rs_draw_compare(cairo_t *cr, rs_rect panel, rs_rect in, const rs_view *v)
{
    const double h = rs_compare_height(panel, v);
    if (h <= 0)
        return;
    const rs_theme *t = rs_theme_get(v->theme);
    static table tb;
    plan(panel, in, v, &tb);
    const double px = tb.px, lh = tb.lh;
    char m[4 * RS_PIXEL_DIGITS + 64], esc[200];
    snprintf(m, sizeof m, RS_TR(v, "This pixel in %s and in %s (C: hide)"), v->compare_name[0],
             v->compare_name[1]);
    rs_text_escape(m, esc, sizeof esc);
    /* the heading on one line: a longer one ends in an ellipsis */
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, esc, 1);
    if (l) {
        pango_layout_set_width(l, (int)(fmax(in.w - px * 0.7, px * 4) * PANGO_SCALE));
        pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
        rs_theme_rgb(cr, t->title);
        cairo_move_to(cr, in.x + px * 0.4, in.y + px * 0.2);
        rs_text_show(cr, l);
    }
    double y = in.y + lh * 1.2;
    rs_text(cr, RS_FONT_SANS, px, tb.x1, y, 0, t->muted, v->compare_name[0]);
    if (tb.stacked)
        y += lh;
    rs_text(cr, RS_FONT_SANS, px, tb.x2, y, 0, t->muted, v->compare_name[1]);
    y += lh;
    for (int i = 0; i < ROWS; i++) {
        const char *nm, *va = tb.val[0][i], *vb = tb.val[1][i];
        row(v->compare[0], i, &nm);
        rs_text(cr, RS_FONT_MONO, px, tb.x0, y, 0, t->fg, nm);
        if (!va[0] && !vb[0]) {
            rs_text(cr, RS_FONT_SANS, px, tb.x1, y, 0, t->muted, RS_TR(v, "no hit"));
            y += lh * (tb.stacked ? 2 : 1);
            continue;
        }
        const int na = value(cr, &tb, tb.x1, y, va, vb, t->fg);
        const double yb = tb.stacked ? y + na * lh : y;
        const int nb = value(cr, &tb, tb.x2, yb, vb, va, t->fg);
        y = tb.stacked ? yb + nb * lh : y + lh;
    }
    rs_theme_rgb(cr, t->border);
    cairo_set_line_width(cr, 1 / (v->device_scale > 0 ? v->device_scale : 1));
    cairo_move_to(cr, in.x, in.y + h - px * 0.3);
    cairo_line_to(cr, in.x + in.w, in.y + h - px * 0.3);
    cairo_stroke(cr);
}
