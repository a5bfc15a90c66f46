-- view-key.lua — view{} with a misspelt highlight.
title { en = "View", pt = "Vista" }
scene_text [[
observer 0 0 5
target 0 0 0
angle 40
screen 8 8
up 0 1 0
sphere center 0 0 0 radius 1 color 1 1 1
]]
view { highlite = { "VV" } }
