/*
 * test_chart.c — tests/draw: the accuracy chart (chart.c, chart_place.c).
 * Its labels never overlap one another, a point, a leader line or the
 * legend, and all lie inside their plot; points whose dots overlap share
 * one block of labels; a block without a leader touches its dots. Each
 * panel draws every point at its own error: the ray panel tells Kahan from
 * incremental stepping where the hit panel cannot, a row that changes
 * pixels is drawn at its error on the pixels that agree, as a square, with
 * the count in its label; the page matches its reference image and its SVG.
 *
 * The points are the two tables of docs/accuracy.md as `raystep bench
 * --accuracy` measured them (the lecture's scene and scenes/far.scene: their
 * times, hit-point errors over the pixels that agree, ray errors and pixels
 * that differ), so the test lays out the very charts the documentation
 * shows, and a pile of 24 points on one spot, the worst crowd there can be.
 * Each chart is also written to build/test-logs/chart-NAME.png to be looked
 * at: chart-lecture.png and chart-far.png are docs/img/accuracy-lecture.png
 * and accuracy-far.png.
 *
 * The reference image tests/draw/ref/chart-far.png is the far scene's page;
 * a fresh drawing matches it when every channel is within 24 in all but
 * 0.2 % of the pixels and the mean channel difference is under 1 (text
 * edges differ a little between freetype versions). To regenerate it after
 * an intended change to the drawing, from the top of the tree:
 *     make build/tests/draw/test_chart
 *     RS_REGEN_REF=1 build/tests/draw/test_chart --filter 'chart/far_page_*'
 * then look at it before committing it.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cairo-svg.h>
#include <criterion/criterion.h>

#include "draw/chart.h"
#include "draw/compare.h"

#define REF_DIR "tests/draw/ref/"

static const rs_chart_point lecture[] = {
    /* label, median ms, hit max rel, ray max px, pixels that differ */
    {"float·dir·stable", 0.323, 4.56e-05, 7.2e-05, 0},
    {"float·dir·naive", 6.538, 4.56e-05, 7.2e-05, 0},
    {"float·inc·stable", 0.433, 0.00536, 0.00431, 0},
    {"float·inc·naive", 6.341, 0.00536, 0.00431, 0},
    {"float·kah·stable", 0.932, 8.19e-05, 6.21e-05, 0},
    {"float·kah·naive", 6.628, 8.19e-05, 6.21e-05, 0},
    {"double·dir·stable", 0.390, 1.42e-13, 1.2e-13, 0},
    {"double·dir·naive", 6.905, 1.42e-13, 1.2e-13, 0},
    {"double·inc·stable", 0.511, 7.78e-12, 5.42e-12, 0},
    {"double·inc·naive", 6.547, 7.78e-12, 5.42e-12, 0},
    {"double·kah·stable", 0.983, 4.49e-13, 1.06e-13, 0},
    {"double·kah·naive", 6.736, 4.49e-13, 1.06e-13, 0},
    {"long·dir·stable", 17.473, 1.06e-15, 4.52e-17, 0},
    {"long·dir·naive", 24.636, 1.06e-15, 4.52e-17, 0},
    {"long·inc·stable", 15.548, 3.57e-15, 3.29e-15, 0},
    {"long·inc·naive", 24.110, 3.57e-15, 3.29e-15, 0},
    {"long·kah·stable", 17.186, 1.16e-15, 3.69e-17, 0},
    {"long·kah·naive", 26.740, 1.16e-15, 3.69e-17, 0},
    {"quad·dir·stable", 181.412, 0, 0, 0},
    {"quad·dir·naive", 178.981, 3.53e-32, 0, 0},
    {"quad·inc·stable", 167.481, 8.4e-30, 4.83e-30, 0},
    {"quad·inc·naive", 166.377, 8.4e-30, 4.83e-30, 0},
    {"quad·kah·stable", 192.388, 3.73e-31, 8.04e-32, 0},
    {"quad·kah·naive", 190.939, 3.73e-31, 8.04e-32, 0},
};

