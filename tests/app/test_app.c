/*
 * test_app.c — the debugger window driven through its real loop, with SDL's
 * dummy video driver: SDL events pushed as a user would make them, then the
 * debugger's state and the drawn frame checked.
 *
 * The scene is scenes/lecture-16x12.scene (see tests/core/test_debugger.c
 * for its hand-worked picture: sky in rows 0–2, ground below, the orange
 * sphere on (7..8, 5..6)); 7 sub-steps per pixel.
 */
#include <criterion/criterion.h>
#include <SDL.h>
#include <cairo.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "core/door.h"
#include "draw/layout.h"
#include "draw/view.h"

#define SCENE16 "scenes/lecture-16x12.scene"
#define PP 7
#define END(x, y) ((long long)((y) * 16 + (x) + 1) * PP)
#define W 1280
#define H 720

static rs_app *app;

static void open_app(void)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    char *argv[] = {SCENE16, "--size", "1280x720", NULL};
    cr_assert_eq(rs_app_open(&app, 3, argv), 0);
    cr_assert_not_null(app);
    rs_app_iterate(app, 0); /* the first frame */
}

static void close_app(void)
{
    rs_app_close(app);
    app = NULL;
}

static void key(SDL_Keycode sym, Uint16 mod)
{
    SDL_Event ev;
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_KEYDOWN;
    ev.key.state = SDL_PRESSED;
    ev.key.keysym.sym = sym;
    ev.key.keysym.mod = mod;
    cr_assert_eq(SDL_PushEvent(&ev), 1);
}

static void mouse(Uint32 type, Uint8 button, double x, double y)
{
    SDL_Event ev;
    memset(&ev, 0, sizeof ev);
    ev.type = type;
    if (type == SDL_MOUSEMOTION) {
        ev.motion.x = (int)x;
        ev.motion.y = (int)y;
        ev.motion.state = button ? SDL_BUTTON(button) : 0;
    } else {
        ev.button.button = button;
        ev.button.state = type == SDL_MOUSEBUTTONDOWN ? SDL_PRESSED : SDL_RELEASED;
        ev.button.x = (int)x;
        ev.button.y = (int)y;
    }
    cr_assert_eq(SDL_PushEvent(&ev), 1);
}

static void click(Uint8 button, double x, double y)
{
    mouse(SDL_MOUSEMOTION, 0, x, y);
    mouse(SDL_MOUSEBUTTONDOWN, button, x, y);
    mouse(SDL_MOUSEBUTTONUP, button, x, y);
}

static const rs_core_state *dbg(void) { return rs_app_door(app)->state(rs_app_core(app)); }

/* The object the current pixel's ray chose, from the snapshot the panels draw. */
static int winner(void)
{
    rs_snap s = {0};
    rs_error e;
    cr_assert_eq(rs_app_door(app)->fill(&s, rs_app_core(app), &e), RS_OK);
    const int w = s.winner;
    rs_snap_free(&s);
    return w;
}

/* Window point at the centre of picture pixel (x, y), as the image panel places it. */
static void cell_centre(int x, int y, double *wx, double *wy)
{
    rs_rect pic;
    double cell;
    cr_assert(rs_image_place(rs_app_view(app), rs_layout_panel(W, H, RS_PANEL_IMAGE), &pic, &cell));
    *wx = pic.x + (x + 0.5) * cell;
    *wy = pic.y + (y + 0.5) * cell;
}

/* The drawn colour at the centre of picture pixel (x, y). */
static long cell_colour(int x, int y)
{
    double wx, wy;
    cell_centre(x, y, &wx, &wy);
    return rs_app_frame_pixel(app, wx, wy);
}

TestSuite(app, .init = open_app, .fini = close_app, .timeout = 30);

