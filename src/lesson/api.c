/*
 * api.c — lesson: the functions a lesson script calls (docs/lessons.md).
 *
 * Layer: lesson. Depends on run.h, core/debugger.h, core/options.h,
 * draw/i18n.h, Lua 5.4.
 *
 * Every stepping function is an rs_action sent to the debugger, exactly as
 * a key of the window sends it, so a lesson can do what a teacher can.
 * Errors are Lua errors with the lesson's file and line; a failed
 * expectation or answer key is raised through the sandbox's abort, so that
 * a pcall in the script cannot hide it.
 */
#include <lauxlib.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "core/real.h"
#include "core/utf8.h"
#include "draw/i18n.h"
#include "draw/theme.h"
#include "lesson/run.h"

static rs_lesson *self(lua_State *L) { return *(rs_lesson **)lua_getextraspace(L); }

/* The runner's own message msgid (marked with N_) in the lesson's language. */
static const char *tr(lua_State *L, const char *msgid) { return rs_tr_in(self(L)->lang, msgid); }

/* A core error's message (rs_error keeps its format and arguments) in the
 * lesson's language. Hosts run a lesson in the current language (rs_lang_set),
 * whose catalogue rs_error_text can read; in any other it stays English. */
static void core_text(const rs_lesson *l, const rs_error *e, int where, char *b, size_t n)
{
    const rs_translate_fn t = l->lang == rs_lang_current() ? rs_tr : NULL;
    if (where)
        rs_error_format_tr(e, t, b, n);
    else
        rs_error_text(e, t, b, n);
}

/* ---- text in the lesson's language -------------------------------------------- */

/* The string of table t (at index idx) for the lesson's language: its code
 * ("pt_BR"), its language ("pt"), then English. A plain string is itself. */
/* Refuses a text that is not UTF-8, in whichever language it is written,
 * so `lesson --check` finds it before a class sees it garbled. */
static void check_utf8(lua_State *L, int idx, const char *what, const char *lang)
{
    size_t n;
    const char *s = lua_tolstring(L, idx, &n);
    const size_t at = rs_utf8_check(s, n);
    if (at < n) {
        char m[200]; /* Lua's own formats have no %X */
        char in[40] = "";
        if (lang)
            snprintf(in, sizeof in, tr(L, N_(" in '%.20s'")), lang);
        snprintf(m, sizeof m, tr(L, N_("%.40s: the text%s is not UTF-8 (byte %zu is 0x%02X); save the "
                                      "lesson as UTF-8")),
                 what, in, at + 1, (unsigned)(unsigned char)s[at]);
        luaL_error(L, "%s", m);
    }
}

static const char *pick(lua_State *L, rs_lesson *l, int idx, const char *what)
{
    idx = lua_absindex(L, idx);
    if (lua_type(L, idx) == LUA_TSTRING) {
        check_utf8(L, idx, what, NULL);
        return lua_tostring(L, idx);
    }
    if (lua_istable(L, idx)) {
        for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1))
            if (lua_type(L, -1) == LUA_TSTRING && lua_type(L, -2) == LUA_TSTRING)
                check_utf8(L, -1, what, lua_tostring(L, -2));
    }
    if (!lua_istable(L, idx)) {
        luaL_error(L, tr(L, N_("%s: give a text, or a table of texts by language {en = ..., pt = ...}")), what);
        return NULL;
    }
    const char *code = rs_lang_code(l->lang);
    char lang2[4] = {code[0], code[1], 0, 0};
    const char *keys[] = {code, lang2, "en"};
    for (int i = 0; i < 3; i++) {
        lua_getfield(L, idx, keys[i]);
        if (lua_type(L, -1) == LUA_TSTRING) {
            const char *s = lua_tostring(L, -1);
            lua_pop(L, 1); /* the table keeps the string alive */
            return s;
        }
        lua_pop(L, 1);
    }
    luaL_error(L, tr(L, N_("%s: no text in English (en = ...)")), what);
    return NULL;
}

static void narrate(rs_lesson *l, const char *s)
{
    l->touched = 1;
    size_t n = strlen(l->narration);
    if (n && n + 1 < sizeof l->narration)
        l->narration[n++] = '\n';
    snprintf(l->narration + n, sizeof l->narration - n, "%s", s);
}

/* ---- the debugger --------------------------------------------------------------- */

static rs_debugger *need_dbg(lua_State *L, rs_lesson *l)
{
    if (!l->have_dbg)
        luaL_error(L, "%s", tr(L, N_("no scene yet: call scene() or scene_text() first")));
    rs_sandbox_check_time(L, l);
    return &l->dbg;
}

static void act(lua_State *L, rs_lesson *l, rs_action a)
{
    rs_debugger *d = need_dbg(L, l);
    l->touched = 1;
    if (rs_debugger_apply(d, &a) != RS_OK) {
        char m[1200];
        core_text(l, &d->error, 0, m, sizeof m);
        luaL_error(L, "%s", m);
    }
    /* continue (run()): headless, the run goes to its stop at once, in
     * slices of 10⁴ sub-steps between which the wall-time guard looks: to a
     * breakpoint can be a whole frame, about a second in quad */
    const double slice = 1e4 / (d->animate ? d->speed : RS_DBG_SPEED_FULL);
    while (d->running) {
        rs_debugger_tick(d, slice);
        const int more = d->running;
        d->running = 0; /* stopped, should the guard end the run here */
        if (more)
            rs_sandbox_check_time(L, l);
        d->running = more;
    }
}

