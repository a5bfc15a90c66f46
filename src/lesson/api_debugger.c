/*
 * api_debugger.c — lesson: the debugger's actions a lesson sends: stepping,
 * going back, running, breakpoints, the slips, and any action of the window
 * by its name (action(): the words of the window's command table, which the
 * program hands over, rs_lesson_use_words).
 *
 * Every stepping function is an rs_action sent to the debugger, exactly as
 * a key of the window sends it, so a lesson can do what a teacher can.
 */
#include <limits.h>
#include <stdio.h>

#include "lesson/api_internal.h"

/* The state of l's core, or the Lua error that there is none yet. */
static const rs_core_state *need_core(lua_State *L, rs_lesson *l)
{
    if (!l->core)
        luaL_error(L, "%s", tr(L, N_("no scene yet: call scene() or scene_text() first")));
    rs_sandbox_spend(L, l, 0);
    return l->door->state(l->core);
}

/* The work of an action the budget has not counted yet: its sub-steps
 * moved, forwards or back (going back replays up to them), beyond what the
 * core's questions to l->cancel have spent since the action began (work:
 * l->work then; a rebuild's counting pass moves nothing, and is counted by
 * its questions), and one for the action itself, which may move nothing
 * (the camera's steps). */
static long long unspent(const rs_lesson *l, long long from, long long to, long long work)
{
    const long long moved = to > from ? to - from : from - to;
    const long long spent = l->work - work;
    return 1 + (moved > spent ? moved - spent : 0);
}

void rs_api_act(lua_State *L, rs_lesson *l, rs_action a)
{
    const rs_core_state *s = need_core(L, l);
    const long long from = s->pos, work = l->work;
    l->touched = 1;
    if (l->door->apply(l->core, &a) != RS_OK) {
        rs_sandbox_spend(L, l, unspent(l, from, s->pos, work)); /* a rebuild the budget stopped */
        char m[1200];
        rs_api_core_text(l, &s->error, 0, m, sizeof m);
        luaL_error(L, "%s", m);
    }
    /* continue (run()): headless, the run goes to its stop at once, in
     * slices of 10⁴ sub-steps between which the budget is looked at: to a
     * breakpoint can be a whole frame, about a second in quad */
    const double slice = 1e4 / (s->settings->animate ? s->settings->speed : RS_DBG_SPEED_FULL);
    while (s->running) {
        l->door->tick(l->core, slice);
        if (s->running)
            rs_sandbox_spend(L, l, 0);
    }
    rs_sandbox_spend(L, l, unspent(l, from, s->pos, work)); /* and a move the budget cut short */
}

/* Repeats action k n times (the optional first argument, default 1). */
static int repeat(lua_State *L, rs_action_kind k)
{
    lua_Integer n = luaL_optinteger(L, 1, 1);
    rs_lesson *l = self(L);
    if (n < 0 || n > 1000000) {
        char m[128];
        snprintf(m, sizeof m, tr(L, N_("a count from 0 to 1000000, not %lld")), (long long)n);
        return luaL_error(L, "%s", m);
    }
    for (lua_Integer i = 0; i < n; i++)
        rs_api_act(L, l, action(k));
    return 0;
}

static int l_step_into(lua_State *L) { return repeat(L, RS_ACT_STEP_INTO); }
static int l_step_over(lua_State *L) { return repeat(L, RS_ACT_STEP_OVER); }
static int l_step_out(lua_State *L) { return repeat(L, RS_ACT_STEP_OUT); }
static int l_next_row(lua_State *L) { return repeat(L, RS_ACT_NEXT_ROW); }
static int l_run_to_end(lua_State *L) { return repeat(L, RS_ACT_RUN_TO_END); }
static int l_back(lua_State *L) { return repeat(L, RS_ACT_BACK_SUB); }
static int l_back_pixel(lua_State *L) { return repeat(L, RS_ACT_BACK_PIXEL); }
static int l_back_row(lua_State *L) { return repeat(L, RS_ACT_BACK_ROW); }
static int l_back_to_start(lua_State *L) { return repeat(L, RS_ACT_BACK_FRAME); }
static int l_run(lua_State *L) { return repeat(L, RS_ACT_CONTINUE); }
static int l_break_edge(lua_State *L) { return repeat(L, RS_ACT_BREAK_EDGE); }
static int l_break_neg_root(lua_State *L) { return repeat(L, RS_ACT_BREAK_NEG_ROOT); }
static int l_break_nan(lua_State *L) { return repeat(L, RS_ACT_BREAK_NAN); }
static int l_clear_breaks(lua_State *L) { return repeat(L, RS_ACT_BREAK_CLEAR); }

/* run_to_pixel(x, y), break_at(x, y): a pixel an int cannot hold is off
 * every screen, and said so in full rather than narrowed (2^32 + 3 is not 3). */
