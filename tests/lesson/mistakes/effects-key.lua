-- effects-key.lua — effects{} with a misspelt ambient.
title { en = "Effects", pt = "Efeitos" }
scene_text [[
observer 0 0 5
target 0 0 0
angle 40
screen 8 8
up 0 1 0
sphere center 0 0 0 radius 1 color 1 1 1
]]
effects { "lambert", ambeint = 0 }
