/*
 * panel_error.c — draw: the error view of the picture panel (Shift+H): each pixel
 * coloured by how far its hit point is from the quad reference's, with the
 * legend that reads the colours.
 *
 * The error of a pixel is |X − X_quad| / |VV|, the hit point of the current
 * precision, stepping and formula against that of quad with direct stepping
 * and stable formulas, relative to the scene's size (what `raystep bench
 * --accuracy` reports as hit_error_max_rel). It spans dozens of decades
 * (float 1e-7, double 1e-16, quad 0), so the colour is its decade: viridis
 * (van der Walt and Smith, matplotlib, 2015), a scale that reads the same in
 * grey and to colour-blind eyes, from the smallest decade in the frame to
 * the largest. Pixels where one of the two hits another object, or hits
 * where the other misses, are vermillion; pixels both miss, grey.
 */
#include <math.h>
#include <stdio.h>

#include "draw/layout.h"
#include "draw/text.h"

#define DIFFERS_RGB 0xD55E00u /* Okabe-Ito vermillion, not on the viridis scale */

/* viridis at nine even steps (matplotlib's table). */
static const uint32_t viridis[9] = {0x440154, 0x482878, 0x3E4A89, 0x31688E, 0x26828E,
                                    0x1F9E89, 0x35B779, 0x6DCD59, 0xFDE725};

static uint32_t miss_rgb(const rs_view *v) { return v->theme == RS_THEME_DARK ? 0x3A3A3A : 0xC8C8C8; }

uint32_t rs_heat_rgb(double t)
{
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    const double f = t * 8;
    const int i = f >= 8 ? 7 : (int)f;
    const double u = f - i;
    uint32_t out = 0;
    for (int sh = 16; sh >= 0; sh -= 8) {
        const double a = viridis[i] >> sh & 255, b = viridis[i + 1] >> sh & 255;
        out |= (uint32_t)lround(a + (b - a) * u) << sh;
    }
    return out;
}

/* The error and cost maps' scale: a bar from 10^lo to 10^hi on the heat
 * colours, in the legend's box `in` whose bottom h units it takes, with
 * its decades' labels at size em (the widest sets the margins and how many
 * are skipped so that they do not touch). Returns the bottom of the bar:
 * where the legend's lines go on. */
double rs_heat_scale(cairo_t *cr, const rs_view *v, rs_rect in, double h, double em, double lo,
                     double hi)
{
    const rs_theme *t = rs_theme_get(v->theme);
    const int decades = (int)(hi - lo);
    char b[64];
    double lw = 0, w;
    for (int d = 0; d <= decades; d++) {
        rs_text_pow10((int)lo + d, b, sizeof b);
        rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, em, b, 0), &w, NULL);
        lw = fmax(lw, w);
    }
    const double x0 = in.x + fmax(em * 0.6, lw / 2 + em * 0.2), y0 = in.y + in.h - h + em * 0.3;
    const double bar_w = fmax(em, fmin(in.x + in.w - x0 - lw / 2 - em * 0.2, em * 22)), bar_h = em * 0.8;
    const double step = bar_w / (decades > 0 ? decades : 1);
    const int every = (int)fmax(1, ceil((lw + em * 0.6) / step));
    /* the scale, decade by decade */
    for (int i = 0; i < 64; i++) {
        rs_theme_rgb(cr, rs_heat_rgb((i + 0.5) / 64));
        cairo_rectangle(cr, x0 + bar_w * i / 64, y0, bar_w / 64 + 0.5, bar_h);
        cairo_fill(cr);
    }
    rs_theme_rgb(cr, t->border);
    cairo_set_line_width(cr, 1 / (v->device_scale > 0 ? v->device_scale : 1));
    cairo_rectangle(cr, x0, y0, bar_w, bar_h);
    cairo_stroke(cr);
    for (int d = 0; d <= decades; d += every) {
        rs_text_pow10((int)lo + d, b, sizeof b);
        rs_text(cr, RS_FONT_SANS, em, x0 + step * d, y0 + bar_h + em * 0.1, 0.5, t->muted, b);
    }
    return y0 + bar_h;
}

void rs_error_range(const rs_pixel_error *m, size_t n, double *lo, double *hi)
{
    double min = INFINITY, max = 0;
    for (size_t i = 0; i < n; i++)
        if (m[i].state == RS_PIXEL_HIT && m[i].hit_rel > 0) {
            min = fmin(min, m[i].hit_rel);
            max = fmax(max, m[i].hit_rel);
        }
    if (max <= 0) { /* no error anywhere: the scale of double's rounding */
        *lo = -17;
        *hi = -16;
        return;
    }
    *lo = floor(log10(min));
    *hi = fmax(ceil(log10(max)), *lo + 1);
}

