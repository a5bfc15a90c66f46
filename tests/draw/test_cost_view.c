/*
 * test_cost_view.c — tests/draw: the cost view (panel_cost.c) of the picture
 * panel and its PNG (render --cost-map).
 *
 * The 16 × 12 lecture scene's stepper (draw/fixture.h) with a made-up cost
 * map: every pixel 4 tests, but (3, 2) with 400, (4, 2) with 1 and (5, 2)
 * with none. The decades run from 10⁰ (the least count, 1) to 10³ (400
 * rounds up), so 1 is viridis' first colour #440154, 400 is log₁₀ 400 / 3 =
 * 0.867 of the way (between the table's 7th and 8th steps), a pixel of no
 * test is grey, and the legend takes room below the picture.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "draw/fixture.h"
#include "draw/layout.h"

#define TX 16
#define TY 12

static fixture f;
static uint32_t tests[TX * TY], boxes[TX * TY], rays[TX * TY];
static rs_cost_map map;
static const rs_rect panel = {0, 0, 640, 480};

static void setup(void)
{
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    rs_stepper_seek(&f.st, f.st.total);
    for (int i = 0; i < TX * TY; i++) {
        tests[i] = 4;
        rays[i] = 1;
    }
    tests[2 * TX + 3] = 400;
    tests[2 * TX + 4] = 1;
    tests[2 * TX + 5] = 0;
    map = (rs_cost_map){.Tx = TX, .Ty = TY, .N = 4, .samples = 1, .tests = tests, .boxes = boxes, .rays = rays};
    map.tests_total = 4 * (TX * TY - 3) + 400 + 1;
    map.rays_total.primary = TX * TY;
    map.lecture_primary = TX * TY;
    map.lecture_tests = 4 * TX * TY;
}

static void teardown(void) { fixture_free(&f); }

TestSuite(cost_view, .init = setup, .fini = teardown);

/* viridis between its steps i and i + 1 (matplotlib's table, as panel_error.c) at u. */
static uint32_t between(uint32_t a, uint32_t b, double u)
{
    uint32_t out = 0;
    for (int sh = 16; sh >= 0; sh -= 8) {
        const double ca = a >> sh & 255, cb = b >> sh & 255;
        out |= (uint32_t)lround(ca + (cb - ca) * u) << sh;
    }
    return out;
}

Test(cost_view, the_range_spans_the_decades_of_the_counts)
{
    double lo, hi;
    rs_cost_range(&map, &lo, &hi);
    cr_expect(lo == 0 && hi == 3, "got %g..%g", lo, hi);
    uint32_t none[2] = {0, 0};
    rs_cost_map empty = {.Tx = 2, .Ty = 1, .tests = none};
    rs_cost_range(&empty, &lo, &hi);
    cr_expect(lo == 0 && hi == 1, "nothing tested: one decade, got %g..%g", lo, hi);
}

Test(cost_view, colours_are_the_scale_and_the_grey_of_no_test)
{
    f.view.theme = RS_THEME_DARK;
    cr_expect_eq(rs_cost_rgb(1, 0, 3, &f.view), 0x440154u, "viridis at 0");
    cr_expect_eq(rs_cost_rgb(1000, 0, 3, &f.view), 0xFDE725u, "viridis at 1");
    /* log₁₀ 400 / 3 = 0.8673: ·8 = 6.938, between steps 6 and 7 */
    const double t = log10(400.0) / 3 * 8;
    cr_expect_eq(rs_cost_rgb(400, 0, 3, &f.view), between(0x35B779, 0x6DCD59, t - 6));
    cr_expect_eq(rs_cost_rgb(0, 0, 3, &f.view), 0x3A3A3Au);
}

/* The panel drawn with the map: each cell shows its count's colour, not
 * the picture's, and the legend moves the picture up. */
Test(cost_view, the_panel_shows_the_map_with_a_legend)
{
    rs_rect pic;
    double s;
    f.view.cost_view = 1;
    f.view.cost_map = &map;
    cr_assert(rs_image_place(&f.view, panel, &pic, &s));
    const double h = rs_cost_legend_height(panel, &f.view);
    cr_expect_gt(h, 0);
    cr_expect_leq(pic.y + pic.h, panel.h - h + 1e-9);
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 640, 480);
    cairo_t *cr = cairo_create(sf);
    rs_draw_image(cr, panel, &f.view);
    cairo_destroy(cr);
    const int cells[4][2] = {{3, 2}, {4, 2}, {5, 2}, {9, 9}};
    const double t4 = log10(4.0) / 3 * 8; /* 4 tests: 1.605, between steps 1 and 2 */
    const uint32_t want[4] = {rs_cost_rgb(400, 0, 3, &f.view), 0x440154u, 0x3A3A3Au,
                              between(0x482878, 0x3E4A89, t4 - 1)};
    for (int i = 0; i < 4; i++) {
        const int x = (int)(pic.x + (cells[i][0] + 0.5) * s), y = (int)(pic.y + (cells[i][1] + 0.5) * s);
        cr_expect_eq(surface_rgb(sf, x, y), want[i], "cell (%d, %d): #%06X, not #%06X", cells[i][0],
                     cells[i][1], surface_rgb(sf, x, y), want[i]);
    }
    cairo_surface_destroy(sf);
}

/* render --cost-map's file: the 16 × 12 map made 640 wide (blocks of 40),
 * the legend under it; a pixel's block in its count's colour. */
Test(cost_view, the_png_is_the_map_in_blocks_above_its_legend)
{
    char path[] = "/tmp/rs-cost-view-XXXXXX";
    const int fd = mkstemp(path);
    cr_assert_geq(fd, 0);
    close(fd);
    rs_error e;
    cr_assert_eq(rs_cost_map_write(&map, RS_LANG_EN, path, 1, &e), RS_OK, "%s", e.msg);
    cairo_surface_t *sf = cairo_image_surface_create_from_png(path);
    remove(path);
    cr_assert_eq(cairo_surface_status(sf), CAIRO_STATUS_SUCCESS);
    cr_expect_eq(cairo_image_surface_get_width(sf), 640);
    cr_expect_gt(cairo_image_surface_get_height(sf), 480, "the legend under the map");
    cr_expect_eq(surface_rgb(sf, 4 * 40 + 20, 2 * 40 + 20), 0x440154u, "pixel (4, 2): 1 test");
    cr_expect_eq(surface_rgb(sf, 5 * 40 + 1, 2 * 40 + 1), 0xC8C8C8u, "pixel (5, 2): none, light grey");
    cairo_surface_destroy(sf);
}
