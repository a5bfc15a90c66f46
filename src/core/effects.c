/*
 * effects.c — core: what the stepper and the full-speed render's effects
 * tracers (core/fast/effects_render.c) both start from: the scene's colours
 * decoded to linear light once, the size of the sample grid and the
 * direction of each sample, so that both aim and colour every ray alike.
 */
#include "effects.h"

#include <stdlib.h>
#include <string.h>

rs_status rs_fx_prepare(rs_fx_ctx *t, const rs_scene *s, rs_formula f, rs_ray_counts *counts)
{
    memset(t, 0, sizeof *t);
    t->s = s;
    t->f = f;
    t->counts = counts;
    t->albedo = malloc((2 * (size_t)s->nobjects + 1) * sizeof *t->albedo);
    t->light = malloc(((size_t)s->nlights + 1) * sizeof *t->light);
    if (!t->albedo || !t->light) {
        rs_fx_release(t);
        return RS_ERR_NOMEM;
    }
    for (int k = 0; k < s->nobjects; k++)
    {
        t->albedo[2 * k] = rs_color_linear(s->objects[k].color);
        t->albedo[2 * k + 1] = rs_color_linear(s->objects[k].color2);
    }
    for (int j = 0; j < s->nlights; j++)
        t->light[j] = rs_color_linear(s->lights[j].color);
    t->background = rs_color_linear(s->background);
    return RS_OK;
}

void rs_fx_release(rs_fx_ctx *t)
{
    free(t->albedo);
    free(t->light);
    t->albedo = t->light = NULL;
}

int rs_fx_samples(const rs_effects *fx)
{
    return fx->antialias > 1 ? fx->antialias : 1;
}

vec3 rs_fx_sample(const rs_camera *c, vec3 V, int i, int j, int N)
{
    if (N == 1)
        return V;
    const real ox = ((real)i + (real)0.5) / (real)N - (real)0.5;
    const real oy = ((real)j + (real)0.5) / (real)N - (real)0.5;
    return v3_add(v3_add(V, v3_scale(c->DXTF, ox)), v3_scale(c->DYTF, oy));
}
