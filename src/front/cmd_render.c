/*
 * cmd_render.c — front: `raystep render SCENE -o OUT.png [reading options]`.
 *
 * The whole frame at full speed (rs_render_with on every core unless
 * --threads says otherwise; no stepping, no trace), written
 * as a PNG that is either complete or absent, never over the scene itself
 * and over a read-only file only with --force. With --stats, one JSON object
 * on standard output: the rays cast by kind and the render time.
 */
#include <jansson.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "commands.h"
#include "core/image.h"
#include "core/render.h"
#include "core/scene.h"
#include "draw/file.h"
#include "draw/png.h"
#include "core/options.h"

/* Reads the command line into *o, *scene, *out and the flags. Returns 1,
 * or prints the problem and returns 0. */
static int parse_args(int argc, char **argv, rs_options *o, const char **scene, const char **out,
                      int *stats, int *force, int *threads)
{
    rs_error msg;
    for (int i = 0; i < argc;) {
        const char *arg = argv[i];
        rs_option_arg t = rs_options_read_arg(o, argc, argv, &i, &msg);
        if (t == RS_OPTION_READ)
            continue;
        if (t == RS_OPTION_BAD) {
            rs_report_error(&msg);
            return 0;
        }
        if (strcmp(arg, "-o") == 0 || strcmp(arg, "--output") == 0) {
            if (i + 1 >= argc) {
                rs_report("render: %s: missing file name (use -o OUT.png)", arg);
                return 0;
            }
            *out = argv[i + 1];
            i += 2;
            continue;
        }
        if (strcmp(arg, "--threads") == 0) {
            if (i + 1 >= argc || !rs_threads_parse(argv[i + 1], threads)) {
                rs_report("render: --threads needs a whole number of threads, 1..%d", RS_THREADS_MAX);
                return 0;
            }
            i += 2;
            continue;
        }
        if (strcmp(arg, "--stats") == 0) {
            *stats = 1;
        } else if (strcmp(arg, "--force") == 0) {
            *force = 1;
        } else if (strncmp(arg, "--output=", 9) == 0) {
            *out = arg + 9;
        } else if (arg[0] == '-' && arg[1] != '\0') {
            rs_report("render: unknown option '%s' (see raystep --help)", arg);
            return 0;
        } else if (*scene) {
            rs_report("render: one scene at a time ('%s' and '%s')", *scene, arg);
            return 0;
        } else {
            *scene = arg;
        }
        i++;
    }
    if (!*scene) {
        rs_report("render: no scene given (usage: raystep render SCENE -o OUT.png)");
        return 0;
    }
    if (!*out || !**out) {
        rs_report("render: no output file given (usage: raystep render SCENE -o OUT.png)");
        return 0;
    }
    return 1;
}

/* The --stats object: {"scene", "Tx", "Ty", "rays": {primary, shadow,
 * reflection, refraction}, "time_ms"}. Returns 0 if it could not be written. */
static int print_stats(const char *scene, const rs_camera *c, const rs_ray_counts *r,
                       struct timespec t0, struct timespec t1)
{
    const double ms = (double)(t1.tv_sec - t0.tv_sec) * 1e3 + (double)(t1.tv_nsec - t0.tv_nsec) / 1e6;
    json_t *j = json_pack("{s:s,s:i,s:i,s:{s:I,s:I,s:I,s:I},s:f}", "scene", scene, "Tx", c->d.Tx,
                          "Ty", c->d.Ty, "rays", "primary", (json_int_t)r->primary, "shadow",
                          (json_int_t)r->shadow, "reflection", (json_int_t)r->reflection,
                          "refraction", (json_int_t)r->refraction, "time_ms", ms);
    if (!j)
        return 0;
    int rc = json_dumpf(j, stdout, JSON_COMPACT | JSON_PRESERVE_ORDER);
    json_decref(j);
    return rc == 0 && fputc('\n', stdout) != EOF && fflush(stdout) == 0;
}

int rs_cmd_render(int argc, char **argv)
{
    rs_options o = rs_options_default();
    const char *scene = NULL, *out = NULL;
    int stats = 0, force = 0, threads = rs_cores();
    if (!parse_args(argc, argv, &o, &scene, &out, &stats, &force, &threads))
        return RS_EXIT_INPUT;

    rs_scene s;
    rs_error e;
    rs_file_input(scene);
    if (rs_file_check(out, force, &e) != RS_OK) {
        rs_report_error(&e); /* before the render, which may take long */
        return RS_EXIT_IO;
    }
    if (rs_scene_load(&s, scene, &e) != RS_OK) {
        rs_report_scene_error(&e, scene);
        return RS_EXIT_INPUT;
    }
    rs_report_scene_warnings(&s);
    rs_camera cam;
    if (rs_scene_camera(&s, o.reading, &cam, &e) != RS_OK) {
        rs_report_scene_error(&e, scene);
        rs_scene_free(&s);
        return RS_EXIT_INPUT;
    }

    int status = RS_EXIT_OK;
    rs_image im;
    if (rs_image_init(&im, cam.d.Tx, cam.d.Ty, &e) != RS_OK) {
        rs_report_error(&e);
        status = RS_EXIT_IO;
    } else {
        rs_ray_counts rays = {0, 0, 0, 0};
        struct timespec t0, t1;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        const rs_render_opts ro = {threads, NULL, NULL};
        const rs_status rs = rs_render_with(&s, &cam, o.formula, &im, &rays, &ro);
        clock_gettime(CLOCK_MONOTONIC, &t1);
        if (rs != RS_OK) {
            rs_report("render: out of memory for the effects of %s", scene);
            status = RS_EXIT_IO;
        } else if (rs_png_write(im.w, im.h, im.px, out, force, &e) != RS_OK) {
            rs_report_error(&e);
            status = RS_EXIT_IO;
        } else if (stats && !print_stats(scene, &cam, &rays, t0, t1)) {
            rs_report("render: cannot write the statistics to standard output");
            status = RS_EXIT_IO;
        }
        rs_image_free(&im);
    }
    rs_scene_free(&s);
    return status;
}
