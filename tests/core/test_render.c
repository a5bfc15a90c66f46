/*
 * test_render.c — the full-speed engine answers as the lecture's loop does:
 * the layout by kind and the bounding volume hierarchy find the same nearest
 * hit and the same shadow blockers as asking every object in turn, the
 * 8-bit sRGB thresholds pack as pow does, the checker's squares, and a frame
 * on many threads (cancelled or not) is the frame on one.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/accel.h"
#include "core/effects.h"
#include "core/fast/fast.h"
#include "core/render.h"
#include "prec.h"
#include "core/shade.h"

/* A deterministic generator, so a failure names a reproducible ray. */
static unsigned long long seed = 12345;
static real uniform(real lo, real hi)
{
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (real)(seed >> 11) / (real)(1ULL << 53);
}

/* n spheres scattered in a 20-unit cube (overlapping, touching, nested,
 * some of equal centre and radius so that hits tie), then a plane. */
static rs_scene many(int n)
{
    rs_scene s;
    memset(&s, 0, sizeof s);
    s.objects = calloc((size_t)n + 1, sizeof *s.objects);
    cr_assert(s.objects);
    for (int i = 0; i < n; i++) {
        rs_object *o = &s.objects[i];
        o->kind = RS_SPHERE;
        o->color = (rs_color){uniform(0, 1), uniform(0, 1), uniform(0, 1)};
        o->mat = rs_material_default();
        o->u.sphere.center = v3(uniform(-10, 10), uniform(-10, 10), uniform(-10, 10));
        o->u.sphere.radius = uniform((real)0.05, (real)1.5);
        if (i % 50 == 7) /* a twin of the sphere before: every hit ties */
            o->u.sphere = s.objects[i - 1].u.sphere;
    }
    rs_object *p = &s.objects[n];
    p->kind = RS_PLANE;
    p->mat = rs_material_default();
    p->u.plane.point = v3(0, -11, 0);
    p->u.plane.normal = v3(0, 1, 0);
    s.nobjects = n + 1;
    return s;
}

Test(render, hierarchy_finds_the_nearest_hit_and_blockers_of_asking_every_object)
{
    rs_scene s = many(1500);
    rs_accel A;
    cr_assert_eq(rs_accel_build(&A, &s), RS_OK);
    cr_assert_gt(A.nnodes, 1, "1500 spheres get a hierarchy");
    rs_fx_ctx t;
    cr_assert_eq(rs_fx_prepare(&t, &s, RS_FORMULA_STABLE, NULL), RS_OK);
    int hits = 0, blocked = 0;
    for (int i = 0; i < 20000; i++) {
        /* from outside and from inside the cloud, in every direction */
        const vec3 P = i % 2 ? v3(uniform(-30, 30), uniform(-30, 30), 30) : v3(uniform(-9, 9), uniform(-9, 9), uniform(-9, 9));
        const vec3 V = v3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        rs_hit a, b;
        /* as from the observer, and as leaving a surface */
        const real smin = i % 4 ? RS_S_MIN : RS_S_EYE;
        const int ka = rs_accel_nearest(&A, &s, P, V, smin, RS_FORMULA_STABLE, &a);
        const int kb = rs_scene_nearest(&s, P, V, smin, RS_FORMULA_STABLE, &b);
        cr_assert_eq(ka, kb, "ray %d: object %d, the lecture's loop %d", i, ka, kb);
        if (kb >= 0)
            cr_assert(a.s == b.s && same_reals(&a.normal, &b.normal, sizeof a.normal), "ray %d", i);
        hits += kb >= 0;
        const real dist = uniform(0, 25);
        const int ba = rs_accel_blocked(&A, &s, P, V, dist, RS_FORMULA_STABLE);
        const int bb = rs_fx_blocked(&t, P, V, dist);
        cr_assert_eq(ba, bb, "shadow ray %d", i);
        blocked += bb;
    }
    cr_expect(hits > 5000 && blocked > 2000, "the rays meet spheres: %d hits, %d blocked", hits, blocked);
    rs_fx_release(&t);
    rs_accel_free(&A);
    free(s.objects);
}

Test(render, filter_without_hierarchy_and_naive_formulas_agree_too)
{
    rs_scene s = many(200);
    rs_accel A;
    cr_assert_eq(rs_accel_build(&A, &s), RS_OK);
    cr_assert_eq(A.nnodes, 0, "200 spheres are filtered in one pass");
    for (int i = 0; i < 20000; i++) {
        const vec3 P = v3(uniform(-12, 12), uniform(-12, 12), uniform(-12, 12));
        const vec3 V = v3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        const rs_formula f = i % 3 ? RS_FORMULA_STABLE : RS_FORMULA_NAIVE;
        rs_hit a, b;
        const real smin = i % 2 ? RS_S_MIN : RS_S_EYE;
        cr_assert_eq(rs_accel_nearest(&A, &s, P, V, smin, f, &a), rs_scene_nearest(&s, P, V, smin, f, &b),
                     "ray %d (%s)", i, rs_formula_name(f));
    }
    rs_accel_free(&A);
    free(s.objects);
}

