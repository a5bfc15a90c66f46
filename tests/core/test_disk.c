/*
 * test_disk.c — tests for core/disk.c.
 *
 * Expected numbers are worked by hand from a = N·V, b = N·(P − C), s = −b/a,
 * then |X − C|² ≤ r² with X = P + s·V.
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/object.h"
#include "objects_fixture.h"

/* Builds a disk through the kind's own validate, which normalises N. */
static rs_object disk(vec3 C, vec3 N, real r)
{
    rs_object o = {.kind = RS_DISK};
    o.u.disk.center = C;
    o.u.disk.normal = N;
    o.u.disk.radius = r;
    return validated(o);
}

/* C = (0,0,5), N = (0,0,1), r = 1, P = 0, V = (0.1,0,1): a = 1, b = −5,
 * s = 5, X = (0.5,0,5), |X − C|² = 0.25 ≤ 1: a hit, normal N. */
Test(disk, hit)
{
    rs_object o = disk(v3(0, 0, 5), v3(0, 0, 7), 1);
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0.1, 0, 1), formulas[i], &h, &t), 1);
        cr_expect_near(h.s, 5, EPS);
        expect_vec(h.point, 0.5, 0, 5);
        expect_vec(h.normal, 0, 0, 1);
        cr_expect_near(rs_trace_find(&t, "a")->v[0], 1, EPS);
        cr_expect_near(rs_trace_find(&t, "b")->v[0], -5, EPS);
        cr_expect_near(rs_trace_find(&t, "|X − C|²")->v[0], 0.25, EPS);
        cr_expect_eq(t.nroots, 1);
        cr_expect_eq(t.chosen, 0);
        cr_expect_str_eq(t.kind, "disk");
    }
}

/* V = (0.3,0,1): X = (1.5,0,5), |X − C|² = 2.25 > 1: the plane is met
 * outside the disk, so the record has the plane's s but no root. */
Test(disk, outside_the_rim_is_a_miss)
{
    rs_object o = disk(v3(0, 0, 5), v3(0, 0, 1), 1);
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0.3, 0, 1), formulas[i], &h, &t), 0);
        cr_expect_near(rs_trace_find(&t, "s_plane")->v[0], 5, EPS);
        cr_expect_near(rs_trace_find(&t, "|X − C|²")->v[0], 2.25, EPS);
        cr_expect_eq(t.nroots, 0);
        cr_expect_str_eq(t.why, "outside the disk: |X − C|² > r²");
    }
}

/* C = (0,0,4), V = (0.25,0,1): s = 4, X = (1,0,4), exactly on the rim:
 * the disk is closed, so this grazing line hits. */
Test(disk, grazing_the_rim_hits)
{
    rs_object o = disk(v3(0, 0, 4), v3(0, 0, 1), 1);
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0.25, 0, 1), formulas[i], &h, NULL), 1);
        cr_expect_near(h.s, 4, EPS);
        expect_vec(h.point, 1, 0, 4);
    }
}

Test(disk, parallel_and_behind)
{
    rs_object o = disk(v3(0, 0, -5), v3(0, 0, 1), 1);
    rs_trace_object t;
    rs_hit h;
    cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(1, 0, 0), RS_FORMULA_STABLE, &h, &t), 0);
    cr_expect_str_eq(t.why, "V ∥ disk: no intersection");
    /* V = (0,0,1): s = −5, X = C: on the disk but behind. */
    cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_STABLE, &h, &t), 0);
    cr_expect_eq(t.nroots, 1);
    cr_expect_near(t.roots[0], -5, EPS);
    cr_expect_eq(t.negative_root, 1);
    cr_expect_str_eq(t.why, "s ≤ 0: the disk is behind the observer");
}

/* From the far side (P = (0,0,10), V = (0,0,−1)) the normal is still N. */
Test(disk, normal_is_the_given_one)
{
    rs_object o = disk(v3(0, 0, 5), v3(0, 0, 1), 1);
    rs_hit h;
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 10), v3(0, 0, -1), RS_FORMULA_STABLE, &h, NULL), 1);
    cr_expect_near(h.s, 5, EPS);
    expect_vec(h.normal, 0, 0, 1);
}

/* Hard case, as for the plane: N ∝ (1,1,1), C = (10⁸, 10⁸, 10⁸ + 1),
 * P = (10⁸, 10⁸, 10⁸), V = (1,2,3): exact s = 1/6. The naive N·P + d loses
 * ~8 digits; the stable N·(P − C) does not. */
#if !defined(RS_REAL_FLOAT) && !defined(RS_REAL_LONG) && !defined(RS_REAL_QUAD) /* double's figures */
Test(disk, stable_is_accurate_far_from_the_origin)
{
    vec3 P = v3(1e8, 1e8, 1e8);
    rs_object o = disk(v3(1e8, 1e8, 1e8 + 1), v3(1, 1, 1), 10);
    rs_hit hs, hn;
    cr_assert_eq(rs_object_intersect(&o, 0, P, v3(1, 2, 3), RS_FORMULA_STABLE, &hs, NULL), 1);
    cr_assert_eq(rs_object_intersect(&o, 0, P, v3(1, 2, 3), RS_FORMULA_NAIVE, &hn, NULL), 1);
    cr_expect(r_fabs(hs.s - (real)1 / 6) <= 1e-15, "stable error %g", (double)(hs.s - (real)1 / 6));
    cr_expect(r_fabs(hn.s - (real)1 / 6) >= 1e-10, "naive error %g", (double)(hn.s - (real)1 / 6));
}
#endif

Test(disk, validate)
{
    const rs_kind_info *k = rs_kinds[RS_DISK];
    rs_error e;
    int bad = 99;
    rs_object o = {.kind = RS_DISK};
    o.u.disk.normal = v3(0, 0, 0);
    o.u.disk.radius = 1;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_eq(bad, 1);
    cr_expect_str_eq(k->attrs[bad].name, "normal");
    o.u.disk.normal = v3(0, 2, 0);
    o.u.disk.radius = -2;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_eq(bad, 2);
    cr_expect_str_eq(k->attrs[bad].name, "radius");
    cr_expect(strstr(e.msg, "radius") != NULL, "%s", e.msg);
    o.u.disk.radius = 2;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_OK);
    expect_vec(o.u.disk.normal, 0, 1, 0);
}
