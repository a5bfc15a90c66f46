/*
 * accuracy.c — core: frames as samples and their error (see accuracy.h).
 *
 * The samples come from the same walk (rs_walk) and the same nearest-hit
 * search (rs_scene_nearest) as the full-speed render, so they are the numbers
 * the picture is made of.
 */
#include "accuracy.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"
#include "render.h"
#include "scene.h"

int rs_prec_current(void) { return rs_precision_lookup(RS_REAL_NAME); }

/* Loads the scene and builds its camera for the reading with the slips
 * `errata` and `stepping`. */
static int load(const char *path, unsigned errata, int stepping, rs_scene *s, rs_camera *c,
                char *err, size_t errn)
{
    rs_error e;
    if (rs_scene_load(s, path, &e) != RS_OK) {
        rs_error_format(&e, err, errn);
        return 1;
    }
    rs_reading r = rs_reading_fixed();
    r.errata = errata;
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
    if (load(path, 0, RS_STEPPING_DIRECT, &s, &c, err, errn))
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

/* The frame into out; 1 if cancel stopped it (asked at each row's start). */
static int render(const rs_scene *s, const rs_camera *c, rs_formula f, rs_sample *out,
                  const rs_cancel *cancel)
{
    rs_walk w;
    for (rs_walk_begin(&w, c); w.y < c->d.Ty; rs_walk_next(&w)) {
        if (w.x == 0 && rs_cancel_asked(cancel))
            return 1;
        rs_hit hit;
        rs_sample *o = &out[(size_t)w.y * (size_t)c->d.Tx + (size_t)w.x];
        o->object = rs_scene_nearest(s, c->d.Po, w.V, RS_S_EYE, f, &hit);
        vec3 X = o->object >= 0 ? hit.point : v3(0, 0, 0);
        split(w.V.x, o->V[0]);
        split(w.V.y, o->V[1]);
        split(w.V.z, o->V[2]);
        split(X.x, o->X[0]);
        split(X.y, o->X[1]);
        split(X.z, o->X[2]);
    }
    return 0;
}

/* The message of a measurement the host stopped. */
static int stopped(const char *path, char *err, size_t errn)
{
    snprintf(err, errn, "%s: stopped before the frame was measured", path);
    return 1;
}

int rs_accuracy_samples(const char *path, unsigned errata, int stepping, int formula,
                        rs_sample *out, size_t n, char *err, size_t errn)
{
    return rs_accuracy_samples_cancel(path, errata, stepping, formula, out, n, NULL, err, errn);
}

int rs_accuracy_samples_cancel(const char *path, unsigned errata, int stepping, int formula,
                               rs_sample *out, size_t n, const rs_cancel *cancel, char *err,
                               size_t errn)
{
    rs_scene s;
    rs_camera c;
    if (load(path, errata, stepping, &s, &c, err, errn))
        return 1;
    int bad = n != (size_t)c.d.Tx * (size_t)c.d.Ty;
    if (bad)
        snprintf(err, errn, "%s: %d×%d pixels, not %zu", path, c.d.Tx, c.d.Ty, n);
    else if (render(&s, &c, (rs_formula)formula, out, cancel))
        bad = stopped(path, err, errn);
    rs_scene_free(&s);
    return bad;
}

/* rs_accuracy_errors, with cancel asked at each row's start. */
static int errors(const char *path, unsigned errata, const rs_sample *got, size_t n,
                  rs_pixel_error *out, const rs_cancel *cancel, char *err, size_t errn)
{
    rs_scene s;
    rs_camera c;
    if (load(path, errata, RS_STEPPING_DIRECT, &s, &c, err, errn))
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
    rs_walk w;
    for (rs_walk_begin(&w, &c); w.y < c.d.Ty; rs_walk_next(&w)) {
        if (w.x == 0 && rs_cancel_asked(cancel)) {
            rs_scene_free(&s);
            return stopped(path, err, errn);
        }
        size_t i = (size_t)w.y * (size_t)c.d.Tx + (size_t)w.x;
        rs_hit hit;
        int k = rs_scene_nearest(&s, c.d.Po, w.V, RS_S_EYE, RS_FORMULA_STABLE, &hit);
        const rs_sample *g = &got[i];
        rs_pixel_error *o = &out[i];
        o->ray_px = (double)(v3_len(v3_sub(v3(join(g->V[0]), join(g->V[1]), join(g->V[2])), w.V)) / px);
        o->hit_rel = 0;
        o->state = g->object != k ? RS_PIXEL_DIFFERS : k >= 0 ? RS_PIXEL_HIT : RS_PIXEL_MISS;
        if (o->state == RS_PIXEL_HIT)
            o->hit_rel = (double)(v3_len(v3_sub(v3(join(g->X[0]), join(g->X[1]), join(g->X[2])),
                                                hit.point)) /
                                  size);
    }
    rs_scene_free(&s);
    return 0;
}

int rs_accuracy_errors(const char *path, unsigned errata, const rs_sample *got, size_t n,
                       rs_pixel_error *out, char *err, size_t errn)
{
    return errors(path, errata, got, n, out, NULL, err, errn);
}

int rs_accuracy_compare(const char *path, const rs_sample *got, size_t n, rs_sample_error *out,
                        char *err, size_t errn)
{
    return rs_accuracy_compare_cancel(path, got, n, out, NULL, err, errn);
}

int rs_accuracy_compare_cancel(const char *path, const rs_sample *got, size_t n,
                               rs_sample_error *out, const rs_cancel *cancel, char *err,
                               size_t errn)
{
    rs_pixel_error *e = n ? malloc(n * sizeof *e) : NULL;
    if (!e) {
        snprintf(err, errn, "%s: out of memory for %zu pixels", path, n);
        return 1;
    }
    if (errors(path, 0, got, n, e, cancel, err, errn)) {
        free(e);
        return 1;
    }
    double ray_max = 0, ray_sum = 0, hit_max = 0;
    long long differ = 0;
    for (size_t i = 0; i < n; i++) {
        ray_sum += e[i].ray_px;
        ray_max = e[i].ray_px > ray_max ? e[i].ray_px : ray_max;
        hit_max = e[i].hit_rel > hit_max ? e[i].hit_rel : hit_max;
        differ += e[i].state == RS_PIXEL_DIFFERS;
    }
    out->ray_max_px = ray_max;
    out->ray_mean_px = ray_sum / (double)n;
    out->hit_max_rel = hit_max;
    out->pixels_differ = differ;
    free(e);
    return 0;
}

/* v with every digit, into a field of rs_pixel_numbers. */
static void digits(real v, char out[RS_PIXEL_DIGITS])
{
    rs_num_format(v, RS_NUM_FULL, out, RS_PIXEL_DIGITS);
}

int rs_accuracy_pixel(const struct rs_scene *s, const struct rs_camera *c, int formula, int x,
                         int y, rs_pixel_numbers *out, char *err, size_t errn)
{
    if (x < 0 || y < 0 || x >= c->d.Tx || y >= c->d.Ty) {
        snprintf(err, errn, "%s: no pixel (%d, %d) on a %d×%d screen", s->file, x, y, c->d.Tx,
                 c->d.Ty);
        return 1;
    }
    rs_walk w;
    for (rs_walk_begin(&w, c); w.y < y || (w.y == y && w.x < x); rs_walk_next(&w))
        ;
    rs_hit hit;
    memset(out, 0, sizeof *out);
    out->object = rs_scene_nearest(s, c->d.Po, w.V, RS_S_EYE, (rs_formula)formula, &hit);
    digits(w.V.x, out->V[0]);
    digits(w.V.y, out->V[1]);
    digits(w.V.z, out->V[2]);
    if (out->object >= 0) {
        digits(hit.s, out->s);
        digits(hit.point.x, out->X[0]);
        digits(hit.point.y, out->X[1]);
        digits(hit.point.z, out->X[2]);
    }
    return 0;
}
