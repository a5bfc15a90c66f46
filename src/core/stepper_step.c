/*
 * stepper_step.c — core: one sub-step of the scan loop, rs_stepper_step, by
 * one machine for every scene (docs/effects.md, "In the debugger").
 *
 * The rays of the current pixel that are being followed form a stack of
 * frames (st->rays), the primary ray at the bottom. For each antialiasing
 * sample: build V, test every object, choose; at a hit in a lit scene, one
 * LIGHT sub-step per light (with its shadow ray's tests when the surface
 * faces the light and shadows are on), then the mirror ray and the refracted
 * ray with their own sub-steps, recursively, then SHADE; after the last
 * sample, WRITE. A flat scene is the case of one frame, one sample and no
 * lights: its pixel is BUILD_V · TEST k for each object · CHOOSE · WRITE,
 * and CHOOSE gives the ray the lecture's `cor`. Every colour is computed by
 * the same calls in the same order as the full-speed render (render.c's
 * rows, the tracers of effects_path.h), so a stepped frame equals the
 * rendered one.
 */
#include "stepper.h"

#include <string.h>

static rs_ray_frame *top(rs_stepper *st)
{
    return &st->rays[st->nrays - 1];
}

/* Pushes a ray leaving the current one's hit and keeps its record. */
static rs_ray_frame *push(rs_stepper *st, rs_ray_kind kind, vec3 P, vec3 V, real smax)
{
    const rs_ray_frame *parent = top(st);
    rs_ray_frame *f = &st->rays[st->nrays++];
    memset(f, 0, sizeof *f);
    f->kind = kind;
    f->P = P;
    f->V = V;
    f->smax = smax;
    f->dr = parent->dr;
    f->dt = parent->dt;
    f->media = parent->media;
    f->best = -1;
    f->sec = -1;
    if (st->nsec < RS_SECONDARY_MAX) {
        rs_secondary *r = &st->sec[st->nsec];
        memset(r, 0, sizeof *r);
        r->kind = kind;
        r->depth = st->nrays - 1;
        r->sample = st->sample;
        r->from = parent->best;
        r->light = kind == RS_RAY_SHADOW ? parent->light : -1;
        r->origin = P;
        r->dir = V;
        r->smax = smax;
        r->hit = -1;
        f->sec = st->nsec;
    }
    st->nsec++;
    st->phase = st->scene->nobjects > 0 ? RS_PHASE_TEST : RS_PHASE_CHOOSE;
    return f;
}

static const rs_material *mat_of(const rs_ray_frame *f)
{
    return f->hit.mat;
}

/* After the lights: the mirror ray if the object reflects and the path has room. */
static void after_reflect(rs_stepper *st)
{
    const rs_ray_frame *f = top(st);
    const rs_effects *fx = &st->scene->effects;
    st->phase = (fx->on & RS_FX_REFRACTION) && mat_of(f)->transmit > 0 &&
                        f->dt < fx->refraction_depth
                    ? RS_PHASE_REFRACT
                    : RS_PHASE_SHADE;
}

static void after_lights(rs_stepper *st)
{
    const rs_ray_frame *f = top(st);
    const rs_effects *fx = &st->scene->effects;
    if ((fx->on & RS_FX_REFLECTION) && mat_of(f)->reflect > 0 && f->dr < fx->reflection_depth)
        st->phase = RS_PHASE_REFLECT;
    else
        after_reflect(st);
}

static void next_light(rs_stepper *st)
{
    if (rs_effects_lit(&st->scene->effects) && top(st)->light < st->scene->nlights)
        st->phase = RS_PHASE_LIGHT;
    else
        after_lights(st);
}

/* Light j's term at the current ray's hit, by the scene's light model. */
static rs_color light_term(const rs_stepper *st, const rs_ray_frame *f)
{
    const int k = f->best, j = f->light;
    const rs_color albedo = rs_fx_albedo(&st->fxc, k, f->hit.point);
    return st->scene->effects.on & RS_FX_PHONG
               ? rs_phong_term(&f->g, mat_of(f), albedo, st->fxc.light[j])
               : rs_lambert_term(&f->g, mat_of(f), albedo, st->fxc.light[j]);
}

/* Light f->light is over: it adds its term to f's colour when the surface
 * faces it and nothing blocks it (adds), then the next light follows. */
