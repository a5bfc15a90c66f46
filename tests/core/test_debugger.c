/*
 * test_debugger.c — the debugger's controller: every action, stepping both
 * ways at every size, running at a speed, each kind of breakpoint on pixels
 * worked out by hand, and slip toggles that re-run to the same pixel.
 *
 * The 16 × 12 lecture scene (scenes/lecture-16x12.scene) has 4 objects (the
 * ground plane 0, the orange sphere 1 at Pa, the blue sphere 2, the green
 * sphere 3), so every pixel takes 4 + 3 = 7 sub-steps and the frame 1344.
 * Its picture, worked from the camera (VV = Pa − Po = (−4, −2, −10),
 * DXTF = (0.734, 0, −0.294), DYTF = (0.054, −0.777, 0.134), V(0,0) = S =
 * (−9.800, 2.275, −8.535)): V.y = 2.275 − 0.777·y is positive in rows 0–2,
 * so those rays rise from Po (y = 3) and meet the ground only behind the
 * observer (a root s < 0), and negative from row 3 on (the ground). The
 * screen's centre (7.5, 5.5) looks at Pa, the orange sphere's centre, whose
 * disc (about 2.8 pixels wide) covers (7..8, 5..6). Left of it and further
 * away, the blue sphere covers (5..6, 5) and (6, 6); in front, the green one
 * (9..10, 7):
 *
 *     rows 0-2  ................
 *     rows 3-4  0000000000000000
 *     row  5    0000022110000000
 *     row  6    0000002110000000
 *     row  7    0000000003300000
 *     rows 8-11 0000000000000000
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/debugger.h"
#include "core/render.h"
#include "prec.h"

#define SCENE16 "scenes/lecture-16x12.scene"
#define PP 7               /* sub-steps per pixel */
#define TOTAL (PP * 16 * 12)
#define END(x, y) ((long long)((y) * 16 + (x) + 1) * PP) /* just after pixel (x, y) is written */

static rs_scene scene;
static rs_debugger dbg;

