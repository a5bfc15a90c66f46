-- Greedy repetitions, each giving back one byte at a time: n^4 tries.
local s = ("a"):rep(20000)
local m = s:match(("a*"):rep(4) .. "b")
