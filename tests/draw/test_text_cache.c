/*
 * test_text_cache.c — tests/draw: the layouts text.c keeps from frame to
 * frame change nothing that is drawn.
 *
 * A cairo_t keeps its layouts (rs_text_layout_set): a text asked for again in
 * the same font, size and setting is neither shaped nor laid out again, and
 * pango is asked to lay it out again only when the cairo_t's font options or
 * the linear part of its matrix changed. The unhinted measures of the
 * equations are kept for the process. One surface is drawn on through a
 * series of changes with the same cairo_t, so that every frame finds the
 * layouts of the frames before it; each frame must be, byte for byte, the
 * one a new surface and a new cairo_t (nothing kept) draw of the same view.
 * A layout kept past a change of what it depends on would show: text of
 * the old theme's size, language or scale, a line wrapped at an old width.
 */
#include <criterion/criterion.h>
#include <stdio.h>

#include "draw/compare.h"
#include "draw/fixture.h"
#include "draw/text.h"

#define W 1280
#define H 720

static fixture f, other; /* the view's scene, and another one */
static cairo_surface_t *kept;
static cairo_t *ck;

static void setup(void)
{
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    rs_stepper_seek(&f.st, f.st.total / 2 + 3); /* inside a pixel: every panel has text */
    kept = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    ck = cairo_create(kept);
}

static void teardown(void)
{
    cairo_destroy(ck);
    cairo_surface_destroy(kept);
    fixture_free(&f);
}

TestSuite(text_cache, .init = setup, .fini = teardown, .timeout = 60);

/* Draws the window of w × h units on cr, scaled by f.view.device_scale,
 * over black, with the text unhinted if asked. */
static void draw_on(cairo_t *cr, double w, double h, int unhinted)
{
    cairo_save(cr);
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_paint(cr);
    cairo_restore(cr);
    cairo_save(cr);
    const double s = f.view.device_scale > 0 ? f.view.device_scale : 1;
    cairo_scale(cr, s, s);
    if (unhinted)
        rs_text_unhinted(cr);
    rs_draw_window(cr, w, h, &f.view);
    cairo_restore(cr);
    if (unhinted) { /* back to the surface's own options for the frames after */
        cairo_font_options_t *o = cairo_font_options_create();
        cairo_set_font_options(cr, o);
        cairo_font_options_destroy(o);
    }
}

/* The frame of the view drawn on the kept cairo_t and on a new one: equal
 * in every byte. */
static void same(const char *what, double w, double h, int unhinted)
{
    draw_on(ck, w, h, unhinted);
    cairo_surface_t *fresh = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cf = cairo_create(fresh);
    draw_on(cf, w, h, unhinted);
    const cmp_result r = cmp_surfaces(kept, fresh, 0);
    cairo_destroy(cf);
    cairo_surface_destroy(fresh);
    cr_assert(r.same_size);
    cr_assert_eq(r.bad, 0, "%s: %ld pixels differ from a frame drawn with nothing kept (worst by %d)", what,
                 r.bad, r.worst);
}

Test(text_cache, a_kept_layout_draws_what_a_new_one_does)
{
    same("the first frame", W, H, 0);
    same("the same frame again, every layout kept", W, H, 0);
    f.view.theme = f.view.theme == RS_THEME_DARK ? RS_THEME_LIGHT : RS_THEME_DARK;
    same("the other theme", W, H, 0);
    f.view.lang = RS_LANG_PT;
    same("Portuguese", W, H, 0);
    f.view.font_scale = 1.5;
    same("the text half as large again", W, H, 0);
    f.view.font_scale = 1;
    same("the text back to its size", W, H, 0);
    same("a smaller window", 1000, 640, 0);
    f.view.maximized = RS_PANEL_EQUATIONS;
    same("the equations over the window: the same text wrapped wider", W, H, 0);
    f.view.maximized = RS_PANEL_CODE;
    same("the code over the window", W, H, 0);
    f.view.maximized = -1;
    same("the four panels again", W, H, 0);
    f.view.device_scale = 2; /* the same sizes in units: the texts of the frame before */
    same("twice the pixels a unit: another matrix", W, H, 0);
    f.view.device_scale = 1;
    same("back to one pixel a unit", W, H, 0);
    same("unhinted metrics: other font options", W, H, 1);
    same("hinted again", W, H, 0);
    rs_stepper_seek(&f.st, f.st.total / 2 + 40);
    same("a step later: other numbers", W, H, 0);
    f.view.lang = RS_LANG_EN;
    same("English again", W, H, 0);
    rs_error e;
    cr_assert_eq(rs_scene_load(&other.scene, "scenes/shapes.scene", &e), RS_OK);
    cr_assert_eq(rs_stepper_init(&other.st, &other.scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    rs_stepper_seek(&other.st, other.st.total / 3);
    const rs_view was = f.view;
    f.view.core = &other.st; /* other objects, other equations */
    same("another scene", W, H, 0);
    f.view = was;
    same("the first scene again", W, H, 0);
    fixture_free(&other);
}
