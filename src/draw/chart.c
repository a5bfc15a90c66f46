/*
 * chart.c — draw: the accuracy chart (chart.h): a page of two panels, each
 * with its axes, its Pareto front, the points and their labels, which
 * chart_place.c places.
 *
 * The page is a projector's 1920 × 1080, its text 16 pixels and up. The
 * error axis of each panel spans the decades its points need, from a
 * decade below the smallest error that is not 0 (0 goes on the bottom
 * line) to the largest, at least 1 (the whole scene, a whole pixel), so
 * that a hit error larger than the scene is drawn where it is and not cut
 * at the frame.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw/chart.h"
#include "draw/chart_place.h"
#include "base/i18n.h"
#include "draw/text.h"

#define CHART_PI 3.14159265358979323846
#define TITLE_FONT 30
#define PANEL_FONT 22
#define AXIS_FONT 18
#define LABEL_FONT 16
#define PAD 34 /* pixels between the frame and the error axis' first and last lines */
#define BLUE 0, 0x72 / 255.0, 0xB2 / 255.0         /* the front (Okabe–Ito blue) */
#define VERMILLION 0xD5 / 255.0, 0x5E / 255.0, 0 /* the other points (Okabe–Ito vermillion) */

double rs_chart_height(double e, double e0, double e1, double y0, double h)
{
    const double le = !isfinite(e) ? e1 : e > 0 ? fmin(fmax(log10(e), e0), e1) : e0;
    return y0 + (e1 - le) / (e1 - e0) * h;
}

/* A point's error on this panel. */
static double error_of(const rs_chart_point *p, rs_chart_axis axis)
{
    return axis == RS_CHART_HIT ? p->hit_error : p->ray_error;
}

/* 1 if a is at least as accurate as b on this panel, 2 if strictly more.
 * On the hit panel fewer differing pixels come first: an error over the
 * pixels that agree says nothing of those that do not. */
static int as_accurate(const rs_chart_point *a, const rs_chart_point *b, rs_chart_axis axis)
{
    if (axis == RS_CHART_HIT && a->differ != b->differ)
        return a->differ < b->differ ? 2 : 0;
    const double ea = error_of(a, axis), eb = error_of(b, axis);
    return ea < eb ? 2 : ea == eb;
}

/* 1 if no other point is both at least as fast and at least as accurate, and
 * better in one of the two. */
static int on_front(const rs_chart_point *p, int n, int i, rs_chart_axis axis)
{
    for (int j = 0; j < n; j++) {
        if (j == i)
            continue;
        const double ti = p[i].time_ms, tj = p[j].time_ms;
        const int acc = as_accurate(&p[j], &p[i], axis);
        if (tj <= ti && acc && (tj < ti || acc == 2))
            return 0;
    }
    return 1;
}

/* The decades the error axis spans (see the banner), each a multiple of
 * the grid's step, which is returned: 1, 2 or 4 decades, for at most a
 * dozen lines. */
static int error_range(const rs_chart_point *p, int n, rs_chart_axis axis, double *e0, double *e1)
{
    double lo = INFINITY, hi = 0;
    for (int i = 0; i < n; i++) {
        const double e = error_of(&p[i], axis);
        if (isfinite(e) && e > 0) {
            lo = fmin(lo, e);
            hi = fmax(hi, e);
        }
    }
    const double top = hi > 0 ? fmax(0, ceil(log10(hi))) : 0;
    const double bottom = lo < INFINITY ? floor(log10(lo)) - 1 : top - 4;
    const int step = top - bottom > 24 ? 4 : top - bottom > 10 ? 2 : 1;
    *e0 = step * floor(bottom / step);
    *e1 = step * ceil(top / step);
    if (*e1 <= *e0)
        *e1 = *e0 + step;
    return step;
}

/* text's ink and advance in DejaVu Sans at px (plain text: a scene's path
 * may hold '<' or '&'), as cairo_text_extents gives them, the bearings
 * from the left end of the baseline; *ascent and *descent (may be NULL)
 * the line's. All zero if pango can lay out nothing. */
static cairo_text_extents_t measure(cairo_t *cr, double px, const char *text, double *ascent,
                                    double *descent)
{
    cairo_text_extents_t e = {0, 0, 0, 0, 0, 0};
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, text, 0);
    PangoRectangle ink = {0, 0, 0, 0}, logical = {0, 0, 0, 0};
    int base = 0;
    if (l) {
        pango_layout_get_extents(l, &ink, &logical);
        base = pango_layout_get_baseline(l);
    }
    e.x_bearing = (double)ink.x / PANGO_SCALE;
    e.y_bearing = (double)(ink.y - base) / PANGO_SCALE;
    e.width = (double)ink.width / PANGO_SCALE;
    e.height = (double)ink.height / PANGO_SCALE;
    e.x_advance = (double)logical.width / PANGO_SCALE;
    if (ascent)
        *ascent = (double)base / PANGO_SCALE;
    if (descent)
        *descent = (double)(logical.height - base) / PANGO_SCALE;
    return e;
}

