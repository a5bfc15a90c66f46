/*
 * panel_image.c — draw: the physical screen, Tx × Ty pixels, as the scan loop
 * has built it so far.
 *
 * The stepper's pixel buffer is already cairo's RGB24 layout, so the picture
 * is one image-surface source painted scaled with nearest-neighbour filtering,
 * whatever its size. Pixels the loop has not reached (which may still hold an
 * earlier run's colours) are covered by at most two hatched rectangles, the
 * grid is one path, and the current pixel is outlined in the current colour
 * over a dark halo so that it shows on any pixel colour. Pixel breakpoints,
 * when the view has some, are a vermillion dot in the cell's corner.
 */
#include <math.h>
#include <stdio.h>

#include "draw/layout.h"
#include "draw/layout_report.h"
#include "draw/text.h"

/* Rulers (pixel numbers along the top and left) are drawn when cells are at
 * least this many panel units wide. */
#define RULER_MIN_CELL 14.0

/* Inside the panel's content, room for the rulers when cells are large,
 * and for the current pixel's halo between them and the picture (at most
 * HALO units: rulers()). */
#define HALO 5.0
static rs_rect picture_area(rs_rect in, double em, int rulers)
{
    if (!rulers)
        return in;
    rs_rect a = {in.x + em * 1.6 + HALO, in.y + em * 1.1 + HALO, in.w - em * 1.6 - HALO, in.h - em * 1.1 - HALO};
    return a;
}

/* The picture's rectangle in panel area a at v's zoom and pan. */
static void place(const rs_view *v, rs_rect a, int Tx, int Ty, rs_rect *pic, double *cell)
{
    double s = fmin(a.w / Tx, a.h / Ty);
    if (s >= 2)
        s = floor(s); /* whole device-independent units keep the grid even */
    s *= fmax(RS_ZOOM_MIN, fmin(RS_ZOOM_MAX, v->zoom));
    double W = s * Tx, H = s * Ty;
    /* The pixel at the panel's centre, clamped so that a zoomed picture still
     * covers the panel rather than sliding out of it. */
    double px = v->pan_x >= 0 ? v->pan_x : Tx / 2.0;
    double py = v->pan_y >= 0 ? v->pan_y : Ty / 2.0;
    double ox, oy;
    if (W <= a.w)
        ox = a.x + (a.w - W) / 2;
    else
        ox = fmin(a.x, fmax(a.x + a.w - W, a.x + a.w / 2 - px * s));
    if (H <= a.h)
        oy = a.y + (a.h - H) / 2;
    else
        oy = fmin(a.y, fmax(a.y + a.h - H, a.y + a.h / 2 - py * s));
    *pic = (rs_rect){ox, oy, W, H};
    *cell = s;
}

/* The panel's content less the error or cost view's legend at its foot. */
static rs_rect picture_content(rs_rect panel, const rs_view *v)
{
    rs_rect in = rs_panel_content(panel, v);
    in.h -= v->cost_map || v->cost_counting ? rs_cost_legend_height(panel, v)
                                            : rs_error_legend_height(panel, v);
    return in;
}

/* Whether rulers fit: decided at zoom 1 so that zooming does not move the picture. */
static int want_rulers(rs_rect in, double em, int Tx, int Ty)
{
    rs_rect a = picture_area(in, em, 1);
    return fmin(a.w / Tx, a.h / Ty) >= RULER_MIN_CELL;
}

/* Fills the cells of img as rectangles, a row's run of one colour at a time:
 * a vector page (SVG, PDF) then shows each cell crisp and exact, where an
 * embedded bitmap is smoothed by most viewers (cairo 1.16 writes no
 * image-rendering for a nearest-neighbour filter). Only for pictures of at
 * most VECTOR_CELLS pixels, the lecture's sizes: a 1920 × 1080 frame would
 * be millions of rectangles; a larger one is embedded as blocks
 * (rs_image_blocks). */
