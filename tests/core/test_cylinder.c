/*
 * test_cylinder.c — tests for core/cylinder.c.
 *
 * The cylinder stands on C = (0,0,0) along A = (0,0,1) (given as (0,0,3),
 * normalised by validate), r = 1, h = 2. Side: with f = P − C and the parts
 * across the axis f⊥, V⊥: a = V⊥·V⊥, b = 2·V⊥·f⊥, c = f⊥·f⊥ − r²; caps at
 * s = −(f·A)/(V·A) and (h − f·A)/(V·A).
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/object.h"
#include "objects_fixture.h"

static rs_object cylinder(vec3 C, vec3 A, real r, real h)
{
    rs_object o = {.kind = RS_CYLINDER};
    o.u.cylinder.base = C;
    o.u.cylinder.axis = A;
    o.u.cylinder.radius = r;
    o.u.cylinder.height = h;
    return validated(o);
}

static rs_object standard(void) { return cylinder(v3(0, 0, 0), v3(0, 0, 3), 1, 2); }

/* P = (−3,0,1), V = (2,0,0): f⊥ = (−3,0,0), V⊥ = (2,0,0), a = 4, b = −12,
 * c = 8, Δ = 144 − 128 = 16, s = (12 ∓ 4)/8 = 1 and 2, both at height 1.
 * Hit (−1,0,1), normal (−1,0,0). V ⊥ A: no cap roots. */
Test(cylinder, side_hit)
{
    rs_object o = standard();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(-3, 0, 1), v3(2, 0, 0), formulas[i], &h, &t), 1);
        cr_expect_near(rs_trace_find(&t, "a")->v[0], 4, EPS);
        cr_expect_near(rs_trace_find(&t, "b")->v[0], -12, EPS);
        cr_expect_near(rs_trace_find(&t, "c")->v[0], 8, EPS);
        cr_expect_near(rs_trace_find(&t, "Δ")->v[0], 16, EPS);
        cr_expect_null(rs_trace_find(&t, "s_base"));
        cr_assert_eq(t.nroots, 2);
        cr_expect_near(t.roots[0], 1, EPS);
        cr_expect_near(t.roots[1], 2, EPS);
        cr_expect_near(h.s, 1, EPS);
        expect_vec(h.point, -1, 0, 1);
        expect_vec(h.normal, -1, 0, 0);
        cr_expect_str_eq(t.kind, "cylinder");
    }
}

/* P = (0.5,0,5), V = (0,0,−1): V ∥ A so a = 0 and the side is never
 * crossed; caps at s = 5 (base) and s = 3 (top). Hit (0.5,0,2), normal A. */
Test(cylinder, cap_hit)
{
    rs_object o = standard();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0.5, 0, 5), v3(0, 0, -1), formulas[i], &h, &t), 1);
        cr_expect_near(rs_trace_find(&t, "s_base")->v[0], 5, EPS);
        cr_expect_near(rs_trace_find(&t, "s_top")->v[0], 3, EPS);
        cr_expect_null(rs_trace_find(&t, "Δ"));
        cr_assert_eq(t.nroots, 2);
        cr_expect_near(h.s, 3, EPS);
        expect_vec(h.point, 0.5, 0, 2);
        expect_vec(h.normal, 0, 0, 1);
    }
}

/* P = (−2,0,3), V = (1,0,−1), a diagonal through both rims. Side:
 * f⊥ = (−2,0,0), a = 1, b = −4, c = 3, s = 1 and 3 at heights 2 and 0.
 * Caps: top s = (2 − 3)/(−1) = 1 at (−1,0,2), base s = 3 at (1,0,0), both
 * at distance r from the axis. Every root is doubled: 1, 1, 3, 3. */
Test(cylinder, through_both_rims)
{
    rs_object o = standard();
    rs_trace_object t;
    rs_hit h;
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-2, 0, 3), v3(1, 0, -1), RS_FORMULA_STABLE, &h, &t), 1);
    cr_expect_eq(t.nroots, 4);
    cr_expect_near(t.roots[0], 1, EPS);
    cr_expect_near(t.roots[3], 3, EPS);
    cr_expect_near(h.s, 1, EPS);
    expect_vec(h.point, -1, 0, 2);
}

/* P = (−3,2,1), V = (1,0,0): f⊥ = (−3,2,0), a = 1, b = −6, c = 12,
 * Δ = −12: miss. P = (−3,0,3): c = 8, Δ = 4, and the side roots 2 and 4
 * lie at height 3 > h:
 * the infinite cylinder is hit, this one is not. */
Test(cylinder, misses)
{
    rs_object o = standard();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(-3, 2, 1), v3(1, 0, 0), formulas[i], &h, &t), 0);
        cr_expect_near(rs_trace_find(&t, "Δ")->v[0], -12, EPS);
        cr_expect_str_eq(t.why, "the line misses the cylinder");
        cr_expect_eq(rs_object_intersect(&o, 0, v3(-3, 0, 3), v3(1, 0, 0), formulas[i], &h, &t), 0);
        cr_expect_near(rs_trace_find(&t, "Δ")->v[0], 4, EPS);
        cr_expect_eq(t.nroots, 0);
    }
}

/* P = (−3,1,1), V = (1,0,0): f⊥ = (−3,1,0), c = 9, Δ = 36 − 36 = 0:
 * tangent at s = 3, (0,1,1), normal (0,1,0). */
