/*
 * tables.c — lesson: the table functions of the sandbox whose loops the
 * instruction hook cannot see, in versions that count their work against the
 * lesson's budget as they go: insert, remove, move, and sort's comparisons.
 *
 * The length of a table is any border of it, and a table of a few dozen
 * keys (1, 2, 4, ... 2^40) has one near 2^40: table.insert(t, 1, x) then
 * shifts 2^40 entries, and table.move({}, 1, math.maxinteger - 1, 2) walks
 * 2^63 of them, inside one C call, allocating nothing. The versions here do
 * what Lua's do, with the same arguments, results and order of the moves,
 * and every TABLE_SLICE moves or comparisons are spent from the
 * lesson's budget, at their weight: a move costs about as much as a few
 * Lua instructions, a comparison by a function a call. concat and unpack are bounded already: the
 * first missing entry is an error, and a table holds what the allocator
 * lets it.
 */
#include <lauxlib.h>
#include <lualib.h>

#include "base/i18n.h"
#include "lesson/run.h"

#define TABLE_SLICE 4096 /* moves or comparisons spent from the budget at once */
#define MOVE_UNITS 4     /* units of the budget a move spends */
#define COMPARE_UNITS 16 /* and a comparison: a call, of a C function or the script's */

static rs_lesson *owner(lua_State *L) { return *(rs_lesson **)lua_getextraspace(L); }

static const char *say(lua_State *L, const char *msgid) { return rs_tr_in(owner(L)->lang, msgid); }

/* dst[to] = src[from], counted: every TABLE_SLICE moves are spent from
 * the budget (its abort does not return). */
static void move_one(lua_State *L, int src, lua_Integer from, int dst, lua_Integer to,
                     lua_Unsigned *count)
{
    lua_geti(L, src, from);
    lua_seti(L, dst, to);
    if (++*count % TABLE_SLICE == 0)
        rs_sandbox_spend(L, owner(L), TABLE_SLICE * MOVE_UNITS);
}

static int l_insert(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    const lua_Integer e = (lua_Integer)((lua_Unsigned)luaL_len(L, 1) + 1u); /* the first empty entry */
    lua_Integer pos = e;
    lua_Unsigned count = 0;
    switch (lua_gettop(L)) {
    case 2: break;
    case 3:
        pos = luaL_checkinteger(L, 2);
        luaL_argcheck(L, (lua_Unsigned)pos - 1u < (lua_Unsigned)e, 2,
                      say(L, N_("position out of bounds")));
        for (lua_Integer i = e; i > pos; i--)
            move_one(L, 1, i - 1, 1, i, &count);
        break;
    default: return luaL_error(L, "%s", say(L, N_("wrong number of arguments to 'insert'")));
    }
    lua_seti(L, 1, pos);
    return 0;
}

static int l_remove(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    const lua_Integer size = luaL_len(L, 1);
    lua_Integer pos = luaL_optinteger(L, 2, size);
    lua_Unsigned count = 0;
    if (pos != size) /* a position given: 1 .. size + 1 */
        luaL_argcheck(L, (lua_Unsigned)pos - 1u <= (lua_Unsigned)size, 2,
                      say(L, N_("position out of bounds")));
    lua_geti(L, 1, pos); /* the result */
    for (; pos < size; pos++)
        move_one(L, 1, pos + 1, 1, pos, &count);
    lua_pushnil(L);
    lua_seti(L, 1, pos);
    return 1;
}

static int l_move(lua_State *L)
{
    const lua_Integer f = luaL_checkinteger(L, 2), e = luaL_checkinteger(L, 3),
                      t = luaL_checkinteger(L, 4);
    const int tt = lua_isnoneornil(L, 5) ? 1 : 5;
    luaL_checktype(L, 1, LUA_TTABLE);
    luaL_checktype(L, tt, LUA_TTABLE);
    if (e >= f) {
        luaL_argcheck(L, f > 0 || e < LUA_MAXINTEGER + f, 3, say(L, N_("too many elements to move")));
        const lua_Integer n = e - f + 1;
        luaL_argcheck(L, t <= LUA_MAXINTEGER - n + 1, 4, say(L, N_("destination wrap around")));
        lua_Unsigned count = 0;
        /* upwards unless the ranges overlap with the destination after the source */
        if (t > e || t <= f || (tt != 1 && !lua_compare(L, 1, tt, LUA_OPEQ)))
            for (lua_Integer i = 0; i < n; i++)
                move_one(L, 1, f + i, tt, t + i, &count);
        else
            for (lua_Integer i = n - 1; i >= 0; i--)
                move_one(L, 1, f + i, tt, t + i, &count);
    }
    lua_pushvalue(L, tt);
    return 1;
}

/* sort's comparison, counted; upvalues: the script's function (or nil for
 * '<'), the comparisons so far. */
static int compare(lua_State *L)
{
    const lua_Integer count = lua_tointeger(L, lua_upvalueindex(2)) + 1;
    lua_pushinteger(L, count);
    lua_replace(L, lua_upvalueindex(2));
    if (count % TABLE_SLICE == 0)
        rs_sandbox_spend(L, owner(L), TABLE_SLICE * COMPARE_UNITS);
    if (lua_isnil(L, lua_upvalueindex(1))) {
        lua_pushboolean(L, lua_compare(L, 1, 2, LUA_OPLT));
        return 1;
    }
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_settop(L, 3);
    lua_call(L, 2, 1);
    return 1;
}

/* table.sort with Lua's own function (upvalue 1), given the counted
 * comparison: a comparison by a C function (table.sort(t, type) over a
 * border near 2^31) would otherwise run unseen. */
static int l_sort(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    if (!lua_isnoneornil(L, 2))
        luaL_checktype(L, 2, LUA_TFUNCTION);
    lua_settop(L, 2);
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_pushvalue(L, 1);
    lua_pushvalue(L, 2);
    lua_pushinteger(L, 0);
    lua_pushcclosure(L, compare, 2);
    lua_call(L, 2, 0);
    return 0;
}

void rs_tables_open(lua_State *L)
{
    static const luaL_Reg fns[] = {
        {"insert", l_insert}, {"remove", l_remove}, {"move", l_move}, {NULL, NULL},
    };
    lua_getglobal(L, LUA_TABLIBNAME);
    luaL_setfuncs(L, fns, 0);
    lua_getfield(L, -1, "sort");
    lua_pushcclosure(L, l_sort, 1);
    lua_setfield(L, -2, "sort");
    lua_pop(L, 1);
}
