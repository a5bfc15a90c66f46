/*
 * cmd_bench_accuracy.c — front: `raystep bench --accuracy SCENE [--json]
 * [--chart FILE.png|FILE.svg]`, what accuracy costs in time: the scene
 * rendered in every combination of precision, stepping and formula (or the
 * subset that --precision, --stepping and --formula list), one row each.
 *
 * Layer: front (programs). Depends on commands.h, core/precision.h,
 * draw/file.h, cairo, jansson.
 *
 * Each row has the median time of `--reps` full-speed frames (rs_render)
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
#include "core/msg.h"
#include "draw/file.h"
#include "draw/i18n.h"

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
        if (IS("--accuracy") || IS("--json")) {
            *(IS("--json") ? &a->json : &a->accuracy) = 1;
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
                    b[p]->samples(a->scene, s, f, sm, n, err, sizeof err) ||
                    b[RS_PREC_QUAD]->compare(a->scene, sm, n, &r->err, err, sizeof err)) {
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

#define CHART_W 960
#define CHART_H 600
#define ERR_FLOOR 1e-36 /* an error of 0 (the reference itself) is drawn here */
#define RS_CHART_PI 3.14159265358979323846

/* The error a row is placed at: its worst hit-point error relative to the
 * scene's size, or, if some pixel changed object, 1 (the whole scene). */
static double row_error(const row *r)
{
    double e = r->err.pixels_differ > 0 ? 1 : r->err.hit_max_rel;
    return e > ERR_FLOOR ? e : ERR_FLOOR;
}

/* 1 if no other row is both at least as fast and at least as accurate, and
 * better in one of the two. */
static int on_front(const row *rows, int n, int i)
{
    for (int j = 0; j < n; j++) {
        if (j == i)
            continue;
        double ti = rows[i].median_ms, tj = rows[j].median_ms;
        double ei = row_error(&rows[i]), ej = row_error(&rows[j]);
        if (tj <= ti && ej <= ei && (tj < ti || ej < ei))
            return 0;
    }
    return 1;
}

