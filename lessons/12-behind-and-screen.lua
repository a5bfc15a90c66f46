-- 12-behind-and-screen.lua — what s says: s = 1 on the virtual screen, s < 0 behind the observer.
title { en = "12. s = 1 on the virtual screen, s < 0 behind the observer", pt = "12. s = 1 na Tela Virtual, s < 0 atrás do observador" }
-- A wall through the target, perpendicular to VV: the virtual screen's own plane.
-- A sphere behind the observer, on the line of VV. An odd screen: pixel (7, 5)
-- is the centre, its ray is VV itself.
scene_text [[
observer 0 0 10
target 0 0 0
angle 60
screen 15 11
up 0 1 0
background 0.10 0.10 0.14
sphere center 0 0 14 radius 1 color 0.902 0.624 0.000
plane point 0 0 0 normal 0 0 1 color 0.55 0.55 0.55
]]
view { preset = "side", highlight = { "V", "VV", "objects" } }
run_to_pixel(7, 5)
say {
  en = "The ray is X = Po + s·V. At the centre pixel (7, 5), V = VV = Pa − Po = (0, 0, −10): s = 1 reaches the target Pa, on the virtual screen.",
  pt = "O raio é X = Po + s·V. No pixel central (7, 5), V = VV = Pa − Po = (0; 0; −10): s = 1 chega ao alvo Pa, na Tela Virtual.",
}
expect("V", { 0, 0, -10 }, 1e-9)
expect("object[1].s", 1, 1e-12) -- the wall through Pa
slide()
pause()

back_to_start()
run_to_pixel(0, 0)
predict {
  en = "The grey wall is the virtual screen's plane. At what s does the ray of the corner pixel (0, 0), longer than VV, meet it?",
  pt = "A parede cinza é o plano da Tela Virtual. Em que s o raio do pixel do canto (0, 0), mais longo que VV, a atinge?",
  answer = 1, tolerance = 1e-9, actual = "object[1].s",
  conceal = { "s", "panel:equations" },
  choices = { { 1, en = "s = 1, as at the centre", pt = "s = 1, como no centro" },
              { false, en = "s < 1: the ray is longer", pt = "s < 1: o raio é mais longo" },
              { false, en = "s > 1: the corner is farther", pt = "s > 1: o canto está mais longe" } },
  answer_text = {
    en = "s = 1: every V = VV0 + (x+½)·DXTF + (y+½)·DYTF ends on the virtual screen. That is why VV is not a unit vector: its length is the screen's distance, and s counts in those lengths.",
    pt = "s = 1: todo V = VV0 + (x+½)·DXTF + (y+½)·DYTF termina na Tela Virtual. Por isso VV não é unitário: seu comprimento é a distância até a tela, e s se mede nesse comprimento.",
  },
}
-- the corner's V is longer than VV, and still reaches the plane at s = 1
expect("object[1].s", 1, 1e-12)
slide()
pause()

back_to_start()
run_to_pixel(7, 5)
view { preset = "top", highlight = { "V", "objects" } }
say {
  en = "The orange sphere stands behind the observer, on the line of VV. The line meets it: a = 100, b = 80, c = 15, Δ = 400 > 0.",
  pt = "A esfera laranja está atrás do observador, na reta de VV. A reta a atinge: a = 100, b = 80, c = 15, Δ = 400 > 0.",
}
-- f = Po − C = (0, 0, −4): a = |V|² = 100, b = 2·V·f = 80, c = |f|² − r² = 15
expect("object[0].a", 100, 1e-9)
expect("object[0].b", 80, 1e-9)
expect("object[0].Δ", 400, 1e-9)
predict {
  en = "Two roots, so does the centre pixel show the orange sphere, or the grey wall?",
  pt = "Duas raízes: então o pixel central mostra a esfera laranja ou a parede cinza?",
  answer = 1, actual = "winner",
  conceal = { "panel:equations", "panel:image", "s", "colour" },
  choices = { { 0, en = "the orange sphere", pt = "a esfera laranja" }, { 1, en = "the grey wall", pt = "a parede cinza" } },
  answer_text = {
    en = "the grey wall: the roots are s = −0.5 and s = −0.3, behind Po; only s > 0 lies in front of the observer.",
    pt = "a parede cinza: as raízes são s = −0,5 e s = −0,3, atrás de Po; só s > 0 fica na frente do observador.",
  },
}
expect("object[0].root1", -0.5, 1e-9) -- (−80 − 20) / 200
expect("object[0].root2", -0.3, 1e-9) -- (−80 + 20) / 200
expect("object[0].hit", 0)
expect("s", 1, 1e-12)
slide()
