-- 01-virtual-screen.lua — the virtual screen and the rays.
-- The lecture's first idea: a grid in space, one ray from the observer
-- through each of its points, the colour of the object the ray meets.
title { en = "1. The virtual screen and the rays", pt = "1. A tela virtual e os raios" }
scene "../scenes/lecture-16x12.scene"
reading { stepping = "incremental" } -- the lecture's loop: V = V + DXTF, pixel after pixel
view { preset = "behind", highlight = { "grid" } }
say {
  en = "The screen is imagined as a grid laid on a plane in space: the virtual screen. Here it has Tx × Ty = 16 × 12 points.",
  pt = "Imagina-se a tela como uma malha disposta sobre um plano no espaço (TELA VIRTUAL). Aqui ela tem Tx × Ty = 16 × 12 pontos.",
}
-- the grid lies in space around the target: its centre, VV0 + Tx/2·DXTF +
-- Ty/2·DYTF, is VV's tip
local v0, dx, dy, tx, ty = value("VV0"), value("DXTF"), value("DYTF"), value("Tx"), value("Ty")
expect("VV", { v0.x + tx / 2 * dx.x + ty / 2 * dy.x, v0.y + tx / 2 * dx.y + ty / 2 * dy.y,
               v0.z + tx / 2 * dx.z + ty / 2 * dy.z }, 1e-9)
slide()
pause()

step_into() -- build V for pixel (0, 0)
view { highlight = { "V", "grid" } }
say {
  en = "A ray leaves the observer Po and passes through the centre of a cell of the grid: V, the ray of pixel (0, 0). The code panel lists the lecture's loop, which steps V = V + DXTF from pixel to pixel (lesson 6 shows its printed lines).",
  pt = "Cria-se um raio que sai do observador Po e passa pelo centro de uma célula da malha: V, o raio do pixel (0, 0). O painel de código lista o laço da aula, que avança V = V + DXTF de pixel em pixel (a lição 6 mostra as suas linhas impressas).",
}
-- V = VV0 + ½·DXTF + ½·DYTF (lesson 5 builds it)
expect("V", { -9.800020505, 2.275048733, -8.535001545 }, 1e-6)
slide()
predict {
  en = "This ray passes above the horizon. Does it meet any object?",
  pt = "Este raio passa acima do horizonte. Ele intercepta algum objeto?",
  reveal = function() step_out() end,
  answer = -1, actual = "winner",
  conceal = {}, -- no object is tested yet: nothing on the screen says
  choices = { { false, en = "yes", pt = "sim" }, { -1, en = "no", pt = "não" } },
  answer_text = { en = "no: the point takes the background colour.", pt = "não: o ponto recebe a cor de fundo." },
}
expect("color", "#1A1A24") -- background 0.10 0.10 0.14
pause()

run_to_end()
view { highlight = {} }
say {
  en = "If the ray meets an object, that object gives the point its colour. One ray per point: 16 × 12 = 192 rays.",
  pt = "Se o raio interceptar algum objeto, este objeto determina a cor do ponto. Um raio por ponto: 16 × 12 = 192 raios.",
}
expect("rays.primary", 192)
expect("pixel[8,6]", "#E69F00") -- the orange sphere, at the centre of the screen
slide()