static void load(const char *path)
{
    rs_error e;
    cr_assert_eq(rs_scene_load(&scene, path, &e), RS_OK, "%s: %s", path, e.msg);
    cr_assert_eq(rs_debugger_init(&dbg, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK,
                 "%s", e.msg);
}

static void load16(void) { load(SCENE16); }

static void load_text(const char *text)
{
    rs_error e;
    cr_assert_eq(rs_scene_parse(&scene, text, strlen(text), "test.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_debugger_init(&dbg, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK,
                 "%s", e.msg);
}

static void unload(void)
{
    rs_debugger_free(&dbg);
    rs_scene_free(&scene);
}

static rs_status act(rs_action_kind k)
{
    rs_action a = {.kind = k, .x = -1, .y = -1, .index = -1};
    return rs_debugger_apply(&dbg, &a);
}

static rs_status act_at(rs_action_kind k, int x, int y)
{
    rs_action a = {.kind = k, .x = x, .y = y};
    return rs_debugger_apply(&dbg, &a);
}

static rs_status act_index(rs_action_kind k, int index)
{
    rs_action a = {.kind = k, .index = index};
    return rs_debugger_apply(&dbg, &a);
}

static void expect_current(int x, int y)
{
    int cx, cy;
    rs_stepper_current(&dbg.st, &cx, &cy);
    cr_expect(cx == x && cy == y, "current pixel (%d, %d), expected (%d, %d)", cx, cy, x, y);
}

static uint32_t px(int x, int y) { return dbg.st.image.px[y * 16 + x]; }

/* ---- stepping forwards ---------------------------------------------------- */

TestSuite(forward, .init = load16, .fini = unload);

Test(forward, starts_paused_at_zero)
{
    cr_expect_eq(dbg.st.pos, 0);
    cr_expect_eq(dbg.st.total, TOTAL);
    cr_expect_eq(dbg.running, 0);
    cr_expect_eq(dbg.settings.speed, RS_DBG_SPEED_DEFAULT);
    expect_current(-1, -1);
}

Test(forward, step_into_walks_the_sub_steps_of_a_pixel)
{
    /* BUILD_V, then the ground: rising ray, root behind the observer */
    act(RS_ACT_STEP_INTO);
    cr_expect_eq(dbg.st.pos, 1);
    cr_expect_eq(dbg.st.phase, RS_PHASE_TEST);
    cr_expect_eq(dbg.events, RS_EV_STEP);
    act(RS_ACT_STEP_INTO);
    cr_expect_eq(dbg.st.pos, 2);
    cr_expect_eq(dbg.events, RS_EV_STEP | RS_EV_NEG_ROOT);
    for (int i = 0; i < 3; i++)
        act(RS_ACT_STEP_INTO); /* the three spheres: all missed */
    cr_expect_eq(dbg.st.phase, RS_PHASE_CHOOSE);
    act(RS_ACT_STEP_INTO);
    cr_expect_eq(dbg.st.winner, -1);
    act(RS_ACT_STEP_INTO);
    cr_expect_eq(dbg.st.pos, 7);
    cr_expect_eq(dbg.events, RS_EV_STEP | RS_EV_PIXEL);
    cr_expect_eq(px(0, 0), rs_color_pack(scene.background));
}

Test(forward, step_over_goes_pixel_by_pixel)
{
    act(RS_ACT_STEP_OVER);
    cr_expect_eq(dbg.st.pos, END(0, 0));
    expect_current(0, 0);
    act(RS_ACT_STEP_INTO);
    act(RS_ACT_STEP_OVER); /* from inside pixel 1: to its end */
    cr_expect_eq(dbg.st.pos, END(1, 0));
    cr_expect(rs_stepper_written(&dbg.st, 1, 0));
    cr_expect(!rs_stepper_written(&dbg.st, 2, 0));
}

Test(forward, step_out_finishes_the_pixel_and_only_that)
{
    act(RS_ACT_STEP_INTO);
    act(RS_ACT_STEP_INTO);
    act(RS_ACT_STEP_OUT);
    cr_expect_eq(dbg.st.pos, END(0, 0));
    act(RS_ACT_STEP_OUT); /* nothing left to finish */
    cr_expect_eq(dbg.st.pos, END(0, 0));
}

Test(forward, next_row_keeps_the_column_and_run_to_end)
{
    act(RS_ACT_NEXT_ROW); /* from the start: pixel (0, 0) written */
    cr_expect_eq(dbg.st.pos, END(0, 0));
    cr_expect_eq(dbg.events, RS_EV_STEP | RS_EV_PIXEL);
    act(RS_ACT_STEP_OVER);
    act(RS_ACT_NEXT_ROW); /* from the end of (1, 0): the end of (1, 1) */
    cr_expect_eq(dbg.st.pos, END(1, 1));
    act(RS_ACT_STEP_INTO);
    act(RS_ACT_STEP_INTO); /* inside (2, 1), after its test of object 0 */
    act(RS_ACT_NEXT_ROW);
    cr_expect_eq(dbg.st.pos, END(1, 2) + 2, "the same sub-step of (2, 2)");
    for (int i = 0; i < 9; i++)
        act(RS_ACT_NEXT_ROW);
    cr_expect_eq(dbg.st.pos, END(1, 11) + 2);
    act(RS_ACT_NEXT_ROW); /* below the last row: the frame's end */
    cr_expect_eq(dbg.st.pos, TOTAL);
    act(RS_ACT_RUN_TO_END);
    cr_expect_eq(dbg.st.pos, TOTAL);
    cr_expect_eq(dbg.events, RS_EV_STEP | RS_EV_PIXEL | RS_EV_ROW | RS_EV_FRAME);
    act(RS_ACT_STEP_INTO); /* past the end: stays */
    cr_expect_eq(dbg.st.pos, TOTAL);
}

Test(forward, the_picture_is_the_hand_worked_one)
{
    static const char *const rows[12] = {
        "................", "................", "................", "0000000000000000",
        "0000000000000000", "0000022110000000", "0000002110000000", "0000000003300000",
        "0000000000000000", "0000000000000000", "0000000000000000", "0000000000000000"};
    const uint32_t color[4] = {0x8C8C8C, 0xE69F00, 0x56B4E9, 0x009E73};
    act(RS_ACT_RUN_TO_END);
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 16; x++) {
            uint32_t want = rows[y][x] == '.' ? rs_color_pack(scene.background)
                                              : color[rows[y][x] - '0'];
            cr_expect_eq(px(x, y), want, "pixel (%d, %d) = %06x, expected %06x", x, y, px(x, y),
                         want);
        }
}

Test(forward, run_to_pixel_lands_after_its_write)
{
    cr_expect_eq(act_at(RS_ACT_RUN_TO_PIXEL, 3, 4), RS_OK);
    cr_expect_eq(dbg.st.pos, END(3, 4));
    expect_current(3, 4);
    cr_expect_eq(dbg.st.winner, 0);
    cr_expect_eq(act_at(RS_ACT_RUN_TO_PIXEL, 1, 0), RS_OK); /* backwards too */
    cr_expect_eq(dbg.st.pos, END(1, 0));
    cr_expect_eq(act_at(RS_ACT_RUN_TO_PIXEL, 16, 0), RS_ERR_USAGE);
    cr_expect(strstr(dbg.error.msg, "(16, 0) is off the 16×12 screen"), "%s", dbg.error.msg);
    cr_expect_eq(act_at(RS_ACT_RUN_TO_PIXEL, 0, -1), RS_ERR_USAGE);
    cr_expect_eq(dbg.st.pos, END(1, 0));
}

Test(forward, none_leaves_the_debugger_alone)
{
    act(RS_ACT_STEP_OVER);
    cr_expect_eq(act(RS_ACT_NONE), RS_OK);
    cr_expect_eq(dbg.st.pos, END(0, 0));
    cr_expect_eq(act((rs_action_kind)RS_ACT_COUNT), RS_ERR_USAGE, "no action past the last");
    cr_expect_eq(dbg.st.pos, END(0, 0));
}

/* ---- stepping backwards --------------------------------------------------- */

/* What a plain forward run has at every position, to compare going back with. */
typedef struct snap {
    vec3 V;
    int x, y, k, winner;
    rs_phase phase;
    uint32_t color;
} snap;

static snap ref[TOTAL + 1];

static snap take(const rs_stepper *st)
{
    snap s = {st->V, st->x, st->y, st->k, st->winner, st->phase, st->color};
    return s;
}

static void record_forward(void)
{
    load16();
    rs_stepper st;
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, NULL), RS_OK);
    for (int i = 0; i <= TOTAL; i++) {
        ref[i] = take(&st);
        rs_stepper_step(&st);
    }
    rs_stepper_free(&st);
}

/* `color` means something from CHOOSE on: before it, in a pixel's tests, it
 * is not compared. */