static const rs_chart_point far[] = {
    /* label, median ms, hit max rel, ray max px, pixels that differ */
    {"float·dir·stable", 6.107, 0.0269, 9.57e-05, 26},
    {"float·dir·naive", 2.852, 0.0447, 9.57e-05, 779},
    {"float·inc·stable", 4.803, 0.0269, 0.00201, 26},
    {"float·inc·naive", 3.123, 0.0458, 0.00201, 784},
    {"float·kah·stable", 4.917, 0.0269, 9.37e-05, 26},
    {"float·kah·naive", 3.742, 0.0455, 9.37e-05, 779},
    {"double·dir·stable", 5.367, 3.57e-11, 1.71e-13, 0},
    {"double·dir·naive", 3.122, 1.26e-09, 1.71e-13, 0},
    {"double·inc·stable", 5.242, 3.57e-11, 1.35e-11, 0},
    {"double·inc·naive", 3.168, 1.03e-09, 1.35e-11, 0},
    {"double·kah·stable", 5.344, 3.57e-11, 1.7e-13, 0},
    {"double·kah·naive", 3.624, 1.26e-09, 1.7e-13, 0},
    {"long·dir·stable", 21.334, 5.84e-15, 1.55e-16, 0},
    {"long·dir·naive", 13.996, 4.01e-13, 1.55e-16, 0},
    {"long·inc·stable", 20.579, 5.84e-15, 4.92e-15, 0},
    {"long·inc·naive", 13.752, 3.62e-13, 4.92e-15, 0},
    {"long·kah·stable", 22.420, 5.84e-15, 1.54e-16, 0},
    {"long·kah·naive", 15.670, 4.01e-13, 1.54e-16, 0},
    {"quad·dir·stable", 442.350, 0, 0, 0},
    {"quad·dir·naive", 191.719, 1.5e-27, 0, 0},
    {"quad·inc·stable", 457.167, 2.15e-30, 3.78e-30, 0},
    {"quad·inc·naive", 170.944, 9.51e-28, 3.78e-30, 0},
    {"quad·kah·stable", 490.957, 0, 1.38e-31, 0},
    {"quad·kah·naive", 186.115, 1.5e-27, 1.38e-31, 0},
};

#define N(a) ((int)(sizeof(a) / sizeof((a)[0])))

static int inside(rs_chart_box outer, rs_chart_box b)
{
    return b.x >= outer.x && b.y >= outer.y && b.x + b.w <= outer.x + outer.w &&
           b.y + b.h <= outer.y + outer.h;
}

/* How far (x, y) is from box b: 0 inside it. */
static double distance(double x, double y, rs_chart_box b)
{
    const double dx = fmax(fmax(b.x - x, 0), x - (b.x + b.w)), dy = fmax(fmax(b.y - y, 0), y - (b.y + b.h));
    return hypot(dx, dy);
}

/* The page drawn onto an image, both panels' layouts in lay. */
static cairo_surface_t *draw(const rs_chart_point *p, int n, const char *scene, rs_chart_layout *lay)
{
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, RS_CHART_W, RS_CHART_H);
    cairo_t *cr = cairo_create(sf);
    rs_chart_accuracy(cr, p, n, scene, lay);
    cr_assert_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS);
    cairo_destroy(cr);
    cairo_surface_flush(sf);
    return sf;
}

/* The colour of the page's pixel (x, y), 0xRRGGBB. */
static uint32_t pixel(cairo_surface_t *sf, double x, double y)
{
    const unsigned char *px = cairo_image_surface_get_data(sf);
    const int stride = cairo_image_surface_get_stride(sf);
    return *(const uint32_t *)(const void *)(px + (int)y * stride + 4 * (int)x) & 0xffffff;
}

