-- predict-key.lua — predict{} with a misspelt reveal.
title { en = "Predict", pt = "Prever" }
scene_text [[
observer 0 0 5
target 0 0 0
angle 40
screen 8 8
up 0 1 0
sphere center 0 0 0 radius 1 color 1 1 1
]]
predict { en = "Which object?", pt = "Qual objeto?", answer = 0, actual = "winner",
  revael = function() step_out() end }
