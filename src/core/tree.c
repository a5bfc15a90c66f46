/*
 * tree.c — core: builds "why this colour?" (tree.h) for the stepper's
 * current pixel, in the core's own precision.
 *
 * The pixel is traced again by the calls the stepper makes (stepper_step.c)
 * in the same order, so the colour it sums is the pixel's bit for bit; on
 * the way every ray cast becomes a node and every term a hit adds is noted
 * with the factor the pixel gives it, and the sub-steps are counted as the
 * stepper executes them, so that each ray knows the sub-step that casts it.
 * Shares are computed here, in `real`, and only then rounded to double.
 */
#include "tree_build.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

/* The tree being built, with what it needs in `real`. */
typedef struct builder {
    const rs_stepper *st;
    rs_tree *t;
    long long n;                /* sub-steps of the pixel counted so far */
    real Y[RS_TREE_TERMS];      /* each term's luminance, weighted */
} builder;

/* Luminance of a linear colour (Rec. 709 primaries, as sRGB's): the weights
 * the eye gives red, green and blue, so one number per term, and linear, so
 * the terms' luminances add up to the pixel's. */
static real luminance(rs_color c)
{
    return (real)0.2126 * c.r + (real)0.7152 * c.g + (real)0.0722 * c.b;
}

static void put3(double *o, rs_color c)
{
    o[0] = (double)c.r, o[1] = (double)c.g, o[2] = (double)c.b;
}

static void put_v(double *o, vec3 v)
{
    o[0] = (double)v.x, o[1] = (double)v.y, o[2] = (double)v.z;
}

/* A new ray cast by the sub-step `at`; −1 when the tree is full or its
 * parent was left out (the colour is still traced, the ray not kept). */
static int add_node(builder *b, rs_ray_kind kind, int parent, int depth, int sample, vec3 P,
                    vec3 V, real w, long long at)
{
    rs_tree *t = b->t;
    if (t->nnodes >= RS_TREE_NODES || (parent < 0 && kind != RS_RAY_PRIMARY)) {
        t->truncated = 1;
        return -1;
    }
    rs_tree_node *o = &t->nodes[t->nnodes];
    memset(o, 0, sizeof *o);
    o->kind = kind;
    o->object = -1;
    o->light = -1;
    o->depth = depth;
    o->sample = sample;
    o->parent = parent;
    o->size = 1;
    o->first_term = t->nterms;
    o->weight = (double)w;
    put_v(o->origin, P);
    put_v(o->dir, V);
    o->at = at;
    return t->nnodes++;
}

/* Term `raw` of ray `node`, times the ray's weight w. */
static void add_term(builder *b, int node, rs_tree_term_kind kind, int light, rs_color raw, real w,
                     int removed)
{
    rs_tree *t = b->t;
    if (node < 0 || t->nterms >= RS_TREE_TERMS) {
        t->truncated = 1;
        return;
    }
    const rs_color c = rs_rgb_scale(raw, w);
    rs_tree_term *o = &t->terms[t->nterms];
    memset(o, 0, sizeof *o);
    o->kind = kind;
    o->light = light;
    o->node = node;
    put3(o->rgb, c);
    o->removed = removed;
    b->Y[t->nterms++] = luminance(c);
    t->nodes[node].nterms++;
}

/* The nearest hit along P + s·V as the stepper's TEST sub-steps find it:
 * every object in order, the nearer hit kept. Returns its object or −1. */
static int nearest(const rs_stepper *st, vec3 P, vec3 V, real smin, rs_hit *h)
{
    const rs_scene *s = st->scene;
    int best = -1;
    for (int k = 0; k < s->nobjects; k++) {
        rs_hit g;
        if (rs_object_intersect_from(&s->objects[k], k, P, V, smin, st->formula, &g, NULL) &&
            (best < 0 || g.s < h->s)) {
            best = k;
            *h = g;
            h->object = k;
            h->mat = &s->objects[k].mat;
        }
    }
    return best;
}

