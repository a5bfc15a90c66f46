/*
 * sandbox.c — lesson: the Lua state a lesson runs in, and its guards.
 *
 * Only the base, string, math, table and utf8 libraries are opened, and the
 * base functions that reach outside the script (load, loadfile, dofile,
 * require, print), that change the collector (collectgarbage) or that get
 * past metatables (getmetatable, setmetatable, raw*) are removed, as is
 * string.dump. An unknown global is an error naming it, so a misspelt API
 * call says so instead of "attempt to call a nil value".
 *
 * Guards: the allocator refuses to hold more than RS_LESSON_MEMORY bytes;
 * the run's work is counted against a budget (l->budget units), the same on
 * every machine, so that whether a lesson passes never depends on the
 * machine's speed or load. A unit is one Lua instruction (a count hook
 * every HOOK_EVERY instructions spends HOOK_EVERY), one sub-step the
 * debugger moves (rs_api_act), one move or comparison of the table
 * functions, one unit of the pattern matcher's work (pattern.h); each
 * question of the core's long work to l->cancel spends l->per_ask, the
 * RS_CANCEL_SLICE sub-steps it comes after (a stepper built, a run), or a
 * row of accuracy{}'s pixels at their weight (api_precision.c). The wall clock (l->seconds) is only a safety
 * net behind the budget, for work that is slow per unit (under valgrind). Once a limit is hit (or the run must stop at a step) the hook is
 * re-armed with count 1, so every further instruction raises the abort
 * again: a pcall or a message handler that catches it only meets it at its
 * next instruction, and the run unwinds to rs_lesson_run. Threads created
 * from this state inherit the hook (lua_newthread copies it), so the limits
 * hold in every coroutine as well.
 */
#include <lauxlib.h>
#include <lualib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "base/i18n.h"
#include "lesson/run.h"

#define HOOK_EVERY 1000 /* instructions between two checks of the limits */
#define MAX_DEPTH 2000  /* nested calls: a lesson needs a handful; a runaway recursion is stopped here, long before Lua's own limit */

double rs_sandbox_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void where(lua_State *L, lua_Debug *ar, char *buf, size_t n);

/* lua_Alloc with a cap. A refused allocation makes Lua raise "not enough
 * memory"; the run is then also marked as over its limit, so that a pcall
 * cannot retry its way to the cap again and again. */
static void *capped_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
    rs_lesson *l = ud;
    const size_t old = ptr ? osize : 0;
    if (nsize == 0) {
        free(ptr);
        l->mem_used -= old;
        return NULL;
    }
    if (nsize > old && l->mem_used - old + nsize > RS_LESSON_MEMORY) {
        if (l->abort == RS_ABORT_NONE && l->L) {
            /* Reading the call stack allocates nothing, so the place can be
             * taken here, where the memory ran out (a C function such as
             * string.rep may never reach the hook again). */
            char at[200];
            where(l->L, NULL, at, sizeof at);
            l->abort = RS_ABORT_LIMIT;
            l->abort_placed = 1;
            snprintf(l->abort_msg, sizeof l->abort_msg, rs_tr_in(l->lang, N_("%sthe lesson used more than %u MB of memory")),
                     at, RS_LESSON_MEMORY >> 20);
            lua_sethook(l->L, lua_gethook(l->L), LUA_MASKCOUNT, 1);
        }
        return NULL;
    }
    void *p = realloc(ptr, nsize);
    if (p)
        l->mem_used = l->mem_used - old + nsize;
    return p;
}

/* A chunk's file name whole: short_src is cut to its last few dozen bytes. */
static const char *file_of(const lua_Debug *d)
{
    return d->source && d->source[0] == '@' ? d->source + 1 : d->short_src;
}

/* "FILE:LINE: " of the running Lua code, or "" outside it. */
static void where(lua_State *L, lua_Debug *ar, char *buf, size_t n)
{
    lua_Debug d;
    buf[0] = '\0';
    if (ar && lua_getinfo(L, "Sl", ar) && ar->currentline > 0) {
        snprintf(buf, n, "%s:%d: ", file_of(ar), ar->currentline);
        return;
    }
    for (int level = 0; lua_getstack(L, level, &d); level++)
        if (lua_getinfo(L, "Sl", &d) && d.currentline > 0) {
            snprintf(buf, n, "%s:%d: ", file_of(&d), d.currentline);
            return;
        }
}

/* Keeps the first abort's kind and message, with the place where it was
 * met, and arms the hook at every instruction. */
static void arm(lua_State *L, rs_lesson *l, lua_Debug *ar, rs_abort why, const char *msg)
{
    if (l->abort == RS_ABORT_NONE) {
        l->abort = why;
        snprintf(l->abort_msg, sizeof l->abort_msg, "%s", msg);
        l->abort_placed = 0;
    }
    if (!l->abort_placed) {
        char at[200], m[400];
        where(L, ar, at, sizeof at);
        snprintf(m, sizeof m, "%.399s", l->abort_msg);
        snprintf(l->abort_msg, sizeof l->abort_msg, "%s%s", at, m);
        l->abort_placed = 1;
    }
    lua_sethook(L, lua_gethook(L), LUA_MASKCOUNT, 1);
}

/* The message of a run over its budget or its wall time into m (n bytes);
 * 0 if it is within both. The budget is looked at first, so that a run
 * over both says the same on every machine. */