#define VECTOR_CELLS (320 * 240)
static void fill_cells(cairo_t *cr, rs_rect pic, double cell, cairo_surface_t *img)
{
    cairo_surface_flush(img);
    const unsigned char *data = cairo_image_surface_get_data(img);
    const int w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
    const int stride = cairo_image_surface_get_stride(img);
    for (int y = 0; y < h; y++) {
        const uint32_t *row = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
        for (int x = 0; x < w;) {
            int end = x + 1;
            while (end < w && (row[end] & 0xffffff) == (row[x] & 0xffffff))
                end++;
            const uint32_t c = row[x];
            cairo_set_source_rgb(cr, (c >> 16 & 0xff) / 255.0, (c >> 8 & 0xff) / 255.0, (c & 0xff) / 255.0);
            cairo_rectangle(cr, pic.x + x * cell, pic.y + y * cell, (end - x) * cell, cell);
            cairo_fill(cr);
            x = end;
        }
    }
}

int rs_image_vector_target(cairo_t *cr)
{
    const cairo_surface_type_t target = cairo_surface_get_type(cairo_get_target(cr));
    return target == CAIRO_SURFACE_TYPE_SVG || target == CAIRO_SURFACE_TYPE_PDF;
}

#define BLOCK_SIDE 8192                /* a block image's largest side */
#define BLOCK_PIXELS (1 << 24)         /* and its most pixels (64 MB) */
cairo_surface_t *rs_image_blocks(cairo_surface_t *img, double cell, double alpha, int *k)
{
    const int w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
    int f = (int)ceil(fmin(fmax(cell, 1), 64));
    while (f > 1 && (w * f > BLOCK_SIDE || h * f > BLOCK_SIDE || (double)w * h * f * f > BLOCK_PIXELS))
        f--;
    *k = f;
    cairo_surface_t *out = cairo_image_surface_create(alpha < 1 ? CAIRO_FORMAT_ARGB32 : CAIRO_FORMAT_RGB24,
                                                      w * f, h * f);
    if (cairo_surface_status(out) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(out);
        return NULL;
    }
    /* a whole-number scale with the nearest filter: every block exactly its pixel */
    cairo_t *c = cairo_create(out);
    cairo_scale(c, f, f);
    cairo_set_source_surface(c, img, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(c), CAIRO_FILTER_NEAREST);
    cairo_set_operator(c, CAIRO_OPERATOR_SOURCE);
    if (alpha < 1)
        cairo_paint_with_alpha(c, alpha);
    else
        cairo_paint(c);
    cairo_destroy(c);
    return out;
}