Test(app, opens_titled_with_the_scene)
{
    SDL_Window *win = SDL_GetWindowFromID(1);
    cr_assert_not_null(win);
    cr_expect_str_eq(SDL_GetWindowTitle(win), "raystep \xe2\x80\x94 lecture-16x12.scene");
    cr_expect(SDL_GetWindowFlags(win) & SDL_WINDOW_RESIZABLE);
    cr_expect(SDL_GetWindowFlags(win) & SDL_WINDOW_ALLOW_HIGHDPI);
    cr_expect_eq(rs_app_frames(app), 1);
    cr_expect_eq(dbg()->pos, 0);
}

Test(app, keys_step_and_nothing_redraws_when_idle)
{
    key(SDLK_F10, 0);
    key(SDLK_F10, 0);
    key(SDLK_F11, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->pos, 2 * PP + 1);
    const int frames = rs_app_frames(app);
    rs_app_iterate(app, 0);
    rs_app_iterate(app, 10);
    cr_expect_eq(rs_app_frames(app), frames, "no change, no new frame");
    key(SDLK_F10, KMOD_LSHIFT); /* back to the end of pixel (1, 0) */
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->pos, END(1, 0));
    cr_expect_eq(rs_app_frames(app), frames + 1);
    key(SDLK_DOWN, 0); /* the same column one row down */
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->pos, END(1, 1));
    key(SDLK_UP, 0); /* and back: Down then Up returns */
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->pos, END(1, 0));
    key(SDLK_DOWN, 0);
    key(SDLK_RIGHT, 0);
    key(SDLK_LEFT, 0);
    key(SDLK_LEFT, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->pos, END(0, 1));
    key(SDLK_END, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->pos, dbg()->total);
    key(SDLK_HOME, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->pos, 0);
}

Test(app, the_picture_panel_shows_what_was_written)
{
    key(SDLK_END, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(cell_colour(7, 5), 0xE69F00); /* orange sphere */
    cr_expect_eq(cell_colour(5, 5), 0x56B4E9); /* blue sphere */
    cr_expect_eq(cell_colour(0, 3), 0x8C8C8C); /* ground */
    cr_expect_eq(cell_colour(10, 7), 0x009E73); /* green sphere */
    const long sky = cell_colour(0, 0);
    cr_expect_neq(sky, 0x8C8C8C);
    /* slip 2 (upside-down): the scan re-runs to the end, the ground on top */
    key(SDLK_2, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->reading.errata, RS_SLIP_UPSIDE_DOWN);
    cr_expect_eq(dbg()->pos, dbg()->total);
    cr_expect_eq(cell_colour(0, 0), 0x8C8C8C);
    cr_expect_eq(cell_colour(0, 11), sky);
    cr_expect_eq(cell_colour(7, 6), 0xE69F00); /* rows 5, 6 swap */
    cr_expect_eq(cell_colour(5, 6), 0x56B4E9);
}

Test(app, unwritten_pixels_look_unwritten)
{
    for (int i = 0; i < 4; i++)
        key(SDLK_DOWN, 0); /* (0, 0), (0, 1), (0, 2), (0, 3) */
    key(SDLK_RIGHT, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(cell_colour(0, 3), 0x8C8C8C);
    cr_expect_neq(cell_colour(2, 3), 0x8C8C8C, "(2, 3) is not written yet");
}

Test(app, a_click_runs_to_the_pixel_and_a_right_click_sets_a_breakpoint)
{
    double x, y;
    cell_centre(8, 5, &x, &y);
    click(SDL_BUTTON_LEFT, x, y);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->pos, END(8, 5));
    cr_expect_eq(winner(), 1);
    cell_centre(3, 9, &x, &y);
    click(SDL_BUTTON_RIGHT, x, y);
    rs_app_iterate(app, 0);
    cr_expect(rs_app_door(app)->breaks_at(rs_app_core(app), 3, 9));
    cr_expect_eq(dbg()->pos, END(8, 5), "a right click does not move");
    cr_expect(strstr(rs_app_view(app)->note, "breakpoint set at (3, 9)"), "note: %s",
              rs_app_view(app)->note);
    key(SDLK_F5, 0); /* full speed: the breakpoint, whatever the speed ladder says */
    for (int i = 0; i < 400 && (i == 0 || dbg()->running); i++)
        rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->stop, RS_STOP_PIXEL);
    cr_expect_eq(dbg()->progress.x, 3);
    cr_expect_eq(dbg()->progress.y, 9);
    /* the marker is drawn: a vermillion ring on the pixel's cell */
    rs_rect pic;
    double cell, cx, cy;
    cr_assert(rs_image_place(rs_app_view(app), rs_layout_panel(W, H, RS_PANEL_IMAGE), &pic, &cell));
    cx = pic.x + (3 + 1) * cell - fmin(cell * 0.2, 7) * 1.3;
    cy = pic.y + 9 * cell + fmin(cell * 0.2, 7) * 1.3;
    cr_expect_eq(rs_app_frame_pixel(app, cx, cy), 0xD55E00, "breakpoint marker at (3, 9)");
    /* a right click on it removes it, and the marker and the status say so */
    cell_centre(3, 9, &x, &y);
    click(SDL_BUTTON_RIGHT, x, y);
    rs_app_iterate(app, 0);
    cr_expect(!rs_app_door(app)->breaks_at(rs_app_core(app), 3, 9));
    cr_expect(strstr(rs_app_view(app)->note, "breakpoint at (3, 9) removed"), "note: %s",
              rs_app_view(app)->note);
    cr_expect_neq(rs_app_frame_pixel(app, cx, cy), 0xD55E00, "the marker is gone");
}

