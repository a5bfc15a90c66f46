/*
 * cmd_render.c — front: `raystep render SCENE -o OUT.png [reading options]`.
 *
 * The whole frame at full speed (the door's shot_render, on every core
 * unless --threads says otherwise; no stepping, no trace), in the precision
 * --precision names, written
 * as a PNG that is either complete or absent, never over the scene itself
 * and over a read-only file only with --force. With --stats, one JSON object
 * on standard output: the rays cast by kind and the render time, the
 * ray–object tests and the hierarchy's boxes, and the lecture's count. With
 * --cost-map OUT.png, the heat map of the tests each pixel made. The counts
 * come from a pass of their own (the door's shot_cost), after the render and
 * only when asked, so that the render is timed and run as without them.
 */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "commands.h"
#include "core/door.h"
#include "core/options.h"
#include "base/i18n.h"
#include "draw/file.h"
#include "draw/layout.h"
#include "draw/png.h"

/* Reads the command line into *o, *scene, *out and the flags. Returns 1,
 * or prints the problem and returns 0. */
static int parse_args(int argc, char **argv, rs_options *o, const char **scene, const char **out,
                      int *stats, int *force, int *threads, const char **cost)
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
        if (strcmp(arg, "--cost-map") == 0) {
            if (i + 1 >= argc || argv[i + 1][0] == '\0' || argv[i + 1][0] == '-') {
                rs_report("render: --cost-map: missing file name (use --cost-map OUT.png)");
                return 0;
            }
            *cost = argv[i + 1];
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
        } else if (strncmp(arg, "--cost-map=", 11) == 0) {
            if (arg[11] == '\0') {
                rs_report("render: --cost-map: missing file name (use --cost-map OUT.png)");
                return 0;
            }
            *cost = arg + 11;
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
    if (*cost && strcmp(*cost, *out) == 0) {
        rs_report("render: the picture and the cost map cannot both be '%s'", *out);
        return 0;
    }
    return 1;
}

/* The --stats object: {"scene", "Tx", "Ty", "rays": {primary, shadow,
 * reflection, refraction}, "time_ms", "tests", ["boxes",] "lecture": {"N",
 * "primary", "tests"}}: the render's rays and time, then the counting pass's
 * ray–object tests and, where a hierarchy is walked, its boxes, and the
 * lecture's count of the same frame (docs/performance.md). time_ms is a
 * measurement, so it is rounded to the microsecond and written with no more
 * digits than that (7.84, not 7.8403489999999998). Returns 0 if it could not
 * be written. */
static int print_stats(const char *scene, const rs_shot_info *c, const rs_ray_counts *r,
                       struct timespec t0, struct timespec t1, const rs_cost_map *m)
{
    const double ms = round(((double)(t1.tv_sec - t0.tv_sec) * 1e3 + (double)(t1.tv_nsec - t0.tv_nsec) / 1e6) * 1e3) / 1e3;
    json_t *j = json_pack("{s:s,s:i,s:i,s:{s:I,s:I,s:I,s:I},s:f}", "scene", scene, "Tx", c->Tx,
                          "Ty", c->Ty, "rays", "primary", (json_int_t)r->primary, "shadow",
                          (json_int_t)r->shadow, "reflection", (json_int_t)r->reflection,
                          "refraction", (json_int_t)r->refraction, "time_ms", ms);
    if (!j)
        return 0;
    json_t *lecture = json_pack("{s:i,s:I,s:I}", "N", m->N, "primary", (json_int_t)m->lecture_primary,
                                "tests", (json_int_t)m->lecture_tests);
    if (!lecture || json_object_set_new(j, "tests", json_integer((json_int_t)m->tests_total)) != 0 ||
        (m->bvh && json_object_set_new(j, "boxes", json_integer((json_int_t)m->boxes_total)) != 0) ||
        json_object_set_new(j, "lecture", lecture) != 0) {
        json_decref(j);
        return 0;
    }
    /* 15 significant digits give back the rounded decimal exactly (a double holds
     * 15), where jansson's default 17 show the binary value's tail. */
    int rc = json_dumpf(j, stdout, JSON_COMPACT | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(15));
    json_decref(j);
    return rc == 0 && fputc('\n', stdout) != EOF && fflush(stdout) == 0;
}

