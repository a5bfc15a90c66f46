/*
 * test_accuracy.c — tests/core: frames as samples and their error against
 * the reference, pixel by pixel and in aggregate (core/accuracy.c), and one
 * pixel's numbers as the equations panel sets them side by side.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdlib.h>

#include "core/accuracy.h"
#include "core/num.h"
#include "core/render.h"
#include "core/scene.h"

#define SCENE "tests/front/accuracy.scene"
#define N (32 * 24)

static rs_sample sm[N];
static rs_pixel_error pe[N];
static char err[600];

Test(accuracy, the_reference_against_itself_is_exact)
{
    cr_assert_eq(rs_accuracy_pixels(SCENE, err, sizeof err), (size_t)N, "%s", err);
    cr_assert_eq(rs_accuracy_samples(SCENE, 0, RS_STEPPING_DIRECT, RS_FORMULA_STABLE, sm, N, err,
                                     sizeof err), 0, "%s", err);
    cr_assert_eq(rs_accuracy_errors(SCENE, 0, sm, N, pe, err, sizeof err), 0, "%s", err);
    int hits = 0, misses = 0;
    for (int i = 0; i < N; i++) {
        cr_expect_eq(pe[i].ray_px, 0);
        cr_expect_eq(pe[i].hit_rel, 0);
        cr_expect_neq(pe[i].state, RS_PIXEL_DIFFERS);
        hits += pe[i].state == RS_PIXEL_HIT;
        misses += pe[i].state == RS_PIXEL_MISS;
    }
    cr_expect(hits > 0 && misses > 0, "the scene has sky and objects: %d hits, %d misses", hits, misses);
}

/* The bench's aggregate is the map's maximum, mean and count, exactly. */
Test(accuracy, the_aggregate_is_taken_over_the_map)
{
    cr_assert_eq(rs_accuracy_samples(SCENE, 0, RS_STEPPING_INCREMENTAL, RS_FORMULA_NAIVE, sm, N, err,
                                     sizeof err), 0, "%s", err);
    rs_sample_error agg;
    cr_assert_eq(rs_accuracy_compare(SCENE, sm, N, &agg, err, sizeof err), 0, "%s", err);
    cr_assert_eq(rs_accuracy_errors(SCENE, 0, sm, N, pe, err, sizeof err), 0, "%s", err);
    double ray_max = 0, ray_sum = 0, hit_max = 0;
    long long differ = 0;
    for (int i = 0; i < N; i++) {
        ray_max = fmax(ray_max, pe[i].ray_px);
        ray_sum += pe[i].ray_px;
        hit_max = fmax(hit_max, pe[i].hit_rel);
        differ += pe[i].state == RS_PIXEL_DIFFERS;
    }
    cr_expect_eq(agg.ray_max_px, ray_max);
    cr_expect_eq(agg.ray_mean_px, ray_sum / N);
    cr_expect_eq(agg.hit_max_rel, hit_max);
    cr_expect_eq(agg.pixels_differ, differ);
    /* 32 additions of DXTF and 24 of DYTF: rounding, far below a pixel */
    cr_expect_gt(ray_max, 0, "incremental stepping is not bit-exact");
    cr_expect_lt(ray_max, 1e-3);
}

/* The slips reach the samples and the reference alike: upside down against
 * upside down is exact, against the fixed reading most rows differ. */
Test(accuracy, the_reading_is_the_same_on_both_sides)
{
    cr_assert_eq(rs_accuracy_samples(SCENE, RS_SLIP_UPSIDE_DOWN, RS_STEPPING_DIRECT,
                                     RS_FORMULA_STABLE, sm, N, err, sizeof err), 0, "%s", err);
    cr_assert_eq(rs_accuracy_errors(SCENE, RS_SLIP_UPSIDE_DOWN, sm, N, pe, err, sizeof err), 0);
    long long differ = 0;
    for (int i = 0; i < N; i++)
        differ += pe[i].state == RS_PIXEL_DIFFERS;
    cr_expect_eq(differ, 0);
    cr_assert_eq(rs_accuracy_errors(SCENE, 0, sm, N, pe, err, sizeof err), 0);
    for (int i = 0; i < N; i++)
        differ += pe[i].state == RS_PIXEL_DIFFERS;
    cr_expect_gt(differ, N / 4, "the picture upside down: %lld pixels differ", differ);
}

/* Pixel (x, y)'s numbers of SCENE read with `stepping` and the stable formulas. */
static int pixel_of(rs_stepping stepping, int x, int y, rs_pixel_numbers *num)
{
    rs_scene sc;
    rs_camera c;
    rs_reading r = rs_reading_fixed();
    r.stepping = stepping;
    cr_assert_eq(rs_scene_load(&sc, SCENE, NULL), RS_OK);
    cr_assert_eq(rs_scene_camera(&sc, r, &c, NULL), RS_OK);
    const int bad = rs_accuracy_pixel(&sc, &c, RS_FORMULA_STABLE, x, y, num, err, sizeof err);
    rs_scene_free(&sc);
    return bad;
}

/* A pixel's numbers read back to exactly the ray and the hit point of its
 * sample: every digit is printed. */
Test(accuracy, a_pixels_numbers_have_every_digit)
{
    cr_assert_eq(rs_accuracy_samples(SCENE, 0, RS_STEPPING_KAHAN, RS_FORMULA_STABLE, sm, N, err,
                                     sizeof err), 0, "%s", err);
    const int px[3][2] = {{16, 20}, {16, 12}, {0, 0}}; /* the plane, the sphere, the sky */
    for (int i = 0; i < 3; i++) {
        rs_pixel_numbers num;
        const rs_sample *g = &sm[px[i][1] * 32 + px[i][0]];
        cr_assert_eq(pixel_of(RS_STEPPING_KAHAN, px[i][0], px[i][1], &num), 0, "%s", err);
        cr_expect_eq(num.object, g->object, "pixel (%d, %d)", px[i][0], px[i][1]);
        cr_expect_eq(num.object, i == 0 ? 0 : i == 1 ? 1 : -1, "plane, sphere, sky");
        for (int k = 0; k < 3; k++) {
            cr_expect(rs_num_parse(num.V[k], NULL) == (real)g->V[k][0] + (real)g->V[k][1], "V %s", num.V[k]);
            if (g->object >= 0)
                cr_expect(rs_num_parse(num.X[k], NULL) == (real)g->X[k][0] + (real)g->X[k][1], "X %s", num.X[k]);
            else
                cr_expect_eq(num.X[k][0], '\0');
        }
    }
    cr_expect_eq(sm[0].object, -1, "pixel (0, 0) is sky");
    rs_pixel_numbers num;
    cr_expect_eq(pixel_of(RS_STEPPING_DIRECT, 32, 0, &num), 1, "pixel (32, 0) is off the screen");
}
