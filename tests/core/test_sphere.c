/*
 * test_sphere.c — tests for core/sphere.c and the dispatcher in core/object.c.
 *
 * Every expected number is worked by hand in the comment above its test, from
 * f = P − C, a = V·V, b = 2·V·f, c = f·f − r², Δ = b² − 4ac, s = (−b ± √Δ)/2a.
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/object.h"
#include "objects_fixture.h"

static rs_object sphere(vec3 C, real r)
{
    rs_object o = {.kind = RS_SPHERE};
    o.u.sphere.center = C;
    o.u.sphere.radius = r;
    return o;
}

/* C = (0,0,5), r = 1, P = 0, V = (0,0,2): f = (0,0,−5), a = 4, b = −20,
 * c = 24, Δ = 400 − 384 = 16, s = (20 ∓ 4)/8 = 2 and 3. V is not unit: the
 * hit P + 2·V = (0,0,4) is the near pole, normal (0,0,−1). */
Test(sphere, hit_with_non_unit_V)
{
    rs_object o = sphere(v3(0, 0, 5), 1);
    for (int i = 0; i < 2; i++) {
        rs_hit h;
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 2), formulas[i], &h, NULL), 1);
        cr_expect_near(h.s, 2, EPS);
        expect_vec(h.point, 0, 0, 4);
        expect_vec(h.normal, 0, 0, -1);
    }
}

/* V = (0,1,1): a = 2, b = −10, c = 24, Δ = 100 − 192 = −92 < 0. */
Test(sphere, miss)
{
    rs_object o = sphere(v3(0, 0, 5), 1);
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 1, 1), formulas[i], &h, &t), 0);
        cr_expect_near(rs_trace_find(&t, "Δ")->v[0], -92, EPS);
        cr_expect_eq(t.nroots, 0);
        cr_expect_eq(t.hit, 0);
        cr_expect_eq(t.chosen, -1);
        cr_expect_str_eq(t.why, "Δ < 0: the line misses the sphere");
    }
}

/* C = (1,0,5), r = 1, V = (0,0,1): f = (−1,0,−5), a = 1, b = −10,
 * c = 25, Δ = 0: one double root s = 5 at (0,0,5), normal (−1,0,0). */
Test(sphere, tangent)
{
    rs_object o = sphere(v3(1, 0, 5), 1);
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), formulas[i], &h, &t), 1);
        cr_expect_eq(rs_trace_find(&t, "Δ")->v[0], 0);
        cr_expect_eq(t.nroots, 1);
        cr_expect_near(h.s, 5, EPS);
        expect_vec(h.point, 0, 0, 5);
        expect_vec(h.normal, -1, 0, 0);
        cr_expect_str_eq(t.why, "Δ = 0: the line touches the sphere (one double root)");
    }
}

/* C = 0, r = 2, P = 0, V = (1,0,0): a = 1, b = 0, c = −4, Δ = 16, roots
 * −2 and 2; the observer is inside, so the far root s = 2 is taken and the
 * outward normal (1,0,0) points along the ray. */
Test(sphere, origin_inside)
{
    rs_object o = sphere(v3(0, 0, 0), 2);
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 3, v3(0, 0, 0), v3(1, 0, 0), formulas[i], &h, &t), 1);
        cr_expect_eq(t.object, 3);
        cr_expect_eq(t.nroots, 2);
        cr_expect_near(t.roots[0], -2, EPS);
        cr_expect_near(t.roots[1], 2, EPS);
        cr_expect_eq(t.chosen, 1);
        cr_expect_eq(t.negative_root, 1);
        cr_expect_near(h.s, 2, EPS);
        expect_vec(h.normal, 1, 0, 0);
        cr_expect_str_eq(t.why, "origin inside: the far root");
    }
}

/* A record is reused from test to test (the stepper keeps one per object):
 * the miss of the test `miss` written over the hit of `origin_inside`
 * (two roots, one negative, the far one chosen) reads as the miss alone,
 * as a record begun over any leftover bytes (here 0xA5) does. */
