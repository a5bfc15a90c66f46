/*
 * test_worker.c — the window's full-speed renders on their own thread: the
 * window keeps answering while a long frame renders (the schematic orbits,
 * the status bar shows the progress, a key stops it), and the frame it
 * installs is the full-speed render's, at the position the stepper reaches.
 *
 * Two scenes are written for it: a long one (1920×1080, 300 spheres, flat:
 * a render of seconds, stopped after a few iterations) and a short one
 * (400×300, the lecture's objects: a render of milliseconds, waited for).
 */
#include <criterion/criterion.h>
#include <SDL.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "core/door.h"
#include "core/render.h"
#include "core/scene.h"
#include "draw/layout.h"
#include "draw/view.h"

static rs_app *app;
static char path[64];

#define OBJECTS                                                            \
    "plane point 0 0 0 normal 0 1 0 color 0.55 0.55 0.55\n"               \
    "sphere center 0 1 0 radius 1 color 0.902 0.624 0\n"                  \
    "sphere center -2.5 0.75 -1.5 radius 0.75 color 0.337 0.706 0.914\n" \
    "sphere center 2 0.5 1.5 radius 0.5 color 0 0.62 0.451\n"

/* Writes the scene and opens the window on it. */
static void open_on(int Tx, int Ty, int spheres)
{
    snprintf(path, sizeof path, "/tmp/rs-worker-XXXXXX");
    const int fd = mkstemp(path);
    cr_assert(fd >= 0);
    FILE *f = fdopen(fd, "w");
    fprintf(f, "observer 4 3 10\ntarget 0 1 0\nangle 60\nscreen %d %d\nup 0 1 0\n"
               "background 0.1 0.1 0.14\n" OBJECTS, Tx, Ty);
    for (int i = 0; i < spheres; i++)
        fprintf(f, "sphere center %d %d %d radius 0.2 color 0.5 0.5 0.5\n", i % 20 - 10,
                i / 20 % 5, -3 - i / 100);
    fclose(f);
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    char *argv[] = {path, "--size", "1280x720", NULL};
    cr_assert_eq(rs_app_open(&app, 3, argv), 0);
    rs_app_iterate(app, 0);
}

static void close_app(void)
{
    rs_app_close(app);
    app = NULL;
    unlink(path);
}

static void key(SDL_Keycode sym)
{
    SDL_Event ev;
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_KEYDOWN;
    ev.key.state = SDL_PRESSED;
    ev.key.keysym.sym = sym;
    cr_assert_eq(SDL_PushEvent(&ev), 1);
}

static void drag(double x0, double y0, double x1, double y1)
{
    SDL_Event ev;
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_MOUSEBUTTONDOWN;
    ev.button.button = SDL_BUTTON_LEFT;
    ev.button.state = SDL_PRESSED;
    ev.button.x = (int)x0;
    ev.button.y = (int)y0;
    cr_assert_eq(SDL_PushEvent(&ev), 1);
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_MOUSEMOTION;
    ev.motion.x = (int)x1;
    ev.motion.y = (int)y1;
    ev.motion.xrel = (int)(x1 - x0);
    ev.motion.yrel = (int)(y1 - y0);
    ev.motion.state = SDL_BUTTON(SDL_BUTTON_LEFT);
    cr_assert_eq(SDL_PushEvent(&ev), 1);
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_MOUSEBUTTONUP;
    ev.button.button = SDL_BUTTON_LEFT;
    ev.button.x = (int)x1;
    ev.button.y = (int)y1;
    cr_assert_eq(SDL_PushEvent(&ev), 1);
}

/* Iterates until the render under way is installed (a generous bound). */
static void wait_render(void)
{
    for (int i = 0; i < 20000 && rs_app_rendering(app); i++)
        rs_app_iterate(app, 5);
    cr_assert(!rs_app_rendering(app), "the render finished");
}

static const rs_core_state *state(void) { return rs_app_door(app)->state(rs_app_core(app)); }

/* Core c's snapshot, as the panels draw it (into *s, which the caller frees). */
static void snap(const rs_core *c, rs_snap *s)
{
    rs_error e;
    memset(s, 0, sizeof *s);
    cr_assert_eq(rs_app_door(app)->fill(s, c, &e), RS_OK);
}

/* The full-speed render of the window's scene file in reading r, for comparison. */
static rs_image direct(rs_reading r)
{
    rs_scene sc;
    rs_camera c;
    rs_image im;
    cr_assert_eq(rs_scene_load(&sc, path, NULL), RS_OK);
    cr_assert_eq(rs_scene_camera(&sc, r, &c, NULL), RS_OK);
    cr_assert_eq(rs_image_init(&im, c.d.Tx, c.d.Ty, NULL), RS_OK);
    cr_assert_eq(rs_render(&sc, &c, state()->formula, &im, NULL), RS_OK);
    rs_scene_free(&sc);
    return im;
}