static void expect_state_of(long long pos)
{
    cr_assert_eq(dbg.st.pos, pos);
    snap s = take(&dbg.st);
    const snap *r = &ref[pos];
    cr_expect(s.V.x == r->V.x && s.V.y == r->V.y && s.V.z == r->V.z && /* not memcmp: long double has padding */ s.x == r->x && s.y == r->y &&
                  s.phase == r->phase && s.winner == r->winner &&
                  (s.color == r->color || s.phase == RS_PHASE_TEST || s.phase == RS_PHASE_CHOOSE) &&
                  (s.phase != RS_PHASE_TEST || s.k == r->k),
              "state at %lld differs from the forward run's: x %d/%d y %d/%d phase %d/%d "
              "winner %d/%d color %06x/%06x k %d/%d",
              pos, s.x, r->x, s.y, r->y, s.phase, r->phase, s.winner, r->winner, s.color,
              r->color, s.k, r->k);
}

TestSuite(backward, .init = record_forward, .fini = unload);

Test(backward, by_sub_step_from_the_end_to_the_start)
{
    act(RS_ACT_RUN_TO_END);
    for (long long p = TOTAL - 1; p >= 0; p--) {
        act(RS_ACT_BACK_SUB);
        expect_state_of(p);
    }
    act(RS_ACT_BACK_SUB);
    cr_expect_eq(dbg.st.pos, 0);
}

Test(backward, by_pixel_from_the_end_to_the_start)
{
    act(RS_ACT_RUN_TO_END);
    int steps = 0;
    while (dbg.st.pos > 0) {
        long long was = dbg.st.pos;
        act(RS_ACT_BACK_PIXEL);
        steps++;
        cr_assert_eq(dbg.st.pos, was - PP);
        expect_state_of(dbg.st.pos);
    }
    cr_expect_eq(steps, 16 * 12);
}

Test(backward, by_pixel_across_a_row_boundary)
{
    act_at(RS_ACT_RUN_TO_PIXEL, 0, 1);
    act(RS_ACT_BACK_PIXEL);
    cr_expect_eq(dbg.st.pos, END(15, 0));
    expect_current(15, 0);
    expect_state_of(END(15, 0));
    act(RS_ACT_STEP_INTO);
    act(RS_ACT_STEP_INTO);
    act(RS_ACT_BACK_PIXEL); /* from inside (0, 1): to the end of (15, 0) */
    cr_expect_eq(dbg.st.pos, END(15, 0));
}

Test(backward, by_row_and_to_the_frame_start)
{
    act_at(RS_ACT_RUN_TO_PIXEL, 4, 5);
    act(RS_ACT_BACK_ROW);
    cr_expect_eq(dbg.st.pos, END(4, 4));
    act(RS_ACT_BACK_ROW);
    cr_expect_eq(dbg.st.pos, END(4, 3));
    expect_state_of(END(4, 3));
    cr_expect(!rs_stepper_written(&dbg.st, 5, 3));
    for (int i = 0; i < 4; i++)
        act(RS_ACT_BACK_ROW);
    cr_expect_eq(dbg.st.pos, 0);
    act(RS_ACT_RUN_TO_END);
    act(RS_ACT_BACK_FRAME);
    cr_expect_eq(dbg.st.pos, 0);
    expect_state_of(0);
}

Test(backward, forward_again_after_going_back_matches)
{
    act(RS_ACT_RUN_TO_END);
    act(RS_ACT_BACK_ROW);
    act(RS_ACT_BACK_SUB);
    act(RS_ACT_BACK_PIXEL);
    for (int i = 0; i < 9; i++)
        act(RS_ACT_STEP_INTO);
    expect_state_of(dbg.st.pos);
    act(RS_ACT_RUN_TO_END);
    rs_image im;
    rs_camera c;
    cr_assert_eq(rs_scene_camera(&scene, rs_reading_fixed(), &c, NULL), RS_OK);
    cr_assert_eq(rs_image_init(&im, 16, 12, NULL), RS_OK);
    rs_render(&scene, &c, RS_FORMULA_STABLE, &im, NULL);
    cr_expect(memcmp(im.px, dbg.st.image.px, sizeof(uint32_t) * 16 * 12) == 0);
    rs_image_free(&im);
}

/* ---- running -------------------------------------------------------------- */

TestSuite(running, .init = load16, .fini = unload);

Test(running, down_then_up_returns_from_anywhere)
{
    const long long starts[] = {0, 1, END(0, 0), END(3, 4) + 3, END(15, 7), END(9, 10) + 5};
    for (size_t i = 0; i < sizeof starts / sizeof starts[0]; i++) {
        rs_stepper_seek(&dbg.st, starts[i]);
        act(RS_ACT_NEXT_ROW);
        act(RS_ACT_BACK_ROW);
        cr_expect_eq(dbg.st.pos, starts[i],
                     "Down then Up from %lld", starts[i]);
    }
}

Test(running, ticks_execute_speed_times_seconds)
{
    act(RS_ACT_ANIMATE);
    cr_expect_eq(dbg.running, 1);
    cr_expect_eq(rs_debugger_tick(&dbg, 0.5), 1); /* 20 sub-steps/s · 0.5 s */
    cr_expect_eq(dbg.st.pos, 10);
    cr_expect_eq(rs_debugger_tick(&dbg, 0.025), 0); /* half a sub-step: owed */
    cr_expect_eq(rs_debugger_tick(&dbg, 0.025), 1);
    cr_expect_eq(dbg.st.pos, 11);
    act(RS_ACT_PAUSE);
    cr_expect_eq(dbg.running, 0);
    cr_expect_eq(dbg.stop, RS_STOP_PAUSED);
    cr_expect_eq(rs_debugger_tick(&dbg, 1), 0);
    cr_expect_eq(dbg.st.pos, 11);
}