Test(sphere, a_record_begun_again_keeps_nothing_of_the_test_before)
{
    rs_object inside = sphere(v3(0, 0, 0), 2), away = sphere(v3(0, 0, 5), 1);
    rs_trace_object t, fresh;
    rs_hit h;
    memset(&fresh, 0xA5, sizeof fresh);
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&inside, 3, v3(0, 0, 0), v3(1, 0, 0), formulas[i], &h, &t), 1);
        cr_assert(t.nroots == 2 && t.negative_root == 1 && t.hit == 1 && t.chosen == 1);
        cr_assert_eq(rs_object_intersect(&away, 0, v3(0, 0, 0), v3(0, 1, 1), formulas[i], &h, &t), 0);
        cr_assert_eq(rs_object_intersect(&away, 0, v3(0, 0, 0), v3(0, 1, 1), formulas[i], &h, &fresh), 0);
        cr_expect_eq(t.object, 0);
        cr_expect_eq(t.nroots, 0);
        cr_expect_eq(t.chosen, -1);
        cr_expect_eq(t.hit, 0);
        cr_expect_eq(t.negative_root, 0);
        cr_expect_eq(t.nan, 0);
        cr_expect_eq(t.s, 0);
        expect_vec(t.point, 0, 0, 0);
        expect_vec(t.normal, 0, 0, 0);
        cr_expect_str_eq(t.why, "Δ < 0: the line misses the sphere");
        cr_expect_near(rs_trace_find(&t, "Δ")->v[0], -92, EPS);
        cr_assert_eq(t.nterms, fresh.nterms);
        for (int k = 0; k < t.nterms; k++)
            cr_expect(strcmp(t.terms[k].name, fresh.terms[k].name) == 0 &&
                          t.terms[k].dim == fresh.terms[k].dim &&
                          memcmp(t.terms[k].v, fresh.terms[k].v, (size_t)t.terms[k].dim * sizeof(real)) == 0,
                      "term %d (%s)", k, t.terms[k].name);
        cr_expect(fresh.nroots == 0 && fresh.chosen == -1 && fresh.hit == 0 && fresh.negative_root == 0 &&
                      fresh.nan == 0 && fresh.s == 0 && fresh.point.x == 0 && fresh.normal.z == 0 &&
                      fresh.object == 0 && fresh.kind == t.kind && fresh.why == t.why);
    }
}

/* C = (0,0,−5), r = 1, V = (0,0,1): f = (0,0,5), b = 10, c = 24, Δ = 4,
 * roots −6 and −4: the whole sphere is behind the observer. */
Test(sphere, behind_the_observer)
{
    rs_object o = sphere(v3(0, 0, -5), 1);
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), formulas[i], &h, &t), 0);
        cr_expect_eq(t.nroots, 2);
        cr_expect_near(t.roots[0], -6, EPS);
        cr_expect_near(t.roots[1], -4, EPS);
        cr_expect_eq(t.negative_root, 1);
        cr_expect_eq(t.hit, 0);
        cr_expect_str_eq(t.why, "both roots negative: the sphere is behind the observer");
    }
}

/* The record of the first test: inputs, coefficients, Δ, both roots,
 * the choice and the hit, and the substituted equation filled in. */
