-- several.lua — three of five checks fail: each is reported at its line, and the run goes on.
title { en = "Several", pt = "Várias" }
-- VV = (0, 1, 0) − (4, 3, 10) = (−4, −2, −10); VV × UP = (10, 0, −4): DXTV = (10, 0, −4) / √116
scene_text [[
observer 4 3 10
target 0 1 0
angle 60
screen 16 12
up 0 1 0
sphere center 0 1 0 radius 1 color 1 1 1
]]
expect("Tx", 16)
expect("Tx", 17)
expect("DXTV.y", 0)
expect("DXTV.x", 0.5, 1e-3)
predict { en = "How many columns?", pt = "Quantas colunas?", answer = 15, actual = "Tx", conceal = {} }