Test(cylinder, tangent)
{
    rs_object o = standard();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(-3, 1, 1), v3(1, 0, 0), formulas[i], &h, &t), 1);
        cr_expect_eq(rs_trace_find(&t, "Δ")->v[0], 0);
        cr_expect_eq(t.nroots, 1);
        cr_expect_near(h.s, 3, EPS);
        expect_vec(h.normal, 0, 1, 0);
    }
}

/* P = (0,0,1), V = (1,0,0): roots −1 and 1; the far one, normal (1,0,0).
 * P = (3,0,1): roots −4 and −2, behind. */
Test(cylinder, inside_and_behind)
{
    rs_object o = standard();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 1), v3(1, 0, 0), formulas[i], &h, &t), 1);
        cr_expect_eq(t.chosen, 1);
        cr_expect_near(h.s, 1, EPS);
        expect_vec(h.normal, 1, 0, 0);
        cr_expect_str_eq(t.why, "origin inside: the nearest root with s > 0");
        cr_expect_eq(rs_object_intersect(&o, 0, v3(3, 0, 1), v3(1, 0, 0), formulas[i], &h, &t), 0);
        cr_expect_near(t.roots[0], -4, EPS);
        cr_expect_near(t.roots[1], -2, EPS);
        cr_expect_str_eq(t.why, "all roots negative: the cylinder is behind the observer");
    }
}

/* Hard case, as for the sphere: a cylinder of radius 10⁻³ across the line
 * (C = (−1,0,10⁵), A = x, h = 2), hit from 0 along z. Exact s = 10⁵ − 10⁻³.
 * The naive Δ cancels (error ~4·10⁻⁴); the stable one, from the offset l
 * of the line's nearest point to the axis, does not. */
#if !defined(RS_REAL_FLOAT) && !defined(RS_REAL_LONG) && !defined(RS_REAL_QUAD) /* double's figures */
Test(cylinder, stable_is_accurate_on_a_thin_far_cylinder)
{
    rs_object o = cylinder(v3(-1, 0, 1e5), v3(1, 0, 0), 1e-3, 2);
    real exact = 1e5 - 1e-3;
    rs_hit hs, hn;
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_STABLE, &hs, NULL), 1);
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_NAIVE, &hn, NULL), 1);
    cr_expect(r_fabs(hs.s - exact) <= 2e-11, "stable error %g", (double)(hs.s - exact));
    cr_expect(r_fabs(hn.s - exact) >= 1e-4, "naive error %g", (double)(hn.s - exact));
}
#endif

Test(cylinder, validate)
{
    const rs_kind_info *k = rs_kinds[RS_CYLINDER];
    rs_error e;
    int bad = 99;
    rs_object o = {.kind = RS_CYLINDER};
    o.u.cylinder.axis = v3(0, 0, 0);
    o.u.cylinder.radius = 1;
    o.u.cylinder.height = 1;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_eq(bad, 1);
    cr_expect_str_eq(k->attrs[bad].name, "axis");
    o.u.cylinder.axis = v3(0, 5, 0);
    o.u.cylinder.radius = -1;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_str_eq(k->attrs[bad].name, "radius");
    o.u.cylinder.radius = 1;
    o.u.cylinder.height = 0;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_str_eq(k->attrs[bad].name, "height");
    o.u.cylinder.height = 1;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_OK);
    expect_vec(o.u.cylinder.axis, 0, 1, 0);
}

/* side_hit's line, P = (−3,0,1), V = (2,0,0): f = (−3,0,1), f⊥ = (−3,0,0),
 * V⊥ = (2,0,0), a = 4, b = 2·(2·(−3)) = −12, c = 9 − 1 = 8,
 * Δ = 144 − 128 = 16; stable: l = f⊥ − (b/2a)·V⊥ = (−3,0,0) + 1.5·(2,0,0) = 0,
 * Δ = 4a·(r − |l|)·(r + |l|) = 16. V ⊥ A: no cap root, so no cap line. */
Test(cylinder, derivation_shows_each_coefficient)
{
    rs_object o = standard();
    rs_trace_object t;
    rs_hit h;
    char buf[512];
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(-3, 0, 1), v3(2, 0, 0), formulas[i], &h, &t), 1);
        cr_expect_str_eq(derived(&t, "f⊥", buf, sizeof buf), "f⊥ = f − (f·A)·A = (-3, 0, 0)");
        cr_expect_str_eq(derived(&t, "a", buf, sizeof buf), "a = V⊥·V⊥ = (2, 0, 0)·(2, 0, 0) = 4");
        cr_expect_str_eq(derived(&t, "b", buf, sizeof buf), "b = 2·V⊥·f⊥ = 2·(2, 0, 0)·(-3, 0, 0) = -12");
        cr_expect_str_eq(derived(&t, "c", buf, sizeof buf), "c = f⊥·f⊥ − r² = (-3, 0, 0)·(-3, 0, 0) − 1² = 8");
        cr_expect(strchr(derived(&t, "s_base", buf, sizeof buf), '?'), "s_base was not recorded");
    }
    cr_expect_str_eq(derived(&t, "Δ", buf, sizeof buf), "Δ = b² − 4ac = (-12)² − 4·4·8 = 16");
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-3, 0, 1), v3(2, 0, 0), RS_FORMULA_STABLE, &h, &t), 1);
    cr_expect_str_eq(derived(&t, "Δ", buf, sizeof buf),
                     "Δ = b² − 4ac = 4a·(r − |l|)·(r + |l|) = 4·4·(1 − |(0, 0, 0)|)·(1 + |(0, 0, 0)|) = 16");
}
