/*
 * api_reading.c — lesson: the reading of the lecture a lesson computes with:
 * the slips, the stepping and the formula (reading{}, as_written(),
 * fixed()).
 */
#include <string.h>

#include "lesson/api_internal.h"

/* reading{errata = {"row-reset"} or "all" or "none", stepping = "direct",
 * formula = "stable"}; as_written(); fixed(). Before a scene it sets what
 * the scene starts with; after, the debugger switches as keys 1-4, S and Q
 * do, keeping its position. */
static void set_reading(lua_State *L, rs_lesson *l, rs_options o)
{
    if (!l->core) {
        l->opts = o;
        return;
    }
    const rs_core_state *s = l->door->state(l->core);
    for (int i = 0; i < 4; i++)
        if ((o.reading.errata ^ s->reading.errata) & (1u << i)) {
            rs_action a = action(RS_ACT_TOGGLE_SLIP);
            a.index = i;
            rs_api_act(L, l, a);
        }
    /* S cycles through the steppings: pressed until the one asked for */
    for (int i = 0; i < 3 && l->door->state(l->core)->reading.stepping != o.reading.stepping; i++)
        rs_api_act(L, l, action(RS_ACT_TOGGLE_STEPPING));
    if (o.formula != s->formula)
        rs_api_act(L, l, action(RS_ACT_TOGGLE_FORMULA));
    l->opts = o;
}

static int l_reading(lua_State *L)
{
    rs_lesson *l = self(L);
    static const char *const keys[] = {"errata", "stepping", "formula", NULL};
    luaL_checktype(L, 1, LUA_TTABLE);
    rs_api_keys(L, 1, "reading", keys, 0);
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

/* as_written() and fixed(): reading r, the formula kept. */
static int set_reading_to(lua_State *L, rs_reading r)
{
    rs_lesson *l = self(L);
    rs_options o = l->opts;
    o.reading = r;
    set_reading(L, l, o);
    return 0;
}

static int l_as_written(lua_State *L) { return set_reading_to(L, rs_reading_as_written()); }
static int l_fixed(lua_State *L) { return set_reading_to(L, rs_reading_fixed()); }

const luaL_Reg rs_api_reading_fns[] = {
    {"reading", l_reading},  {"as_written", l_as_written},
    {"fixed", l_fixed},
    {NULL, NULL},
};
