-- reading-key.lua — reading{} with a misspelt stepping.
title { en = "Reading", pt = "Leitura" }
reading { steping = "incremental" }
