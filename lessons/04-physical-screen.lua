-- 04-physical-screen.lua — from the virtual screen to the physical one:
-- RX, RY, DXTF and DYTF.
title { en = "4. The physical screen: RX, RY, DXTF, DYTF", pt = "4. A tela física: RX, RY, DXTF, DYTF" }
scene "../scenes/lecture-16x12.scene"
reading { stepping = "incremental" } -- the lecture's loop: V = V + DXTF, pixel after pixel
view { preset = "behind", highlight = { "DXTF", "DYTF" } }
camera("RX") -- the virtual screen's size from α, and RX, RY
say {
  en = "RX = virtual width / physical width. The notes' figure for the width is lost; raystep reads it as W = 2·|VV|·tan(α/2), α horizontal (a reconstruction).",
  pt = "RX = largura da Tela Virtual / largura da Tela Física. A figura da largura se perdeu; o raystep a lê como W = 2·|VV|·tan(α/2), α horizontal (uma reconstrução).",
}
-- W = 2·√120·tan 30° = 12.6491; RX = W / 16
expect("W", 12.6491106, 1e-6)
expect("RX", 0.7905694, 1e-7)
expect("RY", 0.7905694, 1e-7) -- H = W·Ty/Tx, RY = H / 12: square pixels
slide()
pause()

say {
  en = "The vetores-deslocamento on the physical screen: DXTF = DXTV·RX and DYTF = DYTV·RY, one pixel right and one pixel down.",
  pt = "Os vetores-deslocamento na Tela Física: DXTF = DXTV·RX e DYTF = DYTV·RY, um pixel para a direita e um para baixo.",
}
camera("DYTF") -- DXTF and DYTF built, drawn where VV1 and VV0 will point
expect("DXTF", { 0.7340253, 0, -0.2936101 }, 1e-7)
expect("DYTF", { 0.0536056, -0.7772816, 0.1340141 }, 1e-7)
slide()
pause()

reading { errata = { "square-screen" } }
predict {
  en = "The text says “Largura(=Altura)”. Read literally, with H = W, is RY larger or smaller than RX?",
  pt = "O texto da aula diz “Largura(=Altura)”. Lido ao pé da letra, com H = W, RY é maior ou menor que RX?",
  answer = 1, actual = function() return sign(value("RY") - value("RX")) end,
  -- |DXTF| = RX and |DYTF| = RY, and the figure draws the cells
  conceal = { "DXTF", "DYTF", "panel:schematic" },
  choices = { { 1, en = "larger", pt = "maior" }, { -1, en = "smaller", pt = "menor" } },
  answer_text = { en = "larger: RY = W/12 = 1.054.", pt = "maior: RY = W/12 = 1,054." },
  explain = {
    en = "Pixels a third taller than wide: RY / RX = Tx / Ty = 4/3, and the picture is flattened to three quarters of its height.",
    pt = "Pixels um terço mais altos que largos: RY / RX = Tx / Ty = 4/3, e a figura fica achatada a três quartos da sua altura.",
  },
}
expect("RY", 1.0540926, 1e-7)
expect("RY", value("RX") * value("Tx") / value("Ty"), 1e-9) -- H = W: RY / RX = Tx / Ty
slide()
