/*
 * test_torus.c — tests for core/torus.c and the naive quartic's solver of
 * core/solve.c.
 *
 * The torus is centred at 0 with axis z, R = 2, r = 0.5. In its plane z = 0
 * the tube crosses the x axis at x = ±1.5 and ±2.5; at height z the tube's
 * section is (ρ − 2)² + z² = 0.25.
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/object.h"
#include "objects_fixture.h"

static rs_object torus(void)
{
    rs_object o = {.kind = RS_TORUS};
    o.u.torus.center = v3(0, 0, 0);
    o.u.torus.axis = v3(0, 0, 1);
    o.u.torus.major = 2;
    o.u.torus.minor = 0.5;
    return o;
}

static real term(const rs_trace_object *t, const char *name)
{
    const rs_term *m = rs_trace_find(t, name);
    cr_assert_not_null(m, "term %s", name);
    return m->v[0];
}

/* From P = (−5,0,0) along V = (1,0,0): four crossings at x = −2.5, −1.5,
 * 1.5, 2.5, so s = 2.5, 3.5, 6.5, 7.5. The nearest is the outer side of
 * the tube at (−2.5,0,0), normal (−1,0,0). */
Test(torus, diameter_gives_four_roots_ascending)
{
    rs_object o = torus();
    rs_trace_object t;
    rs_hit h;
    static const real want[4] = {2.5, 3.5, 6.5, 7.5};
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(-5, 0, 0), v3(1, 0, 0), formulas[i], &h, &t), 1);
        cr_assert_eq(t.nroots, 4);
        for (int j = 0; j < 4; j++)
            cr_expect_near(t.roots[j], want[j], EPS);
        cr_expect_eq(t.chosen, 0);
        cr_expect_near(h.s, 2.5, EPS);
        expect_vec(h.point, -2.5, 0, 0);
        expect_vec(h.normal, -1, 0, 0);
        cr_expect_str_eq(t.why, "nearest root with s > 0");
    }
}

/*
 * The coefficients, by hand. α = V·V, β = 2f·V, γ = f·f, e = γ + R² − r²,
 * quartic α²s⁴ + 2αβs³ + (β² + 2αe − 4R²(α − va²))s² + (2βe − 4R²(β −
 * 2·va·fa))s + e² − 4R²(γ − fa²).
 * Naive, f = (−5,0,0): α = 1, β = −10, γ = 25, e = 28.75, va = fa = 0:
 * 1, −20, 100 + 57.5 − 16 = 141.5, −575 + 160 = −415, 826.5625 − 400 =
 * 426.5625 (= 2.5·3.5·6.5·7.5). Ferrari: x = y + 5 gives the depressed
 * y⁴ − 8.5y² + 14.0625 (p = −8.5, q = 0, r0 = 14.0625), biquadratic.
 * Stable: s0 = −f·V/V·V = 5, P' = 0, f' = 0: α = 1, β = γ = 0, e = 3.75:
 * 1, 0, 7.5 − 16 = −8.5, 0, 14.0625, recorded; the roots are found on the
 * distance form h(t) = (|t| − 2)² − 0.25 (ρ = |t|, Y·A = 0), t = ±1.5,
 * ±2.5, between its critical points ±2 (the circle of the tube's centres;
 * t = 0, on the axis, is the kink of ρ, cut but no critical point).
 */
