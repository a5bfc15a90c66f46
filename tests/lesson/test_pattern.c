/*
 * test_pattern.c — the sandbox's string.find, match, gmatch and gsub
 * (strings.c on pattern.c), string.rep, and table.insert, remove, move and
 * sort (tables.c) give what Lua's own functions give: the same results and
 * the same errors, for the manual's examples and for thousands of subjects
 * and patterns made up of every kind of item, malformed ones included; and
 * they stop at the lesson's budget, at the same count every time, where
 * Lua's run on, and at its wall-time safety net.
 */
#include <criterion/criterion.h>
#include <lauxlib.h>
#include <lualib.h>
#include <stdlib.h>

#include "lesson/run.h"

/* A Lua state with every library, Lua's own functions kept as lua_str.NAME
 * and lua_tab.NAME, the sandbox's installed over them and kept as our_str
 * and our_tab, and a lesson whose time limit is `seconds` and budget
 * `budget` units. */
static lua_State *both(rs_lesson *l, double seconds, long long budget)
{
    lua_State *L = luaL_newstate();
    luaL_openlibs(L);
    l->lang = RS_LANG_EN;
    l->t0 = rs_sandbox_now();
    l->seconds = seconds;
    l->budget = budget;
    *(rs_lesson **)lua_getextraspace(L) = l;
    static const char keep[] =
        "lua_str, lua_tab, our_str, our_tab = {}, {}, {}, {}\n"
        "local s, t = {'find', 'match', 'gmatch', 'gsub', 'rep'}, {'insert', 'remove', 'move', 'sort'}\n"
        "function copy(into, names, from) for _, k in ipairs(names) do into[k] = from[k] end end\n"
        "copy(lua_str, s, string); copy(lua_tab, t, table)\n"
        "names_s, names_t = s, t\n";
    cr_assert_eq(luaL_dostring(L, keep), LUA_OK, "%s", lua_tostring(L, -1));
    rs_strings_open(L);
    rs_tables_open(L);
    cr_assert_eq(luaL_dostring(L, "copy(our_str, names_s, string); copy(our_tab, names_t, table)"),
                 LUA_OK, "%s", lua_tostring(L, -1));
    return L;
}

/* Runs the chunk, which returns nil or the first difference found. */
static void expect_none(lua_State *L, const char *chunk)
{
    cr_assert_eq(luaL_dostring(L, chunk), LUA_OK, "%s", lua_tostring(L, -1));
    cr_expect(lua_isnil(L, -1), "%s", lua_tostring(L, -1));
}

/* What both sides share: `same(name, f, g, ...)` calls f and g on the same
 * arguments and describes the difference of their results or errors. */
static const char compare[] =
    "local function show(v) if type(v) == 'string' then return string.format('%q', v) end return tostring(v) end\n"
    "local function pack(ok, ...) return {ok = ok, n = select('#', ...), ...} end\n"
    "function same(what, f, g, ...)\n"
    "  local a, b = pack(pcall(f, ...)), pack(pcall(g, ...))\n"
    "  local args = {} for i = 1, select('#', ...) do args[i] = show((select(i, ...))) end\n"
    "  local call = what .. '(' .. table.concat(args, ', ') .. ')'\n"
    "  if a.ok ~= b.ok then return call .. ': Lua ' .. (a.ok and 'succeeds' or 'fails: ' .. show(a[1])) ..\n"
    "    ', ours ' .. (b.ok and 'succeeds' or 'fails: ' .. show(b[1])) end\n"
    "  if a.n ~= b.n then return call .. ': ' .. a.n .. ' results from Lua, ' .. b.n .. ' from ours' end\n"
    "  for i = 1, a.n do\n"
    "    local x, y = a[i], b[i]\n"
    /* an argument's error as Lua words it, but for the function's name,
     * which Lua looks up where the function was found, and its number,
     * which Lua 5.4.4's table.remove gives as #1 for the position */
    "    if not a.ok then x, y = lua_str.gsub(x, \"#%d+ to '[^']*'\", ''), lua_str.gsub(y, \"#%d+ to '[^']*'\", '') end\n"
    "    if type(x) == 'table' then x, y = table.concat(x, ','), table.concat(y, ',') end\n"
    "    if x ~= y then return call .. ': result ' .. i .. ' is ' .. show(x) .. ' from Lua, ' .. show(y) .. ' from ours' end\n"
    "  end\n"
    "end\n"
    /* gmatch's every match (at most 50), as one list */
    "function all(gmatch) return function(s, p, init)\n"
    "  local out = {} for a, b, c in gmatch(s, p, init) do out[#out + 1] = show(a) .. '|' .. show(b) .. '|' .. show(c)\n"
    "    if #out == 50 then break end end\n"
    "  return out end end\n";

