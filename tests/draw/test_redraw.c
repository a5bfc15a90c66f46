/*
 * test_redraw.c — tests/draw: the window drawn only where it changed is the
 * window drawn whole, pixel for pixel, and a step draws a few cells of the
 * picture, not the picture (redraw.c, rs_image_damage in panel_image.c).
 *
 * One surface keeps every frame and gets only rs_draw_window_changes; a
 * second is drawn whole with rs_draw_window each time. After every change
 * of state (steps into, over and back, a row later, the frame's end, the
 * start, the pointer over the picture and away, pixel breakpoints set and
 * cleared, the schematic turned, the equations scrolled, the theme, the key help, the size of the text) the
 * two must agree within 8 in every channel of every pixel, with a mean
 * difference under 0.01. The allowance is cairo's: a gradient or an
 * antialiased edge drawn under a clip starts its scanlines elsewhere and
 * rounds a level or a few differently (6 at worst, mean 0.0002, seen). A
 * pixel that should have changed and was not drawn again is off by far
 * more (a cell's colour against the hatching, an outline left behind), and
 * the last test checks that the comparison sees one.
 */
#include <criterion/criterion.h>
#include <stdio.h>

#include "draw/compare.h"
#include "core/snap_fill.h"
#include "draw/fixture.h"
#include "draw/layout.h"

#define W 1280
#define H 720
#define TOL 8 /* per channel: see the banner */

static fixture f;
static cairo_surface_t *kept, *whole;
static cairo_t *ck, *cw;
static rs_redraw memo;

static void setup(void)
{
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    kept = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    whole = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    ck = cairo_create(kept);
    cw = cairo_create(whole);
    memset(&memo, 0, sizeof memo);
}

static void teardown(void)
{
    cairo_destroy(ck);
    cairo_destroy(cw);
    cairo_surface_destroy(kept);
    cairo_surface_destroy(whole);
    fixture_free(&f);
}

TestSuite(redraw, .init = setup, .fini = teardown, .timeout = 60);

/* Draws the view both ways and asserts that they agree exactly; returns the
 * rectangles drawn again, in out (n of them). */
static int both(const char *what, rs_rect *out, int max)
{
    const int n = rs_draw_window_changes(ck, W, H, &f.view, &memo, out, max);
    rs_draw_window(cw, W, H, &f.view);
    const cmp_result r = cmp_surfaces(kept, whole, TOL);
    cr_assert(r.same_size);
    cr_assert_eq(r.bad, 0, "%s: %ld pixels differ from the whole redraw by more than %d (worst by %d)", what,
                 r.bad, TOL, r.worst);
    cr_assert_lt(r.mean, 0.01, "%s: mean difference %g", what, r.mean);
    return n;
}

/* Area of the rectangles' parts inside r. */
static double area_in(const rs_rect *x, int n, rs_rect r)
{
    double a = 0;
    for (int i = 0; i < n; i++) {
        const double w = fmin(x[i].x + x[i].w, r.x + r.w) - fmax(x[i].x, r.x);
        const double h = fmin(x[i].y + x[i].h, r.y + r.h) - fmax(x[i].y, r.y);
        if (w > 0 && h > 0)
            a += w * h;
    }
    return a;
}

static rs_rect panel(int p) { return rs_layout_view_panel(&f.view, W, H, p); }

