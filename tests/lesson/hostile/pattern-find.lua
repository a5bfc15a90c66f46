-- Backtracking inside one call of string.find: the instruction hook never
-- runs there, the counted matcher stops at the time limit.
local s = ("a"):rep(30000)
say { en = tostring(s:find(("a-"):rep(3) .. "b")) }