/* Checks every rule of the labels' placement on one panel. */
static void check_panel(cairo_surface_t *sf, const rs_chart_layout *lay, const rs_chart_point *p, int n,
                        const char *name)
{
    cr_assert_eq(lay->n, n);
    /* a dot's ink: its radius and half the hollow ring's 2-pixel stroke */
    const double ink = RS_CHART_DOT + 1;
    int leaders = 0;
    for (int g = 0; g < lay->ngroups; g++) {
        /* beside its dots (within 3 pixels of their reach), or away with a leader */
        const double d = distance(lay->gx[g], lay->gy[g], lay->block[g]);
        if (lay->leads[g]) {
            leaders++;
            cr_expect(d > lay->gr[g] + 3, "%s: group %d has a leader but its block is beside its dots", name, g);
            /* the leader, sampled every pixel or so, runs through no label and no other dot */
            const double *s = lay->lead[g];
            for (int k = 1; k < 400; k++) {
                const double t = k / 400.0, x = s[0] + t * (s[2] - s[0]), y = s[1] + t * (s[3] - s[1]);
                for (int j = 0; j < n; j++) {
                    cr_expect(distance(x, y, lay->label[j]) > 0, "%s: group %d's leader crosses the label of %s",
                              name, g, p[j].label);
                    cr_expect(lay->group[j] == g || hypot(x - lay->px[j], y - lay->py[j]) > RS_CHART_DOT,
                              "%s: group %d's leader crosses the point of %s", name, g, p[j].label);
                }
            }
        } else {
            cr_expect(d <= lay->gr[g] + 3, "%s: group %d's block is %g from its dots, with no leader", name, g, d);
        }
    }
    for (int i = 0; i < n; i++) {
        const rs_chart_box b = lay->label[i];
        cr_expect(inside(lay->plot, b), "%s: %s's label (%g, %g, %g × %g) leaves the plot", name, p[i].label,
                  b.x, b.y, b.w, b.h);
        cr_expect(!rs_chart_overlap(b, lay->legend), "%s: %s's label covers the legend", name, p[i].label);
        cr_expect(inside(lay->block[lay->group[i]], b), "%s: %s's label is not in its group's block", name,
                  p[i].label);
        /* a group holds exactly the points whose dots overlap one of its own */
        for (int j = 0; j < n; j++)
            if (hypot(lay->px[i] - lay->px[j], lay->py[i] - lay->py[j]) < 2 * RS_CHART_DOT)
                cr_expect_eq(lay->group[i], lay->group[j], "%s: %s and %s overlap but are labelled apart", name,
                             p[i].label, p[j].label);
        for (int j = 0; j < n; j++) {
            const rs_chart_box dot = {lay->px[j] - ink, lay->py[j] - ink, 2 * ink, 2 * ink};
            cr_expect(!rs_chart_overlap(b, dot), "%s: %s's label covers the point of %s", name, p[i].label,
                      p[j].label);
            if (j > i)
                cr_expect(!rs_chart_overlap(b, lay->label[j]), "%s: the labels of %s and %s overlap", name,
                          p[i].label, p[j].label);
        }
        /* the text is drawn where the layout says: dark pixels in the box */
        int dark = 0;
        for (int y = (int)ceil(b.y); y < (int)(b.y + b.h) && y < RS_CHART_H; y++)
            for (int x = (int)ceil(b.x); x < (int)(b.x + b.w) && x < RS_CHART_W; x++) {
                const uint32_t c = pixel(sf, x, y);
                dark += (c >> 16 & 0xff) < 100 && (c >> 8 & 0xff) < 100 && (c & 0xff) < 100;
            }
        cr_expect(dark > 20, "%s: %s's label box holds %d dark pixels: no text there", name, p[i].label, dark);
    }
    cr_log_info("%s: %d labels in %d blocks, %d with a leader line", name, n, lay->ngroups, leaders);
}

/* Draws the chart onto an image, writes it for a reader, and checks every
 * rule of the labels' placement on both panels. */
static void check(const rs_chart_point *p, int n, const char *scene, const char *name,
                  rs_chart_layout lay[RS_CHART_PANELS])
{
    cairo_surface_t *sf = draw(p, n, scene, lay);
    const char *dir = getenv("BUILD") ? getenv("BUILD") : "build";
    char path[256];
    snprintf(path, sizeof path, "%s/test-logs", dir);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/test-logs/chart-%s.png", dir, name);
    cairo_surface_write_to_png(sf, path);
    char panel[64];
    for (int a = 0; a < RS_CHART_PANELS; a++) {
        snprintf(panel, sizeof panel, "%s, %s panel", name, a == RS_CHART_HIT ? "hit" : "ray");
        check_panel(sf, &lay[a], p, n, panel);
    }
    /* the panels side by side, apart */
    cr_expect(!rs_chart_overlap(lay[RS_CHART_HIT].plot, lay[RS_CHART_RAY].plot));
    cr_expect_lt(lay[RS_CHART_HIT].plot.x, lay[RS_CHART_RAY].plot.x);
    cairo_surface_destroy(sf);
}

