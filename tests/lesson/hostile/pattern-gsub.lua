-- A set and a back-reference: each try compares, then gives back.
local s = ("ab"):rep(10000)
local t = s:gsub("([ab]*)[ab]*%1c", "x")
