-- breaks.lua — an expectation that holds, then a Lua error that stops the lesson.
title { en = "Breaks", pt = "Quebra" }
expect(2, 2)
local t = nil
local y = t.y
