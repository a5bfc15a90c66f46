/*
 * api_internal.h — lesson: private to the lesson API's files; what the
 * functions a lesson script calls share.
 *
 * api.c registers the script's functions, each file's list in turn: the
 * debugger's actions (api_debugger.c), the scene (api_scene.c) and its
 * reading (api_reading.c), precision() and accuracy{} (api_precision.c), the
 * view (api_view.c), narration and steps (api_steps.c), values and
 * expectations (api_expect.c, compared by api_compare.c); the texts in the
 * lesson's language are picked in api_text.c.
 */
#ifndef RS_LESSON_API_INTERNAL_H
#define RS_LESSON_API_INTERNAL_H

#include <lauxlib.h>

#include "base/i18n.h"
#include "lesson/run.h"

static inline rs_lesson *self(lua_State *L) { return *(rs_lesson **)lua_getextraspace(L); }

/* The runner's own message msgid (marked with N_) in the lesson's language. */
static inline const char *tr(lua_State *L, const char *msgid) { return rs_tr_in(self(L)->lang, msgid); }

/* An action of kind k with no pixel or index. */
static inline rs_action action(rs_action_kind k)
{
    rs_action a = {.kind = k, .x = -1, .y = -1, .index = -1};
    return a;
}

/* ---- text in the lesson's language (api_text.c) --------------------------------- */

/* A core error's message into b (n bytes): with its file and line if where. */
void rs_api_core_text(const rs_lesson *l, const rs_error *e, int where, char *b, size_t n);

/* The text at idx (a string, or a table of strings by language) in the
 * lesson's language; what names the caller in the error if there is none. */
const char *rs_api_pick(lua_State *L, rs_lesson *l, int idx, const char *what);

/* Appends s to the current step's narration, a line of its own. */
void rs_api_narrate(rs_lesson *l, const char *s);

/* ---- the debugger (api_debugger.c) ------------------------------------------------ */

/* Sends a to the debugger, as a key of the window does, and runs a started
 * run to its stop; a refused action is a Lua error. */
void rs_api_act(lua_State *L, rs_lesson *l, rs_action a);

/* ---- comparing values (api_compare.c) --------------------------------------------- */

/* 1 if got is want to tolerance tol; else 0 and the difference in m. */
int rs_api_same(rs_lang lang, const rs_quantity *got, const rs_quantity *want, double tol,
                const char *name, char *m, size_t n);

/* The tolerance an expectation is checked with, never below what the
 * precision of machine epsilon eps can hold. */
double rs_api_held(double tol, double eps, const rs_quantity *want);

/* ---- the script's functions, a list per file, ended by {NULL, NULL} ---------------- */

extern const luaL_Reg rs_api_debugger_fns[];
extern const luaL_Reg rs_api_scene_fns[];
extern const luaL_Reg rs_api_reading_fns[];
extern const luaL_Reg rs_api_precision_fns[];
extern const luaL_Reg rs_api_view_fns[];
extern const luaL_Reg rs_api_steps_fns[];
extern const luaL_Reg rs_api_expect_fns[];

#endif
