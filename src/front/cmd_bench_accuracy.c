/*
 * cmd_bench_accuracy.c — front: `raystep bench --accuracy SCENE [--json]
 * [--chart FILE.png|FILE.svg]`, what accuracy costs in time: the scene
 * rendered in every combination of precision, stepping and formula (or the
 * subset that --precision, --stepping and --formula list), one row each.
 *
 * Each row has the median CPU time of `--reps` full-speed frames (rs_render
 * and Mrays/s from it, and the error against the reference, quad with
 * direct stepping and stable formulas: the maximum and mean ray-direction
 * error in pixels, the maximum hit-point error relative to the scene's size
 * and the pixels whose hit, miss or object differ. The times come from each
 * precision's own build, the errors from the quad build, which compares in
 * quad (docs/accuracy.md). The plain `raystep bench SCENE`, what the
 * full-speed loop costs in one precision, is cmd_bench.c, which hands a
 * command line with --accuracy to this file.
 */
#include <cairo-svg.h>
#include <cairo.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"
#include "core/precision.h"
#include "core/msg.h"
#include "draw/chart.h"
#include "draw/file.h"
#include "base/i18n.h"

/* One combination and what it measured. */
typedef struct row {
    int prec, stepping, formula; /* rs_precision, rs_stepping, rs_formula */
    double median_ms, mrays;
    rs_sample_error err;
} row;

static const char *const steppings[3] = {"direct", "incremental", "kahan"};
static const char *const formulas[2] = {"stable", "naive"};

/* Reads a comma list of names from `names` into the mask *on. */
static int parse_list(const char *opt, const char *value, const char *const *names, int n,
                      unsigned *on)
{
    *on = 0;
    for (const char *p = value;;) {
        size_t len = strcspn(p, ",");
        int found = 0;
        for (int k = 0; k < n; k++)
            if (strlen(names[k]) == len && strncmp(p, names[k], len) == 0) {
                *on |= 1u << k;
                found = 1;
            }
        if (!found) {
            rs_report("%s: unknown value '%.*s'", opt, (int)(len > 64 ? 64 : len), p);
            return 0;
        }
        if (!p[len])
            return 1;
        p += len + 1;
    }
}

typedef struct bench_args {
    const char *scene, *chart;
    int accuracy, json, reps;
    unsigned precs, steps, forms; /* masks of the combinations to run */
    int force; /* --force: a read-only chart file may be replaced */
} bench_args;

static int parse_args(int argc, char **argv, bench_args *a)
{
    static const char *const prec_names[RS_PREC_COUNT] = {"float", "double", "long", "quad"};
    for (int i = 0; i < argc; i++) {
        const char *arg = argv[i];
        const char *eq = strchr(arg, '=');
        size_t nlen = eq && arg[0] == '-' ? (size_t)(eq - arg) : strlen(arg);
        const char *value = eq && arg[0] == '-' ? eq + 1 : (i + 1 < argc ? argv[i + 1] : NULL);
        int joined = eq && arg[0] == '-';
#define IS(name) (nlen == strlen(name) && strncmp(arg, name, nlen) == 0)
        if (IS("--accuracy") || IS("--json") || IS("--force")) {
            *(IS("--json") ? &a->json : IS("--force") ? &a->force : &a->accuracy) = 1;
            continue;
        }
        if (IS("--precision") || IS("--stepping") || IS("--formula") || IS("--chart") ||
            IS("--reps")) {
            if (!value) {
                rs_report("%.*s: missing value", (int)nlen, arg);
                return 0;
            }
            if (!joined)
                i++;
            if (IS("--chart")) {
                a->chart = value;
            } else if (IS("--reps")) {
                char *end;
                long r = strtol(value, &end, 10);
                if (*end || r < 1 || r > 1000) {
                    rs_report("--reps: '%s' is not a whole number from 1 to 1000", value);
                    return 0;
                }
                a->reps = (int)r;
            } else if (!parse_list(IS("--precision") ? "--precision"
                                   : IS("--stepping") ? "--stepping"
                                                      : "--formula",
                                   value, IS("--precision") ? prec_names
                                          : IS("--stepping") ? steppings
                                                             : formulas,
                                   IS("--precision") ? RS_PREC_COUNT : IS("--stepping") ? 3 : 2,
                                   IS("--precision") ? &a->precs
                                   : IS("--stepping") ? &a->steps
                                                      : &a->forms)) {
                return 0;
            }
            continue;
        }
#undef IS
        if (arg[0] == '-') {
            rs_report("bench: unknown option '%s' (see raystep --help)", arg);
            return 0;
        }
        if (a->scene) {
            rs_report("bench: one scene only (got '%s' and '%s')", a->scene, arg);
            return 0;
        }
        a->scene = arg;
    }
    if (!a->accuracy || !a->scene) {
        rs_report("bench: usage: raystep bench --accuracy SCENE [--json] [--chart FILE.png|FILE.svg]");
        return 0;
    }
    if (a->chart) {
        size_t n = strlen(a->chart);
        if (!(n > 4 && (strcmp(a->chart + n - 4, ".png") == 0 || strcmp(a->chart + n - 4, ".svg") == 0))) {
            rs_report("--chart: '%s' must end in .png or .svg", a->chart);
            return 0;
        }
    }
    return 1;
}

