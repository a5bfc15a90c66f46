-- 05-initial-vector.lua — the initial vector: VV1 and VV0.
title { en = "5. The initial vector: VV1 and VV0", pt = "5. O Vetor Inicial: VV1 e VV0" }
scene "../scenes/lecture-16x12.scene"
reading { stepping = "incremental" } -- the lecture's loop: V = V + DXTF, pixel after pixel
view { preset = "behind", highlight = { "VV", "VV0" } }
camera("VV1") -- from the centre, half the screen's width to the left
say {
  en = "VV1 = VV − (TX/2 · DXTF): from the centre, half the screen to the left.",
  pt = "VV1 = VV − (TX/2 · DXTF): do centro, meia tela para a esquerda.",
}
-- (−4, −2, −10) − 8·(0.7340253, 0, −0.2936101)
expect("VV1", { -9.8722022, -2, -7.6511191 }, 1e-7)
slide()
pause()

say {
  en = "VV0 = VV1 − (TY/2 · DYTF): the Vetor Inicial, to the top-left corner of the screen.",
  pt = "VV0 = VV1 − (TY/2 · DYTF): o Vetor Inicial, que atinge o canto superior esquerdo da tela.",
}
-- VV1 − 6·(0.0536056, −0.7772816, 0.1340141)
camera("VV0") -- the camera built: the scan starts here
expect("VV0", { -10.1938360, 2.6636895, -8.4552035 }, 1e-7)
slide()
pause()

reading { errata = { "corner-rays" } }
predict {
  en = "The notes cast one ray per grid point, starting at the corner. Which vector is the ray of pixel (0, 0)?",
  pt = "A aula lança um raio por ponto da malha, a partir do canto. Qual vetor é o raio do pixel (0, 0)?",
  reveal = function() step_into() end,
  answer = { -10.1938360, 2.6636895, -8.4552035 }, tolerance = 1e-7, actual = "V",
  -- the code panel prints the loop's V = VV0 + ... and VV0's value
  conceal = { "panel:code", "panel:equations" }, -- both show VV0, the answer
  choices = { { true, en = "VV0", pt = "VV0" }, { false, en = "VV1", pt = "VV1" },
              { false, en = "VV0 + ½·DXTF + ½·DYTF", pt = "VV0 + ½·DXTF + ½·DYTF" } },
  answer_text = { en = "VV0 itself.", pt = "o próprio VV0." },
}
slide()
pause()

reading { errata = "none" }
say {
  en = "raystep adds a choice of its own: rays through pixel centres, S = VV0 + ½·DXTF + ½·DYTF, which shifts the picture by half a pixel.",
  pt = "O raystep acrescenta uma escolha sua: raios pelos centros dos pixels, S = VV0 + ½·DXTF + ½·DYTF, o que desloca a figura em meio pixel.",
}
expect("V", { -9.8000205, 2.2750487, -8.5350015 }, 1e-7)
-- the ray of pixel (0, 0) is VV0 moved half a pixel right and half a pixel down
local v0, dx, dy = value("VV0"), value("DXTF"), value("DYTF")
expect("V", { v0.x + (dx.x + dy.x) / 2, v0.y + (dx.y + dy.y) / 2, v0.z + (dx.z + dy.z) / 2 }, 1e-9)
slide()
