/*
 * diff_map.c — draw: the difference map of two readings (diff_map.h).
 *
 * The picture under the marks is faded to a pale grey, so that the marks'
 * colours, and not the scene's, are what the eye reads; each kind has its
 * own Okabe-Ito colour, and the legend names them with their counts.
 */
#include "draw/diff_map.h"

#include <math.h>
#include <stdio.h>

#include "base/i18n.h"
#include "draw/file.h"
#include "draw/text.h"
#include "draw/theme.h"

#define INK_RGB 0x222222u
#define PAGE_RGB 0xFFFFFFu
#define PICTURE_W 640.0 /* the picture's width on the page, in pixels, unless it is wider */
#define CELL_MAX 40     /* the most pixels of the page a pixel of the scene takes */

/* The kinds in the order the map shows them, with the legend's words. */
static const struct {
    unsigned bit;
    uint32_t rgb;
    const char *name;
} kinds[] = {
    {RS_CMP_HIT, RS_DIFF_HIT_RGB, N_("hit against miss")},
    {RS_CMP_OBJECT, RS_DIFF_OBJECT_RGB, N_("another object")},
    {RS_CMP_COLOUR, RS_DIFF_COLOUR_RGB, N_("the colour alone")},
    {RS_CMP_POINT, RS_DIFF_POINT_RGB, N_("the hit point alone")},
};
#define NKINDS (int)(sizeof kinds / sizeof kinds[0])

uint32_t rs_diff_map_rgb(unsigned k)
{
    for (int i = 0; i < NKINDS; i++)
        if (k & kinds[i].bit)
            return kinds[i].rgb;
    return 0xFFFFFFFFu;
}

void rs_diff_map_marks(cairo_t *cr, const rs_cmp *d, unsigned mask, double x, double y, double cell,
                       double alpha)
{
    for (int i = 0; i < NKINDS; i++) { /* one fill per colour */
        int any = 0;
        for (int py = 0; py < d->Ty; py++)
            for (int px = 0; px < d->Tx; px++)
                if (rs_diff_map_rgb(rs_cmp_at(d, px, py) & mask) == kinds[i].rgb) {
                    cairo_rectangle(cr, x + px * cell, y + py * cell, cell, cell);
                    any = 1;
                }
        if (any) {
            rs_theme_rgba(cr, kinds[i].rgb, alpha);
            cairo_fill(cr);
        }
    }
}

void rs_diff_map_outline(cairo_t *cr, const rs_cmp *d, unsigned mask, double x, double y,
                         double cell, uint32_t rgb, double lw)
{
    for (int py = 0; py < d->Ty; py++)
        for (int px = 0; px < d->Tx; px++)
            if (rs_cmp_at(d, px, py) & mask)
                cairo_rectangle(cr, x + px * cell + lw / 2, y + py * cell + lw / 2, cell - lw,
                                cell - lw);
    rs_theme_rgb(cr, rgb);
    cairo_set_line_width(cr, lw);
    cairo_stroke(cr);
}

double rs_diff_map_legend_height(double em) { return NKINDS * 1.5 * em; }

/* The count of pixels of each kind as the legend says it: those that show
 * that colour, so that the counts add up to the pixels marked. */
static long long shown(const rs_cmp *d, uint32_t rgb)
{
    long long n = 0;
    for (int y = 0; y < d->Ty; y++)
        for (int x = 0; x < d->Tx; x++)
            n += rs_diff_map_rgb(rs_cmp_at(d, x, y)) == rgb;
    return n;
}

void rs_diff_map_legend(cairo_t *cr, const rs_cmp *d, double x, double y, double em)
{
    for (int i = 0; i < NKINDS; i++) {
        const double row = y + i * 1.5 * em;
        cairo_rectangle(cr, x, row + 0.15 * em, em, em);
        rs_theme_rgb(cr, kinds[i].rgb);
        cairo_fill(cr);
        char line[256], name[160];
        rs_text_escape(_(kinds[i].name), name, sizeof name);
        snprintf(line, sizeof line, "%s: %lld", name, shown(d, kinds[i].rgb));
        rs_text(cr, RS_FONT_SANS, em, x + 1.5 * em, row, 0, INK_RGB, line);
    }
}

/* The left's picture, faded: its grey level pulled three quarters of the
 * way to white, so that no scene colour looks like a mark. */
