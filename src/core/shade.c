/*
 * shade.c — core: colour transfer, surface geometry, ray origins, mirror and
 * Snell directions, and the lighting terms of the effects.
 *
 * Every function here is pure and is called, in the same order, by the
 * full-speed paths (core/fast/effects_render.c) and by the stepper, so a
 * stepped frame is the rendered frame bit for bit; the packets' lanes share
 * its scale and offset through kernel.h.
 */
#include "shade.h"

#include "kernel.h"

real rs_srgb_decode(real v)
{
    return v <= (real)0.04045 ? v / (real)12.92 : (real)pow((double)((v + (real)0.055) / (real)1.055), 2.4);
}

real rs_srgb_encode(real v)
{
    return v <= (real)0.0031308 ? v * (real)12.92
                                : (real)1.055 * (real)pow((double)v, 1 / 2.4) - (real)0.055;
}

rs_color rs_color_linear(rs_color w)
{
    rs_color c = {rs_srgb_decode(w.r), rs_srgb_decode(w.g), rs_srgb_decode(w.b)};
    return c;
}

/* Linear light above 1 is clipped before encoding, as a display would. */
static uint32_t channel(real lin)
{
    if (!(lin > 0))
        return 0;
    if (lin >= 1)
        return 255;
    return (uint32_t)(rs_srgb_encode(lin) * 255 + (real)0.5);
}

uint32_t rs_color_pack_linear(rs_color lin)
{
    return channel(lin.r) << 16 | channel(lin.g) << 8 | channel(lin.b);
}

void rs_surface_at(rs_surface *sf, vec3 P, vec3 V, const rs_hit *h)
{
    sf->X = h->point;
    sf->Ngeo = h->normal;
    sf->D = v3_norm(V);
    sf->E = v3_neg(sf->D);
    sf->inside = v3_dot(V, h->normal) > 0;
    sf->N = sf->inside ? v3_neg(h->normal) : h->normal;
    const real a = rs_max3(P.x, P.y, P.z), b = rs_max3(h->point.x, h->point.y, h->point.z);
    sf->scale = a > b ? a : b;
    sf->err = h->err;
}

/*
 * The computed hit X̂ = P + ŝ·V differs from the true point by at most a few
 * ulps of max(|P|∞, |X|∞) when ŝ comes from a cancellation-free root (the
 * stable formulas, docs/objects.md): this is the error bound Wächter and
 * Binder's offset is sized against. Moving along N by 16·ε·scale clears it
 * with a wide margin, yet stays a few hundred-millionths of a unit at unit
 * scale in double precision, far below any feature a scene can draw (a glass
 * shell 4·10⁻⁵ thick keeps both of its surfaces). A tiny absolute floor keeps
 * a point at the very origin off its surface too. A kind whose root is good
 * only to a bound of its own, err, larger than that (the cone and the torus:
 * a few ε of their distance from P and of their size, not of X's
 * coordinates) needs twice err: once for X, once for the root the new ray
 * finds again where it leaves. err is 0 for the other kinds, whose offset
 * is then 16 ulps of the scale alone, bit for bit the number the packets
 * compute (packet_shade.c).
 */
vec3 rs_ray_origin(const rs_surface *sf, vec3 dir)
{
    const real d0 = rs_origin_offset(sf->scale);
    const real d = 2 * sf->err > d0 ? 2 * sf->err : d0;
    return v3_add(sf->X, v3_scale(sf->Ngeo, v3_dot(dir, sf->Ngeo) > 0 ? d : -d));
}

vec3 rs_reflect(vec3 D, vec3 N)
{
    return v3_sub(D, v3_scale(N, 2 * v3_dot(D, N)));
}

int rs_refract(vec3 D, vec3 N, real n1, real n2, vec3 *T)
{
    const real eta = n1 / n2, cos1 = -v3_dot(D, N);
    const real sin2sq = eta * eta * (1 - cos1 * cos1);
    if (sin2sq > 1)
        return 0;
    const real cos2 = r_sqrt(1 - sin2sq);
    *T = v3_norm(v3_add(v3_scale(D, eta), v3_scale(N, eta * cos1 - cos2)));
    return 1;
}

int rs_light_at(rs_light_geom *g, const rs_surface *sf, const rs_light *l)
{
    const vec3 to = v3_sub(l->position, sf->X);
    rs_unit(to.x, to.y, to.z, &g->dist, &g->L.x, &g->L.y, &g->L.z);
    g->NL = v3_dot(sf->N, g->L);
    g->H = v3_norm(v3_add(g->L, sf->E));
    g->NH = v3_dot(sf->N, g->H);
    return g->NL > 0 && isfinite(g->NL);
}

rs_color rs_lambert_term(const rs_light_geom *g, const rs_material *m, rs_color albedo,
                         rs_color light)
{
    return rs_rgb_scale(rs_rgb_mul(albedo, light), m->diffuse * g->NL);
}

rs_color rs_phong_term(const rs_light_geom *g, const rs_material *m, rs_color albedo,
                       rs_color light)
{
    const real spec = g->NH > 0 ? m->specular * (real)pow((double)g->NH, (double)m->shininess) : 0;
    return rs_rgb_add(rs_lambert_term(g, m, albedo, light), rs_rgb_scale(light, spec));
}

real rs_media_here(const rs_media *m)
{
    return m->n > 0 ? m->ior[m->n - 1] : 1;
}

void rs_transmit(const rs_surface *sf, real ior, const rs_media *in, vec3 *dir, rs_media *out,
                 real *n1, real *n2, int *tir)
{
    *out = *in;
    if (!sf->inside) {
        /* entering the object: from the medium here into its index */
        *n1 = rs_media_here(in);
        *n2 = ior;
    } else {
        /* leaving it: back to the medium around it */
        *n1 = ior;
        *n2 = in->n > 1 ? in->ior[in->n - 2] : 1;
    }
    *tir = !rs_refract(sf->D, sf->N, *n1, *n2, dir);
    if (*tir) {
        *dir = rs_reflect(sf->D, sf->N);
        return;
    }
    if (!sf->inside && out->n < RS_MEDIA_MAX)
        out->ior[out->n++] = ior;
    else if (sf->inside && out->n > 0)
        out->n--;
}
