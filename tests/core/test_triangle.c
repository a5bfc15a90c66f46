/*
 * test_triangle.c — tests for core/triangle.c: hand-worked hits and misses
 * in both methods, and a closed mesh that a line must never slip through.
 *
 * The triangle A = (0,0,5), B = (1,0,5), C = (0,1,5) lies in z = 5; a point
 * (x, y, 5) of its plane has weights u = x (of B), v = y (of C) and
 * w = 1 − x − y (of A).
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/object.h"
#include "objects_fixture.h"

static rs_object triangle(vec3 A, vec3 B, vec3 C)
{
    rs_object o = {.kind = RS_TRIANGLE};
    o.u.triangle.a = A;
    o.u.triangle.b = B;
    o.u.triangle.c = C;
    return o;
}

static rs_object unit_triangle(void) { return triangle(v3(0, 0, 5), v3(1, 0, 5), v3(0, 1, 5)); }

/* P = 0, V = (0.1,0.2,2): z = 2s = 5 at s = 2.5, X = (0.25,0.5,5): u = 0.25,
 * v = 0.5, w = 0.25. Normal (B − A) × (C − A) = (0,0,1): fixed by the vertex
 * order, so here it faces away from the ray, which comes from below. */
Test(triangle, hit)
{
    rs_object o = unit_triangle();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0.1, 0.2, 2), formulas[i], &h, &t), 1);
        cr_expect_near(h.s, 2.5, EPS);
        expect_vec(h.point, 0.25, 0.5, 5);
        expect_vec(h.normal, 0, 0, 1);
        cr_expect_near(rs_trace_find(&t, "u")->v[0], 0.25, EPS);
        cr_expect_near(rs_trace_find(&t, "v")->v[0], 0.5, EPS);
        cr_expect_near(rs_trace_find(&t, "w")->v[0], 0.25, EPS);
        cr_expect_eq(t.nroots, 1);
        cr_expect_near(t.roots[0], 2.5, EPS);
        cr_expect_eq(t.chosen, 0);
        cr_expect_eq(t.hit, 1);
        char buf[128];
        rs_trace_expand(&t, t.substituted, 6, buf, sizeof buf);
        cr_expect_str_eq(buf, "P + 2.5·V = 0.25·A + 0.25·B + 0.5·C");
    }
}

/* The three ways out: X = (−0.25,0.5,5) has u < 0, (0.25,−0.5,5) has v < 0,
 * (0.75,0.75,5) has w = −0.5 < 0. */
Test(triangle, misses_name_the_negative_weight)
{
    rs_object o = unit_triangle();
    struct {
        vec3 V;
        const char *why;
    } c[] = {
        {{-0.1, 0.2, 2}, "outside the triangle (barycentric u < 0)"},
        {{0.1, -0.2, 2}, "outside the triangle (barycentric v < 0)"},
        {{0.3, 0.3, 2}, "outside the triangle (barycentric w < 0)"},
    };
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 3; j++) {
            cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), c[j].V, formulas[i], &h, &t), 0);
            cr_expect_str_eq(t.why, c[j].why);
            cr_expect_eq(t.nroots, 0);
        }
}

/* P = (1,0,0), V = (0,0,1) meets the vertex B exactly (u = 1, v = w = 0):
 * the triangle is closed, so it hits, at s = 5. */
Test(triangle, grazing_a_vertex_hits)
{
    rs_object o = unit_triangle();
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_assert_eq(rs_object_intersect(&o, 0, v3(1, 0, 0), v3(0, 0, 1), formulas[i], &h, NULL), 1);
        cr_expect_near(h.s, 5, EPS);
    }
}

/* P = (0.25,0.5,10), V = (0,0,1): inside, but at s = −5. */
Test(triangle, behind_the_observer)
{
    rs_object o = unit_triangle();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0.25, 0.5, 10), v3(0, 0, 1), formulas[i], &h, &t), 0);
        cr_expect_eq(t.nroots, 1);
        cr_expect_near(t.roots[0], -5, EPS);
        cr_expect_eq(t.negative_root, 1);
        cr_expect_str_eq(t.why, "s ≤ 0: the triangle is behind the observer");
    }
}

/* V = (1,0,0) lies in the triangle's plane direction: det = 0. */
Test(triangle, parallel_is_a_miss)
{
    rs_object o = unit_triangle();
    rs_trace_object t;
    rs_hit h;
    for (int i = 0; i < 2; i++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(1, 0, 0), formulas[i], &h, &t), 0);
        cr_expect_eq(rs_trace_find(&t, "det")->v[0], 0);
    }
}

/* The order of the vertices fixes the normal: A, C, B gives (0,0,−1). */
Test(triangle, normal_follows_the_vertex_order)
{
    rs_object o = triangle(v3(0, 0, 5), v3(0, 1, 5), v3(1, 0, 5));
    rs_hit h;
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0.1, 0.2, 2), RS_FORMULA_STABLE, &h, NULL), 1);
    expect_vec(h.normal, 0, 0, -1);
}

/* ---- a closed mesh ------------------------------------------------------- */
#if !defined(RS_REAL_FLOAT) /* the edge points are set to double's rounding */

