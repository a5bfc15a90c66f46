/*
 * equations_effects.c — draw: effects in the equations panel: the secondary
 * ray being followed (shadow, reflected, refracted) with its tests, and the
 * shading of the hit: each light's terms, the mirror direction, Snell's law,
 * and the sum that is the ray's colour.
 */
#include <stdio.h>

#include "draw/equations_internal.h"

/* A colour vector "(r, g, b)" in linear light. */
static void rgb(rs_eq_text *t, rs_eq_line *l, rs_color c, int digits, const char *nm)
{
    rs_eq_vec(t, l, v3(c.r, c.g, c.b), digits, nm);
}

/* The secondary ray f (at stack depth d): where it starts and goes, and its
 * tests so far, as the primary ray's are shown. */
static void secondary_ray(rs_eq_text *out, const rs_stepper *st, const rs_ray_frame *f, int d,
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
        rs_eq_num(out, l, (double)f->smax, digits, "s");
        rs_eq_plain(l, RS_TR(v, ", the distance to the light"));
    }
    for (int k = 0; k < f->k && k < st->scene->nobjects; k++)
        rs_eq_object(out, st, d, k, 0, digits, compact || k != f->k - 1, v->lang);
}

/* How far the hit of ray f has got: lights in progress (0), the mirror ray
 * (1), the refracted ray (2), summed (3). */
static int stage_of(const rs_stepper *st, const rs_ray_frame *f)
{
    const rs_ray_frame *top = rs_stepper_ray(st);
    if (top != f) {
        const rs_ray_frame *child = f + 1;
        return child->kind == RS_RAY_SHADOW ? 0 : child->kind == RS_RAY_REFLECTION ? 1 : 2;
    }
    switch (st->phase) {
    case RS_PHASE_LIGHT: return 0;
    case RS_PHASE_REFLECT: return 1;
    case RS_PHASE_REFRACT: return 2;
    default: return 3;
    }
}

/* The shading of ray f's hit: each light's N·L (and half vector), whether its
 * shadow ray got through, the mirror direction, Snell's law or total
 * internal reflection, and the sum that is the ray's colour. */