Test(torus, record_holds_the_hand_worked_coefficients)
{
    rs_object o = torus();
    rs_trace_object t;
    rs_hit h;
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-5, 0, 0), v3(1, 0, 0), RS_FORMULA_NAIVE, &h, &t), 1);
    cr_expect_near(term(&t, "a"), 1, EPS);
    cr_expect_near(term(&t, "b"), -20, EPS);
    cr_expect_near(term(&t, "c"), 141.5, EPS);
    cr_expect_near(term(&t, "d"), -415, EPS);
    cr_expect_near(term(&t, "e"), 426.5625, EPS);
    cr_expect_near(term(&t, "p"), -8.5, EPS);
    cr_expect_near(term(&t, "q"), 0, EPS);
    cr_expect_near(term(&t, "r0"), 14.0625, EPS);
    char buf[160];
    rs_trace_expand(&t, t.substituted, 8, buf, sizeof buf);
    cr_expect_str_eq(buf, "1·s⁴ + -20·s³ + 141.5·s² + -415·s + 426.5625 = 0");

    cr_assert_eq(rs_object_intersect(&o, 0, v3(-5, 0, 0), v3(1, 0, 0), RS_FORMULA_STABLE, &h, &t), 1);
    cr_expect_near(term(&t, "s0"), 5, EPS);
    const rs_term *Pp = rs_trace_find(&t, "P'");
    cr_assert_not_null(Pp);
    expect_vec(v3(Pp->v[0], Pp->v[1], Pp->v[2]), 0, 0, 0);
    cr_expect_near(term(&t, "a"), 1, EPS);
    cr_expect_near(term(&t, "b"), 0, EPS);
    cr_expect_near(term(&t, "c"), -8.5, EPS);
    cr_expect_near(term(&t, "d"), 0, EPS);
    cr_expect_near(term(&t, "e"), 14.0625, EPS);
    cr_expect_near(term(&t, "τ1"), -2, EPS);
    cr_expect_near(term(&t, "τ2"), 2, EPS);
    cr_expect_null(rs_trace_find(&t, "τ3"));
    cr_expect_near(term(&t, "t1"), -2.5, EPS);
    cr_expect_near(term(&t, "t4"), 2.5, EPS);
    cr_expect(strstr(t.method, "stable") != NULL);
    rs_trace_expand(&t, t.substituted, 8, buf, sizeof buf);
    cr_expect_str_eq(buf, "1·t⁴ + 0·t³ + -8.5·t² + 0·t + 14.0625 = 0,  s = t + 5");
    cr_expect_eq(t.nan, 0);
}

/* The derivation writes the coefficients of the test above as formed from
 * f = P − C = (−5,0,0), V = (1,0,0), A = (0,0,1), R = 2, r = 0.5:
 * f·f + R² − r² = 28.75, so d = 4·(−5)·28.75 − 8·4·(−5 − 0) = −575 + 160 = −415
 * and e = 28.75² − 4·4·(25 − 0) = 826.5625 − 400 = 426.5625. */
Test(torus, derivation_shows_the_coefficients_formed)
{
    rs_object o = torus();
    rs_trace_object t;
    rs_hit h;
    char buf[1024];
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-5, 0, 0), v3(1, 0, 0), RS_FORMULA_NAIVE, &h, &t), 1);
    cr_expect_str_eq(derived(&t, "f", buf, sizeof buf), "f = P − C = (-5, 0, 0) − (0, 0, 0) = (-5, 0, 0)");
    cr_expect_str_eq(derived(&t, "d", buf, sizeof buf),
                     "d = 4·(V·f)·(f·f + R² − r²) − 8R²·(V·f − (V·A)·(f·A)) = "
                     "4·((1, 0, 0)·(-5, 0, 0))·((-5, 0, 0)·(-5, 0, 0) + 2² − 0.5²) − "
                     "8·2²·((1, 0, 0)·(-5, 0, 0) − ((1, 0, 0)·(0, 0, 1))·((-5, 0, 0)·(0, 0, 1))) = -415");
    cr_expect_str_eq(derived(&t, "e", buf, sizeof buf),
                     "e = (f·f + R² − r²)² − 4R²·(f·f − (f·A)²) = "
                     "((-5, 0, 0)·(-5, 0, 0) + 2² − 0.5²)² − 4·2²·((-5, 0, 0)·(-5, 0, 0) − "
                     "((-5, 0, 0)·(0, 0, 1))²) = 426.562");
    /* stable: the same forms at P' = P + 5·V = 0, f = 0 */
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-5, 0, 0), v3(1, 0, 0), RS_FORMULA_STABLE, &h, &t), 1);
    cr_expect_str_eq(derived(&t, "f", buf, sizeof buf), "f = P' − C = (0, 0, 0) − (0, 0, 0) = (0, 0, 0)");
}

