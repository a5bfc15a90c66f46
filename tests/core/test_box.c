/*
 * test_box.c — tests for core/box.c.
 *
 * The box is the unit cube min = (0,0,0), max = (1,1,1); on each axis the
 * line crosses the slab at s = (0 − Xp)/Xv and (1 − Xp)/Xv.
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/object.h"
#include "objects_fixture.h"

static rs_object cube(void)
{
    rs_object o = {.kind = RS_BOX};
    o.u.box.min = v3(0, 0, 0);
    o.u.box.max = v3(1, 1, 1);
    return o;
}

/* P = (0.5,0.5,−5), V = (0,0,2): the z slab gives s = 2.5 and 3; x and y
 * hold P for every s. Hit (0.5,0.5,0) on the min-z face, normal (0,0,−1). */
Test(box, hit_head_on)
{
    rs_object o = cube();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0.5, 0.5, -5), v3(0, 0, 2), formulas[i], &h, &t), 1);
        cr_expect_near(h.s, 2.5, EPS);
        expect_vec(h.point, 0.5, 0.5, 0);
        expect_vec(h.normal, 0, 0, -1);
        cr_expect_near(rs_trace_find(&t, "s_near")->v[0], 2.5, EPS);
        cr_expect_near(rs_trace_find(&t, "s_far")->v[0], 3, EPS);
        cr_expect_eq(t.nroots, 2);
        cr_expect_eq(t.chosen, 0);
        char buf[64];
        rs_trace_expand(&t, t.substituted, 6, buf, sizeof buf);
        cr_expect_str_eq(buf, "2.5 ≤ s ≤ 3");
    }
}

/* P = (−1,0.5,0.5), V = (1,0.1,0): x gives [1, 2], y gives [−5, 5]:
 * s ∈ [1, 2], entering through x = 0, normal (−1,0,0). */
Test(box, hit_slanted)
{
    rs_object o = cube();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(-1, 0.5, 0.5), v3(1, 0.1, 0), formulas[i], &h, &t), 1);
        cr_expect_near(rs_trace_find(&t, "sy_min")->v[0], -5, EPS);
        cr_expect_near(rs_trace_find(&t, "sy_max")->v[0], 5, EPS);
        cr_expect_near(h.s, 1, EPS);
        expect_vec(h.point, 0, 0.6, 0.5);
        expect_vec(h.normal, -1, 0, 0);
    }
}

/* V = (1,1,0): x gives [1, 2], y gives [−0.5, 0.5]; no overlap. */
Test(box, miss)
{
    rs_object o = cube();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(-1, 0.5, 0.5), v3(1, 1, 0), formulas[i], &h, &t), 0);
        cr_expect_eq(t.nroots, 0);
        cr_expect_str_eq(t.why, "s_near > s_far: the slabs do not overlap, the line misses the box");
    }
}

/* P = (−1,1,0.5), V = (1,−1,0): x gives [1, 2], y gives [0, 1]: the
 * overlap is the single s = 1, the edge x = y = 0. One root, a hit. */
Test(box, grazing_an_edge)
{
    rs_object o = cube();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(-1, 1, 0.5), v3(1, -1, 0), formulas[i], &h, &t), 1);
        cr_expect_eq(t.nroots, 1);
        cr_expect_near(h.s, 1, EPS);
        expect_vec(h.point, 0, 0, 0.5);
    }
}

/* P = (0.5,0.5,0.5), V = (0,1,0): y gives [−0.5, 0.5]; the observer is
 * inside, the far root 0.5 on the max-y face, normal (0,1,0). */
Test(box, origin_inside)
{
    rs_object o = cube();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0.5, 0.5, 0.5), v3(0, 1, 0), formulas[i], &h, &t), 1);
        cr_expect_near(t.roots[0], -0.5, EPS);
        cr_expect_near(t.roots[1], 0.5, EPS);
        cr_expect_eq(t.chosen, 1);
        cr_expect_near(h.s, 0.5, EPS);
        expect_vec(h.normal, 0, 1, 0);
        cr_expect_str_eq(t.why, "origin inside: the nearest root with s > 0");
    }
}

/* P = (0.5,0.5,5), V = (0,0,1): z gives [−5, −4], behind. */
Test(box, behind_the_observer)
{
    rs_object o = cube();
    rs_trace_object t;
    rs_hit h;
    cr_expect_eq(rs_object_intersect(&o, 0, v3(0.5, 0.5, 5), v3(0, 0, 1), RS_FORMULA_STABLE, &h, &t), 0);
    cr_expect_eq(t.nroots, 2);
    cr_expect_eq(t.negative_root, 1);
    cr_expect_str_eq(t.why, "both roots negative: the box is behind the observer");
}

/* V ∥ the x slab with P outside it: a miss without dividing. */
Test(box, parallel_outside_a_slab)
{
    rs_object o = cube();
    rs_hit h;
    for (int i = 0; i < 2; i++)
        cr_expect_eq(rs_object_intersect(&o, 0, v3(2, 0.5, -5), v3(0, 0, 1), formulas[i], &h, NULL), 0);
}

/* Hard case: the line lies in the face plane x = 0 (P = (0,0.5,−5)) with
 * Xv = −0. Naive: (0 − 0)/−0 is NaN and (1 − 0)/−0 = −∞, so the x slab
 * comes out empty and the box is missed. Stable: Xv = 0 is tested directly,
 * P is in the closed slab, and the z slab gives the hit s = 5. With Xv = +0
 * both agree. */
Test(box, line_in_a_face_plane)
{
    rs_object o = cube();
    rs_trace_object t;
    rs_hit h;
    vec3 P = v3(0, 0.5, -5);
    cr_assert_eq(rs_object_intersect(&o, 0, P, v3(-0.0, 0, 1), RS_FORMULA_STABLE, &h, &t), 1);
    cr_expect_near(h.s, 5, EPS);
    expect_vec(h.normal, 0, 0, -1);
    cr_expect_eq(rs_object_intersect(&o, 0, P, v3(-0.0, 0, 1), RS_FORMULA_NAIVE, &h, &t), 0);
    cr_expect_eq(t.nan, 1);
    cr_expect_eq(rs_object_intersect(&o, 0, P, v3(0.0, 0, 1), RS_FORMULA_NAIVE, &h, NULL), 1);
    cr_expect_near(h.s, 5, EPS);
}

Test(box, validate)
{
    const rs_kind_info *k = rs_kinds[RS_BOX];
    rs_error e;
    int bad = 99;
    rs_object o = cube();
    o.u.box.max.y = 0; /* flat in y */
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_eq(bad, 1);
    cr_expect_str_eq(k->attrs[bad].name, "max");
    cr_expect(strstr(e.msg, "min.y") != NULL, "%s", e.msg);
    o = cube();
    o.u.box.min.z = 2; /* inside out in z */
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect(strstr(e.msg, "min.z") != NULL, "%s", e.msg);
    o = cube();
    cr_expect_eq(k->validate(&o, &bad, &e), RS_OK);
    cr_expect_eq(bad, -1);
}
