-- 06-scan-loop.lua — the scan loop, and the printed code's slips one at a time.
title { en = "6. The scan loop and its slips", pt = "6. O Algoritmo de Varredura da Tela e seus erros" }
scene "../scenes/lecture-16x12.scene"
reading { stepping = "incremental" }
view { preset = "behind", highlight = { "V", "DXTF" } }
run_to_pixel(0, 0)
step_into()
say {
  en = "The loop starts from V = VV0 and adds DXTF once per pixel: V = V + DXTF moves V one point to the right.",
  pt = "O laço parte de V = VV0 e soma DXTF a cada pixel: V = V + DXTF desloca V um ponto para a direita.",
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
  en = "Slip 1: the printed V.x = VV0.x restores only the x component; y and z keep the row's Tx steps of DXTF, and the x part of y·DYTF is thrown away.",
  pt = "Erro 1: o V.x = VV0.x impresso restaura só a componente x; as componentes y e z conservam os Tx passos de DXTF da linha, e a parte x de y·DYTF se perde.",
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