static void light_done(rs_stepper *st, rs_ray_frame *f, int adds)
{
    if (adds) {
        f->c = rs_rgb_add(f->c, light_term(st, f));
        if (f->light < 64)
            f->lit |= 1ull << f->light;
    }
    f->light++;
    next_light(st);
}

/* The current ray's colour is final: give it to the ray that cast it, or,
 * for the primary ray, to the pixel's sum of samples. */
static void finish_ray(rs_stepper *st)
{
    rs_ray_frame *f = top(st);
    if (f->sec >= 0)
        st->sec[f->sec].done = 1;
    if (st->nrays == 1) {
        const rs_color sum = rs_rgb_add(st->sum, f->c);
        const int n = st->samples * st->samples;
        st->sum = sum;
        if (++st->sample < n) {
            st->phase = RS_PHASE_BUILD_V;
            return;
        }
        /* with one sample the factor is exactly 1: the sum is the average */
        const rs_color avg = n > 1 ? rs_rgb_scale(sum, 1 / (real)n) : sum;
        st->color = st->linear ? rs_color_pack_linear(avg) : rs_color_pack(avg);
        st->phase = RS_PHASE_WRITE;
        return;
    }
    rs_ray_frame *parent = f - 1;
    const rs_ray_kind kind = f->kind;
    const real share = kind == RS_RAY_REFLECTION ? mat_of(parent)->reflect : mat_of(parent)->transmit;
    parent->c = rs_rgb_add(parent->c, rs_rgb_scale(f->c, share));
    st->nrays--;
    if (kind == RS_RAY_REFLECTION)
        after_reflect(st);
    else
        st->phase = RS_PHASE_SHADE;
}

/* A shadow ray's tests are over: the light adds its term unless blocked. */
static void shadow_done(rs_stepper *st, int blocked)
{
    rs_ray_frame *f = top(st);
    if (f->sec >= 0) {
        st->sec[f->sec].done = 1;
        st->sec[f->sec].hit = blocked ? f->best : -1;
        st->sec[f->sec].s = f->hit.s;
    }
    st->nrays--;
    light_done(st, top(st), !blocked);
}

/* The nearest hit of the current (non-shadow) ray decides what follows. */
static void choose(rs_stepper *st)
{
    rs_ray_frame *f = top(st);
    const rs_scene *s = st->scene;
    if (st->nrays == 1) {
        st->chosen = 1;
        st->winner = f->best;
    }
    if (f->sec >= 0) {
        st->sec[f->sec].hit = f->best;
        st->sec[f->sec].s = f->best >= 0 ? f->hit.s : 0;
    }
    if (f->best < 0) {
        f->c = st->linear ? st->fxc.background : s->background;
        finish_ray(st);
        return;
    }
    if (!st->linear) {
        /* the lecture's flat colour: cor as written */
        f->c = rs_object_color_at(&s->objects[f->best], f->hit.point);
        finish_ray(st);
        return;
    }
    rs_surface_at(&f->sf, f->P, f->V, &f->hit);
    const rs_color albedo = rs_fx_albedo(&st->fxc, f->best, f->hit.point);
    f->c = rs_effects_lit(&s->effects) ? rs_rgb_scale(albedo, s->effects.ambient) : albedo;
    f->light = 0;
    next_light(st);
}

/* BUILD_V: V as the lecture's loop has it (for the first sample), then the
 * sample's direction about it (V itself with one sample). The pixel's colour
 * is 0 until its last sample is shaded, as a replay of the pixel has it. */