/* text at px, the left end of its baseline at (x, y). */
static void show_at(cairo_t *cr, double px, double x, double y, const char *text)
{
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, text, 0);
    if (!l)
        return;
    cairo_move_to(cr, x, y - (double)pango_layout_get_baseline(l) / PANGO_SCALE);
    rs_text_show(cr, l);
}

/* text at px on the baseline y, its left (align 0), centre (0.5) or right
 * (1) at x. */
static void show(cairo_t *cr, double px, double x, double y, double align, const char *text)
{
    show_at(cr, px, x - align * measure(cr, px, text, NULL, NULL).x_advance, y, text);
}

/* A point's mark: a disc, or a square for a row that changes pixels;
 * filled blue on the front, else a hollow vermillion ring. */
static void mark(cairo_t *cr, double x, double y, int square, int front)
{
    const double r = RS_CHART_DOT;
    cairo_new_sub_path(cr);
    if (square)
        cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r);
    else
        cairo_arc(cr, x, y, r, 0, 2 * CHART_PI);
    if (front) {
        cairo_set_source_rgb(cr, BLUE);
        cairo_fill(cr);
    } else {
        cairo_set_source_rgb(cr, VERMILLION);
        cairo_set_line_width(cr, 2);
        cairo_stroke(cr);
    }
}

void rs_chart_time_tick(int lt, rs_lang lang, char *buf, size_t n)
{
    if (lt < -3 || lt > 5) {
        rs_text_pow10(lt, buf, n);
        return;
    }
    char raw[32];
    snprintf(raw, sizeof raw, "%.*f", lt < 0 ? -lt : 0, pow(10, lt));
    rs_text_digits(lang, raw, buf, n);
}

/* The grid, the ticks, the frame and the three titles of one panel. */
static void axes(cairo_t *cr, rs_chart_box where, const rs_chart_layout *lay, double lt0, double lt1,
                 int step, rs_chart_axis axis)
{
    const rs_chart_box pl = lay->plot;
    char buf[64];
    cairo_set_line_width(cr, 1);
    for (double lt = lt0; lt <= lt1; lt++) {
        const double x = pl.x + (lt - lt0) / (lt1 - lt0) * pl.w;
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_move_to(cr, x, pl.y);
        cairo_line_to(cr, x, pl.y + pl.h);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        rs_chart_time_tick((int)lt, rs_lang_current(), buf, sizeof buf);
        show(cr, AXIS_FONT, x, pl.y + pl.h + 26, 0.5, buf);
    }
    for (double le = lay->e0; le <= lay->e1; le += step) {
        const double y = rs_chart_height(pow(10, le), lay->e0, lay->e1, lay->y1, lay->y0 - lay->y1);
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_move_to(cr, pl.x, y);
        cairo_line_to(cr, pl.x + pl.w, y);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        if (le == lay->e0)
            snprintf(buf, sizeof buf, "0");
        else
            rs_text_pow10((int)le, buf, sizeof buf);
        show(cr, AXIS_FONT, pl.x - 8, y + 6, 1, buf);
    }
    cairo_rectangle(cr, pl.x, pl.y, pl.w, pl.h);
    cairo_stroke(cr);
    show(cr, AXIS_FONT, pl.x + pl.w / 2, where.y + where.h - 16, 0.5,
         _("median CPU time per frame, ms (log scale)"));
    cairo_save(cr);
    cairo_translate(cr, where.x + 30, pl.y + pl.h / 2);
    cairo_rotate(cr, -CHART_PI / 2);
    show(cr, AXIS_FONT, 0, 0, 0.5,
         axis == RS_CHART_HIT ? _("largest |X − X*| / scene size (log scale)")
                              : _("largest |V − V*|, pixels (log scale)"));
    cairo_restore(cr);
    show(cr, PANEL_FONT, pl.x, where.y + 30, 0,
         axis == RS_CHART_HIT ? _("Hit-point error, on the pixels that hit the same object")
                              : _("Ray error: what the stepping buys"));
}

