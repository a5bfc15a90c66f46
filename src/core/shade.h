/*
 * shade.h — core: the maths of the effects (docs/effects.md), shared by the
 * full-speed render and the stepper so that both compute every colour by the
 * same operations in the same order.
 *
 * Colour convention: a scene's colours are written as sRGB values in [0, 1].
 * The flat lecture colour is shown exactly as written. Every other effect
 * works in linear light: colours are decoded from sRGB, shaded, summed and
 * averaged linearly, and the pixel is encoded back to sRGB.
 */
#ifndef RS_SHADE_H
#define RS_SHADE_H

#include <stdint.h>

#include "object.h"
#include "scene.h"

/* sRGB transfer functions (IEC 61966-2-1), per channel. */
real rs_srgb_decode(real v);
real rs_srgb_encode(real v);
rs_color rs_color_linear(rs_color written);   /* decodes each channel */
uint32_t rs_color_pack_linear(rs_color lin);  /* encodes, clamps to [0, 1], packs 0x00RRGGBB */

static inline rs_color rs_rgb_add(rs_color a, rs_color b)
{
    rs_color c = {a.r + b.r, a.g + b.g, a.b + b.b};
    return c;
}
static inline rs_color rs_rgb_scale(rs_color a, real k)
{
    rs_color c = {a.r * k, a.g * k, a.b * k};
    return c;
}
static inline rs_color rs_rgb_mul(rs_color a, rs_color b)
{
    rs_color c = {a.r * b.r, a.g * b.g, a.b * b.b};
    return c;
}

/* A hit seen from the ray that found it: what every effect needs. */
typedef struct rs_surface {
    vec3 X;      /* the hit point P + s·V */
    vec3 N;      /* unit normal turned towards the ray's origin side */
    vec3 Ngeo;   /* unit outward normal of the object */
    vec3 E;      /* unit direction back along the ray, −V/|V| */
    vec3 D;      /* unit ray direction V/|V| */
    int inside;  /* 1 if the ray arrived from inside the object (V·Ngeo > 0) */
    real scale;  /* max(|P|∞, |X|∞): the magnitude that bounds X's rounding error */
    real err;    /* the hit's own bound on X's distance from the surface (rs_hit's err) */
} rs_surface;

/* Fills sf for the hit h of the ray P + s·V. */
void rs_surface_at(rs_surface *sf, vec3 P, vec3 V, const rs_hit *h);

/*
 * Where a secondary ray leaving sf in direction dir starts: X moved off the
 * surface, to the side dir goes, by 2^4 ulps of sf->scale (after Wächter and
 * Binder, "A Fast and Robust Method for Avoiding Self-Intersection", Ray
 * Tracing Gems, ch. 6), or by 2·sf->err where the kind's own bound is
 * larger. The computed X is within a few ulps of that magnitude of the true
 * point, or within err, so the new ray cannot find the surface it leaves,
 * however far from the origin it lies.
 */
vec3 rs_ray_origin(const rs_surface *sf, vec3 dir);

/* The mirror direction of the unit ray direction D about N: R = D − 2(D·N)N. */
vec3 rs_reflect(vec3 D, vec3 N);

/* Snell's law n1 sin θ1 = n2 sin θ2 for the unit direction D arriving at a
 * surface with unit normal N facing it. Returns 1 and the unit refracted
 * direction in *T, or 0 on total internal reflection (sin θ2 > 1). */
int rs_refract(vec3 D, vec3 N, real n1, real n2, vec3 *T);

/* One light seen from a hit: the direction, the distance and N·L. */
typedef struct rs_light_geom {
    vec3 L;    /* unit direction from X to the light */
    real dist; /* |light − X| */
    real NL;   /* N·L; the light counts only if it is > 0 (the surface faces it) */
    vec3 H;    /* half vector (L + E)/|L + E|, for the specular term */
    real NH;   /* N·H */
} rs_light_geom;

/* Fills g for light l seen from sf; returns 1 if the surface faces it. */
int rs_light_at(rs_light_geom *g, const rs_surface *sf, const rs_light *l);

/* Lambert's diffuse term of one light: diffuse·(N·L)·albedo·light. */
rs_color rs_lambert_term(const rs_light_geom *g, const rs_material *m, rs_color albedo,
                         rs_color light);

/* Blinn–Phong: the diffuse term plus specular·(N·H)^shininess·light. */
rs_color rs_phong_term(const rs_light_geom *g, const rs_material *m, rs_color albedo,
                       rs_color light);

/* The media a ray travels through, innermost last: the index of refraction
 * of each object the ray is inside, so leaving one returns to the one around it. */
#define RS_MEDIA_MAX 16
typedef struct rs_media {
    int n;
    real ior[RS_MEDIA_MAX];
} rs_media;

real rs_media_here(const rs_media *m); /* index where the ray is: 1 (air) outside everything */

/* The transmitted ray at sf for an object of index ior, as the refraction
 * effect casts it: *dir is the refracted direction, or the mirror direction on
 * total internal reflection (*tir = 1); *out is the media the new ray travels
 * in; *n1, *n2 the indices on either side. */
void rs_transmit(const rs_surface *sf, real ior, const rs_media *in, vec3 *dir, rs_media *out,
                 real *n1, real *n2, int *tir);

#endif