Test(pattern, the_manuals_examples)
{
    rs_lesson l = {0};
    lua_State *L = both(&l, 1e9, RS_LESSON_BUDGET_MAX);
    cr_assert_eq(luaL_dostring(L, compare), LUA_OK, "%s", lua_tostring(L, -1));
    expect_none(L,
        "local cases = {\n"
        "  {'find', 'hello world', 'o w'}, {'find', 'hello world', 'l+'}, {'find', 'a.b', '.', 1, true},\n"
        "  {'find', 'hello', 'l', -2}, {'find', 'hello', '', 10}, {'find', 'hello', '', 6}, {'find', '', ''},\n"
        "  {'match', 'hello world from Lua', '(%w+) (%w+)'}, {'match', ' x = 1 ', '^%s*(.-)%s*$'},\n"
        "  {'match', 'THE (quick) fox', '%((%a+)%)'}, {'match', 'f(a(b)c)d', '%b()'},\n"
        "  {'match', 'THE (quick) fox', '%f[%a]%a+'}, {'match', 'key = value', '()(%w+)()'},\n"
        "  {'match', 'abcabc', '(abc)%1'}, {'match', '[[x]]', '%[(=*)%[(.-)%]%1%]'},\n"
        "  {'match', 'a,b,,c', '([^,]*),'}, {'match', 'x', '(('}, {'match', 'x', 'x)'}, {'match', 'x', '%'},\n"
        "  {'match', 'x', '[a'}, {'match', 'x', '%b'}, {'match', 'x', '%fx'}, {'match', 'x', '(x)%2'},\n"
        "  {'match', 'x', '(x'}, {'match', ('a'):rep(300), ('a?'):rep(250)},\n"
        "  {'gsub', 'hello world', '(%w+)', '%1 %1'}, {'gsub', 'hello world', '%w+', '%0 %0', 1},\n"
        "  {'gsub', 'hello world from Lua', '(%w+)%s*(%w+)', '%2 %1'}, {'gsub', 'abc', '', '-'},\n"
        "  {'gsub', 'hello', 'l', {l = 'L'}}, {'gsub', 'hello', '(l)', {l = false}}, {'gsub', 'x', 'x', '%'},\n"
        "  {'gsub', 'x', 'x', '%2'}, {'gsub', 'x', 'x', '%a'}, {'gsub', 'x', '()', '%1'}, {'gsub', 'abc', '^a', 7},\n"
        "  {'gsub', 'abc', '.', {a = 1, b = true}}, {'gsub', 'abc', 'b*', '-'}, {'gsub', 'x', 'x'},\n"
        "  {'gsub', 'abc', '%w', string.upper}, {'gsub', 'abc', '%w', function() return {} end},\n"
        "  {'rep', 'ab', 3, ','}, {'rep', '', 5}, {'rep', '', 3, ''}, {'rep', 'x', 0}, {'rep', 'x', -1, 'y'},\n"
        "}\n"
        "for _, c in ipairs(cases) do\n"
        "  local name = c[1]\n"
        "  local d = same(name, lua_str[name], our_str[name], table.unpack(c, 2, 5))\n"
        "  if d then return d end\n"
        "end\n"
        /* Lua's own loops 2^63 times over empty copies */
        "if our_str.rep('', math.maxinteger) ~= '' then return 'rep of an empty string is not empty' end\n"
        "for _, c in ipairs({{'hello world from Lua', '%a+'}, {'from=world, to=Lua', '(%w+)=(%w+)'},\n"
        "    {'abc', ''}, {'abc', 'b*'}, {'abc', '()'}, {'aaa', 'a', 2}, {'aaa', 'a', 9}, {'^a^', '^a'}}) do\n"
        "  local d = same('gmatch', all(lua_str.gmatch), all(our_str.gmatch), c[1], c[2], c[3])\n"
        "  if d then return d end\n"
        "end\n");
    lua_close(L);
}

