/*
 * test_bench.c — `raystep bench --accuracy`: one row per combination, each
 * precision's row present, quad against itself exactly zero, float and the
 * naive formulas measurably worse, the chart written as PNG and SVG, and bad
 * command lines refused without output.
 */
#include <cairo.h>
#include <criterion/criterion.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#define SCENE "tests/front/accuracy.scene"

static char dir[64];

static void setup(void)
{
    snprintf(dir, sizeof dir, "/tmp/raystep-bench-XXXXXX");
    cr_assert_not_null(mkdtemp(dir));
}

static void teardown(void)
{
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    cr_expect_eq(system(cmd), 0);
}

/* Runs the program with `args` (a shell word list), stdout into dir/out;
 * returns the exit status. */
static int run(const char *args)
{
    const char *prog = getenv("RAYSTEP");
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "'%s' %s >'%s/out' 2>'%s/err'", prog && *prog ? prog : "build/raystep",
             args, dir, dir);
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static json_t *rows_of(void)
{
    char path[128];
    snprintf(path, sizeof path, "%s/out", dir);
    json_error_t je;
    json_t *root = json_load_file(path, 0, &je);
    cr_assert_not_null(root, "not JSON: %s", je.text);
    json_t *rows = json_object_get(root, "rows");
    cr_assert(json_is_array(rows));
    json_incref(rows);
    json_decref(root);
    return rows;
}

static json_t *find(json_t *rows, const char *prec, const char *stepping, const char *formula)
{
    size_t i;
    json_t *r;
    json_array_foreach(rows, i, r)
    {
        if (strcmp(json_string_value(json_object_get(r, "precision")), prec) == 0 &&
            strcmp(json_string_value(json_object_get(r, "stepping")), stepping) == 0 &&
            strcmp(json_string_value(json_object_get(r, "formula")), formula) == 0)
            return r;
    }
    cr_assert_fail("no row %s %s %s", prec, stepping, formula);
    return NULL;
}

static double num(json_t *r, const char *key)
{
    json_t *v = json_object_get(r, key);
    cr_assert(json_is_number(v), "%s is not a number", key);
    return json_number_value(v);
}

TestSuite(bench, .init = setup, .fini = teardown, .timeout = 120);

/* Every combination: 4 precisions × 3 steppings × 2 formulas. The quad,
 * direct, stable row is the reference itself: every error exactly 0. The
 * others are measured against it: float's direct ray error is of float's
 * rounding (above 1e-8 px, below 1e-3), double's far below; the naive
 * formulas move float's hit points more than the stable ones. The chart is
 * a 1920 × 1080 PNG (draw/chart.h: a projector's page). */
Test(bench, accuracy_json_has_every_precision_and_quad_is_exact)
{
    char args[512];
    snprintf(args, sizeof args, "bench --accuracy %s --json --reps 1 --chart '%s/chart.png'", SCENE, dir);
    cr_assert_eq(run(args), 0);
    json_t *rows = rows_of();
    cr_expect_eq(json_array_size(rows), 24);
    static const char *const precs[] = {"float", "double", "long", "quad"};
    for (int p = 0; p < 4; p++) {
        json_t *r = find(rows, precs[p], "direct", "stable");
        cr_expect(num(r, "median_ms") > 0 && num(r, "mrays_per_s") > 0, "%s timing", precs[p]);
        cr_expect(json_is_integer(json_object_get(r, "pixels_differ")));
    }
    json_t *q = find(rows, "quad", "direct", "stable");
    cr_expect_eq(num(q, "ray_error_max_px"), 0);
    cr_expect_eq(num(q, "ray_error_mean_px"), 0);
    cr_expect_eq(num(q, "hit_error_max_rel"), 0);
    cr_expect_eq(num(q, "pixels_differ"), 0);
    json_t *f = find(rows, "float", "direct", "stable"), *d = find(rows, "double", "direct", "stable");
    cr_expect(num(f, "ray_error_max_px") > 1e-8 && num(f, "ray_error_max_px") < 1e-3,
              "float ray error %g px", num(f, "ray_error_max_px"));
    cr_expect(num(d, "ray_error_max_px") < 1e-10, "double ray error %g px", num(d, "ray_error_max_px"));
    cr_expect(num(find(rows, "float", "direct", "naive"), "hit_error_max_rel") >
                  num(f, "hit_error_max_rel"),
              "naive float hit points should be worse than stable float ones");
    json_decref(rows);

    char path[128];
    snprintf(path, sizeof path, "%s/chart.png", dir);
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    cr_expect_eq(cairo_surface_status(s), CAIRO_STATUS_SUCCESS, "chart.png is not a PNG");
    cr_expect_eq(cairo_image_surface_get_width(s), 1920);
    cr_expect_eq(cairo_image_surface_get_height(s), 1080);
    cairo_surface_destroy(s);
}

