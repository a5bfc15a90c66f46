-- missing-language.lua — a say{} without the Portuguese the title promises.
title { en = "Missing", pt = "Falta" }
say { en = "Only English here." }
