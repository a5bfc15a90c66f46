/*
 * test_cone.c — tests for core/cone.c.
 *
 * The cone has its apex at C = (0,0,0), axis A = (0,0,1) towards the base,
 * r = 1, h = 1, so k = r/h = 1 and m = 1 + k² = 2: the side is
 * x² + y² = z² for 0 ≤ z ≤ 1, the cap the unit disk at z = 1. With f = P − C:
 * a = V·V − m(V·A)², b = 2(V·f − m(V·A)(f·A)), c = f·f − m(f·A)².
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/object.h"
#include "objects_fixture.h"

#define H ((real)0.70710678118654752440L) /* 1/√2 */

static rs_object cone(void)
{
    rs_object o = {.kind = RS_CONE};
    o.u.cone.apex = v3(0, 0, 0);
    o.u.cone.axis = v3(0, 0, 1);
    o.u.cone.radius = 1;
    o.u.cone.height = 1;
    return o;
}

/* P = (−2,0,0.5), V = (1,0,0): f·A = 0.5, V·A = 0, a = 1, b = −4,
 * c = 4.25 − 0.5 = 3.75, Δ = 1, s = 1.5 and 2.5 (x = ∓0.5 where the
 * radius at z = 0.5 is 0.5). The normal at (−0.5,0,0.5) is the gradient
 * Y − m(Y·A)A = (−0.5,0,−0.5), unit (−1/√2, 0, −1/√2). */
Test(cone, side_hit)
{
    rs_object o = cone();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(-2, 0, 0.5), v3(1, 0, 0), formulas[i], &h, &t), 1);
        cr_expect_near(rs_trace_find(&t, "m")->v[0], 2, EPS);
        cr_expect_near(rs_trace_find(&t, "a")->v[0], 1, EPS);
        cr_expect_near(rs_trace_find(&t, "b")->v[0], -4, EPS);
        cr_expect_near(rs_trace_find(&t, "c")->v[0], 3.75, EPS);
        cr_expect_near(rs_trace_find(&t, "Δ")->v[0], 1, EPS);
        cr_assert_eq(t.nroots, 2);
        cr_expect_near(t.roots[0], 1.5, EPS);
        cr_expect_near(t.roots[1], 2.5, EPS);
        cr_expect_near(h.s, 1.5, EPS);
        expect_vec(h.point, -0.5, 0, 0.5);
        expect_vec(h.normal, -H, 0, -H);
    }
}

/* P = (0,0,2), V = (0,0,−1), down the axis: a = 1 − 2 = −1, b = 4, c = −4,
 * Δ = 0: the double root s = 2 at the apex; the cap at s = 1. The cap is
 * first: hit (0,0,1), normal A. */
Test(cone, down_the_axis_hits_the_cap)
{
    rs_object o = cone();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 2), v3(0, 0, -1), formulas[i], &h, &t), 1);
        cr_expect_near(rs_trace_find(&t, "Δ")->v[0], 0, EPS);
        cr_expect_near(rs_trace_find(&t, "s_base")->v[0], 1, EPS);
        cr_assert_eq(t.nroots, 2);
        cr_expect_near(t.roots[1], 2, EPS);
        cr_expect_near(h.s, 1, EPS);
        expect_vec(h.point, 0, 0, 1);
        expect_vec(h.normal, 0, 0, 1);
    }
}

/* V = (0,1,0) from (−2,0,0.5): a = 1, b = 0, c = 3.75, Δ = −15: miss.
 * P = (−2,0,−0.5): the quadratic has the roots 1.5 and 2.5 but at height
 * −0.5, on the mirrored cone below the apex: no root of this cone. */
Test(cone, misses)
{
    rs_object o = cone();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(-2, 0, 0.5), v3(0, 1, 0), formulas[i], &h, &t), 0);
        cr_expect_near(rs_trace_find(&t, "Δ")->v[0], -15, EPS);
        cr_expect_eq(rs_object_intersect(&o, 0, v3(-2, 0, -0.5), v3(1, 0, 0), formulas[i], &h, &t), 0);
        cr_expect_near(rs_trace_find(&t, "Δ")->v[0], 1, EPS);
        cr_expect_eq(t.nroots, 0);
        cr_expect_str_eq(t.why, "the line misses the cone");
    }
}