/* V is not unit: V = (2,0,0) halves every s: 1.25, 1.75, 3.25, 3.75. */
Test(torus, non_unit_V)
{
    rs_object o = torus();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(-5, 0, 0), v3(2, 0, 0), formulas[i], &h, &t), 1);
        cr_assert_eq(t.nroots, 4);
        cr_expect_near(t.roots[0], 1.25, EPS);
        cr_expect_near(t.roots[3], 3.75, EPS);
    }
}

/* Along the axis through the hole: the line stays 1.5 from the tube's
 * circle of centres, so no root. Stable: s0 = 5, t⁴ + 7.5t² + 14.0625 =
 * (t² + 3.75)², positive everywhere. */
Test(torus, through_the_hole_along_the_axis_misses)
{
    rs_object o = torus();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, -5), v3(0, 0, 1), formulas[i], &h, &t), 0);
        cr_expect_eq(t.nroots, 0);
        cr_expect_str_eq(t.why, "no real root: the line misses the torus");
    }
    cr_expect_near(term(&t, "c"), 157.5, EPS); /* the naive run: 100 + 57.5 − 16·(1 − 1) */
}

/* Grazing the top of the tube: z = 0.5 touches the section at ρ = 2 only,
 * x = ±2, s = 3 and 7, each a double root. The stable solver reports each
 * once; the hit is (−2,0,0.5), normal (0,0,1). */
Test(torus, grazing_the_top)
{
    rs_object o = torus();
    rs_trace_object t;
    rs_hit h;
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-5, 0, 0.5), v3(1, 0, 0), RS_FORMULA_STABLE, &h, &t), 1);
    cr_expect_eq(t.nroots, 2);
    cr_expect_near(t.roots[0], 3, EPS);
    cr_expect_near(t.roots[1], 7, EPS);
    cr_expect_near(h.s, 3, EPS);
    expect_vec(h.normal, 0, 0, 1);
}

/* From inside the tube, P = (−2,0,0): roots −0.5, 0.5, 3.5, 4.5; the
 * nearest ahead is the inner wall (−1.5,0,0), whose outward normal points
 * to the axis, (1,0,0). */
Test(torus, origin_inside_the_tube)
{
    rs_object o = torus();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(-2, 0, 0), v3(1, 0, 0), formulas[i], &h, &t), 1);
        cr_expect_eq(t.chosen, 1);
        cr_expect_near(h.s, 0.5, EPS);
        expect_vec(h.normal, 1, 0, 0);
        cr_expect_eq(t.negative_root, 1);
        cr_expect_str_eq(t.why, "origin inside: the nearest root with s > 0");
    }
}

/* From the centre, in the hole: roots −2.5, −1.5, 1.5, 2.5, the third is
 * taken. From P = (5,0,0) going away: all four negative. */
Test(torus, in_the_hole_and_behind)
{
    rs_object o = torus();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(1, 0, 0), formulas[i], &h, &t), 1);
        cr_expect_eq(t.chosen, 2);
        cr_expect_near(h.s, 1.5, EPS);
        cr_expect_eq(rs_object_intersect(&o, 0, v3(5, 0, 0), v3(1, 0, 0), formulas[i], &h, &t), 0);
        cr_expect_eq(t.nroots, 4);
        cr_expect_near(t.roots[0], -7.5, EPS);
        cr_expect_str_eq(t.why, "all roots negative: the torus is behind the observer");
    }
}

/* A tilted axis (0,1,1)/√2 and an off-centre torus: the ray along the
 * axis through the centre C = (1,2,3) misses, the diameter across it hits
 * at distance R + r from C. */