Test(render, boxes_visited_start_at_the_root)
{
    rs_scene s = many(1000);
    rs_accel A;
    cr_assert_eq(rs_accel_build(&A, &s), RS_OK);
    int out[64];
    /* straight through the cloud's middle: the root and some leaves */
    const int n = rs_accel_boxes_visited(&A, &s, v3(0, 0, 40), v3(0, 0, -1), RS_FORMULA_STABLE, out, 64);
    cr_assert_gt(n, 2);
    cr_expect_eq(out[0], 0, "the root is entered first");
    for (int i = 0; i < n && i < 64; i++)
        cr_expect(out[i] >= 0 && out[i] < A.nnodes);
    /* far off to the side, away from every box */
    cr_expect_eq(rs_accel_boxes_visited(&A, &s, v3(100, 100, 40), v3(0, 0, -1), RS_FORMULA_STABLE, out, 64), 0);
    rs_accel_free(&A);
    free(s.objects);
}

Test(render, srgb_thresholds_pack_as_pow_does)
{
    rs_scene s;
    memset(&s, 0, sizeof s);
    rs_accel A;
    cr_assert_eq(rs_accel_build(&A, &s), RS_OK);
    /* at every threshold and one step either side of it */
    for (int i = 1; i < 256; i++) {
        const real t = A.srgb8[i];
        const real v[3] = {t, r_next_after(t, (real)0), r_next_after(t, (real)2)};
        for (int j = 0; j < 3; j++) {
            const rs_color c = {v[j], v[j], v[j]};
            cr_assert_eq(rs_accel_pack_linear(&A, c), rs_color_pack_linear(c), "at %d, %d", i, j);
        }
    }
    for (int i = 0; i < 100000; i++) {
        const rs_color c = {uniform(-0.1, 1.1), uniform(0, 0.01), uniform(0, 1)};
        cr_assert_eq(rs_accel_pack_linear(&A, c), rs_color_pack_linear(c));
    }
    const rs_color odd = {NAN, INFINITY, -INFINITY};
    cr_expect_eq(rs_accel_pack_linear(&A, odd), rs_color_pack_linear(odd));
    cr_expect_eq(rs_accel_pack_linear(&A, odd), 0x00ff00u);
    rs_accel_free(&A);
}

Test(render, checker_squares_by_hand)
{
    rs_object o;
    memset(&o, 0, sizeof o);
    o.color = (rs_color){1, 0, 0};
    o.color2 = (rs_color){0, 0, 1};
    o.square = 2;
    cr_expect_eq(rs_object_odd(&o, v3(2.5, -4, 0.5)), 0, "no checker: always cor");
    o.checker = 1;
    /* ⌊x/2 + δ⌋ + ⌊y/2 + δ⌋ + ⌊z/2 + δ⌋ at y = −4: 0 − 2 + 0 even; 1 − 2 + 0 odd; −1 − 2 + 0 odd */
    cr_expect_eq(rs_object_odd(&o, v3(0.5, -4, 0.5)), 0);
    cr_expect_eq(rs_object_odd(&o, v3(2.5, -4, 0.5)), 1);
    cr_expect_eq(rs_object_odd(&o, v3(-0.5, -4, 0.5)), 1);
    cr_expect_eq(rs_object_odd(&o, v3(-0.5, -4, -0.5)), 0);
    /* a hit rounded just below the face y = −4 stays on the face's squares */
    cr_expect_eq(rs_object_odd(&o, v3(0.5, (real)-4.000000000001, 0.5)), 0);
    cr_expect(rs_object_color_at(&o, v3(2.5, -4, 0.5)).b == 1);
    cr_expect(rs_object_color_at(&o, v3(0.5, -4, 0.5)).r == 1);
}

Test(render, checker_and_square_are_parsed_and_checked)
{
    const char *ok = "observer 0 0 0\ntarget 0 0 -1\nangle 60\nscreen 8 6\n"
                     "plane point 0 -4 0 normal 0 1 0 color 1 0 0 checker 0 0 1 square 2\n";
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_parse(&s, ok, strlen(ok), "c.scene", &e), RS_OK, "%s", e.msg);
    cr_expect(s.objects[0].checker > 0 && s.objects[0].square == 2 && s.objects[0].color2.b == 1);
    cr_expect(s.accel != NULL, "the layout is built at load");
    rs_scene_free(&s);
    const char *bad = "observer 0 0 0\ntarget 0 0 -1\nangle 60\nscreen 8 6\n"
                      "plane point 0 -4 0 normal 0 1 0 checker 0 0 1 square 0\n";
    cr_assert_eq(rs_scene_parse(&s, bad, strlen(bad), "c.scene", &e), RS_ERR_PARSE);
    cr_expect_eq(e.line, 5);
    cr_expect_eq(e.col, 47);
    cr_expect_str_eq(e.msg, "plane: square 0 must be above 0");
}

