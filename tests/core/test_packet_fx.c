/*
 * test_packet_fx.c — the effects in packets (src/core/fast/packet_fx.h) give
 * the tracers' colours bit for bit: every pixel's linear colour, before it
 * is packed to 8 bits, against the effects tracer's own sum for the same
 * pixel, in every set of effects and in nine readings, with the rays each
 * kind casts counted alike; and whole frames against the stepper at widths
 * the packet width does not divide. Built in double (the suite's
 * precision) and in float (Makefile: HARD_BIN).
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <string.h>

#include "core/effects.h"
#include "core/fast/packet_fx.h"
#include "core/render.h"
#include "core/stepper.h"

static rs_scene scene;

static void unload(void) { rs_scene_free(&scene); }

TestSuite(packet_fx, .fini = unload);

/* The readings a frame is checked in: fixed, each slip, each stepping. */
static rs_reading readings(int i)
{
    static const rs_reading r[] = {
        {0, RS_STEPPING_DIRECT},
        {0, RS_STEPPING_INCREMENTAL},
        {0, RS_STEPPING_KAHAN},
        {RS_SLIP_ROW_RESET, RS_STEPPING_INCREMENTAL},
        {RS_SLIP_ROW_RESET, RS_STEPPING_DIRECT},
        {RS_SLIP_UPSIDE_DOWN, RS_STEPPING_DIRECT},
        {RS_SLIP_SQUARE_SCREEN, RS_STEPPING_DIRECT},
        {RS_SLIP_CORNER_RAYS, RS_STEPPING_KAHAN},
        {RS_SLIP_ALL, RS_STEPPING_INCREMENTAL},
    };
    return r[i];
}
#define NREADINGS 9

static void load_text(const char *text)
{
    rs_error e;
    rs_scene_free(&scene);
    memset(&scene, 0, sizeof scene);
    cr_assert_eq(rs_scene_parse(&scene, text, strlen(text), "fx.scene", &e), RS_OK, "%d:%d: %s",
                 e.line, e.col, e.msg);
}

/* A checkered mirror floor, a mirror ball with a highlight, a glass ball
 * (rays inside it, total internal reflection at its rim), a glass ball
 * inside the first glass (media nested two deep), a mirror box and a glass
 * box (boxes in lanes of their own: rays inside one leave by its far
 * face), a cone (a kind asked ray by ray, which bounds its own X, so its
 * secondary rays start 2·err off it), and a third light beside the mirror
 * box, whose shadow rays run towards the box and stop short of it. */
#define HEAD "observer 1.5 2.5 7\ntarget 0 0.6 0\nangle 55\n"
#define LIGHTS "light position 4 6 5 color 1 1 1\nlight position -5 3 2 color 0.4 0.5 0.6\n" \
    "light position -1.3 0.5 -0.4 color 0.3 0.3 0.2\n"
#define OBJECTS                                                                                  \
    "plane point 0 0 0 normal 0 1 0 color 0.8 0.8 0.7 checker 0.3 0.3 0.5 square 0.5 reflect 0.3\n" \
    "sphere center 0 1 0 radius 1 color 0.9 0.3 0.2 reflect 0.4 specular 0.8 shininess 40\n"     \
    "sphere center 1.7 0.6 0.8 radius 0.6 color 0.7 0.9 1 transmit 0.8 ior 1.5 diffuse 0.2\n"    \
    "sphere center 1.7 0.6 0.8 radius 0.25 color 1 1 1 transmit 0.5 ior 1.9 specular 0\n"       \
    "box min -2.5 0 -1 max -1.5 1.2 0 color 0.2 0.6 0.3 reflect 0.5\n"                          \
    "box min 0.3 0 1.6 max 1.1 0.7 2.4 color 0.6 0.6 0.9 transmit 0.7 ior 1.3\n"                  \
    "cone apex -0.6 1.1 2 axis 0 -1 0 radius 0.4 height 1 color 0.9 0.8 0.1 transmit 0.3 ior 1.3\n"

/* Every set of effects that has a tracer (effects_render.c). */
static const char *const sets[] = {
    "effects lambert\n",
    "effects lambert shadows\n",
    "effects phong\n",
    "effects phong shadows\n",
    "effects phong reflection 2\n",
    "effects lambert refraction 3\n",
    "effects phong refraction 2\n",
    "effects flat reflection 1 refraction 2\n",
    "effects flat refraction 4 antialias 3\n",
    "effects lambert shadows reflection 2 antialias 2\n",
    "effects phong shadows reflection 3 refraction 3 antialias 2\n",
};
#define NSETS (int)(sizeof sets / sizeof sets[0])