Test(app, a_key_stops_a_full_speed_run_and_does_nothing_else)
{
    key(SDLK_F5, 0);
    key(SDLK_t, 0); /* would switch the theme */
    rs_app_iterate(app, 0);
    cr_expect(!dbg()->running);
    cr_expect_eq(dbg()->stop, RS_STOP_PAUSED);
    cr_expect_eq(dbg()->pos, 0, "stopped before the first slice");
    cr_expect_eq(rs_app_view(app)->theme, RS_THEME_DARK);
}

Test(app, esc_asks_before_quitting_a_scan_under_way)
{
    key(SDLK_F10, 0);
    key(SDLK_ESCAPE, 0);
    cr_expect(rs_app_iterate(app, 0), "the first Esc asks");
    cr_expect(rs_app_view(app)->confirm_quit);
    cr_expect(strstr(rs_app_view(app)->note, "quit?"), "note: %s", rs_app_view(app)->note);
    key(SDLK_F10, 0); /* any other key: stay, and that key does nothing else */
    cr_expect(rs_app_iterate(app, 0));
    cr_expect(!rs_app_view(app)->confirm_quit);
    cr_expect_eq(dbg()->pos, END(0, 0));
    key(SDLK_ESCAPE, 0);
    key(SDLK_ESCAPE, 0);
    cr_expect(!rs_app_iterate(app, 0), "the second Esc quits");
}

Test(app, esc_at_the_start_quits_at_once)
{
    key(SDLK_ESCAPE, 0);
    cr_expect(!rs_app_iterate(app, 0));
}