/* Subjects of a few bytes and patterns of a few items drawn from every
 * kind, with a fixed seed: find, match, gmatch and gsub on each. */
Test(pattern, thousands_of_made_up_patterns)
{
    rs_lesson l = {0};
    lua_State *L = both(&l, 1e9, RS_LESSON_BUDGET_MAX);
    cr_assert_eq(luaL_dostring(L, compare), LUA_OK, "%s", lua_tostring(L, -1));
    expect_none(L,
        "math.randomseed(25)\n"
        "local atoms = {'a', 'b', 'x', '.', '%a', '%d', '%s', '%w', '%A', '%S', '%p', '%x', '%%', '%.', '%(', '[ab]',\n"
        "  '[^a]', '[a-c]', '[%d_]', '[]a]', '[^]]', '[a-]', '[%a%]]', '%b()', '%bxx', '%f[%w]', '%f[%z]', '%f[^a]',\n"
        "  '(', ')', '()', '%1', '%2', '%0', '$', '^', '-', '*', '[', '%', '%b', '%f', ']', '\\0', '[\\0a]'}\n"
        "local quants = {'', '', '', '*', '+', '-', '?'}\n"
        "local bytes = {'a', 'a', 'b', 'x', ' ', '(', ')', '1', '_', ']', '%', '.', '-', '^', '$', '\\0', 'A'}\n"
        "local function pick(t) return t[math.random(#t)] end\n"
        "local repls = {'%0', '<%1>', '%%', 'y', '%2', '%', '', '[%0%0]', 5, {a = 'A', b = false, x = 1},\n"
        "  function(a, b) if a == 'a' then return nil end return tostring(a) .. tostring(b) end,\n"
        "  function() return 2.5 end, {[1] = 'one'}}\n"
        "for i = 1, 20000 do\n"
        "  local p = {} for k = 1, math.random(0, 5) do p[k] = pick(atoms) .. pick(quants) end\n"
        "  p = table.concat(p)\n"
        "  local s = {} for k = 1, math.random(0, 10) do s[k] = pick(bytes) end\n"
        "  s = table.concat(s)\n"
        "  local init = pick({nil, 1, 2, -1, -3, 0, 20})\n"
        "  local d = same('find', lua_str.find, our_str.find, s, p, init, pick({nil, false, true}))\n"
        "    or same('match', lua_str.match, our_str.match, s, p, init)\n"
        "    or same('gmatch', all(lua_str.gmatch), all(our_str.gmatch), s, p, init)\n"
        "    or same('gsub', lua_str.gsub, our_str.gsub, s, p, pick(repls), pick({nil, 0, 1, 2}))\n"
        "  if d then return d end\n"
        "end\n");
    lua_close(L);
}

/* insert, remove, move and sort on small tables, in range and out. */
Test(pattern, the_table_functions_as_lua_has_them)
{
    rs_lesson l = {0};
    lua_State *L = both(&l, 1e9, RS_LESSON_BUDGET_MAX);
    cr_assert_eq(luaL_dostring(L, compare), LUA_OK, "%s", lua_tostring(L, -1));
    expect_none(L,
        "math.randomseed(25)\n"
        "local function fresh(n) local t = {} for i = 1, n do t[i] = (n * 7 + i * 3) % 5 end return t end\n"
        "local function after(f) return function(n, ...) local t = fresh(n); local r = {f(t, ...)}\n"
        "  return table.concat(t, ','), table.concat(r, ',') end end\n"
        "local pos = {-1, 0, 1, 2, 3, 5, 6, 7, math.maxinteger, math.mininteger}\n"
        "local near = {-1, 0, 1, 2, 3, 5, 6, 7} -- a range to math.maxinteger runs Lua's move for ever\n"
        "local function pick(t) return t[math.random(#t)] end\n"
        "for i = 1, 3000 do\n"
        "  local n = math.random(0, 6)\n"
        "  local d\n"
        "  d = same('insert', after(lua_tab.insert), after(our_tab.insert), n, pick(pos), 9)\n"
        "  if d then return d end\n"
        "  d = same('insert', after(lua_tab.insert), after(our_tab.insert), n, 9)\n"
        "  if d then return d end\n"
        "  d = same('remove', after(lua_tab.remove), after(our_tab.remove), n, pick(pos))\n"
        "  if d then return d end\n"
        "  d = same('move', after(lua_tab.move), after(our_tab.move), n, pick(near), pick(near), pick(near))\n"
        "  if d then return d end\n"
        "  d = same('sort', after(lua_tab.sort), after(our_tab.sort), n, pick({nil, function(a, b) return a > b end}))\n"
        "  if d then return d end\n"
        "end\n");
    lua_close(L);
}