/* Pixels where im and the picture the window shows differ. */
static int count_diff(const rs_image *a)
{
    rs_snap s;
    snap(rs_app_core(app), &s);
    cr_assert(s.w == a->w && s.h == a->h);
    int n = 0;
    for (int i = 0; i < a->w * a->h; i++)
        n += a->px[i] != s.px[i];
    rs_snap_free(&s);
    return n;
}

TestSuite(worker, .fini = close_app, .timeout = 120);

Test(worker, the_window_answers_while_a_long_frame_renders)
{
    open_on(1920, 1080, 300);
    const rs_core_state *d = state();
    key(SDLK_END);
    rs_app_iterate(app, 0);
    cr_assert(rs_app_rendering(app), "End on a long frame starts a render on its own thread");
    cr_expect_eq(d->pos, 0, "nothing moves until the frame is in");
    cr_expect(strstr(rs_app_view(app)->note, "rendering the frame at full speed"), "note: %s",
              rs_app_view(app)->note);
    /* the schematic orbits meanwhile, and each iteration draws a frame */
    const double yaw = rs_app_view(app)->yaw;
    const int frames = rs_app_frames(app);
    const rs_rect sch = rs_layout_panel(1280, 720, RS_PANEL_SCHEMATIC);
    drag(sch.x + sch.w / 2, sch.y + sch.h / 2, sch.x + sch.w / 2 + 60, sch.y + sch.h / 2);
    rs_app_iterate(app, 0);
    cr_expect(rs_app_rendering(app));
    cr_expect_neq(rs_app_view(app)->yaw, yaw, "the drag turned the schematic");
    cr_expect_gt(rs_app_frames(app), frames, "the window redraws while the render runs");
    /* a key stops the render, and does nothing else */
    key(SDLK_t);
    rs_app_iterate(app, 0);
    cr_expect(!rs_app_rendering(app), "a key stops the render");
    cr_expect_eq(d->stop, RS_STOP_PAUSED);
    cr_expect_eq(d->pos, 0);
    cr_expect_eq(rs_app_view(app)->theme, RS_THEME_DARK, "the key did nothing else");
}

Test(worker, the_frame_installed_is_the_direct_render)
{
    open_on(400, 300, 0);
    const rs_core_state *d = state();
    key(SDLK_RIGHT); /* pixel (0, 0) */
    rs_app_iterate(app, 0);
    key(SDLK_END);
    rs_app_iterate(app, 0);
    wait_render();
    cr_expect_eq(d->pos, d->total);
    rs_image im = direct(d->reading);
    cr_expect_eq(count_diff(&im), 0, "the frame shown is the render");
    rs_image_free(&im);
    /* a slip toggled at pixel (10, 20): the new reading's frame, at the same
     * position, with the debugger's state as a toggle applied directly leaves it */
    rs_action to = {.kind = RS_ACT_RUN_TO_PIXEL, .x = 10, .y = 20};
    cr_assert_eq(rs_app_apply(app, &to), RS_OK);
    const long long pos = d->pos;
    key(SDLK_1);
    rs_app_iterate(app, 0);
    wait_render();
    cr_expect_eq(d->reading.errata, RS_SLIP_ROW_RESET);
    cr_expect_eq(d->pos, pos);
    const rs_door *door = rs_app_door(app);
    const rs_core_source src = {.path = path};
    rs_core *ref = door->open(&src, rs_reading_fixed(), d->formula, NULL, NULL);
    cr_assert_not_null(ref);
    cr_assert_eq(door->apply(ref, &to), RS_OK);
    rs_action slip = {.kind = RS_ACT_TOGGLE_SLIP, .index = 0};
    cr_assert_eq(door->apply(ref, &slip), RS_OK);
    cr_expect_eq(door->state(ref)->pos, d->pos);
    rs_snap a, b;
    snap(ref, &a);
    snap(rs_app_core(app), &b);
    cr_expect(a.V.x == b.V.x && a.V.y == b.V.y && a.V.z == b.V.z);
    cr_expect_eq(a.winner, b.winner);
    cr_expect_eq(a.written_pixels, b.written_pixels);
    cr_expect_eq(memcmp(a.px, b.px, (size_t)a.written_pixels * sizeof *a.px), 0,
                 "written pixels as a stepped run leaves them");
    rs_snap_free(&a);
    rs_snap_free(&b);
    door->close(ref);
    /* F5 with nothing to stop at: the end at once, from the frame */
    key(SDLK_F5);
    rs_app_iterate(app, 0);
    wait_render();
    cr_expect_eq(d->pos, d->total);
    cr_expect_eq(d->stop, RS_STOP_FRAME_END);
    cr_expect(!d->running);
    im = direct(d->reading);
    cr_expect_eq(count_diff(&im), 0);
    rs_image_free(&im);
}
