/*
 * api_internal.h — lesson: private to the lesson API's files; what the
 * functions a lesson script calls share.
 *
 * api.c registers the script's functions, each file's list in turn: the
 * debugger's actions (api_debugger.c), the scene (api_scene.c) and its
 * reading (api_reading.c), precision() and accuracy{} (api_precision.c), the
 * view (api_view.c), narration and steps (api_steps.c), values and
 * expectations (api_expect.c, compared by api_compare.c), what a frame
 * costs (api_cost.c), a state to start from (api_state.c); the texts in
 * the lesson's language are picked in api_text.c.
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
 * lesson's language; what names the caller in the error if there is none.
 * A table must give every language the lesson speaks (whatever language it
 * runs in) and may hold, besides its languages, the keys listed in keys
 * (NULL-ended; NULL: none). */
const char *rs_api_pick(lua_State *L, rs_lesson *l, int idx, const char *what, const char *const *keys);
/* rs_api_pick with the keys' flags (RS_KEYS_*): RS_KEYS_LIST for a table
 * that also holds a list, a prediction's choice {value, en = ..., pt = ...}. */
const char *rs_api_pick_in(lua_State *L, rs_lesson *l, int idx, const char *what, const char *const *keys,
                           unsigned flags);
/* A prediction's keys (api_expect.c), for the texts picked from its table. */
extern const char *const rs_predict_keys[];

/* Appends s to the current step's narration, a line of its own. */
void rs_api_narrate(rs_lesson *l, const char *s);

/* ---- keys and names (keys.c) ---------------------------------------------------- */

#define RS_KEYS_TEXTS 1u /* the table may hold texts by language (en = ..., pt = ...) */
#define RS_KEYS_LIST 2u  /* and a list (entries 1, 2, ...) */

/* Raises "WHAT: unknown key 'K' (did you mean 'KEY'?)" (or the keys there
 * are) for a key of the table at idx that is not in keys (NULL-ended, may
 * be NULL) nor allowed by flags. */
void rs_api_keys(lua_State *L, int idx, const char *what, const char *const *keys, unsigned flags);

/* "a, b, c" of names (NULL-ended) into b (n bytes). */
void rs_api_list(const char *const *names, char *b, size_t n);

/* The languages the lesson speaks, from the table at idx: a list
 * {"en", "pt"} (languages{}) or the keys of a text (the first title{}). */
void rs_api_languages_of(lua_State *L, rs_lesson *l, int idx);

/* Raises "WHAT: no text in 'pt' ..." if the table of texts at idx lacks
 * one of the lesson's languages. */
void rs_api_check_languages(lua_State *L, rs_lesson *l, int idx, const char *what);

/* ---- the debugger (api_debugger.c) ------------------------------------------------ */

/* Sends a to the debugger, as a key of the window does, and runs a started
 * run to its stop; a refused action is a Lua error. */
void rs_api_act(lua_State *L, rs_lesson *l, rs_action a);

/* ---- comparing values (api_compare.c) --------------------------------------------- */

/* 1 if got is want to tolerance tol; else 0 and the difference in m,
 * saying the precision prec unless it is double. */
int rs_api_same(rs_lang lang, const rs_quantity *got, const rs_quantity *want, double tol,
                const char *prec, const char *name, char *m, size_t n);

/* The tolerance an expectation is checked with, never below what the
 * precision of machine epsilon eps can hold. */
double rs_api_held(double tol, double eps, const rs_quantity *want);

/* ---- the scene (api_scene.c) ------------------------------------------------------ */

/* Opens the core of src with l->opts at position 0, in l's precision, and
 * shows it; a Lua error with the core's message if it cannot be built. */
void rs_api_open_core(lua_State *L, rs_lesson *l, const rs_core_source *src);

/* ---- the script's functions, a list per file, ended by {NULL, NULL} ---------------- */

extern const luaL_Reg rs_api_debugger_fns[];
extern const luaL_Reg rs_api_scene_fns[];
extern const luaL_Reg rs_api_reading_fns[];
extern const luaL_Reg rs_api_precision_fns[];
extern const luaL_Reg rs_api_view_fns[];
extern const luaL_Reg rs_api_steps_fns[];
extern const luaL_Reg rs_api_expect_fns[];
extern const luaL_Reg rs_api_cost_fns[];
extern const luaL_Reg rs_api_state_fns[];

#endif