/* The index of the point labelled `label`. */
static int find(const rs_chart_point *p, int n, const char *label)
{
    for (int i = 0; i < n; i++)
        if (strcmp(p[i].label, label) == 0)
            return i;
    cr_assert_fail("no point %s", label);
    return -1;
}

/* 1 if point i is on the layout's front. */
static int fronted(const rs_chart_layout *lay, int i)
{
    for (int f = 0; f < lay->nfront; f++)
        if (lay->front[f] == i)
            return 1;
    return 0;
}

/* Where an error of e is drawn in the layout's plot: the rows from the top
 * line (10^e1, at y1) to the bottom one (10^e0, at y0) are shared evenly
 * by the decades. */
static double height(const rs_chart_layout *lay, double e)
{
    return lay->y1 + (lay->e1 - log10(e)) / (lay->e1 - lay->e0) * (lay->y0 - lay->y1);
}

static rs_chart_layout lay[RS_CHART_PANELS];

Test(chart, lecture_scene_labels_never_overlap) { check(lecture, N(lecture), "scenes/lecture.scene", "lecture", lay); }
Test(chart, far_scene_labels_never_overlap) { check(far, N(far), "scenes/far.scene", "far", lay); }

/* 24 points on one spot: one block of 24 lines in each panel. */
Test(chart, a_pile_of_points_spreads_its_labels)
{
    rs_chart_point pile[24];
    char names[24][24];
    for (int i = 0; i < 24; i++) {
        snprintf(names[i], sizeof names[i], "point %d", i);
        pile[i] = (rs_chart_point){names[i], 10, 1e-12, 1e-9, 0};
    }
    check(pile, 24, "24 points on one spot", "pile", lay);
    cr_expect_eq(lay[RS_CHART_HIT].ngroups, 1, "24 points on one spot make %d blocks", lay[RS_CHART_HIT].ngroups);
    cr_expect_eq(lay[RS_CHART_RAY].ngroups, 1, "24 points on one spot make %d blocks", lay[RS_CHART_RAY].ngroups);
}

/* Each error axis spans a decade below its smallest error that is not 0
 * up to 1, in steps of 4 decades when it spans more than 24: on the far
 * scene the smallest are quad's, 2.15e-30 of the scene's size (hit,
 * decade −30, so the axis starts at −31 rounded down to −32) and
 * 1.38e-31 px (ray, decade −31, from −32), the largest float's, 0.0458
 * and 0.00201 px, below 1: both axes run from 10⁻³² to 1. */
Test(chart, far_scene_axes_span_the_decades_of_their_points)
{
    cairo_surface_destroy(draw(far, N(far), "scenes/far.scene", lay));
    for (int a = 0; a < RS_CHART_PANELS; a++) {
        cr_expect_eq(lay[a].e0, -32, "panel %d starts at 1e%g", a, lay[a].e0);
        cr_expect_eq(lay[a].e1, 0, "panel %d ends at 1e%g", a, lay[a].e1);
    }
    /* quad·dir·stable, the reference itself, is 0 on both: the bottom line */
    const int q = find(far, N(far), "quad·dir·stable");
    for (int a = 0; a < RS_CHART_PANELS; a++)
        cr_expect_float_eq(lay[a].py[q], lay[a].y0, 1e-9);
    /* inside the frame, with room for a label's line beyond either line */
    for (int a = 0; a < RS_CHART_PANELS; a++)
        cr_expect(lay[a].y1 >= lay[a].plot.y + 16 && lay[a].y0 <= lay[a].plot.y + lay[a].plot.h - 16);
}

/* The time axis in one notation with the error axes: 0.001 to 100000 ms as
 * plain decimals (with the decimal comma in Portuguese), beyond them the power
 * of ten "10⁶", never printf's "1e+06" or "1e-04". */
