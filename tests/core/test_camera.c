/*
 * test_camera.c — the lecture's camera against hand-worked numbers, in both
 * readings, and every kind of bad camera data.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "core/camera.h"
#include "prec.h"

/* The camera is a few dozen operations deep (a cross product, a norm, a tan):
 * 64 units of rounding bound it, against values worked out in double here. */
#define EPS TOL_D(64)

static void expect_vec(vec3 got, double x, double y, double z, const char *what)
{
    cr_expect(fabs((double)got.x - x) <= EPS * (1 + fabs(x)) &&
                  fabs((double)got.y - y) <= EPS * (1 + fabs(y)) &&
                  fabs((double)got.z - z) <= EPS * (1 + fabs(z)),
              "%s = (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g)", what, (double)got.x,
              (double)got.y, (double)got.z, x, y, z);
}

static void expect_num(real got, double want, const char *what)
{
    cr_expect(fabs((double)got - want) <= EPS * (1 + fabs(want)), "%s = %.17g, expected %.17g",
              what, (double)got, want);
}

static rs_camera build(rs_camera_data d, rs_reading r)
{
    rs_camera c;
    rs_error e;
    rs_status st = rs_camera_build(&c, &d, r, &e);
    cr_assert_eq(st, RS_OK, "camera rejected: %s", e.msg);
    return c;
}

/* Camera 1: looking down −z from the origin, alpha = 90°, a 4 × 2 screen.
 * |VV| = 1, W = 2·tan 45° = 2. Fixed: H = 2·2/4 = 1, RX = RY = 0.5,
 * DXTV = (0,0,−1)×(0,1,0) = (1,0,0), DYTV = VV×DXTV = (0,−1,0). */
static const rs_camera_data cam1 = {{0, 0, 0}, {0, 0, -1}, 90, 4, 2, {0, 1, 0}};

Test(camera, down_z_fixed)
{
    rs_camera c = build(cam1, rs_reading_fixed());
    expect_vec(c.VV, 0, 0, -1, "VV");
    expect_num(c.W, 2, "W");
    expect_num(c.H, 1, "H");
    expect_num(c.RX, 0.5, "RX");
    expect_num(c.RY, 0.5, "RY");
    expect_vec(c.DXTV, 1, 0, 0, "DXTV");
    expect_vec(c.DYTV, 0, -1, 0, "DYTV");
    expect_vec(c.DXTF, 0.5, 0, 0, "DXTF");
    expect_vec(c.DYTF, 0, -0.5, 0, "DYTF");
    expect_vec(c.VV1, -1, 0, -1, "VV1");
    expect_vec(c.VV0, -1, 0.5, -1, "VV0");
    expect_vec(rs_camera_ray(&c, 0, 0), -0.75, 0.25, -1, "V(0,0)");
    expect_vec(rs_camera_ray(&c, 3, 1), 0.75, -0.25, -1, "V(3,1)");
}

/* As written: H = W = 2 so RY = 1, DYTV = DXTV × VV = (0,1,0) points up, and
 * VV0 = VV1 − 1·DYTF = (−1,−1,−1) is the bottom-left corner; rays hit corners. */
Test(camera, down_z_as_written)
{
    rs_camera c = build(cam1, rs_reading_as_written());
    expect_num(c.H, 2, "H");
    expect_num(c.RY, 1, "RY");
    expect_vec(c.DYTV, 0, 1, 0, "DYTV");
    expect_vec(c.DYTF, 0, 1, 0, "DYTF");
    expect_vec(c.VV1, -1, 0, -1, "VV1");
    expect_vec(c.VV0, -1, -1, -1, "VV0");
    expect_vec(c.S, -1, -1, -1, "V(0,0)");
}

/* Camera 2: from (0,0,10) at the origin, alpha = 60°, 2 × 2. |VV| = 10,
 * W = 20·tan 30° = 20/√3, RX = RY = 10/√3. */
static const rs_camera_data cam2 = {{0, 0, 10}, {0, 0, 0}, 60, 2, 2, {0, 1, 0}};

Test(camera, square_60_degrees_both_readings)
{
    const double k = 10 / sqrt(3.0);
    rs_camera c = build(cam2, rs_reading_fixed());
    expect_vec(c.VV, 0, 0, -10, "VV");
    expect_num(c.W, 2 * k, "W");
    expect_num(c.H, 2 * k, "H");
    expect_num(c.RX, k, "RX");
    expect_vec(c.DXTF, k, 0, 0, "DXTF");
    expect_vec(c.DYTF, 0, -k, 0, "DYTF");
    expect_vec(c.VV1, -k, 0, -10, "VV1");
    expect_vec(c.VV0, -k, k, -10, "VV0");
    rs_camera w = build(cam2, rs_reading_as_written());
    expect_num(w.H, 2 * k, "H as written (square screen changes nothing when Tx = Ty)");
    expect_vec(w.DYTF, 0, k, 0, "DYTF as written");
    expect_vec(w.VV0, -k, -k, -10, "VV0 as written");
}

