/*
 * panel_cost.c — draw: the cost view of the picture panel (Shift+K): each
 * pixel coloured by the ray–object tests its rays made, with the legend
 * that reads the colours and the frame's totals beside the lecture's.
 *
 * The counts are core/cost_map.h's: a separate pass over the frame, the
 * same rays the render casts, asked of the objects as the per-ray engine
 * asks them. A pixel's tests span from none (a ray that misses the
 * hierarchy's outermost box) to thousands (every sphere of a large scene,
 * for each of its rays), so the colour is the count's decade, on the error
 * view's scale (viridis, panel_error.c): from the smallest decade in the
 * frame to the largest. Pixels with no test at all are grey.
 */
#include <math.h>
#include <stdio.h>

#include "draw/layout.h"
#include "draw/png.h"
#include "draw/text.h"

static uint32_t none_rgb(const rs_view *v) { return v->theme == RS_THEME_DARK ? 0x3A3A3A : 0xC8C8C8; }

void rs_cost_range(const rs_cost_map *m, double *lo, double *hi)
{
    uint32_t min = UINT32_MAX, max = 0;
    const size_t n = (size_t)m->Tx * (size_t)m->Ty;
    for (size_t i = 0; i < n; i++)
        if (m->tests[i] > 0) {
            min = m->tests[i] < min ? m->tests[i] : min;
            max = m->tests[i] > max ? m->tests[i] : max;
        }
    if (max == 0) { /* nothing tested anywhere: the scale of one test */
        *lo = 0;
        *hi = 1;
        return;
    }
    *lo = floor(log10((double)min));
    *hi = fmax(ceil(log10((double)max)), *lo + 1);
}

uint32_t rs_cost_rgb(uint32_t tests, double lo, double hi, const rs_view *v)
{
    if (tests == 0)
        return none_rgb(v);
    return rs_heat_rgb((log10((double)tests) - lo) / (hi - lo));
}

/* The legend's rows, in lines of the body text: the scale with its decades
 * under it, the largest count, the frame's tests (and boxes), the lecture's
 * count, the rays by kind and the colour off the scale, each on a line of
 * its own so that none runs past the panel's edge. */
#define LEGEND_LINES 7.4

double rs_cost_legend_height(rs_rect panel, const rs_view *v)
{
    return v->cost_map        ? rs_text_body(panel, v) * 1.25 * LEGEND_LINES
           : v->cost_counting ? rs_text_body(panel, v) * 1.25 * 1.5
                              : 0;
}

void rs_draw_cost_picture(cairo_t *cr, rs_rect pic, double cell, const rs_view *v)
{
    const rs_cost_map *m = v->cost_map;
    cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, m->Tx, m->Ty);
    if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(img);
        return;
    }
    double lo, hi;
    rs_cost_range(m, &lo, &hi);
    cairo_surface_flush(img);
    unsigned char *data = cairo_image_surface_get_data(img);
    const int stride = cairo_image_surface_get_stride(img);
    for (int y = 0; y < m->Ty; y++) {
        uint32_t *row = (uint32_t *)(void *)(data + (size_t)y * (size_t)stride);
        for (int x = 0; x < m->Tx; x++)
            row[x] = rs_cost_rgb(m->tests[(size_t)y * (size_t)m->Tx + (size_t)x], lo, hi, v);
    }
    cairo_surface_mark_dirty(img);
    rs_image_paint_cells(cr, pic, cell, img);
    cairo_surface_destroy(img);
}

/* Markup-free text t at (x, y) in colour rgb, on one line of width w: a
 * longer one ends in an ellipsis rather than leaving the panel. */
static void one_line(cairo_t *cr, double px, double x, double y, double w, uint32_t rgb, const char *t)
{
    char esc[400];
    rs_text_escape(t, esc, sizeof esc);
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, esc, 1);
    if (!l)
        return;
    pango_layout_set_width(l, (int)(fmax(w, px * 4) * PANGO_SCALE));
    pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
    rs_theme_rgb(cr, rgb);
    cairo_move_to(cr, x, y);
    rs_text_show(cr, l);
}

