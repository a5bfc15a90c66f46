/*
 * test_classroom.c — the window as a teacher projects it: the lecture's
 * 320 × 240 scene opened at the four classroom sizes and driven by actions
 * (--actions, then keys pushed as SDL events), with SDL's dummy driver.
 *
 * After a click on pixel (159, 120) (run-to-pixel): the status bar, the loop
 * panel's x and y and the equations all name that pixel; the schematic's
 * label boxes meet no other and lie inside the panel; no text of the window
 * is cut, in English and Portuguese, dark and light. A breakpoint on the
 * far side of the frame, (310, 230), is marked on the picture, and F5
 * reaches it within the frames of one second at 60 Hz (each frame runs the
 * loop for at most FULL_SLICE_MS of it; the time itself is measured by
 * `make bench`, not here). Down then Up returns, and Esc asks first.
 */
#include <criterion/criterion.h>
#include <SDL.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "core/door.h"
#include "draw/layout.h"
#include "draw/text.h"
#include "draw/view.h"

static const struct { int w, h; } sizes[] = {{1024, 768}, {1280, 720}, {1366, 768}, {1920, 1080}};

static rs_app *app;

/* Opens the lecture scene at w × h after the actions `actions`. */
static void open_at(int w, int h, const char *actions)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    char size[32];
    snprintf(size, sizeof size, "%dx%d", w, h);
    char *argv[] = {"scenes/lecture.scene", "--size", size, "--actions", (char *)actions, NULL};
    cr_assert_eq(rs_app_open(&app, 5, argv), 0);
    rs_app_iterate(app, 0);
}

