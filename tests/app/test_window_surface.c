/*
 * test_window_surface.c — the window's own surface (app/window.c): with SDL's
 * dummy driver, whose window has as many pixels as units, a frame goes into
 * the window's surface with no renderer, and only the rectangles a frame
 * names are copied there; a new window surface gets the frame whole; a
 * screenshot is what the window's surface shows.
 *
 * Each frame paints known colours on the cairo surface, so what the window
 * must show is known without drawing anything else.
 */
#include <criterion/criterion.h>
#include <SDL.h>
#include <cairo.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "app/window.h"

#define W 320
#define H 200

static rs_window win;

static void setup(void)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    cr_assert_eq(SDL_Init(SDL_INIT_VIDEO), 0, "%s", SDL_GetError());
    rs_error e;
    cr_assert_eq(rs_window_open(&win, "test", W, H, &e), RS_OK, "%s", e.msg);
}

static void teardown(void)
{
    rs_window_close(&win);
    SDL_Quit();
}

TestSuite(window_surface, .init = setup, .fini = teardown, .timeout = 30);

/* Fills logical rectangle (x, y, w, h) of the frame begun on cr with rgb. */
static void fill(cairo_t *cr, double x, double y, double w, double h, uint32_t rgb)
{
    cairo_set_source_rgb(cr, (rgb >> 16 & 255) / 255.0, (rgb >> 8 & 255) / 255.0, (rgb & 255) / 255.0);
    cairo_rectangle(cr, x, y, w, h);
    cairo_fill(cr);
}

/* The 0xRRGGBB of pixel (x, y) of what the window shows. */
static uint32_t shown(int x, int y)
{
    SDL_Surface *s = SDL_GetWindowSurface(win.win);
    cr_assert_not_null(s);
    uint32_t px = 0;
    cr_assert_eq(SDL_ConvertPixels(1, 1, s->format->format,
                                   (const unsigned char *)s->pixels + (size_t)y * (size_t)s->pitch +
                                       (size_t)x * s->format->BytesPerPixel,
                                   s->pitch, SDL_PIXELFORMAT_ARGB8888, &px, 4),
                 0);
    return px & 0xFFFFFFu;
}

Test(window_surface, no_renderer_where_pixels_are_units)
{
    cr_assert_null(win.ren, "the dummy window has as many pixels as units: no renderer");
    cr_assert_not_null(rs_window_begin(&win));
    cr_assert_eq(win.px_w, W);
    cr_assert_eq(win.px_h, H);
}

Test(window_surface, only_the_rectangles_named_reach_the_window)
{
    rs_error e;
    cairo_t *cr = rs_window_begin(&win);
    fill(cr, 0, 0, W, H, 0x102030);
    cr_assert_eq(rs_window_end(&win, cr, NULL, &e), RS_OK);
    cr_assert_eq(shown(5, 5), 0x102030u);
    cr_assert_eq(shown(W - 1, H - 1), 0x102030u);

    /* Two squares painted; only the first is named as changed. */
    cr = rs_window_begin(&win);
    fill(cr, 10, 10, 20, 20, 0xE69F00);
    fill(cr, 200, 100, 20, 20, 0x56B4E9);
    const rs_rect first = {10, 10, 20, 20};
    cr_assert_eq(rs_window_end_rects(&win, cr, &first, 1, NULL, &e), RS_OK);
    cr_assert_eq(shown(10, 10), 0xE69F00u);
    cr_assert_eq(shown(29, 29), 0xE69F00u);
    cr_assert_eq(shown(30, 30), 0x102030u, "the window outside the rectangle is the frame before");
    cr_assert_eq(shown(205, 105), 0x102030u, "what was drawn but not named does not reach the window");

    /* Nothing named: nothing sent; then the second square named. */
    cr = rs_window_begin(&win);
    cr_assert_eq(rs_window_end_rects(&win, cr, NULL, 0, NULL, &e), RS_OK);
    cr_assert_eq(shown(205, 105), 0x102030u);
    cr = rs_window_begin(&win);
    const rs_rect second = {200, 100, 20, 20};
    cr_assert_eq(rs_window_end_rects(&win, cr, &second, 1, NULL, &e), RS_OK);
    cr_assert_eq(shown(205, 105), 0x56B4E9u);
    cr_assert_eq(shown(10, 10), 0xE69F00u);
}

Test(window_surface, a_new_window_surface_gets_the_frame_whole)
{
    rs_error e;
    cairo_t *cr = rs_window_begin(&win);
    fill(cr, 0, 0, W, H, 0x009E73);
    cr_assert_eq(rs_window_end(&win, cr, NULL, &e), RS_OK);
    /* SDL makes the window a new surface (a resize does it; so does asking
     * for it again once it is marked invalid, here by the same size). */
    SDL_SetWindowSize(win.win, W + 40, H);
    SDL_SetWindowSize(win.win, W, H);
    SDL_PumpEvents();
    cr = rs_window_begin(&win);
    cr_assert_eq(win.fresh, 1, "the size changed and came back: the surface was made anew");
    fill(cr, 0, 0, W, H, 0xCC79A7);
    const rs_rect corner = {0, 0, 10, 10};
    cr_assert_eq(rs_window_end_rects(&win, cr, &corner, 1, NULL, &e), RS_OK);
    cr_assert_eq(shown(W - 1, H - 1), 0xCC79A7u, "a new window surface holds no frame: all of it is sent");
}

Test(window_surface, a_screenshot_is_what_the_window_shows)
{
    rs_error e;
    cairo_t *cr = rs_window_begin(&win);
    fill(cr, 0, 0, W, H, 0x0072B2);
    cr_assert_eq(rs_window_end(&win, cr, NULL, &e), RS_OK);
    cr = rs_window_begin(&win);
    fill(cr, 0, 0, W / 2, H, 0xD55E00); /* drawn, not named: the window still shows blue there */
    char path[64];
    snprintf(path, sizeof path, "/tmp/rs-window-surface-%ld.png", (long)getpid());
    cr_assert_eq(rs_window_end_rects(&win, cr, NULL, 0, path, &e), RS_OK, "%s", e.msg);
    cairo_surface_t *png = cairo_image_surface_create_from_png(path);
    remove(path);
    cr_assert_eq(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
    cr_assert_eq(cairo_image_surface_get_width(png), W);
    cr_assert_eq(cairo_image_surface_get_height(png), H);
    const uint32_t *row = (const uint32_t *)(const void *)cairo_image_surface_get_data(png);
    cr_assert_eq(row[5] & 0xFFFFFFu, 0x0072B2u, "the screenshot is the window's, not the surface drawn on");
    cairo_surface_destroy(png);
}
