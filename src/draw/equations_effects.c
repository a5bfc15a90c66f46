/*
 * equations_effects.c — draw: effects in the equations panel: the secondary
 * ray being followed (shadow, reflected, refracted) with its tests, and the
 * shading of the hit: each light's terms, the mirror direction, Snell's law,
 * and the sum that is the ray's colour.
 */
#include <stdio.h>

#include "draw/equations_internal.h"

/* A colour vector "(r, g, b)" in linear light. */
static void rgb(rs_eq_text *t, rs_eq_line *l, dcolor c, int digits, const char *nm)
{
    rs_eq_vec(t, l, d3(c.r, c.g, c.b), digits, nm);
}

/* The secondary ray f (at stack depth d): where it starts and goes, and its
 * tests so far, as the primary ray's are shown. */
static void secondary_ray(rs_eq_text *out, const rs_snap *s, const rs_snap_ray *f, int d,
                          int digits, int compact, const rs_view *v)
{
    char b[160];
    rs_eq_line *l;
    if ((l = rs_eq_add_line(out, RS_EQ_HEAD, -1))) {
        rs_eq_tag(l, "<b>");
        if (f->kind == RS_RAY_SHADOW)
            snprintf(b, sizeof b, RS_TR(v, "Shadow ray towards light %d, depth %d"), f[-1].light, d);
        else if (f->kind == RS_RAY_REFLECTION)
            snprintf(b, sizeof b, RS_TR(v, "Reflected ray, depth %d"), d);
        else
            snprintf(b, sizeof b, RS_TR(v, "Refracted ray, depth %d"), d);
        rs_eq_plain(l, b);
        rs_eq_tag(l, "</b>");
        snprintf(b, sizeof b, RS_TR(v, "    from object %d: P + s·V⃗"), f[-1].best);
        rs_eq_plain(l, b);
    }
    if ((l = rs_eq_add_line(out, RS_EQ_BODY, -1))) {
        rs_eq_plain(l, "P =");
        rs_eq_vec_cols(out, l, f->P, digits, "P");
    }
    if ((l = rs_eq_add_line(out, RS_EQ_BODY, -1))) {
        rs_eq_plain(l, "V" ARROW " =");
        rs_eq_vec_cols(out, l, f->V, digits, "V");
    }
    if (f->kind == RS_RAY_SHADOW && (l = rs_eq_add_line(out, RS_EQ_NOTE, -1))) {
        rs_eq_plain(l, RS_TR(v, "a blocker counts if 0 < s < "));
        rs_eq_num(out, l, f->smax, digits, "s");
        rs_eq_plain(l, RS_TR(v, ", the distance to the light"));
    }
    for (int k = 0; k < f->k && k < s->scene->nobjects; k++)
        rs_eq_object(out, s, d, k, 0, digits, compact || k != f->k - 1, v->lang);
}

/* How far the hit of ray f has got: lights in progress (0), the mirror ray
 * (1), the refracted ray (2), summed (3). */
static int stage_of(const rs_snap *s, const rs_snap_ray *f)
{
    const rs_snap_ray *top = rs_snap_ray_now(s);
    if (top != f) {
        const rs_snap_ray *child = f + 1;
        return child->kind == RS_RAY_SHADOW ? 0 : child->kind == RS_RAY_REFLECTION ? 1 : 2;
    }
    switch (s->phase) {
    case RS_PHASE_LIGHT: return 0;
    case RS_PHASE_REFLECT: return 1;
    case RS_PHASE_REFRACT: return 2;
    default: return 3;
    }
}

/* The shading of ray f's hit: each light's N·L (and half vector), whether its
 * shadow ray got through, the mirror direction, Snell's law or total
 * internal reflection, and the sum that is the ray's colour. */
