-- 13-loop-cost.lua — the cost of the scan loop: Tx·Ty rays, Tx·Ty·N tests, additions against products.
title { en = "13. The cost of the loop", pt = "13. O custo do laço" }
scene "../scenes/lecture-16x12.scene"
view { preset = "behind", highlight = { "objects" } }
run_to_end()
say {
  en = "The loop casts one ray per point of the virtual screen: the program counted them.",
  pt = "O laço lança um raio por ponto da Tela Virtual: o programa os contou.",
}
local rays = value("rays.primary")
expect("rays.primary", value("Tx") * value("Ty")) -- 16 × 12, one a pixel
slide()
pause()

-- Every sub-step of the frame the debugger ran: building V, each object's
-- test, choosing the nearest, writing the pixel. The same frame without its
-- objects runs all of them but the tests.
local with_objects = value("total")
local empty = [[
observer 4 3 10
target 0 1 0
angle 60
screen 16 12
up 0 1 0
]]
local tests
predict {
  en = "intersec(V) tests V against every object of the scene: here N = 4, a plane and three spheres. How many tests does the whole picture take?",
  pt = "intersec(V) testa V contra todos os objetos da cena: aqui N = 4, um plano e três esferas. Quantos testes a imagem inteira exige?",
  reveal = function()
    scene_text(empty)
    tests = with_objects - value("total")
  end,
  answer = 768, actual = function() return tests end,
  conceal = {}, -- the status bar counts sub-steps and rays, not tests
  choices = { { false, en = "Tx·Ty: one a pixel", pt = "Tx·Ty: um por pixel" },
              { 768, en = "Tx·Ty·N: every object for every pixel", pt = "Tx·Ty·N: todos os objetos em cada pixel" },
              { false, en = "N: one per object", pt = "N: um por objeto" } },
  answer_text = {
    en = "Tx·Ty·N = 16 × 12 × 4 = 768: the frame without its objects takes 768 sub-steps fewer. Every ray is tested against every object, hit or miss.",
    pt = "Tx·Ty·N = 16 × 12 × 4 = 768: a imagem sem os objetos leva 768 subpassos a menos. Cada raio é testado contra cada objeto, atingindo-o ou não.",
  },
}
slide()
pause()

-- The same count, made by the program for the whole frame (Shift+K in the
-- window, render --stats): below 512 spheres there is no hierarchy of boxes,
-- so the engine asks every object for every ray, as the lecture's loop does.
scene "../scenes/lecture-16x12.scene"
run_to_end()
local c = cost()
expect(c.N, 4)
expect(c.lecture.primary, value("Tx") * value("Ty")) -- Tx·Ty rays
expect(c.rays.primary, c.lecture.primary)
expect(c.lecture.tests, value("Tx") * value("Ty") * c.N) -- Tx·Ty·N tests
expect(c.tests, c.lecture.tests) -- measured: the lecture's count, no fewer
expect(c.tests, tests) -- and the sub-steps the objects' tests took above
expect(c.boxes, 0)
say {
  en = string.format("The program counts the same for the whole frame (Shift+K, render --stats): %d rays, %d tests, %d a pixel. From 512 spheres on, a hierarchy of boxes lets a ray ask only the objects near it.",
    c.rays.primary, c.tests, c.N),
  pt = string.format("O programa conta o mesmo para a imagem inteira (Shift+K, render --stats): %d raios, %d testes, %d por pixel. A partir de 512 esferas, uma hierarquia de caixas deixa um raio perguntar só aos objetos perto dele.",
    c.rays.primary, c.tests, c.N),
}
pause()

scene "../scenes/lecture-16x12.scene"
reading { stepping = "incremental" }
view { highlight = { "V", "DXTF" } }
run_to_pixel(3, 2)
local before = value("V")
run_to_pixel(4, 2)
local after, d = value("V"), value("DXTF")
say {
  en = string.format("The lecture steps V = V + DXTF: three additions a pixel, %d in the frame, and three more at each of the %d row ends; V = VV0 + (x+½)·DXTF + (y+½)·DYTF would take six products and six additions a pixel, %d of each. In the lecture's day a product cost several additions; today the %d tests dominate, and lesson 10 shows what the additions cost in accuracy.",
    3 * rays, value("Ty"), 6 * rays, tests),
  pt = string.format("A aula avança V = V + DXTF: três adições por pixel, %d na imagem, e mais três em cada um dos %d fins de linha; V = VV0 + (x+½)·DXTF + (y+½)·DYTF exigiria seis produtos e seis adições por pixel, %d de cada. Na época da aula um produto custava várias adições; hoje os %d testes dominam, e a lição 10 mostra o que as adições custam em exatidão.",
    3 * rays, value("Ty"), 6 * rays, tests),
}
-- one step of the incremental loop is one addition of DXTF (to the rounding
-- of the precision's sum, which the sum here in double does not repeat)
expect("V.x", before.x + d.x, 1e-12)
expect("V.y", before.y + d.y, 1e-12)
expect("V.z", before.z + d.z, 1e-12)
slide()
