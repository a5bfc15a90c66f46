/*
 * api_scene.c — lesson: the scene a lesson shows, from a file beside it
 * (scene()) or written in it (scene_text()), and its effects (effects()).
 *
 * A new scene, or new effects, rebuild the debugger at position 0 with the
 * reading set so far (api_reading.c).
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "draw/file.h"
#include "lesson/api_internal.h"

/* The view shows l's core, whose debugger the door has just (re)built. */
static void show(rs_lesson *l)
{
    rs_dbg_settings *set = l->door->state(l->core)->settings;
    l->view.core = l->core;
    l->view.fill = l->door->fill;
    l->view.break_xy = &set->pixel[0].x;
    l->view.nbreak = &set->npixel;
}

void rs_api_open_core(lua_State *L, rs_lesson *l, const rs_core_source *src)
{
    l->touched = 1;
    rs_error e;
    l->core = l->door->open(src, l->opts.reading, l->opts.formula, &l->cancel, &e);
    if (!l->core) {
        rs_sandbox_spend(L, l, 0); /* the budget or the time limit stopped the build */
        char m[1200];
        rs_api_core_text(l, &e, 1, m, sizeof m);
        luaL_error(L, "%s", m);
    }
    show(l);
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
    if (access(path, F_OK) != 0 && errno == ENOENT) { /* the folder it was looked for in, said */
        char folder[600] = ".";
        if (dir)
            snprintf(folder, sizeof folder, "%.*s", dir > 1 ? dir - 1 : dir, l->path);
        return luaL_error(L, tr(L, N_("scene: there is no '%s' in %s, the lesson's folder, which a "
                                      "scene's path is relative to")), name, folder);
    }
    rs_lesson_drop_scene(l);
    rs_file_input(path); /* a deck of this lesson may not replace it */
    const rs_core_source src = {.path = path};
    rs_api_open_core(L, l, &src);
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
    /* named "scene_text": luaL_error puts the lesson's FILE:LINE before it */
    const rs_core_source src = {.text = text, .len = len, .file = "scene_text"};
    rs_api_open_core(L, l, &src);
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
    if (!l->core)
        return luaL_error(L, "%s", tr(L, N_("effects: no scene yet: call scene() or scene_text() first")));
    char text[400] = "effects";
    size_t at = strlen(text);
    double ambient = 0;
    int with_ambient = 0;
    if (lua_type(L, 1) == LUA_TSTRING) {
        at += (size_t)snprintf(text + at, sizeof text - at, " %s", lua_tostring(L, 1));
    } else if (lua_istable(L, 1)) {
        static const char *const keys[] = {"ambient", NULL};
        rs_api_keys(L, 1, "effects", keys, RS_KEYS_LIST);
        for (lua_Integer i = 1; lua_geti(L, 1, i) != LUA_TNIL && at < sizeof text; i++) {
            if (!lua_isstring(L, -1))
                return luaL_error(L, "%s", tr(L, N_("effects: the effects are words, {\"phong\", \"shadows\"}")));
            at += (size_t)snprintf(text + at, sizeof text - at, " %s", lua_tostring(L, -1));
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
        lua_getfield(L, 1, "ambient");
        if (!lua_isnil(L, -1)) {
            ambient = luaL_checknumber(L, -1);
            if (!(ambient >= 0 && ambient <= 1))
                return luaL_error(L, "%s", tr(L, N_("effects: ambient is a number in 0..1")));
            with_ambient = 1;
        }
        lua_pop(L, 1);
    } else {
        return luaL_error(L, "%s", tr(L, N_("effects: give the effects' words, \"phong shadows\" or "
                             "{\"lambert\", ambient = 0}")));
    }
    if (at >= sizeof text)
        return luaL_error(L, "%s", tr(L, N_("effects: too many words")));
    rs_error e;
    const rs_status st = l->door->effects(l->core, text, at, with_ambient ? &ambient : NULL,
                                          l->opts.reading, l->opts.formula, &l->cancel, &e);
    if (st != RS_OK) {
        if (st != RS_ERR_PARSE) /* words the core took, a debugger it could not build again */
            rs_sandbox_spend(L, l, 0); /* the budget or the time limit stopped the build */
        char m[1200];
        rs_api_core_text(l, &e, st != RS_ERR_PARSE, m, sizeof m);
        return luaL_error(L, "%s", m);
    }
    l->touched = 1;
    show(l);
    return 0;
}

const luaL_Reg rs_api_scene_fns[] = {
    {"scene", l_scene},      {"scene_text", l_scene_text},
    {"effects", l_effects},
    {NULL, NULL},
};
