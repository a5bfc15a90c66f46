/*
 * test_fit.c — tests/draw: no text of the window is cut, at the sizes a
 * classroom projects (1024×768, 1280×720, 1366×768, 1920×1080), in both
 * languages and both themes, at the positions with the most to show.
 *
 * Every text goes through rs_text_show, whose audit measures its ink against
 * the clip in force when it is shown (its panel, its line, its strip): a
 * text that leaves its box by more than half a unit is cut, and fails the
 * test with its words, its box and its ink.
 */
#include <criterion/criterion.h>
#include <stdio.h>

#include "core/debugger.h"
#include "core/snap_fill.h"
#include "core/scene.h"
#include "draw/text.h"
#include "draw/layout.h"
#include "draw/fixture.h"
#include "draw/view.h"

static const struct { int w, h; } sizes[] = {{1024, 768}, {1280, 720}, {1366, 768}, {1920, 1080}};

/* A scene at a pixel, to just after its sub-step `sub` (−1: the pixel's end). */
typedef struct place {
    const char *scene;
    int x, y, sub;
    const char *what;
} place;

static const place places[] = {
    {"scenes/lecture.scene", 159, 120, -1, "the lecture's sphere, the pixel written"},
    {"scenes/lecture.scene", 159, 120, 5, "the lecture's sphere, choosing the nearest hit"},
    {"scenes/shapes.scene", 262, 90, -1, "the torus: the quartic, eight objects"},
    {"scenes/lecture.scene", -1, -1, 0, "before the first sub-step"},
};

/* Draws the window w × h for view v into an image surface with an audit and
 * fails on the first text cut. */
static void expect_nothing_cut(const rs_view *v, int w, int h, const char *what)
{
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t *cr = cairo_create(sf);
    rs_text_audit a = {0};
    rs_text_audit_attach(cr, &a);
    rs_draw_window(cr, w, h, v);
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
    cr_expect_gt(a.shown, 20, "%s: the window shows its text", what);
    cr_expect_eq(a.clipped, 0,
                 "%s at %dx%d, %s, %s theme, text ×%.3g: %d texts cut, first \"%s\": ink "
                 "(%.1f, %.1f) %.1f×%.1f in box (%.1f, %.1f) %.1f×%.1f",
                 what, w, h, v->lang == RS_LANG_PT ? "Portuguese" : "English",
                 v->theme == RS_THEME_DARK ? "dark" : "light", v->font_scale, a.clipped, a.first,
                 a.ink[0], a.ink[1], a.ink[2], a.ink[3], a.box[0], a.box[1], a.box[2], a.box[3]);
}

/* Every place at every size, language and theme, at the default text size,
 * then three steps larger (Ctrl+= three times). */
static void check_place(const place *p, int help)
{
    rs_scene scene;
    rs_debugger d;
    rs_error e;
    cr_assert_eq(rs_scene_load(&scene, p->scene, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_debugger_init(&d, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    if (p->x >= 0) {
        rs_action a = {.kind = RS_ACT_RUN_TO_PIXEL, .x = p->x, .y = p->y, .index = -1};
        if (p->sub >= 0 && p->x > 0)
            a.x--; /* the pixel before, then `sub` sub-steps into this one */
        cr_assert_eq(rs_debugger_apply(&d, &a), RS_OK);
        for (int i = 0; p->sub >= 0 && i < p->sub; i++) {
            rs_action in = {.kind = RS_ACT_STEP_INTO, .index = -1};
            rs_debugger_apply(&d, &in);
        }
    }
    rs_view v;
    rs_view_init(&v);
    v.core = &d.st;
    v.fill = rs_snap_fill_from;
    v.dbg = &d;
    v.break_xy = &d.settings.pixel[0].x;
    v.nbreak = &d.settings.npixel;
    v.show_help = help;
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++)
        for (int lang = 0; lang < 2; lang++)
            for (int theme = 0; theme < RS_THEME_COUNT; theme++) {
                v.lang = lang;
                v.theme = (rs_theme_id)theme;
                v.font_scale = 1;
                expect_nothing_cut(&v, sizes[s].w, sizes[s].h, p->what);
                if (theme == 0) { /* the larger text in one theme: the layout is the same */
                    for (int k = 0; k < 3; k++)
                        rs_view_font_step(&v, +1);
                    expect_nothing_cut(&v, sizes[s].w, sizes[s].h, p->what);
                }
            }
    rs_debugger_free(&d);
    rs_scene_free(&scene);
}

TestSuite(fit, .timeout = 120);

Test(fit, the_pixel_written) { check_place(&places[0], 0); }
Test(fit, choosing_the_nearest_hit) { check_place(&places[1], 0); }
Test(fit, the_torus) { check_place(&places[2], 0); }
Test(fit, before_the_first_sub_step) { check_place(&places[3], 0); }
Test(fit, the_key_help) { check_place(&places[0], 1); }

/* The equations of the torus in a panel far too small for them: the
 * result stays pinned in its box at the bottom whatever the scroll, the
 * scroll moves the lines, and still no text is cut. */
Test(fit, the_equations_scroll_and_keep_their_result)
{
    rs_scene scene;
    rs_debugger d;
    rs_error e;
    cr_assert_eq(rs_scene_load(&scene, "scenes/shapes.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_debugger_init(&d, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    rs_action a = {.kind = RS_ACT_RUN_TO_PIXEL, .x = 262, .y = 90, .index = -1};
    cr_assert_eq(rs_debugger_apply(&d, &a), RS_OK);
    rs_view v;
    rs_view_init(&v);
    v.core = &d.st;
    v.fill = rs_snap_fill_from;
    const rs_rect r = {0, 0, 420, 320};
    const uint32_t win = rs_theme_get(RS_THEME_DARK)->role[RS_ROLE_WINNER].rgb;
    cairo_surface_t *sf[2];
    for (int k = 0; k < 2; k++) {
        v.eq_scroll = k == 0 ? -RS_EQ_MAX_LINES : RS_EQ_MAX_LINES; /* the top, the bottom */
        sf[k] = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)r.w, (int)r.h);
        cairo_t *cr = cairo_create(sf[k]);
        rs_text_audit au = {0};
        rs_text_audit_attach(cr, &au);
        rs_draw_equations(cr, r, &v);
        cairo_destroy(cr);
        cr_expect_eq(au.clipped, 0, "scroll %g: \"%s\" cut", v.eq_scroll, au.first);
        long found = 0; /* the result box's frame, in the bottom sixth */
        for (int y = (int)(r.h * 5 / 6); y < (int)r.h; y++)
            for (int x = 0; x < (int)r.w; x++)
                found += surface_rgb(sf[k], x, y) == win;
        cr_expect_gt(found, 200, "scroll %g: the pinned result is drawn", v.eq_scroll);
    }
    long differ = 0;
    for (int y = 40; y < (int)(r.h * 2 / 3); y++)
        for (int x = 0; x < (int)r.w; x++)
            differ += surface_rgb(sf[0], x, y) != surface_rgb(sf[1], x, y);
    cr_expect_gt(differ, 1000, "the scroll moves the lines");
    cairo_surface_destroy(sf[0]);
    cairo_surface_destroy(sf[1]);
    rs_debugger_free(&d);
    rs_scene_free(&scene);
}