static void close_app(void)
{
    rs_app_close(app);
    app = NULL;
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

static const rs_core_state *dbg(void) { return rs_app_door(app)->state(rs_app_core(app)); }

/* The snapshot the panels draw now, refilled at each call. */
static const rs_snap *shown(void)
{
    static rs_snap s;
    rs_error e;
    cr_assert_eq(rs_app_door(app)->fill(&s, rs_app_core(app), &e), RS_OK);
    return &s;
}

TestSuite(classroom, .fini = close_app, .timeout = 120);

/* The window's view drawn w × h onto a surface of its own, with an audit:
 * the texts cut, and the schematic's label boxes. */
static void check_drawn(rs_view *v, int w, int h, const char *what)
{
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t *cr = cairo_create(sf);
    rs_text_audit a = {0};
    rs_text_audit_attach(cr, &a);
    rs_draw_window(cr, w, h, v);
    cr_expect_gt(a.shown, 20, "%s: the window shows its text", what);
    cr_expect_eq(a.clipped, 0, "%s: %d texts cut, the first \"%s\"", what, a.clipped, a.first);
    rs_text_audit_attach(cr, NULL);
    const double ph = h - rs_narration_height(cr, w, h, v);
    const rs_rect r = rs_layout_view_panel(v, w, ph, RS_PANEL_SCHEMATIC);
    const rs_rect in = rs_panel_content(r, v);
    rs_label_box b[RS_SCHEMATIC_MAX_LABELS];
    const int n = rs_schematic_labels(cr, r, v, b, RS_SCHEMATIC_MAX_LABELS);
    cr_expect_geq(n, 8, "%s: Po, Pa, VV, V, X, N, DXTF, DYTF... are labelled (%d)", what, n);
    for (int i = 0; i < n; i++) {
        cr_expect(b[i].x >= in.x - 0.5 && b[i].y >= in.y - 0.5 && b[i].x + b[i].w <= in.x + in.w + 0.5 &&
                      b[i].y + b[i].h <= in.y + in.h + 0.5,
                  "%s: \"%s\" leaves the panel", what, b[i].text);
        for (int j = 0; j < i; j++)
            cr_expect(!(b[i].x < b[j].x + b[j].w && b[j].x < b[i].x + b[i].w && b[i].y < b[j].y + b[j].h &&
                        b[j].y < b[i].y + b[i].h),
                      "%s: \"%s\" lies on \"%s\"", what, b[i].text, b[j].text);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
}

Test(classroom, pixel_159_120_at_the_four_sizes)
{
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        const int w = sizes[s].w, h = sizes[s].h;
        open_at(w, h, "run-to-pixel:159:120");
        rs_view *v = rs_app_view(app);
        char status[512];
        rs_status_text(v, status, sizeof status);
        cr_expect(strstr(status, "pixel (159, 120)"), "%dx%d: status: %s", w, h, status);
        const rs_code_vars c = rs_code_state(shown());
        cr_expect(c.set && c.x == 159 && c.y == 120, "%dx%d: the loop panel says x = %d, y = %d", w, h, c.x,
                  c.y);
        const rs_progress p = rs_progress_of(shown());
        cr_expect(p.x == 159 && p.y == 120, "%dx%d: the equations' pixel (%d, %d)", w, h, p.x, p.y);
        char what[96];
        for (int lang = 0; lang < 2; lang++)
            for (int theme = 0; theme < RS_THEME_COUNT; theme++) {
                v->lang = (rs_lang)lang;
                v->theme = (rs_theme_id)theme;
                snprintf(what, sizeof what, "%dx%d %s %s", w, h, lang ? "pt" : "en", theme ? "light" : "dark");
                check_drawn(v, w, h, what);
            }
        close_app();
    }
}

/* 1 if frame colour c is vermillion (#D55E00) to within the anti-aliasing
 * of a ring whose centre falls between pixels: 8 a channel. */
static int vermillion(long c)
{
    const long want[3] = {0xD5, 0x5E, 0x00};
    for (int k = 0; k < 3; k++)
        if (c < 0 || labs(((c >> (16 - 8 * k)) & 0xFF) - want[k]) > 8)
            return 0;
    return 1;
}

/* The breakpoint's ring, at least 5 units across on cells of about one:
 * vermillion on the ring's right, level with the pixel's centre. */
Test(classroom, f5_reaches_a_breakpoint_on_the_far_side_and_it_is_marked)
{
    open_at(1280, 720, "break-pixel:310:230");
    cr_assert(rs_app_door(app)->breaks_at(rs_app_core(app), 310, 230));
    rs_rect pic;
    double cell;
    cr_assert(rs_image_place(rs_app_view(app), rs_layout_view_panel(rs_app_view(app), 1280, 720, RS_PANEL_IMAGE), &pic,
                           &cell));
    const double rad = fmax(5, cell * 0.9);
    const double cx = pic.x + 310.5 * cell, cy = pic.y + 230.5 * cell;
    int marked = 0;
    for (double dx = rad - 1.5; dx <= rad + 1.5; dx += 0.5)
        marked |= vermillion(rs_app_frame_pixel(app, cx + dx, cy));
    cr_expect(marked, "a vermillion ring around (310, 230)");
    key(SDLK_F5);
    int frames = 0;
    rs_app_iterate(app, 0);
    while (dbg()->running && frames < 1000) {
        rs_app_iterate(app, 0);
        frames++;
    }
    cr_expect_eq(dbg()->stop, RS_STOP_PIXEL);
    cr_expect(dbg()->progress.x == 310 && dbg()->progress.y == 230, "stopped at (%d, %d)", dbg()->progress.x, dbg()->progress.y);
    cr_expect_leq(frames, 60, "F5 took %d frames", frames);
    char status[512];
    rs_status_text(rs_app_view(app), status, sizeof status);
    cr_expect(strstr(status, "pixel (310, 230)"), "status: %s", status);
}

Test(classroom, down_then_up_returns_and_esc_asks)
{
    open_at(1024, 768, "run-to-pixel:159:120");
    const long long at = dbg()->pos;
    key(SDLK_DOWN);
    rs_app_iterate(app, 0);
    cr_expect_eq(rs_progress_of(shown()).y, 121);
    key(SDLK_UP);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->pos, at, "Down then Up returns to (159, 120)");
    key(SDLK_ESCAPE);
    cr_expect(rs_app_iterate(app, 0), "the first Esc asks, and does not quit");
    cr_expect(rs_app_view(app)->confirm_quit);
    key(SDLK_ESCAPE);
    cr_expect(!rs_app_iterate(app, 0), "the second quits");
}
