/*
 * test_accuracy_views.c — tests/draw: the error view (panel_error.c) and the
 * two precisions side by side (panel_compare.c).
 *
 * The 16 × 12 lecture scene's stepper (draw/fixture.h) with a made-up error
 * map: the colour of a cell is its error's decade on the viridis scale
 * between the smallest and the largest decade of the frame, vermillion
 * #D55E00 where the object differs, grey where both miss; the legend takes
 * room below the picture. Numbers side by side: the digits two printed
 * numbers share.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "draw/fixture.h"
#include "draw/layout.h"

#define TX 16
#define TY 12

static fixture f;
static rs_pixel_error map[TX * TY];
static const rs_rect panel = {0, 0, 640, 480};

/* Every pixel a hit with error 1e-7, but (3, 2) at 1e-4, (4, 2) different
 * and (5, 2) a miss on both sides. */
static void setup(void)
{
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    rs_stepper_seek(&f.st, f.st.total);
    for (int i = 0; i < TX * TY; i++)
        map[i] = (rs_pixel_error){0.01, 1e-7, RS_PIXEL_HIT};
    map[2 * TX + 3].hit_rel = 1e-4;
    map[2 * TX + 4] = (rs_pixel_error){2, 0, RS_PIXEL_DIFFERS};
    map[2 * TX + 5] = (rs_pixel_error){0, 0, RS_PIXEL_MISS};
}

static void teardown(void) { fixture_free(&f); }

TestSuite(accuracy_views, .init = setup, .fini = teardown);

Test(accuracy_views, range_spans_the_decades_of_the_hits)
{
    double lo, hi;
    rs_error_range(map, TX * TY, &lo, &hi);
    cr_expect_eq(lo, -7);
    cr_expect_eq(hi, -4);
    rs_pixel_error exact[2] = {{0, 0, RS_PIXEL_HIT}, {0, 0, RS_PIXEL_MISS}};
    rs_error_range(exact, 2, &lo, &hi); /* quad against itself: nothing to scale */
    cr_expect(lo == -17 && hi == -16, "got %g..%g", lo, hi);
}

Test(accuracy_views, colours_are_the_scale_ends_and_the_two_markers)
{
    f.view.theme = RS_THEME_DARK;
    rs_pixel_error e = {0, 1e-7, RS_PIXEL_HIT};
    cr_expect_eq(rs_error_rgb(&e, -7, -4, &f.view), 0x440154u, "viridis at 0");
    e.hit_rel = 1e-4;
    cr_expect_eq(rs_error_rgb(&e, -7, -4, &f.view), 0xFDE725u, "viridis at 1");
    e.hit_rel = 0; /* exact: the bottom of the scale */
    cr_expect_eq(rs_error_rgb(&e, -7, -4, &f.view), 0x440154u);
    e.state = RS_PIXEL_DIFFERS;
    cr_expect_eq(rs_error_rgb(&e, -7, -4, &f.view), 0xD55E00u);
    e.state = RS_PIXEL_MISS;
    cr_expect_eq(rs_error_rgb(&e, -7, -4, &f.view), 0x3A3A3Au);
}

/* The panel drawn with the map: each cell shows its error's colour, not
 * the picture's, and the legend moves the picture up. */
Test(accuracy_views, the_panel_shows_the_map_with_a_legend)
{
    rs_rect plain, pic;
    double s0, s;
    cr_assert(rs_image_place(&f.view, panel, &plain, &s0));
    f.view.error_view = 1;
    f.view.error_map = map;
    cr_assert(rs_image_place(&f.view, panel, &pic, &s));
    cr_expect_gt(rs_error_legend_height(panel, &f.view), 0);
    cr_expect_leq(pic.y + pic.h, panel.h - rs_error_legend_height(panel, &f.view) + 1e-9);
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 640, 480);
    cairo_t *cr = cairo_create(sf);
    rs_draw_image(cr, panel, &f.view);
    cairo_destroy(cr);
    const int cells[4][2] = {{3, 2}, {4, 2}, {5, 2}, {9, 9}};
    const uint32_t want[4] = {0xFDE725u, 0xD55E00u, 0x3A3A3Au, 0x440154u};
    for (int i = 0; i < 4; i++) {
        const int x = (int)(pic.x + (cells[i][0] + 0.5) * s), y = (int)(pic.y + (cells[i][1] + 0.5) * s);
        cr_expect_eq(surface_rgb(sf, x, y), want[i], "cell (%d, %d): #%06X, not #%06X", cells[i][0],
                     cells[i][1], surface_rgb(sf, x, y), want[i]);
    }
    cairo_surface_destroy(sf);
}

Test(accuracy_views, common_digits)
{
    cr_expect_eq(rs_compare_common("0.58495970435402590", "0.584959704354025803"), 17); /* to ...025 */
    cr_expect_eq(rs_compare_common("-3.76588583", "-3.7658867205040593"), 8); /* "-3.76588" */
    cr_expect_eq(rs_compare_common("0", "0"), 1);
    cr_expect_eq(rs_compare_common("", "1"), 0);
}

Test(accuracy_views, side_by_side_only_with_two_columns)
{
    rs_pixel_numbers a, b;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    cr_expect_eq(rs_compare_height(panel, &f.view), 0);
    f.view.compare[0] = &a;
    cr_expect_eq(rs_compare_height(panel, &f.view), 0, "one column is no comparison");
    f.view.compare[1] = &b;
    cr_expect_gt(rs_compare_height(panel, &f.view), 0);
}
