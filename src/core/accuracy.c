/*
 * accuracy.c — core: frames as samples and their error (see accuracy.h).
 *
 * Layer: core (C11 + libm). Depends on accuracy.h, scene.h, render.h. The
 * samples come from the same walk (rs_walk) and the same nearest-hit search
 * (rs_scene_nearest) as the full-speed render, so they are the numbers the
 * picture is made of.
 */
#include "accuracy.h"

#include <stdio.h>

#include "render.h"
#include "scene.h"

/* Loads the scene and builds its camera for the reading with `stepping`. */
static int load(const char *path, int stepping, rs_scene *s, rs_camera *c, char *err, size_t errn)
{
    rs_error e;
    if (rs_scene_load(s, path, &e) != RS_OK) {
        rs_error_format(&e, err, errn);
        return 1;
    }
    rs_reading r = rs_reading_fixed();
    r.stepping = (rs_stepping)stepping;
    if (rs_scene_camera(s, r, c, &e) != RS_OK) {
        rs_error_format(&e, err, errn);
        rs_scene_free(s);
        return 1;
    }
    return 0;
}

size_t rs_accuracy_pixels(const char *path, char *err, size_t errn)
{
    rs_scene s;
    rs_camera c;
    if (load(path, RS_STEPPING_DIRECT, &s, &c, err, errn))
        return 0;
    rs_scene_free(&s);
    return (size_t)c.d.Tx * (size_t)c.d.Ty;
}

/* x as hi + lo, both long double, exactly. */
static void split(real x, long double out[2])
{
    out[0] = (long double)x;
    out[1] = (long double)(x - (real)out[0]);
}

static real join(const long double in[2]) { return (real)in[0] + (real)in[1]; }

static void render(const rs_scene *s, const rs_camera *c, rs_formula f, rs_sample *out)
{
    rs_walk w;
    for (rs_walk_begin(&w, c); w.y < c->d.Ty; rs_walk_next(&w)) {
        rs_hit hit;
        rs_sample *o = &out[(size_t)w.y * (size_t)c->d.Tx + (size_t)w.x];
        o->object = rs_scene_nearest(s, c->d.Po, w.V, f, &hit);
        vec3 X = o->object >= 0 ? hit.point : v3(0, 0, 0);
        split(w.V.x, o->V[0]);
        split(w.V.y, o->V[1]);
        split(w.V.z, o->V[2]);
        split(X.x, o->X[0]);
        split(X.y, o->X[1]);
        split(X.z, o->X[2]);
    }
}

int rs_accuracy_samples(const char *path, int stepping, int formula, rs_sample *out, size_t n,
                        char *err, size_t errn)
{
    rs_scene s;
    rs_camera c;
    if (load(path, stepping, &s, &c, err, errn))
        return 1;
    int bad = n != (size_t)c.d.Tx * (size_t)c.d.Ty;
    if (bad)
        snprintf(err, errn, "%s: %d×%d pixels, not %zu", path, c.d.Tx, c.d.Ty, n);
    else
        render(&s, &c, (rs_formula)formula, out);
    rs_scene_free(&s);
    return bad;
}

int rs_accuracy_compare(const char *path, const rs_sample *got, size_t n, rs_sample_error *out,
                        char *err, size_t errn)
{
    rs_scene s;
    rs_camera c;
    if (load(path, RS_STEPPING_DIRECT, &s, &c, err, errn))
        return 1;
    if (n != (size_t)c.d.Tx * (size_t)c.d.Ty) {
        snprintf(err, errn, "%s: %d×%d pixels, not %zu", path, c.d.Tx, c.d.Ty, n);
        rs_scene_free(&s);
        return 1;
    }
    /* The reference is walked here, in real, pixel by pixel, and the
     * samples are read into real: exact for every narrower type, so in the
     * quad build nothing of the reference is rounded to long double. */
    const real px = v3_len(c.DXTF), size = v3_len(c.VV);
    real ray_max = 0, ray_sum = 0, hit_max = 0;
    long long differ = 0;
    rs_walk w;
    for (rs_walk_begin(&w, &c); w.y < c.d.Ty; rs_walk_next(&w)) {
        size_t i = (size_t)w.y * (size_t)c.d.Tx + (size_t)w.x;
        rs_hit hit;
        int k = rs_scene_nearest(&s, c.d.Po, w.V, RS_FORMULA_STABLE, &hit);
        const rs_sample *g = &got[i];
        real dV = v3_len(v3_sub(v3(join(g->V[0]), join(g->V[1]), join(g->V[2])), w.V)) / px;
        ray_sum += dV;
        ray_max = dV > ray_max ? dV : ray_max;
        if (got[i].object != k) {
            differ++;
        } else if (k >= 0) {
            real dX = v3_len(v3_sub(v3(join(g->X[0]), join(g->X[1]), join(g->X[2])), hit.point)) / size;
            hit_max = dX > hit_max ? dX : hit_max;
        }
    }
    out->ray_max_px = (double)ray_max;
    out->ray_mean_px = (double)(ray_sum / (real)n);
    out->hit_max_rel = (double)hit_max;
    out->pixels_differ = differ;
    rs_scene_free(&s);
    return 0;
}