/* A tetrahedron with vertices that are not exactly representable, its faces
 * wound outward. Every line below passes through a point of an edge or a
 * vertex (to rounding) on its way to an interior point, so it crosses the
 * surface there: at least one face must report a hit at s ≈ 1. */
static const vec3 tet[4] = {{0.1, 0.2, 0.3}, {1.7, 0.3, -0.1}, {0.6, 1.9, 0.2}, {0.7, 0.8, 1.3}};
static const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

/* A fixed linear congruential generator: the same rays on every machine. */
static real next(unsigned long long *x)
{
    *x = *x * 6364136223846793005ULL + 1442695040888963407ULL;
    return (real)(*x >> 11) / (real)9007199254740992.0; /* [0, 1) */
}

/* Faces that the line P + s·V hits at s ≈ 1 (the crossing aimed at). */
static int crossings(vec3 P, vec3 V, rs_formula f)
{
    int n = 0;
    for (int i = 0; i < 4; i++) {
        rs_object o = triangle(tet[faces[i][0]], tet[faces[i][1]], tet[faces[i][2]]);
        rs_hit h;
        if (rs_object_intersect(&o, i, P, V, f, &h, NULL) && r_fabs(h.s - 1) < 1e-9)
            n++;
    }
    return n;
}

/* Slips of one method over 20000 lines aimed at edges (one in five at a
 * vertex exactly) from outside, through to a point near the centroid. */
static int slips(rs_formula f)
{
    unsigned long long seed = 12345;
    vec3 G = v3_scale(v3_add(v3_add(tet[0], tet[1]), v3_add(tet[2], tet[3])), 0.25);
    int n = 0;
    for (int it = 0; it < 20000; it++) {
        int i = (int)(next(&seed) * 4), j = (i + 1 + (int)(next(&seed) * 3)) % 4;
        real u = it % 5 == 0 ? 0 : next(&seed);
        vec3 T = v3_add(v3_scale(tet[i], 1 - u), v3_scale(tet[j], u));
        vec3 Q = v3_add(G, v3((next(&seed) - 0.5) * 0.2, (next(&seed) - 0.5) * 0.2,
                              (next(&seed) - 0.5) * 0.2));
        vec3 P = v3_add(T, v3_scale(v3_sub(T, Q), 0.5 + 9 * next(&seed)));
        if (crossings(P, v3_sub(T, P), f) == 0)
            n++;
    }
    return n;
}

Test(triangle, faces_are_wound_outward)
{
    vec3 G = v3_scale(v3_add(v3_add(tet[0], tet[1]), v3_add(tet[2], tet[3])), 0.25);
    for (int i = 0; i < 4; i++) {
        vec3 A = tet[faces[i][0]], B = tet[faces[i][1]], C = tet[faces[i][2]];
        cr_expect(v3_dot(v3_cross(v3_sub(B, A), v3_sub(C, A)), v3_sub(A, G)) > 0, "face %d", i);
    }
}

/* The watertight test never lets a line through; Möller–Trumbore, whose
 * two faces at an edge round independently, lets about one in ten of these
 * through (measured: 2300 or so of 20000). */
Test(triangle, closed_mesh_never_slips_through)
{
    cr_expect_eq(slips(RS_FORMULA_STABLE), 0);
    cr_expect_gt(slips(RS_FORMULA_NAIVE), 100);
}
#endif

/* Rays at the octahedron |x| + |y| + |z| = 1's shared vertices, exactly,
 * from every side: each of the six is hit. */
Test(triangle, octahedron_vertices_are_hit)
{
    static const vec3 Vx[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int k = 0; k < 6; k++) {
        vec3 P = v3_add(v3_scale(Vx[k], 3), v3(0.3, -0.2, 0.1));
        vec3 V = v3_sub(Vx[k], P);
        int n = 0;
        for (int sx = -1; sx <= 1; sx += 2)
            for (int sy = -1; sy <= 1; sy += 2)
                for (int sz = -1; sz <= 1; sz += 2) {
                    rs_object o = triangle(v3(sx, 0, 0), v3(0, sy, 0), v3(0, 0, sz));
                    rs_hit h;
                    if (rs_object_intersect(&o, 0, P, V, RS_FORMULA_STABLE, &h, NULL) &&
                        r_fabs(h.s - 1) < 1e-12)
                        n++;
                }
        cr_expect_geq(n, 1, "vertex %d", k);
    }
}

Test(triangle, validate)
{
    const rs_kind_info *k = rs_kinds[RS_TRIANGLE];
    rs_error e;
    int bad = 99;
    rs_object o = triangle(v3(1, 2, 3), v3(1, 2, 3), v3(0, 0, 0));
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_eq(bad, 1);
    cr_expect_str_eq(k->attrs[bad].name, "b");
    o = triangle(v3(0, 0, 0), v3(1, 1, 1), v3(3, 3, 3));
    cr_expect_eq(k->validate(&o, &bad, &e), RS_ERR_PARSE);
    cr_expect_eq(bad, 2);
    cr_expect_str_eq(k->attrs[bad].name, "c");
    cr_expect(strstr(e.msg, "collinear") != NULL, "%s", e.msg);
    o = unit_triangle();
    cr_expect_eq(k->validate(&o, &bad, &e), RS_OK);
    cr_expect_eq(bad, -1);
}
