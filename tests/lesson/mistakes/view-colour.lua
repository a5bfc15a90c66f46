-- view-colour.lua — view{} with a key it does not have.
title { en = "View", pt = "Vista" }
view { colour = 1 }
