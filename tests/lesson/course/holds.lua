-- holds.lua — a lesson whose one expectation holds.
title { en = "Holds", pt = "Vale" }
scene_text [[
observer 4 3 10
target 0 1 0
angle 60
screen 16 12
up 0 1 0
sphere center 0 1 0 radius 1 color 1 1 1
]]
expect("Ty", 12)
