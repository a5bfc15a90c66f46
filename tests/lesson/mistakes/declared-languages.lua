-- declared-languages.lua — languages{} says which languages every text gives.
languages { "en", "pt" }
title "A title in no language in particular"
say { en = "Here.", pt = "Aqui." }
predict { en = "Which?", answer = 1, actual = function() return 1 end,
          explain = { en = "Because." } }
