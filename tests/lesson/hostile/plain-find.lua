-- A plain search of a long needle that nearly matches everywhere.
local s = ("x"):rep(4000000)
local i = s:find(("x"):rep(2000000) .. "y", 1, true)