/* Light j at the hit sf of ray `node`: its LIGHT sub-step, its shadow ray
 * and its tests, its terms; returns what it adds to the ray's colour c. */
static rs_color light(builder *b, int node, const rs_surface *sf, const rs_hit *h, int k, int j,
                      real w, int depth, int sample, rs_color c)
{
    const rs_stepper *st = b->st;
    const rs_scene *s = st->scene;
    const int phong = (s->effects.on & RS_FX_PHONG) != 0;
    const long long at = b->n++; /* LIGHT */
    rs_light_geom g;
    if (!rs_light_at(&g, sf, &s->lights[j]))
        return c;
    int owner = node, blocked = 0;
    if (s->effects.on & RS_FX_SHADOWS) {
        const vec3 O = rs_ray_origin(sf, g.L);
        owner = add_node(b, RS_RAY_SHADOW, node, depth + 1, sample, O, g.L, w, at);
        int blocker = -1;
        for (int q = 0; q < s->nobjects && blocker < 0; q++)
            if (rs_object_any_hit(&s->objects[q], O, g.L, g.dist, st->formula))
                blocker = q;
        b->n += blocker >= 0 ? blocker + 1 : s->nobjects; /* its TEST sub-steps */
        blocked = blocker >= 0;
        if (owner >= 0) {
            rs_tree_node *o = &b->t->nodes[owner];
            o->light = j;
            o->object = blocker;
            rs_hit bh;
            o->s = (double)g.dist;
            if (blocked && rs_object_intersect_from(&s->objects[blocker], blocker, O, g.L, RS_S_MIN,
                                                    st->formula, &bh, NULL))
                o->s = (double)bh.s;
        }
    }
    const rs_color albedo = rs_fx_albedo(&st->fxc, k, h->point);
    const rs_color diffuse = rs_lambert_term(&g, h->mat, albedo, st->fxc.light[j]);
    add_term(b, owner, RS_TERM_DIFFUSE, j, diffuse, w, blocked);
    if (phong) {
        /* the specular part of rs_phong_term, by its own formula */
        const real spec = g.NH > 0 ? h->mat->specular * (real)pow((double)g.NH, (double)h->mat->shininess) : 0;
        add_term(b, owner, RS_TERM_SPECULAR, j, rs_rgb_scale(st->fxc.light[j], spec), w, blocked);
    }
    if (blocked)
        return c;
    return rs_rgb_add(c, phong ? rs_phong_term(&g, h->mat, albedo, st->fxc.light[j]) : diffuse);
}

/*
 * Ray `node` P + s·V (weight w in the pixel) from its TEST sub-steps to its
 * colour, as the stepper follows it: tests, CHOOSE, then at a shaded hit its
 * lights, its mirror ray, its refracted ray and SHADE. Returns its colour.
 */
