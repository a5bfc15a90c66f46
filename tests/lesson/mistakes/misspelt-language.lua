-- misspelt-language.lua — a say{} whose Portuguese is under a misspelt key.
title { en = "Misspelt", pt = "Errado" }
say { en = "Here.", tp = "Aqui." }