Test(running, run_pause_toggles_and_a_step_pauses)
{
    act(RS_ACT_RUN_PAUSE);
    cr_expect_eq(dbg.running, 1);
    cr_expect_eq(dbg.settings.animate, 1, "Space is the slow, visible run");
    act(RS_ACT_RUN_PAUSE);
    cr_expect_eq(dbg.running, 0);
    act(RS_ACT_CONTINUE);
    act(RS_ACT_STEP_OVER);
    cr_expect_eq(dbg.running, 0);
}

Test(running, continue_runs_at_full_speed_to_a_breakpoint)
{
    /* One tick of one second at full speed covers more than a whole 16×12
     * frame; animated, it is 20 sub-steps. */
    act_at(RS_ACT_BREAK_PIXEL, 14, 11);
    act(RS_ACT_CONTINUE);
    cr_expect_eq(dbg.settings.animate, 0);
    rs_debugger_tick(&dbg, 1.0);
    cr_expect_eq(dbg.stop, RS_STOP_PIXEL);
    cr_expect_eq(dbg.running, 0);
    cr_expect(dbg.st.x == 14 && dbg.st.y == 11);
    act(RS_ACT_BACK_FRAME); /* to the lecture's data: the camera is built again first */
    act(RS_ACT_ANIMATE);
    rs_debugger_tick(&dbg, 1.0);
    cr_expect_eq(dbg.camera, RS_CAM_STEPS, "its 8 steps");
    cr_expect_eq(dbg.st.pos, 20 - RS_CAM_STEPS, "then the scan's");
    cr_expect_eq(dbg.running, 1);
}

Test(running, stops_at_the_frame_end_and_continue_restarts)
{
    act(RS_ACT_CONTINUE);
    rs_debugger_tick(&dbg, 1e6);
    cr_expect_eq(dbg.st.pos, TOTAL);
    cr_expect_eq(dbg.running, 0);
    cr_expect_eq(dbg.stop, RS_STOP_FRAME_END);
    act(RS_ACT_CONTINUE);
    cr_expect_eq(dbg.st.pos, 0);
    cr_expect_eq(dbg.running, 1);
}

Test(running, the_speed_ladder)
{
    act(RS_ACT_SPEED_UP);
    cr_expect_eq(dbg.settings.speed, 50);
    act(RS_ACT_SPEED_UP);
    cr_expect_eq(dbg.settings.speed, 100);
    for (int i = 0; i < 6; i++)
        act(RS_ACT_SPEED_DOWN);
    cr_expect_eq(dbg.settings.speed, 1);
    act(RS_ACT_SPEED_DOWN);
    cr_expect_eq(dbg.settings.speed, RS_DBG_SPEED_MIN);
    for (int i = 0; i < 40; i++)
        act(RS_ACT_SPEED_UP);
    cr_expect_eq(dbg.settings.speed, RS_DBG_SPEED_MAX);
}

/* ---- breakpoints ---------------------------------------------------------- */

TestSuite(breaks, .init = load16, .fini = unload);

Test(breaks, pixel_stops_after_its_build_v)
{
    cr_expect_eq(act_at(RS_ACT_BREAK_PIXEL, 3, 4), RS_OK);
    cr_expect(rs_debugger_breaks_at(&dbg, 3, 4));
    rs_debugger_run(&dbg, TOTAL);
    cr_expect_eq(dbg.stop, RS_STOP_PIXEL);
    cr_expect_eq(dbg.st.pos, END(3, 4) - PP + 1);
    expect_current(3, 4);
    cr_expect_eq(dbg.st.phase, RS_PHASE_TEST);
    rs_debugger_run(&dbg, TOTAL); /* no other: to the end */
    cr_expect_eq(dbg.stop, RS_STOP_NONE);
    cr_expect_eq(dbg.st.pos, TOTAL);
    act_at(RS_ACT_BREAK_PIXEL, 3, 4); /* toggled off */
    cr_expect(!rs_debugger_breaks_at(&dbg, 3, 4));
}

/* The settings a reload or Shift+P carries: copied whole from one debugger
 * to a fresh one, it runs and stops as the first did. */