/* 1 if path can be written: its temporary is made in its folder and
 * removed again. With two outputs, a folder that is missing or read-only
 * is then found before either file is written, not after the first. */
static int can_write(const char *path, int force, rs_error *e)
{
    rs_file f;
    if (rs_file_open(&f, path, force, e) != RS_OK)
        return 0;
    rs_file_discard(&f);
    return 1;
}

/* Prints the scene's warnings, as the parser gave them. */
static void report_warnings(const rs_door *door, const rs_shot *shot)
{
    const rs_shot_info *in = door->shot_info(shot);
    for (int i = 0; i < in->nkept; i++) {
        rs_error w;
        door->shot_warning(shot, i, &w);
        rs_report_warning(in->file, &w);
    }
    rs_report_more_warnings(in->file, in->nwarnings - in->nkept);
}

int rs_cmd_render(int argc, char **argv)
{
    rs_options o = rs_options_default();
    const char *scene = NULL, *out = NULL, *cost = NULL;
    int stats = 0, force = 0, threads = rs_cores();
    if (!parse_args(argc, argv, &o, &scene, &out, &stats, &force, &threads, &cost))
        return RS_EXIT_INPUT;
    const rs_door *door = rs_door_for(&o);
    if (!door)
        return RS_EXIT_INPUT;

    rs_error e;
    rs_file_input(scene);
    if (rs_file_check(out, force, &e) != RS_OK) {
        rs_report_error(&e); /* before the render, which may take long */
        return RS_EXIT_IO;
    }
    if (cost && (!can_write(out, force, &e) || !can_write(cost, force, &e))) {
        rs_report_error(&e); /* neither file written: not one without the other */
        return RS_EXIT_IO;
    }
    const rs_core_source src = {scene, NULL, 0, NULL};
    rs_shot *shot = door->shot_open(&src, &e);
    if (!shot) {
        rs_report_scene_error(&e, scene);
        return RS_EXIT_INPUT;
    }
    report_warnings(door, shot);
    if (door->shot_camera(shot, o.reading, 0, 0, &e) != RS_OK) {
        rs_report_scene_error(&e, scene);
        door->shot_close(shot);
        return RS_EXIT_INPUT;
    }

    int status = RS_EXIT_OK;
    if (door->shot_frame(shot, &e) != RS_OK) {
        rs_report_error(&e);
        status = RS_EXIT_IO;
    } else {
        const rs_shot_info *in = door->shot_info(shot);
        rs_ray_counts rays = {0, 0, 0, 0};
        rs_cost_map map = {0};
        struct timespec t0, t1;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        const rs_status rs = door->shot_render(shot, o.formula, threads, &rays);
        clock_gettime(CLOCK_MONOTONIC, &t1);
        if (rs != RS_OK) {
            rs_report("render: out of memory for the effects of %s", scene);
            status = RS_EXIT_IO;
        } else if ((stats || cost) && door->shot_cost(shot, o.formula, &map, &e) != RS_OK) {
            rs_report_error(&e);
            status = RS_EXIT_IO;
        } else if (rs_png_write(in->Tx, in->Ty, in->px, out, force, &e) != RS_OK) {
            rs_report_error(&e);
            status = RS_EXIT_IO;
        } else if (cost && rs_cost_map_write(&map, rs_lang_current(), cost, force, &e) != RS_OK) {
            rs_report_error(&e);
            status = RS_EXIT_IO;
        } else if (stats && !print_stats(scene, in, &rays, t0, t1, &map)) {
            rs_report("render: cannot write the statistics to standard output");
            status = RS_EXIT_IO;
        }
        rs_cost_map_free(&map);
    }
    door->shot_close(shot);
    return status;
}
