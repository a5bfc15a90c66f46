-- The stop is not an error a pcall can keep: it is raised again at once.
local s = ("a"):rep(30000)
while true do pcall(string.find, s, "a-a-a-b") end