/* ---- measuring ---------------------------------------------------------------- */

/* Runs every chosen combination into rows[]; returns how many, or −1 after
 * reporting an error. Shows progress on stderr when it is a terminal. */
static int measure(const bench_args *a, row *rows)
{
    const rs_prec_build *const *b = rs_prec_builds;
    char err[600];
    size_t n = b[RS_PREC_QUAD]->pixels(a->scene, err, sizeof err);
    if (n == 0) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    rs_sample *sm = malloc(n * sizeof *sm);
    if (!sm) {
        rs_report("out of memory for %zu samples", n);
        return -1;
    }
    int total = 0, k = 0;
    for (int p = 0; p < RS_PREC_COUNT; p++)
        for (int s = 0; s < 3; s++)
            for (int f = 0; f < 2; f++)
                total += (a->precs >> p & 1) && (a->steps >> s & 1) && (a->forms >> f & 1);
    const int tty = isatty(STDERR_FILENO);
    for (int p = 0; p < RS_PREC_COUNT; p++)
        for (int s = 0; s < 3; s++)
            for (int f = 0; f < 2; f++) {
                if (!((a->precs >> p & 1) && (a->steps >> s & 1) && (a->forms >> f & 1)))
                    continue;
                if (tty)
                    fprintf(stderr, "\rraystep bench: %d/%d  %s %s %s      ", k + 1, total,
                            rs_precision_name(p), steppings[s], formulas[f]);
                row *r = &rows[k++];
                double rays = 0;
                *r = (row){p, s, f, 0, 0, {0, 0, 0, 0}};
                if (b[p]->time(a->scene, s, f, a->reps, &r->median_ms, &rays, err, sizeof err) ||
                    b[p]->samples(a->scene, 0, s, f, sm, n, NULL, err, sizeof err) ||
                    b[RS_PREC_QUAD]->compare(a->scene, sm, n, &r->err, NULL, err, sizeof err)) {
                    if (tty)
                        fputc('\n', stderr);
                    fprintf(stderr, "%s\n", err);
                    free(sm);
                    return -1;
                }
                r->mrays = r->median_ms > 0 ? rays / (r->median_ms * 1e3) : 0;
            }
    if (tty)
        fprintf(stderr, "\r%*s\r", 60, "");
    free(sm);
    return k;
}

/* ---- output ------------------------------------------------------------------- */

static int print_json(const row *rows, int n)
{
    json_t *arr = json_array();
    for (int i = 0; i < n; i++) {
        const row *r = &rows[i];
        json_array_append_new(
            arr, json_pack("{s:s,s:s,s:s,s:f,s:f,s:f,s:f,s:f,s:I}", "precision",
                           rs_precision_name(r->prec), "stepping", steppings[r->stepping], "formula",
                           formulas[r->formula], "median_ms", r->median_ms, "mrays_per_s", r->mrays,
                           "ray_error_max_px", r->err.ray_max_px, "ray_error_mean_px",
                           r->err.ray_mean_px, "hit_error_max_rel", r->err.hit_max_rel,
                           "pixels_differ", (json_int_t)r->err.pixels_differ));
    }
    json_t *root = json_pack("{s:o}", "rows", arr);
    int rc = json_dumpf(root, stdout, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(6));
    json_decref(root);
    fputc('\n', stdout);
    return rc;
}