/* Camera 3, oblique: Po = 0, Pa = (2,2,−1), |VV| = 3, alpha = 90°, 6 × 4.
 * VV×UP = (1,0,2), |·| = √5; VV×DXTV ∝ (2,2,−1)×(1,0,2) = (4,−5,−2), |·| = 3√5.
 * W = 6, H = 4, RX = RY = 1, so DXTF = DXTV and DYTF = DYTV. */
static const rs_camera_data cam3 = {{0, 0, 0}, {2, 2, -1}, 90, 6, 4, {0, 1, 0}};

Test(camera, oblique_fixed)
{
    const double r5 = sqrt(5.0), t5 = 3 * sqrt(5.0);
    rs_camera c = build(cam3, rs_reading_fixed());
    expect_vec(c.VV, 2, 2, -1, "VV");
    expect_num(c.W, 6, "W");
    expect_num(c.H, 4, "H");
    expect_num(c.RX, 1, "RX");
    expect_num(c.RY, 1, "RY");
    expect_vec(c.DXTV, 1 / r5, 0, 2 / r5, "DXTV");
    expect_vec(c.DYTV, 4 / t5, -5 / t5, -2 / t5, "DYTV");
    expect_vec(c.DXTF, 1 / r5, 0, 2 / r5, "DXTF");
    expect_vec(c.VV1, 2 - 3 / r5, 2, -1 - 6 / r5, "VV1");
    expect_vec(c.VV0, 2 - 3 / r5 - 8 / t5, 2 + 10 / t5, -1 - 6 / r5 + 4 / t5, "VV0");
}

/* As written: H = 6, RY = 1.5, DYTF = 1.5·(−4,5,2)/(3√5) = (−2,2.5,1)/√5,
 * VV0 = VV1 − 2·DYTF = (2 + 1/√5, 2 − √5, −1 − 8/√5). */
Test(camera, oblique_as_written)
{
    const double r5 = sqrt(5.0);
    rs_camera c = build(cam3, rs_reading_as_written());
    expect_num(c.H, 6, "H");
    expect_num(c.RY, 1.5, "RY");
    expect_vec(c.DYTV, -4 / (3 * r5), 5 / (3 * r5), 2 / (3 * r5), "DYTV");
    expect_vec(c.DYTF, -2 / r5, 2.5 / r5, 1 / r5, "DYTF");
    expect_vec(c.VV0, 2 + 1 / r5, 2 - r5, -1 - 8 / r5, "VV0");
    expect_vec(c.S, 2 + 1 / r5, 2 - r5, -1 - 8 / r5, "V(0,0) = VV0 (corner rays)");
}

/* DYTF is perpendicular to DXTF and to VV, whatever the camera. */
Test(camera, displacements_are_orthogonal)
{
    rs_camera c = build(cam3, rs_reading_fixed());
    cr_expect(fabs((double)v3_dot(c.DXTF, c.DYTF)) < EPS);
    cr_expect(fabs((double)v3_dot(c.DXTF, c.VV)) < EPS);
    cr_expect(fabs((double)v3_dot(c.DYTF, c.VV)) < EPS);
}

/* The printed row reset, V.x = VV0.x, is harmless when DXTF is (a,0,0) (and so
 * DYTF.x = 0) and drifts as soon as DXTF has a y or z component. */
Test(camera, row_reset_drifts_only_off_axis)
{
    rs_reading slip = {RS_SLIP_ROW_RESET, RS_STEPPING_DIRECT};
    rs_camera a = build(cam2, rs_reading_fixed()), as = build(cam2, slip);
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 2; x++) {
            vec3 p = rs_camera_ray(&a, x, y), q = rs_camera_ray(&as, x, y);
            cr_expect(p.x == q.x && p.y == q.y && p.z == q.z, "on-axis pixel %d,%d drifted", x, y);
        }
    rs_camera o = build(cam3, rs_reading_fixed()), os = build(cam3, slip);
    vec3 p = rs_camera_ray(&o, 0, 0), q = rs_camera_ray(&os, 0, 0);
    cr_expect(p.x == q.x && p.y == q.y && p.z == q.z, "row 0 is never reset");
    /* Row 1 of the slip keeps the row's 6·DXTF in z: 6·2/√5 further along z. */
    p = rs_camera_ray(&o, 0, 1);
    q = rs_camera_ray(&os, 0, 1);
    cr_expect(fabs((double)(q.z - p.z) - 12 / sqrt(5.0)) < EPS, "z drift %.17g", (double)(q.z - p.z));
    cr_expect(fabs((double)(q.y - p.y)) < EPS, "DXTF has no y, so no y drift");
}

