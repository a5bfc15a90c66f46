/*
 * prec.c — core: what this precision's build offers the program and the
 * other builds (precision.h): samples of a frame, timed renders and the
 * comparison with this build's reference.
 *
 * Compiled once per precision, like the rest of the core; the Makefile
 * gives each build's symbols its prefix.
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "accuracy.h"
#include "render.h"
#include "scene.h"

/* This thread's CPU time: the render below runs on the calling thread
 * alone, and unlike the wall clock its CPU time does not grow when other
 * programs share the machine. */
static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * (double)t.tv_sec + 1e-6 * (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The full-speed render (rs_render, on one thread), as `raystep render
 * --threads 1` runs it, `reps` times; the median frame's CPU time. */
static int time_render(const char *path, int stepping, int formula, int reps, double *median_ms,
                       double *rays, char *err, size_t errn)
{
    rs_scene s;
    rs_camera c;
    rs_error e;
    if (rs_scene_load(&s, path, &e) != RS_OK) {
        rs_error_format(&e, err, errn);
        return 1;
    }
    rs_reading r = rs_reading_fixed();
    r.stepping = (rs_stepping)stepping;
    rs_image im = {0};
    double *t = reps > 0 ? malloc((size_t)reps * sizeof *t) : NULL;
    int bad = rs_scene_camera(&s, r, &c, &e) != RS_OK;
    if (bad)
        rs_error_format(&e, err, errn);
    else if (!t || rs_image_init(&im, c.d.Tx, c.d.Ty, NULL) != RS_OK) {
        snprintf(err, errn, "out of memory for a %d×%d frame", c.d.Tx, c.d.Ty);
        bad = 1;
    }
    for (int i = 0; !bad && i < reps; i++) {
        rs_ray_counts counts = {0};
        double t0 = now_ms();
        rs_render(&s, &c, (rs_formula)formula, &im, &counts);
        t[i] = now_ms() - t0;
        *rays = (double)counts.primary;
    }
    if (!bad) {
        qsort(t, (size_t)reps, sizeof *t, cmp_double);
        *median_ms = reps % 2 ? t[reps / 2] : (t[reps / 2 - 1] + t[reps / 2]) / 2;
    }
    free(t);
    rs_image_free(&im);
    rs_scene_free(&s);
    return bad;
}

const rs_prec_build rs_prec_this = {
    .name = RS_REAL_NAME,
    .samples = rs_accuracy_samples_cancel,
    .time = time_render,
    .pixels = rs_accuracy_pixels,
    .compare = rs_accuracy_compare_cancel,
    .errors = rs_accuracy_errors,
};
