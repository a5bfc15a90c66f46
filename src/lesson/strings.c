/*
 * strings.c — lesson: the string functions of the sandbox that do work
 * the instruction hook cannot see, in versions whose work is bounded:
 * find, match, gmatch and gsub on the counted matcher (pattern.c), rep of
 * an empty string without its loop.
 *
 * The hook runs between the script's instructions, so a C function runs to
 * its end unseen: Lua's pattern matcher backtracking through
 * ("a"):rep(30000):find(("a-"):rep(3) .. "b"), or string.rep("", 2^62)
 * looping over empty copies, never give the hook its turn. The functions
 * here keep Lua's arguments, results and errors, and either count their work
 * against the lesson's budget or do none that is not bounded by the
 * memory cap. The other string functions (byte, char, format, len, lower,
 * pack, packsize, reverse, sub, unpack, upper) do work proportional to a
 * string the allocator has let exist, or to the Lua stack: bounded already.
 */
#include <lauxlib.h>
#include <lualib.h>
#include <string.h>

#include "base/i18n.h"
#include "lesson/pattern.h"

/* A 1-based start position as Lua reads it: 0 and anything before the
 * string's start are 1, a negative one counts from the end. */
static size_t start_at(lua_Integer pos, size_t len)
{
    if (pos > 0)
        return (size_t)pos;
    if (pos == 0 || pos < -(lua_Integer)len)
        return 1;
    return len + (size_t)pos + 1;
}

/* 1 if p holds a byte that makes it a pattern rather than plain text. */
static int is_pattern(const char *p, size_t lp)
{
    for (size_t i = 0; i < lp; i++)
        if (strchr("^$*+?.([%-", p[i]) && p[i] != '\0')
            return 1;
    return 0;
}

/* string.find (find = 1) and string.match (find = 0). */
static int find_or_match(lua_State *L, int find)
{
    size_t ls, lp;
    const char *s = luaL_checklstring(L, 1, &ls);
    const char *p = luaL_checklstring(L, 2, &lp);
    const size_t init = start_at(luaL_optinteger(L, 3, 1), ls);
    if (init > ls + 1) { /* past the end: nothing can be found */
        luaL_pushfail(L);
        return 1;
    }
    rs_pattern m;
    rs_pattern_begin(&m, L, s, ls, p + lp);
    if (find && (lua_toboolean(L, 4) || !is_pattern(p, lp))) {
        const char *at = rs_pattern_plain(&m, s + init - 1, ls - (init - 1), p, lp);
        if (at) {
            lua_pushinteger(L, (lua_Integer)(at - s) + 1);
            lua_pushinteger(L, (lua_Integer)(at - s) + (lua_Integer)lp);
            return 2;
        }
    } else {
        const int anchor = lp > 0 && *p == '^';
        const char *from = s + init - 1;
        do {
            const char *e = rs_pattern_match(&m, from, p + anchor);
            if (e) {
                if (!find)
                    return rs_pattern_push(&m, from, e);
                lua_pushinteger(L, (lua_Integer)(from - s) + 1);
                lua_pushinteger(L, (lua_Integer)(e - s));
                return rs_pattern_push(&m, NULL, NULL) + 2;
            }
        } while (from++ < m.s_end && !anchor);
    }
    luaL_pushfail(L);
    return 1;
}

static int l_find(lua_State *L) { return find_or_match(L, 1); }
static int l_match(lua_State *L) { return find_or_match(L, 0); }

/* gmatch's iterator; upvalues: the subject, the pattern, where the next
 * search starts and where the last match ended (−1: none yet), as offsets. */
static int gmatch_next(lua_State *L)
{
    size_t ls, lp;
    const char *s = lua_tolstring(L, lua_upvalueindex(1), &ls);
    const char *p = lua_tolstring(L, lua_upvalueindex(2), &lp);
    const lua_Integer from = lua_tointeger(L, lua_upvalueindex(3));
    const lua_Integer last = lua_tointeger(L, lua_upvalueindex(4));
    rs_pattern m;
    rs_pattern_begin(&m, L, s, ls, p + lp);
    for (const char *src = s + from; src <= m.s_end; src++) {
        const char *e = rs_pattern_match(&m, src, p);
        if (e && e - s != last) { /* an empty match where the last one ended is skipped */
            lua_pushinteger(L, (lua_Integer)(e - s));
            lua_pushvalue(L, -1);
            lua_replace(L, lua_upvalueindex(3));
            lua_replace(L, lua_upvalueindex(4));
            return rs_pattern_push(&m, src, e);
        }
    }
    return 0;
}

static int l_gmatch(lua_State *L)
{
    size_t ls;
    luaL_checklstring(L, 1, &ls);
    luaL_checkstring(L, 2);
    size_t init = start_at(luaL_optinteger(L, 3, 1), ls);
    if (init > ls + 1)
        init = ls + 2; /* past the end: the iterator finds nothing */
    lua_settop(L, 2);
    lua_pushinteger(L, (lua_Integer)init - 1);
    lua_pushinteger(L, -1);
    lua_pushcclosure(L, gmatch_next, 4);
    return 1;
}

