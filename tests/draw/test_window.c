/*
 * test_window.c — tests/draw: the whole window against reference images,
 * and the same drawing on PDF and SVG pages (layout.c and every panel).
 *
 * The state drawn: the 16 × 12 lecture scene, fixed reading, with pixel
 * (14, 8) built, tested against all four objects and chosen (the ground),
 * about to be written; no pointer, no frame time.
 *
 * References: tests/draw/ref/window-16x12-dark.png and -light.png, 1280 × 720.
 * A rendering matches when every channel is within 24 of the reference in all
 * but 0.2 % of the pixels (glyph edges vary a little with freetype and pango
 * versions) and the mean channel difference is under 1. To regenerate them
 * after an intended change, from the top of the tree:
 *     make build/tests/draw/test_window
 *     RS_REGEN_REF=1 build/tests/draw/test_window --filter 'window/reference_*'
 * and look at the new images before committing them.
 *
 * Vector pages are rasterised at 72 dpi (one point per pixel) and compared
 * with the image rendering more loosely, since the rasterisers differ in
 * antialiasing and hinting: mean channel difference under 6, and 95 % of the
 * pixels within 48.
 */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <criterion/criterion.h>

#include "draw/compare.h"
#include "draw/fixture.h"

#define W 1280
#define H 720
#define REF_DIR "tests/draw/ref/"

static fixture f;

static void setup(void)
{
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    rs_stepper_seek(&f.st, (8 * 16 + 14) * 7 + 6);
    cr_assert_eq(f.st.phase, RS_PHASE_WRITE);
}

static void teardown(void) { fixture_free(&f); }

TestSuite(window, .init = setup, .fini = teardown, .timeout = 60);

static cairo_surface_t *render(rs_theme_id theme)
{
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(sf);
    f.view.theme = theme;
    rs_draw_window(cr, W, H, &f.view);
    cr_expect_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS);
    cairo_destroy(cr);
    return sf;
}

static void against_reference(rs_theme_id theme, const char *name)
{
    cairo_surface_t *got = render(theme);
    cmp_expect_reference(got, name, "build/test-window-got.png");
    cairo_surface_destroy(got);
}

Test(window, reference_dark) { against_reference(RS_THEME_DARK, REF_DIR "window-16x12-dark.png"); }
Test(window, reference_light) { against_reference(RS_THEME_LIGHT, REF_DIR "window-16x12-light.png"); }

/* The overlay covers the panels and lists the keys: most of the window
 * changes, the status bar stays readable beneath the wash. */
Test(window, help_overlay_changes_the_picture)
{
    cairo_surface_t *plain = render(RS_THEME_DARK);
    f.view.show_help = 1;
    cairo_surface_t *help = render(RS_THEME_DARK);
    cmp_result r = cmp_surfaces(plain, help, 4);
    cr_expect_gt(r.bad, W * H / 3, "the overlay covers most of the window");
    cairo_surface_destroy(plain);
    cairo_surface_destroy(help);
}

/* Runs a shell command; returns its exit status. */
static int run(const char *cmd) { return system(cmd); }

static int have(const char *tool)
{
    char cmd[128];
    snprintf(cmd, sizeof cmd, "command -v %s >/dev/null 2>&1", tool);
    return run(cmd) == 0;
}

static void against_raster(const char *png)
{
    cairo_surface_t *img = render(RS_THEME_DARK);
    cairo_surface_t *vec = cairo_image_surface_create_from_png(png);
    cr_assert_eq(cairo_surface_status(vec), CAIRO_STATUS_SUCCESS, "%s", png);
    cmp_result r = cmp_surfaces(img, vec, 48);
    cr_expect(r.same_size, "%s is %d × %d", png, cairo_image_surface_get_width(vec),
              cairo_image_surface_get_height(vec));
    cr_expect_lt(r.mean, 6.0, "%s: mean difference %g", png, r.mean);
    cr_expect_leq(r.bad, W * H * 5 / 100, "%s: %ld pixels off by more than 48", png, r.bad);
    cairo_surface_destroy(vec);
    cairo_surface_destroy(img);
}

/* Draws the whole window onto a vector surface, finishes the file and takes
 * the surface: the same drawing code as the window's, on a page. */
static void draw_page(cairo_surface_t *sf)
{
    cairo_t *cr = cairo_create(sf);
    rs_draw_window(cr, W, H, &f.view);
    cr_expect_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS);
    cairo_destroy(cr);
    cairo_surface_finish(sf);
    cr_expect_eq(cairo_surface_status(sf), CAIRO_STATUS_SUCCESS);
    cairo_surface_destroy(sf);
}

Test(window, pdf_page_matches_the_image)
{
    if (!have("pdftoppm"))
        cr_skip_test("pdftoppm (poppler-utils) is not installed");
    char dir[] = "/tmp/rs-draw-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    char pdf[96], png[96], cmd[320];
    snprintf(pdf, sizeof pdf, "%s/window.pdf", dir);
    snprintf(png, sizeof png, "%s/window", dir);
    f.view.theme = RS_THEME_DARK;
    draw_page(cairo_pdf_surface_create(pdf, W, H));
    snprintf(cmd, sizeof cmd, "pdftoppm -r 72 -png -singlefile '%s' '%s'", pdf, png);
    cr_assert_eq(run(cmd), 0, "%s", cmd);
    snprintf(png, sizeof png, "%s/window.png", dir);
    against_raster(png);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    run(cmd);
}

Test(window, svg_page_matches_the_image)
{
    if (!have("rsvg-convert"))
        cr_skip_test("rsvg-convert (librsvg2-bin) is not installed");
    char dir[] = "/tmp/rs-draw-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    char svg[96], png[96], cmd[320];
    snprintf(svg, sizeof svg, "%s/window.svg", dir);
    snprintf(png, sizeof png, "%s/window.png", dir);
    draw_page(cairo_svg_surface_create(svg, W, H));
    snprintf(cmd, sizeof cmd, "rsvg-convert -w %d -h %d -o '%s' '%s'", W, H, png, svg);
    cr_assert_eq(run(cmd), 0, "%s", cmd);
    against_raster(png);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    run(cmd);
}