Test(sphere, record_holds_the_hand_worked_numbers)
{
    rs_object o = sphere(v3(0, 0, 5), 1);
    rs_trace_object t;
    rs_hit h;
    cr_assert_eq(rs_object_intersect(&o, 1, v3(0, 0, 0), v3(0, 0, 2), RS_FORMULA_STABLE, &h, &t), 1);
    cr_expect_str_eq(t.kind, "sphere");
    cr_expect_str_eq(t.equation, "|P + s·V − C|² = r²");
    cr_expect(strstr(t.method, "stable") != NULL);
    cr_expect_near(rs_trace_find(&t, "r")->v[0], 1, EPS);
    cr_expect_near(rs_trace_find(&t, "C")->v[2], 5, EPS);
    cr_expect_near(rs_trace_find(&t, "V")->v[2], 2, EPS);
    cr_expect_near(rs_trace_find(&t, "a")->v[0], 4, EPS);
    cr_expect_near(rs_trace_find(&t, "b")->v[0], -20, EPS);
    cr_expect_near(rs_trace_find(&t, "c")->v[0], 24, EPS);
    cr_expect_near(rs_trace_find(&t, "Δ")->v[0], 16, EPS);
    cr_assert_eq(t.nroots, 2);
    cr_expect_near(t.roots[0], 2, EPS);
    cr_expect_near(t.roots[1], 3, EPS);
    cr_expect_eq(t.chosen, 0);
    cr_expect_eq(t.hit, 1);
    cr_expect_near(t.s, 2, EPS);
    expect_vec(t.point, 0, 0, 4);
    expect_vec(t.normal, 0, 0, -1);
    cr_expect_eq(t.negative_root, 0);
    cr_expect_eq(t.nan, 0);
    cr_expect_str_eq(t.why, "nearest root with s > 0");
    char buf[128];
    rs_trace_expand(&t, t.substituted, 6, buf, sizeof buf);
    cr_expect_str_eq(buf, "4·s² + -20·s + 24 = 0");

    cr_assert_eq(rs_object_intersect(&o, 1, v3(0, 0, 0), v3(0, 0, 2), RS_FORMULA_NAIVE, &h, &t), 1);
    cr_expect(strstr(t.method, "naive") != NULL);
    cr_expect_near(rs_trace_find(&t, "Δ")->v[0], 16, EPS);
}

/* Easy rays through a unit sphere at (1,2,10): both families give the same
 * s to the last few bits. */
Test(sphere, stable_and_naive_agree_on_easy_cases)
{
    rs_object o = sphere(v3(1, 2, 10), 1);
    vec3 Vs[] = {v3(0.1, 0.2, 1), v3(0.15, 0.2, 1), v3(0.1, 0.25, 1), v3(0.3, 0.6, 3)};
    for (int i = 0; i < 4; i++) {
        rs_hit hs, hn;
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), Vs[i], RS_FORMULA_STABLE, &hs, NULL), 1);
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), Vs[i], RS_FORMULA_NAIVE, &hn, NULL), 1);
        cr_expect(r_fabs(hs.s - hn.s) <= EPS * hs.s, "s %.17g vs %.17g", (double)hs.s, (double)hn.s);
    }
}

/* Hard case: a sphere of radius 10⁻³ at distance 10⁵, hit head-on from 0
 * along V = (0,0,1). Exact: s = 10⁵ − 10⁻³. In c = f·f − r² the r² = 10⁻⁶
 * falls below the last bit of 10¹⁰ and the naive Δ = b² − 4ac is a
 * difference of two numbers near 4·10¹⁰: it comes out 7.6·10⁻⁶ instead of
 * 4·10⁻⁶ and s is off by ~4·10⁻⁴, 38% of the radius. The stable Δ, from
 * |l| = 0, is exact, and s is within one unit of its last place. */
#if !defined(RS_REAL_FLOAT) && !defined(RS_REAL_LONG) && !defined(RS_REAL_QUAD) /* double's figures */
Test(sphere, stable_is_accurate_on_a_tiny_far_sphere)
{
    rs_object o = sphere(v3(0, 0, 1e5), 1e-3);
    real exact = 1e5 - 1e-3;
    rs_hit hs, hn;
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_STABLE, &hs, NULL), 1);
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_NAIVE, &hn, NULL), 1);
    cr_expect(r_fabs(hs.s - exact) <= 2e-11, "stable error %g", (double)(hs.s - exact));
    cr_expect(r_fabs(hn.s - exact) >= 1e-4, "naive error %g", (double)(hn.s - exact));
}

/* Same distance, r = 10⁻⁴, the line passing 1.1·r from C: a clear miss.
 * The naive c rounds to exactly 10¹⁰ so Δ = 0 and it reports a tangent hit;
 * the stable Δ = 4·(r² − (1.1r)²) < 0. */
Test(sphere, naive_hits_a_sphere_the_line_misses)
{
    rs_object o = sphere(v3(0, 1.1e-4, 1e5), 1e-4);
    rs_hit h;
    cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_STABLE, &h, NULL), 0);
    cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_NAIVE, &h, NULL), 1);
}
#endif

/* The observer on the surface, looking in: the root s = 0 is the surface it
 * stands on and is skipped (s > RS_S_MIN); C = (0,0,1), r = 1, V = (0,0,1)
 * gives roots 0 and 2. */