/* Where Lua's function runs for seconds or for ever, the sandbox's stops at
 * the budget (here 10⁷ units, the clock out of the way) with the lesson's
 * message, and at the same count of units twice: past the budget by less
 * than the largest amount spent at once (a pattern's slice, 2^16 units; a
 * table's, 4096 comparisons of 16 units); and at the wall-time safety net
 * (here 0.2 s, with no budget in the way). */
Test(pattern, the_costly_calls_stop_at_the_budget)
{
    static const char *const calls[] = {
        "local s = ('a'):rep(400); s:find(('a-'):rep(3) .. 'b')",
        "local s = ('a'):rep(30000); s:match(('a*'):rep(4) .. 'b')",
        "for w in (('a'):rep(5000)):gmatch('(a-)(a-)(a-)b') do end",
        "local s = ('a'):rep(3000) .. 'c'; s:gsub('a*a*a*b', 'x')",
        "local s = ('x'):rep(4e6); s:find(('x'):rep(2e6) .. 'y')",
        "local s = ('x'):rep(2e5); s:gsub('', ('%0'):rep(2e5))",
        "table.move({}, 1, math.maxinteger - 1, 2)",
        "local t = {} for k = 40, 3, -1 do t[1 << k] = 1 end t[4] = 1 t[2] = 1 t[1] = 1 table.insert(t, 1, 0)",
        "local t = {} for k = 40, 3, -1 do t[1 << k] = 1 end t[4] = 1 t[2] = 1 t[1] = 1 table.remove(t, 1)",
        "local t = {} for k = 30, 3, -1 do t[1 << k] = true end t[4], t[2], t[1] = true, true, true table.sort(t, type)",
    };
    const long long budget = 10000000, most = 4096 * 16;
    for (size_t i = 0; i < sizeof calls / sizeof calls[0]; i++) {
        long long spent[2];
        for (int run = 0; run < 2; run++) {
            rs_lesson l = {0};
            lua_State *L = both(&l, 1e9, budget);
            cr_expect_neq(luaL_dostring(L, calls[i]), LUA_OK, "%s ran to its end", calls[i]);
            cr_expect(strstr(lua_tostring(L, -1), "the lesson's budget of 10000000 units of work is spent (Lua "
                                                  "instructions, the debugger's sub-steps, pixels rendered; set "
                                                  "RAYSTEP_LESSON_BUDGET for more)"),
                      "%s: %s", calls[i], lua_tostring(L, -1));
            spent[run] = l.work;
            lua_close(L);
        }
        cr_expect(spent[0] > budget && spent[0] <= budget + most, "%s stopped at %lld units", calls[i], spent[0]);
        cr_expect_eq(spent[0], spent[1], "%s stopped at %lld units, then at %lld", calls[i], spent[0], spent[1]);
    }
    for (size_t i = 0; i < 2; i++) {
        rs_lesson l = {0};
        lua_State *L = both(&l, 0.2, RS_LESSON_BUDGET_MAX);
        const double t0 = rs_sandbox_now();
        cr_expect_neq(luaL_dostring(L, calls[i]), LUA_OK, "%s ran to its end", calls[i]);
        const double took = rs_sandbox_now() - t0;
        cr_expect(strstr(lua_tostring(L, -1), "the lesson ran too long (more than 0.2 s; set RAYSTEP_LESSON_SECONDS for more)"), "%s: %s",
                  calls[i], lua_tostring(L, -1));
        cr_expect_lt(took, 2.0, "%s stopped after %.2f s, not near 0.2 s", calls[i], took);
        lua_close(L);
    }
}