static void print_table(const row *rows, int n)
{
    printf("%-9s %-12s %-7s %10s %9s %12s %12s %12s %8s\n", "precision", "stepping", "formula",
           "median ms", "Mrays/s", "ray max px", "ray mean px", "hit max rel", "differ");
    for (int i = 0; i < n; i++) {
        const row *r = &rows[i];
        printf("%-9s %-12s %-7s %10.3f %9.3f %12.3g %12.3g %12.3g %8lld\n",
               rs_precision_name(r->prec), steppings[r->stepping], formulas[r->formula],
               r->median_ms, r->mrays, r->err.ray_max_px, r->err.ray_mean_px, r->err.hit_max_rel,
               r->err.pixels_differ);
    }
}

/* ---- chart -------------------------------------------------------------------- */

/* The rows as the chart shows them (draw/chart.h): both errors, and the
 * pixels that differ, which the chart marks. */
static void draw_chart(cairo_t *cr, const row *rows, int n, const char *scene)
{
    static const char *const short_step[3] = {"dir", "inc", "kah"};
    char labels[RS_CHART_MAX][48];
    rs_chart_point p[RS_CHART_MAX];
    n = n < RS_CHART_MAX ? n : RS_CHART_MAX;
    for (int i = 0; i < n; i++) {
        const row *r = &rows[i];
        snprintf(labels[i], sizeof labels[i], "%s·%s·%s", rs_precision_name(r->prec),
                 short_step[r->stepping], formulas[r->formula]);
        p[i] = (rs_chart_point){labels[i], r->median_ms, r->err.hit_max_rel, r->err.ray_max_px,
                                r->err.pixels_differ};
    }
    rs_chart_accuracy(cr, p, n, scene, NULL);
}

/* Writes the chart to path (PNG or SVG by its extension), atomically. */
static int write_chart(const char *path, int force, const row *rows, int n, const char *scene)
{
    rs_file f;
    rs_error e;
    if (rs_file_open(&f, path, force, &e) != RS_OK) {
        rs_report_error(&e);
        return RS_EXIT_IO;
    }
    size_t len = strlen(path);
    int svg = strcmp(path + len - 4, ".svg") == 0;
    cairo_surface_t *s = svg ? cairo_svg_surface_create_for_stream(rs_file_write, &f, RS_CHART_W, RS_CHART_H)
                             : cairo_image_surface_create(CAIRO_FORMAT_RGB24, RS_CHART_W, RS_CHART_H);
    cairo_t *cr = cairo_create(s);
    draw_chart(cr, rows, n, scene);
    cairo_status_t cs = cairo_status(cr);
    cairo_destroy(cr);
    if (!svg && cs == CAIRO_STATUS_SUCCESS)
        cs = cairo_surface_write_to_png_stream(s, rs_file_write, &f);
    cairo_surface_finish(s);
    if (cs == CAIRO_STATUS_SUCCESS)
        cs = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (rs_file_finish(&f, cs, &e) != RS_OK || rs_file_commit(&f, &e) != RS_OK) {
        rs_report_error(&e);
        return RS_EXIT_IO;
    }
    return RS_EXIT_OK;
}

int rs_cmd_bench_accuracy(int argc, char **argv)
{
    bench_args a = {NULL, NULL, 0, 0, 5, (1u << RS_PREC_COUNT) - 1, 7, 3, 0};
    if (!parse_args(argc, argv, &a))
        return RS_EXIT_INPUT;
    rs_file_input(a.scene);
    rs_error e;
    if (a.chart && rs_file_check(a.chart, a.force, &e) != RS_OK) {
        rs_report_error(&e); /* before minutes of measuring */
        return RS_EXIT_IO;
    }
    if (!rs_prec_builds) {
        rs_report("bench --accuracy: this program holds one precision only");
        return RS_EXIT_INPUT;
    }
    row rows[RS_PREC_COUNT * 3 * 2];
    int n = measure(&a, rows);
    if (n < 0)
        return RS_EXIT_INPUT;
    if ((a.json ? print_json(rows, n) != 0 : (print_table(rows, n), 0)) || fflush(stdout) != 0 ||
        ferror(stdout)) {
        rs_report("bench: cannot write the figures to standard output");
        return RS_EXIT_IO;
    }
    return a.chart ? write_chart(a.chart, a.force, rows, n, a.scene) : RS_EXIT_OK;
}