static rs_color follow(builder *b, int node, vec3 P, vec3 V, int dr, int dt, const rs_media *m,
                       real w, int depth, int sample)
{
    const rs_stepper *st = b->st;
    const rs_scene *s = st->scene;
    const rs_effects *fx = &s->effects;
    rs_hit h;
    memset(&h, 0, sizeof h);
    const int k = nearest(st, P, V, depth == 0 ? RS_S_EYE : RS_S_MIN, &h);
    b->n += s->nobjects + 1; /* TEST each object, CHOOSE */
    rs_tree_node *o = node >= 0 ? &b->t->nodes[node] : NULL;
    if (o) {
        o->object = k;
        o->s = k >= 0 ? (double)h.s : 0;
    }
    rs_color c;
    if (k < 0) {
        c = st->linear ? st->fxc.background : s->background;
        add_term(b, node, RS_TERM_BACKGROUND, -1, c, w, 0);
        return c;
    }
    if (!st->linear) {
        c = rs_object_color_at(&s->objects[k], h.point);
        add_term(b, node, RS_TERM_COLOUR, -1, c, w, 0);
        return c;
    }
    rs_surface sf;
    rs_surface_at(&sf, P, V, &h);
    const rs_color albedo = rs_fx_albedo(&st->fxc, k, h.point);
    const int lit = rs_effects_lit(fx);
    c = lit ? rs_rgb_scale(albedo, fx->ambient) : albedo;
    add_term(b, node, lit ? RS_TERM_AMBIENT : RS_TERM_COLOUR, -1, c, w, 0);
    for (int j = 0; lit && j < s->nlights; j++)
        c = light(b, node, &sf, &h, k, j, w, depth, sample, c);
    if ((fx->on & RS_FX_REFLECTION) && h.mat->reflect > 0 && dr < fx->reflection_depth) {
        const long long at = b->n++; /* REFLECT */
        const vec3 R = rs_reflect(sf.D, sf.N);
        const vec3 O = rs_ray_origin(&sf, R);
        const real wr = w * h.mat->reflect;
        const int child = add_node(b, RS_RAY_REFLECTION, node, depth + 1, sample, O, R, wr, at);
        const rs_color cc = follow(b, child, O, R, dr + 1, dt, m, wr, depth + 1, sample);
        if (child >= 0)
            put3(b->t->nodes[child].rgb, cc);
        c = rs_rgb_add(c, rs_rgb_scale(cc, h.mat->reflect));
    }
    if ((fx->on & RS_FX_REFRACTION) && h.mat->transmit > 0 && dt < fx->refraction_depth) {
        const long long at = b->n++; /* REFRACT */
        vec3 T;
        rs_media mi;
        real n1, n2;
        int tir;
        rs_transmit(&sf, h.mat->ior, m, &T, &mi, &n1, &n2, &tir);
        const vec3 O = rs_ray_origin(&sf, T);
        const real wt = w * h.mat->transmit;
        const int child = add_node(b, RS_RAY_REFRACTION, node, depth + 1, sample, O, T, wt, at);
        if (child >= 0) {
            b->t->nodes[child].tir = tir;
            b->t->nodes[child].n1 = (double)n1;
            b->t->nodes[child].n2 = (double)n2;
        }
        const rs_color cc = follow(b, child, O, T, dr, dt + 1, &mi, wt, depth + 1, sample);
        if (child >= 0)
            put3(b->t->nodes[child].rgb, cc);
        c = rs_rgb_add(c, rs_rgb_scale(cc, h.mat->transmit));
    }
    b->n++; /* SHADE */
    return c;
}

/* The shares: each term's part of the pixel's luminance Y, and as shown,
 * in tenths of a percent, rounded so that those of the terms in the sum add
 * up to exactly 1000 (the largest remainders round up); each ray's, the sum
 * of its subtree's. */
static void shares(builder *b, real Y)
{
    rs_tree *t = b->t;
    long long floors = 0;
    real frac[RS_TREE_TERMS];
    for (int i = 0; i < t->nterms; i++) {
        rs_tree_term *o = &t->terms[i];
        const real p = Y > 0 ? 100 * b->Y[i] / Y : 0;
        /* no share of a black pixel, nor of one whose light is not a number;
         * a removed term's past a billion tenths is shown as that */
        if (!(Y > 0 && isfinite(Y)) || !(p >= 0)) {
            o->share = NAN;
            o->tenths = -1;
            frac[i] = -1;
            continue;
        }
        o->share = (double)p;
        const real q = o->removed ? p * 10 + (real)0.5 : p * 10;
        o->tenths = q < (real)1e9 ? (int)q : 1000000000;
        frac[i] = p * 10 - (real)o->tenths;
        if (!o->removed)
            floors += o->tenths;
    }
    const int shown = Y > 0 && isfinite(Y);
    for (long long left = shown ? 1000 - floors : 0; left > 0; left--) {
        int best = -1;
        for (int i = 0; i < t->nterms; i++)
            if (!t->terms[i].removed && t->terms[i].tenths >= 0 && (best < 0 || frac[i] > frac[best]))
                best = i;
        if (best < 0)
            break;
        t->terms[best].tenths++;
        frac[best] = -1; /* once each */
    }
    for (int i = 0; i < t->nnodes; i++) {
        t->nodes[i].share = shown ? 0 : NAN;
        t->nodes[i].tenths = shown ? 0 : -1;
    }
    for (int i = 0; shown && i < t->nterms; i++) {
        const rs_tree_term *o = &t->terms[i];
        if (o->removed || o->tenths < 0)
            continue;
        for (int n = o->node; n >= 0; n = t->nodes[n].parent) {
            t->nodes[n].share += o->share;
            t->nodes[n].tenths += o->tenths;
        }
    }
}