Test(breaks, settings_move_to_a_fresh_debugger)
{
    act_at(RS_ACT_BREAK_PIXEL, 3, 4);
    act_at(RS_ACT_BREAK_PIXEL, 9, 2);
    act_index(RS_ACT_BREAK_HIT, 1);
    act(RS_ACT_BREAK_EDGE);
    act(RS_ACT_ANIMATE);
    act(RS_ACT_SPEED_UP);
    const rs_dbg_settings s = dbg.settings;
    cr_expect_eq(s.npixel, 2);
    cr_expect_eq(s.hit_mask, 1ULL << 1);
    rs_debugger fresh;
    rs_error e;
    cr_assert_eq(rs_debugger_init(&fresh, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    cr_expect(!rs_debugger_armed(&fresh));
    fresh.settings = s;
    cr_expect(rs_debugger_breaks_at(&fresh, 3, 4) && rs_debugger_breaks_at(&fresh, 9, 2));
    cr_expect(!rs_debugger_breaks_at(&fresh, 4, 3));
    cr_expect(fresh.settings.on_edge && !fresh.settings.on_neg_root && !fresh.settings.on_nan);
    cr_expect(fresh.settings.animate, "A was the last run asked for");
    cr_expect_eq(fresh.settings.speed, 50, "one rung of 1-2-5 above the default 20");
    /* both from the start at full speed: the same stop, for the same reason */
    act(RS_ACT_BACK_FRAME);
    rs_action run = {.kind = RS_ACT_CONTINUE, .x = -1, .y = -1, .index = -1};
    cr_assert_eq(rs_debugger_apply(&dbg, &run), RS_OK);
    cr_assert_eq(rs_debugger_apply(&fresh, &run), RS_OK);
    rs_debugger_tick(&dbg, 1e9);
    rs_debugger_tick(&fresh, 1e9);
    cr_expect(dbg.stop != RS_STOP_NONE && dbg.stop != RS_STOP_FRAME_END, "a breakpoint stopped it");
    cr_expect_eq(fresh.stop, dbg.stop);
    cr_expect_eq(fresh.st.pos, dbg.st.pos);
    rs_debugger_free(&fresh);
}

Test(breaks, pixel_at_the_current_one_and_through_ticks)
{
    act_at(RS_ACT_RUN_TO_PIXEL, 2, 0);
    act(RS_ACT_BREAK_PIXEL); /* x < 0: the current pixel */
    cr_expect(rs_debugger_breaks_at(&dbg, 2, 0));
    act(RS_ACT_BACK_FRAME);
    act(RS_ACT_CONTINUE);
    rs_debugger_tick(&dbg, 1e6);
    cr_expect_eq(dbg.running, 0);
    cr_expect_eq(dbg.stop, RS_STOP_PIXEL);
    cr_expect_eq(dbg.st.pos, 2 * PP + 1);
}

Test(breaks, hit_of_the_orange_sphere)
{
    cr_expect_eq(act_index(RS_ACT_BREAK_HIT, 1), RS_OK);
    const int want[3][2] = {{7, 5}, {8, 5}, {7, 6}};
    for (int i = 0; i < 3; i++) {
        rs_debugger_run(&dbg, TOTAL);
        cr_expect_eq(dbg.stop, RS_STOP_HIT);
        cr_expect_eq(dbg.stop_object, 1);
        /* BUILD_V, the ground, then object 1 */
        cr_expect_eq(dbg.st.pos, END(want[i][0], want[i][1]) - PP + 3);
        expect_current(want[i][0], want[i][1]);
    }
    cr_expect_eq(act_index(RS_ACT_BREAK_HIT, 4), RS_ERR_USAGE);
}

Test(breaks, edges_where_the_winner_changes_along_a_row)
{
    const int want[8][3] = {{5, 5, 2}, {7, 5, 1}, {9, 5, 0}, {6, 6, 2},
                            {7, 6, 1}, {9, 6, 0}, {9, 7, 3}, {11, 7, 0}};
    act(RS_ACT_BREAK_EDGE);
    for (int i = 0; i < 8; i++) {
        rs_debugger_run(&dbg, TOTAL);
        cr_expect_eq(dbg.stop, RS_STOP_EDGE, "stop %d", i);
        cr_expect_eq(dbg.st.pos, END(want[i][0], want[i][1]), "stop %d at %lld", i, dbg.st.pos);
        cr_expect_eq(dbg.stop_object, want[i][2]);
    }
    rs_debugger_run(&dbg, TOTAL);
    cr_expect_eq(dbg.stop, RS_STOP_NONE);
}

Test(breaks, edge_after_stepping_into_the_row)
{
    /* the left neighbour's winner is found again after a jump mid-pixel */
    act_at(RS_ACT_RUN_TO_PIXEL, 5, 5);
    act(RS_ACT_STEP_INTO);
    act(RS_ACT_BREAK_EDGE);
    rs_debugger_run(&dbg, TOTAL);
    cr_expect_eq(dbg.st.pos, END(7, 5)); /* (6, 5) is blue like (5, 5) */
    act_at(RS_ACT_RUN_TO_PIXEL, 6, 5);
    act(RS_ACT_STEP_INTO);
    rs_debugger_run(&dbg, TOTAL);
    cr_expect_eq(dbg.st.pos, END(7, 5));
}

Test(breaks, negative_roots_of_the_ground_in_the_sky_rows)
{
    act(RS_ACT_BREAK_NEG_ROOT);
    int stops = 0;
    for (;;) {
        rs_debugger_run(&dbg, TOTAL);
        if (dbg.stop != RS_STOP_NEG_ROOT)
            break;
        cr_expect_eq(dbg.stop_object, 0);
        cr_expect_eq(dbg.st.pos % PP, 2); /* after BUILD_V and the ground's test */
        stops++;
    }
    cr_expect_eq(stops, 3 * 16); /* every pixel of rows 0–2, and no other */
    cr_expect_eq(dbg.st.pos, TOTAL);
}

Test(breaks, clear_removes_every_kind)
{
    act_at(RS_ACT_BREAK_PIXEL, 1, 1);
    act_index(RS_ACT_BREAK_HIT, 0);
    act(RS_ACT_BREAK_EDGE);
    act(RS_ACT_BREAK_NEG_ROOT);
    act(RS_ACT_BREAK_NAN);
    act(RS_ACT_BREAK_CLEAR);
    cr_expect_eq(dbg.settings.npixel, 0);
    cr_expect_eq(dbg.settings.hit_mask, 0);
    cr_expect(!dbg.settings.on_edge && !dbg.settings.on_neg_root && !dbg.settings.on_nan);
    rs_debugger_run(&dbg, TOTAL);
    cr_expect_eq(dbg.st.pos, TOTAL);
}

Test(breaks, full_pixel_list)
{
    for (int i = 0; i < RS_DBG_PIXEL_BREAKS; i++)
        cr_assert_eq(act_at(RS_ACT_BREAK_PIXEL, i % 16, i / 16), RS_OK);
    cr_expect_eq(act_at(RS_ACT_BREAK_PIXEL, 0, 5), RS_ERR_USAGE);
    cr_expect_eq(act_at(RS_ACT_BREAK_PIXEL, 0, 12), RS_ERR_USAGE);
}

/* A sphere of radius HUGE_TEXT (1e200 in double): r² overflows to +inf, so
 * c = f·f − r² = −inf and, with q = ∓inf, the root c/q is −inf/∓inf = NaN
 * at the very first test. The scene parser refuses such a radius (its
 * limit, precision.h), so it is set after parsing: the breakpoint is for
 * what gets past every check. */
Test(nan_scene, stops_at_the_first_nan)
{
    const char *text = "observer 0 0 10\ntarget 0 0 0\nangle 60\nscreen 4 2\nup 0 1 0\n"
                       "sphere center 0 0 0 radius 1 color 1 0 0\n";
    rs_error e;
    cr_assert_eq(rs_scene_parse(&scene, text, strlen(text), "test.scene", &e), RS_OK, "%s", e.msg);
    scene.objects[0].u.sphere.radius = R(HUGE_TEXT);
    cr_assert_eq(rs_debugger_init(&dbg, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK,
                 "%s", e.msg);
    rs_debugger_run(&dbg, 1000);
    cr_expect_eq(dbg.st.pos, dbg.st.total, "no breakpoint armed: the whole frame");
    act(RS_ACT_BACK_FRAME);
    act(RS_ACT_BREAK_NAN);
    rs_debugger_run(&dbg, 1000);
    cr_expect_eq(dbg.stop, RS_STOP_NAN);
    cr_expect_eq(dbg.stop_object, 0);
    cr_expect_eq(dbg.st.pos, 2);
    unload();
}

/* A sphere of radius 2 at distance 10 on an 8 × 6 screen (RX = RY = 1.443):
 * its silhouette reaches 10·tan(asin 0.2) = 2.04 from the centre, so the
 * pixel centres at ±0.72 are in and those at ±2.17 are out: the 2 × 2 block
 * (3..4, 2..3). Miss→hit at x = 3, hit→miss at x = 5. */
Test(edge_scene, miss_to_hit_and_back)
{
    load_text("observer 0 0 10\ntarget 0 0 0\nangle 60\nscreen 8 6\nup 0 1 0\n"
              "sphere center 0 0 0 radius 2 color 1 0 0\n");
    act(RS_ACT_BREAK_EDGE);
    const long long pp = rs_stepper_pixel_steps(&dbg.st, 0, 0);
    const int want[4][3] = {{3, 2, 0}, {5, 2, -1}, {3, 3, 0}, {5, 3, -1}};
    for (int i = 0; i < 4; i++) {
        rs_debugger_run(&dbg, 10000);
        cr_expect_eq(dbg.stop, RS_STOP_EDGE);
        cr_expect_eq(dbg.st.pos, (want[i][1] * 8 + want[i][0] + 1) * pp);
        cr_expect_eq(dbg.stop_object, want[i][2]);
    }
    unload();
}

/* ---- the reading ---------------------------------------------------------- */

TestSuite(reading, .init = load16, .fini = unload);

/* The frame rs_render draws for the slips `errata` (stable formulas). */
static void render_with(unsigned errata, rs_stepping stepping, rs_image *im)
{
    rs_reading r = {errata, stepping};
    rs_camera c;
    cr_assert_eq(rs_scene_camera(&scene, r, &c, NULL), RS_OK);
    cr_assert_eq(rs_image_init(im, 16, 12, NULL), RS_OK);
    rs_render(&scene, &c, RS_FORMULA_STABLE, im, NULL);
}

Test(reading, upside_down_is_the_vertical_flip)
{
    act(RS_ACT_RUN_TO_END);
    uint32_t fixed[16 * 12];
    memcpy(fixed, dbg.st.image.px, sizeof fixed);
    cr_expect_eq(act_index(RS_ACT_TOGGLE_SLIP, 1), RS_OK);
    cr_expect_eq(dbg.reading.errata, RS_SLIP_UPSIDE_DOWN);
    cr_expect_eq(dbg.st.cam.reading.errata, RS_SLIP_UPSIDE_DOWN);
    cr_expect_eq(dbg.st.pos, TOTAL);
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 16; x++)
            cr_expect_eq(px(x, y), fixed[(11 - y) * 16 + x], "pixel (%d, %d)", x, y);
    act_index(RS_ACT_TOGGLE_SLIP, 1);
    cr_expect_eq(dbg.reading.errata, 0);
    cr_expect(memcmp(fixed, dbg.st.image.px, sizeof fixed) == 0);
}

Test(reading, a_slip_mid_frame_re_runs_to_the_same_position)
{
    act_at(RS_ACT_RUN_TO_PIXEL, 5, 3);
    act(RS_ACT_STEP_INTO);
    act(RS_ACT_STEP_INTO);
    const long long pos = dbg.st.pos;
    act_index(RS_ACT_TOGGLE_SLIP, 1);
    cr_expect_eq(dbg.st.pos, pos);
    expect_current(6, 3);
    /* upside down, row 3 is the fixed row 8 (ground) and rows 0–2 are the
     * fixed rows 11–9: ground too, where the fixed picture has sky */
    cr_expect_eq(px(0, 0), 0x8C8C8C);
    cr_expect(!rs_stepper_written(&dbg.st, 6, 3));
    rs_image im;
    render_with(RS_SLIP_UPSIDE_DOWN, RS_STEPPING_DIRECT, &im);
    for (int p = 0; p < 3 * 16 + 6; p++)
        cr_expect_eq(dbg.st.image.px[p], im.px[p], "pixel %d", p);
    rs_image_free(&im);
}

Test(reading, every_slip_gives_the_render_of_its_reading)
{
    for (int i = 0; i < 4; i++) {
        act(RS_ACT_RUN_TO_END);
        cr_assert_eq(act_index(RS_ACT_TOGGLE_SLIP, i), RS_OK);
        cr_expect_eq(dbg.reading.errata, 1u << i);
        rs_image im;
        render_with(1u << i, RS_STEPPING_DIRECT, &im);
        cr_expect(memcmp(im.px, dbg.st.image.px, sizeof(uint32_t) * 16 * 12) == 0, "slip %d", i);
        rs_image_free(&im);
        act_index(RS_ACT_TOGGLE_SLIP, i);
    }
    cr_expect_eq(act_index(RS_ACT_TOGGLE_SLIP, 4), RS_ERR_USAGE);
    cr_expect_eq(act_index(RS_ACT_TOGGLE_SLIP, -1), RS_ERR_USAGE);
}

Test(reading, stepping_and_formula_toggle)
{
    act_at(RS_ACT_RUN_TO_PIXEL, 8, 5);
    act(RS_ACT_TOGGLE_STEPPING);
    cr_expect_eq(dbg.reading.stepping, RS_STEPPING_INCREMENTAL);
    cr_expect_eq(dbg.st.cam.reading.stepping, RS_STEPPING_INCREMENTAL);
    cr_expect_eq(dbg.st.pos, END(8, 5));
    cr_expect_eq(dbg.st.winner, 1);
    act(RS_ACT_TOGGLE_FORMULA);
    cr_expect_eq(dbg.formula, RS_FORMULA_NAIVE);
    cr_expect_eq(dbg.st.formula, RS_FORMULA_NAIVE);
    cr_expect_eq(dbg.st.pos, END(8, 5));
    act(RS_ACT_TOGGLE_FORMULA);
    act(RS_ACT_TOGGLE_STEPPING); /* direct → incremental → kahan → direct */
    cr_expect_eq(dbg.formula, RS_FORMULA_STABLE);
    cr_expect_eq(dbg.reading.stepping, RS_STEPPING_KAHAN);
    cr_expect_eq(dbg.st.cam.reading.stepping, RS_STEPPING_KAHAN);
    cr_expect_eq(dbg.st.pos, END(8, 5));
    act(RS_ACT_TOGGLE_STEPPING);
    cr_expect_eq(dbg.reading.stepping, RS_STEPPING_DIRECT);
}

Test(reading, breakpoints_survive_a_toggle)
{
    act_at(RS_ACT_BREAK_PIXEL, 9, 9);
    act(RS_ACT_BREAK_EDGE);
    act_index(RS_ACT_TOGGLE_SLIP, 0);
    cr_expect(rs_debugger_breaks_at(&dbg, 9, 9));
    cr_expect(dbg.settings.on_edge);
}

/* ---- action names --------------------------------------------------------- */

Test(names, every_kind_round_trips)
{
    for (int k = 0; k < RS_ACT_COUNT; k++) {
        const char *name = rs_action_name((rs_action_kind)k);
        cr_assert(name, "kind %d has no name", k);
        rs_action a;
        if (k == RS_ACT_RUN_TO_PIXEL || k == RS_ACT_TOGGLE_SLIP || k == RS_ACT_BREAK_HIT ||
            k == RS_ACT_CAMERA) {
            cr_expect_eq(rs_action_parse(name, strlen(name), &a, NULL), RS_ERR_USAGE, "%s", name);
            continue;
        }
        cr_expect_eq(rs_action_parse(name, strlen(name), &a, NULL), RS_OK, "%s", name);
        cr_expect_eq((int)a.kind, k);
    }
    cr_expect_null(rs_action_name(RS_ACT_COUNT));
}

Test(names, arguments)
{
    rs_action a;
    rs_error e;
    cr_expect_eq(rs_action_parse("run-to-pixel:3:4", 16, &a, NULL), RS_OK);
    cr_expect(a.kind == RS_ACT_RUN_TO_PIXEL && a.x == 3 && a.y == 4);
    cr_expect_eq(rs_action_parse("toggle-slip:2", 13, &a, NULL), RS_OK);
    cr_expect_eq(a.index, 1, "slips are numbered from 1, as on the keys");
    cr_expect_eq(rs_action_parse("toggle-slip:corner-rays", 23, &a, NULL), RS_OK);
    cr_expect_eq(a.index, 3);
    cr_expect_eq(rs_action_parse("break-pixel", 11, &a, NULL), RS_OK);
    cr_expect(a.x < 0, "no pixel: the current one");
    cr_expect_eq(rs_action_parse("break-hit:2", 11, &a, NULL), RS_OK);
    cr_expect(a.kind == RS_ACT_BREAK_HIT && a.index == 2);
    cr_expect_eq(rs_action_parse("break-hit:2.5", 13, &a, NULL), RS_ERR_USAGE, "whole objects only");
    /* the window's words are the window's (src/app/commands.c) */
    cr_expect_eq(rs_action_parse("image-zoom:2", 12, &a, &e), RS_ERR_USAGE);
    cr_expect(strstr(e.msg, "unknown action 'image-zoom'"), "%s", e.msg);
    /* only len bytes are read */
    cr_expect_eq(rs_action_parse("step-intoXYZ", 9, &a, NULL), RS_OK);
    cr_expect_eq(a.kind, RS_ACT_STEP_INTO);
    cr_expect_eq(rs_action_parse("jump", 4, &a, &e), RS_ERR_USAGE);
    cr_expect(strstr(e.msg, "jump"), "%s", e.msg);
    cr_expect_eq(rs_action_parse("run-to-pixel:3", 14, &a, NULL), RS_ERR_USAGE);
    cr_expect_eq(rs_action_parse("run-to-pixel:3:x", 16, &a, NULL), RS_ERR_USAGE);
    cr_expect_eq(rs_action_parse("step-into:1", 11, &a, NULL), RS_ERR_USAGE);
    cr_expect_eq(rs_action_parse("break-pixel:1", 13, &a, NULL), RS_ERR_USAGE);
}

/* ---- full speed across a whole frame ----------------------------------------- */

static void load320(void) { load("scenes/lecture.scene"); }

TestSuite(full_speed, .init = load320, .fini = unload);

/* F5 on the 320 × 240 lecture scene with a breakpoint on the far side of the
 * frame: one second of host time reaches it (the frame has 537600 sub-steps,
 * far fewer than a second at RS_DBG_SPEED_FULL), where the animated run of
 * the same second has done 20. */
Test(full_speed, continue_reaches_the_far_side_of_a_320x240_frame)
{
    act_at(RS_ACT_BREAK_PIXEL, 310, 230);
    act(RS_ACT_CONTINUE);
    rs_debugger_tick(&dbg, 1.0);
    cr_expect_eq(dbg.stop, RS_STOP_PIXEL);
    cr_expect(dbg.st.x == 310 && dbg.st.y == 230, "stopped at (%d, %d)", dbg.st.x, dbg.st.y);
    cr_expect(rs_stepper_written(&dbg.st, 309, 230) && !rs_stepper_written(&dbg.st, 310, 230));
}

/* ---- the camera's construction, before the scan ----------------------------- */

TestSuite(camera, .init = load16, .fini = unload);

/* The debugger opens on the camera built, at the scan's start; back from
 * there, F11 by F11, or Home, goes into its construction, and forwards
 * again through VV, DXTV, DYTV, RX, DXTF, DYTF, VV1 and VV0 to the scan. */
Test(camera, opens_built_and_steps_through_its_construction_both_ways)
{
    cr_expect_eq(dbg.camera, RS_CAM_STEPS);
    act(RS_ACT_BACK_SUB);
    cr_expect(dbg.camera == RS_CAM_VV1 && dbg.st.pos == 0, "one step back: VV0 not built yet");
    act(RS_ACT_BACK_FRAME);
    cr_expect(dbg.camera == RS_CAM_DATA && dbg.events == 0, "Home: the data alone");
    act(RS_ACT_BACK_SUB);
    cr_expect_eq(dbg.camera, RS_CAM_DATA, "nothing before the data");
    for (int k = RS_CAM_VV; k <= RS_CAM_VV0; k++) {
        act(RS_ACT_STEP_INTO);
        cr_expect(dbg.camera == k && dbg.st.pos == 0 && dbg.events == RS_EV_STEP, "step %d", k);
    }
    act(RS_ACT_STEP_INTO);
    cr_expect(dbg.st.pos == 1 && dbg.st.last.phase == RS_PHASE_BUILD_V, "then V of pixel (0, 0)");
    act(RS_ACT_BACK_SUB);
    cr_expect(dbg.st.pos == 0 && dbg.camera == RS_CAM_VV0);
}

/* F10 from anywhere in the camera goes to pixel (0, 0) written, as from the
 * scan's start; Shift+F11 steps out of the camera, built; camera:NAME goes
 * to a step by name, and a step that is not one is refused. */
Test(camera, skipping_and_naming_its_steps)
{
    act_index(RS_ACT_CAMERA, RS_CAM_DXTV);
    cr_expect_eq(dbg.camera, RS_CAM_DXTV);
    act(RS_ACT_STEP_OVER);
    cr_expect(dbg.st.pos == END(0, 0) && dbg.camera == RS_CAM_STEPS);
    act_index(RS_ACT_CAMERA, RS_CAM_RX);
    cr_expect(dbg.st.pos == 0 && dbg.camera == RS_CAM_RX, "back from the scan into the camera");
    act(RS_ACT_STEP_OUT);
    cr_expect(dbg.st.pos == 0 && dbg.camera == RS_CAM_STEPS, "out of the camera: built");
    cr_expect_eq(act_index(RS_ACT_CAMERA, RS_CAM_STEPS + 1), RS_ERR_USAGE);
    cr_expect_eq(dbg.camera, RS_CAM_STEPS, "a refused step moves nothing");
    rs_action a;
    cr_assert_eq(rs_action_parse("camera:DYTF", 11, &a, NULL), RS_OK);
    cr_expect(a.kind == RS_ACT_CAMERA && a.index == RS_CAM_DYTF);
    cr_expect_eq(rs_action_parse("camera:W", 8, &a, NULL), RS_OK);
    cr_expect_eq(a.index, RS_CAM_RX, "the screen's size is one step: W, H, RX, RY");
    cr_expect_eq(rs_action_parse("camera:DXTX", 11, &a, NULL), RS_ERR_USAGE);
}

/* A slip toggled while the camera is built keeps the step shown, in the
 * new reading: the printed DYTV = DXTV × VV points up. */
Test(camera, a_slip_toggled_keeps_the_step)
{
    act_index(RS_ACT_CAMERA, RS_CAM_DYTV);
    cr_expect_lt(dbg.st.cam.DYTV.y, 0, "the fix's DYTV points down");
    act_index(RS_ACT_TOGGLE_SLIP, 1);
    cr_expect_eq(dbg.camera, RS_CAM_DYTV);
    cr_expect_gt(dbg.st.cam.DYTV.y, 0, "the printed DYTV points up");
}