static void load_set(int i, int Tx, int Ty)
{
    char text[2048];
    snprintf(text, sizeof text, HEAD "screen %d %d\n%s" LIGHTS OBJECTS, Tx, Ty, sets[i]);
    load_text(text);
}

#if !defined(RS_REAL_LONG) && !defined(RS_REAL_QUAD)
/* V at the start of each row, as the reading's loop reaches it. */
static vec3 row_start(const rs_camera *c, int y, vec3 *start, vec3 *comp_row)
{
    if (c->reading.stepping == RS_STEPPING_DIRECT)
        return c->S;
    const vec3 here = *start;
    vec3 V = here, comp = {0, 0, 0};
    for (int x = 0; x < c->d.Tx; x++)
        V = rs_camera_step(c, V, &comp);
    *start = rs_camera_next_row_step(c, V, here, comp_row);
    (void)y;
    return here;
}

static int same(real a, real b) { return memcmp(&a, &b, sizeof a) == 0; }
#endif

/* Every pixel's linear colour from the packets against the tracer's sum
 * of its samples (render.c's loop for effects), and the rays cast. Returns
 * the pixels that differ. */
static int check_linear(rs_reading r, const char *what)
{
    rs_camera c;
    rs_error e;
    cr_assert_eq(rs_scene_camera(&scene, r, &c, &e), RS_OK, "%s", e.msg);
    const rs_accel *A = scene.accel;
#if defined(RS_REAL_LONG) || defined(RS_REAL_QUAD)
    cr_assert(!rs_packet_fx_serves(&scene, A, &c, RS_FORMULA_STABLE), "%s: no packets here", what);
    return 0;
#else
    cr_assert(rs_packet_fx_serves(&scene, A, &c, RS_FORMULA_STABLE), "%s is drawn in packets", what);
    rs_packet_frame F;
    rs_packet_fx X;
    cr_assert_eq(rs_packet_prepare(&F, &scene, A, &c), RS_OK);
    cr_assert_eq(rs_packet_fx_prepare(&X, &F), RS_OK);
    rs_fx_ctx t;
    rs_ray_counts want = {0, 0, 0, 0}, got = {0, 0, 0, 0};
    cr_assert_eq(rs_fx_prepare(&t, &scene, RS_FORMULA_STABLE, &want), RS_OK);
    t.accel = A;
    const rs_fx_trace_fn trace = rs_fx_tracer(&scene.effects);
    const int Tx = c.d.Tx, N = rs_fx_samples(&scene.effects);
    const real inv = 1 / (real)(N * N);
    const rs_media air = {0, {0}};
    real lr[256], lg[256], lb[256];
    cr_assert(Tx <= 256);
    rs_fx_scratch sc = {NULL, NULL, NULL, 0};
    vec3 start = c.S, comp_row = {0, 0, 0};
    int diff = 0;
    for (int y = 0; y < c.d.Ty; y++) {
        const vec3 V0 = row_start(&c, y, &start, &comp_row);
        cr_assert_eq(rs_packet_fx_row_linear(&X, &sc, y, V0, lr, lg, lb, &got), RS_OK);
        vec3 V = V0, comp = {0, 0, 0};
        for (int x = 0; x < Tx; x++) {
            if (c.reading.stepping == RS_STEPPING_DIRECT)
                V = rs_camera_ray(&c, x, y);
            rs_color sum = {0, 0, 0};
            if (N == 1) {
                sum = trace(&t, c.d.Po, V, 0, 0, &air);
            } else {
                for (int j = 0; j < N; j++)
                    for (int i = 0; i < N; i++)
                        sum = rs_rgb_add(sum, trace(&t, c.d.Po, rs_fx_sample(&c, V, i, j, N), 0, 0,
                                                    &air));
                sum = rs_rgb_scale(sum, inv);
            }
            if (!same(sum.r, lr[x]) || !same(sum.g, lg[x]) || !same(sum.b, lb[x])) {
                if (diff == 0)
                    cr_log_error("%s: first pixel (%d, %d): %.17g %.17g %.17g against %.17g %.17g %.17g",
                                 what, x, y, (double)lr[x], (double)lg[x], (double)lb[x],
                                 (double)sum.r, (double)sum.g, (double)sum.b);
                diff++;
            }
            if (c.reading.stepping != RS_STEPPING_DIRECT)
                V = rs_camera_step(&c, V, &comp);
        }
    }
    char slips[64];
    rs_errata_format(r.errata, slips, sizeof slips);
    cr_expect_eq(diff, 0, "%s, %s, %s: %d pixels differ", what, slips,
                 rs_stepping_name(r.stepping), diff);
    cr_expect(got.shadow == want.shadow && got.reflection == want.reflection &&
                  got.refraction == want.refraction,
              "%s: shadow %llu/%llu, reflection %llu/%llu, refraction %llu/%llu", what, got.shadow,
              want.shadow, got.reflection, want.reflection, got.refraction, want.refraction);
    rs_fx_scratch_free(&sc);
    rs_fx_release(&t);
    rs_packet_fx_release(&X);
    rs_packet_release(&F);
    return diff;
#endif
}

