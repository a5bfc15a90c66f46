-- answer-text-key.lua — predict{} with a misspelt answer_text.
title { en = "Predict", pt = "Prever" }
predict { en = "One?", pt = "Um?", answer = 1, actual = function() return 1 end,
  answer_txt = { en = "one", pt = "um" } }
