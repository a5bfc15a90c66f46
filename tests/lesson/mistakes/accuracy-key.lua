-- accuracy-key.lua — accuracy{} with a misspelt precision.
title { en = "Accuracy", pt = "Exatidão" }
accuracy { precison = "float" }
