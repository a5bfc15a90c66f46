-- 07-sphere.lua — the line P + s·V against a sphere |X − C|² = r².
title { en = "7. The line–sphere intersection", pt = "7. A interseção reta–esfera" }
scene "../scenes/lecture-16x12.scene"
view { preset = "side", highlight = { "V", "objects" } }
run_to_pixel(7, 6)
step_into(2) -- pixel (8, 6): V built, the ground tested
say {
  en = "The line through P = Po with the direction of V: X = Xp + s·Xv, Y = Yp + s·Yv, Z = Zp + s·Zv.",
  pt = "A reta que passa por P = Po e tem a direção de V: X = Xp + s·Xv, Y = Yp + s·Yv, Z = Zp + s·Zv.",
}
expect("x", 8)
expect("V", { -3.6061845, -2.3886408, -10.0797980 }, 1e-6)
slide()
predict {
  en = "Substituting it into |X − C|² = r² gives a·s² + b·s + c = 0. Will the discriminant Δ of the orange sphere be positive, zero or negative?",
  pt = "Substituindo-a em |X − C|² = r², obtém-se a·s² + b·s + c = 0. O discriminante Δ da esfera laranja será positivo, zero ou negativo?",
  reveal = function() step_into() end,
  answer = 1, actual = function() return sign(value("object[1].Δ")) end,
  conceal = {}, -- the sphere is not tested yet
  choices = { { 1, en = "positive", pt = "positivo" }, { 0, en = "zero", pt = "zero" },
              { -1, en = "negative", pt = "negativo" } },
  answer_text = { en = "positive: two roots, the line crosses the sphere.", pt = "positivo: duas raízes, a reta atravessa a esfera." },
}
-- f = P − C = (4, 2, 10): a = |V|² , b = 2·V·f, c = |f|² − r² = 119
expect("object[1].a", 120.3125, 1e-4)
expect("object[1].b", -240, 1e-4)
expect("object[1].c", 119, 1e-9)
expect("object[1].Δ", 331.25, 1e-3)
slide()
pause()

say {
  en = "The roots are s = (−b ± √Δ) / 2a. The nearest one with s > 0 is where the ray meets the sphere (raystep's rule: the lecture leaves it open).",
  pt = "As raízes são s = (−b ± √Δ) / 2a. A mais próxima com s > 0 é onde o raio atinge a esfera (regra do raystep: a aula deixa isto em aberto).",
}
expect("object[1].root1", 0.9217651, 1e-6)
expect("object[1].root2", 1.0730401, 1e-6)
step_out()
expect("winner", 1)
expect("s", 0.9217651, 1e-6)
expect("color", "#E69F00")
slide()