static rs_action action(rs_action_kind k)
{
    rs_action a = {.kind = k, .x = -1, .y = -1, .index = -1, .mx = -1, .my = -1};
    return a;
}

/* Repeats action k n times (the optional first argument, default 1). */
static int repeat(lua_State *L, rs_action_kind k)
{
    lua_Integer n = luaL_optinteger(L, 1, 1);
    rs_lesson *l = self(L);
    if (n < 0 || n > 1000000)
        return luaL_error(L, tr(L, N_("a count from 0 to 1000000, not %d")), (int)n);
    for (lua_Integer i = 0; i < n; i++)
        act(L, l, action(k));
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

static int xy_action(lua_State *L, rs_action_kind k)
{
    rs_action a = action(k);
    a.x = (int)luaL_checkinteger(L, 1);
    a.y = (int)luaL_checkinteger(L, 2);
    act(L, self(L), a);
    return 0;
}

static int l_run_to_pixel(lua_State *L) { return xy_action(L, RS_ACT_RUN_TO_PIXEL); }
static int l_break_at(lua_State *L) { return xy_action(L, RS_ACT_BREAK_PIXEL); }

static int l_break_hit(lua_State *L)
{
    rs_action a = action(RS_ACT_BREAK_HIT);
    a.index = (int)luaL_checkinteger(L, 1);
    act(L, self(L), a);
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
    act(L, self(L), a);
    return 0;
}

/* The view actions a lesson may send with key(). */
static int view_action(rs_lesson *l, const rs_action *a)
{
    rs_view *v = &l->view;
    switch (a->kind) {
    case RS_ACT_VIEW_PRESET: rs_view_preset(v, a->index >= 0 ? a->index : ((int)v->preset + 1) % RS_PRESET_COUNT); break;
    case RS_ACT_VIEW_RESET: rs_view_preset(v, RS_PRESET_BEHIND); v->zoom = 1; v->pan_x = v->pan_y = -1; break;
    case RS_ACT_IMAGE_FIT: v->zoom = 1; v->pan_x = v->pan_y = -1; break;
    case RS_ACT_ORBIT: v->yaw += a->dx; v->pitch = fmax(-RS_DRAW_PI / 2, fmin(RS_DRAW_PI / 2, v->pitch + a->dy)); break;
    case RS_ACT_SCHEMATIC_ZOOM: v->distance *= a->factor; break;
    case RS_ACT_FONT_LARGER: rs_view_font_step(v, 1); break;
    case RS_ACT_FONT_SMALLER: rs_view_font_step(v, -1); break;
    case RS_ACT_FONT_RESET: rs_view_font_step(v, 0); break;
    case RS_ACT_HELP: v->show_help = !v->show_help; break;
    default: return 0;
    }
    return 1;
}

/* action("step-into"), action("run-to-pixel:3:4"): any action of the
 * window by the name --actions and the key help use. */
static int l_action(lua_State *L)
{
    size_t len;
    const char *w = luaL_checklstring(L, 1, &len);
    rs_lesson *l = self(L);
    rs_action a;
    rs_error e;
    if (rs_action_parse(w, len, &a, &e) != RS_OK) {
        char m[1200];
        core_text(l, &e, 0, m, sizeof m);
        return luaL_error(L, tr(L, N_("action: %s")), m);
    }
    if (rs_action_is_view(a.kind)) {
        if (!view_action(l, &a))
            return luaL_error(L, tr(L, N_("action: '%s' has no meaning in a lesson")), w);
        return 0;
    }
    if (a.kind == RS_ACT_PAUSE || a.kind == RS_ACT_SPEED_UP || a.kind == RS_ACT_SPEED_DOWN)
        return 0; /* a lesson runs to its stops at once: no speed, nothing to pause */
    act(L, l, a);
    return 0;
}

/* ---- the scene and its reading --------------------------------------------------- */

/* (Re)builds the debugger on l->scene with l->opts at position 0. */
static void start(lua_State *L, rs_lesson *l)
{
    if (l->have_dbg)
        rs_debugger_free(&l->dbg);
    l->have_dbg = 0;
    rs_error e;
    if (rs_debugger_init(&l->dbg, &l->scene, l->opts.reading, l->opts.formula, &e) != RS_OK) {
        char m[1200];
        core_text(l, &e, 1, m, sizeof m);
        luaL_error(L, "%s", m);
    }
    l->have_dbg = 1;
    l->view.st = &l->dbg.st;
    l->view.dbg = &l->dbg;
}

static void drop_scene(rs_lesson *l)
{
    if (l->have_dbg)
        rs_debugger_free(&l->dbg);
    if (l->have_scene)
        rs_scene_free(&l->scene);
    l->have_dbg = l->have_scene = 0;
    l->view.st = NULL;
    l->view.dbg = NULL;
}

static void parsed(lua_State *L, rs_lesson *l, rs_status st, rs_error *e)
{
    l->touched = 1;
    if (st != RS_OK) {
        char m[1200];
        core_text(l, e, 1, m, sizeof m);
        luaL_error(L, "%s", m);
    }
    l->have_scene = 1;
    start(L, l);
}

/* scene("../scenes/lecture.scene"): a scene file beside the lesson (the path
 * is taken relative to the lesson's directory); only *.scene files. */
static int l_scene(lua_State *L)
{
    rs_lesson *l = self(L);
    const char *name = luaL_checkstring(L, 1);
    size_t n = strlen(name);
    if (n < 7 || strcmp(name + n - 6, ".scene") != 0 || name[0] == '/')
        return luaL_error(L, tr(L, N_("scene: '%s' is not a relative path to a .scene file")), name);
    char path[1100];
    const char *slash = strrchr(l->path, '/');
    int dir = slash ? (int)(slash - l->path + 1) : 0;
    snprintf(path, sizeof path, "%.*s%s", dir, l->path, name);
    drop_scene(l);
    rs_error e;
    parsed(L, l, rs_scene_load(&l->scene, path, &e), &e);
    snprintf(l->scene_path, sizeof l->scene_path, "%s", path);
    return 0;
}

/* scene_text[[ observer 0 0 5 ... ]]: a scene written in the lesson. */
static int l_scene_text(lua_State *L)
{
    rs_lesson *l = self(L);
    size_t len;
    const char *text = luaL_checklstring(L, 1, &len);
    lua_Debug ar;
    char name[300] = "lesson";
    if (lua_getstack(L, 1, &ar) && lua_getinfo(L, "Sl", &ar))
        snprintf(name, sizeof name, "%s:%d: scene_text", ar.short_src, ar.currentline);
    drop_scene(l);
    l->scene_path[0] = '\0';
    rs_error e;
    parsed(L, l, rs_scene_parse(&l->scene, text, len, name, &e), &e);
    return 0;
}

/* reading{errata = {"row-reset"} or "all" or "none", stepping = "direct",
 * formula = "stable"}; as_written(); fixed(). Before a scene it sets what
 * the scene starts with; after, the debugger switches as keys 1-4, S and Q
 * do, keeping its position. */
static void set_reading(lua_State *L, rs_lesson *l, rs_options o)
{
    if (!l->have_dbg) {
        l->opts = o;
        return;
    }
    rs_debugger *d = &l->dbg;
    for (int i = 0; i < 4; i++)
        if ((o.reading.errata ^ d->reading.errata) & (1u << i)) {
            rs_action a = action(RS_ACT_TOGGLE_SLIP);
            a.index = i;
            act(L, l, a);
        }
    if (o.reading.stepping != d->reading.stepping)
        act(L, l, action(RS_ACT_TOGGLE_STEPPING));
    if (o.formula != d->formula)
        act(L, l, action(RS_ACT_TOGGLE_FORMULA));
    l->opts = o;
}

static int l_reading(lua_State *L)
{
    rs_lesson *l = self(L);
    luaL_checktype(L, 1, LUA_TTABLE);
    rs_options o = l->opts;
    lua_getfield(L, 1, "errata");
    if (lua_type(L, -1) == LUA_TSTRING) {
        if (rs_errata_parse(lua_tostring(L, -1), &o.reading.errata, NULL) != RS_OK)
            return luaL_error(L, tr(L, N_("reading: unknown errata '%s'")), lua_tostring(L, -1));
    } else if (lua_istable(L, -1)) {
        o.reading.errata = 0;
        for (lua_Integer i = 1; lua_rawgeti(L, -1, i) == LUA_TSTRING; i++) {
            unsigned b;
            if (rs_errata_parse(lua_tostring(L, -1), &b, NULL) != RS_OK)
                return luaL_error(L, tr(L, N_("reading: unknown slip '%s'")), lua_tostring(L, -1));
            o.reading.errata |= b;
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
    } else if (!lua_isnil(L, -1)) {
        return luaL_error(L, "%s", tr(L, N_("reading: errata is a list of slips or \"all\" / \"none\"")));
    }
    lua_pop(L, 1);
    lua_getfield(L, 1, "stepping");
    if (!lua_isnil(L, -1)) {
        const char *s = lua_tostring(L, -1);
        if (s && strcmp(s, "direct") == 0) o.reading.stepping = RS_STEPPING_DIRECT;
        else if (s && strcmp(s, "incremental") == 0) o.reading.stepping = RS_STEPPING_INCREMENTAL;
        else if (s && strcmp(s, "kahan") == 0) o.reading.stepping = RS_STEPPING_KAHAN;
        else return luaL_error(L, "%s", tr(L, N_("reading: stepping is \"direct\", \"incremental\" or \"kahan\"")));
    }
    lua_pop(L, 1);
    lua_getfield(L, 1, "formula");
    if (!lua_isnil(L, -1)) {
        const char *s = lua_tostring(L, -1);
        if (s && strcmp(s, "stable") == 0) o.formula = RS_FORMULA_STABLE;
        else if (s && strcmp(s, "naive") == 0) o.formula = RS_FORMULA_NAIVE;
        else return luaL_error(L, "%s", tr(L, N_("reading: formula is \"stable\" or \"naive\"")));
    }
    lua_pop(L, 1);
    set_reading(L, l, o);
    return 0;
}

static int l_as_written(lua_State *L)
{
    rs_lesson *l = self(L);
    rs_options o = l->opts;
    o.reading = rs_reading_as_written();
    set_reading(L, l, o);
    return 0;
}

static int l_fixed(lua_State *L)
{
    rs_lesson *l = self(L);
    rs_options o = l->opts;
    o.reading = rs_reading_fixed();
    set_reading(L, l, o);
    return 0;
}

/* effects "phong shadows", effects{"lambert", "shadows", ambient = 0}: the
 * effects of the scene loaded, in the words of the scene's `effects`
 * statement (docs/effects.md), and its ambient factor. The frame starts
 * again from its first sub-step, as with a new scene: the pixels' lists of
 * sub-steps change with the effects. */
static int l_effects(lua_State *L)
{
    rs_lesson *l = self(L);
    if (!l->have_scene)
        return luaL_error(L, "%s", tr(L, N_("effects: no scene yet: call scene() or scene_text() first")));
    char text[400] = "effects";
    size_t at = strlen(text);
    rs_effects fx = l->scene.effects;
    if (lua_type(L, 1) == LUA_TSTRING) {
        at += (size_t)snprintf(text + at, sizeof text - at, " %s", lua_tostring(L, 1));
    } else if (lua_istable(L, 1)) {
        for (lua_Integer i = 1; lua_geti(L, 1, i) != LUA_TNIL && at < sizeof text; i++) {
            if (!lua_isstring(L, -1))
                return luaL_error(L, "%s", tr(L, N_("effects: the effects are words, {\"phong\", \"shadows\"}")));
            at += (size_t)snprintf(text + at, sizeof text - at, " %s", lua_tostring(L, -1));
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
        lua_getfield(L, 1, "ambient");
        if (!lua_isnil(L, -1)) {
            const double k = luaL_checknumber(L, -1);
            if (!(k >= 0 && k <= 1))
                return luaL_error(L, "%s", tr(L, N_("effects: ambient is a number in 0..1")));
            fx.ambient = (real)k;
        }
        lua_pop(L, 1);
    } else {
        return luaL_error(L, "%s", tr(L, N_("effects: give the effects' words, \"phong shadows\" or "
                             "{\"lambert\", ambient = 0}")));
    }
    if (at >= sizeof text)
        return luaL_error(L, "%s", tr(L, N_("effects: too many words")));
    rs_error e;
    if (rs_effects_parse(&fx, text, at, "effects", &e) != RS_OK) {
        char m[1200];
        core_text(l, &e, 0, m, sizeof m);
        return luaL_error(L, "%s", m);
    }
    l->touched = 1;
    l->scene.effects = fx;
    start(L, l);
    return 0;
}

/* ---- precision ---------------------------------------------------------------------- */

static const rs_prec_build *const *builds; /* every precision's build, from the program's entry */

void rs_lesson_use_builds(const rs_prec_build *const *all) { builds = all; }

/* precision(): the precision the lesson's debugger computes in, as
 * --precision names it ("double"); the command's --precision chooses it. */
static int l_precision(lua_State *L)
{
    lua_pushstring(L, RS_REAL_NAME);
    return 1;
}

/* The index of word in names[0..n), or the Lua error "what is a, b or c". */
static int choice(lua_State *L, int t, const char *field, const char *const *names, int n,
                  int dflt)
{
    lua_getfield(L, t, field);
    int k = dflt;
    if (!lua_isnil(L, -1)) {
        const char *w = lua_tostring(L, -1);
        for (k = 0; k < n && !(w && strcmp(w, names[k]) == 0); k++)
            ;
        if (k == n) {
            char list[80] = "";
            for (int i = 0; i < n; i++)
                snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "", names[i]);
            luaL_error(L, tr(L, N_("accuracy: %s is one of %s")), field, list);
        }
    }
    lua_pop(L, 1);
    return k;
}

/* accuracy{precision = "float", stepping = "incremental", formula = "stable"}:
 * the whole frame of the scene() file rendered so, in that precision's own
 * build, against the reference, quad with direct stepping and the stable
 * formulas, as `raystep bench --accuracy` measures it (docs/accuracy.md):
 * {ray_max_px, ray_mean_px, hit_max_rel, pixels_differ}. Each combination is
 * measured once per lesson and kept. */
static int l_accuracy(lua_State *L)
{
    rs_lesson *l = self(L);
    luaL_checktype(L, 1, LUA_TTABLE);
    static const char *const precs[] = {"float", "double", "long", "quad"};
    static const char *const steps[] = {"direct", "incremental", "kahan"};
    static const char *const forms[] = {"stable", "naive"};
    const int p = choice(L, 1, "precision", precs, 4, RS_PREC_DOUBLE);
    const int st = choice(L, 1, "stepping", steps, 3, RS_STEPPING_DIRECT);
    const int fm = choice(L, 1, "formula", forms, 2, RS_FORMULA_STABLE);
    if (!l->have_scene || !l->scene_path[0])
        return luaL_error(L, "%s", tr(L, N_("accuracy: measures a scene file: call scene(\"...\") first")));
    if (!builds)
        return luaL_error(L, "%s", tr(L, N_("accuracy: this program holds no other precision")));
    l->touched = 1;
    const rs_sample_error *err = NULL;
    for (int i = 0; i < l->nacc && !err; i++)
        if (l->acc[i].prec == p && l->acc[i].stepping == st && l->acc[i].formula == fm &&
            strcmp(l->acc[i].scene, l->scene_path) == 0)
            err = &l->acc[i].err;
    if (!err) {
        if (l->nacc == RS_LESSON_ACCURACY)
            return luaL_error(L, tr(L, N_("accuracy: a lesson measures at most %d combinations")),
                              RS_LESSON_ACCURACY);
        rs_sandbox_check_time(L, l);
        struct rs_lesson_accuracy *a = &l->acc[l->nacc];
        char m[400] = "";
        const size_t n = builds[p]->pixels(l->scene_path, m, sizeof m);
        rs_sample *sm = n ? malloc(n * sizeof *sm) : NULL;
        const int bad = !n || !sm || builds[p]->samples(l->scene_path, 0, st, fm, sm, n, m, sizeof m) ||
                        builds[RS_PREC_QUAD]->compare(l->scene_path, sm, n, &a->err, m, sizeof m);
        free(sm);
        if (bad)
            return luaL_error(L, "accuracy: %s", m[0] ? m : tr(L, N_("out of memory")));
        snprintf(a->scene, sizeof a->scene, "%s", l->scene_path);
        a->prec = p;
        a->stepping = st;
        a->formula = fm;
        err = &l->acc[l->nacc++].err;
        rs_sandbox_check_time(L, l);
    }
    lua_createtable(L, 0, 4);
    lua_pushnumber(L, err->ray_max_px);
    lua_setfield(L, -2, "ray_max_px");
    lua_pushnumber(L, err->ray_mean_px);
    lua_setfield(L, -2, "ray_mean_px");
    lua_pushnumber(L, err->hit_max_rel);
    lua_setfield(L, -2, "hit_max_rel");
    lua_pushinteger(L, (lua_Integer)err->pixels_differ);
    lua_setfield(L, -2, "pixels_differ");
    return 1;
}

/* ---- the view --------------------------------------------------------------------- */

/* view{preset = "side", highlight = {"VV", "DXTF"}, zoom = 2, yaw = 30, pitch = 20,
 * distance = 1.5, help = false}: angles in degrees. */
static int l_view(lua_State *L)
{
    rs_lesson *l = self(L);
    rs_view *v = &l->view;
    luaL_checktype(L, 1, LUA_TTABLE);
    l->touched = 1;
    lua_getfield(L, 1, "preset");
    if (!lua_isnil(L, -1)) {
        static const char *const names[] = {"behind", "side", "top", NULL};
        v->preset = (rs_preset)luaL_checkoption(L, -1, NULL, names);
        rs_view_preset(v, (int)v->preset);
    }
    lua_pop(L, 1);
    lua_getfield(L, 1, "highlight");
    if (lua_istable(L, -1)) {
        static const struct { const char *name; rs_role role; } hl[] = {
            {"VV", RS_ROLE_VV},         {"DXTF", RS_ROLE_DXTF},  {"DXTV", RS_ROLE_DXTF},
            {"DYTF", RS_ROLE_DYTF},     {"DYTV", RS_ROLE_DYTF},  {"UP", RS_ROLE_UP},
            {"VV0", RS_ROLE_CORNER},    {"VV1", RS_ROLE_CORNER}, {"V", RS_ROLE_CURRENT},
            {"normal", RS_ROLE_NORMAL}, {"objects", RS_ROLE_OBJECT}, {"grid", RS_ROLE_GRID},
        };
        v->highlight = 0;
        for (lua_Integer i = 1; lua_rawgeti(L, -1, i) == LUA_TSTRING; i++) {
            const char *s = lua_tostring(L, -1);
            size_t k = 0;
            while (k < sizeof hl / sizeof hl[0] && strcmp(hl[k].name, s) != 0)
                k++;
            if (k == sizeof hl / sizeof hl[0])
                return luaL_error(L, tr(L, N_("view: cannot highlight '%s' (VV, DXTF, DYTF, UP, VV0, VV1, "
                                     "V, normal, objects, grid)")), s);
            v->highlight |= 1u << hl[k].role;
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
    } else if (!lua_isnil(L, -1)) {
        return luaL_error(L, "%s", tr(L, N_("view: highlight is a list of names, {\"VV\", \"DXTF\"}")));
    }
    lua_pop(L, 1);
    static const char *const nums[] = {"zoom", "yaw", "pitch", "distance"};
    for (int i = 0; i < 4; i++) {
        lua_getfield(L, 1, nums[i]);
        if (!lua_isnil(L, -1)) {
            double x = luaL_checknumber(L, -1);
            if (!isfinite(x))
                return luaL_error(L, tr(L, N_("view: %s must be a finite number")), nums[i]);
            if (i == 0) v->zoom = fmax(RS_ZOOM_MIN, fmin(RS_ZOOM_MAX, x));
            if (i == 1) v->yaw = x * RS_DRAW_PI / 180;
            if (i == 2) v->pitch = fmax(-90, fmin(90, x)) * RS_DRAW_PI / 180;
            if (i == 3) v->distance = fmax(0.1, fmin(20, x));
        }
        lua_pop(L, 1);
    }
    lua_getfield(L, 1, "help");
    if (!lua_isnil(L, -1))
        v->show_help = lua_toboolean(L, -1);
    lua_pop(L, 1);
    return 0;
}

/* show_boxes(true | false): the schematic draws the hierarchy's boxes the
 * current ray enters, as key H does; show_boxes() is show_boxes(true). */
static int l_show_boxes(lua_State *L)
{
    rs_lesson *l = self(L);
    l->view.show_boxes = lua_isnoneornil(L, 1) ? 1 : lua_toboolean(L, 1);
    l->touched = 1;
    return 0;
}

/* ---- narration and steps ---------------------------------------------------------- */

static int l_title(lua_State *L)
{
    rs_lesson *l = self(L);
    snprintf(l->title, sizeof l->title, "%s", pick(L, l, 1, "title"));
    return 0;
}

static int l_say(lua_State *L)
{
    rs_lesson *l = self(L);
    narrate(l, pick(L, l, 1, "say"));
    return 0;
}

void rs_api_end_step(lua_State *L, rs_lesson *l)
{
    if (l->slide_marked) {
        if (l->slide_fn)
            l->slide_fn(l->slide_user, l->slides, l->have_dbg ? &l->dbg : NULL, &l->view,
                        l->narration);
        l->slides++;
        l->slide_marked = 0;
    }
    if (l->target >= 0 && l->step >= l->target) {
        l->reached = l->step;
        rs_sandbox_abort(L, l, RS_ABORT_STOP, "stopped at the step asked for");
    }
    l->step++;
    l->narration[0] = '\0';
    l->touched = 0;
}

static int l_pause(lua_State *L)
{
    rs_api_end_step(L, self(L));
    return 0;
}

static int l_slide(lua_State *L)
{
    self(L)->slide_marked = 1;
    return 0;
}

/* ---- values and expectations ------------------------------------------------------- */

/* What is at idx as a quantity: a name looked up, a number, a vector table
 * ({x=, y=, z=} or {1, 2, 3}), a string. `name` gets what to call it. */
static void operand(lua_State *L, rs_lesson *l, int idx, rs_quantity *q, char *name, size_t n,
                    int lookup)
{
    memset(q, 0, sizeof *q);
    snprintf(name, n, "%s", tr(L, N_("value")));
    switch (lua_type(L, idx)) {
    case LUA_TNUMBER:
        q->dim = 1;
        q->v[0] = lua_tonumber(L, idx);
        return;
    case LUA_TBOOLEAN:
        q->dim = 1;
        q->v[0] = lua_toboolean(L, idx);
        return;
    case LUA_TSTRING: {
        const char *s = lua_tostring(L, idx);
        char why[200];
        if (!lookup) {
            q->dim = 0;
            snprintf(q->text, sizeof q->text, "%s", s);
            return;
        }
        if (!rs_quantity_get(l, s, q, why, sizeof why))
            luaL_error(L, "%s", why);
        snprintf(name, n, "%s", s);
        return;
    }
    case LUA_TTABLE: {
        static const char *const xyz[] = {"x", "y", "z"};
        q->dim = 3;
        for (int i = 0; i < 3; i++) {
            lua_getfield(L, idx, xyz[i]);
            if (lua_isnil(L, -1)) {
                lua_pop(L, 1);
                lua_rawgeti(L, idx, i + 1);
            }
            if (!lua_isnumber(L, -1))
                luaL_error(L, "%s", tr(L, N_("a vector is {x, y, z} or {x = ..., y = ..., z = ...}")));
            q->v[i] = lua_tonumber(L, -1);
            lua_pop(L, 1);
        }
        return;
    }
    default: luaL_error(L, "%s", tr(L, N_("expected a value's name, a number, a vector or a text"))); return;
    }
}

/* The tolerance as an author writes it: "1e-4" rather than "0.0001". */
static void tol_text(double tol, char *b, size_t n)
{
    if (tol > 0 && tol <= 1e-3) {
        const int ex = (int)floor(log10(tol));
        const double m = tol / pow(10, ex);
        if (fabs(m - floor(m + 0.5)) < 1e-9) {
            snprintf(b, n, "%de%d", (int)floor(m + 0.5), ex);
            return;
        }
    }
    snprintf(b, n, "%g", tol);
}

/* printf's number text in language lang: "0,9285" in Portuguese. */
static void number(rs_lang lang, char *b, size_t n, const char *fmt, int prec, double v)
{
    snprintf(b, n, fmt, prec, v);
    rs_lang_localize_number(lang, b, n);
}

/* Compares got with want to tolerance tol; on a difference writes
 * "NAME = WANT ± TOL, got GOT" (the component's name for a vector) into m,
 * in language lang, its numbers with that language's decimal separator. */
static int same(rs_lang lang, const rs_quantity *got, const rs_quantity *want, double tol,
                const char *name, char *m, size_t n)
{
    static const char xyz[] = "xyz";
    static const char *const kinds[] = {N_("a text"), N_("a number"), N_("a vector")};
    if (got->dim != want->dim) {
        snprintf(m, n, rs_tr_in(lang, N_("%s is %s, not %s")), name,
                 rs_tr_in(lang, kinds[got->dim == 3 ? 2 : got->dim]),
                 rs_tr_in(lang, kinds[want->dim == 3 ? 2 : want->dim]));
        return 0;
    }
    if (got->dim == 0) {
        if (strcasecmp(got->text, want->text) == 0)
            return 1;
        snprintf(m, n, rs_tr_in(lang, N_("%s = %s, got %s")), name, want->text, got->text);
        return 0;
    }
    for (int i = 0; i < got->dim; i++)
        if (!(fabs(got->v[i] - want->v[i]) <= tol) &&
            !(isnan(got->v[i]) && isnan(want->v[i]))) {
            char comp[120], w[40], g[40];
            if (got->dim == 3)
                snprintf(comp, sizeof comp, "%s.%c", name, xyz[i]);
            else
                snprintf(comp, sizeof comp, "%s", name);
            /* got to the tolerance's decimals: as many as the author asked for */
            const int dec = tol > 0 ? (int)fmin(12, fmax(0, ceil(-log10(tol)))) : 17;
            char t[32];
            tol_text(tol, t, sizeof t);
            rs_lang_localize_number(lang, t, sizeof t);
            const int exact = (want->v[i] == floor(want->v[i]) && got->v[i] == floor(got->v[i]) &&
                               tol < 0.5) || !(tol > 0); /* counts, signs, exact values */
            number(lang, w, sizeof w, "%.*g", exact ? 17 : 10, want->v[i]);
            if (exact)
                number(lang, g, sizeof g, "%.*g", 17, got->v[i]);
            else
                number(lang, g, sizeof g, "%.*f", dec, got->v[i]);
            if (exact)
                snprintf(m, n, rs_tr_in(lang, N_("%s = %s, got %s")), comp, w, g);
            else
                snprintf(m, n, rs_tr_in(lang, N_("%s = %s ± %s, got %s")), comp, w, t, g);
            return 0;
        }
    return 1;
}

/* The tolerance an expectation is checked with: the author's, but never
 * less than this precision can hold, 64ε times the largest of the expected
 * value's components. A lesson's expected values are worked out by hand or in
 * double; run in float (--precision float) the same traced value is off by
 * rounding alone: the camera's vectors are some twenty roundings from the
 * scene's numbers (a normalisation, tan(α/2), cross products), the first rows
 * of a scan a few dozen more, each relative to the vector's size. 64ε bounds
 * those, and in double, long and quad it is below every tolerance the
 * lessons write (1.4·10⁻¹⁴ of the value in double), so there the author's
 * stands. A tolerance of 0 asks for an exact value and stays exact. */
static double held(double tol, const rs_quantity *want)
{
    double m = 0;
    for (int i = 0; i < want->dim; i++)
        m = fmax(m, fabs(want->v[i]));
    return tol > 0 ? fmax(tol, 64 * (double)RS_REAL_EPS * m) : tol;
}

static void fail(lua_State *L, rs_lesson *l, const char *msg)
{
    rs_sandbox_abort(L, l, RS_ABORT_FAIL, msg);
}

/* expect(q, expected, tolerance): q is a value's name ("DXTF", "V.x",
 * "object[1].Δ", "color") or a number; tolerance defaults to 1e-9. */
static int l_expect(lua_State *L)
{
    rs_lesson *l = self(L);
    rs_quantity got, want;
    char name[120], wname[120], m[400], msg[480];
    luaL_checkany(L, 2);
    operand(L, l, 1, &got, name, sizeof name, 1);
    operand(L, l, 2, &want, wname, sizeof wname, 0);
    double tol = luaL_optnumber(L, 3, 1e-9);
    if (!(tol >= 0))
        return luaL_error(L, "%s", tr(L, N_("expect: the tolerance must be a number ≥ 0")));
    l->touched = 1;
    if (!same(l->lang, &got, &want, held(tol, &want), name, m, sizeof m)) {
        snprintf(msg, sizeof msg, tr(L, N_("expected %s")), m);
        fail(L, l, msg);
    }
    return 0;
}

/* value(q): the value now, a number, a table {x, y, z} or a text. */
static int l_value(lua_State *L)
{
    rs_lesson *l = self(L);
    rs_quantity q;
    char name[120];
    luaL_checktype(L, 1, LUA_TSTRING);
    operand(L, l, 1, &q, name, sizeof name, 1);
    if (q.dim == 0) {
        lua_pushstring(L, q.text);
    } else if (q.dim == 1) {
        lua_pushnumber(L, q.v[0]);
    } else {
        lua_createtable(L, 0, 3);
        static const char *const xyz[] = {"x", "y", "z"};
        for (int i = 0; i < 3; i++) {
            lua_pushnumber(L, q.v[i]);
            lua_setfield(L, -2, xyz[i]);
        }
    }
    return 1;
}

static int l_sign(lua_State *L)
{
    double x = luaL_checknumber(L, 1);
    lua_pushinteger(L, x > 0 ? 1 : x < 0 ? -1 : 0);
    return 1;
}

/* A quantity as the class reads it: "(−2,59; −2,486; −10,47)" in Portuguese. */
static void show(const rs_lesson *l, const rs_quantity *q, char *b, size_t n)
{
    if (q->dim == 0) {
        snprintf(b, n, "%s", q->text);
        return;
    }
    size_t at = 0;
    if (q->dim == 3)
        at += (size_t)snprintf(b, n, "(");
    for (int i = 0; i < q->dim && at < n; i++) {
        char c[40];
        snprintf(c, sizeof c, "%.4g", q->v[i]);
        rs_lang_localize_number(l->lang, c, sizeof c);
        at += (size_t)snprintf(b + at, n - at, "%s%s", i ? rs_lang_list_sep(l->lang) : "", c);
    }
    if (q->dim == 3 && at < n)
        snprintf(b + at, n - at, ")");
}

/* predict{en = question, pt = ..., answer = key, actual = name or function,
 * reveal = function, tolerance = 1e-9, explain = {en = ..., pt = ...},
 * answer_text = {en = ..., pt = ...}}: the question ends a step; the next
 * step runs reveal(), checks the answer key against actual and shows it. */
static int l_predict(lua_State *L)
{
    rs_lesson *l = self(L);
    luaL_checktype(L, 1, LUA_TTABLE);
    char line[1200];
    snprintf(line, sizeof line, "%s%s", rs_tr_in(l->lang, N_("Predict: ")), pick(L, l, 1, "predict"));
    narrate(l, line);
    lua_getfield(L, 1, "answer");
    if (lua_isnil(L, -1))
        return luaL_error(L, "%s", tr(L, N_("predict: give the answer key (answer = ...)")));
    lua_pop(L, 1);
    rs_api_end_step(L, l);
    lua_getfield(L, 1, "reveal");
    if (lua_isfunction(L, -1))
        lua_call(L, 0, 0);
    else
        lua_pop(L, 1);
    rs_quantity want, got;
    char name[120], m[400];
    lua_getfield(L, 1, "answer");
    operand(L, l, lua_gettop(L), &want, name, sizeof name, 0);
    lua_getfield(L, 1, "actual");
    if (lua_isfunction(L, -1)) {
        lua_call(L, 0, 1);
        operand(L, l, lua_gettop(L), &got, name, sizeof name, 0);
        snprintf(name, sizeof name, "%s", tr(L, N_("the answer")));
    } else if (lua_type(L, -1) == LUA_TSTRING) {
        operand(L, l, lua_gettop(L), &got, name, sizeof name, 1);
    } else {
        return luaL_error(L, "%s", tr(L, N_("predict: actual is a value's name or a function that computes it")));
    }
    lua_getfield(L, 1, "tolerance");
    double tol = luaL_optnumber(L, -1, 1e-9);
    if (!same(l->lang, &got, &want, held(tol, &want), name, m, sizeof m)) {
        char msg[480];
        snprintf(msg, sizeof msg, tr(L, N_("the answer key says %s")), m);
        fail(L, l, msg);
    }
    char shown[200];
    lua_getfield(L, 1, "answer_text");
    if (lua_isnil(L, -1))
        show(l, &got, shown, sizeof shown);
    else
        snprintf(shown, sizeof shown, "%s", pick(L, l, lua_gettop(L), "answer_text"));
    snprintf(line, sizeof line, "%s%s", rs_tr_in(l->lang, N_("Answer: ")), shown);
    narrate(l, line);
    lua_getfield(L, 1, "explain");
    if (!lua_isnil(L, -1))
        narrate(l, pick(L, l, lua_gettop(L), "predict: explain"));
    return 0;
}

void rs_api_open(lua_State *L, rs_lesson *l)
{
    (void)l;
    static const luaL_Reg api[] = {
        {"title", l_title},           {"scene", l_scene},
        {"scene_text", l_scene_text}, {"reading", l_reading},
        {"as_written", l_as_written}, {"fixed", l_fixed},
        {"action", l_action},               {"step_into", l_step_into},
        {"step_over", l_step_over},   {"step_out", l_step_out},
        {"next_row", l_next_row},     {"run_to_end", l_run_to_end},
        {"back", l_back},             {"back_pixel", l_back_pixel},
        {"back_row", l_back_row},     {"back_to_start", l_back_to_start},
        {"run", l_run},               {"run_to_pixel", l_run_to_pixel},
        {"break_at", l_break_at},     {"break_hit", l_break_hit},
        {"break_edge", l_break_edge}, {"break_neg_root", l_break_neg_root},
        {"break_nan", l_break_nan},   {"clear_breaks", l_clear_breaks},
        {"toggle_slip", l_toggle_slip}, {"view", l_view},
        {"show_boxes", l_show_boxes},
        {"say", l_say},               {"pause", l_pause},
        {"slide", l_slide},           {"predict", l_predict},
        {"expect", l_expect},         {"value", l_value},
        {"sign", l_sign},             {"effects", l_effects},
        {"precision", l_precision},   {"accuracy", l_accuracy},
    };
    for (size_t i = 0; i < sizeof api / sizeof api[0]; i++) {
        lua_pushcfunction(L, api[i].func);
        lua_setglobal(L, api[i].name);
    }
}
