/*
 * why.c — draw: Portuguese for the core's reasons for a root.
 *
 * Layer: draw. Depends on why.h. tests/draw/test_why.c checks that every
 * reason the objects give on the example scenes is in this table.
 */
#include "draw/why.h"

#include <string.h>

static const struct {
    const char *en, *pt;
} reasons[] = {
    {"nearest root with s > 0", "raiz mais próxima com s > 0"},
    {"nearest root with s > 0 (the roots behind the observer are skipped)",
     "raiz mais próxima com s > 0 (as raízes atrás do observador são ignoradas)"},
    {"origin inside: the nearest root with s > 0", "origem dentro: a raiz mais próxima com s > 0"},
    {"origin inside: the far root", "origem dentro: a raiz mais distante"},
    {"the one root, s > 0", "a única raiz, s > 0"},
    {"the one root, s > 0, inside the disk", "a única raiz, s > 0, dentro do disco"},
    {"the one root, s > 0, inside the triangle", "a única raiz, s > 0, dentro do triângulo"},
    {"V = 0: no line to intersect", "V = 0: não há reta para intersectar"},
    {"V ∥ plane: no intersection", "V ∥ plano: sem interseção"},
    {"V ∥ disk: no intersection", "V ∥ disco: sem interseção"},
    {"V ∥ a slab that P is outside: the line misses the box",
     "V ∥ a uma faixa que não contém P: a reta não atinge a caixa"},
    {"a slab is NaN: no intersection", "uma faixa é NaN: sem interseção"},
    {"s_near > s_far: the slabs do not overlap, the line misses the box",
     "s_near > s_far: faixas sem sobreposição, a reta erra a caixa"},
    {"both roots negative: the box is behind the observer",
     "as duas raízes negativas: a caixa está atrás do observador"},
    {"both roots negative: the sphere is behind the observer",
     "as duas raízes negativas: a esfera está atrás do observador"},
    {"all roots negative: the cone is behind the observer",
     "todas as raízes negativas: o cone está atrás do observador"},
    {"all roots negative: the cylinder is behind the observer",
     "todas as raízes negativas: o cilindro está atrás do observador"},
    {"all roots negative: the torus is behind the observer",
     "todas as raízes negativas: o toro está atrás do observador"},
    {"s ≤ 0: the plane is met behind the observer", "s ≤ 0: o plano é encontrado atrás do observador"},
    {"s ≤ 0: the disk is behind the observer", "s ≤ 0: o disco está atrás do observador"},
    {"s ≤ 0: the triangle is behind the observer", "s ≤ 0: o triângulo está atrás do observador"},
    {"outside the disk: |X − C|² > r²", "fora do disco: |X − C|² > r²"},
    {"outside the triangle (barycentric u < 0)", "fora do triângulo (coordenada baricêntrica u < 0)"},
    {"outside the triangle (barycentric v < 0)", "fora do triângulo (coordenada baricêntrica v < 0)"},
    {"outside the triangle (barycentric w < 0)", "fora do triângulo (coordenada baricêntrica w < 0)"},
    {"Δ < 0: the line misses the sphere", "Δ < 0: a reta não atinge a esfera"},
    {"Δ = 0: the line touches the sphere (one double root)",
     "Δ = 0: a reta tangencia a esfera (uma raiz dupla)"},
    {"Δ = 0: the line touches the sphere behind the observer",
     "Δ = 0: a reta tangencia a esfera atrás do observador"},
    {"Δ is NaN: no intersection", "Δ é NaN: sem interseção"},
    {"the line misses the cone", "a reta não atinge o cone"},
    {"the line misses the cylinder", "a reta não atinge o cilindro"},
    {"no real root: the line misses the torus", "nenhuma raiz real: a reta não atinge o toro"},
};

const char *rs_why_text(const char *why, rs_lang lang)
{
    if (lang != RS_LANG_PT || !why)
        return why;
    for (size_t i = 0; i < sizeof reasons / sizeof reasons[0]; i++)
        if (strcmp(why, reasons[i].en) == 0)
            return reasons[i].pt;
    return why;
}
