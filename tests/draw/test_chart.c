/*
 * test_chart.c — tests/draw: the accuracy chart's labels (chart.c) never
 * overlap one another, a point, a leader line or the legend, and all lie
 * inside the plot; points whose dots overlap share one block of labels;
 * a block without a leader touches its dots.
 *
 * Layer: tests (Criterion). Depends on draw, cairo.
 *
 * The points are the two tables of docs/accuracy.md as `raystep bench
 * --accuracy` measured them (the lecture's scene and scenes/far.scene: their
 * times and hit-point errors, 1 where a pixel changed object), so the test
 * lays out the very charts the documentation shows, and a pile of 24 points
 * on one spot, the worst crowd there can be. Each chart is also written to
 * build/test-logs/chart-NAME.png to be looked at: chart-lecture.png and
 * chart-far.png are docs/img/accuracy-lecture.png and accuracy-far.png.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <criterion/criterion.h>

#include "draw/chart.h"

static const rs_chart_point lecture[] = {
    {"float·dir·stable", 0.323, 4.56e-05},   {"float·dir·naive", 6.538, 4.56e-05},
    {"float·inc·stable", 0.433, 0.00536},    {"float·inc·naive", 6.341, 0.00536},
    {"float·kah·stable", 0.932, 8.19e-05},   {"float·kah·naive", 6.628, 8.19e-05},
    {"double·dir·stable", 0.390, 1.42e-13},  {"double·dir·naive", 6.905, 1.42e-13},
    {"double·inc·stable", 0.511, 7.78e-12},  {"double·inc·naive", 6.547, 7.78e-12},
    {"double·kah·stable", 0.983, 4.49e-13},  {"double·kah·naive", 6.736, 4.49e-13},
    {"long·dir·stable", 17.473, 1.06e-15},   {"long·dir·naive", 24.636, 1.06e-15},
    {"long·inc·stable", 15.548, 3.57e-15},   {"long·inc·naive", 24.110, 3.57e-15},
    {"long·kah·stable", 17.186, 1.16e-15},   {"long·kah·naive", 26.740, 1.16e-15},
    {"quad·dir·stable", 181.412, 0},         {"quad·dir·naive", 178.981, 3.53e-32},
    {"quad·inc·stable", 167.481, 8.4e-30},   {"quad·inc·naive", 166.377, 8.4e-30},
    {"quad·kah·stable", 192.388, 3.73e-31},  {"quad·kah·naive", 190.939, 3.73e-31},
};

static const rs_chart_point far[] = {
    {"float·dir·stable", 6.107, 1},          {"float·dir·naive", 2.852, 1},
    {"float·inc·stable", 4.803, 1},          {"float·inc·naive", 3.123, 1},
    {"float·kah·stable", 4.917, 1},          {"float·kah·naive", 3.742, 1},
    {"double·dir·stable", 5.367, 3.57e-11},  {"double·dir·naive", 3.122, 1.26e-09},
    {"double·inc·stable", 5.242, 3.57e-11},  {"double·inc·naive", 3.168, 1.03e-09},
    {"double·kah·stable", 5.344, 3.57e-11},  {"double·kah·naive", 3.624, 1.26e-09},
    {"long·dir·stable", 21.334, 5.84e-15},   {"long·dir·naive", 13.996, 4.01e-13},
    {"long·inc·stable", 20.579, 5.84e-15},   {"long·inc·naive", 13.752, 3.62e-13},
    {"long·kah·stable", 22.420, 5.84e-15},   {"long·kah·naive", 15.670, 4.01e-13},
    {"quad·dir·stable", 442.350, 0},         {"quad·dir·naive", 191.719, 1.5e-27},
    {"quad·inc·stable", 457.167, 2.15e-30},  {"quad·inc·naive", 170.944, 9.51e-28},
    {"quad·kah·stable", 490.957, 0},         {"quad·kah·naive", 186.115, 1.5e-27},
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

/* Draws the chart onto an image, writes it for a reader, and checks every
 * rule of the labels' placement. */
