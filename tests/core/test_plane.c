/*
 * test_plane.c — tests for core/plane.c.
 *
 * Expected numbers are worked by hand from a = N·V, b = N·(P − Q), s = −b/a.
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/object.h"
#include "objects_fixture.h"

/* Builds a plane through the kind's own validate, which normalises N. */
static rs_object plane(vec3 Q, vec3 N)
{
    rs_object o = {.kind = RS_PLANE};
    o.u.plane.point = Q;
    o.u.plane.normal = N;
    return validated(o);
}

/* Q = (0,0,5), N = (0,0,2) → (0,0,1), P = 0, V = (1,0,2): a = 2, b = −5,
 * s = 2.5, hit (2.5, 0, 5), normal (0,0,1) as given. */
Test(plane, hit)
{
    rs_object o = plane(v3(0, 0, 5), v3(0, 0, 2));
    expect_vec(o.u.plane.normal, 0, 0, 1);
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 2, v3(0, 0, 0), v3(1, 0, 2), formulas[i], &h, &t), 1);
        cr_expect_near(h.s, 2.5, EPS);
        expect_vec(h.point, 2.5, 0, 5);
        expect_vec(h.normal, 0, 0, 1);
        cr_expect_str_eq(t.kind, "plane");
        cr_expect_eq(t.object, 2);
        cr_expect_near(rs_trace_find(&t, "a")->v[0], 2, EPS);
        cr_expect_near(rs_trace_find(&t, "b")->v[0], -5, EPS);
        cr_expect_eq(t.nroots, 1);
        cr_expect_near(t.roots[0], 2.5, EPS);
        cr_expect_eq(t.chosen, 0);
        cr_expect_eq(t.hit, 1);
        char buf[64];
        rs_trace_expand(&t, t.substituted, 6, buf, sizeof buf);
        cr_expect_str_eq(buf, "2·s + -5 = 0");
    }
    cr_expect_near(rs_trace_find(&t, "d")->v[0], -5, EPS); /* the naive run: d = −N·Q */
}

/* V = (1,0,0) lies in the plane's direction: a = 0, no root. */
Test(plane, parallel_is_a_miss)
{
    rs_object o = plane(v3(0, 0, 5), v3(0, 0, 1));
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(1, 0, 0), formulas[i], &h, &t), 0);
        cr_expect_eq(t.nroots, 0);
        cr_expect_str_eq(t.why, "V ∥ plane: no intersection");
    }
}

/* Q = (0,0,−5): b = 5, a = 2, s = −2.5, behind the observer. */
Test(plane, behind_the_observer)
{
    rs_object o = plane(v3(0, 0, -5), v3(0, 0, 1));
    rs_trace_object t;
    rs_hit h;
    cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(1, 0, 2), RS_FORMULA_STABLE, &h, &t), 0);
    cr_expect_eq(t.nroots, 1);
    cr_expect_near(t.roots[0], -2.5, EPS);
    cr_expect_eq(t.negative_root, 1);
    cr_expect_eq(t.chosen, -1);
}

/* The normal is the plane's own, not turned toward the ray: from below
 * (P = 0, V = (0,0,1)) and from above (P = (0,0,10), V = (0,0,−4): a = −4,
 * b = 5, s = 1.25) the hit normal is (0,0,1) both times. */
Test(plane, normal_is_the_given_one_from_either_side)
{
    rs_object o = plane(v3(0, 0, 5), v3(0, 0, 1));
    rs_hit h;
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_STABLE, &h, NULL), 1);
    cr_expect_near(h.s, 5, EPS);
    expect_vec(h.normal, 0, 0, 1);
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 10), v3(0, 0, -4), RS_FORMULA_STABLE, &h, NULL), 1);
    cr_expect_near(h.s, 1.25, EPS);
    expect_vec(h.normal, 0, 0, 1);
}

/* Tilted plane x + y + z = 6 through Q = (1,2,3), from P = (1,1,1) along
 * V = (1,2,3): N·(P − Q) = −3/√3, N·V = 6/√3, s = 0.5; both families agree. */
