-- 02-view-vector.lua — the view vector VV = ALVO − OBS.
title { en = "2. The view vector VV", pt = "2. O Vetor de Visão VV" }
scene "../scenes/lecture-16x12.scene"
reading { stepping = "incremental" } -- the lecture's loop: V = V + DXTF, pixel after pixel
view { preset = "side", highlight = { "VV" } }
back_to_start() -- the lecture's data alone: nothing of the camera built yet
say {
  en = "The view vector VV points from the observer (OBS, Po) to the centre of the virtual screen, the target (ALVO, Pa).",
  pt = "O Vetor de Visão (VV) aponta do observador (OBS, Po) para o centro da Tela Virtual, o alvo (ALVO, Pa).",
}
slide()
pause()

say {
  en = "VV = ALVO − OBS = (0, 1, 0) − (4, 3, 10).",
  pt = "VV = ALVO − OBS = (0; 1; 0) − (4; 3; 10).",
}
camera("VV") -- the camera's first step: VV built, worked out in the equations panel
expect("VV", { -4, -2, -10 })
-- VV leads from the observer to the target: Po + VV = Pa
local po, vv = value("Po"), value("VV")
expect("Pa", { po.x + vv.x, po.y + vv.y, po.z + vv.z }, 0)
predict {
  en = "The notes say: VV must not be a unit vector. How long is VV?",
  pt = "O texto da aula diz: VV não deve ser unitário. Qual é o comprimento de VV?",
  answer = 10.9545, tolerance = 1e-4,
  actual = function()
    local v = value("VV")
    return math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z)
  end,
  explain = {
    en = "|VV| = √120: its length sets the virtual screen's distance, and with α its width.",
    pt = "|VV| = √120: seu comprimento dá a distância até a Tela Virtual e, com α, a sua largura.",
  },
}
slide()