/* What the chart's two panels show, measured on scenes/far.scene (160 ×
 * 120, α = 10°, every coordinate about 10⁶) against quad.
 *
 * Ray error. A pixel is |DXTF| = 2·|VV|·tan(α/2)/Tx of the screen, so
 * |V|/|DXTF| = Tx / (2 tan 5°) = 914 at the centre, 920 at a corner, and a
 * rounding of V by u·|V| (u = 2⁻⁵³) is 1.0e-13 px. Direct stepping rounds
 * three times per pixel, on top of the camera's own vectors, which differ
 * from quad's by a few u; Kahan's compensated sum leaves V within about 2u
 * of the exact sum of those same vectors, so its largest error is at most
 * direct's plus 2u·920 px = 2.0e-13 px. Incremental stepping adds the same
 * DXTF to a V of the same binade, which rounds the same way each time: a
 * drift that grows with x + y, up to 278 additions here, so its largest
 * error is many times Kahan's (the ratio falls below 10 only if each
 * addition lost under 1/28 of what the first did).
 *
 * Hit error. float holds 10⁶ to 2⁻⁴ = 0.0625: a hit point near 10⁶ is
 * rounded by up to 0.03 per coordinate, 6.7e-4 of the scene's size |VV| =
 * |(20, 14, 40)| = 46.9, so on the pixels that agree float's hit error
 * exceeds 1e-4 and is far above double's, and float's rows change pixels;
 * double's stable formulas change none. */
Test(bench, far_scene_ray_error_separates_the_steppings_and_float_has_a_hit_error)
{
    char args[512];
    snprintf(args, sizeof args,
             "bench --accuracy scenes/far.scene --json --reps 1 --precision float,double --formula stable "
             "--chart '%s/far.png'", dir);
    cr_assert_eq(run(args), 0);
    json_t *rows = rows_of();
    cr_expect_eq(json_array_size(rows), 6);
    const double u = 0x1p-53, px_per_u = 920 * u;
    json_t *dir_ = find(rows, "double", "direct", "stable"), *inc = find(rows, "double", "incremental", "stable");
    json_t *kah = find(rows, "double", "kahan", "stable");
    const double ed = num(dir_, "ray_error_max_px"), ei = num(inc, "ray_error_max_px"),
                 ek = num(kah, "ray_error_max_px");
    cr_expect(ek <= ed + 2 * px_per_u, "Kahan %g px, direct %g px", ek, ed);
    cr_expect(ei > 10 * ek, "incremental %g px against Kahan's %g px", ei, ek);
    json_t *f = find(rows, "float", "direct", "stable");
    const double hf = num(f, "hit_error_max_rel"), hd = num(dir_, "hit_error_max_rel");
    cr_expect(isfinite(hf) && hf > 1e-4, "float's hit error %g", hf);
    cr_expect(hf > 1e4 * hd, "float's hit error %g against double's %g", hf, hd);
    cr_expect_gt(num(f, "pixels_differ"), 0);
    cr_expect_eq(num(dir_, "pixels_differ"), 0);
    json_decref(rows);
    char path[128];
    snprintf(path, sizeof path, "%s/far.png", dir);
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    cr_expect_eq(cairo_surface_status(s), CAIRO_STATUS_SUCCESS, "far.png is not a PNG");
    cairo_surface_destroy(s);
}

/* A subset by comma lists, and the chart as SVG. */
Test(bench, subset_and_svg_chart)
{
    char args[512];
    snprintf(args, sizeof args,
             "bench --accuracy %s --json --reps 1 --precision float,quad --stepping direct "
             "--formula stable --chart '%s/chart.svg'", SCENE, dir);
    cr_assert_eq(run(args), 0);
    json_t *rows = rows_of();
    cr_expect_eq(json_array_size(rows), 2);
    json_decref(rows);
    char path[128], line[256] = "";
    snprintf(path, sizeof path, "%s/chart.svg", dir);
    FILE *fp = fopen(path, "r");
    cr_assert_not_null(fp, "no chart.svg");
    cr_expect_not_null(fgets(line, sizeof line, fp));
    cr_expect(strstr(line, "<?xml") != NULL, "chart.svg starts with %s", line);
    fclose(fp);
}

/* Bad command lines exit 2 and write no chart. */
Test(bench, bad_command_lines)
{
    char args[512];
    const char *bad[] = {"--precision half", "--stepping sideways", "--reps 0", "--bogus"};
    for (int i = 0; i < 4; i++) {
        snprintf(args, sizeof args, "bench --accuracy %s %s --chart '%s/c.png'", SCENE, bad[i], dir);
        cr_expect_eq(run(args), 2, "%s", bad[i]);
    }
    snprintf(args, sizeof args, "bench --accuracy %s --chart '%s/c.pdf'", SCENE, dir);
    cr_expect_eq(run(args), 2, "a .pdf chart");
    cr_expect_eq(run("bench --accuracy /nonexistent.scene"), 2);
    char path[128];
    snprintf(path, sizeof path, "%s/c.png", dir);
    cr_expect_neq(access(path, F_OK), 0, "a chart was written");
}