Test(plane, stable_and_naive_agree_on_an_easy_case)
{
    rs_object o = plane(v3(1, 2, 3), v3(1, 1, 1));
    for (int i = 0; i < 2; i++) {
        rs_hit h;
        cr_assert_eq(rs_object_intersect(&o, 0, v3(1, 1, 1), v3(1, 2, 3), formulas[i], &h, NULL), 1);
        cr_expect_near(h.s, 0.5, EPS);
        expect_vec(h.point, 1.5, 2, 2.5);
    }
}

/* Hard case: the same tilted N, P = (10⁸, 10⁸, 10⁸), Q = P + (0,0,1),
 * V = (1,2,3). Exact: s = (N·(Q − P))/(N·V) = 1/6. N·P and d = −N·Q are
 * both about 1.7·10⁸, so the naive N·P + d keeps only ~8 correct digits
 * (error ~6·10⁻⁹); the stable P − Q = (0,0,−1) is exact and s is right to
 * the last bit or two. */
#if !defined(RS_REAL_FLOAT) && !defined(RS_REAL_LONG) && !defined(RS_REAL_QUAD) /* double's figures */
Test(plane, stable_is_accurate_far_from_the_origin)
{
    vec3 P = v3(1e8, 1e8, 1e8);
    rs_object o = plane(v3(1e8, 1e8, 1e8 + 1), v3(1, 1, 1));
    rs_hit hs, hn;
    cr_assert_eq(rs_object_intersect(&o, 0, P, v3(1, 2, 3), RS_FORMULA_STABLE, &hs, NULL), 1);
    cr_assert_eq(rs_object_intersect(&o, 0, P, v3(1, 2, 3), RS_FORMULA_NAIVE, &hn, NULL), 1);
    cr_expect(r_fabs(hs.s - (real)1 / 6) <= 1e-15, "stable error %g", (double)(hs.s - (real)1 / 6));
    cr_expect(r_fabs(hn.s - (real)1 / 6) >= 1e-10, "naive error %g", (double)(hn.s - (real)1 / 6));
}
#endif

Test(plane, validate_rejects_a_zero_normal)
{
    rs_object o = {.kind = RS_PLANE};
    o.u.plane.point = v3(1, 2, 3);
    o.u.plane.normal = v3(0, 0, 0);
    rs_error e;
    int bad = 99;
    cr_expect_eq(rs_kinds[RS_PLANE]->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_eq(bad, 1);
    cr_expect_str_eq(rs_kinds[RS_PLANE]->attrs[bad].name, "normal");
    cr_expect(strstr(e.msg, "normal") != NULL, "%s", e.msg);
}

Test(plane, validate_normalises)
{
    rs_object o = plane(v3(0, 0, 0), v3(3, 0, 4));
    expect_vec(o.u.plane.normal, 0.6, 0, 0.8);
    cr_expect_str_eq(rs_kinds[RS_PLANE]->equation, "(P + s·V − Q)·N = 0");
}

/* Q = (0,0,5), N = (0,0,1), P = 0, V = (1,0,2): a = N·V = 2; naive
 * d = −N·Q = −5, b = N·P + d = 0 − 5 = −5; stable b = N·(P − Q) = −5. */
Test(plane, derivation_shows_each_coefficient)
{
    rs_object o = plane(v3(0, 0, 5), v3(0, 0, 1));
    rs_trace_object t;
    rs_hit h;
    char buf[256];
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(1, 0, 2), RS_FORMULA_NAIVE, &h, &t), 1);
    cr_expect_str_eq(derived(&t, "d", buf, sizeof buf), "d = −N·Q = −(0, 0, 1)·(0, 0, 5) = -5");
    cr_expect_str_eq(derived(&t, "a", buf, sizeof buf), "a = N·V = (0, 0, 1)·(1, 0, 2) = 2");
    cr_expect_str_eq(derived(&t, "b", buf, sizeof buf), "b = N·P + d = (0, 0, 1)·(0, 0, 0) + -5 = -5");
    cr_expect_str_eq(derived(&t, "s", buf, sizeof buf), "s = −b/a = −(-5)/2");
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(1, 0, 2), RS_FORMULA_STABLE, &h, &t), 1);
    cr_expect_null(derived(&t, "d", buf, sizeof buf), "the stable family forms no d");
    cr_expect_str_eq(derived(&t, "b", buf, sizeof buf),
                     "b = N·P + d = N·(P − Q) = (0, 0, 1)·((0, 0, 0) − (0, 0, 5)) = -5");
}
