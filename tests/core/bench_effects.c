/*
 * bench_effects.c — what each set of effects costs: one scene's frame under
 * every set, as a ratio to the flat frame, and the flat frame with lights
 * against the scan loop as it was before effects existed (a copy of that loop
 * below), both in this one run. Prints times and ratios; asserts nothing.
 *
 * Usage: bench_effects SCENE [REPEATS]   (the scene's own effects line is replaced)
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "core/render.h"

/* CPU time of this process: on a shared machine, time spent descheduled
 * would otherwise land on whichever frame was running. */
static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The dispatcher and the nearest-hit search as they were before effects:
 * no hit record of object and material. Out of line and not specialised, as
 * the real ones are (object.c, render.c), so that the comparison is call for
 * call. */
#if defined(__GNUC__) && !defined(__clang__)
#define OUT_OF_LINE __attribute__((noinline, noclone))
#elif defined(__GNUC__)
#define OUT_OF_LINE __attribute__((noinline))
#else
#define OUT_OF_LINE
#endif
OUT_OF_LINE static int intersect_before(const rs_object *o, int k, vec3 P, vec3 V, rs_formula f,
                                        rs_hit *hit, rs_trace_object *tr)
{
    const rs_kind_info *info = rs_kinds[o->kind];
    if (tr)
        rs_trace_begin(tr, k, info->name, NULL, info->equation, NULL);
    return info->intersect(o, P, V, RS_S_EYE, f, hit, tr);
}

OUT_OF_LINE static int nearest_before(const rs_scene *s, vec3 P, vec3 V, rs_formula f, rs_hit *hit)
{
    int best = -1;
    rs_hit h;
    for (int k = 0; k < s->nobjects; k++)
        if (intersect_before(&s->objects[k], k, P, V, f, &h, NULL) && (best < 0 || h.s < hit->s)) {
            best = k;
            *hit = h;
        }
    return best;
}

/* The lecture's loop before effects (direct stepping): the nearest hit's
 * flat colour, nothing else. */
static void render_before(const rs_scene *s, const rs_camera *c, rs_image *im)
{
    const uint32_t background = rs_color_pack(s->background);
    for (int y = 0; y < c->d.Ty; y++)
        for (int x = 0; x < c->d.Tx; x++) {
            const vec3 V = rs_camera_ray(c, x, y);
            rs_hit hit;
            const int best = nearest_before(s, c->d.Po, V, RS_FORMULA_STABLE, &hit);
            im->px[(size_t)y * (size_t)c->d.Tx + (size_t)x] =
                best >= 0 ? rs_color_pack(s->objects[best].color) : background;
        }
}

/* Best of reps frames, in ms; before != 0 times render_before instead. */
static double frame_ms(const rs_scene *s, const rs_camera *c, rs_image *im, int reps, int before,
                       rs_ray_counts *n)
{
    double best = 1e30;
    for (int i = 0; i < reps; i++) {
        rs_ray_counts cnt = {0, 0, 0, 0};
        const double t0 = now();
        if (before)
            render_before(s, c, im);
        else
            rs_render(s, c, RS_FORMULA_STABLE, im, &cnt);
        const double t = now() - t0;
        best = t < best ? t : best;
        *n = cnt;
    }
    return best * 1e3;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s SCENE [REPEATS]\n", argv[0]);
        return 2;
    }
    const int reps = argc > 2 ? atoi(argv[2]) : 15;
    rs_scene s;
    rs_error e;
    rs_camera c;
    rs_image im;
    char msg[800];
    if (rs_scene_load(&s, argv[1], &e) != RS_OK || rs_scene_camera(&s, rs_reading_fixed(), &c, &e) != RS_OK ||
        rs_image_init(&im, c.d.Tx, c.d.Ty, &e) != RS_OK) {
        rs_error_format(&e, msg, sizeof msg);
        fprintf(stderr, "%s\n", msg);
        return 2;
    }
    static const struct {
        const char *words;
        rs_effects fx;
    } sets[] = {
        {"(none: flat)", {0, 0, 0, 1, 0.1}},
        {"antialias 2", {0, 0, 0, 2, 0.1}},
        {"lambert", {RS_FX_LAMBERT, 0, 0, 1, 0.1}},
        {"lambert shadows", {RS_FX_LAMBERT | RS_FX_SHADOWS, 0, 0, 1, 0.1}},
        {"phong", {RS_FX_PHONG, 0, 0, 1, 0.1}},
        {"phong shadows", {RS_FX_PHONG | RS_FX_SHADOWS, 0, 0, 1, 0.1}},
        {"phong shadows reflection 3", {RS_FX_PHONG | RS_FX_SHADOWS | RS_FX_REFLECTION, 3, 0, 1, 0.1}},
        {"phong shadows refraction 4", {RS_FX_PHONG | RS_FX_SHADOWS | RS_FX_REFRACTION, 0, 4, 1, 0.1}},
        {"phong shadows reflection 3 refraction 4 antialias 2",
         {RS_FX_PHONG | RS_FX_SHADOWS | RS_FX_REFLECTION | RS_FX_REFRACTION, 3, 4, 2, 0.1}},
    };
    rs_ray_counts n;
    printf("effects bench: %s, %d×%d, %d objects, %d lights, %s, best of %d\n", argv[1], c.d.Tx,
           c.d.Ty, s.nobjects, s.nlights, RS_REAL_NAME, reps);
    s.effects = sets[0].fx;
    /* interleaved, so that a busy moment weighs on both alike */
    double before = 1e30, flat = 1e30;
    for (int i = 0; i < reps; i++) {
        /* and in turns first, so that neither always finds the caches warm */
        double a, b;
        if (i % 2) {
            b = frame_ms(&s, &c, &im, 1, 1, &n);
            a = frame_ms(&s, &c, &im, 1, 0, &n);
        } else {
            a = frame_ms(&s, &c, &im, 1, 0, &n);
            b = frame_ms(&s, &c, &im, 1, 1, &n);
        }
        before = b < before ? b : before;
        flat = a < flat ? a : flat;
    }
    printf("  flat with lights: the loop before effects %8.3f ms, now %8.3f ms  (%.2f)\n", before,
           flat, flat / before);
    printf("  %-52s %9s  %5s  %s\n", "effects", "ms", "ratio", "rays: primary shadow reflection refraction");
    for (size_t i = 0; i < sizeof sets / sizeof sets[0]; i++) {
        s.effects = sets[i].fx;
        const double t = frame_ms(&s, &c, &im, reps, 0, &n);
        printf("  %-52s %9.3f  %5.2f  %llu %llu %llu %llu\n", sets[i].words, t, t / flat, n.primary,
               n.shadow, n.reflection, n.refraction);
    }
    rs_image_free(&im);
    rs_scene_free(&s);
    return 0;
}
