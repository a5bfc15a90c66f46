/*
 * test_cli.c — the raystep program from the outside: render, trace, the
 * reading options, --help and --version, and every kind of bad input.
 */
#include <cairo.h>
#include <criterion/criterion.h>
#include <dirent.h>
#include <fcntl.h>
#include <jansson.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "prec.h"

/* Relative agreement asked of the camera numbers: a few dozen operations in
 * the binary's precision, against values worked out here in double. */
#define REL TOL_D(64)
#define PI 3.14159265358979323846

/* ---- running the program --------------------------------------------------- */

static char dir[64]; /* this test's scratch directory */

static void make_dir(void)
{
    snprintf(dir, sizeof dir, "/tmp/raystep-cli-XXXXXX");
    cr_assert_not_null(mkdtemp(dir), "mkdtemp failed");
}

/* Removes dir/sub (sub may be "") and what it holds, one level of subdirectories deep. */
static void remove_tree(const char *path)
{
    DIR *d = opendir(path);
    if (!d)
        return;
    struct dirent *de;
    char p[512];
    while ((de = readdir(d))) {
        if (strcmp(de->d_name, ".") == 0 || strcmp(de->d_name, "..") == 0)
            continue;
        snprintf(p, sizeof p, "%s/%s", path, de->d_name);
        if (unlink(p) != 0)
            remove_tree(p);
    }
    closedir(d);
    rmdir(path);
}

static void clean_dir(void)
{
    remove_tree(dir);
}

/* Number of entries in a directory, other than . and .. */
static int entries(const char *path)
{
    DIR *d = opendir(path);
    cr_assert_not_null(d, "cannot open %s", path);
    int n = 0;
    struct dirent *de;
    while ((de = readdir(d)))
        n += strcmp(de->d_name, ".") != 0 && strcmp(de->d_name, "..") != 0;
    closedir(d);
    return n;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    cr_assert_not_null(f, "cannot read %s", path);
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    size_t got;
    while ((got = fread(buf + n, 1, cap - n - 1, f)) > 0) {
        n += got;
        if (cap - n < 2)
            buf = realloc(buf, cap *= 2);
    }
    buf[n] = '\0';
    fclose(f);
    return buf;
}

/* What one run of the program did. */
typedef struct run_result {
    int status; /* exit status, or -1 if it died of a signal */
    char *out;  /* everything on stdout */
    char *err;  /* everything on stderr */
} run_result;

/* Runs $RAYSTEP with the words of the NULL-terminated array, capturing both
 * output streams in files of the scratch directory. */
static run_result run_v(const char *const *words)
{
    const char *prog = getenv("RAYSTEP");
    if (!prog || !*prog)
        prog = "build/raystep";
    const char *argv[64] = {prog};
    int argc = 1;
    for (int i = 0; words[i] && argc < 63; i++)
        argv[argc++] = words[i];
    argv[argc] = NULL;

    char out[128], err[128];
    snprintf(out, sizeof out, "%s/.stdout", dir);
    snprintf(err, sizeof err, "%s/.stderr", dir);
    pid_t pid = fork();
    cr_assert_neq(pid, -1, "fork failed");
    if (pid == 0) {
        int fo = open(out, O_WRONLY | O_CREAT | O_TRUNC, 0600);
        int fe = open(err, O_WRONLY | O_CREAT | O_TRUNC, 0600);
        int fi = open("/dev/null", O_RDONLY);
        if (fo < 0 || fe < 0 || fi < 0)
            _exit(127);
        dup2(fo, 1);
        dup2(fe, 2);
        dup2(fi, 0);
        execv(prog, (char *const *)argv);
        _exit(127);
    }
    int ws;
    cr_assert_eq(waitpid(pid, &ws, 0), pid, "waitpid failed");
    run_result r = {WIFEXITED(ws) ? WEXITSTATUS(ws) : -1, slurp(out), slurp(err)};
    cr_assert_neq(r.status, 127, "cannot run %s (set RAYSTEP to the built program)", prog);
    unlink(out);
    unlink(err);
    return r;
}

/* run_v over the NULL-terminated words that follow. */
static run_result run(const char *first, ...)
{
    const char *words[64];
    int n = 0;
    va_list ap;
    va_start(ap, first);
    for (const char *a = first; a && n < 63; a = va_arg(ap, const char *))
        words[n++] = a;
    va_end(ap);
    words[n] = NULL;
    return run_v(words);
}

static void run_free(run_result *r)
{
    free(r->out);
    free(r->err);
}

/* Writes text to dir/name and returns the path, which stays valid until the
 * next call with the same name. */