Test(redraw, every_frame_equals_the_whole_redraw)
{
    rs_rect out[RS_REDRAW_RECTS];
    const long long mid = f.st.total / 2;
    both("the first frame", out, RS_REDRAW_RECTS);
    const long long at[] = {mid, mid + 1, mid + 2, mid + 9, mid + 40, mid - 3, mid - 60, f.st.total, 0, 1, mid};
    char what[64];
    for (size_t i = 0; i < sizeof at / sizeof at[0]; i++) {
        rs_stepper_seek(&f.st, at[i]);
        snprintf(what, sizeof what, "step %lld", at[i]);
        both(what, out, RS_REDRAW_RECTS);
    }
    const rs_rect im = panel(RS_PANEL_IMAGE);
    f.view.hover = 1;
    f.view.mouse_x = im.x + im.w / 2;
    f.view.mouse_y = im.y + im.h / 2;
    both("the pointer over the picture", out, RS_REDRAW_RECTS);
    rs_stepper_seek(&f.st, mid + 5);
    both("a step under the pointer", out, RS_REDRAW_RECTS);
    f.view.mouse_x = panel(RS_PANEL_CODE).x + 20;
    both("the pointer over the code", out, RS_REDRAW_RECTS);
    f.view.hover = 0;
    both("the pointer gone", out, RS_REDRAW_RECTS);
    /* the view reads the breakpoints where the host keeps them: a change there shows */
    int breaks[4] = {3, 4, 9, 10}, nbreak = 0;
    f.view.break_xy = breaks;
    f.view.nbreak = &nbreak;
    both("no pixel breakpoint", out, RS_REDRAW_RECTS);
    nbreak = 1;
    both("a pixel breakpoint set", out, RS_REDRAW_RECTS);
    nbreak = 2;
    both("a second one", out, RS_REDRAW_RECTS);
    breaks[0] = 5;
    both("the first one moved", out, RS_REDRAW_RECTS);
    nbreak = 0;
    both("both cleared", out, RS_REDRAW_RECTS);
    f.view.yaw += 0.3;
    both("the schematic turned", out, RS_REDRAW_RECTS);
    f.view.eq_scroll = 2;
    both("the equations scrolled", out, RS_REDRAW_RECTS);
    f.view.zoom = 2;
    both("the picture zoomed", out, RS_REDRAW_RECTS);
    rs_stepper_seek(&f.st, mid + 12);
    both("a step, zoomed", out, RS_REDRAW_RECTS);
    f.view.show_help = 1;
    both("the key help", out, RS_REDRAW_RECTS);
    f.view.show_help = 0;
    both("the key help gone", out, RS_REDRAW_RECTS);
    f.view.theme = RS_THEME_LIGHT;
    both("the light theme", out, RS_REDRAW_RECTS);
    rs_view_font_step(&f.view, 1);
    both("larger text", out, RS_REDRAW_RECTS);
    f.view.maximized = RS_PANEL_IMAGE;
    both("the picture maximised", out, RS_REDRAW_RECTS);
    rs_stepper_seek(&f.st, mid + 20);
    both("a step, maximised", out, RS_REDRAW_RECTS);
}

/* The 320 × 240 lecture scene, where a cell is about two units wide: a
 * step along a row draws a sliver of the picture. */
Test(redraw, a_step_draws_a_few_cells_of_the_picture)
{
    fixture_free(&f);
    rs_error e;
    cr_assert_eq(rs_scene_load(&f.scene, "scenes/lecture.scene", &e), RS_OK);
    cr_assert_eq(rs_stepper_init(&f.st, &f.scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    rs_view_init(&f.view);
    f.view.core = &f.st;
    f.view.fill = rs_snap_fill_from;
    rs_rect out[RS_REDRAW_RECTS];
    rs_stepper_seek(&f.st, f.st.total / 2 + 2);
    both("the first frame", out, RS_REDRAW_RECTS);
    cr_assert_eq(both("the same state again", out, RS_REDRAW_RECTS), 0, "nothing changed, nothing is drawn");
    const rs_rect im = panel(RS_PANEL_IMAGE);
    for (int i = 0; i < 6; i++) {
        int x, y;
        rs_stepper_current(&f.st, &x, &y);
        while (rs_stepper_progress(&f.st).x == x && f.st.pos < f.st.total)
            rs_stepper_seek(&f.st, f.st.pos + 1); /* over: to the next pixel */
        const int n = both("a step over", out, RS_REDRAW_RECTS);
        cr_assert_gt(n, 0);
        const double a = area_in(out, n, im);
        cr_assert_lt(a, im.w * im.h * 0.06, "a step drew %.0f of the picture panel's %.0f square units", a,
                     im.w * im.h);
    }
    f.view.yaw += 0.2;
    const int n = both("the schematic turned", out, RS_REDRAW_RECTS);
    const rs_rect sc = panel(RS_PANEL_SCHEMATIC);
    cr_assert_gt(area_in(out, n, sc), sc.w * sc.h * 0.99, "the schematic is drawn again");
    cr_assert_eq(area_in(out, n, im), 0, "and the picture is not");
    cr_assert_eq(area_in(out, n, panel(RS_PANEL_CODE)), 0, "nor the code");
}

/* The comparison is not blind: a frame left undrawn after a step shows. */
Test(redraw, a_frame_not_drawn_again_is_seen)
{
    rs_rect out[RS_REDRAW_RECTS];
    rs_stepper_seek(&f.st, f.st.total / 2);
    both("the first frame", out, RS_REDRAW_RECTS);
    rs_stepper_seek(&f.st, f.st.total / 2 + 7); /* the next pixel, written */
    rs_draw_window(cw, W, H, &f.view);
    const cmp_result r = cmp_surfaces(kept, whole, TOL);
    cr_expect_gt(r.bad, 50, "the step changed %ld pixels beyond the allowance", r.bad);
}
