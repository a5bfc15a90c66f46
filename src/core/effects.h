/*
 * effects.h — core: the render paths of the effects, one per set of effects,
 * chosen once per frame (docs/effects.md).
 *
 * A scene without effects never comes here: rs_render keeps the lecture's
 * loop; one with effects has its rows drawn by core/fast/render.c with these
 * tracers. Otherwise the enabled effects pick one of a family of tracers, each
 * compiled with its effects fixed (core/fast/effects_path.h), so that an effect
 * that is off costs nothing, not even a test per pixel or per hit.
 *
 * The context (rs_fx_prepare) is the stepper's as well as the render's
 * (effects.c); the tracers are the full-speed engine's (core/fast/).
 */
#ifndef RS_EFFECTS_H
#define RS_EFFECTS_H

#include "camera.h"
#include "image.h"
#include "scene.h"
#include "shade.h"
#include "trace.h"

/* What every tracer reads: the scene and its colours decoded once. */
typedef struct rs_fx_ctx {
    const rs_scene *s;
    rs_formula f;
    rs_color *albedo;     /* linear colours of object k: [2k] its cor, [2k + 1] its checker's second */
    rs_color *light;      /* linear colour of each light */
    rs_color background;  /* linear background */
    rs_ray_counts *counts; /* rays cast, added to */
    const struct rs_accel *accel; /* the full-speed layout (accel.h); NULL: ask every object */
} rs_fx_ctx;

/* The linear colour of object k at its surface point X (rs_object_color_at). */
static inline rs_color rs_fx_albedo(const rs_fx_ctx *t, int k, vec3 X)
{
    return t->albedo[2 * k + rs_object_odd(&t->s->objects[k], X)];
}

/* Fills t for s (allocating its arrays); returns RS_ERR_NOMEM on failure. */
rs_status rs_fx_prepare(rs_fx_ctx *t, const rs_scene *s, rs_formula f, rs_ray_counts *counts);
void rs_fx_release(rs_fx_ctx *t);

/* N: the sample grid is N × N (1 without `antialias`). */
int rs_fx_samples(const rs_effects *fx);

/* Ray direction of sample (i, j) of an N × N grid about the pixel's V:
 * V + ((i + ½)/N − ½)·DXTF + ((j + ½)/N − ½)·DYTF; V itself for N = 1. */
vec3 rs_fx_sample(const rs_camera *c, vec3 V, int i, int j, int N);

/* The colour (linear) the primary ray Po + s·V brings back under the scene's
 * effects; for a scene that only antialiases, the flat colour as written. */
typedef rs_color (*rs_fx_trace_fn)(const rs_fx_ctx *t, vec3 P, vec3 V, int dr, int dt,
                                   const rs_media *m);

/* The tracer for the effects fx, chosen once per frame. */
rs_fx_trace_fn rs_fx_tracer(const rs_effects *fx);

#endif
