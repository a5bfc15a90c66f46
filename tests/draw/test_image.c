/*
 * test_image.c — tests/draw: the image panel (panel_image.c).
 *
 * The 16 × 12 lecture scene is rendered to the end, then the stepper is sent
 * back to just after pixel (14, 8) is written, so the pixel buffer still holds
 * the whole frame's colours: the panel must show them only where the loop has
 * been. Pixel (5, 5) is the sky-blue sphere, rs_color_pack(0.337, 0.706,
 * 0.914) = #56B4E9; row 10 is the ground, rs_color_pack(0.55, 0.55, 0.55) =
 * #8C8C8C.
 */
#include <criterion/criterion.h>

#include "core/debugger.h"
#include "draw/fixture.h"
#include "draw/layout.h"

static fixture f;
static cairo_surface_t *sf;
static const rs_rect panel = {0, 0, 640, 480};

static void draw(void)
{
    cairo_t *cr = cairo_create(sf);
    rs_draw_image(cr, panel, &f.view);
    cairo_destroy(cr);
}

static void setup(void)
{
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    rs_stepper_seek(&f.st, f.st.total);
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 14, 8));
    sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 640, 480);
    draw();
}

static void teardown(void)
{
    cairo_surface_destroy(sf);
    fixture_free(&f);
}

TestSuite(image, .init = setup, .fini = teardown);

/* The centre of cell (x, y) in panel coordinates. */
static void cell_centre(int x, int y, double *cx, double *cy)
{
    rs_rect pic;
    double s;
    cr_assert(rs_image_place(&f.view, panel, &pic, &s));
    *cx = pic.x + (x + 0.5) * s;
    *cy = pic.y + (y + 0.5) * s;
}

Test(image, cells_are_large_for_a_small_screen)
{
    rs_rect pic;
    double s;
    cr_assert(rs_image_place(&f.view, panel, &pic, &s));
    cr_expect_geq(s, 20, "a 16 × 12 screen in 640 × 480 gets big cells, got %g", s);
    cr_expect_eq(s, (double)(int)s, "cells are whole units so the grid is even");
    cr_expect(pic.x >= 0 && pic.y >= 0 && pic.x + pic.w <= 640 && pic.y + pic.h <= 480);
}

Test(image, written_cell_shows_its_pixel)
{
    double x, y;
    cr_assert_eq(f.st.image.px[5 * 16 + 5] & 0xffffff, 0x56B4E9u);
    cell_centre(5, 5, &x, &y);
    cr_expect_eq(surface_rgb(sf, (int)x, (int)y), 0x56B4E9u);
    cell_centre(0, 0, &x, &y);
    cr_expect_eq(surface_rgb(sf, (int)x, (int)y), f.st.image.px[0] & 0xffffff);
}

Test(image, unscanned_cell_hides_a_stale_colour)
{
    rs_rect pic;
    double s, x, y;
    cr_assert_eq(f.st.image.px[10 * 16 + 7] & 0xffffff, 0x8C8C8Cu, "the buffer still holds the ground");
    cr_assert(rs_image_place(&f.view, panel, &pic, &s));
    cell_centre(7, 10, &x, &y);
    rs_rect cell = {x - s * 0.4, y - s * 0.4, s * 0.8, s * 0.8};
    cr_expect_eq(surface_count(sf, cell, 0x8C8C8C), 0, "an unscanned cell must not show the colour");
    /* ... while a scanned ground cell does, over most of its area. */
    cell_centre(7, 8, &x, &y);
    rs_rect seen = {x - s * 0.4, y - s * 0.4, s * 0.8, s * 0.8};
    cr_expect_gt(surface_count(sf, seen, 0x8C8C8C), (long)(0.5 * seen.w * seen.h));
}