static const char *write_file(const char *name, const char *text)
{
    static char path[8][256];
    static int next;
    char *p = path[next++ % 8];
    snprintf(p, 256, "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    cr_assert_not_null(f, "cannot write %s", p);
    fputs(text, f);
    fclose(f);
    return p;
}

static int starts_with(const char *s, const char *prefix)
{
    return strncmp(s, prefix, strlen(prefix)) == 0;
}

/* ---- the scene most tests use ---------------------------------------------- *
 *
 * Po = (0,0,10) looks at Pa = (0,0,0): VV = (0,0,−10), |VV| = 10, alpha = 60°,
 * so W = 2·10·tan 30° = 11.547 and, fixed, H = W·30/40 = 8.660; RX = RY =
 * 0.2887. DXTV = VV×UP/|..| = (1,0,0); fixed DYTV = VV×DXTV/|..| = (0,−1,0).
 * The red sphere sits above the centre, at (0,2,0) with radius 1, in the
 * plane z = 0 that VV ends on, so a ray's point on that plane is VV0 + ...:
 *   fixed,  pixel (20,8):  x = −5.774 + 20.5·0.2887 = 0.144,
 *                          y =  4.330 −  8.5·0.2887 = 1.876 → inside the disc;
 *           pixel (20,21): y =  4.330 − 21.5·0.2887 = −1.88 → the background.
 *   as written (DYTV up, H = W so RY = 0.3849, rays through corners):
 *           pixel (20,20): y = −5.774 + 20·0.3849 = 1.925 → inside the disc;
 *           pixel (20,8):  y = −5.774 +  8·0.3849 = −2.69 → the background.
 * So the sphere is in the top half when fixed and in the bottom half as written.
 */
static const char scene_text[] = "observer 0 0 10\n"
                                 "target 0 0 0\n"
                                 "angle 60\n"
                                 "screen 40 30\n"
                                 "up 0 1 0\n"
                                 "background 0 0 1\n"
                                 "sphere center 0 2 0 radius 1 color 1 0 0\n";

#define RED 0xff0000u
#define BLUE 0x0000ffu

/* Reads a PNG back; fails the test if it is not one. */
static cairo_surface_t *read_png(const char *path)
{
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    cr_assert_eq(cairo_surface_status(s), CAIRO_STATUS_SUCCESS, "%s is not a PNG: %s", path,
                 cairo_status_to_string(cairo_surface_status(s)));
    return s;
}

static uint32_t pixel(cairo_surface_t *s, int x, int y)
{
    const unsigned char *row =
        cairo_image_surface_get_data(s) + (size_t)y * (size_t)cairo_image_surface_get_stride(s);
    uint32_t v;
    memcpy(&v, row + 4 * x, 4);
    return v & 0xffffffu;
}

/* ---- render ---------------------------------------------------------------- */

TestSuite(cli, .init = make_dir, .fini = clean_dir, .timeout = 60);

Test(cli, render_writes_png_of_screen_size)
{
    const char *scene = write_file("a.scene", scene_text);
    char out[256];
    snprintf(out, sizeof out, "%s/a.png", dir);
    run_result r = run("render", scene, "-o", out, NULL);
    cr_assert_eq(r.status, 0, "render failed: %s", r.err);
    cr_expect_str_empty(r.err);
    cairo_surface_t *s = read_png(out);
    cr_expect_eq(cairo_image_surface_get_width(s), 40);
    cr_expect_eq(cairo_image_surface_get_height(s), 30);
    cr_expect_eq(pixel(s, 20, 8), RED, "fixed: (20,8) should see the sphere above the centre");
    cr_expect_eq(pixel(s, 20, 21), BLUE, "fixed: (20,21) should see the background");
    cr_expect_eq(pixel(s, 0, 0), BLUE, "fixed: the corner should see the background");
    cairo_surface_destroy(s);
    cr_expect_eq(entries(dir), 2, "render left files besides a.scene and a.png");
    run_free(&r);
}

Test(cli, render_as_written_is_upside_down)
{
    const char *scene = write_file("a.scene", scene_text);
    char fixed[256], printed[256];
    snprintf(fixed, sizeof fixed, "%s/fixed.png", dir);
    snprintf(printed, sizeof printed, "%s/printed.png", dir);
    run_result a = run("render", scene, "-o", fixed, NULL);
    run_result b = run("render", scene, "--as-written", "-o", printed, NULL);
    cr_assert_eq(a.status, 0, "%s", a.err);
    cr_assert_eq(b.status, 0, "%s", b.err);
    cairo_surface_t *f = read_png(fixed), *p = read_png(printed);
    cr_expect_eq(pixel(p, 20, 20), RED, "as written: the sphere should be below the centre");
    cr_expect_eq(pixel(p, 20, 8), BLUE, "as written: (20,8) should see the background");
    int differ = 0;
    for (int y = 0; y < 30; y++)
        for (int x = 0; x < 40; x++)
            differ += pixel(f, x, y) != pixel(p, x, y);
    cr_expect_gt(differ, 20, "only %d pixels differ between the readings", differ);
    cairo_surface_destroy(f);
    cairo_surface_destroy(p);
    run_free(&a);
    run_free(&b);
}

Test(cli, render_replaces_existing_file_whole)
{
    const char *scene = write_file("a.scene", scene_text);
    const char *out = write_file("a.png", "not a picture");
    char keep[256];
    snprintf(keep, sizeof keep, "%s", out);
    umask(022); /* the child inherits it; the picture must get 0666 less it */
    run_result r = run("render", scene, "-o", keep, NULL);
    cr_assert_eq(r.status, 0, "%s", r.err);
    cairo_surface_t *s = read_png(keep);
    cr_expect_eq(cairo_image_surface_get_width(s), 40);
    cairo_surface_destroy(s);
    struct stat sb;
    cr_assert_eq(stat(keep, &sb), 0);
    cr_expect_eq(sb.st_mode & 0777, 0644, "mode %o under umask 022, expected 644",
                 (unsigned)sb.st_mode & 0777);
    cr_expect_eq(entries(dir), 2, "a temporary file was left behind");
    run_free(&r);

    /* A refused scene leaves the existing picture exactly as it was. */
    char before[64];
    snprintf(before, sizeof before, "%s", "previous picture");
    write_file("a.png", before);
    const char *bad = write_file("bad.scene", "observer 0 0 10\ntarget 0 0 10\nangle 60\n"
                                              "screen 40 30\n");
    r = run("render", bad, "-o", keep, NULL);
    cr_expect_eq(r.status, 2);
    char *after = slurp(keep);
    cr_expect_str_eq(after, before, "the existing file was changed");
    free(after);
    run_free(&r);
}

Test(cli, render_unwritable_output)
{
    const char *scene = write_file("a.scene", scene_text);
    run_result r = run("render", scene, "-o", "/nonexistent/dir/x.png", NULL);
    cr_expect_eq(r.status, 1);
    cr_expect(starts_with(r.err, "raystep: /nonexistent/dir/x.png: cannot write: "), "got: %s",
              r.err);
    cr_expect_neq(access("/nonexistent/dir/x.png", F_OK), 0);
    run_free(&r);

    /* A directory as the output: the name cannot be replaced, and the
     * temporary file beside it must be gone. */
    char sub[256];
    snprintf(sub, sizeof sub, "%s/sub", dir);
    cr_assert_eq(mkdir(sub, 0700), 0);
    r = run("render", scene, "-o", sub, NULL);
    cr_expect_eq(r.status, 1);
    char want[300];
    snprintf(want, sizeof want, "raystep: %s: cannot write: ", sub);
    cr_expect(starts_with(r.err, want), "got: %s", r.err);
    cr_expect_eq(entries(dir), 2, "files besides a.scene and sub/ were left");
    cr_expect_eq(entries(sub), 0, "something was written into sub/");
    run_free(&r);
}

Test(cli, render_usage_errors)
{
    const char *scene = write_file("a.scene", scene_text);
    char keep[256];
    snprintf(keep, sizeof keep, "%s", scene);
    char out[256];
    snprintf(out, sizeof out, "%s/x.png", dir);
    run_result r = run("render", keep, NULL);
    cr_expect_eq(r.status, 2, "no -o");
    cr_expect(starts_with(r.err, "raystep: render: no output file"), "got: %s", r.err);
    run_free(&r);
    r = run("render", "-o", out, NULL);
    cr_expect_eq(r.status, 2, "no scene");
    cr_expect(starts_with(r.err, "raystep: render: no scene"), "got: %s", r.err);
    run_free(&r);
    r = run("render", keep, "-o", out, "--frobnicate", NULL);
    cr_expect_eq(r.status, 2, "unknown option");
    cr_expect_str_eq(r.err, "raystep: render: unknown option '--frobnicate' (see raystep --help)\n");
    run_free(&r);
    r = run("render", keep, keep, "-o", out, NULL);
    cr_expect_eq(r.status, 2, "two scenes");
    run_free(&r);
    cr_expect_eq(entries(dir), 1, "a usage error wrote a file");
}

/* ---- reading options ------------------------------------------------------- */

Test(cli, bad_option_values)
{
    const char *scene = write_file("a.scene", scene_text);
    char out[256];
    snprintf(out, sizeof out, "%s/o.png", dir);
    static const struct {
        const char *opt, *value, *msg;
    } cases[] = {
        {"--errata", "foo",
         "raystep: --errata: unknown slip 'foo' (slips: row-reset, upside-down, square-screen, "
         "corner-rays)\n"},
        {"--errata", "row-reset,upsidedown",
         "raystep: --errata: unknown slip 'upsidedown' (slips: row-reset, upside-down, "
         "square-screen, corner-rays)\n"},
        {"--stepping", "sideways",
         "raystep: --stepping: unknown stepping 'sideways' (steppings: direct, incremental, kahan)\n"},
        {"--formula", "magic",
         "raystep: --formula: unknown formula 'magic' (formulas: stable, naive)\n"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        run_result r = run("render", scene, "-o", out, cases[i].opt, cases[i].value, NULL);
        cr_expect_eq(r.status, 2, "%s %s", cases[i].opt, cases[i].value);
        cr_expect_str_eq(r.err, cases[i].msg);
        run_free(&r);
        r = run("trace", scene, "--pixel", "1,1", cases[i].opt, cases[i].value, NULL);
        cr_expect_eq(r.status, 2, "trace %s %s", cases[i].opt, cases[i].value);
        cr_expect_str_eq(r.err, cases[i].msg);
        cr_expect_str_empty(r.out);
        run_free(&r);
    }
    run_result r = run("render", scene, "-o", out, "--errata", NULL);
    cr_expect_eq(r.status, 2, "--errata without a value");
    run_free(&r);
    cr_expect_neq(access(out, F_OK), 0, "an output file was written");
}

/* Checks the reading a trace reports under the option words opts (NULL-
 * terminated): its slips, in bit order, and its stepping. */
static void expect_reading(const char *scene, const char *const *opts, const char *const *errata,
                           int nerrata, const char *stepping)
{
    const char *words[16] = {"trace", scene, "--pixel", "0,0", "--json"};
    int n = 5;
    for (int i = 0; opts && opts[i] && n < 15; i++)
        words[n++] = opts[i];
    words[n] = NULL;
    run_result r = run_v(words);
    cr_assert_eq(r.status, 0, "%s", r.err);
    json_error_t je;
    json_t *j = json_loads(r.out, 0, &je);
    cr_assert_not_null(j, "not JSON: %s", je.text);
    json_t *reading = json_object_get(j, "reading");
    json_t *e = json_object_get(reading, "errata");
    cr_assert(json_is_array(e));
    cr_expect_eq((int)json_array_size(e), nerrata, "%s ...: %d slips, expected %d",
                 opts ? opts[0] : "(none)", (int)json_array_size(e), nerrata);
    for (int i = 0; i < nerrata && i < (int)json_array_size(e); i++)
        cr_expect_str_eq(json_string_value(json_array_get(e, (size_t)i)), errata[i]);
    cr_expect_str_eq(json_string_value(json_object_get(reading, "stepping")), stepping);
    json_decref(j);
    run_free(&r);
}

Test(cli, reading_options_later_wins)
{
    const char *p = write_file("a.scene", scene_text);
    char scene[256];
    snprintf(scene, sizeof scene, "%s", p);
    static const char *const all[] = {"row-reset", "upside-down", "square-screen", "corner-rays"};
    static const char *const rr[] = {"row-reset"};
    static const char *const two[] = {"upside-down", "corner-rays"};

    expect_reading(scene, NULL, NULL, 0, "direct");
    expect_reading(scene, (const char *[]){"--as-written", NULL}, all, 4, "incremental");
    expect_reading(scene, (const char *[]){"--errata", "corner-rays,upside-down", NULL}, two, 2,
                   "direct");
    expect_reading(scene, (const char *[]){"--errata=upside-down,corner-rays", NULL}, two, 2,
                   "direct");
    /* --errata after --as-written sets exactly its list; the stepping stays. */
    expect_reading(scene, (const char *[]){"--as-written", "--errata", "row-reset", NULL}, rr, 1,
                   "incremental");
    expect_reading(scene, (const char *[]){"--errata", "row-reset", "--as-written", NULL}, all, 4,
                   "incremental");
    expect_reading(scene, (const char *[]){"--as-written", "--errata", "none", NULL}, NULL, 0,
                   "incremental");
    expect_reading(scene, (const char *[]){"--as-written", "--stepping", "direct", NULL}, all, 4,
                   "direct");
    expect_reading(scene, (const char *[]){"--stepping", "incremental", NULL}, NULL, 0,
                   "incremental");
}

/* ---- trace --json ------------------------------------------------------------ */

/* 1 if obj is an object with exactly the n keys given. */
static int has_exactly(json_t *obj, const char *const *keys, size_t n)
{
    if (!json_is_object(obj) || json_object_size(obj) != n)
        return 0;
    for (size_t i = 0; i < n; i++)
        if (!json_object_get(obj, keys[i]))
            return 0;
    return 1;
}

#define KEYS(obj, ...)                                                                        \
    do {                                                                                      \
        static const char *const k_[] = {__VA_ARGS__};                                        \
        char *d_ = json_dumps(obj, JSON_COMPACT);                                             \
        cr_expect(has_exactly(obj, k_, sizeof k_ / sizeof k_[0]), "keys of %s: %.300s", #obj, \
                  d_ ? d_ : "(null)");                                                        \
        free(d_);                                                                             \
    } while (0)

static json_t *trace_json(const char *scene, const char *px, const char *opt)
{
    run_result r = run("trace", scene, "--pixel", px, "--json", opt, NULL);
    cr_assert_eq(r.status, 0, "trace failed: %s", r.err);
    json_error_t je;
    json_t *j = json_loads(r.out, 0, &je);
    cr_assert_not_null(j, "trace --json is not JSON: %s (line %d)", je.text, je.line);
    run_free(&r);
    return j;
}

/* A real vector [x, y, z] of JSON reals, read into v. */
static void get_vec(json_t *a, double v[3], const char *what)
{
    cr_assert(json_is_array(a) && json_array_size(a) == 3, "%s is not [x, y, z]", what);
    for (size_t i = 0; i < 3; i++) {
        cr_assert(json_is_real(json_array_get(a, i)), "%s[%zu] is not a JSON real", what, i);
        v[i] = json_real_value(json_array_get(a, i));
    }
}

Test(cli, trace_json_has_exactly_the_keys)
{
    const char *scene = write_file("a.scene", scene_text);
    json_t *j = trace_json(scene, "20,8", NULL);
    KEYS(j, "camera", "ray", "objects", "hit", "color", "rays", "secondary", "reading", "pixel",
         "scene", "tree", "colour_sum");
    KEYS(json_object_get(j, "camera"), "Po", "Pa", "alpha", "Tx", "Ty", "UP", "VV", "DXTV",
         "DYTV", "RX", "RY", "DXTF", "DYTF", "VV1", "VV0");
    KEYS(json_object_get(j, "ray"), "origin", "V");
    KEYS(json_object_get(j, "hit"), "object", "s", "point", "normal");
    KEYS(json_object_get(j, "color"), "r", "g", "b", "hex");
    KEYS(json_object_get(j, "rays"), "primary", "shadow", "reflection", "refraction");
    KEYS(json_object_get(j, "reading"), "errata", "stepping");
    json_t *objs = json_object_get(j, "objects");
    cr_assert(json_is_array(objs) && json_array_size(objs) == 1, "one object expected");
    json_t *o = json_array_get(objs, 0);
    KEYS(o, "index", "kind", "method", "equation", "substituted", "derivation", "terms", "roots",
         "chosen", "why", "hit", "s", "point", "normal");
    cr_expect_str_eq(json_string_value(json_object_get(o, "kind")), "sphere");
    cr_expect(json_is_true(json_object_get(o, "hit")));
    cr_expect(json_is_object(json_object_get(o, "terms")));
    cr_expect_eq(json_array_size(json_object_get(o, "roots")), 2, "a hit sphere has two roots");
    cr_expect(json_is_integer(json_object_get(o, "chosen")));
    cr_expect(json_is_real(json_object_get(json_object_get(j, "camera"), "alpha")));
    cr_expect(json_is_real(json_object_get(json_object_get(j, "camera"), "RX")));
    cr_expect_str_eq(json_string_value(json_object_get(j, "scene")), scene);
    json_t *px = json_object_get(j, "pixel");
    cr_expect(json_integer_value(json_array_get(px, 0)) == 20 &&
              json_integer_value(json_array_get(px, 1)) == 8);
    json_t *c = json_object_get(j, "color");
    cr_expect_eq(json_integer_value(json_object_get(c, "r")), 255);
    cr_expect_eq(json_integer_value(json_object_get(c, "g")), 0);
    cr_expect_eq(json_integer_value(json_object_get(c, "b")), 0);
    cr_expect_str_eq(json_string_value(json_object_get(c, "hex")), "#ff0000");
    cr_expect_eq(json_integer_value(json_object_get(json_object_get(j, "rays"), "primary")), 1);
    cr_expect_eq(json_integer_value(json_object_get(json_object_get(j, "hit"), "object")), 0);
    json_decref(j);

    /* A miss: no hit anywhere, null where a hit would have numbers. */
    j = trace_json(scene, "0,0", NULL);
    cr_expect(json_is_null(json_object_get(j, "hit")));
    o = json_array_get(json_object_get(j, "objects"), 0);
    KEYS(o, "index", "kind", "method", "equation", "substituted", "derivation", "terms", "roots",
         "chosen", "why", "hit", "s", "point", "normal");
    cr_expect(json_is_false(json_object_get(o, "hit")));
    cr_expect(json_is_null(json_object_get(o, "chosen")));
    cr_expect(json_is_null(json_object_get(o, "s")));
    cr_expect(json_is_null(json_object_get(o, "point")));
    cr_expect(json_is_null(json_object_get(o, "normal")));
    cr_expect_str_eq(json_string_value(json_object_get(json_object_get(j, "color"), "hex")),
                     "#0000ff");
    json_decref(j);
}

/* The readable trace works a sphere's coefficients out as the lecture's
 * student does. One ray from P = 0 along V = VV = (0,0,1) (a 1 × 1 screen),
 * the sphere C = (0,0,5), r = 1: f = P − C = (0,0,−5), a = V·V = 1,
 * b = 2·V·f = −10, c = f·f − r² = 24, Δ = b² − 4ac = 100 − 96 = 4; the
 * stable family forms the same Δ as 4a·(r² − |l|²) with
 * l = f − (b/2a)·V = 0, and says so beside b² − 4ac. */
Test(cli, trace_text_derives_the_coefficients)
{
    const char *scene = write_file("d.scene", "observer 0 0 0\ntarget 0 0 1\nangle 60\n"
                                              "screen 1 1\nup 0 1 0\n"
                                              "sphere center 0 0 5 radius 1 color 1 0 0\n");
    run_result r = run("trace", scene, "--pixel", "0,0", "--formula", "naive", NULL);
    cr_assert_eq(r.status, 0, "%s", r.err);
    cr_expect(strstr(r.out, "  derivation   f = P − C = (0, 0, 0) − (0, 0, 5) = (0, 0, −5)\n"), "%s", r.out);
    cr_expect(strstr(r.out, "\n               a = V·V = (0, 0, 1)·(0, 0, 1) = 1\n"));
    cr_expect(strstr(r.out, "\n               b = 2·V·f = 2·(0, 0, 1)·(0, 0, −5) = −10\n"));
    cr_expect(strstr(r.out, "\n               c = f·f − r² = (0, 0, −5)·(0, 0, −5) − 1² = 24\n"));
    cr_expect(strstr(r.out, "\n               Δ = b² − 4ac = (−10)² − 4·1·24 = 4\n"));
    run_free(&r);

    r = run("trace", scene, "--pixel", "0,0", NULL);
    cr_assert_eq(r.status, 0, "%s", r.err);
    cr_expect(strstr(r.out, "\n               Δ = b² − 4ac = 4a·(r² − |l|²) = 4·1·(1² − |(0, 0, 0)|²) = 4\n"
                            "                 rearranged: b² and 4ac nearly cancel"), "%s", r.out);
    cr_expect(strstr(r.out, "l: the part of f perpendicular to V, from C to the line"));
    cr_expect(strstr(r.out, "b² − 4ac as 4a·(r² − |l|²)"), "the method names the textbook's Δ");
    run_free(&r);

    r = run("trace", scene, "--pixel", "0,0", "--lang", "pt", NULL);
    cr_assert_eq(r.status, 0, "%s", r.err);
    cr_expect(strstr(r.out, "b = 2·V·f = 2·(0; 0; 1)·(0; 0; −5) = −10\n"), "%s", r.out);
    cr_expect(strstr(r.out, "  derivação    f = P − C"), "%s", r.out);
    run_free(&r);

    json_t *j = trace_json(scene, "0,0", "--formula=naive");
    json_t *d = json_object_get(json_array_get(json_object_get(j, "objects"), 0), "derivation");
    cr_assert(json_is_array(d));
    int found = 0;
    for (size_t i = 0; i < json_array_size(d); i++)
        found |= !strcmp(json_string_value(json_array_get(d, i)), "Δ = b² − 4ac = (-10)² − 4·1·24 = 4");
    cr_expect(found, "the JSON's derivation lines, numbers in ASCII as its other numbers");
    json_decref(j);
}

/* Straight down the axis onto a sphere of radius 2 at the origin, on a 41 × 41
 * screen: the centre pixel's ray is VV = (0,0,−10) itself, so the line
 * (0,0,10) + s·(0,0,−10) meets the sphere at s = (10 − 2)/10 = 0.8 and
 * s = (10 + 2)/10 = 1.2; the nearer gives P = (0,0,2), normal (0,0,1). */
/* trace --camera NAME: the camera as the lecture builds it, up to that
 * step. Hand-worked: VV = (0, 0, −10), VV × UP = (10, 0, 0), DXTV = (1, 0, 0),
 * DYTV = VV × DXTV / 10 = (0, −1, 0); W = 2·10·tan 45° = 20, H = W·20/40 = 10,
 * RX = RY = 0.5. */
Test(cli, trace_camera_prints_the_vectors_built_so_far)
{
    const char *scene = write_file("cam.scene", "observer 0 0 10\ntarget 0 0 0\nangle 90\n"
                                                "screen 40 20\nup 0 1 0\n"
                                                "sphere center 0 0 0 radius 2 color 0 1 0\n");
    run_result r = run("trace", scene, "--camera", "DYTV", "--json", NULL);
    cr_assert_eq(r.status, 0, "%s", r.err);
    json_t *j = json_loads(r.out, 0, NULL);
    cr_assert_not_null(j);
    KEYS(j, "scene", "camera_step", "reading", "camera");
    cr_expect_str_eq(json_string_value(json_object_get(j, "camera_step")), "DYTV");
    json_t *c = json_object_get(j, "camera");
    KEYS(c, "Po", "Pa", "alpha", "Tx", "Ty", "UP", "VV", "DXTV", "DYTV");
    double v[3];
    get_vec(json_object_get(c, "DXTV"), v, "DXTV");
    cr_expect(v[0] == 1 && v[1] == 0 && v[2] == 0, "DXTV = (%g, %g, %g)", v[0], v[1], v[2]);
    get_vec(json_object_get(c, "DYTV"), v, "DYTV");
    cr_expect(v[0] == 0 && v[1] == -1 && v[2] == 0, "DYTV = (%g, %g, %g)", v[0], v[1], v[2]);
    json_decref(j);
    run_free(&r);

    r = run("trace", scene, "--camera=RX", "--json", NULL);
    j = json_loads(r.out, 0, NULL);
    cr_assert_not_null(j, "%s", r.err);
    c = json_object_get(j, "camera");
    KEYS(c, "Po", "Pa", "alpha", "Tx", "Ty", "UP", "VV", "DXTV", "DYTV", "W", "H", "RX", "RY");
    cr_expect(fabs(json_real_value(json_object_get(c, "W")) - 20) < TOL_D(64));
    cr_expect(fabs(json_real_value(json_object_get(c, "H")) - 10) < TOL_D(64));
    cr_expect(fabs(json_real_value(json_object_get(c, "RY")) - 0.5) < TOL_D(64));
    json_decref(j);
    run_free(&r);

    r = run("trace", scene, "--camera", "VV0", NULL);
    cr_expect_eq(r.status, 0);
    cr_expect(strstr(r.out, "built up to VV0") && strstr(r.out, "VV0   = VV1 − Ty/2·DYTF"), "%s", r.out);
    cr_expect(!strstr(r.out, "The ray"), "no pixel's ray");
    run_free(&r);
    r = run("trace", scene, "--camera", "DXTV", NULL);
    cr_expect(strstr(r.out, "DXTV") && !strstr(r.out, "DYTV"), "nothing after DXTV: %s", r.out);
    run_free(&r);

    r = run("trace", scene, "--camera", "DXTX", NULL);
    cr_expect_eq(r.status, 2);
    cr_expect(strstr(r.err, "no camera step 'DXTX'"), "%s", r.err);
    run_free(&r);
    r = run("trace", scene, "--camera", "VV", "--pixel", "1,1", NULL);
    cr_expect_eq(r.status, 2, "a camera step and a pixel are two steps");
    run_free(&r);
}

Test(cli, trace_centre_ray_hand_worked)
{
    const char *scene = write_file("c.scene", "observer 0 0 10\ntarget 0 0 0\nangle 90\n"
                                              "screen 41 41\nup 0 1 0\n"
                                              "sphere center 0 0 0 radius 2 color 0 1 0\n");
    json_t *j = trace_json(scene, "20,20", NULL);
    double V[3], P[3], N[3];
    get_vec(json_object_get(json_object_get(j, "ray"), "V"), V, "V");
    cr_expect(fabs(V[0]) < TOL_D(64) && fabs(V[1]) < TOL_D(64) && fabs(V[2] + 10) < TOL_D(64),
              "V = (%g, %g, %g)", V[0], V[1], V[2]);
    json_t *hit = json_object_get(j, "hit");
    cr_expect(fabs(json_real_value(json_object_get(hit, "s")) - 0.8) < TOL_D(64));
    get_vec(json_object_get(hit, "point"), P, "point");
    get_vec(json_object_get(hit, "normal"), N, "normal");
    cr_expect(fabs(P[0]) < TOL_D(64) && fabs(P[1]) < TOL_D(64) && fabs(P[2] - 2) < TOL_D(64));
    cr_expect(fabs(N[0]) < TOL_D(64) && fabs(N[1]) < TOL_D(64) && fabs(N[2] - 1) < TOL_D(64));
    json_t *roots = json_object_get(json_array_get(json_object_get(j, "objects"), 0), "roots");
    cr_expect(fabs(json_real_value(json_array_get(roots, 0)) - 0.8) < TOL_D(64) &&
              fabs(json_real_value(json_array_get(roots, 1)) - 1.2) < TOL_D(64));
    cr_expect_str_eq(json_string_value(json_object_get(json_object_get(j, "color"), "hex")),
                     "#00ff00");
    json_decref(j);
}

/* ---- the camera, recomputed ------------------------------------------------ */

typedef struct dvec {
    double x, y, z;
} dvec;

static dvec d3(double x, double y, double z) { return (dvec){x, y, z}; }
static dvec dsub(dvec a, dvec b) { return d3(a.x - b.x, a.y - b.y, a.z - b.z); }
static dvec dscale(dvec a, double k) { return d3(a.x * k, a.y * k, a.z * k); }
static double dlen(dvec a) { return sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }
static dvec dcross(dvec a, dvec b)
{
    return d3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static dvec dunit(dvec a) { return dscale(a, 1 / dlen(a)); }

typedef struct camera_in {
    dvec Po, Pa, UP;
    double alpha;
    int Tx, Ty;
} camera_in;

static void expect_vec_rel(json_t *cam, const char *name, dvec want)
{
    double g[3];
    get_vec(json_object_get(cam, name), g, name);
    const double err = dlen(dsub(d3(g[0], g[1], g[2]), want));
    cr_expect(err <= REL * dlen(want), "%s = (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g)",
              name, g[0], g[1], g[2], want.x, want.y, want.z);
}

static void expect_num_rel(json_t *cam, const char *name, double want)
{
    const double g = json_number_value(json_object_get(cam, name));
    cr_expect(fabs(g - want) <= REL * fabs(want), "%s = %.17g, expected %.17g", name, g, want);
}

/* Writes the camera as a scene (numbers with 17 digits, so the scene holds
 * exactly the doubles used here), traces pixel 0,0 under `opt` and checks
 * every camera number against the lecture's formulas. upside_down and
 * square say which of those slips `opt` turns on. */
static void check_camera(const camera_in *c, const char *opt, int upside_down, int square)
{
    char text[1024];
    snprintf(text, sizeof text,
             "observer %.17g %.17g %.17g\ntarget %.17g %.17g %.17g\nangle %.17g\n"
             "screen %d %d\nup %.17g %.17g %.17g\n"
             "sphere center %.17g %.17g %.17g radius 1 color 1 1 1\n",
             c->Po.x, c->Po.y, c->Po.z, c->Pa.x, c->Pa.y, c->Pa.z, c->alpha, c->Tx, c->Ty, c->UP.x,
             c->UP.y, c->UP.z, c->Pa.x, c->Pa.y, c->Pa.z);
    const char *scene = write_file("cam.scene", text);
    json_t *j = trace_json(scene, "0,0", opt);
    json_t *cam = json_object_get(j, "camera");

    const double Tx = c->Tx, Ty = c->Ty;
    const dvec VV = dsub(c->Pa, c->Po);
    const double W = 2 * dlen(VV) * tan(c->alpha * PI / 360);
    const double H = square ? W : W * Ty / Tx;
    const dvec DXTV = dunit(dcross(VV, c->UP));
    const dvec DYTV = upside_down ? dunit(dcross(DXTV, VV)) : dunit(dcross(VV, DXTV));
    const double RX = W / Tx, RY = H / Ty;
    const dvec DXTF = dscale(DXTV, RX), DYTF = dscale(DYTV, RY);
    const dvec VV1 = dsub(VV, dscale(DXTF, Tx / 2));
    const dvec VV0 = dsub(VV1, dscale(DYTF, Ty / 2));

    expect_vec_rel(cam, "Po", c->Po);
    expect_vec_rel(cam, "Pa", c->Pa);
    expect_vec_rel(cam, "UP", c->UP);
    expect_num_rel(cam, "alpha", c->alpha);
    cr_expect_eq(json_integer_value(json_object_get(cam, "Tx")), c->Tx);
    cr_expect_eq(json_integer_value(json_object_get(cam, "Ty")), c->Ty);
    expect_vec_rel(cam, "VV", VV);
    expect_vec_rel(cam, "DXTV", DXTV);
    expect_vec_rel(cam, "DYTV", DYTV);
    expect_num_rel(cam, "RX", RX);
    expect_num_rel(cam, "RY", RY);
    expect_vec_rel(cam, "DXTF", DXTF);
    expect_vec_rel(cam, "DYTF", DYTF);
    expect_vec_rel(cam, "VV1", VV1);
    expect_vec_rel(cam, "VV0", VV0);
    expect_vec_rel(json_object_get(j, "ray"), "origin", c->Po);
    json_decref(j);
}

/* Cameras chosen to make a slip in a formula show: the lecture's own, an odd
 * and very wide screen (Tx/2 is not whole), a narrow angle, a tall screen
 * with a tilted UP. */
static const camera_in fixed_cameras[] = {
    {{4, 3, 10}, {0, 1, 0}, {0, 1, 0}, 60, 320, 240},
    {{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 60, 40, 30},
    {{-1, 2, -3}, {5, -1, 2}, {0, 1, 0}, 120, 33, 7},
    {{0.5, 0.25, 100}, {0, 0, 0}, {0, 1, 0}, 5, 17, 3},
    {{1, 1, 1}, {2, 3, 4}, {0.3, 1, -0.2}, 90, 9, 31},
};

Test(cli, camera_numbers_match_the_lecture)
{
    for (size_t i = 0; i < sizeof fixed_cameras / sizeof fixed_cameras[0]; i++) {
        const camera_in *c = &fixed_cameras[i];
        check_camera(c, NULL, 0, 0);
        check_camera(c, "--as-written", 1, 1);
        check_camera(c, "--errata=upside-down", 1, 0);
        check_camera(c, "--errata=square-screen", 0, 1);
        check_camera(c, "--errata=row-reset,corner-rays", 0, 0);
    }
}

/* A fixed-seed generator, so a failure names a camera that can be rerun. */
static uint64_t rng = 0x9e3779b97f4a7c15u;
static double uniform(double lo, double hi)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return lo + (hi - lo) * (double)(rng >> 11) / 9007199254740992.0;
}

Test(cli, camera_numbers_random_oblique)
{
    for (int n = 0; n < 12;) {
        camera_in c;
        c.Po = d3(uniform(-50, 50), uniform(-50, 50), uniform(-50, 50));
        c.Pa = d3(uniform(-50, 50), uniform(-50, 50), uniform(-50, 50));
        c.UP = d3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        c.alpha = uniform(1, 179);
        c.Tx = 1 + (int)uniform(0, 64);
        c.Ty = 1 + (int)uniform(0, 64);
        const dvec VV = dsub(c.Pa, c.Po);
        /* Far from VV ∥ UP, where DXTV would be mostly rounding. */
        if (dlen(dcross(VV, c.UP)) < 0.2 * dlen(VV) * dlen(c.UP) || dlen(VV) < 1)
            continue;
        check_camera(&c, NULL, 0, 0);
        check_camera(&c, "--as-written", 1, 1);
        n++;
    }
}

/* ---- bad input ------------------------------------------------------------- */

/* Scene texts that must be refused: what is wrong, and the text. */
static const struct {
    const char *what, *text;
} bad_scenes[] = {
    {"VV parallel to UP", "observer 0 5 0\ntarget 0 0 0\nangle 60\nscreen 40 30\nup 0 1 0\n"},
    {"Po = Pa", "observer 1 2 3\ntarget 1 2 3\nangle 60\nscreen 40 30\nup 0 1 0\n"},
    {"alpha 0", "observer 0 0 10\ntarget 0 0 0\nangle 0\nscreen 40 30\nup 0 1 0\n"},
    {"alpha 180", "observer 0 0 10\ntarget 0 0 0\nangle 180\nscreen 40 30\nup 0 1 0\n"},
    {"alpha -30", "observer 0 0 10\ntarget 0 0 0\nangle -30\nscreen 40 30\nup 0 1 0\n"},
    {"Tx 0", "observer 0 0 10\ntarget 0 0 0\nangle 60\nscreen 0 30\nup 0 1 0\n"},
    {"Ty 16385", "observer 0 0 10\ntarget 0 0 0\nangle 60\nscreen 40 16385\nup 0 1 0\n"},
    {"NaN", "observer 0 nan 10\ntarget 0 0 0\nangle 60\nscreen 40 30\nup 0 1 0\n"},
    {"infinity", "observer 0 0 1e99999\ntarget 0 0 0\nangle 60\nscreen 40 30\nup 0 1 0\n"},
    {"inf angle", "observer 0 0 10\ntarget 0 0 0\nangle inf\nscreen 40 30\nup 0 1 0\n"},
    {"UP zero", "observer 0 0 10\ntarget 0 0 0\nangle 60\nscreen 40 30\nup 0 0 0\n"},
    {"unknown statement", "observer 0 0 10\ntarget 0 0 0\nangle 60\nscreen 40 30\nspheer\n"},
    {"missing number", "observer 0 0\ntarget 0 0 0\nangle 60\nscreen 40 30\n"},
};

Test(cli, bad_scenes_exit_2_and_write_nothing)
{
    char outdir[256], out[300];
    snprintf(outdir, sizeof outdir, "%s/out", dir);
    snprintf(out, sizeof out, "%s/x.png", outdir);
    cr_assert_eq(mkdir(outdir, 0700), 0);
    for (size_t i = 0; i < sizeof bad_scenes / sizeof bad_scenes[0]; i++) {
        const char *p = write_file("bad.scene", bad_scenes[i].text);
        char scene[256];
        snprintf(scene, sizeof scene, "%s", p);
        run_result r = run("render", scene, "-o", out, NULL);
        cr_expect_eq(r.status, 2, "%s: render exit %d", bad_scenes[i].what, r.status);
        cr_expect(starts_with(r.err, scene) && strchr(r.err, '\n') == r.err + strlen(r.err) - 1,
                  "%s: the message should be one line starting with %s, got: %s",
                  bad_scenes[i].what, scene, r.err);
        cr_expect_eq(entries(outdir), 0, "%s: render wrote a file", bad_scenes[i].what);
        run_free(&r);

        r = run("trace", scene, "--pixel", "0,0", "--json", NULL);
        cr_expect_eq(r.status, 2, "%s: trace exit %d", bad_scenes[i].what, r.status);
        cr_expect(starts_with(r.err, scene), "%s: trace said: %s", bad_scenes[i].what, r.err);
        cr_expect_str_empty(r.out, "%s: trace printed something", bad_scenes[i].what);
        run_free(&r);
    }
    /* Camera errors point at the statement at fault: line 1 is "observer". */
    const char *p = write_file("bad.scene", bad_scenes[0].text);
    char want[300];
    snprintf(want, sizeof want, "%s:", p);
    run_result r = run("render", p, "-o", out, NULL);
    cr_expect(starts_with(r.err, want), "no line number: %s", r.err);
    run_free(&r);
}

Test(cli, missing_scene_file)
{
    char scene[256], out[256];
    snprintf(scene, sizeof scene, "%s/none.scene", dir);
    snprintf(out, sizeof out, "%s/x.png", dir);
    run_result r = run("render", scene, "-o", out, NULL);
    cr_expect_eq(r.status, 2);
    cr_expect(starts_with(r.err, scene), "got: %s", r.err);
    cr_expect_neq(access(out, F_OK), 0);
    run_free(&r);
    r = run("trace", scene, "--pixel", "0,0", NULL);
    cr_expect_eq(r.status, 2);
    cr_expect(starts_with(r.err, scene), "got: %s", r.err);
    run_free(&r);
}

Test(cli, pixel_outside_the_screen)
{
    const char *scene = write_file("a.scene", scene_text);
    static const char *const outside[] = {"40,0", "0,30", "-1,5", "5,-1", "100000,100000"};
    for (size_t i = 0; i < sizeof outside / sizeof outside[0]; i++) {
        run_result r = run("trace", scene, "--pixel", outside[i], NULL);
        cr_expect_eq(r.status, 2, "--pixel %s", outside[i]);
        cr_expect(starts_with(r.err, "raystep: --pixel ") && strstr(r.err, "outside the 40×30"),
                  "--pixel %s: %s", outside[i], r.err);
        cr_expect_str_empty(r.out);
        run_free(&r);
    }
    static const char *const malformed[] = {"3", "3,", ",4", "a,b", "3,4,5", "3;4"};
    for (size_t i = 0; i < sizeof malformed / sizeof malformed[0]; i++) {
        run_result r = run("trace", scene, "--pixel", malformed[i], NULL);
        cr_expect_eq(r.status, 2, "--pixel %s", malformed[i]);
        cr_expect(starts_with(r.err, "raystep: --pixel: "), "--pixel %s: %s", malformed[i],
                  r.err);
        run_free(&r);
    }
    run_result r = run("trace", scene, NULL);
    cr_expect_eq(r.status, 2, "no --pixel");
    run_free(&r);
    r = run("trace", scene, "--pixel", "39,29", NULL);
    cr_expect_eq(r.status, 0, "the last pixel is inside: %s", r.err);
    run_free(&r);
}

/* ---- the text trace, --help, --version -------------------------------------- */

Test(cli, trace_text_names_the_lecture)
{
    const char *scene = write_file("a.scene", scene_text);
    run_result r = run("trace", scene, "--pixel", "20,8", NULL);
    cr_assert_eq(r.status, 0, "%s", r.err);
    static const char *const names[] = {"Po", "Pa", "alpha", "Tx", "Ty", "UP", "VV ", "DXTV",
                                        "DYTV", "RX", "RY", "DXTF", "DYTF", "VV1", "VV0",
                                        "sphere", "#ff0000", "1 primary"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        cr_expect_not_null(strstr(r.out, names[i]), "the text trace lacks '%s'", names[i]);
    cr_expect_not_null(strstr(r.out, "VV × DXTV"), "the fixed DYTV formula:\n%s", r.out);
    cr_expect_null(strstr(r.out, "-0,"), "a negative zero is shown:\n%s", r.out);
    run_free(&r);
    r = run("trace", scene, "--pixel", "20,20", "--as-written", NULL);
    cr_assert_eq(r.status, 0, "%s", r.err);
    cr_expect_not_null(strstr(r.out, "DXTV × VV"), "the printed DYTV formula:\n%s", r.out);
    cr_expect_not_null(strstr(r.out, "#ff0000"), "as written, (20,20) sees the sphere");
    run_free(&r);
}

/* The readable trace in Portuguese, chosen by --lang or by LANG: the labels
 * translated, numbers with the decimal comma and "; " between components, the
 * lecture's names and formulas as they are; the JSON the same in every language. */
Test(cli, trace_text_in_portuguese)
{
    const char *scene = "scenes/lecture-16x12.scene";
    unsetenv("LANGUAGE");
    unsetenv("LC_ALL");
    unsetenv("LC_MESSAGES");
    setenv("LANG", "pt_BR.UTF-8", 1);
    run_result r = run("trace", scene, "--pixel", "8,6", NULL);
    cr_assert_eq(r.status, 0, "%s", r.err);
    static const char *const pt[] = {
        "Pixel (x, y) = (8, 6) de scenes/lecture-16x12.scene",
        "Os dados da aula",
        "  Po    = observador                       = (4; 3; 10)",
        /* DXTV = (10, 0, −4)/√116, hand-worked in test_camera.c */
        "  DXTV  = VV × UP / |VV × UP|              = (0,928477; 0; -0,371391)",
        "Objeto 1: esfera (quadrática estável",
        "  substituída  120,312·s² − 240·s + 119 = 0",
        "  raízes       s = 0,921765; s = 1,07304",
        "  escolhida    s = 0,921765: raiz mais próxima com s > 0",
        "  mais próximo objeto 1 (esfera); s = 0,921765",
        "  raios        1 primário, 0 de sombra, 0 de reflexão, 0 de refração",
    };
    for (size_t i = 0; i < sizeof pt / sizeof pt[0]; i++)
        cr_expect_not_null(strstr(r.out, pt[i]), "the Portuguese trace lacks '%s':\n%s", pt[i], r.out);
    static const char *const english[] = {"The lecture's data", "observer", "roots", "nearest",
                                          "primary", "0.928477"};
    for (size_t i = 0; i < sizeof english / sizeof english[0]; i++)
        cr_expect_null(strstr(r.out, english[i]), "English '%s' in the Portuguese trace", english[i]);
    run_result j = run("trace", scene, "--pixel", "8,6", "--json", NULL);
    unsetenv("LANG");
    run_result e = run("--lang", "en", "trace", scene, "--pixel", "8,6", "--json", NULL);
    run_result p = run("--lang", "pt", "trace", scene, "--pixel", "8,6", NULL);
    cr_expect_eq(j.status, 0);
    cr_expect_str_eq(j.out, e.out, "the JSON does not depend on the language");
    cr_expect_str_eq(p.out, r.out, "--lang pt and LANG=pt_BR.UTF-8 give the same trace");
    run_free(&r);
    run_free(&j);
    run_free(&e);
    run_free(&p);
}

Test(cli, help_and_version)
{
    run_result a = run("--help", NULL), b = run("-h", NULL), c = run("help", NULL);
    cr_expect_eq(a.status, 0);
    cr_expect_eq(b.status, 0);
    cr_expect_eq(c.status, 0);
    cr_expect_str_eq(a.out, b.out);
    cr_expect_str_eq(a.out, c.out);
    static const char *const words[] = {"raystep render SCENE -o OUT.png",
                                        "raystep trace SCENE --pixel X,Y",
                                        "debug",
                                        "--json",
                                        "--as-written",
                                        "--errata",
                                        "--stepping",
                                        "--formula",
                                        "row-reset",
                                        "upside-down",
                                        "square-screen",
                                        "corner-rays"};
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        cr_expect_not_null(strstr(a.out, words[i]), "--help lacks '%s'", words[i]);
    run_free(&a);
    run_free(&b);
    run_free(&c);

    run_result v = run("--version", NULL);
    cr_expect_eq(v.status, 0);
    cr_expect_str_eq(v.out, "raystep " RS_VERSION "\n");
    run_free(&v);

    run_result u = run("rendr", NULL);
    cr_expect_eq(u.status, 2, "a mistyped command");
    cr_expect(starts_with(u.err, "raystep: 'rendr'"), "got: %s", u.err);
    run_free(&u);
}

/* ---- effects ---------------------------------------------------------------- */

/* Two facing mirrors, as in tests/core/test_effects.c: DEPTH reflection rays
 * for every pixel, each one of them a record of the trace. */
static const char mirrors[] = "observer 0 0 0.5\ntarget 0.2 0.1 -1\nangle 60\nscreen 16 12\n"
                              "effects lambert shadows reflection 3\nlight position 0 0 0\n"
                              "plane point 0 0 -1 normal 0 0 1 color 0.2 0.2 0.2 reflect 0.9\n"
                              "plane point 0 0 1 normal 0 0 -1 color 0.2 0.2 0.2 reflect 0.9\n";

Test(cli, render_stats_counts_rays_by_kind)
{
    const char *scene = write_file("m.scene", mirrors);
    char png[128];
    snprintf(png, sizeof png, "%s/m.png", dir);
    run_result r = run("render", scene, "-o", png, "--stats", NULL);
    cr_assert_eq(r.status, 0, "%s", r.err);
    json_error_t je;
    json_t *j = json_loads(r.out, 0, &je);
    cr_assert_not_null(j, "--stats is not JSON: %s", je.text);
    KEYS(j, "scene", "Tx", "Ty", "rays", "time_ms", "tests", "lecture");
    json_t *rays = json_object_get(j, "rays");
    KEYS(rays, "primary", "shadow", "reflection", "refraction");
    cr_expect_eq(json_integer_value(json_object_get(rays, "primary")), 192);
    cr_expect_eq(json_integer_value(json_object_get(rays, "reflection")), 3 * 192);
    /* the light sits between the mirrors: every hit, primary or mirrored, faces it */
    cr_expect_eq(json_integer_value(json_object_get(rays, "shadow")), 4 * 192);
    cr_expect_eq(json_integer_value(json_object_get(rays, "refraction")), 0);
    /* N = 2 planes, no hierarchy: the lecture's loop tests each of the
     * 192 + 576 + 768 rays twice, and so does the engine, as no shadow ray
     * is blocked (the other mirror lies beyond the light) */
    json_t *lec = json_object_get(j, "lecture");
    KEYS(lec, "N", "primary", "tests");
    cr_expect_eq(json_integer_value(json_object_get(lec, "N")), 2);
    cr_expect_eq(json_integer_value(json_object_get(lec, "primary")), 192);
    cr_expect_eq(json_integer_value(json_object_get(lec, "tests")), 2 * (192 + 576 + 768));
    cr_expect_eq(json_integer_value(json_object_get(j, "tests")), 2 * (192 + 576 + 768));
    cr_expect(json_real_value(json_object_get(j, "time_ms")) >= 0);
    json_decref(j);
    run_free(&r);
}

/* time_ms is a measurement: written to the microsecond (at most three decimals),
 * never as the binary double's seventeen digits. */
Test(cli, render_stats_time_is_rounded)
{
    const char *scene = write_file("m.scene", mirrors);
    char png[128];
    snprintf(png, sizeof png, "%s/m.png", dir);
    run_result r = run("render", scene, "-o", png, "--stats", NULL);
    cr_assert_eq(r.status, 0, "%s", r.err);
    const char *t = strstr(r.out, "\"time_ms\":");
    cr_assert_not_null(t, "got: %s", r.out);
    t += strlen("\"time_ms\":");
    size_t whole = strspn(t, "0123456789");
    cr_assert(whole > 0, "got: %s", r.out);
    size_t decimals = t[whole] == '.' ? strspn(t + whole + 1, "0123456789") : 0;
    const char *end = t + whole + (t[whole] == '.' ? 1 + decimals : 0);
    cr_expect(*end == '}' || *end == ',', "time_ms is not a plain decimal: %s", r.out);
    cr_expect(decimals <= 3, "time_ms has %zu decimals: %s", decimals, r.out);
    run_free(&r);
}

Test(cli, trace_json_lists_each_secondary_ray)
{
    const char *scene = write_file("m.scene", mirrors);
    json_t *j = trace_json(scene, "8,6", NULL);
    json_t *rays = json_object_get(j, "rays");
    cr_expect_eq(json_integer_value(json_object_get(rays, "reflection")), 3);
    cr_expect_eq(json_integer_value(json_object_get(rays, "shadow")), 4);
    json_t *sec = json_object_get(j, "secondary");
    cr_assert_eq(json_array_size(sec), 7);
    /* shadow ray of the primary hit, then the mirror ray and its own shadow ray, ... */
    const char *kinds[7] = {"shadow", "reflection", "shadow", "reflection", "shadow", "reflection", "shadow"};
    for (int i = 0; i < 7; i++) {
        json_t *s = json_array_get(sec, i);
        cr_expect_str_eq(json_string_value(json_object_get(s, "kind")), kinds[i]);
        if (i % 2 == 0) {
            KEYS(s, "kind", "depth", "sample", "from", "origin", "direction", "hit", "s", "light",
                 "distance", "blocked");
            cr_expect(json_is_false(json_object_get(s, "blocked")));
        } else {
            /* mirrors alternate: the ray leaving plane 0 hits plane 1 and back */
            cr_expect_eq(json_integer_value(json_object_get(s, "from")), i / 2 % 2);
            cr_expect_eq(json_integer_value(json_object_get(s, "hit")), 1 - i / 2 % 2);
            cr_expect_eq(json_integer_value(json_object_get(s, "depth")), i / 2 + 1);
        }
    }
    json_decref(j);
}

Test(cli, effects_warnings_and_errors)
{
    char png[128];
    snprintf(png, sizeof png, "%s/w.png", dir);
    const char *scene = write_file("w.scene", "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 8 6\n"
                                              "sphere center 0 0 0 radius 1 transmit 0.5\n");
    run_result r = run("render", scene, "-o", png, NULL);
    cr_expect_eq(r.status, 0);
    char want[256];
    snprintf(want, sizeof want, "%s:5:30: warning: sphere: 'transmit' has no effect without "
                                "'effects refraction DEPTH'\n", scene);
    cr_expect_str_eq(r.err, want);
    cr_expect_eq(access(png, F_OK), 0, "the picture is written");
    run_free(&r);
    unlink(png);

    scene = write_file("x.scene", "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 8 6\n"
                                  "effects phong reflexion 2\n");
    r = run("render", scene, "-o", png, NULL);
    cr_expect_eq(r.status, 2);
    snprintf(want, sizeof want, "%s:5:15: effects: unknown effect 'reflexion' (did you mean "
                                "'reflection'?)\n", scene);
    cr_expect_str_eq(r.err, want);
    cr_expect_neq(access(png, F_OK), 0, "no picture from a bad scene");
    run_free(&r);
}