/* The legend's lines, in the first corner of the plot where they cover no
 * point and not the front's line: top right, bottom left (fast and exact:
 * empty on most charts), top left, bottom right; the top right if none is
 * clear. Sets lay->legend to their box. */
static void legend(cairo_t *cr, rs_chart_layout *lay, int squares, rs_chart_axis axis)
{
    const char *lines[2] = {_("● Pareto front: nothing both faster and more accurate"),
                            axis == RS_CHART_HIT
                                ? _("■ (N px differ): pixels on another object; the error is over the rest")
                                : _("■ a row with pixels on another object (see the left panel)")};
    const int nl = squares ? 2 : 1;
    double w = 0, ascent = 0, descent = 0;
    for (int k = 0; k < nl; k++)
        w = fmax(w, measure(cr, AXIS_FONT, lines[k], k ? NULL : &ascent, k ? NULL : &descent).x_advance);
    const double lh = AXIS_FONT * 1.4, h = (nl - 1) * lh + ascent + descent + 8;
    const rs_chart_box pl = lay->plot;
    const double left = pl.x + 12, right = pl.x + pl.w - w - 20, top = pl.y + 10, bottom = pl.y + pl.h - h - 10;
    const double corner[4][2] = {{right, top}, {left, bottom}, {left, top}, {right, bottom}};
    lay->legend = (rs_chart_box){right, top, w + 8, h};
    for (int c = 0; c < 4; c++) {
        const rs_chart_box b = {corner[c][0], corner[c][1], w + 8, h};
        if (rs_chart_clear(lay, b)) {
            lay->legend = b;
            break;
        }
    }
    for (int k = 0; k < nl; k++) {
        if (k == 0)
            cairo_set_source_rgb(cr, BLUE);
        else
            cairo_set_source_rgb(cr, 0, 0, 0);
        show_at(cr, AXIS_FONT, lay->legend.x + 4, lay->legend.y + 4 + ascent + k * lh, lines[k]);
    }
}

/* Text measured and drawn without hinting, so that a label is as wide on
 * an image as on an SVG page and the labels go to the same places on both
 * (hinted advances round to whole pixels on an image only). */
static void unhinted(cairo_t *cr)
{
    cairo_font_options_t *fo = cairo_font_options_create();
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_set_font_options(cr, fo);
    cairo_font_options_destroy(fo);
}

/* The time axis, which both panels share: whole decades around the points. */
static void time_range(const rs_chart_point *p, int n, double *lt0, double *lt1)
{
    double tmin = 1e300, tmax = 0;
    for (int i = 0; i < n; i++) {
        tmin = fmin(tmin, p[i].time_ms);
        tmax = fmax(tmax, p[i].time_ms);
    }
    *lt0 = floor(log10(fmax(tmin, 1e-3)));
    *lt1 = ceil(log10(fmax(tmax, 1e-3)));
    if (*lt1 <= *lt0)
        *lt1 = *lt0 + 1;
}