Test(packet_fx, every_set_of_effects_equals_the_tracer_in_every_reading)
{
    for (int i = 0; i < NSETS; i++) {
        load_set(i, 45, 9);
        for (int k = 0; k < NREADINGS; k++)
            check_linear(readings(k), sets[i]);
    }
}

/* The scene casts what the test means it to: mirror, refracted and shadow
 * rays, each a good share of the frame, so that the comparison above is
 * not of background alone. */
Test(packet_fx, the_scene_casts_every_kind_of_ray)
{
    load_set(NSETS - 1, 45, 9);
    rs_camera c;
    cr_assert_eq(rs_scene_camera(&scene, rs_reading_fixed(), &c, NULL), RS_OK);
    rs_image im;
    cr_assert_eq(rs_image_init(&im, c.d.Tx, c.d.Ty, NULL), RS_OK);
    rs_ray_counts n = {0, 0, 0, 0};
    cr_assert_eq(rs_render_with(&scene, &c, RS_FORMULA_STABLE, &im, &n, NULL), RS_OK);
    cr_expect_eq(n.primary, 45u * 9u * 4u);
    cr_expect(n.reflection > n.primary / 10 && n.refraction > n.primary / 20 &&
                  n.shadow > n.primary,
              "reflection %llu, refraction %llu, shadow %llu", n.reflection, n.refraction, n.shadow);
    rs_image_free(&im);
}

/* Whole frames on three threads against the stepper, pixel for pixel and
 * ray count for ray count, at widths below, between and past the packet
 * width. */
static void check_stepper(int set, int Tx, int Ty, rs_reading r)
{
    load_set(set, Tx, Ty);
    rs_camera c;
    rs_image im;
    rs_error e;
    cr_assert_eq(rs_scene_camera(&scene, r, &c, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_image_init(&im, Tx, Ty, &e), RS_OK);
    rs_ray_counts n = {0, 0, 0, 0};
    const rs_render_opts o = {3, NULL, NULL, 1}; /* every thread, however small the frame */
    cr_assert_eq(rs_render_with(&scene, &c, RS_FORMULA_STABLE, &im, &n, &o), RS_OK);
    rs_stepper st;
    cr_assert_eq(rs_stepper_init(&st, &scene, r, RS_FORMULA_STABLE, &e), RS_OK, "%s", e.msg);
    while (rs_stepper_step(&st))
        ;
    int diff = 0;
    for (int i = 0; i < Tx * Ty; i++)
        diff += im.px[i] != st.image.px[i];
    cr_expect_eq(diff, 0, "%s %d×%d, %s: %d pixels differ", sets[set], Tx, Ty,
                 rs_stepping_name(r.stepping), diff);
    cr_expect(n.primary == st.counts.primary && n.shadow == st.counts.shadow &&
                  n.reflection == st.counts.reflection && n.refraction == st.counts.refraction,
              "%s %d×%d: counts differ", sets[set], Tx, Ty);
    rs_stepper_free(&st);
    rs_image_free(&im);
}

Test(packet_fx, frames_equal_the_stepper)
{
    static const int sizes[][2] = {{1, 5}, {31, 2}, {33, 3}, {70, 2}};
    for (int i = 0; i < 4; i++)
        check_stepper(NSETS - 1, sizes[i][0], sizes[i][1], readings(i * 2));
    check_stepper(3, 65, 4, readings(8));
}