static void shading(rs_eq_text *out, const rs_stepper *st, const rs_ray_frame *f, int digits,
                    const rs_view *v)
{
    const rs_scene *s = st->scene;
    const rs_effects *fx = &s->effects;
    const rs_material *m = f->hit.mat;
    const int stage = stage_of(st, f);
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
        rs_eq_vec_cols(out, l, f->sf.N, digits, "N");
    }
    if (rs_effects_lit(fx)) {
        if ((l = rs_eq_add_line(out, RS_EQ_BODY, f->best))) {
            rs_eq_plain(l, RS_TR(v, "ambient·cor = "));
            rs_eq_num(out, l, (double)fx->ambient, digits, "ambient");
            rs_eq_plain(l, " · ");
            rgb(out, l, st->fxc.albedo[f->best], digits, "cor");
        }
        const int done = stage > 0 ? s->nlights : f->light;
        for (int j = 0; j < s->nlights && j <= done && j < 64; j++) {
            rs_light_geom g;
            const int faces = rs_light_at(&g, &f->sf, &s->lights[j]);
            if (!(l = rs_eq_add_line(out, RS_EQ_BODY, f->best)))
                return;
            snprintf(b, sizeof b, RS_TR(v, "light %d: N·L = "), j);
            rs_eq_plain(l, b);
            rs_eq_num(out, l, (double)g.NL, digits, "N·L");
            if (fx->on & RS_FX_PHONG) {
                rs_eq_plain(l, ",  N·H = ");
                rs_eq_num(out, l, (double)g.NH, digits, "N·H");
            }
            if (j == done && stage == 0) {
                rs_eq_plain(l, RS_TR(v, "   …"));
                break;
            }
            if (!faces)
                rs_eq_plain(l, RS_TR(v, "   faces away: no light"));
            else if (!(f->lit >> j & 1))
                rs_eq_plain(l, RS_TR(v, "   ✕ in shadow"));
            else {
                const rs_color term = fx->on & RS_FX_PHONG
                                          ? rs_phong_term(&g, m, st->fxc.albedo[f->best], st->fxc.light[j])
                                          : rs_lambert_term(&g, m, st->fxc.albedo[f->best], st->fxc.light[j]);
                rs_eq_plain(l, fx->on & RS_FX_SHADOWS ? RS_TR(v, "   ✔ lit: + ") : "   + ");
                rgb(out, l, term, digits, "term");
            }
        }
    }
    if (stage >= 1 && (fx->on & RS_FX_REFLECTION) && m->reflect > 0 && f->dr < fx->reflection_depth &&
        (l = rs_eq_add_line(out, RS_EQ_BODY, f->best))) {
        const vec3 R = rs_reflect(f->sf.D, f->sf.N);
        rs_eq_plain(l, "R" ARROW " = V" ARROW " − 2(V" ARROW "·N" ARROW ")N" ARROW ",  V" ARROW "·N" ARROW " = ");
        rs_eq_num(out, l, (double)v3_dot(f->sf.D, f->sf.N), digits, "V·N");
        rs_eq_plain(l, ",  R" ARROW " = ");
        rs_eq_vec(out, l, R, digits, "R");
    }
    if (stage >= 2 && (fx->on & RS_FX_REFRACTION) && m->transmit > 0 && f->dt < fx->refraction_depth &&
        (l = rs_eq_add_line(out, RS_EQ_BODY, f->best))) {
        vec3 T;
        rs_media mi;
        real n1, n2;
        int tir;
        rs_transmit(&f->sf, m->ior, &f->media, &T, &mi, &n1, &n2, &tir);
        const real c1 = -v3_dot(f->sf.D, f->sf.N), s1 = r_sqrt(r_fabs(1 - c1 * c1));
        rs_eq_plain(l, "n₁ sin θ₁ = n₂ sin θ₂:  ");
        rs_eq_num(out, l, (double)n1, digits, "n1");
        rs_eq_plain(l, " · ");
        rs_eq_num(out, l, (double)s1, digits, "sin θ1");
        rs_eq_plain(l, " = ");
        rs_eq_num(out, l, (double)n2, digits, "n2");
        rs_eq_plain(l, " · sin θ₂");
        if ((l = rs_eq_add_line(out, tir ? RS_EQ_NOTE : RS_EQ_BODY, f->best))) {
            if (tir) {
                rs_eq_plain(l, RS_TR(v, "total internal reflection: sin θ₂ = "));
                rs_eq_num(out, l, (double)(n1 / n2 * s1), digits, "sin θ2");
                rs_eq_plain(l, RS_TR(v, " > 1, T⃗ is the mirror direction"));
            } else {
                rs_eq_plain(l, "sin θ₂ = ");
                rs_eq_num(out, l, (double)(n1 / n2 * s1), digits, "sin θ2");
                rs_eq_plain(l, ",  T" ARROW " = ");
                rs_eq_vec(out, l, T, digits, "T");
            }
        }
    }
    if (stage == 3 && (l = rs_eq_add_line(out, RS_EQ_WINNER, f->best))) {
        l->winner = 1;
        rs_eq_plain(l, RS_TR(v, "colour = ambient + lights"));
        if ((fx->on & RS_FX_REFLECTION) && m->reflect > 0)
            rs_eq_plain(l, " + reflect·R");
        if ((fx->on & RS_FX_REFRACTION) && m->transmit > 0)
            rs_eq_plain(l, " + transmit·T");
        rs_eq_plain(l, " = ");
        rgb(out, l, f->c, digits, "colour");
    }
}

/* With effects: the ray the stepper follows now, if not the primary one, and
 * the shading of the hit it is working on. Returns 1 if it replaced the
 * primary ray's display. */
int rs_eq_effects(rs_eq_text *out, const rs_stepper *st, int digits, int compact,
                  const rs_view *v)
{
    const rs_ray_frame *top = rs_stepper_ray(st);
    if (!top || !st->linear)
        return 0;
    const int d = st->nrays - 1;
    const int testing = st->phase == RS_PHASE_TEST || st->phase == RS_PHASE_CHOOSE;
    if (d > 0 && (testing || top->kind == RS_RAY_SHADOW)) {
        secondary_ray(out, st, top, d, digits, compact, v);
        if (top->kind == RS_RAY_SHADOW)
            shading(out, st, top - 1, digits, v);
        return 1;
    }
    if (d > 0) {
        secondary_ray(out, st, top, d, digits, 1, v);
        shading(out, st, top, digits, v);
        return 1;
    }
    /* at a pixel boundary the finished pixel's shading stays on show */
    if (!testing && top->best >= 0 && (st->phase != RS_PHASE_BUILD_V || st->written))
        shading(out, st, top, digits, v);
    return 0;
}
