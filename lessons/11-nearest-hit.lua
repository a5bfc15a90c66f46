-- 11-nearest-hit.lua — the nearest hit between objects: a later object replaces the winner only nearer.
title { en = "11. The nearest hit between objects", pt = "11. A interseção mais próxima entre os objetos" }
scene "../scenes/lecture-16x12.scene"
view { preset = "side", highlight = { "V", "objects" } }
run_to_pixel(7, 6)
step_into(2) -- pixel (8, 6): V built, the ground (object 0) tested
say {
  en = "The ray of pixel (8, 6) is tested against every object in turn. The ground, object 0, comes first: it meets it at s = 1.256.",
  pt = "O raio do pixel (8, 6) é testado contra cada objeto, um por vez. O chão, objeto 0, vem primeiro: o raio o atinge em s = 1,256.",
}
-- the plane y = 0: s = −Po.y / V.y = −3 / (−2.3886408)
expect("object[0].s", 1.2559440, 1e-6)
slide()
predict {
  en = "The orange sphere, object 1, is tested next; the line meets it at s = 0.9218. Does the sphere replace the plane?",
  pt = "A esfera laranja, objeto 1, é testada em seguida; a reta a atinge em s = 0,9218. A esfera substitui o plano?",
  reveal = function() step_out() end,
  answer = 1, actual = "winner",
  conceal = {}, -- the sphere is not tested yet: the screen names the plane
  choices = { { 1, en = "yes", pt = "sim" }, { 0, en = "no", pt = "não" } },
  answer_text = {
    en = "yes: 0.9218 < 1.256, the sphere stands in front of the ground, which the ray would meet behind it.",
    pt = "sim: 0,9218 < 1,256, a esfera está na frente do chão, que o raio só atingiria atrás dela.",
  },
}
expect("object[1].s", 0.9217651, 1e-6)
slide()
pause()

say {
  en = "The rule: an object replaces the winner only if its s > 0 is smaller. The order of the objects in the scene does not matter; the smallest s does.",
  pt = "A regra: um objeto substitui o vencedor só se o seu s > 0 for menor. A ordem dos objetos na cena não importa; importa o menor s.",
}
expect("winner", 1)
-- the pixel's s is the smaller of the two objects' s, whichever came first
expect("s", math.min(value("object[0].s"), value("object[1].s")), 0)
expect("color", "#E69F00")
slide()
