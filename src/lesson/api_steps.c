/*
 * api_steps.c — lesson: the title, the narration and the end of a step:
 * title{}, say(), pause(), slide(), and rs_api_end_step, which the runner
 * calls at the end of the script too.
 */
#include <stdio.h>

#include "lesson/api_internal.h"

/* title{en = ..., pt = ...}: the lesson's title; the first one says which
 * languages every text of the lesson gives, unless languages{} has. */
static int l_title(lua_State *L)
{
    rs_lesson *l = self(L);
    if (!l->langs_given && lua_istable(L, 1)) {
        rs_api_keys(L, 1, "title", NULL, RS_KEYS_TEXTS);
        rs_api_languages_of(L, l, 1);
    }
    l->langs_given = 1;
    snprintf(l->title, sizeof l->title, "%s", rs_api_pick(L, l, 1, "title", NULL));
    return 0;
}

/* languages{"en", "pt"}: the languages every text of the lesson gives. */
static int l_languages(lua_State *L)
{
    rs_lesson *l = self(L);
    luaL_checktype(L, 1, LUA_TTABLE);
    rs_api_keys(L, 1, "languages", NULL, RS_KEYS_LIST);
    rs_api_languages_of(L, l, 1);
    l->langs_given = 1;
    return 0;
}

static int l_say(lua_State *L)
{
    rs_lesson *l = self(L);
    rs_api_narrate(l, rs_api_pick(L, l, 1, "say", NULL));
    return 0;
}

void rs_api_end_step(lua_State *L, rs_lesson *l)
{
    if (l->slide_marked) {
        if (l->slide_fn) {
            /* Drawing and writing the page is the host's work, not the
             * lesson's: the wall-time clock stands still meanwhile, so a
             * deck of many slides has the time `lesson --check` has. */
            const double t = rs_sandbox_now();
            l->slide_fn(l->slide_user, l->slides, &l->view, l->narration);
            l->t0 += rs_sandbox_now() - t;
        }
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

const luaL_Reg rs_api_steps_fns[] = {
    {"title", l_title},  {"languages", l_languages},
    {"say", l_say},
    {"pause", l_pause},  {"slide", l_slide},
    {NULL, NULL},
};
