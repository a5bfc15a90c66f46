-- unknown-term.lua — a term the sphere's record does not have: the error lists the ones it has.
title { en = "Term", pt = "Termo" }
scene_text [[
observer 0 0 5
target 0 0 0
angle 40
screen 21 21
sphere center 0 0 0 radius 1 color 1 1 1
]]
run_to_pixel(10, 10)
expect("object[0].discriminant", 100)
