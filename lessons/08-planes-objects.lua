-- 08-planes-objects.lua — planes, and every other kind of object.
title { en = "8. Planes and the other objects", pt = "8. Planos e os outros objetos" }
scene "../scenes/lecture-16x12.scene"
view { preset = "side", highlight = { "V", "normal" } }
run_to_pixel(8, 11)
say {
  en = "A plane through Q with normal N: (P + s·V − Q)·N = 0 is linear in s and has a single root, s = −N·(P − Q) / (N·V).",
  pt = "Um plano que passa por Q com normal N: (P + s·V − Q)·N = 0 é linear em s e tem uma única raiz, s = −N·(P − Q) / (N·V).",
}
-- N = (0, 1, 0), Q = 0: s = −3 / V.y = −3 / (−6.2750487)
expect("object[0].s", 0.4780839, 1e-6)
expect("winner", 0)
expect("color", "#8C8C8C")
slide()
pause()

scene "../scenes/shapes.scene"
view { preset = "behind", highlight = { "objects" } }
say {
  en = "Every kind has its own equation, and the same rule: the nearest root with s > 0 wins.",
  pt = "Cada tipo tem sua equação, e a mesma regra: vence a raiz mais próxima com s > 0.",
}
predict {
  en = "Pixel (130, 130) of this scene: which object does its ray meet?",
  pt = "Pixel (130, 130) desta cena: qual objeto o seu raio atinge?",
  -- asked before the pixel is run: its equations would name the winner
  reveal = function() run_to_pixel(130, 130) end,
  answer = 2, actual = "winner", conceal = {},
  choices = { { 0, en = "0, the plane", pt = "0, o plano" }, { 1, en = "1, the sphere", pt = "1, a esfera" },
              { 2, en = "2, the box", pt = "2, a caixa" }, { 3, en = "3, the cylinder", pt = "3, o cilindro" },
              { -1, en = "none", pt = "nenhum" } },
  answer_text = { en = "object 2, the box: s = 0.7965 on its top face.", pt = "o objeto 2, a caixa: s = 0,7965 na face de cima." },
}
expect("s", 0.796533, 1e-6) -- (1.5 − 5) / V.y, V.y = −4.39404
slide()
pause()

say {
  en = "The cylinder, the cone, the triangle, the disk, the torus: one pixel each.",
  pt = "O cilindro, o cone, o triângulo, o disco, o toro: um pixel de cada.",
}
local kinds = { { 210, 130, 3 }, { 310, 130, 4 }, { 110, 90, 5 }, { 190, 70, 6 }, { 270, 70, 7 } }
for _, k in ipairs(kinds) do
  run_to_pixel(k[1], k[2])
  -- the same rule for every kind: the pixel's s is the least s of the objects hit
  local least = math.huge
  for j = 0, 7 do
    if value("object[" .. j .. "].hit") == 1 then least = math.min(least, value("object[" .. j .. "].s")) end
  end
  expect("s", least, 0)
  expect("object[" .. k[3] .. "].s", least, 0)
end
slide()
