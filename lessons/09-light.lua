-- 09-light.lua — light: Lambert's N·L, the Blinn–Phong highlight, shadow rays (docs/effects.md).
title { en = "9. Light: shading and shadows (beyond the lecture, optional)", pt = "9. Luz: sombreamento e sombras (além da aula, opcional)" }

-- A white ball seen head-on; the light is above and in front of it. The
-- centre pixel (10, 10) meets the ball at X = (0, 0, 1), where N = (0, 0, 1);
-- X → light = (0, 4, 3), of length 5: L = (0, 0.8, 0.6). The small sphere
-- sits half-way along that segment, above the picture: only a shadow ray sees it.
local ball = [[
observer 0 0 5
target 0 0 0
angle 40
screen 21 21
background 0.1 0.1 0.14
light position 0 4 4 color 1 1 1
sphere center 0 0 0 radius 1 color 1 1 1 shininess 10
sphere center 0 2 2.5 radius 0.3 color 0.902 0.624 0
]]
scene_text(ball)
view { preset = "side", highlight = { "V", "normal" } }
run_to_pixel(10, 10)
say {
  en = "Beyond the lecture (optional): the lecture paints a hit with the object's colour cor, whatever the light: flat.",
  pt = "Além da aula (opcional): a aula pinta um ponto atingido com a cor do objeto, cor, seja qual for a luz: cor chapada.",
}
expect("winner", 0)
expect("color", "#FFFFFF")
pause()

effects { "lambert", ambient = 0 }
run_to_pixel(10, 10)
say {
  en = "Lambert: a surface gets diffuse·(N·L)·cor·light from each light it faces (N·L > 0); diffuse is the scene's keyword for the diffuse coefficient k_d.",
  pt = "Lambert: uma superfície recebe difusa·(N·L)·cor·luz de cada luz para a qual está voltada (N·L > 0); difusa é o coeficiente difuso k_d, a palavra diffuse da cena.",
}
expect("hit.X", { 0, 0, 1 }, 1e-12)
expect("hit.N", { 0, 0, 1 }, 1e-12)
expect("light[0].L", { 0, 0.8, 0.6 }, 1e-12)
predict {
  en = "X = (0, 0, 1), N = (0, 0, 1), and the light is at (0, 4, 4): L is the unit vector from X to the light. What is N·L?",
  pt = "X = (0; 0; 1), N = (0; 0; 1) e a luz está em (0; 4; 4): L é o vetor unitário de X até a luz. Quanto vale N·L?",
  answer = 0.6, actual = "light[0].N·L", tolerance = 1e-12,
  -- the shading lines print N·L, the term it gives and the colour
  conceal = { "N·L", "term", "colour" },
}
-- 0.6 of white, in linear light; sRGB shows it as 1.055·0.6^(1/2.4) − 0.055 = 0.7978 → 203 = 0xCB
expect("color", "#CBCBCB")
say {
  en = "0.6 of the light is 0.6 in linear light: the screen's sRGB shows it as 203 of 255, not 153.",
  pt = "0,6 da luz é 0,6 em luz linear: o sRGB da tela mostra isso como 203 de 255, não 153.",
}
slide()
pause()

effects { "phong", ambient = 0 }
run_to_pixel(10, 10)
say {
  en = "Blinn–Phong adds specular·(N·H)^n·light (specular and n are the scene's specular and shininess), with the halfway vector H = (L + E)/|L + E| between the light and the eye.",
  pt = "Blinn–Phong soma especular·(N·H)^n·luz (especular e n são o specular e o shininess da cena), com o vetor intermediário (halfway) H = (L + E)/|L + E| entre a luz e o olho.",
}
-- E = (0, 0, 1): L + E = (0, 0.8, 1.6), H = (0, 1, 2)/√5, N·H = 2/√5
expect("light[0].H", { 0, 0.4472136, 0.8944272 }, 1e-7)
expect("light[0].N·H", 0.8944272, 1e-7)
-- (2/√5)^10 = 1024/3125 = 0.32768; specular 0.5: 0.16384; 0.6 + 0.16384 = 0.76384 → 0.8880 → 226 = 0xE2
expect("color", "#E2E2E2")
slide()
pause()

effects { "lambert", "shadows", ambient = 0.1 }
run_to_pixel(9, 10)
local before = value("rays.shadow")
predict {
  en = "Now X casts a shadow ray towards the light before it adds its term. Does any object block the shadow ray of pixel (10, 10)?",
  pt = "Agora X lança um raio de sombra para a luz antes de somar o seu termo. Algum objeto bloqueia o raio de sombra do pixel (10, 10)?",
  reveal = function() step_over() end,
  answer = 1, actual = "light[0].blocker", conceal = {},
  choices = { { 1, en = "yes", pt = "sim" }, { -1, en = "no", pt = "não" } },
  answer_text = { en = "yes: object 1, the small sphere, half-way to the light.", pt = "sim: o objeto 1, a esfera pequena, no meio do caminho até a luz." },
}
expect("rays.shadow", before + 1)
expect("light[0].lit", 0)
-- in shadow only the ambient term is left: 0.1 → 1.055·0.1^(1/2.4) − 0.055 = 0.3492 → 89 = 0x59
expect("color", "#595959")
slide()
pause()

scene_text(ball .. "light position 0 0 -10 color 1 1 1\n")
effects "lambert shadows"
run_to_pixel(9, 10)
before = value("rays.shadow")
predict {
  en = "A second light, behind the ball. How many shadow rays does pixel (10, 10) cast now?",
  pt = "Uma segunda luz, atrás da bola. Quantos raios de sombra o pixel (10, 10) lança agora?",
  reveal = function() step_over() end,
  answer = 1, actual = function() return value("rays.shadow") - before end,
  conceal = {}, -- pixel (10, 10) is not shaded yet: a number to type
  answer_text = { en = "still one: the surface turns away from the second light, N·L = −1, so no ray is cast to it.",
                  pt = "ainda um: a superfície está de costas para a segunda luz, N·L = −1, e nenhum raio é lançado para ela." },
}
expect("light[1].N·L", -1, 1e-12)
run_to_end()
say {
  en = "Rays for the frame: one primary ray a pixel, and one shadow ray per light that each shaded hit faces.",
  pt = "Raios do quadro: um raio primário por pixel, e um raio de sombra por luz para a qual cada ponto cuja iluminação é calculada está voltado.",
}
expect("rays.primary", 21 * 21)
-- 89 shaded hits face a light, each of them one: `raystep render --stats` on this scene counts the same
expect("rays.shadow", 89)
slide()
