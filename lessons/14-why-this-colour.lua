-- 14-why-this-colour.lua — a pixel's colour as a sum of terms: the mirror's share (docs/effects.md, "Why this colour").
title { en = "14. Why this colour: a mirror's share (beyond the lecture, optional)", pt = "14. Por que esta cor: a parte de um espelho (além da aula, opcional)" }

-- A white ball that is also a mirror (reflect 0.25), seen head-on, on a
-- white background; one light above and in front. The centre pixel (10, 10)
-- meets the ball at X = (0, 0, 1), N = (0, 0, 1), as in lesson 9: L = (0, 0.8, 0.6),
-- N·L = 0.6. Its mirror ray R = V − 2(V·N)N goes back past the observer
-- into the white background. So the pixel, in linear light, is
--   diffuse·(N·L)·cor·light + reflect·background = 0.6 + 0.25 = 0.85
-- a channel, and the mirror's share of it 0.25 / 0.85 = 29.41 % (shown
-- 29.4 %), the diffuse term's 0.6 / 0.85 = 70.59 % (70.6 %).
scene_text [[
observer 0 0 5
target 0 0 0
angle 40
screen 21 21
background 1 1 1
effects lambert reflection 1
ambient 0
light position 0 4 4 color 1 1 1
sphere center 0 0 0 radius 1 color 1 1 1 reflect 0.25
]]
view { preset = "side", highlight = { "V", "normal" } }
run_to_pixel(10, 10)
say {
  en = "Beyond the lecture (optional): this ball is lit by one light and is also a mirror, reflect = 0.25: a quarter of what its mirror ray brings back is added to the pixel.",
  pt = "Além da aula (opcional): esta bola é iluminada por uma luz e também é um espelho, reflect = 0,25: um quarto do que o seu raio refletido traz é somado ao pixel.",
}
expect("light[0].N·L", 0.6, 1e-12)
pause()

-- The mirror's part, as the ray tree gives it: the reflection ray under the
-- primary one, and its share of the pixel's luminance.
local function mirror_share()
  for _, ray in ipairs(tree()[1].children) do
    if ray.kind == "reflection" then return ray.share end
  end
end
predict {
  en = "The diffuse term gives 0.6 of white (N·L = 0.6), and the mirror ray meets the white background. What share of this pixel's light comes from the mirror?",
  pt = "O termo difuso dá 0,6 do branco (N·L = 0,6), e o raio refletido encontra o fundo branco. Que parte da luz deste pixel vem do espelho?",
  reveal = function() show_tree(true) end,
  answer = 29.4, actual = mirror_share, tolerance = 0.05,
  choices = { { 25, en = "25 %: reflect is 0.25", pt = "25 %: reflect é 0,25" },
              { 29.4, en = "29.4 %: 0.25 of the pixel's 0.85", pt = "29,4 %: 0,25 dos 0,85 do pixel" },
              { 75, en = "75 %: what the mirror does not take", pt = "75 %: o que o espelho não toma" } },
  answer_text = {
    en = "29.4 %: the pixel is 0.6 + 0.25 = 0.85 in linear light, and the mirror brings 0.25 of it: 0.25 / 0.85. A share is of the sum, not of the coefficient.",
    pt = "29,4 %: o pixel é 0,6 + 0,25 = 0,85 em luz linear, e o espelho traz 0,25 disso: 0,25 / 0,85. A parte é da soma, não do coeficiente.",
  },
}
slide()
pause()

-- The tree's other numbers: the primary ray carries the whole pixel, its own
-- diffuse term the rest; 0.85 encodes to sRGB as 1.055·0.85^(1/2.4) − 0.055
-- = 0.9309 → 237 = 0xED.
local t = tree()
local primary = t[1]
expect(#t, 1) -- one sample, no antialiasing
expect(primary.kind == "primary", true)
expect(primary.object, 0)
expect(primary.share, 100, 0.05)
local diffuse
for _, term in ipairs(primary.term) do -- ambient (0 here), then the light's diffuse term
  if term.name == "diffuse" then diffuse = term end
end
expect(diffuse.light, 0)
expect(diffuse.share, 70.6, 0.05)
expect(diffuse.linear.r, 0.6, 1e-12)
expect(diffuse.share + mirror_share(), 100, 0.05)
expect(t.luminance, 0.85, 1e-12)
expect("color", "#EDEDED")
say {
  en = "The pixel's 0.85 is 70.6 % diffuse light and 29.4 % mirror. On the screen it is 237 of 255, not 217: sRGB encodes light so that the eye's steps are even.",
  pt = "Os 0,85 do pixel são 70,6 % de luz difusa e 29,4 % de espelho. Na tela, é 237 de 255, não 217: o sRGB codifica a luz de modo que os passos para o olho sejam iguais.",
}
slide()
