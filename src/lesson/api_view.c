/*
 * api_view.c — lesson: how the lesson's view shows the debugger: the
 * schematic's preset, angles, zoom and highlighted vectors, the help
 * (view{}), the hierarchy's boxes (show_boxes()) and the ray tree (show_tree()).
 */
#include <math.h>
#include <string.h>

#include "draw/theme.h"
#include "lesson/api_internal.h"

/* The RS_HIDE_* bits of the list at field `key` of the table at index 1
 * ({"grid", "numbers"}) or'ed into *bits; 0 if the field is absent.
 * Raises a Lua error for a name it does not know or a field that is not
 * a list. */
static void hide_list(lua_State *L, const char *key, unsigned *bits)
{
    static const struct { const char *name; unsigned bit; } names[] = {
        {"captions", RS_HIDE_CAPTIONS}, {"numbers", RS_HIDE_NUMBERS}, {"grid", RS_HIDE_GRID},
        {"ground", RS_HIDE_GROUND},     {"names", RS_HIDE_NAMES},
    };
    *bits = 0;
    lua_getfield(L, 1, key);
    if (lua_istable(L, -1)) {
        for (lua_Integer i = 1; lua_rawgeti(L, -1, i) == LUA_TSTRING; i++) {
            const char *s = lua_tostring(L, -1);
            size_t k = 0;
            while (k < sizeof names / sizeof names[0] && strcmp(names[k].name, s) != 0)
                k++;
            if (k == sizeof names / sizeof names[0])
                luaL_error(L, tr(L, N_("view: %s: cannot tell '%s' (captions, numbers, grid, ground, names)")),
                           key, s);
            *bits |= names[k].bit;
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
    } else if (!lua_isnil(L, -1)) {
        luaL_error(L, tr(L, N_("view: %s is a list of names, {\"grid\", \"numbers\"}")), key);
    }
    lua_pop(L, 1);
}

/* view{preset = "side", highlight = {"VV", "DXTF"}, zoom = 2, yaw = 30, pitch = 20,
 * distance = 1.5, help = false, hide = {"grid"}, show = {"numbers"}}: angles
 * in degrees. */
static int l_view(lua_State *L)
{
    rs_lesson *l = self(L);
    rs_view *v = &l->view;
    static const char *const keys[] = {"preset", "highlight", "zoom", "yaw", "pitch", "distance", "help", "hide", "show", NULL};
    luaL_checktype(L, 1, LUA_TTABLE);
    rs_api_keys(L, 1, "view", keys, 0);
    l->touched = 1;
    lua_getfield(L, 1, "preset");
    if (!lua_isnil(L, -1)) {
        static const char *const names[] = {"behind", "side", "top", NULL};
        const char *w = lua_tostring(L, -1);
        int k = 0;
        while (names[k] && !(w && strcmp(w, names[k]) == 0))
            k++;
        if (!names[k]) {
            const char *near = w ? rs_api_nearest(w, names) : NULL;
            if (near)
                return luaL_error(L, tr(L, N_("view: unknown preset '%s' (did you mean '%s'?)")), w, near);
            return luaL_error(L, tr(L, N_("view: unknown preset '%s' (the presets are behind, side, top)")),
                              w ? w : luaL_typename(L, -1));
        }
        v->preset = (rs_preset)k;
        rs_view_preset(v, (int)v->preset);
    }
    lua_pop(L, 1);
    lua_getfield(L, 1, "highlight");
    if (lua_istable(L, -1)) {
        static const struct { const char *name; unsigned bit; } hl[] = {
            {"VV", 1u << RS_ROLE_VV},         {"DXTF", 1u << RS_ROLE_DXTF},  {"DXTV", 1u << RS_ROLE_DXTF},
            {"DYTF", 1u << RS_ROLE_DYTF},     {"DYTV", 1u << RS_ROLE_DYTF},  {"UP", 1u << RS_ROLE_UP},
            {"VV0", 1u << RS_ROLE_CORNER},    {"VV1", 1u << RS_ROLE_CORNER}, {"V", 1u << RS_ROLE_CURRENT},
            {"normal", 1u << RS_ROLE_NORMAL}, {"objects", 1u << RS_ROLE_OBJECT}, {"grid", 1u << RS_ROLE_GRID},
            {"shadow", RS_HIGHLIGHT_SHADOW},
        };
        v->highlight = 0;
        for (lua_Integer i = 1; lua_rawgeti(L, -1, i) == LUA_TSTRING; i++) {
            const char *s = lua_tostring(L, -1);
            size_t k = 0;
            while (k < sizeof hl / sizeof hl[0] && strcmp(hl[k].name, s) != 0)
                k++;
            if (k == sizeof hl / sizeof hl[0])
                return luaL_error(L, tr(L, N_("view: cannot highlight '%s' (VV, DXTF, DYTF, UP, VV0, VV1, "
                                     "V, normal, objects, grid, shadow)")), s);
            v->highlight |= hl[k].bit;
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
            if (i == 3) v->distance = fmax(RS_DISTANCE_MIN, fmin(RS_DISTANCE_MAX, x));
        }
        lua_pop(L, 1);
    }
    lua_getfield(L, 1, "help");
    if (!lua_isnil(L, -1)) { /* help = false: the figure's words go too (its legend) */
        v->show_help = lua_toboolean(L, -1);
        v->hide = v->show_help ? v->hide & ~(unsigned)RS_HIDE_CAPTIONS : v->hide | RS_HIDE_CAPTIONS;
    }
    lua_pop(L, 1);
    unsigned hide, show;
    hide_list(L, "hide", &hide);
    hide_list(L, "show", &show);
    v->hide = (v->hide | hide) & ~show;
    rs_view_clamp(v); /* yaw = 1e300 turns as yaw = fmod(1e300, 360) does */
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

/* show_tree(true | false): why this colour, the current pixel's ray tree
 * with each term's share, in the equations' place, as key Y does;
 * show_tree() is show_tree(true). */
static int l_show_tree(lua_State *L)
{
    rs_lesson *l = self(L);
    l->view.show_tree = lua_isnoneornil(L, 1) ? 1 : lua_toboolean(L, 1);
    l->touched = 1;
    return 0;
}

const luaL_Reg rs_api_view_fns[] = {
    {"view", l_view},  {"show_boxes", l_show_boxes},
    {"show_tree", l_show_tree},
    {NULL, NULL},
};
