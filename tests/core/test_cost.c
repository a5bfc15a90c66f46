/*
 * test_cost.c — what a frame cost (core/cost.h): the counting pass's rays
 * are the render's, ray kind by ray kind; without a hierarchy every ray of a
 * flat scene tests every object (Tx·Ty·N in all, N at every pixel); with
 * one, no pixel tests more than the lecture's loop, a ray that misses the
 * hierarchy's outer box tests nothing, and the boxes the counted walk opens
 * are those the engine's own walk lists (rs_accel_boxes_visited).
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/accel.h"
#include "core/cost.h"
#include "core/render.h"

/* Parses text into *s and builds its camera in reading r. */
static void load(const char *text, rs_reading r, rs_scene *s, rs_camera *c)
{
    rs_error e;
    cr_assert_eq(rs_scene_parse(s, text, strlen(text), "t.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_scene_camera(s, r, c, &e), RS_OK, "%s", e.msg);
}

/* The render's rays of s through c. */
static rs_ray_counts rendered(const rs_scene *s, const rs_camera *c)
{
    rs_image im;
    rs_error e;
    cr_assert_eq(rs_image_init(&im, c->d.Tx, c->d.Ty, &e), RS_OK);
    rs_ray_counts n = {0, 0, 0, 0};
    cr_assert_eq(rs_render(s, c, RS_FORMULA_STABLE, &im, &n), RS_OK);
    rs_image_free(&im);
    return n;
}

static void same_rays(const rs_ray_counts *a, const rs_ray_counts *b)
{
    cr_assert_eq(a->primary, b->primary, "primary: %llu counted, %llu rendered", a->primary, b->primary);
    cr_assert_eq(a->shadow, b->shadow, "shadow: %llu counted, %llu rendered", a->shadow, b->shadow);
    cr_assert_eq(a->reflection, b->reflection, "reflection: %llu, %llu", a->reflection, b->reflection);
    cr_assert_eq(a->refraction, b->refraction, "refraction: %llu, %llu", a->refraction, b->refraction);
}

/* The map's pixels add up to its totals, and each pixel's lecture count
 * (its rays times N) to the lecture's. */
static void sums_hold(const rs_cost_map *m)
{
    unsigned long long t = 0, b = 0, lec = 0;
    for (size_t i = 0; i < (size_t)m->Tx * (size_t)m->Ty; i++) {
        t += m->tests[i];
        b += m->boxes[i];
        lec += (unsigned long long)m->rays[i] * (unsigned long long)m->N;
    }
    cr_assert_eq(t, m->tests_total);
    cr_assert_eq(b, m->boxes_total);
    cr_assert_eq(lec, m->lecture_tests);
}

/* The lecture's scene on 16 × 12: a plane and three spheres, N = 4. */
static const char lecture[] = "observer 4 3 10\ntarget 0 1 0\nangle 60\nscreen 16 12\nup 0 1 0\n"
                              "plane point 0 0 0 normal 0 1 0 color 0.5 0.5 0.5\n"
                              "sphere center 0 1 0 radius 1 color 1 0 0\n"
                              "sphere center 2 0.5 1 radius 0.5 color 0 1 0\n"
                              "sphere center -2 0.7 -1 radius 0.7 color 0 0 1\n";

Test(cost, a_flat_scene_without_a_hierarchy_tests_every_object_for_every_pixel)
{
    const rs_stepping st[] = {RS_STEPPING_DIRECT, RS_STEPPING_INCREMENTAL};
    for (int r = 0; r < 2; r++) {
        rs_scene s;
        rs_camera c;
        rs_reading rd = rs_reading_fixed();
        rd.stepping = st[r];
        load(lecture, rd, &s, &c);
        rs_cost_map m;
        cr_assert_eq(rs_cost_frame(&s, &c, RS_FORMULA_STABLE, &m), RS_OK);
        cr_assert_eq(m.N, 4);
        cr_assert_eq(m.bvh, 0);
        /* Tx·Ty·N = 16 × 12 × 4, the count of lesson 13 */
        cr_assert_eq(m.tests_total, 768ULL);
        cr_assert_eq(m.lecture_tests, 768ULL);
        cr_assert_eq(m.lecture_primary, 192ULL);
        cr_assert_eq(m.boxes_total, 0ULL);
        for (int i = 0; i < 192; i++) {
            cr_assert_eq(m.tests[i], 4u, "pixel %d", i);
            cr_assert_eq(m.rays[i], 1u, "pixel %d", i);
        }
        const rs_ray_counts n = rendered(&s, &c);
        same_rays(&m.rays_total, &n);
        sums_hold(&m);
        rs_cost_map_free(&m);
        rs_scene_free(&s);
    }
}

Test(cost, the_effects_cast_the_rays_the_render_casts_and_test_no_more_than_the_lecture)
{
    /* every effect: a mirror plane, a mirror sphere, a glass ball (total
     * internal reflection inside it), two lights with shadows, 2 × 2 samples */
    static const char fx[] = "observer 0 2 7\ntarget 0 0.7 0\nangle 50\nscreen 40 30\n"
                             "effects phong shadows reflection 3 refraction 4 antialias 2\n"
                             "light position 5 8 6 color 1 1 1\nlight position -6 4 3 color 0.5 0.4 0.3\n"
                             "plane point 0 0 0 normal 0 1 0 color 0.7 0.7 0.6 reflect 0.2\n"
                             "sphere center -0.9 1 0 radius 1 color 0.2 0.2 0.2 reflect 0.8\n"
                             "sphere center 1.2 0.7 1.2 radius 0.7 color 0 0 0 transmit 0.9 ior 1.5\n"
                             "box min 0.6 0 -1.6 max 1.8 1.4 -0.6 color 0.9 0.6 0\n";
    rs_scene s;
    rs_camera c;
    load(fx, rs_reading_fixed(), &s, &c);
    rs_cost_map m;
    cr_assert_eq(rs_cost_frame(&s, &c, RS_FORMULA_STABLE, &m), RS_OK);
    const rs_ray_counts n = rendered(&s, &c);
    same_rays(&m.rays_total, &n);
    cr_assert_eq(m.samples, 4);
    cr_assert_eq(m.lecture_primary, 40ULL * 30 * 4, "Tx·Ty·N² primary rays");
    cr_assert(n.shadow > 0 && n.reflection > 0 && n.refraction > 0, "every effect casts");
    const unsigned long long rays = n.primary + n.shadow + n.reflection + n.refraction;
    cr_assert_eq(m.lecture_tests, rays * 4, "each ray asks all 4 objects in the lecture's loop");
    sums_hold(&m);
    /* a shadow ray stops at its first blocker, so a pixel may test fewer,
     * never more, and the frame fewer in all */
    for (size_t i = 0; i < 1200; i++)
        cr_assert_leq(m.tests[i], m.rays[i] * 4u, "pixel %zu", i);
    cr_assert_lt(m.tests_total, m.lecture_tests);
    rs_cost_map_free(&m);
    rs_scene_free(&s);
}

/* 24 × 24 spheres of radius 0.4 on a grid in the plane y = 0.4, seen from
 * above and in front, with (plane = 1) or without a floor under them. */
static char *grid_scene(int plane, int lit)
{
    char *t = malloc(1 << 16);
    cr_assert(t);
    int n = snprintf(t, 1 << 16, "observer 0 12 30\ntarget 0 0 0\nangle 60\nscreen 48 36\nup 0 1 0\n%s%s",
                     lit ? "effects lambert shadows\nlight position 10 30 20 color 1 1 1\n" : "",
                     plane ? "plane point 0 0 0 normal 0 1 0 color 0.5 0.5 0.5\n" : "");
    for (int j = 0; j < 24; j++)
        for (int i = 0; i < 24; i++)
            n += snprintf(t + n, (size_t)(1 << 16) - (size_t)n, "sphere center %g 0.4 %g radius 0.4 color 1 0 0\n",
                          i - 11.5, j - 11.5);
    return t;
}

Test(cost, with_a_hierarchy_no_pixel_tests_more_than_the_lecture)
{
    for (int lit = 0; lit < 2; lit++) {
        char *text = grid_scene(1, lit);
        rs_scene s;
        rs_camera c;
        load(text, rs_reading_fixed(), &s, &c);
        free(text);
        cr_assert_geq(s.nobjects, 577);
        rs_cost_map m;
        cr_assert_eq(rs_cost_frame(&s, &c, RS_FORMULA_STABLE, &m), RS_OK);
        cr_assert_eq(m.bvh, 1, "576 spheres get a hierarchy (RS_BVH_MIN %d)", RS_BVH_MIN);
        const rs_ray_counts n = rendered(&s, &c);
        same_rays(&m.rays_total, &n);
        sums_hold(&m);
        /* brute force, pixel by pixel: every ray of the pixel asks all 577 */
        for (size_t i = 0; i < (size_t)48 * 36; i++)
            cr_assert_leq(m.tests[i], m.rays[i] * 577u, "pixel %zu: %u tests, brute force %u", i,
                          m.tests[i], m.rays[i] * 577u);
        cr_assert_gt(m.boxes_total, 0ULL);
        /* the hierarchy's saving: under 5 % of the lecture's tests here */
        cr_assert_lt(m.tests_total * 20, m.lecture_tests, "%llu tests of %llu", m.tests_total,
                     m.lecture_tests);
        rs_cost_map_free(&m);
        rs_scene_free(&s);
    }
}

Test(cost, the_counted_walk_opens_the_boxes_the_engine_lists)
{
    /* spheres alone, so that the engine's walk and its listing for the
     * debugger (which asks the other objects first) agree */
    char *text = grid_scene(0, 0);
    rs_scene s;
    rs_camera c;
    load(text, rs_reading_fixed(), &s, &c);
    free(text);
    rs_cost_map m;
    cr_assert_eq(rs_cost_frame(&s, &c, RS_FORMULA_STABLE, &m), RS_OK);
    int sky = 0;
    for (int y = 0; y < c.d.Ty; y++)
        for (int x = 0; x < c.d.Tx; x++) {
            const size_t at = (size_t)y * (size_t)c.d.Tx + (size_t)x;
            const int want = rs_accel_boxes_visited(s.accel, &s, c.d.Po, rs_camera_ray(&c, x, y),
                                                    RS_FORMULA_STABLE, NULL, 0);
            cr_assert_eq((int)m.boxes[at], want, "pixel (%d, %d): %u boxes, the engine %d", x, y,
                         m.boxes[at], want);
            /* a ray that opens no box asks no sphere: nothing else is there */
            if (want == 0) {
                cr_assert_eq(m.tests[at], 0u, "pixel (%d, %d)", x, y);
                sky++;
            }
        }
    cr_assert_gt(sky, 0, "the top rows look over the grid, into nothing");
    rs_cost_map_free(&m);
    rs_scene_free(&s);
}

Test(cost, a_shadow_ray_stops_at_its_first_blocker)
{
    /* A floor, sphere A over the origin, under the light, and sphere B far
     * aside: N = 3. The middle pixel of 5 × 5 looks along VV, from
     * (0, 6, 8) to the origin; that line passes 1.6 from A's centre
     * (closest point (0, 0.72, 0.96)), so it misses A (r = 1) and meets the
     * floor at the origin: 3 tests. Its shadow ray goes straight up to the
     * light, through A: the floor is asked first (the ray leaves it: no
     * block), then A, which blocks, and B is never asked: 2 tests. */
    static const char text[] = "observer 0 6 8\ntarget 0 0 0\nangle 60\nscreen 5 5\nup 0 1 0\n"
                               "effects lambert shadows\nlight position 0 10 0 color 1 1 1\n"
                               "plane point 0 0 0 normal 0 1 0 color 0.5 0.5 0.5\n"
                               "sphere center 0 2 0 radius 1 color 1 0 0\n"
                               "sphere center 5 1 -5 radius 1 color 0 1 0\n";
    rs_scene s;
    rs_camera c;
    load(text, rs_reading_fixed(), &s, &c);
    rs_cost_map m;
    cr_assert_eq(rs_cost_frame(&s, &c, RS_FORMULA_STABLE, &m), RS_OK);
    const size_t mid = 2 * 5 + 2;
    cr_assert_eq(m.rays[mid], 2u, "the primary ray and one shadow ray");
    cr_assert_eq(m.tests[mid], 5u, "3 for the primary ray, 2 for the shadow ray");
    cr_assert_eq(m.lecture_tests, (m.rays_total.primary + m.rays_total.shadow) * 3);
    const rs_ray_counts n = rendered(&s, &c);
    same_rays(&m.rays_total, &n);
    sums_hold(&m);
    rs_cost_map_free(&m);
    rs_scene_free(&s);
}

/* The fx scene of the test above on 320 × 240 with 2 × 2 samples: 307 200
 * samples, so that rs_render_threads gives a count of 4 threads asked 4 of
 * them (32 768 samples at least each). */
static void fx_large(rs_stepping stepping, rs_scene *s, rs_camera *c)
{
    static const char fx[] = "observer 0 2 7\ntarget 0 0.7 0\nangle 50\nscreen 320 240\n"
                             "effects phong shadows reflection 3 refraction 4 antialias 2\n"
                             "light position 5 8 6 color 1 1 1\nlight position -6 4 3 color 0.5 0.4 0.3\n"
                             "plane point 0 0 0 normal 0 1 0 color 0.7 0.7 0.6 reflect 0.2\n"
                             "sphere center -0.9 1 0 radius 1 color 0.2 0.2 0.2 reflect 0.8\n"
                             "sphere center 1.2 0.7 1.2 radius 0.7 color 0 0 0 transmit 0.9 ior 1.5\n";
    rs_reading rd = rs_reading_fixed();
    rd.stepping = stepping;
    load(fx, rd, s, c);
}

Test(cost, four_threads_count_what_one_counts_pixel_by_pixel)
{
    const rs_stepping st[] = {RS_STEPPING_DIRECT, RS_STEPPING_INCREMENTAL, RS_STEPPING_KAHAN};
    for (int r = 0; r < 3; r++) {
        rs_scene s;
        rs_camera c;
        fx_large(st[r], &s, &c);
        cr_assert_eq(rs_render_threads(4, &c, 2, 0), 4, "the frame is shared by 4 threads");
        rs_cost_map one, four;
        atomic_int done;
        atomic_init(&done, 0);
        const rs_cost_opts o = {4, &done, NULL};
        cr_assert_eq(rs_cost_frame(&s, &c, RS_FORMULA_STABLE, &one), RS_OK);
        cr_assert_eq(rs_cost_frame_with(&s, &c, RS_FORMULA_STABLE, &four, &o), RS_OK);
        cr_assert_eq(atomic_load(&done), 240, "every row counted once");
        const size_t np = (size_t)320 * 240;
        cr_assert_eq(memcmp(one.tests, four.tests, np * sizeof *one.tests), 0, "stepping %d", r);
        cr_assert_eq(memcmp(one.boxes, four.boxes, np * sizeof *one.boxes), 0);
        cr_assert_eq(memcmp(one.rays, four.rays, np * sizeof *one.rays), 0);
        cr_assert_eq(one.tests_total, four.tests_total);
        cr_assert_eq(one.lecture_tests, four.lecture_tests);
        same_rays(&one.rays_total, &four.rays_total);
        /* and both are the render's rays, on its own 4 threads */
        const rs_ray_counts n = rendered(&s, &c);
        same_rays(&four.rays_total, &n);
        sums_hold(&four);
        rs_cost_map_free(&one);
        rs_cost_map_free(&four);
        rs_scene_free(&s);
    }
}

Test(cost, a_count_stopped_holds_nothing)
{
    rs_scene s;
    rs_camera c;
    fx_large(RS_STEPPING_DIRECT, &s, &c);
    atomic_int cancel;
    atomic_init(&cancel, 1);
    const rs_cost_opts o = {2, NULL, &cancel};
    rs_cost_map m;
    cr_assert_eq(rs_cost_frame_with(&s, &c, RS_FORMULA_STABLE, &m, &o), RS_ERR_STOPPED);
    cr_assert_null(m.tests);
    cr_assert_null(m.boxes);
    cr_assert_null(m.rays);
    cr_assert_eq(m.tests_total, 0ULL);
    rs_scene_free(&s);
}