/* Incremental stepping walks the same rays as direct stepping, up to rounding. */
Test(camera, incremental_matches_direct)
{
    rs_reading inc = {0, RS_STEPPING_INCREMENTAL};
    rs_camera c = build(cam3, inc);
    vec3 start = c.S, V = start;
    for (int y = 0; y < 4; y++) {
        for (int x = 0; x < 6; x++) {
            vec3 d = rs_camera_ray(&c, x, y);
            cr_expect((double)v3_len(v3_sub(V, d)) < TOL(64), "pixel %d,%d", x, y); /* ≤ 10 additions */
            V = v3_add(V, c.DXTF);
        }
        V = start = rs_camera_next_row(&c, V, start);
    }
}

static void expect_bad(rs_camera_data d, rs_camera_field field, const char *needle)
{
    rs_camera c;
    rs_error e;
    rs_camera_field got = RS_FIELD_NONE;
    cr_expect_eq(rs_camera_check(&d, &got, &e), RS_ERR_CAMERA, "accepted data for '%s'", needle);
    cr_expect_eq(got, field, "'%s' blamed field %d", e.msg, got);
    cr_expect(strstr(e.msg, needle) != NULL, "message '%s' lacks '%s'", e.msg, needle);
    cr_expect(strchr(e.msg, '\n') == NULL, "message is one line");
    cr_expect_eq(rs_camera_build(&c, &d, rs_reading_fixed(), &e), RS_ERR_CAMERA);
}

Test(camera, bad_data)
{
    rs_camera_data d = cam1;
    d.Pa = v3(0, 5, 0);
    expect_bad(d, RS_FIELD_TARGET, "parallel to UP");
    d = cam1;
    d.Pa = v3(0, -1e-12, 0); /* still parallel: the test is relative, not absolute */
    expect_bad(d, RS_FIELD_TARGET, "parallel to UP");
    d = cam1;
    d.UP = v3(0, 0, 2);
    expect_bad(d, RS_FIELD_UP, "parallel to UP");
    d = cam1;
    d.Pa = d.Po;
    expect_bad(d, RS_FIELD_TARGET, "Po = target Pa");
    d = cam1;
    d.alpha = 180;
    expect_bad(d, RS_FIELD_ANGLE, "outside (0°, 180°)");
    d.alpha = 0;
    expect_bad(d, RS_FIELD_ANGLE, "outside (0°, 180°)");
    d.alpha = -30;
    expect_bad(d, RS_FIELD_ANGLE, "alpha = -30");
    d = cam1;
    d.Tx = 0;
    expect_bad(d, RS_FIELD_SCREEN, "Tx = 0 is outside 1..16384");
    d.Tx = 4;
    d.Ty = 16385;
    expect_bad(d, RS_FIELD_SCREEN, "Ty = 16385");
    d = cam1;
    d.Po.y = NAN;
    expect_bad(d, RS_FIELD_OBSERVER, "not finite");
    d = cam1;
    d.Pa.x = INFINITY;
    expect_bad(d, RS_FIELD_TARGET, "not finite");
    d = cam1;
    d.alpha = NAN;
    expect_bad(d, RS_FIELD_ANGLE, "alpha = nan");
    d = cam1;
    d.UP = v3(0, 0, 0);
    expect_bad(d, RS_FIELD_UP, "no direction");
}

Test(camera, screen_limits_are_inclusive)
{
    rs_camera_data d = cam1;
    rs_error e;
    d.Tx = 1;
    d.Ty = RS_SCREEN_MAX;
    cr_expect_eq(rs_camera_check(&d, NULL, &e), RS_OK, "%s", e.msg);
    d.alpha = 179.9;
    cr_expect_eq(rs_camera_check(&d, NULL, &e), RS_OK, "%s", e.msg);
}

Test(errata, parse_and_format)
{
    unsigned bits = 99;
    rs_error e;
    char buf[128];
    cr_assert_eq(rs_errata_parse("row-reset,corner-rays", &bits, &e), RS_OK);
    cr_expect_eq(bits, RS_SLIP_ROW_RESET | RS_SLIP_CORNER_RAYS);
    rs_errata_format(bits, buf, sizeof buf);
    cr_expect_str_eq(buf, "row-reset,corner-rays");
    cr_assert_eq(rs_errata_parse("", &bits, &e), RS_OK);
    cr_expect_eq(bits, 0u);
    rs_errata_format(0, buf, sizeof buf);
    cr_expect_str_eq(buf, "none");
    cr_assert_eq(rs_errata_parse("all", &bits, &e), RS_OK);
    cr_expect_eq(bits, (unsigned)RS_SLIP_ALL);
    cr_expect_eq(rs_errata_parse("upside-down,sideways", &bits, &e), RS_ERR_USAGE);
    cr_expect(strstr(e.msg, "'sideways'") != NULL, "%s", e.msg);
    cr_expect_eq(rs_reading_as_written().errata, (unsigned)RS_SLIP_ALL);
    cr_expect_eq(rs_reading_as_written().stepping, RS_STEPPING_INCREMENTAL);
    cr_expect_eq(rs_reading_fixed().errata, 0u);
}