static unsigned build_v(rs_stepper *st)
{
    unsigned ev = 0;
    if (st->sample == 0) {
        if (st->cam.reading.stepping == RS_STEPPING_DIRECT)
            st->V = rs_camera_ray(&st->cam, st->x, st->y);
        else if (st->x == 0) {
            st->V = st->row_start = st->rows[st->y];
            st->Vc = (vec3){0, 0, 0};
        } else
            st->V = rs_camera_step(&st->cam, st->V, &st->Vc);
        st->sum = (rs_color){0, 0, 0};
        st->nsec = 0;
        st->written = 0;
        st->color = 0;
    }
    const int N = st->samples;
    st->nrays = 1;
    /* The primary ray's frame afresh: what a pixel writes in it is cleared,
     * not the whole frame, which a flat scene's run would feel. Its smax,
     * dr, dt, media, tir, n1 and n2 belong to the rays it spawns (rays[1..])
     * and stay 0 from rs_stepper_init; its surface and light geometry are
     * written only in a linear scene (choose, light), so only there cleared. */
    rs_ray_frame *f = &st->rays[0];
    memset(&f->hit, 0, sizeof f->hit);
    if (st->linear) {
        memset(&f->sf, 0, sizeof f->sf);
        memset(&f->g, 0, sizeof f->g);
    }
    f->k = 0;
    f->light = 0;
    f->lit = 0;
    f->c = (rs_color){0, 0, 0};
    f->kind = RS_RAY_PRIMARY;
    f->P = st->cam.d.Po;
    f->V = N > 1 ? rs_fx_sample(&st->cam, st->V, st->sample % N, st->sample / N, N) : st->V;
    f->best = -1;
    f->sec = -1;
    st->k = 0; /* the primary ray's progress, as test() keeps it */
    st->best = -1;
    st->best_hit = f->hit;
    st->chosen = 0;
    st->winner = -1;
    st->counts.primary++;
    if (!v3_isfinite(f->V))
        ev |= RS_EV_NAN;
    st->phase = st->scene->nobjects > 0 ? RS_PHASE_TEST : RS_PHASE_CHOOSE;
    return ev;
}

/* TEST on a shadow ray: only whether something lies between the hit and
 * the light; the decision is the any-hit test's, as in the render, and the
 * record shows the derivation. */
static unsigned test_shadow(rs_stepper *st, rs_ray_frame *f, int depth)
{
    const rs_scene *s = st->scene;
    const int k = f->k;
    rs_trace_object *tr = &st->trace[(size_t)depth * (size_t)s->nobjects + (size_t)k];
    rs_hit h;
    unsigned ev = 0;
    rs_object_intersect_from(&s->objects[k], k, f->P, f->V, RS_S_MIN, st->formula, &h, tr);
    if (tr->negative_root)
        ev |= RS_EV_NEG_ROOT;
    if (tr->nan)
        ev |= RS_EV_NAN;
    const int blocked = rs_object_any_hit(&s->objects[k], f->P, f->V, f->smax, st->formula);
    if (blocked) {
        ev |= RS_EV_HIT;
        f->best = k;
        f->hit = h;
    }
    if (blocked || ++f->k == s->nobjects)
        shadow_done(st, blocked);
    return ev;
}

/* TEST: object k against ray f, at depth `depth` of the stack, which keeps
 * the nearer hit (and, for the primary ray, the panels' copy of it). */
static inline unsigned test_ray(rs_stepper *st, rs_ray_frame *f, int depth)
{
    const rs_scene *s = st->scene;
    const int k = f->k;
    rs_trace_object *tr = &st->trace[(size_t)depth * (size_t)s->nobjects + (size_t)k];
    rs_hit h;
    unsigned ev = 0;
    const real smin = depth == 0 ? RS_S_EYE : RS_S_MIN;
    const int hit = rs_object_intersect_from(&s->objects[k], k, f->P, f->V, smin, st->formula, &h, tr);
    if (tr->negative_root)
        ev |= RS_EV_NEG_ROOT;
    if (tr->nan)
        ev |= RS_EV_NAN;
    if (hit) {
        ev |= RS_EV_HIT;
        if (f->best < 0 || h.s < f->hit.s) {
            /* the hit as the kind gave it, then its object and material
             * (noted after the copy: a copy just after writing them into h
             * would wait for those writes) */
            f->best = k;
            f->hit = h;
            f->hit.object = k;
            f->hit.mat = &s->objects[k].mat;
            if (depth == 0) {
                st->best = k;
                st->best_hit = h;
                st->best_hit.object = k;
                st->best_hit.mat = f->hit.mat;
            }
        }
    }
    if (++f->k == s->nobjects)
        st->phase = RS_PHASE_CHOOSE;
    if (depth == 0) /* the primary ray's progress, where the panels read it */
        st->k = f->k;
    return ev;
}

/* TEST on the current ray; the primary ray's with its depth a constant, so
 * that a flat scene's tests, nearly all its sub-steps, compute no frame's
 * place in the stack and ask nothing of its kind. */
static unsigned test(rs_stepper *st)
{
    const int depth = st->nrays - 1;
    if (depth == 0)
        return test_ray(st, &st->rays[0], 0);
    rs_ray_frame *f = &st->rays[depth];
    return f->kind == RS_RAY_SHADOW ? test_shadow(st, f, depth) : test_ray(st, f, depth);
}

