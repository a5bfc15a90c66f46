/*
 * test_schematic_clip.c — tests/draw: the schematic's shapes cut to the
 * guard box before cairo sees them (schematic_clip.c).
 *
 * The guard box is 0..100 × 0..100 (half its diagonal R = 70.7). Every
 * expected value is where the shape meets the box, worked out by hand from
 * the shape's equation; cairo reads back the path that was built.
 */
#include <math.h>

#include <criterion/criterion.h>

#include "draw/schematic_internal.h"

static rs_figure f;
static cairo_surface_t *surface;
static cairo_t *cr;

static void setup(void)
{
    f.guard = (rs_rect){0, 0, 100, 100};
    surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 100, 100);
    cr = cairo_create(surface);
}
static void teardown(void)
{
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
}

TestSuite(clip, .init = setup, .fini = teardown);

Test(clip, a_segment_from_the_largest_doubles_is_cut_at_the_box)
{
    /* the line y = 50 from x = −1e308 to 1e308 crosses the box from x = 0 to 100 */
    pt a = {-1e308, 50}, b = {1e308, 50};
    cr_assert(rs_sch_clip_segment(&f, &a, &b));
    cr_expect_float_eq(a.x, 0, 1e-9);
    cr_expect_float_eq(b.x, 100, 1e-9);
    cr_expect_float_eq(a.y, 50, 1e-9);
    cr_expect_float_eq(b.y, 50, 1e-9);
    /* the diagonal y = x through the origin enters at (0, 0) and leaves at (100, 100) */
    pt c = {-1e300, -1e300}, d = {1e300, 1e300};
    cr_assert(rs_sch_clip_segment(&f, &c, &d));
    cr_expect_float_eq(c.x, 0, 1e-9);
    cr_expect_float_eq(c.y, 0, 1e-9);
    cr_expect_float_eq(d.x, 100, 1e-9);
    cr_expect_float_eq(d.y, 100, 1e-9);
}

Test(clip, a_segment_outside_or_not_a_number_is_left_out)
{
    pt a = {200, 200}, b = {300, 500};
    cr_expect_not(rs_sch_clip_segment(&f, &a, &b), "wholly outside");
    pt c = {NAN, 0}, d = {50, 50};
    cr_expect_not(rs_sch_clip_segment(&f, &c, &d), "NaN");
    pt e = {-INFINITY, 50}, g = {50, 50};
    cr_expect_not(rs_sch_clip_segment(&f, &e, &g), "infinite");
}

Test(clip, a_polygon_reaching_far_out_is_cut_to_the_box)
{
    /* a triangle (50, 10), (50, 90), (1e308, 50): inside the box it spans
     * x 50..100 and, its edges nearly level, y 10..90 */
    const pt q[3] = {{50, 10}, {50, 90}, {1e308, 50}};
    rs_sch_polygon(cr, &f, q, 3);
    double x0, y0, x1, y1;
    cairo_path_extents(cr, &x0, &y0, &x1, &y1);
    cr_expect_float_eq(x0, 50, 1e-6);
    cr_expect_float_eq(x1, 100, 1e-6);
    cr_expect_float_eq(y0, 10, 1e-6);
    cr_expect_float_eq(y1, 90, 1e-6);
    cr_expect(cairo_in_fill(cr, 90, 50), "the triangle's inside is kept");
}

Test(clip, a_disc_covering_the_box_is_the_box)
{
    cr_expect_eq(rs_sch_disc(cr, &f, (pt){50, 50}, 1e308), RS_SCH_DISC_COVERS);
    double x0, y0, x1, y1;
    cairo_path_extents(cr, &x0, &y0, &x1, &y1);
    cr_expect(x0 == 0 && y0 == 0 && x1 == 100 && y1 == 100, "%g %g %g %g", x0, y0, x1, y1);
    cairo_new_path(cr);
    cr_expect_eq(rs_sch_disc(cr, &f, (pt){50, 50}, INFINITY), RS_SCH_DISC_COVERS);
}

Test(clip, a_huge_circle_across_the_box_is_its_arc)
{
    /* centre (50, 1e6 + 40), radius 1e6: the disc's top, y = 40 at x = 50,
     * sags by 50² / (2·1e6) = 0.00125 at the box's sides */
    cr_expect_eq(rs_sch_disc(cr, &f, (pt){50, 1e6 + 40}, 1e6), RS_SCH_DISC_ARC);
    cr_expect(cairo_in_fill(cr, 50, 41), "just inside the disc");
    cr_expect_not(cairo_in_fill(cr, 50, 39), "just outside it");
    cr_expect(cairo_in_fill(cr, 1, 99), "the box's lower corner is inside");
    cr_expect_not(cairo_in_fill(cr, 1, 39), "its upper corner is not");
    double x0, y0, x1, y1;
    cairo_path_extents(cr, &x0, &y0, &x1, &y1);
    cr_expect(x0 > -1000 && x1 < 1100 && y0 > -1000 && y1 < 1100, "bounded: %g %g %g %g", x0, y0, x1, y1);
}

Test(clip, small_discs_are_whole_and_far_ones_left_out)
{
    cr_expect_eq(rs_sch_disc(cr, &f, (pt){50, 50}, 10), RS_SCH_DISC_WHOLE);
    cr_expect_eq(rs_sch_disc(cr, &f, (pt){1e300, 50}, 10), RS_SCH_DISC_NONE);
    cr_expect_eq(rs_sch_disc(cr, &f, (pt){NAN, 50}, 10), RS_SCH_DISC_NONE);
    cr_expect_eq(rs_sch_disc(cr, &f, (pt){50, 50}, NAN), RS_SCH_DISC_NONE);
}