/* The grazing line P = (−2,0.5,0.5), V = (1,0,0): f = (−2,0.5,0.5), a = 1,
 * b = −4, c = 4.5 − 0.5 = 4, Δ = 0: it touches at s = 2, (0,0.5,0.5), where
 * the radius is 0.5; normal (0,0.5,−0.5), unit (0, 1/√2, −1/√2). */
Test(cone, tangent)
{
    rs_object o = cone();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(-2, 0.5, 0.5), v3(1, 0, 0), formulas[i], &h, &t), 1);
        cr_expect_eq(rs_trace_find(&t, "Δ")->v[0], 0);
        cr_expect_eq(t.nroots, 1);
        cr_expect_near(h.s, 2, EPS);
        expect_vec(h.normal, 0, H, -H);
    }
}

/* P = (0,0,0.5), V = (1,0,0): c = 0.25 − 0.5 = −0.25, roots ±0.5, the far
 * one at (0.5,0,0.5), normal (1/√2, 0, −1/√2). P = (2,0,0.5): roots −2.5
 * and −1.5, behind. */
Test(cone, inside_and_behind)
{
    rs_object o = cone();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0.5), v3(1, 0, 0), formulas[i], &h, &t), 1);
        cr_expect_eq(t.chosen, 1);
        cr_expect_near(h.s, 0.5, EPS);
        expect_vec(h.normal, H, 0, -H);
        cr_expect_eq(rs_object_intersect(&o, 0, v3(2, 0, 0.5), v3(1, 0, 0), formulas[i], &h, &t), 0);
        cr_expect_near(t.roots[0], -2.5, EPS);
        cr_expect_str_eq(t.why, "all roots negative: the cone is behind the observer");
    }
}

/* V exactly along a line of the cone's surface: P = (−0.5,0,0), V = (1,0,1):
 * a = 2 − 2 = 0, b = 2·(−0.5) = −1, c = 0.25, so the equation is linear,
 * −s + 0.25 = 0: s = 0.25 at (−0.25,0,0.25); the cap follows at s = 1. */
Test(cone, parallel_to_a_generator_is_linear)
{
    rs_object o = cone();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(-0.5, 0, 0), v3(1, 0, 1), formulas[i], &h, &t), 1);
        cr_expect_eq(rs_trace_find(&t, "a")->v[0], 0);
        cr_expect_near(h.s, 0.25, EPS);
        expect_vec(h.point, -0.25, 0, 0.25);
        cr_expect_eq(t.nroots, 2);
        cr_expect_near(t.roots[1], 1, EPS);
    }
}

/* Hard case: the same line tilted by ε = 10⁻⁸, V = (1,0,1 + ε): a ≈ −2ε.
 * Exact: s = 0.5/(2 + ε) = 0.24999999875. The naive (−b + √Δ)/2a divides
 * a cancelled difference by 2a and gets 0.25 (error 1.25·10⁻⁹); the q-form
 * c/q does not cancel. */
#if !defined(RS_REAL_FLOAT) && !defined(RS_REAL_LONG) && !defined(RS_REAL_QUAD) /* double's figures */
Test(cone, stable_is_accurate_nearly_along_a_generator)
{
    rs_object o = cone();
    real eps = 1e-8, exact = 0.5 / (2 + eps);
    rs_hit hs, hn;
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-0.5, 0, 0), v3(1, 0, 1 + eps), RS_FORMULA_STABLE, &hs, NULL), 1);
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-0.5, 0, 0), v3(1, 0, 1 + eps), RS_FORMULA_NAIVE, &hn, NULL), 1);
    cr_expect(r_fabs(hs.s - exact) <= 1e-15, "stable error %g", (double)(hs.s - exact));
    cr_expect(r_fabs(hn.s - exact) >= 1e-10, "naive error %g", (double)(hn.s - exact));
}
#endif

Test(cone, validate)
{
    const rs_kind_info *k = rs_kinds[RS_CONE];
    rs_error e;
    int bad = 99;
    rs_object o = cone();
    o.u.cone.axis = v3(0, 0, 0);
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_str_eq(k->attrs[bad].name, "axis");
    o = cone();
    o.u.cone.radius = -1;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_str_eq(k->attrs[bad].name, "radius");
    o = cone();
    o.u.cone.height = -2;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_eq(bad, 3);
    cr_expect_str_eq(k->attrs[bad].name, "height");
    o = cone();
    o.u.cone.axis = v3(0, 0, -4);
    cr_expect_eq(k->validate(&o, &bad, &e), RS_OK);
    expect_vec(o.u.cone.axis, 0, 0, -1);
}
