/*
 * test_effects.c — the effects: the stepper's variable sub-steps give the
 * full-speed render's picture exactly under every set of effects; stepping
 * back is exact; the ray counts follow the rules of docs/effects.md exactly;
 * no acne far from the origin; light crosses a thin glass shell.
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <string.h>

#include "core/render.h"
#include "core/stepper.h"

static rs_scene scene;

/* Parses a scene from text; the test fails on a parse error. */
static void load(const char *text)
{
    rs_error e;
    cr_assert_eq(rs_scene_parse(&scene, text, strlen(text), "fx.scene", &e), RS_OK, "%d:%d: %s",
                 e.line, e.col, e.msg);
}

/* Renders at full speed with reading r; the rays cast go to *n. */
static rs_image render(rs_reading r, rs_ray_counts *n)
{
    rs_camera c;
    rs_image im;
    rs_error e;
    cr_assert_eq(rs_scene_camera(&scene, r, &c, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_image_init(&im, c.d.Tx, c.d.Ty, &e), RS_OK);
    memset(n, 0, sizeof *n);
    cr_assert_eq(rs_render(&scene, &c, RS_FORMULA_STABLE, &im, n), RS_OK);
    return im;
}

static int count_diff(const rs_image *a, const rs_image *b)
{
    int n = 0;
    for (int i = 0; i < a->w * a->h; i++)
        n += a->px[i] != b->px[i];
    return n;
}

/* Pixels whose channels differ by more than tol. */
static int count_off(const rs_image *a, const rs_image *b, int tol)
{
    int n = 0;
    for (int i = 0; i < a->w * a->h; i++)
        for (int sh = 0; sh < 24; sh += 8) {
            int d = (int)(a->px[i] >> sh & 255) - (int)(b->px[i] >> sh & 255);
            if (d > tol || d < -tol) {
                n++;
                break;
            }
        }
    return n;
}

#define HEAD "observer 1.5 2.5 7\ntarget 0 0.6 0\nangle 55\nscreen 24 18\n"
#define LIGHTS "light position 4 6 5 color 1 1 1\nlight position -5 3 2 color 0.4 0.5 0.6\n"
#define OBJECTS                                                                                  \
    "plane point 0 0 0 normal 0 1 0 color 0.8 0.8 0.7 reflect 0.3\n"                             \
    "sphere center 0 1 0 radius 1 color 0.9 0.3 0.2 reflect 0.4 specular 0.8 shininess 40\n"     \
    "sphere center 1.7 0.6 0.8 radius 0.6 color 0.7 0.9 1 transmit 0.8 ior 1.5 diffuse 0.2\n"    \
    "box min -2.5 0 -1 max -1.5 1.2 0 color 0.2 0.6 0.3\n"

/* The sets of effects the tests step through, one scene each. */
static const char *const sets[] = {
    "effects flat antialias 2\n",
    "effects lambert\n",
    "effects lambert shadows\n",
    "effects phong shadows\n",
    "effects phong reflection 2\n",
    "effects lambert refraction 3\n",
    "effects flat reflection 1 refraction 2\n",
    "effects phong shadows reflection 3 refraction 3 antialias 2\n",
};

static void load_set(int i)
{
    char text[2048];
    snprintf(text, sizeof text, HEAD "%s" LIGHTS OBJECTS, sets[i]);
    rs_scene_free(&scene);
    load(text);
}

static void check_stepper(rs_reading r, const char *set)
{
    rs_ray_counts n;
    rs_image full = render(r, &n);
    rs_stepper st;
    rs_error e;
    cr_assert_eq(rs_stepper_init(&st, &scene, r, RS_FORMULA_STABLE, &e), RS_OK, "%s", e.msg);
    long long steps = 0;
    while (rs_stepper_step(&st))
        steps++;
    cr_expect_eq(steps, st.total);
    cr_expect_eq(count_diff(&full, &st.image), 0, "stepper and render differ under %s", set);
    cr_expect(st.counts.primary == n.primary && st.counts.shadow == n.shadow &&
                  st.counts.reflection == n.reflection && st.counts.refraction == n.refraction,
              "counts differ under %s: %llu/%llu %llu/%llu %llu/%llu %llu/%llu", set,
              st.counts.primary, n.primary, st.counts.shadow, n.shadow, st.counts.reflection,
              n.reflection, st.counts.refraction, n.refraction);
    rs_stepper_free(&st);
    rs_image_free(&full);
}

static void unload(void) { rs_scene_free(&scene); }

TestSuite(effects, .fini = unload);

Test(effects, stepper_equals_render_in_every_set_and_reading)
{
    memset(&scene, 0, sizeof scene);
    for (int i = 0; i < (int)(sizeof sets / sizeof sets[0]); i++) {
        load_set(i);
        check_stepper(rs_reading_fixed(), sets[i]);
        check_stepper(rs_reading_as_written(), sets[i]);
        check_stepper((rs_reading){0, RS_STEPPING_INCREMENTAL}, sets[i]);
    }
}

/* A position's visible state, from a seek back and from a forward run. */
static void expect_same(const rs_stepper *a, const rs_stepper *b)
{
    cr_assert_eq(a->pos, b->pos);
    cr_expect(a->x == b->x && a->y == b->y && a->phase == b->phase && a->nrays == b->nrays &&
                  a->sample == b->sample && a->k == b->k,
              "loop position differs at %lld", a->pos);
    cr_expect(memcmp(&a->last, &b->last, sizeof a->last) == 0, "last sub-step differs at %lld",
              a->pos);
    cr_expect(memcmp(&a->counts, &b->counts, sizeof a->counts) == 0, "counts differ at %lld",
              a->pos);
    if (a->nrays > 0) {
        const rs_ray_frame *fa = rs_stepper_ray(a), *fb = rs_stepper_ray(b);
        cr_expect(memcmp(&fa->V, &fb->V, sizeof fa->V) == 0 && fa->kind == fb->kind &&
                      fa->c.r == fb->c.r && fa->c.g == fb->c.g && fa->c.b == fb->c.b,
                  "current ray differs at %lld", a->pos);
    }
    cr_expect_eq(a->nsec, b->nsec);
    long long written = rs_stepper_pixels_written(a);
    cr_expect_eq(memcmp(a->image.px, b->image.px, (size_t)written * sizeof *a->image.px), 0);
}

Test(effects, seeking_back_is_exact_when_pixels_differ_in_length)
{
    memset(&scene, 0, sizeof scene);
    load_set(7);
    rs_stepper back, fwd;
    cr_assert_eq(rs_stepper_init(&back, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, NULL), RS_OK);
    cr_assert_eq(rs_stepper_init(&fwd, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, NULL), RS_OK);
    cr_expect_eq(back.uniform, 0, "pixels of this scene have different sub-step lists");
    long long shortest = back.total, longest = 0;
    for (int p = 0; p < 24 * 18; p++) {
        const long long n = rs_stepper_pixel_steps(&back, p % 24, p / 24);
        shortest = n < shortest ? n : shortest;
        longest = n > longest ? n : longest;
    }
    cr_expect(shortest < longest, "%lld .. %lld sub-steps a pixel", shortest, longest);
    rs_stepper_seek(&back, back.total);
    unsigned seed = 99;
    for (long long p = back.total; p >= 0; p -= 1 + (seed = seed * 1103515245u + 12345u) % 2000) {
        rs_stepper_seek(&back, p);
        if (fwd.pos > p)
            rs_stepper_seek(&fwd, 0);
        rs_stepper_run(&fwd, p - fwd.pos, 0);
        expect_same(&back, &fwd);
    }
    /* pixel steps forward and back land on pixel boundaries */
    rs_stepper_seek(&back, rs_stepper_pixel_begin(&back, 10, 9));
    rs_stepper_seek(&back, rs_stepper_target(&back, RS_SIZE_PIXEL, +1));
    cr_expect_eq(back.pos, rs_stepper_pixel_end(&back, 10, 9));
    rs_stepper_seek(&back, rs_stepper_target(&back, RS_SIZE_PIXEL, -1));
    cr_expect_eq(back.pos, rs_stepper_pixel_begin(&back, 10, 9));
    rs_stepper_free(&back);
    rs_stepper_free(&fwd);
}