Test(chart, time_ticks_write_powers_of_ten_as_the_error_axes_do)
{
    char b[64];
    const struct { int lt; rs_lang lang; const char *want; } t[] = {
        {-3, RS_LANG_EN, "0.001"}, {-3, RS_LANG_PT, "0,001"}, {-1, RS_LANG_PT, "0,1"},
        {0, RS_LANG_PT, "1"},      {5, RS_LANG_EN, "100000"}, {6, RS_LANG_EN, "10⁶"},
        {6, RS_LANG_PT, "10⁶"},    {-4, RS_LANG_PT, "10⁻⁴"},
    };
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
        rs_chart_time_tick(t[i].lt, t[i].lang, b, sizeof b);
        cr_expect_str_eq(b, t[i].want, "10^%d ms", t[i].lt);
    }
}

/* An error above 1 is drawn where it is, not cut at the frame: a hit
 * error of 30 scene sizes (the top line is then 10², the decade above it)
 * and a ray error of 1500 px (float's incremental stepping at a telephoto
 * angle reaches whole pixels: docs/accuracy.md), 10⁴ on top. The bottoms:
 * a decade below the smallest, 10⁻⁵ → 10⁻⁶ (8 decades in all: a line
 * every decade) and 10⁻⁶ px → 10⁻⁷, rounded down to 10⁻⁸ (11 decades: a
 * line every 2). */
Test(chart, an_error_above_one_raises_the_axis)
{
    const rs_chart_point p[] = {{"A", 1, 30, 1500, 0}, {"B", 10, 1e-5, 1e-6, 0}};
    cairo_surface_destroy(draw(p, 2, "two points", lay));
    const rs_chart_layout *hit = &lay[RS_CHART_HIT], *ray = &lay[RS_CHART_RAY];
    cr_expect_eq(hit->e1, 2);
    cr_expect_eq(hit->e0, -6);
    cr_expect_eq(ray->e1, 4);
    cr_expect_eq(ray->e0, -8);
    cr_expect_float_eq(hit->py[0], height(hit, 30), 1e-9);
    cr_expect_float_eq(ray->py[0], height(ray, 1500), 1e-9);
    cr_expect_gt(hit->py[0], hit->y1 + 0.5 * (hit->y0 - hit->y1) / 8, "30 is drawn on the top line");
}

/* On the far scene all three double·stable rows have the same hit-point
 * error, 3.57e-11 of the scene's size (the stable formulas' error on
 * coordinates of 10⁶ dwarfs the stepping's), so the hit panel draws them at
 * one height; the ray panel draws incremental's 1.35e-11 px two decades
 * above Kahan's 1.7e-13 px, log10(1.35e-11 / 1.7e-13) = 1.90 decades of
 * the plot's 32. */
Test(chart, far_scene_ray_panel_tells_kahan_from_incremental)
{
    cairo_surface_destroy(draw(far, N(far), "scenes/far.scene", lay));
    const int inc = find(far, N(far), "double·inc·stable"), kah = find(far, N(far), "double·kah·stable");
    const int dir = find(far, N(far), "double·dir·stable");
    const rs_chart_layout *hit = &lay[RS_CHART_HIT], *ray = &lay[RS_CHART_RAY];
    cr_expect_float_eq(hit->py[inc], hit->py[kah], 1e-9);
    cr_expect_float_eq(hit->py[dir], hit->py[kah], 1e-9);
    const double decade = (ray->y0 - ray->y1) / 32;
    cr_expect_float_eq(ray->py[kah] - ray->py[inc], 1.90 * decade, 0.01 * decade,
                       "Kahan %g px below incremental, not %g", ray->py[kah] - ray->py[inc], 1.90 * decade);
    cr_expect_float_eq(ray->py[inc], height(ray, 1.35e-11), 1e-9);
    cr_expect_float_eq(ray->py[kah], height(ray, 1.7e-13), 1e-9);
}

/* float's rows change pixels on the far scene (26 with the stable
 * formulas, 779 or 784 with the naive ones); each is drawn at its own
 * hit-point error over the pixels that agree, 0.0269 of the scene's size
 * for float·dir·stable, 1.57 decades below the top line (not pinned at 1),
 * and above double's 3.57e-11; it is a square in both panels, and its
 * label on the hit panel gives the count. double's rows change none: discs,
 * their labels bare. */