Test(image, current_pixel_is_outlined)
{
    rs_rect pic;
    double s;
    cr_assert(rs_image_place(&f.view, panel, &pic, &s));
    const uint32_t cur = rs_theme_get(RS_THEME_DARK)->role[RS_ROLE_CURRENT].rgb;
    double ey = pic.y + 8.5 * s;
    cr_expect(surface_has_near(sf, pic.x + 14 * s, ey, 2, cur), "left edge of (14, 8)");
    cr_expect(surface_has_near(sf, pic.x + 15 * s, ey, 2, cur), "right edge of (14, 8)");
    cr_expect(!surface_has_near(sf, pic.x + 5 * s, pic.y + 5.5 * s, 2, cur), "not around (5, 5)");
}

Test(image, light_theme_outlines_in_vermillion)
{
    f.view.theme = RS_THEME_LIGHT;
    draw();
    rs_rect pic;
    double s;
    cr_assert(rs_image_place(&f.view, panel, &pic, &s));
    cr_expect(surface_has_near(sf, pic.x + 14 * s, pic.y + 8.5 * s, 2, RS_OI_VERMILLION));
}

Test(image, pick_maps_points_to_pixels)
{
    double x, y;
    int px = -1, py = -1;
    cell_centre(3, 7, &x, &y);
    cr_expect(rs_pick_pixel(&f.view, panel, x, y, &px, &py));
    cr_expect_eq(px, 3);
    cr_expect_eq(py, 7);
    cell_centre(15, 11, &x, &y);
    cr_expect(rs_pick_pixel(&f.view, panel, x, y, &px, &py));
    cr_expect(px == 15 && py == 11);
    px = py = -7;
    cr_expect(!rs_pick_pixel(&f.view, panel, 1, 1, &px, &py), "the panel's corner is off the picture");
    cr_expect(px == -7 && py == -7, "x, y untouched on a miss");
}

Test(image, zoom_keeps_the_pixel_under_the_pointer)
{
    double x, y;
    int px, py;
    cell_centre(12, 3, &x, &y);
    rs_view_zoom_at(&f.view, panel, x, y, 4);
    cr_expect_eq(f.view.zoom, 4);
    cr_assert(rs_pick_pixel(&f.view, panel, x, y, &px, &py));
    cr_expect(px == 12 && py == 3, "got (%d, %d)", px, py);
    rs_rect pic;
    double s;
    cr_assert(rs_image_place(&f.view, panel, &pic, &s));
    cr_expect_gt(pic.w, 640, "zoomed in, the picture is wider than its panel");
    rs_view_zoom_at(&f.view, panel, x, y, 1.0 / 64);
    cr_expect_eq(f.view.zoom, RS_ZOOM_MIN, "zoom is clamped");
    cr_expect(f.view.pan_x < 0, "back at zoom 1 the picture is centred again");
}

Test(image, before_the_first_step_nothing_is_written)
{
    rs_stepper_seek(&f.st, 0);
    draw();
    double x, y;
    cell_centre(0, 0, &x, &y);
    rs_rect cell = {x - 8, y - 8, 16, 16};
    cr_expect_eq(surface_count(sf, cell, f.st.image.px[0] & 0xffffff), 0);
}

/* A pixel breakpoint is a vermillion dot in its cell, and only in its cell. */
Test(image, breakpoints_are_marked)
{
    rs_debugger d;
    rs_error e;
    cr_assert_eq(rs_debugger_init(&d, &f.scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    rs_action a = {.kind = RS_ACT_BREAK_PIXEL, .x = 9, .y = 10};
    cr_assert_eq(rs_debugger_apply(&d, &a), RS_OK);
    cr_assert(rs_debugger_breaks_at(&d, 9, 10));
    f.view.break_xy = &d.settings.pixel[0].x;
    f.view.nbreak = &d.settings.npixel;
    draw();
    rs_rect pic;
    double s;
    cr_assert(rs_image_place(&f.view, panel, &pic, &s));
    rs_rect cell = {pic.x + 9 * s, pic.y + 10 * s, s, s};
    rs_rect other = {pic.x + 8 * s, pic.y + 10 * s, s, s};
    cr_expect_gt(surface_count(sf, cell, RS_OI_VERMILLION), 10);
    cr_expect_eq(surface_count(sf, other, RS_OI_VERMILLION), 0);
    f.view.break_xy = f.view.nbreak = NULL;
    rs_debugger_free(&d);
}
