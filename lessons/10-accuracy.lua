-- 10-accuracy.lua — what accuracy costs: float against double, incremental
-- stepping against direct, the naive formulas against the stable ones (docs/accuracy.md).
title { en = "10. Accuracy of the computed rays (beyond the lecture, optional)", pt = "10. Exatidão dos raios calculados (além da aula, opcional)" }
scene "../scenes/telephoto.scene"
view { preset = "behind", highlight = { "V", "DXTF" } }
run_to_pixel(31, 0)
say {
  en = "Beyond the lecture (optional): how exact the computed rays are. A viewing angle α of 1°: W = 2·|VV|·tan(0.5°) is a 57th of |VV|, so a step DXTF is an 1800th of the ray V it is added to.",
  pt = "Além da aula (opcional): quão exatos são os raios calculados. Um ângulo de visão α de 1°: W = 2·|VV|·tan(0,5°) é 1/57 de |VV|, e um passo DXTF é 1/1800 do raio V ao qual se soma.",
}
-- VV = (0, 100, 0) − (400, 300, 1000): |VV| = √1 200 000 = 1095.4451
-- W = 2·1095.4451·tan(0.5°) = 19.119609, RX = W / 32 = 0.5974878
expect("RX", 0.5974878, 1e-6)
expect("W", 19.119609, 1e-5)
slide()
pause()

predict {
  en = "float keeps 24 bits: a coordinate near 1000 is a multiple of 2⁻¹⁴ ≈ 0.00006. Which way of building V drifts the most in float: direct, incremental or Kahan?",
  pt = "float guarda 24 bits: uma coordenada perto de 1000 é um múltiplo de 2⁻¹⁴ ≈ 0,00006. Que modo de construir V mais se desvia em float: direto, incremental ou Kahan?",
  answer = "incremental",
  conceal = { "status.reading" }, -- the stepping it runs in is one of the three words
  choices = { { "direct", en = "direct", pt = "direto" }, { "incremental", en = "incremental", pt = "incremental" },
              { "kahan", en = "Kahan", pt = "Kahan" } },
  actual = function()
    local worst, e = "direct", 0
    for _, s in ipairs { "direct", "incremental", "kahan" } do
      local a = accuracy { precision = "float", stepping = s }
      if a.ray_max_px > e then worst, e = s, a.ray_max_px end
    end
    return worst
  end,
  answer_text = { en = "incremental: each V + DXTF rounds, and the roundings add up along the row.",
                  pt = "incremental: cada V + DXTF arredonda, e os arredondamentos se somam ao longo da linha." },
}
local direct = accuracy { precision = "float", stepping = "direct" }
local incremental = accuracy { precision = "float", stepping = "incremental" }
local kahan = accuracy { precision = "float", stepping = "kahan" }
-- the ray's direction against quad's, in pixels (units of |DXTF|), over the frame
expect(direct.ray_max_px, 1.3e-4, 0.3e-4)
expect(incremental.ray_max_px, 2.2e-3, 0.5e-3)
expect(incremental.ray_max_px > 10 * direct.ray_max_px, true)
expect(kahan.ray_max_px < 1.5 * direct.ray_max_px, true)
say {
  en = "Kahan's compensation keeps what each addition rounds off and adds it back: the same additions, direct's accuracy.",
  pt = "A compensação de Kahan guarda o que cada soma arredonda e o devolve: as mesmas somas, a exatidão do direto.",
}
slide()
pause()

local d_inc = accuracy { precision = "double", stepping = "incremental" }
say {
  en = "In double (53 bits) the same drift is a billion times smaller: no picture shows it.",
  pt = "Em double (53 bits) o mesmo desvio é um bilhão de vezes menor: nenhuma imagem o mostra.",
}
expect(d_inc.ray_max_px, 2.7e-12, 0.6e-12)
expect(d_inc.pixels_differ, 0)
slide()
pause()

local stable = accuracy { precision = "float", formula = "stable" }
local naive = accuracy { precision = "float", formula = "naive" }
predict {
  en = "The naive quadratic takes −b ± √Δ with b² ≫ 4ac, far from the sphere: how many times larger is its hit-point error in float, about 10, 100 or 1000?",
  pt = "A quadrática ingênua calcula −b ± √Δ com b² ≫ 4ac, longe da esfera: quantas vezes maior é o erro do seu ponto atingido em float, cerca de 10, 100 ou 1000?",
  answer = 1000, conceal = {}, -- measured by actual, nowhere on the screen
  choices = { { 10, en = "about 10", pt = "cerca de 10" }, { 100, en = "about 100", pt = "cerca de 100" },
              { 1000, en = "about 1000", pt = "cerca de 1000" } },
  actual = function() return 10 ^ math.floor(math.log(naive.hit_max_rel / stable.hit_max_rel, 10) + 0.5) end,
  answer_text = { en = "about a thousand: the stable form loses nothing to the cancellation.",
                  pt = "cerca de mil: a forma estável não perde nada com o cancelamento." },
}
expect(stable.hit_max_rel, 2.3e-7, 0.5e-7)
expect(naive.hit_max_rel, 1.5e-4, 0.3e-4)
say {
  en = "These numbers are computed in " .. precision() .. " (--precision chooses). What each choice costs in time is not covered here: measure it with raystep bench --accuracy scenes/telephoto.scene.",
  pt = "Estes números são calculados em " .. precision() .. " (--precision escolhe). O custo em tempo de cada escolha não é tratado aqui: meça-o com raystep bench --accuracy scenes/telephoto.scene.",
}
slide()