static void draw_chart(cairo_t *cr, const row *rows, int n, const char *scene)
{
    const double L = 90, R = 30, T = 50, B = 60, pw = CHART_W - L - R, ph = CHART_H - T - B;
    double tmin = 1e300, tmax = 0;
    for (int i = 0; i < n; i++) {
        tmin = fmin(tmin, rows[i].median_ms);
        tmax = fmax(tmax, rows[i].median_ms);
    }
    double lt0 = floor(log10(fmax(tmin, 1e-3))), lt1 = ceil(log10(fmax(tmax, 1e-3)));
    if (lt1 <= lt0)
        lt1 = lt0 + 1;
    const double le0 = -36, le1 = 0;
#define PX(t) (L + (log10(fmax(t, 1e-3)) - lt0) / (lt1 - lt0) * pw)
#define PY(e) (T + (le1 - log10(e)) / (le1 - le0) * ph)
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    cairo_set_line_width(cr, 1);
    char buf[160];
    /* grid and axis labels: decades of time and of error */
    for (double lt = lt0; lt <= lt1; lt++) {
        double x = L + (lt - lt0) / (lt1 - lt0) * pw;
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_move_to(cr, x, T);
        cairo_line_to(cr, x, T + ph);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        snprintf(buf, sizeof buf, "%g", pow(10, lt));
        cairo_move_to(cr, x - 10, T + ph + 18);
        cairo_show_text(cr, buf);
    }
    for (double le = le0; le <= le1; le += 4) {
        double y = T + (le1 - le) / (le1 - le0) * ph;
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_move_to(cr, L, y);
        cairo_line_to(cr, L + pw, y);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        snprintf(buf, sizeof buf, le == le0 ? "0" : "1e%g", le);
        cairo_move_to(cr, L - 45, y + 4);
        cairo_show_text(cr, buf);
    }
    cairo_rectangle(cr, L, T, pw, ph);
    cairo_stroke(cr);
    cairo_move_to(cr, L + pw / 2 - 110, CHART_H - 18);
    cairo_show_text(cr, _("median time per frame, ms (log scale)"));
    cairo_save(cr);
    cairo_move_to(cr, 22, T + ph / 2 + 150);
    cairo_rotate(cr, -RS_CHART_PI / 2);
    cairo_show_text(cr, _("max hit-point error / scene size (log; 1 = a pixel changed object)"));
    cairo_restore(cr);
    cairo_set_font_size(cr, 15);
    snprintf(buf, sizeof buf, _("What accuracy costs in time: %s"), scene);
    cairo_move_to(cr, L, 30);
    cairo_show_text(cr, buf);
    /* the Pareto front, fastest first: a thick blue (#0072B2) line */
    int order[64], m = 0;
    for (int i = 0; i < n && m < 64; i++)
        if (on_front(rows, n, i))
            order[m++] = i;
    for (int i = 1; i < m; i++)
        for (int j = i; j > 0 && rows[order[j - 1]].median_ms > rows[order[j]].median_ms; j--) {
            int t = order[j];
            order[j] = order[j - 1];
            order[j - 1] = t;
        }
    cairo_set_source_rgb(cr, 0, 0x72 / 255.0, 0xB2 / 255.0);
    cairo_set_line_width(cr, 3);
    for (int i = 0; i < m; i++) {
        double x = PX(rows[order[i]].median_ms), y = PY(row_error(&rows[order[i]]));
        if (i == 0)
            cairo_move_to(cr, x, y);
        else
            cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
    /* every point, labelled; the front's filled, the others hollow (vermillion) */
    cairo_set_font_size(cr, 10);
    for (int i = 0; i < n; i++) {
        const row *r = &rows[i];
        double x = PX(r->median_ms), y = PY(row_error(r));
        int front = on_front(rows, n, i);
        cairo_new_sub_path(cr);
        cairo_arc(cr, x, y, 5, 0, 2 * RS_CHART_PI);
        if (front) {
            cairo_set_source_rgb(cr, 0, 0x72 / 255.0, 0xB2 / 255.0);
            cairo_fill(cr);
        } else {
            cairo_set_source_rgb(cr, 0xD5 / 255.0, 0x5E / 255.0, 0);
            cairo_set_line_width(cr, 1.5);
            cairo_stroke(cr);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        snprintf(buf, sizeof buf, "%s·%s·%s", rs_precision_name(r->prec),
                 r->stepping == 0 ? "dir" : r->stepping == 1 ? "inc" : "kah",
                 r->formula == 0 ? "stable" : "naive");
        cairo_move_to(cr, x + 7, y - 4 - 9 * (i % 3));
        cairo_show_text(cr, buf);
    }
    cairo_set_font_size(cr, 12);
    cairo_set_source_rgb(cr, 0, 0x72 / 255.0, 0xB2 / 255.0);
    cairo_move_to(cr, L + pw - 200, T + 20);
    cairo_show_text(cr, _("● Pareto front: nothing both faster and more accurate"));
#undef PX
#undef PY
}

/* Writes the chart to path (PNG or SVG by its extension), atomically. */
static int write_chart(const char *path, const row *rows, int n, const char *scene)
{
    rs_file f;
    rs_error e;
    if (rs_file_open(&f, path, &e) != RS_OK) {
        rs_report_error(&e);
        return RS_EXIT_IO;
    }
    size_t len = strlen(path);
    int svg = strcmp(path + len - 4, ".svg") == 0;
    cairo_surface_t *s = svg ? cairo_svg_surface_create_for_stream(rs_file_write, &f, CHART_W, CHART_H)
                             : cairo_image_surface_create(CAIRO_FORMAT_RGB24, CHART_W, CHART_H);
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
    bench_args a = {NULL, NULL, 0, 0, 5, (1u << RS_PREC_COUNT) - 1, 7, 3};
    if (!parse_args(argc, argv, &a))
        return RS_EXIT_INPUT;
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
    return a.chart ? write_chart(a.chart, rows, n, a.scene) : RS_EXIT_OK;
}