static rs_chart_layout check(const rs_chart_point *p, int n, const char *scene, const char *name)
{
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, RS_CHART_W, RS_CHART_H);
    cairo_t *cr = cairo_create(sf);
    rs_chart_layout lay;
    rs_chart_accuracy(cr, p, n, scene, &lay);
    cr_assert_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS);
    cairo_destroy(cr);
    cairo_surface_flush(sf);
    const char *dir = getenv("BUILD") ? getenv("BUILD") : "build";
    char path[256];
    snprintf(path, sizeof path, "%s/test-logs", dir);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/test-logs/chart-%s.png", dir, name);
    cairo_surface_write_to_png(sf, path);

    cr_assert_eq(lay.n, n);
    /* a dot's ink: its radius and half the hollow ring's 1.5-pixel stroke */
    const double ink = RS_CHART_DOT + 0.75;
    int leaders = 0;
    for (int g = 0; g < lay.ngroups; g++) {
        /* beside its dots (within 3 pixels of their reach), or away with a leader */
        const double d = distance(lay.gx[g], lay.gy[g], lay.block[g]);
        if (lay.leads[g]) {
            leaders++;
            cr_expect(d > lay.gr[g] + 3, "%s: group %d has a leader but its block is beside its dots", name, g);
            /* the leader, sampled every pixel or so, runs through no label and no other dot */
            const double *s = lay.lead[g];
            for (int k = 1; k < 400; k++) {
                const double t = k / 400.0, x = s[0] + t * (s[2] - s[0]), y = s[1] + t * (s[3] - s[1]);
                for (int j = 0; j < n; j++) {
                    cr_expect(distance(x, y, lay.label[j]) > 0, "%s: group %d's leader crosses the label of %s",
                              name, g, p[j].label);
                    cr_expect(lay.group[j] == g || hypot(x - lay.px[j], y - lay.py[j]) > RS_CHART_DOT,
                              "%s: group %d's leader crosses the point of %s", name, g, p[j].label);
                }
            }
        } else {
            cr_expect(d <= lay.gr[g] + 3, "%s: group %d's block is %g from its dots, with no leader", name, g, d);
        }
    }
    for (int i = 0; i < n; i++) {
        const rs_chart_box b = lay.label[i];
        cr_expect(inside(lay.plot, b), "%s: %s's label (%g, %g, %g × %g) leaves the plot", name, p[i].label,
                  b.x, b.y, b.w, b.h);
        cr_expect(!rs_chart_overlap(b, lay.legend), "%s: %s's label covers the legend", name, p[i].label);
        cr_expect(inside(lay.block[lay.group[i]], b), "%s: %s's label is not in its group's block", name,
                  p[i].label);
        /* a group holds exactly the points whose dots overlap one of its own */
        for (int j = 0; j < n; j++)
            if (hypot(lay.px[i] - lay.px[j], lay.py[i] - lay.py[j]) < 2 * RS_CHART_DOT)
                cr_expect_eq(lay.group[i], lay.group[j], "%s: %s and %s overlap but are labelled apart", name,
                             p[i].label, p[j].label);
        for (int j = 0; j < n; j++) {
            const rs_chart_box dot = {lay.px[j] - ink, lay.py[j] - ink, 2 * ink, 2 * ink};
            cr_expect(!rs_chart_overlap(b, dot), "%s: %s's label covers the point of %s", name, p[i].label,
                      p[j].label);
            if (j > i)
                cr_expect(!rs_chart_overlap(b, lay.label[j]), "%s: the labels of %s and %s overlap", name,
                          p[i].label, p[j].label);
        }
        /* the text is drawn where the layout says: dark pixels in the box */
        const unsigned char *px = cairo_image_surface_get_data(sf);
        const int stride = cairo_image_surface_get_stride(sf);
        int dark = 0;
        for (int y = (int)ceil(b.y); y < (int)(b.y + b.h) && y < RS_CHART_H; y++)
            for (int x = (int)ceil(b.x); x < (int)(b.x + b.w) && x < RS_CHART_W; x++) {
                const uint32_t c = *(const uint32_t *)(px + y * stride + 4 * x);
                dark += (c >> 16 & 0xff) < 100 && (c >> 8 & 0xff) < 100 && (c & 0xff) < 100;
            }
        cr_expect(dark > 20, "%s: %s's label box holds %d dark pixels: no text there", name, p[i].label, dark);
    }
    cr_log_info("%s: %d labels in %d blocks, %d with a leader line", name, n, lay.ngroups, leaders);
    cairo_surface_destroy(sf);
    return lay;
}

Test(chart, lecture_scene_labels_never_overlap) { check(lecture, N(lecture), "scenes/lecture.scene", "lecture"); }
Test(chart, far_scene_labels_never_overlap) { check(far, N(far), "scenes/far.scene", "far"); }

/* 24 points on one spot: one block of 24 lines. */
Test(chart, a_pile_of_points_spreads_its_labels)
{
    rs_chart_point pile[24];
    char names[24][16];
    for (int i = 0; i < 24; i++) {
        snprintf(names[i], sizeof names[i], "point %d", i);
        pile[i] = (rs_chart_point){names[i], 10, 1e-12};
    }
    const rs_chart_layout lay = check(pile, 24, "24 points on one spot", "pile");
    cr_expect_eq(lay.ngroups, 1, "24 points on one spot make %d blocks", lay.ngroups);
}
