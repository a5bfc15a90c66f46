-- 06-scan-loop.lua — the scan loop, and the printed code's slips one at a time.
title { en = "6. The scan loop and its slips", pt = "6. O Algoritmo de Varredura da Tela e seus erros" }
scene "../scenes/lecture-16x12.scene"
reading { stepping = "incremental" }
view { preset = "behind", highlight = { "V", "DXTF" } }
run_to_pixel(0, 0)
step_into()
say {
  en = "The loop starts from V = S = VV0 + ½·DXTF + ½·DYTF, the ray through the centre of pixel (0, 0) (the lecture's V = VV0 aims at its corner: lesson 5), and adds DXTF once per pixel: V = V + DXTF moves V one point to the right.",
  pt = "O laço parte de V = S = VV0 + ½·DXTF + ½·DYTF, o raio que passa pelo centro do pixel (0, 0) (o V = VV0 da aula mira o seu canto: lição 5), e soma DXTF a cada pixel: V = V + DXTF desloca V um ponto para a direita.",
}
-- V(1, 0) = S + DXTF
expect("V", { -9.8000205 + 0.7340253, 2.2750487, -8.5350015 - 0.2936101 }, 1e-6)
slide()
pause()

run_to_pixel(0, 1)
view { highlight = { "V", "DYTF" } }
say {
  en = "At the end of a row V goes back to the row's start and adds DYTF: one point down.",
  pt = "No fim da linha V volta para o início da linha e soma DYTF: um ponto para baixo.",
}
expect("V", { -9.7464149, 1.4977671, -8.4009875 }, 1e-6) -- S + DYTF
slide()
pause()

toggle_slip("row-reset")
say {
  en = "Slip 1: the printed line V.x = VV0.x ; restores only the x component (the line after it adds the half pixel by which S starts inside VV0's cell); y and z keep the row's Tx steps of DXTF, and the x part of y·DYTF is thrown away.",
  pt = "Erro 1: a linha impressa V.x = VV0.x ; restaura só a componente x (a linha seguinte soma o meio pixel com que S começa dentro da célula de VV0); as componentes y e z conservam os Tx passos de DXTF da linha, e a parte x de y·DYTF se perde.",
}
predict {
  en = "How far has V.z drifted at the start of row 1?",
  pt = "Quanto V.z se desviou no início da linha 1?",
  answer = -4.6977618, tolerance = 1e-6,
  actual = function() return value("V.z") - (-8.4009875) end,
  answer_text = { en = "Tx·DXTF.z = 16 × (−0.2936) = −4.698.", pt = "Tx·DXTF.z = 16 × (−0,2936) = −4,698." },
}
slide()
pause()

run_to_pixel(0, 2)
say {
  en = "At row 2 the reset has also lost row 1's DYTF.x: V.x is S.x + DYTF.x, not S.x + 2·DYTF.x.",
  pt = "Na linha 2 o retorno perdeu também o DYTF.x da linha 1: V.x é S.x + DYTF.x, e não S.x + 2·DYTF.x.",
}
expect("V.x", -9.8000205 + 0.0536056, 1e-6)
pause()

slide()
pause()

-- A sphere's pixel is neither the ground (#8C8C8C) nor the background (#1A1A24).
local function sphere_pixels()
  local n = 0
  for y = 0, value("Ty") - 1 do
    for x = 0, value("Tx") - 1 do
      local c = value("pixel[" .. x .. "," .. y .. "]")
      if c ~= "#8C8C8C" and c ~= "#1A1A24" then n = n + 1 end
    end
  end
  return n
end
predict {
  en = "The fixed loop draws the three spheres in rows 5 to 7. With the printed row end, what will the whole picture show?",
  pt = "O laço corrigido desenha as três esferas nas linhas 5 a 7. Com o fim de linha impresso, o que a imagem inteira vai mostrar?",
  reveal = function() run_to_end() end,
  answer = 0, actual = sphere_pixels,
  conceal = { "panel:image", "V" },
  choices = { { false, en = "the same picture", pt = "a mesma imagem" },
              { false, en = "the spheres, slanted a little", pt = "as esferas, um pouco inclinadas" },
              { 0, en = "no sphere at all", pt = "nenhuma esfera" } },
  answer_text = {
    en = "no sphere at all: each row's V has drifted Tx·DXTF further in y and z, and from row 3 down every ray meets the ground.",
    pt = "nenhuma esfera: o V de cada linha se desviou mais Tx·DXTF em y e z, e da linha 3 para baixo todo raio atinge o chão.",
  },
}
expect("pixel[8,6]", "#8C8C8C") -- the orange sphere's pixel, ground under the slip
view { highlight = {} }
slide()
pause()

toggle_slip("row-reset")
toggle_slip("upside-down")
run_to_end()
view { highlight = {} }
say {
  en = "Slip 2: with DYTV = DXTV × VV the rows run upwards: the ground lands on top.",
  pt = "Erro 2: com DYTV = DXTV × VV as linhas sobem: o chão vai para cima.",
}
expect("pixel[8,0]", "#8C8C8C")   -- the ground, in the top row
expect("pixel[8,11]", "#1A1A24")  -- the background, in the bottom row
slide()
pause()

toggle_slip("upside-down")
say {
  en = "The third slip is typography: the printed code has one closing brace too many. Square screen and corner rays are readings of the text, not errors (lessons 4 and 5).",
  pt = "O terceiro erro é tipográfico: o código impresso tem uma chave de fechamento a mais. Tela quadrada e raios nos cantos são leituras do texto, não erros (lições 4 e 5).",
}
expect("pixel[8,11]", "#8C8C8C")
slide()
