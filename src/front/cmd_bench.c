/*
 * cmd_bench.c — front: `raystep bench SCENE [--frames N] [--threads N] [--json]
 * [--screen TxxTy] [reading options]`: what the full-speed render loop costs.
 *
 * The scene is loaded once, in the precision --precision names; one frame
 * warms the caches, then every one of N frames (50 by default) is timed on
 * its own around the render alone (the door's shot_render),
 * so parsing, the camera and writing a file are not in the figure. Reported:
 * the median and the least frame time, and millions of rays a second by ray
 * kind (the rays one frame casts over the median time). Without --threads it
 * runs on every core and then on one thread, so the two can be compared in
 * one run. For a flat scene without a hierarchy the lecture's loop asks
 * every primary ray about every sphere: those ray–sphere questions a second
 * are shown (primary rays × spheres over the median time), each answered
 * by the engine, most of them without a test (docs/performance.md).
 * A command line with --accuracy is the other bench, every precision against
 * quad (cmd_bench_accuracy.c).
 */
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "app/app_opts.h" /* rs_app_int, rs_app_pair */
#include "commands.h"
#include "core/door.h"
#include "core/options.h"

/* What the command line asks for. */
typedef struct bench_args {
    rs_options o;
    const char *scene;
    int frames;     /* timed frames */
    int threads;    /* 0: all cores, then one thread */
    int json;
    int Tx, Ty;     /* --screen: 0 keeps the scene's */
} bench_args;

/* The figures of one run of frames. */
typedef struct bench_run {
    int threads;
    double median_ms, min_ms;
    rs_ray_counts rays; /* one frame's */
} bench_run;

static int parse_args(int argc, char **argv, bench_args *a)
{
    rs_error msg;
    for (int i = 0; i < argc;) {
        const char *arg = argv[i];
        rs_option_arg t = rs_options_read_arg(&a->o, argc, argv, &i, &msg);
        if (t == RS_OPTION_READ)
            continue;
        if (t == RS_OPTION_BAD) {
            rs_report_error(&msg);
            return 0;
        }
        const int has_value = i + 1 < argc;
        if (strcmp(arg, "--json") == 0) {
            a->json = 1;
        } else if (strcmp(arg, "--frames") == 0) {
            char *end;
            const long n = has_value ? strtol(argv[i + 1], &end, 10) : 0;
            if (!has_value || *end != '\0' || n < 1 || n > 100000) {
                rs_report("bench: --frames needs a whole number of frames, 1..100000");
                return 0;
            }
            a->frames = (int)n;
            i++;
        } else if (strcmp(arg, "--threads") == 0) {
            if (!has_value || !rs_threads_parse(argv[i + 1], &a->threads)) {
                rs_report("bench: --threads needs a whole number of threads, 1..%d", RS_THREADS_MAX);
                return 0;
            }
            i++;
        } else if (strcmp(arg, "--screen") == 0) {
            if (!has_value || !rs_app_pair(argv[i + 1], 1, RS_SCREEN_MAX, &a->Tx, &a->Ty)) {
                rs_report("bench: --screen needs TxxTy, each 1..%d (for example 1920x1080)",
                          RS_SCREEN_MAX);
                return 0;
            }
            i++;
        } else if (arg[0] == '-' && arg[1] != '\0') {
            rs_report("bench: unknown option '%s' (see raystep --help)", arg);
            return 0;
        } else if (a->scene) {
            rs_report("bench: one scene at a time ('%s' and '%s')", a->scene, arg);
            return 0;
        } else {
            a->scene = arg;
        }
        i++;
    }
    if (!a->scene) {
        rs_report("bench: no scene given (usage: raystep bench SCENE [--frames N] [--threads N] [--json])");
        return 0;
    }
    return 1;
}

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec / 1e6;
}