/* LIGHT j: N·L; a shadow ray if the surface faces the light and shadows are on. */
static void light(rs_stepper *st)
{
    rs_ray_frame *f = top(st);
    if (!rs_light_at(&f->g, &f->sf, &st->scene->lights[f->light])) {
        light_done(st, f, 0);
        return;
    }
    if (st->scene->effects.on & RS_FX_SHADOWS) {
        st->counts.shadow++;
        const vec3 L = f->g.L;
        push(st, RS_RAY_SHADOW, rs_ray_origin(&f->sf, L), L, f->g.dist);
        if (st->scene->nobjects == 0)
            shadow_done(st, 0);
        return;
    }
    light_done(st, f, 1);
}

static void reflect(rs_stepper *st)
{
    rs_ray_frame *f = top(st);
    st->counts.reflection++;
    const vec3 R = rs_reflect(f->sf.D, f->sf.N);
    rs_ray_frame *c = push(st, RS_RAY_REFLECTION, rs_ray_origin(&f->sf, R), R, 0);
    c->dr++;
}

static void refract(rs_stepper *st)
{
    rs_ray_frame *f = top(st);
    st->counts.refraction++;
    vec3 T;
    rs_media mi;
    real n1, n2;
    int tir;
    rs_transmit(&f->sf, mat_of(f)->ior, &f->media, &T, &mi, &n1, &n2, &tir);
    rs_ray_frame *c = push(st, RS_RAY_REFRACTION, rs_ray_origin(&f->sf, T), T, 0);
    c->dt++;
    c->media = mi;
    c->tir = tir;
    c->n1 = n1;
    c->n2 = n2;
    if (c->sec >= 0) {
        st->sec[c->sec].tir = tir;
        st->sec[c->sec].n1 = n1;
        st->sec[c->sec].n2 = n2;
    }
}

/* WRITE: putpixel(x, y, cor), row 0 at the top, and the move to the next pixel. */
static unsigned write_pixel(rs_stepper *st)
{
    unsigned ev = RS_EV_PIXEL;
    st->image.px[(size_t)st->y * (size_t)st->cam.d.Tx + (size_t)st->x] = st->color;
    st->written = 1;
    if (++st->x == st->cam.d.Tx) {
        st->x = 0;
        ev |= RS_EV_ROW;
        if (++st->y == st->cam.d.Ty)
            ev |= RS_EV_FRAME;
    }
    st->sample = 0;
    st->phase = RS_PHASE_BUILD_V;
    return ev;
}

unsigned rs_stepper_step(rs_stepper *st)
{
    if (st->pos >= st->total)
        return 0;
    unsigned ev = RS_EV_STEP;
    /* the sub-step about to run, on the ray it works on (BUILD_V makes the primary one) */
    if (st->phase == RS_PHASE_BUILD_V)
        st->last = (rs_substep){RS_PHASE_BUILD_V, RS_RAY_PRIMARY, -1, 0, -1};
    else if (st->phase == RS_PHASE_TEST && st->nrays == 1) /* the primary ray's */
        st->last = (rs_substep){RS_PHASE_TEST, RS_RAY_PRIMARY, st->rays[0].k, 0, -1};
    else {
        const rs_ray_frame *cur = top(st);
        const int light = st->phase == RS_PHASE_LIGHT    ? cur->light
                          : cur->kind == RS_RAY_SHADOW ? cur[-1].light
                                                       : -1;
        st->last = (rs_substep){st->phase, cur->kind, st->phase == RS_PHASE_TEST ? cur->k : -1,
                                st->nrays - 1, light};
    }
    switch (st->phase) {
    case RS_PHASE_BUILD_V: ev |= build_v(st); break;
    case RS_PHASE_TEST: ev |= test(st); break;
    case RS_PHASE_CHOOSE: choose(st); break;
    case RS_PHASE_LIGHT: light(st); break;
    case RS_PHASE_REFLECT: reflect(st); break;
    case RS_PHASE_REFRACT: refract(st); break;
    case RS_PHASE_SHADE: finish_ray(st); break;
    case RS_PHASE_WRITE: ev |= write_pixel(st); break;
    }
    st->pos++;
    return ev;
}
