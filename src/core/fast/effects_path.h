/*
 * effects_path.h — core/fast: the body of one tracer with its effects fixed at
 * compile time. Not a header to include anywhere but effects_render.c,
 * which includes it once per set of effects with these defined:
 *
 *   FX_NAME     the function's name
 *   FX_LIGHT    0 unlit, 1 lambert, 2 phong
 *   FX_SHADOWS  1 to cast a shadow ray per light the hit faces
 *   FX_REFLECT  1 to cast mirror rays from objects with reflect > 0
 *   FX_REFRACT  1 to cast refracted rays into objects with transmit > 0
 *
 * With a flag 0 its code is not compiled in, so the path pays nothing for it.
 * The operations, and their order, are those of the stepper (stepper_step.c):
 * base colour, each light in turn, the mirror ray, the refracted ray.
 */

static rs_color FX_NAME(const rs_fx_ctx *t, vec3 P, vec3 V, int dr, int dt, const rs_media *m)
{
    rs_hit h;
    /* a ray from the observer (no bounce yet) leaves no surface */
    const real smin = dr + dt == 0 ? RS_S_EYE : RS_S_MIN;
    const int k = t->accel ? rs_accel_nearest(t->accel, t->s, P, V, smin, t->f, &h)
                           : rs_scene_nearest(t->s, P, V, smin, t->f, &h);
    if (k < 0)
        return t->background;
    rs_surface sf;
    rs_surface_at(&sf, P, V, &h);
    const rs_color albedo = rs_fx_albedo(t, k, h.point);
#if FX_LIGHT
    /* ambient K · cor, then each light the surface faces and sees */
    rs_color c = rs_rgb_scale(albedo, t->s->effects.ambient);
    for (int j = 0; j < t->s->nlights; j++) {
        rs_light_geom g;
        if (!rs_light_at(&g, &sf, &t->s->lights[j]))
            continue;
#if FX_SHADOWS
        t->counts->shadow++;
        if (rs_fx_blocked(t, rs_ray_origin(&sf, g.L), g.L, g.dist))
            continue;
#endif
#if FX_LIGHT == 2
        c = rs_rgb_add(c, rs_phong_term(&g, h.mat, albedo, t->light[j]));
#else
        c = rs_rgb_add(c, rs_lambert_term(&g, h.mat, albedo, t->light[j]));
#endif
    }
#else
    rs_color c = albedo;
#endif
#if FX_REFLECT
    /* R = V − 2(V·N)N, from objects that reflect, while the path has room */
    if (h.mat->reflect > 0 && dr < t->s->effects.reflection_depth) {
        t->counts->reflection++;
        const vec3 R = rs_reflect(sf.D, sf.N);
        c = rs_rgb_add(c, rs_rgb_scale(FX_NAME(t, rs_ray_origin(&sf, R), R, dr + 1, dt, m),
                                       h.mat->reflect));
    }
#endif
#if FX_REFRACT
    /* Snell's law n1 sin θ1 = n2 sin θ2, or the mirror ray on total internal reflection */
    if (h.mat->transmit > 0 && dt < t->s->effects.refraction_depth) {
        t->counts->refraction++;
        vec3 T;
        rs_media mi;
        real n1, n2;
        int tir;
        rs_transmit(&sf, h.mat->ior, m, &T, &mi, &n1, &n2, &tir);
        c = rs_rgb_add(c, rs_rgb_scale(FX_NAME(t, rs_ray_origin(&sf, T), T, dr, dt + 1, &mi),
                                       h.mat->transmit));
    }
#else
    (void)m;
    (void)dt;
#endif
#if !FX_REFLECT
    (void)dr;
#endif
    return c;
}

#undef FX_NAME
#undef FX_LIGHT
#undef FX_SHADOWS
#undef FX_REFLECT
#undef FX_REFRACT