static int xy_action(lua_State *L, rs_action_kind k)
{
    rs_action a = action(k);
    const lua_Integer x = luaL_checkinteger(L, 1), y = luaL_checkinteger(L, 2);
    rs_lesson *l = self(L);
    if (x < INT_MIN || x > INT_MAX || y < INT_MIN || y > INT_MAX) {
        const rs_core_state *s = need_core(L, l);
        char m[160];
        snprintf(m, sizeof m, tr(L, N_("pixel (%lld, %lld) is off the %d×%d screen")), (long long)x,
                 (long long)y, s->Tx, s->Ty);
        return luaL_error(L, "%s", m);
    }
    a.x = (int)x;
    a.y = (int)y;
    rs_api_act(L, l, a);
    return 0;
}

static int l_run_to_pixel(lua_State *L) { return xy_action(L, RS_ACT_RUN_TO_PIXEL); }
static int l_break_at(lua_State *L) { return xy_action(L, RS_ACT_BREAK_PIXEL); }

static int l_break_hit(lua_State *L)
{
    rs_action a = action(RS_ACT_BREAK_HIT);
    const lua_Integer k = luaL_checkinteger(L, 1);
    rs_lesson *l = self(L);
    if (k < 0 || k > INT_MAX) {
        const rs_core_state *s = need_core(L, l);
        char m[128];
        snprintf(m, sizeof m, tr(L, N_("no object %lld (the scene has %d)")), (long long)k, s->nobjects);
        return luaL_error(L, "%s", m);
    }
    a.index = (int)k;
    rs_api_act(L, l, a);
    return 0;
}

/* toggle_slip("row-reset"): a slip by its option name, as keys 1-4 do. */
static int l_toggle_slip(lua_State *L)
{
    const char *name = luaL_checkstring(L, 1);
    unsigned bits;
    if (rs_errata_parse(name, &bits, NULL) != RS_OK || bits == 0 || (bits & (bits - 1)))
        return luaL_error(L, tr(L, N_("toggle_slip: '%s' is not one slip (row-reset, upside-down, "
                             "square-screen, corner-rays)")), name);
    rs_action a = action(RS_ACT_TOGGLE_SLIP);
    for (a.index = 0; !(bits & (1u << a.index)); a.index++)
        ;
    rs_api_act(L, self(L), a);
    return 0;
}

/* camera("DXTV"): to the step of the camera's construction just after that
 * vector is built (step.h's names, as --camera takes them); camera()
 * returns the step shown, "VV0" once the camera is built. */
static int l_camera(lua_State *L)
{
    rs_lesson *l = self(L);
    if (lua_isnoneornil(L, 1)) {
        lua_pushstring(L, rs_cam_step_name(need_core(L, l)->camera));
        return 1;
    }
    const char *name = luaL_checkstring(L, 1);
    const int step = rs_cam_step_parse(name);
    if (step <= RS_CAM_DATA)
        return luaL_error(L, tr(L, N_("camera: '%s' is not a step of the camera (VV, DXTV, DYTV, RX, "
                                      "DXTF, DYTF, VV1, VV0)")),
                          name);
    rs_action a = action(RS_ACT_CAMERA);
    a.index = step;
    rs_api_act(L, l, a);
    return 0;
}

static rs_lesson_words_fn words; /* rs_lesson_use_words */

void rs_lesson_use_words(rs_lesson_words_fn fn) { words = fn; }

/* action("step-into"), action("run-to-pixel:3:4"): any action of the
 * window by the name --actions and the key help use. */
static int l_action(lua_State *L)
{
    size_t len;
    const char *w = luaL_checklstring(L, 1, &len);
    rs_lesson *l = self(L);
    rs_action a;
    rs_lesson_word what = RS_WORD_DEBUGGER;
    rs_error e;
    const rs_status st = words ? words(w, len, &l->view, &a, &what, &e) : rs_action_parse(w, len, &a, &e);
    if (st != RS_OK) {
        char m[1200];
        rs_api_core_text(l, &e, 0, m, sizeof m);
        return luaL_error(L, tr(L, N_("action: %s")), m);
    }
    if (what == RS_WORD_ELSEWHERE)
        return luaL_error(L, tr(L, N_("action: '%s' has no meaning in a lesson")), w);
    if (what == RS_WORD_VIEW)
        return 0;
    if (a.kind == RS_ACT_PAUSE || a.kind == RS_ACT_SPEED_UP || a.kind == RS_ACT_SPEED_DOWN)
        return 0; /* a lesson runs to its stops at once: no speed, nothing to pause */
    rs_api_act(L, l, a);
    return 0;
}

const luaL_Reg rs_api_debugger_fns[] = {
    {"action", l_action},            {"step_into", l_step_into},
    {"step_over", l_step_over},      {"step_out", l_step_out},
    {"next_row", l_next_row},        {"run_to_end", l_run_to_end},
    {"back", l_back},                {"back_pixel", l_back_pixel},
    {"back_row", l_back_row},        {"back_to_start", l_back_to_start},
    {"run", l_run},                  {"run_to_pixel", l_run_to_pixel},
    {"break_at", l_break_at},        {"break_hit", l_break_hit},
    {"break_edge", l_break_edge},    {"break_neg_root", l_break_neg_root},
    {"break_nan", l_break_nan},      {"clear_breaks", l_clear_breaks},
    {"toggle_slip", l_toggle_slip},  {"camera", l_camera},
    {NULL, NULL},
};