void rs_chart_panel(cairo_t *cr, rs_chart_box where, const rs_chart_point *pts, int n,
                    rs_chart_axis axis, rs_chart_layout *out)
{
    rs_chart_layout own; /* when the caller wants no layout back */
    rs_chart_layout *lay = out ? out : &own;
    memset(lay, 0, sizeof *lay);
    n = n < RS_CHART_MAX ? n : RS_CHART_MAX;
    const double L = 130, R = 24, T = 50, B = 70;
    lay->plot = (rs_chart_box){where.x + L, where.y + T, where.w - L - R, where.h - T - B};
    lay->n = n;
    double lt0, lt1;
    time_range(pts, n, &lt0, &lt1);
    const int step = error_range(pts, n, axis, &lay->e0, &lay->e1);
    const rs_chart_box pl = lay->plot;
    lay->y1 = pl.y + PAD;
    lay->y0 = pl.y + pl.h - PAD;
    cairo_save(cr);
    unhinted(cr);
    axes(cr, where, lay, lt0, lt1, step, axis);
    int squares = 0;
    for (int i = 0; i < n; i++)
        squares += lay->square[i] = pts[i].differ > 0;
    /* the labels' places, before anything is drawn over the plot: a block
     * per group of overlapping dots, a line of the same height per point */
    double iw[RS_CHART_MAX], bx[RS_CHART_MAX], asc[RS_CHART_MAX], desc[RS_CHART_MAX];
    double gw[RS_CHART_MAX], gh[RS_CHART_MAX], lh[RS_CHART_MAX], gasc[RS_CHART_MAX];
    for (int i = 0; i < n; i++) {
        lay->px[i] = pl.x + (log10(fmax(pts[i].time_ms, 1e-3)) - lt0) / (lt1 - lt0) * pl.w;
        lay->py[i] = rs_chart_height(error_of(&pts[i], axis), lay->e0, lay->e1, lay->y1, lay->y0 - lay->y1);
        if (axis == RS_CHART_HIT && lay->square[i])
            snprintf(lay->text[i], sizeof lay->text[i], _("%s (%lld px differ)"), pts[i].label,
                     pts[i].differ);
        else
            snprintf(lay->text[i], sizeof lay->text[i], "%s", pts[i].label);
        const cairo_text_extents_t ext = measure(cr, LABEL_FONT, lay->text[i], NULL, NULL);
        iw[i] = ext.width + 2;
        bx[i] = ext.x_bearing;
        asc[i] = -ext.y_bearing;
        desc[i] = ext.height + ext.y_bearing;
    }
    /* the Pareto front, fastest first, which the labels keep clear of too */
    int nf = 0;
    for (int i = 0; i < n; i++)
        if (on_front(pts, n, i, axis))
            lay->front[nf++] = i;
    for (int i = 1; i < nf; i++)
        for (int j = i; j > 0 && pts[lay->front[j - 1]].time_ms > pts[lay->front[j]].time_ms; j--) {
            const int t = lay->front[j];
            lay->front[j] = lay->front[j - 1];
            lay->front[j - 1] = t;
        }
    lay->nfront = nf;
    legend(cr, lay, squares, axis);
    rs_chart_group(lay);
    for (int g = 0; g < lay->ngroups; g++) {
        double a = 0, d = 0;
        gw[g] = 0;
        int m = 0;
        for (int i = 0; i < n; i++)
            if (lay->group[i] == g) {
                gw[g] = fmax(gw[g], iw[i]);
                a = fmax(a, asc[i]);
                d = fmax(d, desc[i]);
                m++;
            }
        lh[g] = a + d + 3;
        gh[g] = m * lh[g];
        gasc[g] = a;
    }
    rs_chart_place(lay, gw, gh);
    for (int g = 0; g < lay->ngroups; g++) {
        int line = 0;
        for (int i = 0; i < n; i++)
            if (lay->group[i] == g)
                lay->label[i] = (rs_chart_box){lay->block[g].x, lay->block[g].y + line++ * lh[g], iw[i], lh[g]};
    }
    /* the Pareto front: a thick blue line */
    cairo_set_source_rgb(cr, BLUE);
    cairo_set_line_width(cr, 4);
    for (int i = 0; i < lay->nfront; i++) {
        const int f = lay->front[i];
        if (i == 0)
            cairo_move_to(cr, lay->px[f], lay->py[f]);
        else
            cairo_line_to(cr, lay->px[f], lay->py[f]);
    }
    cairo_stroke(cr);
    /* leaders (thin grey), under the marks */
    cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
    cairo_set_line_width(cr, 1);
    for (int g = 0; g < lay->ngroups; g++)
        if (lay->leads[g]) {
            cairo_move_to(cr, lay->lead[g][0], lay->lead[g][1]);
            cairo_line_to(cr, lay->lead[g][2], lay->lead[g][3]);
            cairo_stroke(cr);
        }
    int on[RS_CHART_MAX] = {0};
    for (int f = 0; f < lay->nfront; f++)
        on[lay->front[f]] = 1;
    for (int i = 0; i < n; i++)
        mark(cr, lay->px[i], lay->py[i], lay->square[i], on[i]);
    cairo_set_source_rgb(cr, 0, 0, 0);
    for (int i = 0; i < n; i++) {
        show_at(cr, LABEL_FONT, lay->label[i].x + 1 - bx[i], lay->label[i].y + 1 + gasc[lay->group[i]],
                lay->text[i]);
    }
    cairo_restore(cr);
}

void rs_chart_accuracy(cairo_t *cr, const rs_chart_point *pts, int n, const char *scene,
                       rs_chart_layout out[RS_CHART_PANELS])
{
    cairo_save(cr);
    unhinted(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    char buf[160];
    snprintf(buf, sizeof buf, _("What accuracy costs in time: %s"), scene);
    show(cr, TITLE_FONT, 40, 46, 0, buf);
    const double top = 66, w = RS_CHART_W / 2.0;
    for (int a = 0; a < RS_CHART_PANELS; a++)
        rs_chart_panel(cr, (rs_chart_box){a * w, top, w, RS_CHART_H - top}, pts, n, (rs_chart_axis)a,
                       out ? &out[a] : NULL);
    cairo_restore(cr);
}