Test(torus, tilted_and_moved)
{
    rs_object o = torus();
    o.u.torus.center = v3(1, 2, 3);
    o.u.torus.axis = v3(0, 3, 3);
    o = validated(o);
    rs_hit h;
    cr_expect_eq(rs_object_intersect(&o, 0, v3(1, -3, -2), v3(0, 1, 1), RS_FORMULA_STABLE, &h, NULL), 0);
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-9, 2, 3), v3(1, 0, 0), RS_FORMULA_STABLE, &h, NULL), 1);
    cr_expect_near(h.s, 7.5, EPS);
    expect_vec(h.normal, -1, 0, 0);
}

/* Hard case: the line z = 0.3 from P = (−10³,0,0.3) along x. At z = 0.3 the
 * section gives ρ = 2 ± 0.4, so s = 10³ − 2.4, 10³ − 1.6, 10³ + 1.6,
 * 10³ + 2.4. The naive coefficients reach 10¹² and cancel to numbers near
 * 10: its roots are off by ~4·10⁻⁷. Shifted to s0 = 10³, the stable
 * distance form is made of numbers of the torus's size. At 10⁴ the naive
 * quartic loses every root; the stable one still finds them. */
#if !defined(RS_REAL_FLOAT) && !defined(RS_REAL_LONG) && !defined(RS_REAL_QUAD) /* double's figures */
Test(torus, stable_is_accurate_far_away)
{
    rs_object o = torus();
    rs_hit hs, hn;
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-1e3, 0, 0.3), v3(1, 0, 0), RS_FORMULA_STABLE, &hs, NULL), 1);
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-1e3, 0, 0.3), v3(1, 0, 0), RS_FORMULA_NAIVE, &hn, NULL), 1);
    cr_expect(r_fabs(hs.s - 997.6) <= 1e-11, "stable error %g", (double)(hs.s - 997.6));
    cr_expect(r_fabs(hn.s - 997.6) >= 1e-8, "naive error %g", (double)(hn.s - 997.6));

    cr_assert_eq(rs_object_intersect(&o, 0, v3(-1e4, 0, 0.3), v3(1, 0, 0), RS_FORMULA_STABLE, &hs, NULL), 1);
    cr_expect(r_fabs(hs.s - 9997.6) <= 1e-10, "stable error %g", (double)(hs.s - 9997.6));
    cr_expect_eq(rs_object_intersect(&o, 0, v3(-1e4, 0, 0.3), v3(1, 0, 0), RS_FORMULA_NAIVE, &hn, NULL), 0);
}
#endif

Test(torus, validate)
{
    const rs_kind_info *k = rs_kinds[RS_TORUS];
    rs_error e;
    int bad = 99;
    rs_object o = torus();
    o.u.torus.minor = 3; /* r > R */
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_eq(bad, 3);
    cr_expect_str_eq(k->attrs[bad].name, "minor");
    cr_expect(strstr(e.msg, "major") != NULL, "%s", e.msg);
    o = torus();
    o.u.torus.axis = v3(0, 0, 0);
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_str_eq(k->attrs[bad].name, "axis");
    o = torus();
    o.u.torus.major = -1;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_str_eq(k->attrs[bad].name, "major");
    o = torus();
    o.u.torus.minor = 0;
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_str_eq(k->attrs[bad].name, "minor");
    o = torus();
    o.u.torus.minor = 2; /* r = R, the horn torus, is allowed */
    cr_expect_eq(k->validate(&o, &bad, &e), RS_OK);
    cr_expect_eq(bad, -1);
}

/* With a NULL record every kind still answers, and the same way. */
Test(torus, null_record_gives_the_same_hit)
{
    rs_object o = torus();
    rs_trace_object t;
    rs_hit a, b;
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-5, 0.1, 0.2), v3(1, 0.05, 0), RS_FORMULA_STABLE, &a, NULL), 1);
    cr_assert_eq(rs_object_intersect(&o, 0, v3(-5, 0.1, 0.2), v3(1, 0.05, 0), RS_FORMULA_STABLE, &b, &t), 1);
    cr_expect_eq(a.s, b.s);
    cr_expect_eq(a.normal.x, b.normal.x);
}