/* The frame on n threads, with each reading's rows. */
static rs_image frame(const rs_scene *s, rs_reading r, int threads, atomic_int *done)
{
    rs_camera c;
    rs_image im;
    rs_error e;
    cr_assert_eq(rs_scene_camera(s, r, &c, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_image_init(&im, c.d.Tx, c.d.Ty, &e), RS_OK);
    const rs_render_opts o = {threads, done, NULL, 1};
    cr_assert_eq(rs_render_with(s, &c, RS_FORMULA_STABLE, &im, NULL, &o), RS_OK);
    return im;
}

Test(render, many_threads_draw_the_one_thread_frame_and_count_rows)
{
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_load(&s, "scenes/shadows.scene", &e), RS_OK, "%s", e.msg);
    const rs_reading readings[3] = {rs_reading_fixed(), rs_reading_as_written(),
                                    {0, RS_STEPPING_INCREMENTAL}};
    for (int r = 0; r < 3; r++) {
        rs_image one = frame(&s, readings[r], 1, NULL);
        for (int n = 2; n <= 7; n += 5) {
            atomic_int done;
            atomic_init(&done, 0);
            rs_image many_im = frame(&s, readings[r], n, &done);
            cr_expect_eq(memcmp(one.px, many_im.px, (size_t)one.w * (size_t)one.h * 4), 0,
                         "reading %d on %d threads", r, n);
            cr_expect_eq(atomic_load(&done), one.h, "every row counted once");
            rs_image_free(&many_im);
        }
        rs_image_free(&one);
    }
    rs_scene_free(&s);
}

Test(render, a_cancelled_frame_stops_before_its_rows)
{
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_load(&s, "scenes/lecture.scene", &e), RS_OK, "%s", e.msg);
    rs_camera c;
    rs_image im;
    cr_assert_eq(rs_scene_camera(&s, rs_reading_fixed(), &c, &e), RS_OK);
    cr_assert_eq(rs_image_init(&im, c.d.Tx, c.d.Ty, &e), RS_OK);
    atomic_int cancel, done;
    atomic_init(&cancel, 1);
    atomic_init(&done, 0);
    const rs_render_opts o = {2, &done, &cancel, 1};
    cr_assert_eq(rs_render_with(&s, &c, RS_FORMULA_STABLE, &im, NULL, &o), RS_OK);
    cr_expect_eq(atomic_load(&done), 0, "no row is drawn once cancelled");
    rs_image_free(&im);
    rs_scene_free(&s);
}

/* A camera of Tx × Ty pixels, for the count of threads alone. */
static rs_camera screen_of(int Tx, int Ty)
{
    rs_camera c;
    memset(&c, 0, sizeof c);
    c.d.Tx = Tx;
    c.d.Ty = Ty;
    return c;
}

Test(render, a_small_frame_runs_on_fewer_threads)
{
    /* 320 × 240 = 76 800 samples hold two threads of 32 768 and not three */
    rs_camera c = screen_of(320, 240);
    cr_expect_eq(rs_render_threads(2, &c, 1, 0), 2);
    cr_expect_eq(rs_render_threads(8, &c, 1, 0), 2);
    /* 64 × 4 = 256 samples: one thread, however many are asked */
    c = screen_of(64, 4);
    cr_expect_eq(rs_render_threads(2, &c, 1, 0), 1);
    cr_expect_eq(rs_render_threads(1, &c, 1, 0), 1);
    /* antialiasing 2: 160 × 120 × 4 = 76 800 samples, two threads */
    c = screen_of(160, 120);
    cr_expect_eq(rs_render_threads(4, &c, 2, 0), 2);
    cr_expect_eq(rs_render_threads(4, &c, 1, 0), 1);
    /* 1920 × 1080: every thread asked, up to 63 (2 073 600 / 32 768 = 63.3) */
    c = screen_of(1920, 1080);
    cr_expect_eq(rs_render_threads(3, &c, 1, 0), 3);
    cr_expect_eq(rs_render_threads(100, &c, 1, 0), 63);
    /* a minimum of 1 sample: one thread a row at most, as before */
    c = screen_of(64, 4);
    cr_expect_eq(rs_render_threads(7, &c, 1, 1), 4);
    cr_expect_eq(rs_render_threads(0, &c, 1, 1), 1);
}
