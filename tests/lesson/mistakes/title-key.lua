-- title-key.lua — a title whose English is under a misspelt key.
title { en_ = "Title", pt = "Título" }
