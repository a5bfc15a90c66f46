-- a narration saved in Latin-1, not UTF-8: refused by lesson --check
title { en = "Latin-1", pt = "Latin-1" }
scene "good.scene"
say { en = "The ray V.", pt = "O raio V passa pela tela e não acerta nada." }
pause()
