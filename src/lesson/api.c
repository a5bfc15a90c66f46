/*
 * api.c — lesson: the functions a lesson script calls (docs/lessons.md),
 * registered as the script's globals.
 *
 * Each of the API's files lists the functions it defines (api_internal.h
 * says which file holds what). Errors are Lua errors with the lesson's file
 * and line; a failed expectation or answer key is raised through the
 * sandbox's abort, so that a pcall in the script cannot hide it.
 */
#include "lesson/api_internal.h"

void rs_api_open(lua_State *L, rs_lesson *l)
{
    (void)l;
    static const luaL_Reg *const api[] = {
        rs_api_steps_fns,     rs_api_scene_fns, rs_api_reading_fns, rs_api_debugger_fns,
        rs_api_view_fns,      rs_api_expect_fns, rs_api_precision_fns, rs_api_cost_fns,
        rs_api_state_fns,
    };
    for (size_t i = 0; i < sizeof api / sizeof api[0]; i++)
        for (const luaL_Reg *f = api[i]; f->name; f++) {
            lua_pushcfunction(L, f->func);
            lua_setglobal(L, f->name);
        }
}