Test(chart, far_scene_rows_that_change_pixels_are_drawn_at_their_error_and_marked)
{
    cairo_surface_t *sf = draw(far, N(far), "scenes/far.scene", lay);
    const rs_chart_layout *hit = &lay[RS_CHART_HIT], *ray = &lay[RS_CHART_RAY];
    const int f = find(far, N(far), "float·dir·stable"), fn = find(far, N(far), "float·inc·naive");
    const int d = find(far, N(far), "double·dir·stable");
    const double decade = (hit->y0 - hit->y1) / 32;
    cr_expect_float_eq(hit->py[f] - hit->y1, -log10(0.0269) * decade, 1e-9);
    cr_expect_float_eq(hit->py[f] - hit->y1, 1.57 * decade, 0.01 * decade);
    cr_expect_lt(hit->py[f], hit->py[d], "float's hit error is drawn above double's");
    cr_expect_float_eq(hit->py[fn], height(hit, 0.0458), 1e-9);
    for (int i = 0; i < N(far); i++) {
        const int changes = far[i].differ > 0;
        cr_expect_eq(hit->square[i], changes, "%s", far[i].label);
        cr_expect_eq(ray->square[i], changes, "%s", far[i].label);
        cr_expect_eq(strstr(ray->text[i], "px") != NULL, 0, "%s: %s", far[i].label, ray->text[i]);
    }
    cr_expect_str_eq(hit->text[f], "float·dir·stable (26 px differ)");
    cr_expect_str_eq(hit->text[fn], "float·inc·naive (784 px differ)");
    cr_expect_str_eq(hit->text[d], "double·dir·stable");
    /* the square's corner is inked: float·dir·stable is off the front, a
     * hollow vermillion square, its edge RS_CHART_DOT from its centre */
    const uint32_t corner = pixel(sf, hit->px[f] + RS_CHART_DOT, hit->py[f] - RS_CHART_DOT);
    cr_expect((corner >> 16 & 0xff) > 150 && (corner & 0xff) < 100, "the square's corner is #%06x", corner);
    cairo_surface_destroy(sf);
}

/* A square's corner is inked, a disc's bounding square's corner is not: the
 * pixel that holds (x + 6, y − 6) has its centre 5.5 to 6.5 pixels off on
 * each axis, inside the square of half side RS_CHART_DOT = 7 and at least
 * 5.5·√2 = 7.8 from the centre, outside the disc of radius 7 and its half
 * pixel of antialiasing. A, which changes pixels, and B, which does not,
 * are both on the front (A faster, B more accurate), so both filled blue.
 * The upper right corners: the front's line runs from A down to the right
 * and into B from the upper left, clear of both. */
Test(chart, a_row_that_changes_pixels_is_a_square)
{
    const rs_chart_point p[] = {{"A", 1.5, 1e-3, 1e-3, 10}, {"B", 100, 1e-10, 1e-10, 0}};
    cairo_surface_t *sf = draw(p, 2, "two points", lay);
    const double c = 6;
    for (int a = 0; a < RS_CHART_PANELS; a++) {
        const rs_chart_layout *l = &lay[a];
        cr_expect(l->square[0] && !l->square[1]);
        cr_expect(fronted(l, 0) && fronted(l, 1));
        const uint32_t sq = pixel(sf, l->px[0] + c, l->py[0] - c), disc = pixel(sf, l->px[1] + c, l->py[1] - c);
        cr_expect((sq & 0xff) > 150 && (sq >> 16 & 0xff) < 60, "panel %d: the square's corner is #%06x", a, sq);
        cr_expect_eq(disc, 0xffffff, "panel %d: beside the disc #%06x", a, disc);
    }
    cairo_surface_destroy(sf);
}

/* On the hit panel fewer differing pixels are more accurate before a
 * smaller error is: C (3 ms, 5 px differ, 10⁻¹²) has the smallest error
 * but B (2 ms, none differ) is faster and draws every pixel right, so C is
 * off the front; A, the fastest, is on it. On the ray panel only the ray
 * error counts: C's 10⁻¹⁴ px, the smallest, puts it on the front. */
