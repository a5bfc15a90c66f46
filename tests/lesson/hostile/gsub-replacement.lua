-- A replacement that adds nothing, scanned at every one of 200 001 matches.
local s = ("x"):rep(200000)
local t = s:gsub("", ("%0"):rep(200000))