rs_status rs_tree_build(const rs_stepper *st, int x, int y, vec3 V, rs_tree *t)
{
    memset(t, 0, offsetof(rs_tree, nodes));
    t->x = t->y = -1;
    if (!st || !st->scene || x < 0 || y < 0)
        return RS_OK;
    static _Thread_local builder b; /* large; one build at a time per thread */
    memset(&b, 0, offsetof(builder, Y));
    b.st = st;
    b.t = t;
    t->x = x, t->y = y;
    t->linear = st->linear;
    const int N = st->samples > 0 ? st->samples : 1, n = N * N;
    t->samples = n;
    const real w = n > 1 ? 1 / (real)n : 1;
    const rs_media air = {0, {0}};
    rs_color sum = {0, 0, 0};
    for (int i = 0; i < n; i++) {
        const long long at = b.n++; /* BUILD_V */
        const vec3 Vs = N > 1 ? rs_fx_sample(&st->cam, V, i % N, i / N, N) : V;
        const int node = add_node(&b, RS_RAY_PRIMARY, -1, 0, i, st->cam.d.Po, Vs, w, at);
        const rs_color c = follow(&b, node, st->cam.d.Po, Vs, 0, 0, &air, w, 0, i);
        if (node >= 0)
            put3(t->nodes[node].rgb, c);
        sum = rs_rgb_add(sum, c);
    }
    b.n++; /* WRITE */
    t->steps = b.n;
    /* as finish_ray averages: with one sample the factor is exactly 1 */
    const rs_color avg = n > 1 ? rs_rgb_scale(sum, 1 / (real)n) : sum;
    t->color = st->linear ? rs_color_pack_linear(avg) : rs_color_pack(avg);
    put3(t->value, avg);
    rs_color total = {0, 0, 0};
    for (int i = 0; i < t->nterms; i++)
        if (!t->terms[i].removed) {
            total.r += (real)t->terms[i].rgb[0];
            total.g += (real)t->terms[i].rgb[1];
            total.b += (real)t->terms[i].rgb[2];
        }
    put3(t->sum, total);
    for (int i = 0; i < t->nnodes; i++)
        t->nodes[i].size = 1;
    for (int i = t->nnodes - 1; i >= 0; i--)
        if (t->nodes[i].parent >= 0)
            t->nodes[t->nodes[i].parent].size += t->nodes[i].size;
    const real Y = luminance(avg);
    t->Y = (double)Y;
    const real ch[3] = {avg.r, avg.g, avg.b};
    for (int i = 0; i < 3; i++) {
        const real c = ch[i] > 1 ? 1 : ch[i] > 0 ? ch[i] : 0;
        t->clipped[i] = (double)c;
        t->encoded[i] = (double)(st->linear ? rs_srgb_encode(c) : c);
    }
    const real Yc = Y > 1 ? 1 : Y > 0 ? Y : 0;
    t->Y_encoded = (double)(st->linear ? rs_srgb_encode(Yc) : Yc);
    shares(&b, Y);
    return RS_OK;
}

rs_status rs_tree_current(const rs_stepper *st, rs_tree *t)
{
    int x = -1, y = -1;
    if (st && st->scene)
        rs_stepper_current(st, &x, &y);
    const rs_status r = rs_tree_build(st, x, y, st ? st->V : (vec3){0, 0, 0}, t);
    if (t->x >= 0)
        t->begin = rs_stepper_pixel_begin(st, x, y);
    return r;
}
