/*
 * test_doors.c — the window with more than one precision's core in the
 * program (this test links every precision, as the program does): Shift+P
 * and the side-by-side numbers.
 *
 * The scene is scenes/lecture-16x12.scene (tests/core/test_debugger.c works
 * its picture by hand): 7 sub-steps per pixel (build V, test the plane and
 * the three spheres, choose, write), the orange sphere, object 1, on pixels
 * (7..8, 5..6), in front of the plane.
 */
#include <criterion/criterion.h>
#include <SDL.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "app/commands.h"
#include "core/door.h"
#include "draw/view.h"

#define SCENE16 "scenes/lecture-16x12.scene"

static rs_app *app;
static char copy[64]; /* the scene copied, for the test that removes it */

static void open_on(const char *path)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    char *argv[] = {(char *)path, "--size", "1280x720", "--precision", "double", NULL};
    cr_assert_eq(rs_app_open(&app, 5, argv), 0);
    rs_app_iterate(app, 0);
}

static void close_app(void)
{
    rs_app_close(app);
    app = NULL;
    if (copy[0])
        unlink(copy);
    copy[0] = 0;
}

static const rs_door *door(void) { return rs_app_door(app); }
static const rs_core_state *state(void) { return door()->state(rs_app_core(app)); }

/* Applies the --actions words, as the command line does. */
static void words(const char *list)
{
    for (const char *p = list; *p;) {
        const size_t len = strcspn(p, ",");
        rs_input in;
        rs_error e;
        cr_assert_eq(rs_commands_parse_word(p, len, &in, &e), RS_OK, "%.*s", (int)len, p);
        cr_assert_eq(rs_app_input(app, &in), RS_OK, "%.*s: %s", (int)len, p, rs_app_view(app)->note);
        p += len + (p[len] == ',');
    }
    rs_app_iterate(app, 0);
}

/* The snapshot the panels draw now. */
static rs_snap shown(void)
{
    rs_snap s;
    rs_error e;
    memset(&s, 0, sizeof s);
    cr_assert_eq(door()->fill(&s, rs_app_core(app), &e), RS_OK);
    return s;
}

/* 1 if every number of s checked here has no more digits than a float
 * holds: what a float core computes, widened to double. */
static int float_digits(const rs_snap *s)
{
    const double v[] = {s->V.x, s->V.y, s->V.z, s->best_s};
    for (int i = 0; i < 4; i++)
        if ((double)(float)v[i] != v[i])
            return 0;
    return 1;
}

TestSuite(doors, .fini = close_app, .timeout = 60);

Test(doors, shift_p_keeps_the_pixel_sub_step_and_breakpoints_and_changes_the_digits)
{
    open_on(SCENE16);
    cr_assert_eq(door()->precision, RS_PREC_DOUBLE);
    /* three sub-steps into (8, 5): V built, the plane and the sphere tested,
     * the sphere nearest (its s, a root of the quadratic) */
    words("run-to-pixel:7:5,step-into,step-into,step-into,break-pixel:2:7,break-hit:1,break-edge");
    rs_snap before = shown();
    cr_assert_eq(before.progress.x, 8);
    cr_assert_eq(before.progress.y, 5);
    cr_assert_eq(before.best, 1, "the sphere is nearest after its test");
    cr_assert(!float_digits(&before), "double's V and s have digits a float has not");

    words("precision:float");
    cr_expect_eq(door()->precision, RS_PREC_FLOAT);
    const rs_core_state *s = state();
    cr_expect_eq(s->progress.x, 8);
    cr_expect_eq(s->progress.y, 5);
    cr_expect_eq(s->pos - door()->pixel_begin(rs_app_core(app), 8, 5), 3, "the same sub-step");
    cr_expect_eq(s->settings->npixel, 1);
    cr_expect(door()->breaks_at(rs_app_core(app), 2, 7));
    cr_expect_eq(s->settings->hit_mask, 1u << 1);
    cr_expect(s->settings->on_edge);
    rs_snap now = shown();
    cr_expect_eq(now.precision, RS_PREC_FLOAT);
    cr_expect_eq(now.best, 1);
    cr_expect(float_digits(&now), "the numbers are a float core's: V %.17g %.17g %.17g, s %.17g",
              now.V.x, now.V.y, now.V.z, now.best_s);
    cr_expect(now.best_s != before.best_s, "s changed digits");
    cr_expect_eq(rs_app_view(app)->core, rs_app_core(app), "the view shows the new core");
    rs_snap_free(&now);

    /* Shift+P again: the next precision, double, with double's own digits */
    words("precision");
    cr_expect_eq(door()->precision, RS_PREC_DOUBLE);
    now = shown();
    cr_expect(now.V.x == before.V.x && now.V.y == before.V.y && now.V.z == before.V.z);
    cr_expect_eq(now.best_s, before.best_s);
    cr_expect_eq(state()->settings->npixel, 1);
    rs_snap_free(&now);
    rs_snap_free(&before);
}

/* The side-by-side numbers (C) of the next pixel, once the scene file is
 * gone: they come from cores kept open, not from reading the file again. */
Test(doors, the_compared_numbers_need_no_scene_file_after_the_view_opened)
{
    snprintf(copy, sizeof copy, "/tmp/rs-doors-XXXXXX");
    const int fd = mkstemp(copy);
    cr_assert(fd >= 0);
    FILE *in = fopen(SCENE16, "rb"), *out = fdopen(fd, "wb");
    cr_assert(in && out);
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, in)) > 0)
        cr_assert_eq(fwrite(buf, 1, n, out), n);
    fclose(in);
    fclose(out);
    open_on(copy);

    words("run-to-pixel:7:5,equations-compare");
    const rs_view *v = rs_app_view(app);
    cr_assert(v->eq_compare && v->compare[0] && v->compare[1], "note: %s", v->note);
    cr_expect_str_eq(v->compare_name[0], "double");
    cr_expect_str_eq(v->compare_name[1], "quad");
    char first[RS_PIXEL_DIGITS];
    snprintf(first, sizeof first, "%s", v->compare[0]->V[0]);

    cr_assert_eq(unlink(copy), 0);
    words("step-over"); /* pixel (8, 5), on the sphere too */
    cr_assert(v->eq_compare && v->compare[0] && v->compare[1], "the view stays on: %s", v->note);
    cr_expect_str_neq(v->compare[0]->V[0], first, "the numbers are the next pixel's");
    /* double's are the ray the window shows, every digit; quad's the same
     * ray to double's rounding, about 1e-16 relative */
    rs_snap s = shown();
    cr_expect_eq(s.progress.x, 8);
    const double V[3] = {s.V.x, s.V.y, s.V.z};
    for (int i = 0; i < 3; i++) {
        cr_expect_eq(strtod(v->compare[0]->V[i], NULL), V[i], "V[%d] %s", i, v->compare[0]->V[i]);
        const double q = strtod(v->compare[1]->V[i], NULL);
        cr_expect(q - V[i] <= 1e-13 * (V[i] < 0 ? -V[i] : V[i]) + 1e-300 &&
                      V[i] - q <= 1e-13 * (V[i] < 0 ? -V[i] : V[i]) + 1e-300,
                  "quad's V[%d] %s against %.17g", i, v->compare[1]->V[i], V[i]);
    }
    cr_expect_eq(v->compare[0]->object, 1);
    cr_expect_eq(v->compare[1]->object, 1);
    rs_snap_free(&s);
}
