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

/* One column's value as markup: the digits both agree on, then the rest in
 * WRONG_RGB. */
static void value_markup(const char *mine, const char *other, char *out, size_t n)
{
    char head[RS_PIXEL_DIGITS], esc_head[2 * RS_PIXEL_DIGITS], esc_tail[2 * RS_PIXEL_DIGITS];
    const size_t k = rs_compare_common(mine, other);
    snprintf(head, sizeof head, "%.*s", (int)k, mine);
    rs_text_escape(head, esc_head, sizeof esc_head);
    rs_text_escape(mine + k, esc_tail, sizeof esc_tail);
    if (mine[k])
        snprintf(out, n, "%s<span foreground=\"#%06X\">%s</span>", esc_head, WRONG_RGB, esc_tail);
    else
        snprintf(out, n, "%s", esc_head);
}

/* Row i: its name and its value in numbers p. */
static const char *row(const rs_pixel_numbers *p, int i, const char **name)
{
    static const char *const names[ROWS] = {"V.x", "V.y", "V.z", "s", "X.x", "X.y", "X.z"};
    *name = names[i];
    return i < 3 ? p->V[i] : i == 3 ? p->s : p->X[i - 4];
}

/* Text size that fits the widest row in width w: at most px. */
static double fit(cairo_t *cr, const rs_view *v, double px, double w)
{
    double widest = 0, rw;
    for (int i = 0; i < ROWS; i++) {
        const char *nm, *a = row(v->compare[0], i, &nm), *b = row(v->compare[1], i, &nm);
        char line[3 * RS_PIXEL_DIGITS];
        snprintf(line, sizeof line, "%s  %s  %s", nm, a, b);
        rs_text_extent(rs_text_layout(cr, RS_FONT_MONO, px, line, 0), &rw, NULL);
        widest = fmax(widest, rw);
    }
    return widest > w ? px * w / widest : px;
}

double rs_compare_height(rs_rect panel, const rs_view *v)
{
    if (!v->compare[0] || !v->compare[1])
        return 0;
    return rs_text_em(panel, v) * 0.82 * 1.3 * (ROWS + 2.6);
}

void rs_draw_compare(cairo_t *cr, rs_rect panel, rs_rect in, const rs_view *v)
{
    const double h = rs_compare_height(panel, v);
    if (h <= 0)
        return;
    const rs_theme *t = rs_theme_get(v->theme);
    const double em = rs_text_em(panel, v) * 0.82, lh = em * 1.3;
    const rs_pixel_numbers *a = v->compare[0], *b = v->compare[1];
    char m[4 * RS_PIXEL_DIGITS + 64], esc[200];
    snprintf(m, sizeof m, RS_TR(v, "This pixel in %s and in %s (C: hide)"), v->compare_name[0],
             v->compare_name[1]);
    rs_text_escape(m, esc, sizeof esc);
    rs_text(cr, RS_FONT_SANS, em, in.x + em * 0.4, in.y + em * 0.2, 0, t->title, esc);
    /* the columns: the name, then each precision's digits */
    const double px = fit(cr, v, em * 0.9, in.w - em * 2.2);
    double name_w, col_w;
    rs_text_extent(rs_text_layout(cr, RS_FONT_MONO, px, "V.x ", 0), &name_w, NULL);
    col_w = 0;
    for (int i = 0; i < ROWS; i++) {
        const char *nm, *va = row(a, i, &nm);
        double w;
        rs_text_extent(rs_text_layout(cr, RS_FONT_MONO, px, va, 0), &w, NULL);
        col_w = fmax(col_w, w);
    }
    const double x0 = in.x + em * 0.6, x1 = x0 + name_w + em * 0.6, x2 = x1 + col_w + em * 1.2;
    double y = in.y + lh * 1.2;
    rs_text(cr, RS_FONT_SANS, px, x1, y, 0, t->muted, v->compare_name[0]);
    rs_text(cr, RS_FONT_SANS, px, x2, y, 0, t->muted, v->compare_name[1]);
    for (int i = 0; i < ROWS; i++) {
        y += lh;
        const char *nm, *va = row(a, i, &nm), *vb = row(b, i, &nm);
        rs_text(cr, RS_FONT_MONO, px, x0, y, 0, t->fg, nm);
        if (!va[0] && !vb[0]) {
            rs_text(cr, RS_FONT_SANS, px, x1, y, 0, t->muted, RS_TR(v, "no hit"));
            continue;
        }
        value_markup(va, vb, m, sizeof m);
        rs_text(cr, RS_FONT_MONO, px, x1, y, 0, t->fg, m);
        value_markup(vb, va, m, sizeof m);
        rs_text(cr, RS_FONT_MONO, px, x2, y, 0, t->fg, m);
    }
    rs_theme_rgb(cr, t->border);
    cairo_set_line_width(cr, 1 / (v->device_scale > 0 ? v->device_scale : 1));
    cairo_move_to(cr, in.x, in.y + h - em * 0.3);
    cairo_line_to(cr, in.x + in.w, in.y + h - em * 0.3);
    cairo_stroke(cr);
}
