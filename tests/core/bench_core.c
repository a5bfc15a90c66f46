/*
 * bench_core.c — what the scan loop costs: the full-speed render against the
 * stepper driven sub-step by sub-step, direct against incremental stepping,
 * stable against naive formulas. Prints times and ratios; asserts nothing.
 *
 * Usage: bench_core SCENE [REPEATS]
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "core/render.h"
#include "core/stepper.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Best of `reps` runs, in milliseconds: the least disturbed one. */
static double time_render(const rs_scene *s, rs_reading r, rs_formula f, int reps)
{
    rs_camera c;
    rs_image im;
    rs_error e;
    if (rs_scene_camera(s, r, &c, &e) != RS_OK || rs_image_init(&im, c.d.Tx, c.d.Ty, &e) != RS_OK)
        return -1;
    double best = 1e30;
    for (int i = 0; i < reps; i++) {
        double t0 = now();
        rs_render(s, &c, f, &im, NULL);
        double t = now() - t0;
        best = t < best ? t : best;
    }
    rs_image_free(&im);
    return best * 1e3;
}

static double time_stepper(const rs_scene *s, rs_reading r, int reps)
{
    rs_stepper st;
    rs_error e;
    if (rs_stepper_init(&st, s, r, RS_FORMULA_STABLE, &e) != RS_OK)
        return -1;
    double best = 1e30;
    for (int i = 0; i < reps; i++) {
        rs_stepper_seek(&st, 0);
        double t0 = now();
        while (rs_stepper_step(&st))
            ;
        double t = now() - t0;
        best = t < best ? t : best;
    }
    rs_stepper_free(&st);
    return best * 1e3;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s SCENE [REPEATS]\n", argv[0]);
        return 2;
    }
    int reps = argc > 2 ? atoi(argv[2]) : 5;
    rs_scene s;
    rs_error e;
    char msg[800];
    if (rs_scene_load(&s, argv[1], &e) != RS_OK) {
        rs_error_format(&e, msg, sizeof msg);
        fprintf(stderr, "%s\n", msg);
        return 2;
    }
    rs_reading direct = rs_reading_fixed(), incr = {0, RS_STEPPING_INCREMENTAL};
    double base = time_render(&s, direct, RS_FORMULA_STABLE, reps);
    double inc = time_render(&s, incr, RS_FORMULA_STABLE, reps);
    double naive = time_render(&s, direct, RS_FORMULA_NAIVE, reps);
    double step = time_stepper(&s, direct, reps);
    double step_back = 0;
    {
        /* Stepping back one pixel from the frame's end, the costliest seek. */
        rs_stepper st;
        if (rs_stepper_init(&st, &s, direct, RS_FORMULA_STABLE, &e) == RS_OK) {
            rs_stepper_seek(&st, st.total);
            double t0 = now();
            rs_stepper_seek(&st, rs_stepper_target(&st, RS_SIZE_PIXEL, -1));
            step_back = (now() - t0) * 1e3;
            rs_stepper_free(&st);
        }
    }
    printf("core bench: %s, %d×%d, %d objects, %s, best of %d\n", argv[1], s.camera.Tx,
           s.camera.Ty, s.nobjects, RS_REAL_NAME, reps);
    printf("  render, direct, stable        %9.3f ms  (1.00)\n", base);
    printf("  render, incremental, stable   %9.3f ms  (%.2f)\n", inc, inc / base);
    printf("  render, direct, naive         %9.3f ms  (%.2f)\n", naive, naive / base);
    printf("  stepper, every sub-step, traced %7.3f ms  (%.2f)\n", step, step / base);
    printf("  step back one pixel from the end %6.3f ms\n", step_back);
    rs_scene_free(&s);
    return 0;
}