static int over(const rs_lesson *l, char *m, size_t n)
{
    if (l->work > l->budget)
        snprintf(m, n, rs_tr_in(l->lang, N_("the lesson's budget of %lld units of work is spent (Lua "
                                            "instructions, the debugger's sub-steps, pixels rendered; "
                                            "set RAYSTEP_LESSON_BUDGET for more)")),
                 l->budget);
    else if (rs_sandbox_now() - l->t0 > l->seconds)
        snprintf(m, n, rs_tr_in(l->lang, N_("the lesson ran too long (more than %g s; set RAYSTEP_LESSON_SECONDS for more)")),
                 l->seconds);
    else
        return 0;
    return 1;
}

static void hook(lua_State *L, lua_Debug *ar)
{
    rs_lesson *l = *(rs_lesson **)lua_getextraspace(L);
    if (l->abort == RS_ABORT_NONE) {
        char m[300];
        lua_Debug deep;
        l->work += HOOK_EVERY;
        if (lua_getstack(L, MAX_DEPTH, &deep))
            snprintf(m, sizeof m, rs_tr_in(l->lang, N_("runaway recursion (more than %d nested calls)")),
                     MAX_DEPTH);
        else if (!over(l, m, sizeof m))
            return;
        arm(L, l, ar, RS_ABORT_LIMIT, m);
    } else {
        arm(L, l, ar, l->abort, NULL); /* the allocator's abort gets its place here */
    }
    lua_pushstring(L, l->abort_msg);
    lua_error(L);
}

int rs_sandbox_abort(lua_State *L, rs_lesson *l, rs_abort why, const char *msg)
{
    arm(L, l, NULL, why, msg);
    lua_pushstring(L, l->abort_msg);
    return lua_error(L);
}

void rs_sandbox_spend(lua_State *L, rs_lesson *l, long long units)
{
    char m[300];
    l->work += units;
    if (over(l, m, sizeof m))
        rs_sandbox_abort(L, l, RS_ABORT_LIMIT, m);
}

/* rs_cancel's question for the core's long work (a run of a frame, a
 * stepper built, accuracy{}'s renders), asked after each slice of it:
 * spends the slice, then says whether the run is over its budget or time. */
static int over_limits(void *user)
{
    rs_lesson *l = user;
    char m[300];
    l->work += l->per_ask;
    return over(l, m, sizeof m);
}

/* The name a script's slip most likely meant, among the globals of the
 * table at 1 (its API, Lua's libraries, its own); the table keeps the
 * strings alive. */
static const char *meant(lua_State *L, const char *name)
{
    enum { MOST = 256 };
    const char *names[MOST + 1];
    int n = 0;
    for (lua_pushnil(L); n < MOST && lua_next(L, 1); lua_pop(L, 1))
        if (lua_type(L, -2) == LUA_TSTRING)
            names[n++] = lua_tostring(L, -2);
    if (n == MOST)
        lua_pop(L, 1); /* the key lua_next was to go on from */
    names[n] = NULL;
    return rs_api_nearest(name, names);
}

/* __index of the globals: a name the script never defined. */
static int unknown_global(lua_State *L)
{
    const char *name = lua_tostring(L, 2);
    const rs_lesson *l = *(rs_lesson **)lua_getextraspace(L);
    const char *near = name ? meant(L, name) : NULL;
    if (near)
        return luaL_error(L, rs_tr_in(l->lang, N_("unknown name '%s' (did you mean '%s'?)")), name, near);
    return luaL_error(L, rs_tr_in(l->lang, N_("unknown name '%s' (the lesson API is listed in docs/lessons.md)")),
                      name ? name : "?");
}

lua_State *rs_sandbox_open(rs_lesson *l)
{
    l->mem_used = 0;
    l->work = 0;
    l->per_ask = RS_CANCEL_SLICE;
    l->abort = RS_ABORT_NONE;
    l->abort_msg[0] = '\0';
    l->abort_placed = 0;
    l->L = NULL;
    l->t0 = rs_sandbox_now();
    l->cancel = (rs_cancel){over_limits, l};
    lua_State *L = lua_newstate(capped_alloc, l);
    l->L = L;
    if (!L)
        return NULL;
    *(rs_lesson **)lua_getextraspace(L) = l;
    static const luaL_Reg libs[] = {
        {LUA_GNAME, luaopen_base},        {LUA_STRLIBNAME, luaopen_string},
        {LUA_MATHLIBNAME, luaopen_math},  {LUA_TABLIBNAME, luaopen_table},
        {LUA_UTF8LIBNAME, luaopen_utf8},
    };
    for (size_t i = 0; i < sizeof libs / sizeof libs[0]; i++) {
        luaL_requiref(L, libs[i].name, libs[i].func, 1);
        lua_pop(L, 1);
    }
    static const char *const removed[] = {"load", "loadfile", "dofile", "require", "print",
                                          "collectgarbage", "getmetatable", "setmetatable",
                                          "rawget", "rawset", "rawequal", "rawlen"};
    for (size_t i = 0; i < sizeof removed / sizeof removed[0]; i++) {
        lua_pushnil(L);
        lua_setglobal(L, removed[i]);
    }
    lua_getglobal(L, LUA_STRLIBNAME);
    lua_pushnil(L);
    lua_setfield(L, -2, "dump");
    lua_pop(L, 1);
    rs_strings_open(L);
    rs_tables_open(L);
    /* package.loaded still lists the libraries; the script has no way to it
     * without require, but it holds nothing outside the sandbox either. */
    rs_api_open(L, l);
    lua_pushglobaltable(L);
    lua_newtable(L);
    lua_pushcfunction(L, unknown_global);
    lua_setfield(L, -2, "__index");
    lua_setmetatable(L, -2);
    lua_pop(L, 1);
    lua_sethook(L, hook, LUA_MASKCOUNT, HOOK_EVERY);
    return L;
}

void rs_sandbox_close(rs_lesson *l)
{
    if (l->L)
        lua_close(l->L);
    l->L = NULL;
}