Test(app, m_maximises_a_panel_and_back)
{
    rs_view *v = rs_app_view(app);
    key(SDLK_m, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(v->maximized, RS_PANEL_SCHEMATIC, "no pointer: the schematic");
    rs_rect r = rs_layout_view_panel(v, W, H, RS_PANEL_SCHEMATIC);
    cr_expect(r.w > W * 0.95 && r.h > H * 0.85, "%gx%g", r.w, r.h);
    cr_expect_eq(rs_layout_view_panel(v, W, H, RS_PANEL_IMAGE).w, 0);
    key(SDLK_m, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(v->maximized, -1);
    rs_rect eq = rs_layout_panel(W, H, RS_PANEL_EQUATIONS);
    mouse(SDL_MOUSEMOTION, 0, eq.x + eq.w / 2, eq.y + eq.h / 2);
    key(SDLK_m, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(v->maximized, RS_PANEL_EQUATIONS, "the panel under the pointer");
    key(SDLK_ESCAPE, 0);
    cr_expect(rs_app_iterate(app, 0), "Esc restores the panels first");
    cr_expect_eq(v->maximized, -1);
}

Test(app, running_and_pausing)
{
    key(SDLK_a, 0); /* animate: the slow, visible run */
    rs_app_iterate(app, 0);
    cr_expect(dbg()->running);
    cr_expect(dbg()->settings->animate);
    SDL_Delay(120);
    rs_app_iterate(app, 0);
    const long long pos = dbg()->pos;
    cr_expect_gt(pos, 0, "20 sub-steps/s for 120 ms: about 2");
    cr_expect_lt(pos, 20);
    key(SDLK_SPACE, 0);
    rs_app_iterate(app, 0);
    cr_expect(!dbg()->running);
    SDL_Delay(60);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->pos, pos);
}

Test(app, breakpoint_keys)
{
    key(SDLK_e, 0);
    key(SDLK_o, 0);
    key(SDLK_n, 0);
    key(SDLK_1, KMOD_LALT);
    rs_app_iterate(app, 0);
    cr_expect(dbg()->settings->on_edge && dbg()->settings->on_neg_root && dbg()->settings->on_nan);
    cr_expect_eq(dbg()->settings->hit_mask, 2);
    cr_expect(strstr(rs_app_view(app)->note, "break: hit 1, edge, s < 0, NaN"), "note: %s",
              rs_app_view(app)->note);
    key(SDLK_b, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_expect(!dbg()->settings->on_edge && dbg()->settings->hit_mask == 0);
}

Test(app, reading_keys)
{
    key(SDLK_s, 0);
    key(SDLK_q, 0);
    key(SDLK_4, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->reading.stepping, RS_STEPPING_INCREMENTAL);
    cr_expect_eq(dbg()->formula, RS_FORMULA_NAIVE);
    cr_expect_eq(dbg()->reading.errata, RS_SLIP_CORNER_RAYS);
}

/* W: from the reading in force (here slip 2 and the naive formula, at a
 * sub-step inside pixel (3, 2)) to the lecture as printed, the four slips
 * and incremental stepping, at the same place with the same formula; W
 * again brings the reading back. Once the reading is changed by hand, W
 * shows the printed one again and then returns to the changed one; from
 * the printed reading with nothing to return to, W gives the fixed one. */
Test(app, w_shows_the_lecture_as_written_and_back)
{
    key(SDLK_2, 0);
    key(SDLK_q, 0);
    rs_app_iterate(app, 0);
    cr_assert_eq(rs_app_apply(app, &(rs_action){.kind = RS_ACT_RUN_TO_PIXEL, .x = 3, .y = 2, .index = -1}), RS_OK);
    key(SDLK_F11, 0);
    key(SDLK_F11, 0);
    rs_app_iterate(app, 0);
    const long long pos = dbg()->pos;
    cr_assert_eq(pos, END(3, 2) + 2);
    key(SDLK_w, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->reading.errata, RS_SLIP_ALL);
    cr_expect_eq(dbg()->reading.stepping, RS_STEPPING_INCREMENTAL);
    cr_expect_eq(dbg()->formula, RS_FORMULA_NAIVE, "the notes print no formula: Q's stays");
    cr_expect_eq(dbg()->pos, pos, "the same pixel and sub-step");
    key(SDLK_w, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->reading.errata, RS_SLIP_UPSIDE_DOWN, "back to the reading W left");
    cr_expect_eq(dbg()->reading.stepping, RS_STEPPING_DIRECT);
    cr_expect_eq(dbg()->pos, pos);
    key(SDLK_w, 0);
    key(SDLK_1, 0); /* as written, less its row reset */
    key(SDLK_w, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->reading.errata, RS_SLIP_ALL);
    key(SDLK_w, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->reading.errata, RS_SLIP_ALL & ~RS_SLIP_ROW_RESET);
    cr_expect_eq(dbg()->reading.stepping, RS_STEPPING_INCREMENTAL);
    key(SDLK_1, 0); /* the printed reading, reached by hand: nothing to go back to */
    key(SDLK_w, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->reading.errata, 0, "the fixed reading");
    cr_expect_eq(dbg()->reading.stepping, RS_STEPPING_DIRECT);
}

Test(app, view_keys)
{
    rs_view *v = rs_app_view(app);
    key(SDLK_EQUALS, KMOD_LCTRL);
    rs_app_iterate(app, 0);
    cr_expect_float_eq(v->font_scale, RS_FONT_SCALE_STEP, 1e-12);
    key(SDLK_0, KMOD_LCTRL);
    key(SDLK_t, 0);
    key(SDLK_l, 0);
    key(SDLK_SLASH, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_expect_float_eq(v->font_scale, 1, 1e-12);
    cr_expect_eq(v->theme, RS_THEME_LIGHT);
    cr_expect_eq(v->lang, RS_LANG_PT);
    cr_expect(v->show_help);
    key(SDLK_v, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(v->preset, RS_PRESET_SIDE);
    key(SDLK_r, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(v->preset, RS_PRESET_BEHIND);
    key(SDLK_ESCAPE, 0); /* closes the help first */
    cr_expect_eq(rs_app_iterate(app, 0), 1);
    cr_expect(!v->show_help);
    key(SDLK_ESCAPE, 0);
    cr_expect_eq(rs_app_iterate(app, 0), 0, "then quits");
}

Test(app, wheel_and_drag)
{
    rs_view *v = rs_app_view(app);
    double x, y;
    cell_centre(7, 5, &x, &y);
    mouse(SDL_MOUSEMOTION, 0, x, y);
    SDL_Event ev;
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_MOUSEWHEEL;
    ev.wheel.y = 2;
    SDL_PushEvent(&ev);
    rs_app_iterate(app, 0);
    cr_expect_float_eq(v->zoom, 1.5625, 1e-9);
    /* the pixel under the pointer stays under it */
    int px, py;
    cr_expect(rs_pick_pixel(v, rs_layout_panel(W, H, RS_PANEL_IMAGE), x, y, &px, &py));
    cr_expect(px == 7 && py == 5, "(%d, %d) under the pointer", px, py);
    /* a drag in the schematic orbits it; a release there runs to nothing */
    rs_rect s = rs_layout_panel(W, H, RS_PANEL_SCHEMATIC);
    const double yaw = v->yaw, cx = s.x + s.w / 2, cy = s.y + s.h / 2;
    mouse(SDL_MOUSEMOTION, 0, cx, cy);
    mouse(SDL_MOUSEBUTTONDOWN, SDL_BUTTON_LEFT, cx, cy);
    SDL_Event m;
    memset(&m, 0, sizeof m);
    m.type = SDL_MOUSEMOTION;
    m.motion.state = SDL_BUTTON_LMASK;
    m.motion.x = (int)cx + 50;
    m.motion.y = (int)cy;
    m.motion.xrel = 50;
    SDL_PushEvent(&m);
    mouse(SDL_MOUSEBUTTONUP, SDL_BUTTON_LEFT, cx + 50, cy);
    rs_app_iterate(app, 0);
    cr_expect_float_eq(v->yaw, yaw + 0.5, 1e-9);
    cr_expect_eq(dbg()->pos, 0);
}

Test(app, actions_option_and_a_failed_action)
{
    close_app();
    char *argv[] = {SCENE16, "--size=800x600", "--actions", "F10, run-to-pixel:3:4, F11", NULL};
    cr_assert_eq(rs_app_open(&app, 4, argv), 0);
    cr_expect_eq(dbg()->pos, END(3, 4) + 1);
    rs_action bad = {.kind = RS_ACT_RUN_TO_PIXEL, .x = 99, .y = 0};
    cr_expect_eq(rs_app_apply(app, &bad), RS_ERR_USAGE);
    rs_app_iterate(app, 0);
    cr_expect(strstr(rs_app_view(app)->note, "off the"), "note: %s", rs_app_view(app)->note);
    close_app();
    char *off[] = {SCENE16, "--actions", "F10,run-to-pixel:999:5", NULL};
    cr_expect_eq(rs_app_open(&app, 3, off), 2, "a pixel off the screen is a bad action");
    cr_expect_null(app);
}

/* Object 1, the orange sphere, is hit first at (7, 5), then at (8, 5), then at
 * (7, 6) (tests/core/test_debugger.c): each F5 with Alt+1 armed stops at the next
 * of them, scripted as live. */
Test(app, actions_continue_past_a_breakpoint_as_keys_do)
{
    key(SDLK_1, KMOD_LALT);
    for (int n = 0; n < 2; n++) {
        key(SDLK_F5, 0);
        for (int i = 0; i < 400 && (i == 0 || dbg()->running); i++)
            rs_app_iterate(app, 0);
    }
    cr_expect_eq(dbg()->stop, RS_STOP_HIT);
    cr_expect_eq(dbg()->progress.x, 8, "live: the second hit");
    cr_expect_eq(dbg()->progress.y, 5);
    const long long live = dbg()->pos;
    close_app();
    const char *lists[] = {"Alt+1,F5", "Alt+1,F5,F5", "Alt+1,F5,F5,F5"};
    const int want[3][2] = {{7, 5}, {8, 5}, {7, 6}};
    for (int k = 0; k < 3; k++) {
        char *argv[] = {SCENE16, "--size=800x600", "--actions", (char *)lists[k], NULL};
        cr_assert_eq(rs_app_open(&app, 4, argv), 0);
        if (dbg()->running)
            rs_app_door(app)->tick(rs_app_core(app), 1e9); /* as a screenshot does */
        cr_expect_eq(dbg()->stop, RS_STOP_HIT, "%s", lists[k]);
        cr_expect_eq(dbg()->progress.x, want[k][0], "%s", lists[k]);
        cr_expect_eq(dbg()->progress.y, want[k][1], "%s", lists[k]);
        if (k == 1)
            cr_expect_eq(dbg()->pos, live, "scripted stops where the keys stop");
        close_app();
    }
}

/* The speed ladder 1, 2, 5, 10, ... tops out at 5×10⁶ sub-steps/s
 * (RS_DBG_SPEED_MAX): the status bar writes it as the panels write a power of
 * ten, never as printf's 5e+06. */
Test(app, the_top_speed_reads_as_a_power_of_ten)
{
    key(SDLK_F10, 0);
    for (int i = 0; i < 24; i++)
        key(SDLK_KP_PLUS, 0);
    rs_app_iterate(app, 0);
    cr_expect_eq(dbg()->settings->speed, 5e6);
    cr_expect(strstr(rs_app_view(app)->note, "5×10⁶ sub-steps/s"), "note: %s", rs_app_view(app)->note);
}

/* ---- rs_app_main's exits -------------------------------------------------- */

Test(main, a_screenshot_of_the_frame)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    char out[64];
    snprintf(out, sizeof out, "/tmp/raystep-test-app-%ld.png", (long)getpid());
    char *argv[] = {SCENE16, "--size", "800x600", "--actions", "End", "--screenshot", out, NULL};
    cr_assert_eq(rs_app_main(7, argv), 0);
    cairo_surface_t *s = cairo_image_surface_create_from_png(out);
    cr_assert_eq(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    cr_expect_eq(cairo_image_surface_get_width(s), 800);
    cr_expect_eq(cairo_image_surface_get_height(s), 600);
    cairo_surface_destroy(s);
    remove(out);
}

Test(main, bad_scene_and_bad_options_exit_2)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    char *a1[] = {"no/such.scene", NULL};
    cr_expect_eq(rs_app_main(1, a1), 2);
    char *a2[] = {SCENE16, "--stepping", "sideways", NULL};
    cr_expect_eq(rs_app_main(3, a2), 2);
    char *a3[] = {SCENE16, "--errata", "upside", NULL};
    cr_expect_eq(rs_app_main(3, a3), 2);
    char *a4[] = {SCENE16, "--actions", "F10,jump", NULL};
    cr_expect_eq(rs_app_main(3, a4), 2);
    char *a5[] = {SCENE16, "--errata", NULL};
    cr_expect_eq(rs_app_main(2, a5), 2);
}

Test(main, no_display_exits_1)
{
    unsetenv("SDL_VIDEODRIVER");
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    char *argv[] = {SCENE16, NULL};
    cr_expect_eq(rs_app_main(1, argv), 1);
}

Test(main, reading_options_reach_the_debugger)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    char *argv[] = {SCENE16, "--as-written", "--errata=row-reset", "--formula", "naive", NULL};
    cr_assert_eq(rs_app_open(&app, 5, argv), 0);
    cr_expect_eq(dbg()->reading.errata, RS_SLIP_ROW_RESET);
    cr_expect_eq(dbg()->reading.stepping, RS_STEPPING_INCREMENTAL);
    cr_expect_eq(dbg()->formula, RS_FORMULA_NAIVE);
    close_app();
}

Test(app, the_wheel_and_keys_scroll_the_equations)
{
    rs_view *v = rs_app_view(app);
    rs_rect eq = rs_layout_panel(W, H, RS_PANEL_EQUATIONS);
    mouse(SDL_MOUSEMOTION, 0, eq.x + eq.w / 2, eq.y + eq.h / 2);
    SDL_Event ev;
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_MOUSEWHEEL;
    ev.wheel.y = -1; /* towards the user: down */
    SDL_PushEvent(&ev);
    rs_app_iterate(app, 0);
    cr_expect_float_eq(v->eq_scroll, 3, 1e-9, "one notch, three lines");
    key(SDLK_PAGEUP, KMOD_LCTRL);
    rs_app_iterate(app, 0);
    cr_expect_float_eq(v->eq_scroll, -2, 1e-9);
    cr_expect_eq(dbg()->pos, 0, "Ctrl+PgUp is not PgUp: no step");
    key(SDLK_x, 0);
    rs_app_iterate(app, 0);
    cr_expect(v->eq_expand);
    key(SDLK_F10, 0);
    rs_app_iterate(app, 0);
    cr_expect_float_eq(v->eq_scroll, 0, 1e-9, "a step: the equations follow the loop again");
}

/* Shift+K shows the cost map: the lecture's 16 × 12 scene has N = 4 objects
 * and no hierarchy, so Tx·Ty·N = 768 tests, 4 at every pixel; Shift+H's
 * error map and it take turns, and Shift+K again gives the picture back. */
Test(app, shift_k_shows_the_cost_map)
{
    rs_view *v = rs_app_view(app);
    key(SDLK_k, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_assert(v->cost_view);
    cr_assert_not_null(v->cost_map);
    cr_expect_eq(v->cost_map->tests_total, 768ULL);
    cr_expect_eq(v->cost_map->lecture_tests, 768ULL);
    cr_expect_eq(v->cost_map->tests[5 * 16 + 7], 4u, "a pixel of the orange sphere");
    key(SDLK_h, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_expect(!v->cost_view, "the error map replaces it");
    cr_expect_null(v->cost_map);
    key(SDLK_k, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_expect(v->cost_view && !v->error_view, "and it the error map");
    key(SDLK_k, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_expect(!v->cost_view);
    cr_expect_null(v->cost_map);
}
