/*
 * api_scene.c — lesson: the scene a lesson shows, from a file beside it
 * (scene()) or written in it (scene_text()), and its effects (effects()).
 *
 * A new scene, or new effects, rebuild the debugger at position 0 with the
 * reading set so far (api_reading.c).
 */
#include <stdio.h>
#include <string.h>

#include "draw/file.h"
#include "core/snap_fill.h"
#include "lesson/api_internal.h"

/* (Re)builds the debugger on l->scene with l->opts at position 0. */
static void start(lua_State *L, rs_lesson *l)
{
    if (l->have_dbg)
        rs_debugger_free(&l->dbg);
    l->have_dbg = 0;
    rs_error e;
    if (rs_debugger_init_cancel(&l->dbg, &l->scene, l->opts.reading, l->opts.formula, &l->cancel,
                                &e) != RS_OK) {
        rs_sandbox_check_time(L, l); /* the time limit stopped the build */
        char m[1200];
        rs_api_core_text(l, &e, 1, m, sizeof m);
        luaL_error(L, "%s", m);
    }
    l->have_dbg = 1;
    l->view.core = &l->dbg.st;
    l->view.fill = rs_snap_fill_from;
    l->view.dbg = &l->dbg;
    l->view.break_xy = &l->dbg.settings.pixel[0].x;
    l->view.nbreak = &l->dbg.settings.npixel;
}

static void parsed(lua_State *L, rs_lesson *l, rs_status st, rs_error *e)
{
    l->touched = 1;
    if (st != RS_OK) {
        char m[1200];
        rs_api_core_text(l, e, 1, m, sizeof m);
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
    rs_lesson_drop_scene(l);
    rs_file_input(path); /* a deck of this lesson may not replace it */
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
    rs_lesson_drop_scene(l);
    l->scene_path[0] = '\0';
    rs_error e;
    /* named "scene_text": luaL_error puts the lesson's FILE:LINE before it */
    parsed(L, l, rs_scene_parse(&l->scene, text, len, "scene_text", &e), &e);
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
        rs_api_core_text(l, &e, 0, m, sizeof m);
        return luaL_error(L, "%s", m);
    }
    l->touched = 1;
    l->scene.effects = fx;
    start(L, l);
    return 0;
}

const luaL_Reg rs_api_scene_fns[] = {
    {"scene", l_scene},      {"scene_text", l_scene_text},
    {"effects", l_effects},
    {NULL, NULL},
};