/* A replacement string for the match s..e: "%0".."%9" are captures, "%%"
 * is '%'; its scan is counted, since a long one may add nothing. */
static void add_text(rs_pattern *m, luaL_Buffer *b, const char *s, const char *e)
{
    size_t l;
    const char *r = lua_tolstring(m->L, 3, &l);
    rs_pattern_work(m, l);
    const char *pc;
    while ((pc = memchr(r, '%', l)) != NULL) {
        luaL_addlstring(b, r, (size_t)(pc - r));
        const char c = pc + 1 < r + l ? pc[1] : '\0';
        if (c == '%') {
            luaL_addchar(b, '%');
        } else if (c >= '0' && c <= '9') {
            const char *cap;
            const ptrdiff_t len = c == '0' ? e - s : rs_pattern_capture(m, c - '1', s, e, &cap);
            if (c == '0')
                luaL_addlstring(b, s, (size_t)len);
            else if (len == RS_CAP_POSITION)
                luaL_addvalue(b);
            else
                luaL_addlstring(b, cap, (size_t)len);
        } else {
            luaL_error(m->L, rs_tr_in(m->lesson->lang, N_("invalid use of '%c' in replacement string")), '%');
        }
        l -= (size_t)(pc + 2 - r);
        r = pc + 2;
    }
    luaL_addlstring(b, r, l);
}

/* Adds the replacement of the match s..e to b; returns 0 if the match is
 * kept as it was (a function or table gave false or nil). */
static int add_value(rs_pattern *m, luaL_Buffer *b, const char *s, const char *e, int kind)
{
    lua_State *L = m->L;
    if (kind == LUA_TFUNCTION) {
        lua_pushvalue(L, 3);
        lua_call(L, rs_pattern_push(m, s, e), 1);
    } else if (kind == LUA_TTABLE) {
        const char *cap;
        const ptrdiff_t len = rs_pattern_capture(m, 0, s, e, &cap);
        if (len != RS_CAP_POSITION)
            lua_pushlstring(L, cap, (size_t)len);
        lua_gettable(L, 3);
    } else {
        add_text(m, b, s, e);
        return 1;
    }
    if (!lua_toboolean(L, -1)) {
        lua_pop(L, 1);
        luaL_addlstring(b, s, (size_t)(e - s));
        return 0;
    }
    if (!lua_isstring(L, -1))
        return luaL_error(L, rs_tr_in(m->lesson->lang, N_("invalid replacement value (a %s)")),
                          luaL_typename(L, -1));
    luaL_addvalue(b);
    return 1;
}

static int l_gsub(lua_State *L)
{
    size_t ls, lp;
    const char *src = luaL_checklstring(L, 1, &ls);
    const char *p = luaL_checklstring(L, 2, &lp);
    const int kind = lua_type(L, 3);
    const lua_Integer most = luaL_optinteger(L, 4, (lua_Integer)ls + 1);
    luaL_argexpected(L, kind == LUA_TNUMBER || kind == LUA_TSTRING || kind == LUA_TFUNCTION ||
                            kind == LUA_TTABLE,
                     3, "string/function/table");
    const int anchor = lp > 0 && *p == '^';
    rs_pattern m;
    rs_pattern_begin(&m, L, src, ls, p + lp);
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    const char *last = NULL;
    lua_Integer n = 0;
    int changed = 0;
    while (n < most) {
        const char *e = rs_pattern_match(&m, src, p + anchor);
        if (e && e != last) {
            n++;
            changed |= add_value(&m, &b, src, e, kind);
            src = last = e;
        } else if (src < m.s_end) {
            luaL_addchar(&b, *src++);
        } else {
            break;
        }
        if (anchor)
            break;
    }
    if (!changed) {
        lua_pushvalue(L, 1);
    } else {
        luaL_addlstring(&b, src, (size_t)(m.s_end - src));
        luaL_pushresult(&b);
    }
    lua_pushinteger(L, n);
    return 2;
}

/* string.rep with Lua's own function (upvalue 1) except where the result
 * is empty: copies of "" with an empty separator would loop n times for
 * nothing. Otherwise every copy adds a byte to a result the allocator caps. */
static int l_rep(lua_State *L)
{
    size_t l, lsep;
    luaL_checklstring(L, 1, &l);
    luaL_checkinteger(L, 2);
    luaL_optlstring(L, 3, "", &lsep);
    if (l + lsep == 0) {
        lua_pushliteral(L, "");
        return 1;
    }
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_call(L, lua_gettop(L) - 1, 1);
    return 1;
}

void rs_strings_open(lua_State *L)
{
    static const luaL_Reg fns[] = {
        {"find", l_find}, {"match", l_match}, {"gmatch", l_gmatch}, {"gsub", l_gsub}, {NULL, NULL},
    };
    lua_getglobal(L, LUA_STRLIBNAME);
    luaL_setfuncs(L, fns, 0);
    lua_getfield(L, -1, "rep");
    lua_pushcclosure(L, l_rep, 1);
    lua_setfield(L, -2, "rep");
    lua_pop(L, 1);
}