static void faded(cairo_t *cr, const uint32_t *px, int Tx, int Ty, double x, double y, double cell)
{
    for (int py = 0; py < Ty; py++)
        for (int qx = 0; qx < Tx; qx++) {
            const uint32_t c = px[(size_t)py * (size_t)Tx + (size_t)qx];
            const double g = (0.299 * (c >> 16 & 255) + 0.587 * (c >> 8 & 255) + 0.114 * (c & 255)) / 255;
            const double v = 0.75 + 0.25 * g;
            cairo_set_source_rgb(cr, v, v, v);
            cairo_rectangle(cr, x + qx * cell, y + py * cell, cell, cell);
            cairo_fill(cr);
        }
}

/* Side i's title as markup: "left: double, none, direct, stable". */
static void title_line(const rs_diff_map *m, int i, char *buf, size_t n)
{
    static const char *const side[2] = {N_("left: %s"), N_("right: %s")};
    char t[400];
    rs_text_escape(m->title[i], t, sizeof t);
    snprintf(buf, n, _(side[i]), t);
}

/* The page: the two titles, the picture with its marks, the legend. */
static void draw(cairo_t *cr, const rs_diff_map *m, double W, double cell, double em)
{
    const rs_cmp *d = m->diff;
    const double pad = em;
    rs_theme_rgb(cr, PAGE_RGB);
    cairo_paint(cr);
    char line[600];
    for (int i = 0; i < 2; i++) {
        title_line(m, i, line, sizeof line);
        rs_text(cr, RS_FONT_SANS, em, pad, pad + i * 1.4 * em, 0, INK_RGB, line);
    }
    const double top = round(pad + 3.2 * em), left = round((W - d->Tx * cell) / 2);
    faded(cr, m->px, d->Tx, d->Ty, left, top, cell);
    rs_diff_map_marks(cr, d, RS_CMP_ANY, left, top, cell, 1);
    const double below = top + d->Ty * cell + pad;
    snprintf(line, sizeof line, rs_ntr("%lld of %lld pixels differ", "%lld of %lld pixels differ",
                                       (unsigned long long)d->differ),
             d->differ, (long long)d->Tx * d->Ty);
    rs_text(cr, RS_FONT_SANS, em, pad, below, 0, INK_RGB, line);
    rs_diff_map_legend(cr, d, pad, below + 1.6 * em, em);
}

rs_status rs_diff_map_write(const rs_diff_map *map, const char *path, int force, rs_error *e)
{
    const rs_cmp *d = map->diff;
    int cell = (int)(PICTURE_W / (d->Tx > 0 ? d->Tx : 1));
    cell = cell < 1 ? 1 : cell > CELL_MAX ? CELL_MAX : cell;
    const double em = 16;
    double W = fmax(d->Tx * cell + 2 * em, 36 * em);
    {   /* as wide as the longer title too, measured on a scratch surface */
        cairo_surface_t *scratch = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
        cairo_t *m = cairo_create(scratch);
        rs_text_unhinted(m);
        for (int i = 0; i < 2; i++) {
            char line[600];
            double tw, th;
            title_line(map, i, line, sizeof line);
            PangoLayout *l = rs_text_layout(m, RS_FONT_SANS, em, line, 1);
            if (l) {
                rs_text_extent(l, &tw, &th);
                W = fmax(W, tw + 2 * em);
            }
        }
        cairo_destroy(m);
        cairo_surface_destroy(scratch);
    }
    /* as draw() lays it out: the titles, the picture, the count, the legend */
    const int H = (int)ceil(round(em + 3.2 * em) + d->Ty * cell + em + 1.6 * em +
                            rs_diff_map_legend_height(em) + em);
    rs_file f;
    rs_status st = rs_file_open(&f, path, force, e);
    if (st != RS_OK)
        return st;
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)ceil(W), H);
    cairo_t *cr = cairo_create(s);
    rs_text_unhinted(cr);
    draw(cr, map, W, cell, em);
    cairo_status_t cs = cairo_status(cr);
    cairo_destroy(cr);
    if (cs == CAIRO_STATUS_SUCCESS)
        cs = cairo_surface_write_to_png_stream(s, rs_file_write, &f);
    cairo_surface_destroy(s);
    st = rs_file_finish(&f, cs, e);
    return st == RS_OK ? rs_file_commit(&f, e) : st;
}
