/*
 * effects_render.c — core/fast: the full-speed render of a scene with effects.
 *
 * The tracers below are one body (effects_path.h) compiled once per set of
 * effects; rs_fx_tracer picks one per frame from the scene's `effects`, and
 * the frame loop (render.c) calls it once per sample. Pixels are aimed
 * exactly as the lecture's loop aims them, so with one sample the primary
 * rays are the same rays.
 */
#include "core/effects.h"

#include "core/render.h"
#include "fast.h"

int rs_fx_blocked(const rs_fx_ctx *t, vec3 P, vec3 L, real dist)
{
    if (t->accel)
        return rs_accel_blocked(t->accel, t->s, P, L, dist, t->f);
    for (int k = 0; k < t->s->nobjects; k++)
        if (rs_object_any_hit(&t->s->objects[k], P, L, dist, t->f))
            return 1;
    return 0;
}

#define FX_NAME trace_l0s0r0t1
#define FX_LIGHT 0
#define FX_SHADOWS 0
#define FX_REFLECT 0
#define FX_REFRACT 1
#include "effects_path.h"

#define FX_NAME trace_l0s0r1t0
#define FX_LIGHT 0
#define FX_SHADOWS 0
#define FX_REFLECT 1
#define FX_REFRACT 0
#include "effects_path.h"

#define FX_NAME trace_l0s0r1t1
#define FX_LIGHT 0
#define FX_SHADOWS 0
#define FX_REFLECT 1
#define FX_REFRACT 1
#include "effects_path.h"

#define FX_NAME trace_l1s0r0t0
#define FX_LIGHT 1
#define FX_SHADOWS 0
#define FX_REFLECT 0
#define FX_REFRACT 0
#include "effects_path.h"

#define FX_NAME trace_l1s0r0t1
#define FX_LIGHT 1
#define FX_SHADOWS 0
#define FX_REFLECT 0
#define FX_REFRACT 1
#include "effects_path.h"

#define FX_NAME trace_l1s0r1t0
#define FX_LIGHT 1
#define FX_SHADOWS 0
#define FX_REFLECT 1
#define FX_REFRACT 0
#include "effects_path.h"

#define FX_NAME trace_l1s0r1t1
#define FX_LIGHT 1
#define FX_SHADOWS 0
#define FX_REFLECT 1
#define FX_REFRACT 1
#include "effects_path.h"

#define FX_NAME trace_l1s1r0t0
#define FX_LIGHT 1
#define FX_SHADOWS 1
#define FX_REFLECT 0
#define FX_REFRACT 0
#include "effects_path.h"

#define FX_NAME trace_l1s1r0t1
#define FX_LIGHT 1
#define FX_SHADOWS 1
#define FX_REFLECT 0
#define FX_REFRACT 1
#include "effects_path.h"

#define FX_NAME trace_l1s1r1t0
#define FX_LIGHT 1
#define FX_SHADOWS 1
#define FX_REFLECT 1
#define FX_REFRACT 0
#include "effects_path.h"

#define FX_NAME trace_l1s1r1t1
#define FX_LIGHT 1
#define FX_SHADOWS 1
#define FX_REFLECT 1
#define FX_REFRACT 1
#include "effects_path.h"

#define FX_NAME trace_l2s0r0t0
#define FX_LIGHT 2
#define FX_SHADOWS 0
#define FX_REFLECT 0
#define FX_REFRACT 0
#include "effects_path.h"

#define FX_NAME trace_l2s0r0t1
#define FX_LIGHT 2
#define FX_SHADOWS 0
#define FX_REFLECT 0
#define FX_REFRACT 1
#include "effects_path.h"

#define FX_NAME trace_l2s0r1t0
#define FX_LIGHT 2
#define FX_SHADOWS 0
#define FX_REFLECT 1
#define FX_REFRACT 0
#include "effects_path.h"

#define FX_NAME trace_l2s0r1t1
#define FX_LIGHT 2
#define FX_SHADOWS 0
#define FX_REFLECT 1
#define FX_REFRACT 1
#include "effects_path.h"

#define FX_NAME trace_l2s1r0t0
#define FX_LIGHT 2
#define FX_SHADOWS 1
#define FX_REFLECT 0
#define FX_REFRACT 0
#include "effects_path.h"

#define FX_NAME trace_l2s1r0t1
#define FX_LIGHT 2
#define FX_SHADOWS 1
#define FX_REFLECT 0
#define FX_REFRACT 1
#include "effects_path.h"

#define FX_NAME trace_l2s1r1t0
#define FX_LIGHT 2
#define FX_SHADOWS 1
#define FX_REFLECT 1
#define FX_REFRACT 0
#include "effects_path.h"

#define FX_NAME trace_l2s1r1t1
#define FX_LIGHT 2
#define FX_SHADOWS 1
#define FX_REFLECT 1
#define FX_REFRACT 1
#include "effects_path.h"

/* Tracers by [light model][shadows][reflection][refraction]; NULL where the
 * parser allows no such set (shadows without light) or the lecture's loop
 * serves (nothing but antialiasing). */
static const rs_fx_trace_fn tracers[3][2][2][2] = {
    [0][0][0][1] = trace_l0s0r0t1,
    [0][0][1][0] = trace_l0s0r1t0,
    [0][0][1][1] = trace_l0s0r1t1,
    [1][0][0][0] = trace_l1s0r0t0,
    [1][0][0][1] = trace_l1s0r0t1,
    [1][0][1][0] = trace_l1s0r1t0,
    [1][0][1][1] = trace_l1s0r1t1,
    [1][1][0][0] = trace_l1s1r0t0,
    [1][1][0][1] = trace_l1s1r0t1,
    [1][1][1][0] = trace_l1s1r1t0,
    [1][1][1][1] = trace_l1s1r1t1,
    [2][0][0][0] = trace_l2s0r0t0,
    [2][0][0][1] = trace_l2s0r0t1,
    [2][0][1][0] = trace_l2s0r1t0,
    [2][0][1][1] = trace_l2s0r1t1,
    [2][1][0][0] = trace_l2s1r0t0,
    [2][1][0][1] = trace_l2s1r0t1,
    [2][1][1][0] = trace_l2s1r1t0,
    [2][1][1][1] = trace_l2s1r1t1,
};

rs_fx_trace_fn rs_fx_tracer(const rs_effects *fx)
{
    const int L = fx->on & RS_FX_PHONG ? 2 : fx->on & RS_FX_LAMBERT ? 1 : 0;
    return tracers[L][!!(fx->on & RS_FX_SHADOWS)][!!(fx->on & RS_FX_REFLECTION)]
                  [!!(fx->on & RS_FX_REFRACTION)];
}