void rs_draw_cost_legend(cairo_t *cr, rs_rect panel, rs_rect in, const rs_view *v)
{
    const rs_cost_map *m = v->cost_map;
    const rs_theme *t = rs_theme_get(v->theme);
    const double em = rs_text_body(panel, v), lh = em * 1.25, h = rs_cost_legend_height(panel, v);
    char b[240];
    if (!m) {
        /* a long frame counted off the window's thread: the picture until then */
        snprintf(b, sizeof b, RS_TR(v, "counting the frame's cost… %d %% of the rows"), v->cost_percent);
        one_line(cr, em, in.x + em * 0.6, in.y + in.h - h + em * 0.3, in.w - em * 0.9, t->muted, b);
        return;
    }
    double lo, hi;
    rs_cost_range(m, &lo, &hi);
    uint32_t max = 0;
    const size_t n = (size_t)m->Tx * (size_t)m->Ty;
    for (size_t i = 0; i < n; i++)
        max = m->tests[i] > max ? m->tests[i] : max;
    const double y0 = rs_heat_scale(cr, v, in, h, em, lo, hi);
    /* the counts: the largest a pixel, the frame's, the lecture's, the rays */
    const double x = in.x + em * 0.6, x1 = in.x + in.w - em * 0.3;
    double y = y0 + lh * 1.2;
    snprintf(b, sizeof b, RS_TR(v, "ray–object tests a pixel: at most %u"), (unsigned)max);
    one_line(cr, em, x, y, x1 - x, t->fg, b);
    y += lh;
    /* the share of the lecture's tests: 100 % without a hierarchy or effects */
    char pc[64];
    rs_text_num(m->lecture_tests > 0 ? 100.0 * (double)m->tests_total / (double)m->lecture_tests : 100, 3,
                pc, sizeof pc);
    rs_lang_localize_number(v->lang, pc, sizeof pc);
    if (m->bvh)
        snprintf(b, sizeof b, RS_TR(v, "the frame: %llu tests (%s %% of the lecture's), %llu boxes"),
                 m->tests_total, pc, m->boxes_total);
    else
        snprintf(b, sizeof b, RS_TR(v, "the frame: %llu tests (%s %% of the lecture's)"), m->tests_total, pc);
    one_line(cr, em, x, y, x1 - x, t->fg, b);
    y += lh;
    const rs_ray_counts *r = &m->rays_total;
    const unsigned long long rays = r->primary + r->shadow + r->reflection + r->refraction;
    snprintf(b, sizeof b, RS_TR(v, "the lecture's loop: %llu rays × N = %d: %llu tests"), rays, m->N,
             m->lecture_tests);
    one_line(cr, em, x, y, x1 - x, t->fg, b);
    y += lh;
    snprintf(b, sizeof b, RS_TR(v, "rays: %llu primary, %llu shadow, %llu reflection, %llu refraction"),
             r->primary, r->shadow, r->reflection, r->refraction);
    one_line(cr, em, x, y, x1 - x, t->fg, b);
    y += lh;
    rs_theme_rgb(cr, none_rgb(v));
    cairo_rectangle(cr, x, y + em * 0.15, em * 0.9, em * 0.9);
    cairo_fill(cr);
    one_line(cr, em, x + em * 1.2, y, x1 - x - em * 1.2, t->fg, RS_TR(v, "no test"));
}

/* The width the written map is made at least, so that the legend's lines
 * have room: a pixel then becomes a block of whole pixels. */
#define WRITE_MIN_W 640

rs_status rs_cost_map_write(const rs_cost_map *m, rs_lang lang, const char *path, int force, rs_error *e)
{
    rs_view v;
    rs_view_init(&v);
    v.theme = RS_THEME_LIGHT;
    v.lang = lang;
    v.page = 1;
    v.figure_em = 14; /* a fixed size: the same legend whatever the screen */
    v.cost_map = m;
    const int cell = m->Tx >= WRITE_MIN_W ? 1 : (WRITE_MIN_W + m->Tx - 1) / m->Tx;
    const int W = m->Tx * cell, Hpic = m->Ty * cell;
    const rs_rect whole0 = {0, 0, W, 0};
    const double legend = ceil(rs_cost_legend_height(whole0, &v) + v.figure_em * 0.3);
    const int H = Hpic + (int)legend;
    cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(img);
        return rs_error_set(e, RS_ERR_NOMEM, path, 0, 0, "out of memory for the cost map");
    }
    cairo_t *cr = cairo_create(img);
    rs_theme_rgb(cr, rs_theme_get(v.theme)->bg);
    cairo_paint(cr);
    rs_draw_cost_picture(cr, (rs_rect){0, 0, W, Hpic}, cell, &v);
    rs_draw_cost_legend(cr, whole0, (rs_rect){0, 0, W, H}, &v);
    cairo_destroy(cr);
    cairo_surface_flush(img);
    /* RGB24's stride is 4·W, the core's picture layout, so its rows are read as they are */
    const rs_status st = rs_png_write(W, H, (const uint32_t *)(void *)cairo_image_surface_get_data(img),
                                      path, force, e);
    cairo_surface_destroy(img);
    return st;
}
