-- 03-dxtv-dytv.lua — the displacement vectors DXTV and DYTV, by cross products.
title { en = "3. DXTV and DYTV by cross products", pt = "3. DXTV e DYTV por produtos vetoriais" }
scene "../scenes/lecture-16x12.scene"
reading { stepping = "incremental" } -- the lecture's loop: V = V + DXTF, pixel after pixel
view { preset = "behind", highlight = { "VV", "UP", "DXTF" } }
camera("DXTV") -- DXTV just built: VV × UP worked out component by component
say {
  en = "DXTV = (VV × UP) / |VV × UP|: perpendicular to VV and to UP, one unit along the screen's rows.",
  pt = "DXTV = (VV × UP) / |VV × UP|: perpendicular a VV e a UP, um vetor unitário na direção das linhas da tela.",
}
-- VV × UP = (−4, −2, −10) × (0, 1, 0) = (10, 0, −4), |VV × UP| = √116
expect("DXTV", { 10 / math.sqrt(116), 0, -4 / math.sqrt(116) }, 1e-12)
expect("DXTV", { 0.9284767, 0, -0.3713907 }, 1e-7)
slide()
pause()

reading { errata = { "upside-down" } }
view { highlight = { "DYTF" } }
say {
  en = "The notes then take DYTV = (DXTV × VV) / |DXTV × VV|.",
  pt = "A aula define então DYTV = (DXTV × VV) / |DXTV × VV|.",
}
predict {
  en = "With UP = (0, 1, 0), does this DYTV point up or down?",
  pt = "Com UP = (0; 1; 0), este DYTV aponta para cima ou para baixo?",
  -- asked while the camera stands at DXTV: DYTV, DYTF and VV0 are not
  -- built yet; the reveal builds DYTV (its cross product worked out)
  reveal = function() camera("DYTV") end,
  answer = 1, actual = function() return sign(value("DYTV.y")) end,
  -- the status bar's "upside-down" would say it
  conceal = { "DYTF", "VV0", "status.reading" },
  choices = { { 1, en = "up", pt = "para cima" }, { -1, en = "down", pt = "para baixo" } },
  answer_text = { en = "up: DYTV.y > 0.", pt = "para cima: DYTV.y > 0." },
  explain = {
    en = "So VV0 = VV1 − TY/2·DYTF is the bottom-left corner, and on a raster whose row 0 is the top the picture comes out upside down.",
    pt = "Assim VV0 = VV1 − TY/2·DYTF é o canto inferior esquerdo e, numa imagem cuja linha 0 é a de cima, a figura sai de cabeça para baixo.",
  },
}
expect("DYTV", { -0.0678064, 0.9831921, -0.1695159 }, 1e-7)
slide()
pause()

reading { errata = "none" }
say {
  en = "The other order, VV × DXTV, points down the screen: the reading raystep uses when the slip is off.",
  pt = "A outra ordem, VV × DXTV, aponta para baixo na tela: a leitura que o raystep usa com esse erro desligado.",
}
expect("DYTV", { 0.0678064, -0.9831921, 0.1695159 }, 1e-7)
slide()