static void shading(rs_eq_text *out, const rs_snap *s, const rs_snap_ray *f, int digits,
                    const rs_view *v)
{
    const rs_snap_scene *sc = s->scene;
    const unsigned on = sc->effects;
    const double *m = sc->objects[f->best].mat;
    const int stage = stage_of(s, f);
    char b[200];
    rs_eq_line *l;
    if ((l = rs_eq_add_line(out, RS_EQ_HEAD, f->best))) {
        rs_eq_tag(l, "<b>");
        snprintf(b, sizeof b, RS_TR(v, "Shading at X, object %d"), f->best);
        rs_eq_plain(l, b);
        rs_eq_tag(l, "</b>");
        rs_eq_plain(l, RS_TR(v, "    (linear light)"));
    }
    if ((l = rs_eq_add_line(out, RS_EQ_BODY, f->best))) {
        rs_eq_name(l, "N", 3);
        rs_eq_plain(l, " =");
        rs_eq_vec_cols(out, l, f->N, digits, "N");
    }
    if (on & (RS_FX_LAMBERT | RS_FX_PHONG)) {
        if ((l = rs_eq_add_line(out, RS_EQ_BODY, f->best))) {
            rs_eq_plain(l, RS_TR(v, "ambient·cor = "));
            rs_eq_num(out, l, sc->ambient, digits, "ambient");
            rs_eq_plain(l, " · ");
            rgb(out, l, f->albedo, digits, "cor");
        }
        const int done = stage > 0 ? sc->nlights : f->light;
        for (int j = 0; j < f->nlit && j <= done; j++) {
            const rs_snap_lit *g = &f->lit_at[j];
            if (!(l = rs_eq_add_line(out, RS_EQ_BODY, f->best)))
                return;
            snprintf(b, sizeof b, RS_TR(v, "light %d: N·L = "), j);
            rs_eq_plain(l, b);
            rs_eq_num(out, l, g->NL, digits, "N·L");
            if (on & RS_FX_PHONG) {
                rs_eq_plain(l, ",  N·H = ");
                rs_eq_num(out, l, g->NH, digits, "N·H");
            }
            if (j == done && stage == 0) {
                rs_eq_plain(l, RS_TR(v, "   …"));
                break;
            }
            if (!g->faces)
                rs_eq_plain(l, RS_TR(v, "   faces away: no light"));
            else if (!(f->lit >> j & 1))
                rs_eq_plain(l, RS_TR(v, "   ✕ in shadow"));
            else {
                rs_eq_plain(l, on & RS_FX_SHADOWS ? RS_TR(v, "   ✔ lit: + ") : "   + ");
                rgb(out, l, g->term, digits, "term");
            }
        }
    }
    if (stage >= 1 && (on & RS_FX_REFLECTION) && m[RS_MAT_REFLECT] > 0 && f->dr < sc->reflection_depth &&
        (l = rs_eq_add_line(out, RS_EQ_BODY, f->best))) {
        rs_eq_plain(l, "R" ARROW " = V" ARROW " − 2(V" ARROW "·N" ARROW ")N" ARROW ",  V" ARROW "·N" ARROW " = ");
        rs_eq_num(out, l, f->VN, digits, "V·N");
        rs_eq_plain(l, ",  R" ARROW " = ");
        rs_eq_vec(out, l, f->R, digits, "R");
    }
    if (stage >= 2 && (on & RS_FX_REFRACTION) && m[RS_MAT_TRANSMIT] > 0 && f->dt < sc->refraction_depth &&
        (l = rs_eq_add_line(out, RS_EQ_BODY, f->best))) {
        rs_eq_plain(l, "n₁ sin θ₁ = n₂ sin θ₂:  ");
        rs_eq_num(out, l, f->t_n1, digits, "n1");
        rs_eq_plain(l, " · ");
        rs_eq_num(out, l, f->sin1, digits, "sin θ1");
        rs_eq_plain(l, " = ");
        rs_eq_num(out, l, f->t_n2, digits, "n2");
        rs_eq_plain(l, " · sin θ₂");
        if ((l = rs_eq_add_line(out, f->t_tir ? RS_EQ_NOTE : RS_EQ_BODY, f->best))) {
            if (f->t_tir) {
                rs_eq_plain(l, RS_TR(v, "total internal reflection: sin θ₂ = "));
                rs_eq_num(out, l, f->sin2, digits, "sin θ2");
                rs_eq_plain(l, RS_TR(v, " > 1, T⃗ is the mirror direction"));
            } else {
                rs_eq_plain(l, "sin θ₂ = ");
                rs_eq_num(out, l, f->sin2, digits, "sin θ2");
                rs_eq_plain(l, ",  T" ARROW " = ");
                rs_eq_vec(out, l, f->T, digits, "T");
            }
        }
    }
    if (stage == 3 && (l = rs_eq_add_line(out, RS_EQ_WINNER, f->best))) {
        l->winner = 1;
        rs_eq_plain(l, RS_TR(v, "colour = ambient + lights"));
        if ((on & RS_FX_REFLECTION) && m[RS_MAT_REFLECT] > 0)
            rs_eq_plain(l, " + reflect·R");
        if ((on & RS_FX_REFRACTION) && m[RS_MAT_TRANSMIT] > 0)
            rs_eq_plain(l, " + transmit·T");
        rs_eq_plain(l, " = ");
        rgb(out, l, f->c, digits, "colour");
    }
}

/* With effects: the ray the stepper follows now, if not the primary one, and
 * the shading of the hit it is working on. Returns 1 if it replaced the
 * primary ray's display. */
int rs_eq_effects(rs_eq_text *out, const rs_snap *s, int digits, int compact,
                  const rs_view *v)
{
    const rs_snap_ray *top = rs_snap_ray_now(s);
    if (!top || !s->linear)
        return 0;
    const int d = s->nrays - 1;
    const int testing = s->phase == RS_PHASE_TEST || s->phase == RS_PHASE_CHOOSE;
    if (d > 0 && (testing || top->kind == RS_RAY_SHADOW)) {
        secondary_ray(out, s, top, d, digits, compact, v);
        if (top->kind == RS_RAY_SHADOW)
            shading(out, s, top - 1, digits, v);
        return 1;
    }
    if (d > 0) {
        secondary_ray(out, s, top, d, digits, 1, v);
        shading(out, s, top, digits, v);
        return 1;
    }
    /* at a pixel boundary the finished pixel's shading stays on show */
    if (!testing && top->best >= 0 && (s->phase != RS_PHASE_BUILD_V || s->written))
        shading(out, s, top, digits, v);
    return 0;
}