uint32_t rs_error_rgb(const rs_pixel_error *e, double lo, double hi, const rs_view *v)
{
    if (e->state == RS_PIXEL_DIFFERS)
        return DIFFERS_RGB;
    if (e->state == RS_PIXEL_MISS)
        return miss_rgb(v);
    return rs_heat_rgb(e->hit_rel > 0 ? (log10(e->hit_rel) - lo) / (hi - lo) : 0);
}

/* The legend's rows, in lines of the body text: the scale with its
 * decades under it, what it shows with its largest value, and the two
 * colours off the scale, each on a line of its own so that none runs past
 * the panel's edge. */
#define LEGEND_LINES 5.4

double rs_error_legend_height(rs_rect panel, const rs_view *v)
{
    return v->error_map ? rs_text_body(panel, v) * 1.25 * LEGEND_LINES : 0;
}

void rs_draw_error_picture(cairo_t *cr, rs_rect pic, double cell, int Tx, int Ty, const rs_view *v)
{
    cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, Tx, Ty);
    if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(img);
        return;
    }
    double lo, hi;
    const size_t n = (size_t)Tx * (size_t)Ty;
    rs_error_range(v->error_map, n, &lo, &hi);
    cairo_surface_flush(img);
    unsigned char *data = cairo_image_surface_get_data(img);
    const int stride = cairo_image_surface_get_stride(img);
    for (int y = 0; y < Ty; y++) {
        uint32_t *row = (uint32_t *)(void *)(data + (size_t)y * (size_t)stride);
        for (int x = 0; x < Tx; x++)
            row[x] = rs_error_rgb(&v->error_map[(size_t)y * (size_t)Tx + (size_t)x], lo, hi, v);
    }
    cairo_surface_mark_dirty(img);
    rs_image_paint_cells(cr, pic, cell, img);
    cairo_surface_destroy(img);
}

/* Markup m at (x, y) in colour rgb, on one line of width w: a longer one
 * ends in an ellipsis rather than leaving the panel. */
static void one_line(cairo_t *cr, double px, double x, double y, double w, uint32_t rgb, const char *m)
{
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, m, 1);
    if (!l)
        return;
    pango_layout_set_width(l, (int)(fmax(w, px * 4) * PANGO_SCALE));
    pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
    rs_theme_rgb(cr, rgb);
    cairo_move_to(cr, x, y);
    rs_text_show(cr, l);
}

/* A swatch of colour rgb and its label at (x, y), within right edge x1. */
static void swatch(cairo_t *cr, double x, double y, double x1, double em, uint32_t rgb, uint32_t fg,
                   const char *label)
{
    rs_theme_rgb(cr, rgb);
    cairo_rectangle(cr, x, y + em * 0.15, em * 0.9, em * 0.9);
    cairo_fill(cr);
    char esc[200];
    rs_text_escape(label, esc, sizeof esc);
    one_line(cr, em, x + em * 1.2, y, x1 - x - em * 1.2, fg, esc);
}

void rs_draw_error_legend(cairo_t *cr, rs_rect panel, rs_rect in, const rs_view *v, int Tx, int Ty)
{
    const rs_theme *t = rs_theme_get(v->theme);
    const double em = rs_text_body(panel, v), lh = em * 1.25, h = rs_error_legend_height(panel, v);
    double lo, hi;
    const size_t n = (size_t)Tx * (size_t)Ty;
    rs_error_range(v->error_map, n, &lo, &hi);
    long long differ = 0;
    double max = 0;
    for (size_t i = 0; i < n; i++) {
        differ += v->error_map[i].state == RS_PIXEL_DIFFERS;
        max = fmax(max, v->error_map[i].hit_rel);
    }
    char b[200], esc[240];
    const double y0 = rs_heat_scale(cr, v, in, h, em, lo, hi);
    /* what it shows, its largest value, and the two other colours */
    const double x = in.x + em * 0.6, x1 = in.x + in.w - em * 0.3;
    double y = y0 + lh * 1.2;
    char num[64];
    rs_text_num(max, 3, num, sizeof num);
    rs_lang_localize_number(v->lang, num, sizeof num);
    snprintf(b, sizeof b, RS_TR(v, "|X − X_quad| / |VV|: max %s"), num);
    rs_text_escape(b, esc, sizeof esc);
    one_line(cr, em, x, y, x1 - x, t->fg, esc);
    y += lh;
    snprintf(b, sizeof b, RS_TR(v, "hit, miss or object differs: %lld"), differ);
    swatch(cr, x, y, x1, em, DIFFERS_RGB, t->fg, b);
    y += lh;
    swatch(cr, x, y, x1, em, miss_rgb(v), t->fg, RS_TR(v, "no hit"));
}