static int by_value(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The scene being timed, and the precision's door it is rendered through. */
typedef struct bench_shot {
    const rs_door *door;
    rs_shot *shot;
    const rs_shot_info *info;
} bench_shot;

/* Times `frames` frames on `threads` threads after one untimed frame. */
static rs_status run(const bench_shot *b, rs_formula f, int frames, int threads, bench_run *r)
{
    double *t = malloc((size_t)frames * sizeof *t);
    if (!t)
        return RS_ERR_NOMEM;
    r->threads = threads;
    r->rays = (rs_ray_counts){0, 0, 0, 0};
    rs_status st = b->door->shot_render(b->shot, f, threads, &r->rays);
    for (int i = 0; i < frames && st == RS_OK; i++) {
        const double t0 = now_ms();
        st = b->door->shot_render(b->shot, f, threads, NULL);
        t[i] = now_ms() - t0;
    }
    if (st == RS_OK) {
        qsort(t, (size_t)frames, sizeof *t, by_value);
        r->median_ms = frames % 2 ? t[frames / 2] : (t[frames / 2 - 1] + t[frames / 2]) / 2;
        r->min_ms = t[0];
    }
    free(t);
    return st;
}

static unsigned long long all_rays(const rs_ray_counts *n)
{
    return n->primary + n->shadow + n->reflection + n->refraction;
}

/* Millions of rays a second: n rays a frame over the median frame. */
static double mrays(unsigned long long n, const bench_run *r)
{
    return r->median_ms > 0 ? (double)n / (r->median_ms * 1e3) : 0;
}

/* The lecture's ray–sphere questions a second, primary rays × spheres, for
 * a flat scene without a hierarchy (where that is what its loop asks), or
 * 0 when the count would be a guess. */
static double sphere_tests(const rs_shot_info *s, const bench_run *r)
{
    if (s->lecture_spheres == 0 || r->median_ms <= 0)
        return 0;
    return (double)r->rays.primary * (double)s->lecture_spheres / (r->median_ms * 1e-3);
}

/* The vector width the render's filter runs at on this CPU (RS_CLONES). */
static const char *vector_isa(void)
{
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(RS_NO_CLONES)
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f"))
        return "avx512f";
    if (__builtin_cpu_supports("avx2"))
        return "avx2";
    return "sse2";
#else
    return "default";
#endif
}

static json_t *run_json(const rs_shot_info *s, const bench_run *r)
{
    json_t *j = json_pack("{s:i,s:f,s:f,s:f,s:{s:f,s:f,s:f,s:f},s:{s:I,s:I,s:I,s:I}}", "threads",
                          r->threads, "median_ms", r->median_ms, "min_ms", r->min_ms, "mrays_per_s",
                          mrays(all_rays(&r->rays), r), "mrays_per_s_by_kind", "primary",
                          mrays(r->rays.primary, r), "shadow", mrays(r->rays.shadow, r), "reflection",
                          mrays(r->rays.reflection, r), "refraction", mrays(r->rays.refraction, r),
                          "rays_per_frame", "primary", (json_int_t)r->rays.primary, "shadow",
                          (json_int_t)r->rays.shadow, "reflection", (json_int_t)r->rays.reflection,
                          "refraction", (json_int_t)r->rays.refraction);
    const double st = sphere_tests(s, r);
    if (j && st > 0)
        json_object_set_new(j, "ray_sphere_tests_per_s", json_real(st));
    return j;
}

/* One JSON object: the scene, the frames, the main run's figures at the top
 * level and, when both were run, the one-thread run under "one_thread". */
static int print_json(const bench_args *a, const bench_shot *b, const bench_run *runs, int nruns)
{
    const rs_shot_info *s = b->info;
    json_t *j = run_json(s, &runs[0]);
    if (!j)
        return 0;
    json_object_set_new(j, "scene", json_string(a->scene));
    json_object_set_new(j, "Tx", json_integer(s->Tx));
    json_object_set_new(j, "Ty", json_integer(s->Ty));
    json_object_set_new(j, "objects", json_integer(s->nobjects));
    json_object_set_new(j, "bvh_nodes", json_integer(s->bvh_nodes));
    json_object_set_new(j, "frames", json_integer(a->frames));
    json_object_set_new(j, "real", json_string(b->door->name));
    json_object_set_new(j, "vector", json_string(vector_isa()));
    if (nruns > 1)
        json_object_set_new(j, "one_thread", run_json(s, &runs[1]));
    const int rc = json_dumpf(j, stdout, JSON_COMPACT | JSON_PRESERVE_ORDER);
    json_decref(j);
    return rc == 0 && fputc('\n', stdout) != EOF && fflush(stdout) == 0;
}

/* The figures as text; returns 0 if standard output could not take them. */
static int print_text(const bench_args *a, const bench_shot *b, const bench_run *runs, int nruns)
{
    const rs_shot_info *s = b->info;
    printf("bench: %s, %d×%d, %d objects (%d BVH nodes), %s, %s vectors, %d frames\n", a->scene,
           s->Tx, s->Ty, s->nobjects, s->bvh_nodes, b->door->name, vector_isa(), a->frames);
    for (int i = 0; i < nruns; i++) {
        const bench_run *r = &runs[i];
        printf("  %3d thread%s  median %9.3f ms  min %9.3f ms  %8.2f Mrays/s "
               "(primary %.2f, shadow %.2f, reflection %.2f, refraction %.2f)",
               r->threads, r->threads == 1 ? " " : "s", r->median_ms, r->min_ms,
               mrays(all_rays(&r->rays), r), mrays(r->rays.primary, r), mrays(r->rays.shadow, r),
               mrays(r->rays.reflection, r), mrays(r->rays.refraction, r));
        const double st = sphere_tests(s, r);
        if (st > 0)
            printf("  %.2f G ray-sphere questions/s", st / 1e9);
        putchar('\n');
    }
    if (nruns > 1 && runs[0].median_ms > 0)
        printf("  speed-up on %d threads: %.2f\n", runs[0].threads, runs[1].median_ms / runs[0].median_ms);
    return fflush(stdout) == 0 && !ferror(stdout);
}

int rs_cmd_bench(int argc, char **argv)
{
    for (int i = 0; i < argc; i++)
        if (strcmp(argv[i], "--accuracy") == 0)
            return rs_cmd_bench_accuracy(argc, argv);
    bench_args a = {.o = rs_options_default(), .frames = 50};
    if (!parse_args(argc, argv, &a))
        return RS_EXIT_INPUT;
    bench_shot b = {rs_door_for(&a.o), NULL, NULL};
    if (!b.door)
        return RS_EXIT_INPUT;
    rs_error e;
    const rs_core_source src = {a.scene, NULL, 0, NULL};
    if (!(b.shot = b.door->shot_open(&src, &e))) {
        rs_report_scene_error(&e, a.scene);
        return RS_EXIT_INPUT;
    }
    b.info = b.door->shot_info(b.shot);
    if (b.door->shot_camera(b.shot, a.o.reading, a.Tx, a.Ty, &e) != RS_OK) {
        rs_report_scene_error(&e, a.scene);
        b.door->shot_close(b.shot);
        return RS_EXIT_INPUT;
    }
    int status = RS_EXIT_OK;
    bench_run runs[2];
    int nruns = 0;
    if (b.door->shot_frame(b.shot, &e) != RS_OK) {
        rs_report_error(&e);
        b.door->shot_close(b.shot);
        return RS_EXIT_IO;
    }
    const int first = a.threads > 0 ? a.threads : rs_cores();
    if (run(&b, a.o.formula, a.frames, first, &runs[nruns++]) != RS_OK ||
        (a.threads == 0 && run(&b, a.o.formula, a.frames, 1, &runs[nruns++]) != RS_OK)) {
        rs_report("bench: out of memory for the frames of %s", a.scene);
        status = RS_EXIT_IO;
    } else if (!(a.json ? print_json(&a, &b, runs, nruns) : print_text(&a, &b, runs, nruns))) {
        rs_report("bench: cannot write the figures to standard output");
        status = RS_EXIT_IO;
    }
    b.door->shot_close(b.shot);
    return status;
}