Test(sphere, root_at_the_observer_is_skipped)
{
    rs_object o = sphere(v3(0, 0, 1), 1);
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), formulas[i], &h, NULL), 1);
        cr_expect_near(h.s, 2, EPS);
    }
}

Test(sphere, zero_V_is_a_miss)
{
    rs_object o = sphere(v3(0, 0, 5), 1);
    rs_trace_object t;
    rs_hit h;
    cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 0), RS_FORMULA_STABLE, &h, &t), 0);
    cr_expect_eq(t.nan, 0);
}

Test(sphere, validate)
{
    const rs_kind_info *k = rs_kinds[RS_SPHERE];
    rs_error e;
    int bad = 99;
    rs_object o = sphere(v3(0, 0, 0), -1);
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_eq(bad, 1);
    cr_expect_str_eq(k->attrs[bad].name, "radius");
    cr_expect(strstr(e.msg, "radius") != NULL, "%s", e.msg);
    o.u.sphere.radius = 0;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_eq(bad, 1);
    o.u.sphere.radius = 0.5;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_OK);
    cr_expect_eq(bad, -1);
}

Test(object, table_and_lookup)
{
    cr_expect_eq(rs_kind_lookup("sphere", 6), RS_SPHERE);
    cr_expect_eq(rs_kind_lookup("plane center", 5), RS_PLANE);
    cr_expect_eq(rs_kind_lookup("sph", 3), -1);
    cr_expect_eq(rs_kind_lookup("spheres", 7), -1);
    cr_expect_str_eq(rs_kinds[RS_SPHERE]->name, "sphere");
    cr_expect_eq(rs_kinds[RS_SPHERE]->nattrs, 2);
    cr_expect_str_eq(rs_kinds[RS_SPHERE]->attrs[0].name, "center");
    cr_expect_eq(rs_kinds[RS_SPHERE]->attrs[1].offset, offsetof(rs_object, u.sphere.radius));
    cr_expect_str_eq(rs_formula_name(RS_FORMULA_STABLE), "stable");
    cr_expect_str_eq(rs_formula_name(RS_FORMULA_NAIVE), "naive");
}

/* C = (0,0,5), r = 1, P = 0, V = (0,0,1): f = P − C = (0,0,−5), a = V·V = 1,
 * b = 2·V·f = −10, c = f·f − r² = 25 − 1 = 24, Δ = b² − 4ac = 100 − 96 = 4;
 * stable: l = f − (b/2a)·V = (0,0,−5) + 5·(0,0,1) = 0 and
 * Δ = 4a·(r² − |l|²) = 4. Each line: symbolic form = numbers = value. */
Test(sphere, derivation_shows_each_coefficient)
{
    rs_object o = sphere(v3(0, 0, 5), 1);
    rs_trace_object t;
    rs_hit h;
    char buf[256];
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), formulas[i], &h, &t), 1);
        cr_expect_str_eq(derived(&t, "f", buf, sizeof buf), "f = P − C = (0, 0, 0) − (0, 0, 5) = (0, 0, -5)");
        cr_expect_str_eq(derived(&t, "a", buf, sizeof buf), "a = V·V = (0, 0, 1)·(0, 0, 1) = 1");
        cr_expect_str_eq(derived(&t, "b", buf, sizeof buf), "b = 2·V·f = 2·(0, 0, 1)·(0, 0, -5) = -10");
        cr_expect_str_eq(derived(&t, "c", buf, sizeof buf), "c = f·f − r² = (0, 0, -5)·(0, 0, -5) − 1² = 24");
    }
    cr_expect_str_eq(derived(&t, "Δ", buf, sizeof buf), "Δ = b² − 4ac = (-10)² − 4·1·24 = 4");
    cr_expect_null(derived(&t, "l", buf, sizeof buf), "the naive family has no l");
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_STABLE, &h, &t), 1);
    cr_expect_str_eq(derived(&t, "l", buf, sizeof buf), "l = f − (b/2a)·V = (0, 0, 0)");
    cr_expect_str_eq(derived(&t, "Δ", buf, sizeof buf),
                     "Δ = b² − 4ac = 4a·(r² − |l|²) = 4·1·(1² − |(0, 0, 0)|²) = 4");
}