void rs_image_paint_cells(cairo_t *cr, rs_rect pic, double cell, cairo_surface_t *img)
{
    const int vector = rs_image_vector_target(cr) && cairo_surface_get_type(img) == CAIRO_SURFACE_TYPE_IMAGE;
    cairo_save(cr);
    cairo_rectangle(cr, pic.x, pic.y, pic.w, pic.h);
    cairo_clip(cr);
    if (vector && cairo_image_surface_get_width(img) * cairo_image_surface_get_height(img) <= VECTOR_CELLS) {
        fill_cells(cr, pic, cell, img);
        cairo_restore(cr);
        return;
    }
    /* a larger picture on a vector page: its blocks, so that a viewer's
     * smoothing reaches no cell's middle */
    int k = 1;
    cairo_surface_t *blocks = vector ? rs_image_blocks(img, cell, 1, &k) : NULL;
    cairo_translate(cr, pic.x, pic.y);
    cairo_scale(cr, cell / k, cell / k);
    cairo_set_source_surface(cr, blocks ? blocks : img, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
    if (blocks)
        cairo_surface_destroy(blocks);
}

int rs_image_place(const rs_view *v, rs_rect panel, rs_rect *pic, double *cell)
{
    const rs_snap *sn = rs_view_snap(v);
    if (!sn->scene || sn->w <= 0 || sn->h <= 0)
        return 0;
    const int Tx = sn->w, Ty = sn->h;
    rs_rect in = picture_content(panel, v);
    double em = rs_text_body(panel, v); /* the rulers, at the body text's size */
    place(v, picture_area(in, em, want_rulers(in, em, Tx, Ty)), Tx, Ty, pic, cell);
    /* A panel too small for its title leaves no room: a cell of side 0 would
     * make the picture's scale, and so the whole page, fail in cairo. */
    return *cell > 0;
}

int rs_pick_pixel(const rs_view *v, rs_rect panel, double mx, double my, int *x, int *y)
{
    rs_rect pic;
    double s;
    if (!rs_image_place(v, panel, &pic, &s))
        return 0;
    rs_rect in = picture_content(panel, v);
    if (mx < in.x || my < in.y || mx >= in.x + in.w || my >= in.y + in.h)
        return 0;
    double fx = floor((mx - pic.x) / s), fy = floor((my - pic.y) / s);
    const rs_snap *sn = rs_view_snap(v);
    if (fx < 0 || fy < 0 || fx >= sn->w || fy >= sn->h)
        return 0;
    *x = (int)fx;
    *y = (int)fy;
    return 1;
}

void rs_view_zoom_at(rs_view *v, rs_rect panel, double mx, double my, double k)
{
    rs_rect pic;
    double s;
    if (!rs_image_place(v, panel, &pic, &s) || !(k > 0))
        return;
    /* The picture point under the pointer, which must stay under it. */
    double ix = (mx - pic.x) / s, iy = (my - pic.y) / s;
    double z = fmax(RS_ZOOM_MIN, fmin(RS_ZOOM_MAX, v->zoom * k));
    double s1 = s * z / v->zoom;
    rs_rect in = picture_content(panel, v);
    double em = rs_text_body(panel, v); /* the rulers, at the body text's size */
    const rs_snap *sn = rs_view_snap(v);
    rs_rect a = picture_area(in, em, want_rulers(in, em, sn->w, sn->h));
    v->zoom = z;
    v->pan_x = ix + (a.x + a.w / 2 - mx) / s1;
    v->pan_y = iy + (a.y + a.h / 2 - my) / s1;
    if (z <= RS_ZOOM_MIN)
        v->pan_x = v->pan_y = -1;
}

/* Diagonal hatching over rectangle (x, y, w, h): one fill with a repeating
 * linear gradient of hard stops, so the cost does not grow with the number
 * of stripes (stroking each stripe was most of the panel's time), and PDF and
 * SVG pages get a single shading. */
static void hatch(cairo_t *cr, uint32_t rgb, double alpha, double x, double y, double w, double h,
                  double step, double lw)
{
    cairo_pattern_t *g = cairo_pattern_create_linear(x, y, x + step / 2, y + step / 2);
    double r = ((rgb >> 16) & 0xff) / 255.0, gr = ((rgb >> 8) & 0xff) / 255.0, b = (rgb & 0xff) / 255.0;
    double on = fmin(0.5, lw / (step * 0.7071));
    cairo_pattern_add_color_stop_rgba(g, 0, r, gr, b, alpha);
    cairo_pattern_add_color_stop_rgba(g, on, r, gr, b, alpha);
    cairo_pattern_add_color_stop_rgba(g, on, r, gr, b, 0);
    cairo_pattern_add_color_stop_rgba(g, 1, r, gr, b, 0);
    cairo_pattern_set_extend(g, CAIRO_EXTEND_REPEAT);
    cairo_rectangle(cr, x, y, w, h);
    cairo_set_source(cr, g);
    cairo_fill(cr);
    cairo_pattern_destroy(g);
}

/* Covers the pixels at index ≥ first (row-major) of the picture. */
static void cover_unscanned(cairo_t *cr, const rs_theme *t, rs_rect pic, double s, int Tx, int Ty,
                            long long first, double lw)
{
    if (first >= (long long)Tx * Ty)
        return;
    int fy = (int)(first / Tx), fx = (int)(first % Tx);
    rs_rect part[2] = {{pic.x + fx * s, pic.y + fy * s, (Tx - fx) * s, s},
                       {pic.x, pic.y + (fy + 1) * s, Tx * s, (Ty - fy - 1) * s}};
    for (int i = 0; i < 2; i++) {
        if (part[i].w <= 0 || part[i].h <= 0)
            continue;
        rs_theme_rgb(cr, t->unscanned);
        cairo_rectangle(cr, part[i].x, part[i].y, part[i].w, part[i].h);
        cairo_fill(cr);
        hatch(cr, t->muted, 0.35, part[i].x, part[i].y, part[i].w, part[i].h, fmax(6 * lw, 7), lw);
    }
}

/* Grid lines between cells, when cells are at least 5 units wide. */
static void grid(cairo_t *cr, const rs_theme *t, rs_rect pic, double s, int Tx, int Ty, rs_rect clip,
                 double lw)
{
    if (s < 5)
        return;
    rs_theme_rgba(cr, t->role[RS_ROLE_GRID].rgb, s >= 12 ? 0.9 : 0.5);
    cairo_set_line_width(cr, lw);
    /* One stroke per line: cairo rasterises many short strokes faster than
     * one path of crossing lines. */
    for (int x = 0; x <= Tx; x++) {
        double gx = pic.x + x * s;
        if (gx < clip.x - 1 || gx > clip.x + clip.w + 1)
            continue;
        cairo_move_to(cr, gx, fmax(pic.y, clip.y));
        cairo_line_to(cr, gx, fmin(pic.y + pic.h, clip.y + clip.h));
        cairo_stroke(cr);
    }
    for (int y = 0; y <= Ty; y++) {
        double gy = pic.y + y * s;
        if (gy < clip.y - 1 || gy > clip.y + clip.h + 1)
            continue;
        cairo_move_to(cr, fmax(pic.x, clip.x), gy);
        cairo_line_to(cr, fmin(pic.x + pic.w, clip.x + clip.w), gy);
        cairo_stroke(cr);
    }
}

/* Pixel numbers along the top and the left edge, every k-th so they do not touch. */
static void rulers(cairo_t *cr, const rs_theme *t, rs_rect pic, double s, int Tx, int Ty, rs_rect in,
                   double px)
{
    int kx = (int)ceil(px * 1.6 / s), ky = (int)ceil(px * 1.2 / s);
    /* the numbers keep clear of the current pixel's outline and its halo,
     * which reach past the picture's edge (below) */
    const double halo = fmin(HALO, (fmax(2, fmin(4, s / 6)) + 2.5) / 2 + (s >= 8 ? 0 : (8 - s) / 2) + 1);
    char num[16];
    cairo_save(cr);
    cairo_rectangle(cr, in.x, in.y, in.w, in.h);
    cairo_clip(cr);
    const rs_text_role was = rs_layout_report_role(cr, RS_TEXT_LABEL);
    for (int x = 0; x < Tx; x += kx < 1 ? 1 : kx) {
        snprintf(num, sizeof num, "%d", x);
        rs_text(cr, RS_FONT_MONO, px, pic.x + (x + 0.5) * s, pic.y - px * 1.35 - halo, 0.5, t->muted, num);
    }
    for (int y = 0; y < Ty; y += ky < 1 ? 1 : ky) {
        snprintf(num, sizeof num, "%d", y);
        rs_text(cr, RS_FONT_MONO, px, pic.x - px * 0.4 - halo, pic.y + (y + 0.5) * s - px * 0.6, 1, t->muted, num);
    }
    rs_layout_report_role(cr, was);
    cairo_restore(cr);
}

/* A marker on every pixel breakpoint: a dot in the cell's top-right corner
 * when cells are large, else a ring around the pixel, at least 5 units
 * across so that a breakpoint on a 320×240 picture is seen from the back of
 * the room; both over a halo of the background's colour. */
static void breakpoints(cairo_t *cr, const rs_view *v, rs_rect pic, double s)
{
    if (!v->break_xy || !v->nbreak)
        return;
    const uint32_t halo = v->theme == RS_THEME_DARK ? 0x000000 : 0xffffff;
    for (int i = 0; i < *v->nbreak; i++) {
        const int x = v->break_xy[2 * i], y = v->break_xy[2 * i + 1];
        double cx, cy, rad;
        if (s >= 10) {
            rad = fmin(s * 0.2, 7);
            cx = pic.x + (x + 1) * s - rad * 1.3;
            cy = pic.y + y * s + rad * 1.3;
        } else {
            rad = fmax(5, s * 0.9);
            cx = pic.x + (x + 0.5) * s;
            cy = pic.y + (y + 0.5) * s;
        }
        cairo_new_sub_path(cr);
        cairo_arc(cr, cx, cy, rad, 0, 2 * RS_DRAW_PI);
        cairo_set_line_width(cr, s >= 10 ? 1 : 4);
        rs_layout_report_begin(cr, RS_MARK_POINT);
        rs_layout_report_path(cr, 0);
        rs_layout_report_end(cr);
        if (s >= 10) {
            rs_theme_rgb(cr, RS_OI_VERMILLION);
            cairo_fill_preserve(cr);
            rs_theme_rgb(cr, halo);
            cairo_set_line_width(cr, 1);
            cairo_stroke(cr);
            continue;
        }
        rs_theme_rgb(cr, halo);
        cairo_set_line_width(cr, 4);
        cairo_stroke_preserve(cr);
        rs_theme_rgb(cr, RS_OI_VERMILLION);
        cairo_set_line_width(cr, 2);
        cairo_stroke(cr);
    }
}

/* raystep compare: a mark on every pixel where the two columns differ (the
 * view's map): a triangle in the cell's bottom-left corner, reddish purple
 * over a halo, where cells are large (the breakpoint's dot takes the
 * top-right one); a cell washed in that colour where they are small. */
static void differences(cairo_t *cr, const rs_view *v, rs_rect pic, double s, int Tx, int Ty)
{
    if (!v->differ)
        return;
    const uint32_t halo = v->theme == RS_THEME_DARK ? 0x000000 : 0xffffff;
    const double d = fmin(s * 0.45, 14);
    for (int y = 0; y < Ty; y++)
        for (int x = 0; x < Tx; x++) {
            if (!v->differ[(size_t)y * Tx + x])
                continue;
            const double x0 = pic.x + x * s, y1 = pic.y + (y + 1) * s;
            if (s < 6) {
                rs_theme_rgba(cr, RS_OI_PURPLE, 0.45); /* the picture still reads under it */
                cairo_rectangle(cr, x0, y1 - s, s, s);
                cairo_fill(cr);
                continue;
            }
            cairo_move_to(cr, x0, y1);
            cairo_line_to(cr, x0 + d, y1);
            cairo_line_to(cr, x0, y1 - d);
            cairo_close_path(cr);
            rs_theme_rgb(cr, RS_OI_PURPLE);
            cairo_fill_preserve(cr);
            rs_theme_rgb(cr, halo);
            cairo_set_line_width(cr, 1);
            cairo_stroke(cr);
        }
}

void rs_draw_image(cairo_t *cr, rs_rect r, const rs_view *v)
{
    const rs_theme *t = rs_theme_get(v->theme);
    const rs_snap *sn = rs_view_snap(v);
    char title[160];
    if (sn->scene && v->cost_map)
        snprintf(title, sizeof title, "%s   Tx × Ty = %d × %d",
                 RS_TR(v, "Ray–object tests a pixel (Shift+K: the picture)"), sn->w, sn->h);
    else if (sn->scene && v->error_map)
        snprintf(title, sizeof title, "%s   Tx × Ty = %d × %d",
                 RS_TR(v, "Error against quad (Shift+H: the picture)"), sn->w, sn->h);
    else if (sn->scene)
        snprintf(title, sizeof title, "%s   Tx × Ty = %d × %d", RS_TR(v, "Physical screen"),
                 sn->w, sn->h);
    else
        snprintf(title, sizeof title, "%s", RS_TR(v, "Physical screen"));
    rs_rect in = rs_panel_frame(cr, r, v, title), whole = in;
    in.h -= v->cost_map || v->cost_counting ? rs_cost_legend_height(r, v) : rs_error_legend_height(r, v);
    rs_rect pic;
    double s;
    if (!rs_image_place(v, r, &pic, &s))
        return;
    const int Tx = sn->w, Ty = sn->h;
    const double ds = v->device_scale > 0 ? v->device_scale : 1, hair = 1 / ds;
    double em = rs_text_body(r, v);
    cairo_save(cr);
    cairo_rectangle(cr, in.x, in.y, in.w, in.h);
    cairo_clip(cr);

    /* The pixels, one source for the whole buffer. */
    cairo_surface_t *src = cairo_image_surface_create_for_data(
        (unsigned char *)sn->px, CAIRO_FORMAT_RGB24, Tx, Ty, Tx * 4);
    rs_image_paint_cells(cr, pic, s, src);
    cairo_surface_destroy(src);

    long long written = sn->written_pixels;
    if (v->cost_map && v->cost_map->Tx == Tx && v->cost_map->Ty == Ty) /* the whole frame's cost */
        rs_draw_cost_picture(cr, pic, s, v);
    else if (v->error_map) /* the whole frame's error, wherever the loop is */
        rs_draw_error_picture(cr, pic, s, Tx, Ty, v);
    else
        cover_unscanned(cr, t, pic, s, Tx, Ty, written, hair * 1.2);
    if (!(v->hide & RS_HIDE_GRID)) /* a figure's or a lesson's choice */
        grid(cr, t, pic, s, Tx, Ty, in, hair);
    differences(cr, v, pic, s, Tx, Ty);
    breakpoints(cr, v, pic, s);
    rs_theme_rgb(cr, t->border);
    cairo_set_line_width(cr, hair);
    cairo_rectangle(cr, pic.x, pic.y, pic.w, pic.h);
    rs_layout_report_begin(cr, RS_MARK_GRID); /* the picture's cells, by their outline */
    rs_layout_report_path(cr, 0);
    rs_layout_report_end(cr);
    cairo_stroke(cr);

    /* The current pixel: a halo, then the outline, never thinner than 2 units
     * so a 320×240 picture still shows where the loop is. */
    int cx, cy;
    rs_snap_current(sn, &cx, &cy);
    if (cx >= 0) {
        double lw = fmax(2, fmin(4, s / 6));
        double m = s >= 8 ? 0 : (8 - s) / 2; /* small cells get a larger box */
        double bx = pic.x + cx * s - m, by = pic.y + cy * s - m, bw = s + 2 * m;
        cairo_set_line_width(cr, lw + 2.5);
        rs_theme_rgba(cr, v->theme == RS_THEME_DARK ? 0x000000 : 0xffffff, 0.85);
        cairo_rectangle(cr, bx, by, bw, bw);
        rs_layout_report_begin(cr, RS_MARK_POINT); /* the current pixel, halo included */
        rs_layout_report_path(cr, 0);
        rs_layout_report_end(cr);
        cairo_stroke(cr);
        rs_theme_stroke_style(cr, t, RS_ROLE_CURRENT, 1);
        cairo_set_line_width(cr, lw);
        cairo_rectangle(cr, bx, by, bw, bw);
        cairo_stroke(cr);
    }
    cairo_restore(cr);
    if (s >= RULER_MIN_CELL && v->zoom <= RS_ZOOM_MIN)
        rulers(cr, t, pic, s, Tx, Ty, in, em);
    if (v->cost_map || v->cost_counting)
        rs_draw_cost_legend(cr, r, whole, v);
    else if (v->error_map)
        rs_draw_error_legend(cr, r, whole, v, Tx, Ty);

    /* Tooltip: the pixel under the pointer and its colour. */
    int hx, hy;
    if (v->hover && rs_pick_pixel(v, r, v->mouse_x, v->mouse_y, &hx, &hy)) {
        char m[240];
        const rs_pixel_error *pe = v->error_map ? &v->error_map[(size_t)hy * Tx + hx] : NULL;
        const rs_cost_map *cm = v->cost_map && v->cost_map->Tx == Tx && v->cost_map->Ty == Ty ? v->cost_map : NULL;
        if (cm) {
            const size_t at = (size_t)hy * (size_t)Tx + (size_t)hx;
            /* beside the lecture's count for the pixel: each of its rays asks all N */
            snprintf(m, sizeof m, RS_TR(v, "(%d, %d)  %u tests (the lecture's loop: %llu), %u boxes, %u rays"),
                     hx, hy, (unsigned)cm->tests[at], (unsigned long long)cm->rays[at] * (unsigned long long)cm->N,
                     (unsigned)cm->boxes[at], (unsigned)cm->rays[at]);
        } else if (pe) {
            char ray[64], hit[64];
            rs_text_num(pe->ray_px, 3, ray, sizeof ray);
            rs_lang_localize_number(v->lang, ray, sizeof ray);
            rs_text_num(pe->hit_rel, 3, hit, sizeof hit);
            rs_lang_localize_number(v->lang, hit, sizeof hit);
            snprintf(m, sizeof m, RS_TR(v, "(%d, %d)  ray off by %s px, hit point by %s of |VV|"), hx, hy, ray, hit);
        } else if (rs_snap_written(sn, hx, hy))
            snprintf(m, sizeof m, "(%d, %d)  #%06X", hx, hy, (unsigned)(sn->px[(size_t)hy * Tx + hx] & 0xffffff));
        else
            snprintf(m, sizeof m, "(%d, %d)  %s", hx, hy, RS_TR(v, "not scanned yet"));
        rs_draw_tooltip(cr, r, v->mouse_x, v->mouse_y, em, v, m);
    }
}

/* The box the current-pixel outline of cell (cx, cy) covers, halo included. */
static rs_rect marker_box(rs_rect pic, double s, int cx, int cy)
{
    const double lw = fmax(2, fmin(4, s / 6)), m = s >= 8 ? 0 : (8 - s) / 2, grow = m + (lw + 2.5) / 2 + 1;
    return (rs_rect){pic.x + cx * s - grow, pic.y + cy * s - grow, s + 2 * grow, s + 2 * grow};
}

int rs_image_damage(const rs_view *v, rs_rect panel, long long written0, int cx0, int cy0, rs_rect *out,
                    int max)
{
    rs_rect pic;
    double s;
    if (max < 3 || !rs_image_place(v, panel, &pic, &s))
        return -1;
    rs_rect in = rs_panel_content(panel, v);
    if (v->hover && v->mouse_x >= panel.x && v->mouse_y >= panel.y && v->mouse_x < panel.x + panel.w &&
        v->mouse_y < panel.y + panel.h)
        return -1; /* the tooltip under the pointer may say "not scanned yet" no more */
    const rs_snap *sn = rs_view_snap(v);
    const int Tx = sn->w;
    const long long written = sn->written_pixels;
    int cx, cy, n = 0;
    rs_snap_current(sn, &cx, &cy);
    /* The cells written or unwritten since, and the hatching over the rest
     * of their row, which starts at the first unscanned cell: the rest of
     * one row, or every row from the first that changed down. */
    if (written != written0) {
        const long long lo = written < written0 ? written : written0;
        const int fy0 = (int)(written0 / Tx), fy1 = (int)(written / Tx), fy = (int)(lo / Tx);
        const double x0 = fy0 == fy1 ? pic.x + (double)(lo % Tx) * s - 1 : in.x;
        const double y1 = fy0 == fy1 ? pic.y + (fy + 1) * s + 1 : in.y + in.h;
        out[n++] = (rs_rect){x0, pic.y + fy * s - 1, in.x + in.w - x0, y1 - (pic.y + fy * s - 1)};
    }
    if (cx != cx0 || cy != cy0) {
        if (cx0 >= 0)
            out[n++] = marker_box(pic, s, cx0, cy0);
        if (cx >= 0)
            out[n++] = marker_box(pic, s, cx, cy);
    }
    /* Only what lies inside the picture's clip is ever drawn. */
    for (int i = 0; i < n; i++) {
        const double x0 = fmax(out[i].x, in.x), y0 = fmax(out[i].y, in.y);
        const double x1 = fmin(out[i].x + out[i].w, in.x + in.w), y1 = fmin(out[i].y + out[i].h, in.y + in.h);
        out[i] = (rs_rect){x0, y0, fmax(0, x1 - x0), fmax(0, y1 - y0)};
    }
    return n;
}