Test(chart, fewer_differing_pixels_come_first_on_the_hit_panels_front)
{
    const rs_chart_point p[] = {
        {"A", 1, 1e-10, 1e-6, 5}, {"B", 2, 1e-3, 1e-10, 0}, {"C", 3, 1e-12, 1e-14, 5}};
    cairo_surface_destroy(draw(p, 3, "three points", lay));
    cr_expect(fronted(&lay[RS_CHART_HIT], 0) && fronted(&lay[RS_CHART_HIT], 1));
    cr_expect(!fronted(&lay[RS_CHART_HIT], 2), "C is on the hit panel's front");
    for (int i = 0; i < 3; i++)
        cr_expect(fronted(&lay[RS_CHART_RAY], i), "%s is off the ray panel's front", p[i].label);
}

/* The far scene's page against its reference image (see the banner). */
Test(chart, far_page_matches_its_reference)
{
    cairo_surface_t *got = draw(far, N(far), "scenes/far.scene", lay);
    cmp_expect_reference(got, REF_DIR "chart-far.png", "build/test-chart-got.png");
    cairo_surface_destroy(got);
}

/* The same page as SVG lays its labels out as the image does, and
 * rasterised by rsvg-convert it is the image: every
 * channel within 48 in all but 3 % of the pixels, mean under 2 (the two
 * rasterisers place glyphs to a pixel and to a fraction of one: the text's
 * edges differ, nothing else). */
Test(chart, far_page_as_svg_matches_the_image)
{
    if (system("command -v rsvg-convert >/dev/null 2>&1") != 0)
        cr_skip_test("rsvg-convert (librsvg2-bin) is not installed");
    char dir[] = "/tmp/rs-chart-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    char svg[96], png[96], cmd[400];
    snprintf(svg, sizeof svg, "%s/chart.svg", dir);
    snprintf(png, sizeof png, "%s/chart.png", dir);
    cairo_surface_t *vs = cairo_svg_surface_create(svg, RS_CHART_W, RS_CHART_H);
    cairo_t *cr = cairo_create(vs);
    rs_chart_layout vlay[RS_CHART_PANELS];
    rs_chart_accuracy(cr, far, N(far), "scenes/far.scene", vlay);
    cr_expect_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS);
    cairo_destroy(cr);
    cairo_surface_finish(vs);
    cairo_surface_destroy(vs);
    snprintf(cmd, sizeof cmd, "rsvg-convert -w %d -h %d -b white -o '%s' '%s'", RS_CHART_W, RS_CHART_H, png, svg);
    cr_assert_eq(system(cmd), 0, "%s", cmd);
    cairo_surface_t *img = draw(far, N(far), "scenes/far.scene", lay);
    /* the same places for every label on both surfaces */
    for (int p = 0; p < RS_CHART_PANELS; p++)
        for (int i = 0; i < N(far); i++) {
            const rs_chart_box a = lay[p].label[i], b = vlay[p].label[i];
            cr_expect(fabs(a.x - b.x) < 0.5 && fabs(a.y - b.y) < 0.5 && fabs(a.w - b.w) < 0.5,
                      "%s's label at (%g, %g) on the image, (%g, %g) on the SVG page", far[i].label, a.x, a.y,
                      b.x, b.y);
        }
    cairo_surface_t *vec = cairo_image_surface_create_from_png(png);
    cr_assert_eq(cairo_surface_status(vec), CAIRO_STATUS_SUCCESS, "%s", png);
    const cmp_result r = cmp_surfaces(img, vec, 48);
    cr_expect(r.same_size, "%s is not %d × %d", png, RS_CHART_W, RS_CHART_H);
    cr_log_info("SVG against image: %ld pixels off by more than 48, mean %g", r.bad, r.mean);
    cr_expect_leq(r.bad, (long)RS_CHART_W * RS_CHART_H * 3 / 100, "%s: %ld pixels off by more than 48", png,
                  r.bad);
    cr_expect_lt(r.mean, 2.0, "%s: mean difference %g", png, r.mean);
    cairo_surface_destroy(vec);
    cairo_surface_destroy(img);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    cr_expect_eq(system(cmd), 0);
}
