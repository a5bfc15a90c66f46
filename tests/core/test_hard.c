/*
 * test_hard.c — the numerical hard cases: setups where a careless formula or
 * a short type gives a visibly wrong answer, each with its exact setup, its
 * tolerance, and the error bound that justifies the tolerance.
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <string.h>

#include "core/camera.h"
#include "core/object.h"
#include "core/render.h"
#include "core/scene.h"
#include "core/shade.h"
#include "core/solve.h"
#include "core/stepper.h"
#include "prec.h"

#if defined(RS_REAL_FLOAT)
#define IS_FLOAT 1
#else
#define IS_FLOAT 0
#endif
#if !defined(RS_REAL_FLOAT) && !defined(RS_REAL_LONG) && !defined(RS_REAL_QUAD)
#define IS_DOUBLE 1
#else
#define IS_DOUBLE 0
#endif

/* The reference arithmetic: the widest of long double and real, so that the
 * expected values below carry no rounding of the precision under test. */
#if defined(RS_REAL_QUAD)
typedef real wide;
static wide w_sqrt(wide x) { return r_sqrt(x); }
#else
typedef long double wide;
static wide w_sqrt(wide x) { return sqrtl(x); }
#endif

static rs_object validated(rs_object o)
{
    int bad;
    rs_error e;
    cr_assert_eq(rs_kinds[o.kind]->validate(&o, &bad, &e), RS_OK, "%s", e.msg);
    return o;
}

static rs_object sphere(vec3 C, real r)
{
    rs_object o = {.kind = RS_SPHERE};
    o.u.sphere.center = C;
    o.u.sphere.radius = r;
    return validated(o);
}

/* s of the nearest hit, or NaN for a miss. */
static real hit_s(const rs_object *o, vec3 P, vec3 V, rs_formula f)
{
    rs_hit h;
    if (!rs_object_intersect(o, 0, P, V, f, &h, NULL))
        return (real)NAN;
    return h.s;
}

static double rel_err(real got, wide want)
{
    return (double)(r_fabs((real)((wide)got - want)) / r_fabs((real)want));
}

/* ---- telephoto: incremental against direct stepping ------------------------ */

/* Drift, in pixels, of the rays of a Tx × Ty camera of angle alpha, as the
 * largest |V − V*| / |DXTF| over the pixels, where V* = S + x·DXTF + y·DYTF
 * evaluated in `wide` from the same camera vectors. Incremental: V advanced
 * by DXTF per pixel and the row start by DYTF per row, as printed; direct:
 * rs_camera_ray. Every row start is followed, and three whole rows (first,
 * middle, last), since the error grows with x + y and is largest at the end. */
static void drift(real alpha, int Tx, int Ty, double *inc, double *dir)
{
    rs_camera_data d = {v3(4, 3, 10), v3(0, 1, 0), alpha, Tx, Ty, v3(0, 1, 0)}; /* the lecture's */
    rs_camera c;
    rs_error e;
    cr_assert_eq(rs_camera_build(&c, &d, rs_reading_fixed(), &e), RS_OK, "%s", e.msg);
    const wide px = (wide)v3_len(c.DXTF);
    *inc = *dir = 0;
    vec3 start = c.S;
    for (int y = 0; y < Ty; y++) {
        int full = y == 0 || y == Ty / 2 || y == Ty - 1;
        vec3 V = start;
        for (int x = 0; x < (full ? Tx : 1); x++) {
            wide ex[3] = {(wide)c.S.x + (wide)x * c.DXTF.x + (wide)y * c.DYTF.x,
                          (wide)c.S.y + (wide)x * c.DXTF.y + (wide)y * c.DYTF.y,
                          (wide)c.S.z + (wide)x * c.DXTF.z + (wide)y * c.DYTF.z};
            vec3 D = rs_camera_ray(&c, x, y);
            const vec3 got[2] = {V, D};
            for (int k = 0; k < 2; k++) {
                wide dx = got[k].x - ex[0], dy = got[k].y - ex[1], dz = got[k].z - ex[2];
                double err = (double)(w_sqrt(dx * dx + dy * dy + dz * dz) / px);
                double *m = k == 0 ? inc : dir;
                if (err > *m)
                    *m = err;
            }
            V = v3_add(V, c.DXTF);
        }
        start = v3_add(start, c.DYTF);
    }
}

/* The lecture's camera (Po = (4,3,10), Pa = (0,1,0), so V has all three
 * components of size |VV| ≈ 11). Each addition rounds V by up to ε·|V|, and
 * as the same DXTF is added to nearly the same V the roundings do not
 * cancel: after x + y of them incremental stepping has drifted by up to
 * (x + y)·ε·|V|/|DXTF| pixels, with |V|/|DXTF| = Tx / (2·tan(α/2)) ≈ 1.1·10⁵
 * at α = 1°, 1920 wide: in float (ε = 1.2·10⁻⁷) up to 40 px, in double
 * 7·10⁻⁸ px. Direct stepping rounds three times whatever the pixel:
 * 3ε·|V|/|DXTF| ≈ 0.04 px in float. The bounds below allow 1.5 times that. */
Test(hard, telephoto_incremental_drifts_direct_does_not)
{
    static const struct { double alpha; int Tx, Ty; } cam[] = {
        {1, 1920, 1080}, {1, 8192, 4608}, {0.1, 1920, 1080}, {0.1, 8192, 4608}};
    for (size_t i = 0; i < sizeof cam / sizeof cam[0]; i++) {
        double inc, dir;
        drift((real)cam[i].alpha, cam[i].Tx, cam[i].Ty, &inc, &dir);
        const double ratio = (double)cam[i].Tx / (2 * tan(cam[i].alpha * 3.14159265358979323846 / 360));
        const double bound_inc = 2.0 * (cam[i].Tx + cam[i].Ty) * EPS_R * ratio * 1.5;
        const double bound_dir = 4 * EPS_R * ratio * 1.5;
        printf("%s alpha %g° %dx%d: incremental drifts %.3g px, direct %.3g px\n", RS_REAL_NAME,
               cam[i].alpha, cam[i].Tx, cam[i].Ty, inc, dir);
        cr_expect(inc <= bound_inc, "incremental %g px over its bound %g", inc, bound_inc);
        cr_expect(dir <= bound_dir, "direct %g px over its bound %g", dir, bound_dir);
        cr_expect(dir < 1, "direct stepping drifted %g px", dir);
        if (IS_FLOAT && cam[i].alpha == 1 && cam[i].Tx == 1920)
            cr_expect(inc > 1, "float incremental was expected to drift over 1 px, got %g", inc);
        if (!IS_FLOAT)
            cr_expect(inc < 1e-3, "incremental drifted %g px", inc);
    }
}

/* ---- small spheres far away --------------------------------------------------- */

/* r = 1 at C = (0, 0, d') with d' = d + 0.1 rounded to real (so that d'²
 * is not exact), from 0 along V = (0, 0, 3) (not unit, as the lecture's V
 * never is), and along a line 0.5 off the centre: s = (d' − 1)/3 and
 * (d' − √0.75)/3. The stable form's error: c and b by Dot2
 * (ε|c| + O(ε²)d²), Δ from |l| (2ε relative), q and the roots a few
 * roundings more: |δs| ≤ 8ε·s. The naive Δ = b² − 4ac has an error of
 * about 36ε·d² against a true Δ of 36: in double it has lost digits
 * from d = 10⁷ on. */
Test(hard, small_sphere_far_away)
{
    for (double d = 1e3; d <= 1e8; d *= 10) {
        const real dz = (real)(d + 0.1);
        rs_object o = sphere(v3(0, 0, dz), 1);
        const vec3 P[2] = {v3(0, 0, 0), v3((real)0.5, 0, 0)};
        const wide want[2] = {((wide)dz - 1) / 3, ((wide)dz - w_sqrt((wide)0.75)) / 3};
        for (int k = 0; k < 2; k++) {
            real s = hit_s(&o, P[k], v3(0, 0, 3), RS_FORMULA_STABLE);
            cr_expect(!isnan(s) && rel_err(s, want[k]) <= TOL(8),
                      "%s d = %g: stable s error %g", RS_REAL_NAME, d, rel_err(s, want[k]));
            if (IS_DOUBLE && d >= 1e7) {
                real sn = hit_s(&o, P[k], v3(0, 0, 3), RS_FORMULA_NAIVE);
                cr_expect(isnan(sn) || rel_err(sn, want[k]) > 1e-12,
                          "d = %g: the naive form was expected to lose digits, error %g", d,
                          rel_err(sn, want[k]));
            }
        }
    }
}

/* ---- very large spheres seen from close by ---------------------------------- */

/* r = R at C = 0 with R = R0 + 0.3 rounded to real (so that R² is not
 * exact), the observer 1 above the surface, P = (0, R + 1, 0):
 * straight down, V = (0,−3,0), s = 1/3; at a slant, V = (3,−4,0),
 * the near root of 25s² − 8(R + 1)s + 2R + 1 = 0. c = |f|² − R² = 2R + 1
 * is the difference of two numbers near R²: by Dot2 it is exact to ε|c|,
 * so the near root c/q is good to |δs| ≤ 8ε·s; formed directly, c has an
 * error of ε·R², in double 10⁻⁵·c at R = 10¹², and c/q is off by as much
 * (what the stable form did before Dot2). Float cannot even hold
 * R + 1 for R ≥ 10⁸: its P is on the surface and the hit is lost. */
Test(hard, large_sphere_from_close_by)
{
    for (double R0 = 1e6; R0 <= 1e12; R0 *= 100) {
        const real R = (real)(R0 + 0.3);
        rs_object o = sphere(v3(0, 0, 0), R);
        vec3 P = v3(0, R + 1, 0);
        const wide Rw = (wide)R;
        const wide b = 8 * (Rw + 1), cc = 2 * Rw + 1;
        wide disc = b * b - 100 * cc;
        const wide want[2] = {(wide)1 / 3, 2 * cc / (b + w_sqrt(disc))};
        const vec3 V[2] = {v3(0, -3, 0), v3(3, -4, 0)};
        const int representable = (wide)(R + 1) == (wide)R + 1;
        for (int k = 0; k < 2; k++) {
            real s = hit_s(&o, P, V[k], RS_FORMULA_STABLE);
            if (representable)
                cr_expect(!isnan(s) && rel_err(s, want[k]) <= TOL(8),
                          "%s R = %g: stable s error %g", RS_REAL_NAME, R0, rel_err(s, want[k]));
            else
                cr_expect(isnan(s) || rel_err(s, want[k]) > 0.1,
                          "%s cannot hold R + 1 = %g: the hit was expected to be lost", RS_REAL_NAME,
                          R0 + 1);
        }
    }
}

/* ---- tangent and grazing rays -------------------------------------------------- */

/* C = (0, 1 + g, 5), r = 1, from 0 along z. g = 0: exactly tangent, Δ = 0
 * in exact arithmetic and in the stable form (l = (0, −1, 0) is exact): one
 * double root, s = 5. g = ∓10⁻⁹: |l| = 1 ± 10⁻⁹ is exact to ε, so the
 * stable Δ = 4(1 − |l|)(1 + |l|) has the right sign: hit, miss. Float
 * rounds 1 ± 10⁻⁹ to 1 and sees two tangents (its known failure). */
Test(hard, tangent_and_grazing_rays)
{
    rs_object t = sphere(v3(0, 1, 5), 1);
    rs_hit h;
    for (int f = 0; f < 2; f++) {
        cr_expect_eq(rs_object_intersect(&t, 0, v3(0, 0, 0), v3(0, 0, 1), (rs_formula)f, &h, NULL), 1,
                     "the tangent line must touch");
        cr_expect(r_fabs(h.s - 5) <= 4 * r_sqrt(RS_REAL_EPS) * 5, "tangent s = %g", (double)h.s);
    }
    rs_object in = sphere(v3(0, 1 - (real)1e-9, 5), 1), out = sphere(v3(0, 1 + (real)1e-9, 5), 1);
    int hit_in = rs_object_intersect(&in, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_STABLE, &h, NULL);
    int hit_out = rs_object_intersect(&out, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_STABLE, &h, NULL);
    if (IS_FLOAT) {
        cr_expect(hit_in && hit_out, "float was expected to see both grazing lines as tangents");
    } else {
        cr_expect(hit_in, "a line 1e-9 inside the silhouette hits");
        cr_expect(!hit_out, "a line 1e-9 outside the silhouette misses");
    }
    /* The same pair at distance 10⁴: the naive Δ's error, 4ε·10⁸ ≈ 9·10⁻⁸,
     * dwarfs the true Δ = ±8·10⁻⁹, and in double it calls both alike. */
    if (IS_DOUBLE) {
        rs_object fi = sphere(v3(0, 1 - (real)1e-9, 1e4), 1), fo = sphere(v3(0, 1 + (real)1e-9, 1e4), 1);
        int ni = rs_object_intersect(&fi, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_NAIVE, &h, NULL);
        int no = rs_object_intersect(&fo, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_NAIVE, &h, NULL);
        cr_expect(ni == no, "the naive form was expected not to tell them apart");
        cr_expect_eq(rs_object_intersect(&fi, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_STABLE, &h, NULL), 1);
        cr_expect_eq(rs_object_intersect(&fo, 0, v3(0, 0, 0), v3(0, 0, 1), RS_FORMULA_STABLE, &h, NULL), 0);
    }
}

/* ---- planes: parallel lines and origins on the plane ------------------------ */

/* The plane y = 0. A line parallel to it (N·V = 0) misses, above it or in it;
 * from an origin on the plane the root s = 0 is the surface it stands on and
 * is skipped (s > RS_S_MIN). No NaN ever reaches the hit. */
Test(hard, plane_parallel_and_origin_on_it)
{
    rs_object o = {.kind = RS_PLANE};
    o.u.plane.point = v3(0, 0, 0);
    o.u.plane.normal = v3(0, 1, 0);
    o = validated(o);
    rs_hit h;
    for (int f = 0; f < 2; f++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 1, 0), v3(1, 0, 0), (rs_formula)f, &h, NULL), 0);
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(1, 0, 0), (rs_formula)f, &h, NULL), 0);
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(1, 1, 0), (rs_formula)f, &h, NULL), 0);
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(1, -1, 0), (rs_formula)f, &h, NULL), 0);
    }
}

/* ---- the torus: far away, and through its hole ------------------------------ */

/* C = 0, axis z, R = 2, r = 0.5: the line z = 0.3 along x crosses the tube
 * where (ρ − 2)² = 0.25 − 0.3², at ρ = 2 ± 0.4. From (−d, 0, 0.3) the first
 * hit is s = d − 2.4 (with 0.3 as real rounds it). The stable distance
 * form is solved about the point nearest C, so its numbers are of the
 * torus's size whatever d, and what is left is the rounding of P' and of
 * s = t + s0, a few ε of d: |δs| ≤ 8ε·s.
 * The naive quartic from P has coefficients up to d⁴: in double it loses
 * the roots entirely by d = 10⁴. Through the hole, along the axis and on a
 * slant that stays within 0.05 of it, there is no root at all. */
Test(hard, torus_far_and_through_the_hole)
{
    rs_object o = {.kind = RS_TORUS};
    o.u.torus.center = v3(0, 0, 0);
    o.u.torus.axis = v3(0, 0, 1);
    o.u.torus.major = 2;
    o.u.torus.minor = (real)0.5;
    o = validated(o);
    const real z = (real)0.3;
    const wide rho = 2 + w_sqrt((wide)0.25 - (wide)z * (wide)z);
    for (double d = 1e3; d <= 1e6; d *= 10) {
        real s = hit_s(&o, v3(-(real)d, 0, z), v3(1, 0, 0), RS_FORMULA_STABLE);
        cr_expect(!isnan(s) && rel_err(s, (wide)d - rho) <= TOL(8), "%s d = %g: stable s error %g",
                  RS_REAL_NAME, d, rel_err(s, (wide)d - rho));
    }
    if (IS_DOUBLE) {
        real sn = hit_s(&o, v3(-1e4, 0, z), v3(1, 0, 0), RS_FORMULA_NAIVE);
        cr_expect(isnan(sn) || rel_err(sn, (wide)1e4 - rho) > 1e-9, "naive at 1e4: %g", (double)sn);
    }
    rs_hit h;
    for (int f = 0; f < 2; f++) {
        cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, -10), v3(0, 0, 1), (rs_formula)f, &h, NULL), 0);
        cr_expect_eq(rs_object_intersect(&o, 0, v3(-0.05f, 0, -10), v3(0.01f, 0, 1), (rs_formula)f, &h,
                                         NULL), 0);
    }
    cr_expect_eq(rs_object_intersect(&o, 0, v3(0, 0, -1e5), v3(0, 0, 1), RS_FORMULA_STABLE, &h, NULL), 0);
}

/* ---- cones: far away, and a line through the apex --------------------------- */

/* Apex (0, 0, d') with d' = d + 0.1 rounded to real, axis z, r = h = 1 (the
 * side is x² + y² = (z − d')²), the line x = −0.5 along V = (0, 0, 3): it
 * meets the side at height 0.5, s = (d' + 0.5)/3. From the origin the naive
 * coefficients are of size d² and Δ is their difference: in double ~0.1
 * wrong at d = 10⁷. The stable form moves the origin to the point nearest
 * the apex, where a, b, c are of the cone's size; what is left is the
 * rounding of s0 = d'/3 and of P' = P + s0·V, a few ε of d':
 * |δs| ≤ 8ε·s. */
Test(hard, cone_far_away)
{
    for (double d = 1e3; d <= 1e7; d *= 100) {
        const real dz = (real)(d + 0.1);
        rs_object o = {.kind = RS_CONE};
        o.u.cone.apex = v3(0, 0, dz);
        o.u.cone.axis = v3(0, 0, 1);
        o.u.cone.radius = o.u.cone.height = 1;
        o = validated(o);
        const wide want = ((wide)dz + (wide)0.5) / 3;
        real s = hit_s(&o, v3(-0.5f, 0, 0), v3(0, 0, 3), RS_FORMULA_STABLE);
        cr_expect(!isnan(s) && rel_err(s, want) <= TOL(8), "%s d = %g: error %g", RS_REAL_NAME, d,
                  rel_err(s, want));
        if (IS_DOUBLE && d >= 1e7) {
            real sn = hit_s(&o, v3(-0.5f, 0, 0), v3(0, 0, 3), RS_FORMULA_NAIVE);
            cr_expect(isnan(sn) || rel_err(sn, want) > 1e-12, "naive error %g", rel_err(sn, want));
        }
    }
}

/* Apex C = (1, 1, 1), axis A = (1,2,2)/3, r = 0.7, h = 1 (none of A, r/h
 * exact in binary), from P = C − D·V along V = (1,2,2): the line runs up
 * the axis through the apex at s = D and leaves through the cap at
 * s = D + 1/3. Δ is 0 in exact arithmetic and rounds to either side; the
 * stable Δ counts any value within its rounding bound as the double root,
 * so the apex is hit first. Both lines pass the apex within the rounding of
 * P, far below |f|/8, so the origin is moved to the point nearest it, where
 * a, b, c vanish with the line's offset from it (snapped to zero when below
 * the rounding of P'): s = D to a few ε, not the √ε of a double root solved
 * from P. */
Test(hard, cone_line_through_the_apex)
{
    const real D[2] = {1, (real)1e6 / 3};
    for (int i = 0; i < 2; i++) {
        rs_object o = {.kind = RS_CONE};
        vec3 V = v3(1, 2, 2), C = v3(1, 1, 1);
        o.u.cone.apex = C;
        o.u.cone.axis = V;
        o.u.cone.radius = (real)0.7;
        o.u.cone.height = 1;
        o = validated(o);
        real s = hit_s(&o, v3_sub(C, v3_scale(V, D[i])), V, RS_FORMULA_STABLE);
        cr_expect(!isnan(s) && r_fabs(s - D[i]) <= TOL(8) * D[i],
                  "%s D = %g: s = %.17g, want D (the apex, not the cap at D + 1/3)", RS_REAL_NAME,
                  (double)D[i], (double)s);
    }
}

/* ---- thin and large tori, lines through and near a cone's apex -------------- */

/* The distance of the hit point from the surface, and the error of s, are
 * measured in units of ε·size, the rounding the inputs themselves carry:
 * size = |P − C| + (the object's size). The stable forms promise a small
 * multiple of it whatever the object's proportions (docs/objects.md). */

static rs_object torus(vec3 C, vec3 A, real R, real r)
{
    rs_object o = {.kind = RS_TORUS};
    o.u.torus.center = C;
    o.u.torus.axis = A;
    o.u.torus.major = R;
    o.u.torus.minor = r;
    return validated(o);
}

/* A thin torus, R = 1 and r = 10⁻², 10⁻⁴, 10⁻⁶, centre C = (0.5, −0.25, 2),
 * axis (2, −1, 2)/3, and the line P + s·V through C with V = (1, 2, 0) ⊥ A
 * (|V| = √5), from P = C − 2V (exact in binary): in the torus's plane, along
 * a line through its centre, the tube is crossed at distances R + r and
 * R − r from C, so the first hit is at s = 2 − (R + r)/√5, and from C itself
 * the inner wall at s = (R − r)/√5, both head-on (the normal along V). The
 * quartic expanded about C cancels R²/r² of its digits at the tube, and a
 * root polished on it is ~10⁵ ε·size off at r = 10⁻⁶ in double (8·10⁴
 * measured), a whole tube radius at 10⁻⁸. The distance form keeps |δs|·|V| within 4ε·size (ε: RS_REAL_EPS, as
 * TOL counts it). */
Test(hard, thin_torus_keeps_its_bound)
{
    const vec3 C = v3(0.5f, -0.25f, 2), V = v3(1, 2, 0);
    const vec3 P = v3_sub(C, v3_scale(V, 2));
    const wide nv = w_sqrt(5);
    for (int k = 2; k <= 6; k += 2) {
        const real r = (real)pow(10, -k);
        const rs_object o = torus(C, v3(2, -1, 2), 1, r);
        const double size = (double)v3_len(v3_sub(P, C)) + 1 + (double)r;
        const wide want[2] = {2 - (1 + (wide)r) / nv, (1 - (wide)r) / nv};
        const vec3 from[2] = {P, C};
        for (int i = 0; i < 2; i++) {
            const real s = hit_s(&o, from[i], V, RS_FORMULA_STABLE);
            const double err = (double)(r_fabs((real)((wide)s - want[i])) * (real)nv) / size;
            printf("%s R/r = 1e%d, %s: |δs|·|V| = %.3g ε·size\n", RS_REAL_NAME, k,
                   i ? "inner wall" : "outer wall", err / EPS_R);
            cr_expect(!isnan(s) && err <= TOL(4), "%s R/r = 1e%d, %s: %g ε·size", RS_REAL_NAME, k,
                      i ? "from C" : "from P", err / EPS_R);
        }
    }
}

/* Of the pixels of the Tx × Ty camera d whose primary ray meets o and faces
 * the light at Q, how many send a shadow ray (from rs_ray_origin, as the
 * effects cast it) that o blocks, into *self; their number into *lit. */
static void self_shadowed(const rs_object *o, rs_camera_data d, vec3 Q, int *lit, int *self)
{
    rs_camera c;
    rs_error e;
    cr_assert_eq(rs_camera_build(&c, &d, rs_reading_fixed(), &e), RS_OK, "%s", e.msg);
    const rs_light light = {.position = Q};
    *lit = *self = 0;
    for (int y = 0; y < d.Ty; y++)
        for (int x = 0; x < d.Tx; x++) {
            const vec3 V = rs_camera_ray(&c, x, y);
            rs_hit h;
            if (!rs_object_intersect(o, 0, d.Po, V, RS_FORMULA_STABLE, &h, NULL))
                continue;
            rs_surface sf;
            rs_surface_at(&sf, d.Po, V, &h);
            rs_light_geom g;
            if (!rs_light_at(&g, &sf, &light))
                continue;
            (*lit)++;
            *self += rs_object_any_hit(o, rs_ray_origin(&sf, g.L), g.L, g.dist, RS_FORMULA_STABLE);
        }
}

/* The ring R = 10⁴, r = 1 (centre 0, axis z), seen from 6 units off the
 * tube, (10007, 0, 1) towards (10000, 0, 0), and lit from 50 units above
 * it, (10000, 0, 50). The ring is the only object, and a point of it that
 * faces the light (N·L > 0) sends its shadow ray out of the tube's convex
 * section and up, out of the slab |z| ≤ r within a few units, where the
 * ring bends by 10⁻³ of a unit: no shadow ray can meet the torus, and every
 * one that does is the surface it leaves, found again (acne). The quartic
 * expanded about C puts the root ~10⁻⁸ off in double, above an offset of
 * 16ε·10⁴, and about half of the lit top's rays are then blocked (520 of
 * 1080 measured); the distance form's root is within its err, and
 * rs_ray_origin clears twice err. The same scene moved by (−10⁴, 0, 0), so
 * that the tube passes the origin, has coordinates of a few units near the
 * hit while the root is still good only to a few ε of 10⁴: there 16 ulps of
 * the coordinates do not clear it, and the hit's own err must (without it,
 * float blocks 683 of 1080 rays there). */
Test(hard, large_ring_does_not_shadow_itself)
{
    for (int placed = 0; placed < 2; placed++) {
        const vec3 T = v3(placed ? -10000 : 0, 0, 0);
        const rs_object o = torus(T, v3(0, 0, 1), 10000, 1);
        const rs_camera_data d = {v3_add(T, v3(10007, 0, 1)), v3_add(T, v3(10000, 0, 0)), 40, 80, 60,
                                  v3(0, 1, 0)};
        int lit, self;
        self_shadowed(&o, d, v3_add(T, v3(10000, 0, 50)), &lit, &self);
        printf("%s ring of 1e4 centred at x = %g: %d of %d shadow rays blocked by the ring itself\n",
               RS_REAL_NAME, (double)T.x, self, lit);
        cr_expect(lit > 500, "%d lit points", lit);
        cr_expect_eq(self, 0, "%s, centre x = %g: %d of %d shadow rays blocked by the surface they leave",
                     RS_REAL_NAME, (double)T.x, self, lit);
    }
}

/* A right cone (r = h = 10⁴) whose apex is 10⁴ from the origin,
 * C = (−6000, −8000, 0), with the generator through the origin along
 * g = (0.6, 0.8, 0) and the axis g turned by 45° about z: seen from 6 units
 * off its side at the origin and lit from 50 units out along the outward
 * normal n there. Near the hit the coordinates are a few units, but
 * f = P − C is rounded to ε·10⁴ across the surface: the hit and the root a
 * shadow ray finds again are that far from the surface, which 16 ulps of the
 * coordinates do not clear (without err, float blocks 3379 of 4800). The
 * cone's side is convex, so a ray leaving it towards a light it faces never
 * meets it again. */
Test(hard, cone_far_from_its_apex_does_not_shadow_itself)
{
    const real c45 = r_sqrt((real)0.5);
    const vec3 g = v3(0.6f, 0.8f, 0), A = v3(c45 * (g.x - g.y), c45 * (g.x + g.y), 0);
    rs_object o = {.kind = RS_CONE};
    o.u.cone.apex = v3(-6000, -8000, 0);
    o.u.cone.axis = A;
    o.u.cone.radius = o.u.cone.height = 10000;
    o = validated(o);
    const vec3 n = v3_norm(v3_sub(g, v3_scale(A, 2 * v3_dot(g, A)))); /* g mirrored about A's normal */
    const vec3 N = v3_dot(n, v3_sub(v3(0, 0, 0), v3_add(o.u.cone.apex, v3_scale(A, 10000)))) > 0 ? n : v3_neg(n);
    const rs_camera_data d = {v3_add(v3_scale(N, 6), v3(0, 0, 1)), v3(0, 0, 0), 40, 80, 60, v3(0, 0, 1)};
    int lit, self;
    self_shadowed(&o, d, v3_scale(N, 50), &lit, &self);
    printf("%s cone, apex 1e4 away: %d of %d shadow rays blocked by the cone itself\n", RS_REAL_NAME, self,
           lit);
    cr_expect(lit > 500, "%d lit points", lit);
    cr_expect_eq(self, 0, "%s: %d of %d shadow rays blocked by the surface they leave", RS_REAL_NAME, self,
                 lit);
}

/* The distance of X from the side of the cone of apex C, unit axis A and
 * half-angle θ (tan θ = r/h), in wide arithmetic: with y = Y·A and
 * ρ = |Y − y·A|, |ρ·cos θ − y·sin θ| where the foot of the perpendicular is
 * on the nappe (ρ·sin θ + y·cos θ ≥ 0), |Y| (the apex) otherwise. */
static wide cone_distance(vec3 X, vec3 C, vec3 A, real r, real h)
{
    const wide Y[3] = {(wide)X.x - C.x, (wide)X.y - C.y, (wide)X.z - C.z}, a[3] = {A.x, A.y, A.z};
    const wide y = Y[0] * a[0] + Y[1] * a[1] + Y[2] * a[2];
    const wide p[3] = {Y[0] - y * a[0], Y[1] - y * a[1], Y[2] - y * a[2]};
    const wide rho = w_sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), l = w_sqrt((wide)r * r + (wide)h * h);
    const wide cs = h / l, sn = r / l;
    if (rho * sn + y * cs < 0)
        return w_sqrt(Y[0] * Y[0] + Y[1] * Y[1] + Y[2] * Y[2]);
    const wide dd = rho * cs - y * sn;
    return dd < 0 ? -dd : dd;
}

/* Lines through and near the apex C = (0.3, −1.7, 2.2) of cones with
 * oblique axes (1, 2, 2)/3, (2, −3, 6)/7, (−4, 1, 8)/9, r = 0.7, h = 1.
 * The cone is homogeneous about its apex: a line at distance δ from it
 * meets it at points O(δ) from it, as well determined as the line itself.
 * Each line enters the cone at Q, a point of a generator at distance δ from
 * the apex (δ = 0, 10⁻³, 10⁻⁶, 10⁻⁹), along V = −n + 0.4·A (n the outward
 * normal at Q; δ = 0: V = A + 0.1·u, inside the cone's angle), from
 * P = Q − D·V, D = 1 and 10⁶/3: the first hit is Q, within the rounding of
 * P. Solved from the observer, near by, the two roots near the apex are a
 * double root determined to √ε: 2·10⁻⁸ off the surface in double.
 * Solved about the line's point nearest the apex, the hit is within 4ε·size
 * of the surface and of Q (ε: RS_REAL_EPS, as TOL counts it). */
Test(hard, cone_lines_through_and_near_the_apex)
{
    static const int axes[3][4] = {{1, 2, 2, 3}, {2, -3, 6, 7}, {-4, 1, 8, 9}};
    const vec3 C = v3(0.3f, -1.7f, 2.2f);
    const real r = 0.7f, h = 1, D[2] = {1, (real)1e6 / 3};
    double worst = 0;
    for (int i = 0; i < 3; i++) {
        const vec3 A0 = v3(axes[i][0], axes[i][1], axes[i][2]);
        rs_object o = {.kind = RS_CONE};
        o.u.cone.apex = C;
        o.u.cone.axis = A0;
        o.u.cone.radius = r;
        o.u.cone.height = h;
        o = validated(o);
        const vec3 A = o.u.cone.axis;
        vec3 b;
        const vec3 u = rs_outline_across(A, &b);
        const real l = r_sqrt(r * r + h * h), cs = h / l, sn = r / l;
        const vec3 g = v3_add(v3_scale(A, cs), v3_scale(u, sn)); /* along a generator */
        const vec3 n = v3_sub(v3_scale(u, cs), v3_scale(A, sn));  /* outward, across it */
        for (int j = 0; j < 4; j++) {
            const real delta = j == 0 ? 0 : (real)pow(10, -3 * j);
            const vec3 Q = v3_add(C, v3_scale(g, delta));
            const vec3 V = j == 0 ? v3_add(A, v3_scale(u, 0.1f)) : v3_add(v3_neg(n), v3_scale(A, 0.4f));
            for (int k = 0; k < 2; k++) {
                const vec3 P = v3_sub(Q, v3_scale(V, D[k]));
                rs_hit hh;
                const int ok = rs_object_intersect(&o, 0, P, V, RS_FORMULA_STABLE, &hh, NULL);
                const double size = (double)(v3_len(v3_sub(P, C)) + r + h);
                const double off = ok ? (double)cone_distance(hh.point, C, A, r, h) / size : 1;
                const double fromq = ok ? (double)v3_len(v3_sub(hh.point, Q)) / size : 1;
                worst = off > worst ? off : worst;
                cr_expect(off <= TOL(4) && fromq <= TOL(4),
                          "%s axis %d, δ = %g, D = %g: %g ε·size off the surface, %g from Q",
                          RS_REAL_NAME, i, (double)delta, (double)D[k], off / EPS_R, fromq / EPS_R);
            }
        }
    }
    printf("%s cone near the apex: at most %.3g ε·size off the surface\n", RS_REAL_NAME, worst / EPS_R);
}

/* ---- the camera: α near 0° and 180°, VV almost parallel to UP --------------- */

/* α = 10⁻⁶° and 179.999°: the camera builds, DXTF is finite and non-zero,
 * and DXTF ⊥ VV to 8ε (a normalised cross product). */
Test(hard, alpha_near_0_and_180)
{
    const double al[2] = {1e-6, 179.999};
    for (int i = 0; i < 2; i++) {
        rs_camera_data d = {v3(1, 2, 10), v3(0, 0, 0), (real)al[i], 640, 480, v3(0, 1, 0)};
        rs_camera c;
        rs_error e;
        cr_assert_eq(rs_camera_build(&c, &d, rs_reading_fixed(), &e), RS_OK, "%s", e.msg);
        cr_expect(v3_isfinite(c.DXTF) && v3_len(c.DXTF) > 0 && v3_isfinite(c.VV0));
        double cosang = (double)(v3_dot(c.DXTV, c.VV) / v3_len(c.VV));
        cr_expect(fabs(cosang) <= TOL(8), "DXTV·VV/|VV| = %g", cosang);
    }
}

/* VV = (0, 1, 10⁻⁶) against UP = (0, 1, 0): a sine of 10⁻⁶. DXTV is then
 * known to ε/sine relative: the camera builds in double and wider, with
 * DXTV ⊥ VV to 8ε/sine; float's ε/sine = 0.1 and the camera refuses it
 * (RS_PARALLEL_SINE = 1000ε in float). A sine of 10⁻¹² is refused by all. */
Test(hard, vv_almost_parallel_to_up)
{
    rs_camera_data d = {v3(0, 0, 0), v3(0, 1, (real)1e-6), 60, 64, 48, v3(0, 1, 0)};
    rs_camera c;
    rs_error e;
    rs_status st = rs_camera_build(&c, &d, rs_reading_fixed(), &e);
    if (IS_FLOAT) {
        cr_expect_eq(st, RS_ERR_CAMERA);
    } else {
        cr_assert_eq(st, RS_OK, "%s", e.msg);
        double cosang = (double)(v3_dot(c.DXTV, c.VV) / v3_len(c.VV));
        cr_expect(fabs(cosang) <= TOL(8) / 1e-6, "DXTV·VV/|VV| = %g", cosang);
    }
    d.Pa = v3(0, 1, (real)1e-12);
    cr_expect_eq(rs_camera_build(&c, &d, rs_reading_fixed(), &e), RS_ERR_CAMERA);
}

/* ---- large coordinates ------------------------------------------------------ */

/* A unit sphere at T = (t, t, t) seen from T + (0, 0, 10) along
 * V = (0.05, 0.02, −1): a scene of size 10 placed at t = 10⁶ … 10⁹. The hit
 * point is P + s·V with P of size t, so it is known to about 2ε·t; relative
 * to the scene's size that is 2ε·t/10: in double below 10⁻⁷ up to t = 10⁹;
 * in float 0.02 already at 10⁶ (its known failure). Tolerance: 10⁻⁶ of the
 * scene's size. */
Test(hard, coordinates_of_1e6_and_more)
{
    for (double t = 1e6; t <= 1e9; t *= 10) {
        vec3 T = v3((real)t, (real)t, (real)t);
        rs_object o = sphere(T, 1);
        vec3 P = v3_add(T, v3(0, 0, 10)), V = v3((real)0.05, (real)0.02, -1);
        rs_hit h;
        /* The same problem at the origin, in wide arithmetic: where the hit is
         * relative to T. */
        const wide vx = (real)0.05, vy = (real)0.02, a = vx * vx + vy * vy + 1, b = -20;
        const wide cc = 99, disc = b * b - 4 * a * cc;
        const wide s = 2 * cc / (-b + w_sqrt(disc));
        const wide want[3] = {s * vx, s * vy, 10 - s};
        int ok = rs_object_intersect(&o, 0, P, V, RS_FORMULA_STABLE, &h, NULL);
        double err = 0;
        const real got[3] = {h.point.x, h.point.y, h.point.z}, base[3] = {T.x, T.y, T.z};
        for (int k = 0; ok && k < 3; k++) {
            double dk = fabs((double)(((wide)got[k] - (wide)base[k]) - want[k]));
            err = dk > err ? dk : err;
        }
        printf("%s t = %g: hit point off by %.3g of the scene's size\n", RS_REAL_NAME, t, err / 10);
        if (IS_FLOAT)
            cr_expect(!ok || err / 10 > 1e-6, "float was expected to lose the hit point at t = %g", t);
        else
            cr_expect(ok && err / 10 <= 1e-6, "t = %g: off by %g of the scene", t, err / 10);
    }
}

/* ---- NaN and infinity are rejected ------------------------------------------ */

Test(hard, nan_and_infinity_rejected)
{
    static const char *const bad[] = {
        "observer 0 0 nan\ntarget 0 0 0\nangle 60\nscreen 8 6\nup 0 1 0\n",
        "observer 0 0 10\ntarget 0 0 0\nangle inf\nscreen 8 6\nup 0 1 0\n",
        "observer 0 0 10\ntarget 0 0 0\nangle 60\nscreen 8 6\nup 0 1 0\n"
        "sphere center 0 0 -inf radius 1\n",
        "observer 0 0 10\ntarget 0 0 0\nangle 60\nscreen 8 6\nup 0 1 0\n"
        "sphere center 0 0 0 radius 1e99999\n",
        "observer 0 0 10\ntarget 0 0 0\nangle 60\nscreen 8 6\nup 0 1 0\n"
        "torus center 0 0 0 axis 0 0 1 major nan minor 1\n",
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        rs_scene s;
        rs_error e;
        rs_status st = rs_scene_parse(&s, bad[i], strlen(bad[i]), "t.scene", &e);
        cr_expect_neq(st, RS_OK, "accepted: %s", bad[i]);
        cr_expect(e.line > 0, "no line in '%s'", e.msg);
        if (st == RS_OK)
            rs_scene_free(&s);
    }
}

/* ==== far targets, and the numbers each precision can hold ===================
 *
 * The lecture's VV = Pa − Po is not unit length, so a ray from the observer
 * measures s in units of a V as long as VV: moving Pa along the view line
 * shrinks every s and must change nothing else. Each kind below stands at
 * g = 2⁻¹⁰ scale in front of the observer at the origin, seen along −z with
 * the target at Po − g·ẑ (near) and at Po − 2²⁵·ẑ (far). 2³⁵ is a power of
 * two, so the far camera's VV, RX, DXTF, DYTF, VV0 and every pixel's V are
 * the near ones times 2³⁵ exactly (DXTV and DYTV are unchanged: both the
 * cross product and its length scale by 2³⁵). Every intersection is
 * homogeneous in V (a quadratic's a, b, c scale by 2⁷⁰, 2³⁵, 1; its roots
 * by 2⁻³⁵; s·V does not change), so the far picture and hit points are the
 * near ones bit for bit, and the far s of a hit 4g away is 4·2⁻³⁵ ≈ 1.2·10⁻¹⁰:
 * below the old absolute cutoff of 10⁻⁹, which made every far ray a miss.
 * g keeps the far target (2²⁵) and its rays (1.8·2²⁵) within float's limits
 * (precision.h), so the same case runs in all four precisions.
 */

#define G "0.0009765625" /* g = 2⁻¹⁰, written exactly */
static const real g = (real)1 / 1024;

/* One object of each kind, and the exact first point X* of the line x = y = 0
 * from the origin along −z on it, in units of g: a sphere of radius g about
 * −5g (its near pole, −4g); a plane, a disk and a triangle in z = −4g; a box
 * whose near face is z = −4g; a cylinder along x of radius g about the line
 * z = −5g (its side at −4g); a cone along x from its apex at (−2g, 0, −5g),
 * half-angle 45°, so 2g from the apex its radius is 2g (−3g); a torus about
 * the y axis at −5g with R = 2g, r = g, whose tube reaches R + r = 3g (−2g). */
static const struct {
    const char *kind, *text;
    int z; /* X* = (0, 0, z·g) */
} far_kinds[] = {
    {"sphere", "sphere center 0 0 -0.0048828125 radius " G, -4},
    {"plane", "plane point 0 0 -0.00390625 normal 0 0 1", -4},
    {"disk", "disk center 0 0 -0.00390625 normal 0 0 1 radius " G, -4},
    {"triangle", "triangle a -" G " -" G " -0.00390625 b " G " -" G " -0.00390625 c 0 " G
                 " -0.00390625", -4},
    {"box", "box min -" G " -" G " -0.0048828125 max " G " " G " -0.00390625", -4},
    {"cylinder", "cylinder base -" G " 0 -0.0048828125 axis 1 0 0 radius " G
                 " height 0.001953125", -4},
    {"cone", "cone apex -0.001953125 0 -0.0048828125 axis 1 0 0 radius 0.00390625 height "
             "0.00390625", -3},
    {"torus", "torus center 0 0 -0.0048828125 axis 0 1 0 major 0.001953125 minor " G, -2},
};

/* The scene of far_kinds[i] on a Tx × Ty screen, the target at distance d. */
static void far_scene(rs_scene *s, size_t i, const char *d, int Tx, int Ty)
{
    char text[512];
    snprintf(text, sizeof text,
             "observer 0 0 0\ntarget 0 0 -%s\nangle 60\nscreen %d %d\nup 0 1 0\n%s color 1 0 0\n",
             d, Tx, Ty, far_kinds[i].text);
    rs_error e;
    cr_assert_eq(rs_scene_parse(s, text, strlen(text), "far.scene", &e), RS_OK, "%s: %s",
                 far_kinds[i].kind, e.msg);
}

/* The frame of s as the full-speed render draws it, and as the stepper does. */
static void far_frames(const rs_scene *s, rs_image *fast, rs_image *stepped)
{
    rs_camera c;
    rs_error e;
    cr_assert_eq(rs_scene_camera(s, rs_reading_fixed(), &c, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_image_init(fast, c.d.Tx, c.d.Ty, &e), RS_OK);
    cr_assert_eq(rs_render(s, &c, RS_FORMULA_STABLE, fast, NULL), RS_OK);
    rs_stepper st;
    cr_assert_eq(rs_stepper_init(&st, s, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK, "%s",
                 e.msg);
    rs_stepper_run(&st, st.total, 0);
    cr_assert_eq(rs_image_init(stepped, c.d.Tx, c.d.Ty, &e), RS_OK);
    memcpy(stepped->px, st.image.px, (size_t)c.d.Tx * (size_t)c.d.Ty * sizeof *st.image.px);
    rs_stepper_free(&st);
}

/* The hit of the one pixel of a 1 × 1 screen (its ray is VV to rounding). */
static int far_hit(const rs_scene *s, rs_hit *h)
{
    rs_camera c;
    rs_error e;
    cr_assert_eq(rs_scene_camera(s, rs_reading_fixed(), &c, &e), RS_OK, "%s", e.msg);
    return rs_scene_nearest(s, c.d.Po, rs_camera_ray(&c, 0, 0), RS_S_EYE, RS_FORMULA_STABLE, h);
}

/* The centre ray's hit is X* within 64ε·6g a component: the stable roots are
 * within a few ε of s (the torus's within 8ε·s, docs/objects.md), and the
 * ray is off the axis by the rounding of VV0 + ½DXTF + ½DYTF, about
 * 2ε·|DXTF| ≈ 2.3ε·|VV|, so X = s·V is off it by about 10ε·g. Near and far
 * give the same hit and the same 8 × 6 picture, bit for bit, in the render
 * and in the stepper. */
Test(hard, far_target_every_kind)
{
    for (size_t i = 0; i < sizeof far_kinds / sizeof far_kinds[0]; i++) {
        const char *kind = far_kinds[i].kind;
        rs_scene near1, far1, near8, far8;
        far_scene(&near1, i, G, 1, 1);
        far_scene(&far1, i, "33554432", 1, 1);
        rs_hit hn, hf;
        cr_assert_eq(far_hit(&near1, &hn), 0, "%s: the near target's ray misses", kind);
        cr_assert_eq(far_hit(&far1, &hf), 0, "%s: the far target's ray misses", kind);
        const real want[3] = {0, 0, (real)far_kinds[i].z * g};
        const real got[3] = {hf.point.x, hf.point.y, hf.point.z};
        for (int k = 0; k < 3; k++)
            cr_expect(r_fabs(got[k] - want[k]) <= (real)TOL(64) * 6 * g,
                      "%s: X[%d] = %Lg, want %Lg", kind, k, (long double)got[k],
                      (long double)want[k]);
        cr_expect(same_reals(&hn.point, &hf.point, sizeof hn.point),
                  "%s: the far hit is not the near one", kind);
        cr_expect(hf.s * (real)33554432 == hn.s * g, "%s: s·|VV| differs", kind);

        far_scene(&near8, i, G, 8, 6);
        far_scene(&far8, i, "33554432", 8, 6);
        rs_image nf, ns, ff, fs;
        far_frames(&near8, &nf, &ns);
        far_frames(&far8, &ff, &fs);
        int lit = 0;
        for (int p = 0; p < 48; p++)
            lit += ff.px[p] == 0xff0000;
        cr_expect_gt(lit, 0, "%s: the far picture is all background", kind);
        cr_expect_eq(memcmp(nf.px, ff.px, 48 * sizeof *ff.px), 0, "%s: far and near pictures differ",
                     kind);
        cr_expect_eq(memcmp(ff.px, fs.px, 48 * sizeof *ff.px), 0,
                     "%s: the stepper's far picture is not the render's", kind);
        rs_image_free(&nf);
        rs_image_free(&ns);
        rs_image_free(&ff);
        rs_image_free(&fs);
        rs_scene_free(&near1);
        rs_scene_free(&far1);
        rs_scene_free(&near8);
        rs_scene_free(&far8);
    }
}

/* A ray that leaves a surface keeps the cutoff RS_S_MIN = 10⁻⁹ (its V is
 * unit, so s is a distance) and says why it takes no root in (0, 10⁻⁹]; a
 * ray from the observer takes it. C = (0, 0, −5h), r = h = 2⁻³³, P = 0,
 * V = −ẑ: s² − 10h·s + 24h² = 0, roots 4h ≈ 4.7·10⁻¹⁰ and 6h ≈ 7·10⁻¹⁰,
 * exact in every precision (l = 0, Δ = 4h², q = 6h, c/q = 4h). */
Test(hard, cutoff_only_for_rays_that_leave_a_surface)
{
    const real h = (real)1 / ((real)(1u << 31) * 4);
    const rs_object o = sphere(v3(0, 0, -5 * h), h);
    rs_hit hit;
    rs_trace_object tr;
    rs_trace_begin(&tr, 0, "sphere", NULL, "", NULL);
    cr_expect_eq(rs_object_intersect_from(&o, 0, v3(0, 0, 0), v3(0, 0, -1), RS_S_MIN,
                                          RS_FORMULA_STABLE, &hit, &tr), 0);
    cr_expect_str_eq(tr.why, RS_WHY_CUT);
    cr_assert_eq(rs_object_intersect(&o, 0, v3(0, 0, 0), v3(0, 0, -1), RS_FORMULA_STABLE, &hit, NULL),
                 1);
    cr_expect(hit.s == 4 * h, "s = %Lg, want 4h", (long double)hit.s);
}

/* Scene texts per precision: a number just beyond its limit (precision.h:
 * 2²⁶ ≈ 6.71·10⁷, 2²⁵⁰ ≈ 1.81·10⁷⁵, 2⁴⁰⁹⁰ ≈ 1.62·10¹²³¹), one just within it,
 * the message for the first, and a number that underflows. */
#if defined(RS_REAL_FLOAT)
#define OVER "6.8e7"
#define UNDER_LIMIT "6.7e7"
#define OVER_MSG "number '6.8e7' is beyond ±6.7e+07, the largest a scene's number can be in float " \
                 "(the intersections raise lengths to the fourth power); --precision double can hold it"
#define TINY "1e-40"
#define TINY_MSG "number '1e-40' underflows in float: its smallest normal number is 1.2e-38; " \
                 "--precision double can hold it"
#elif defined(RS_REAL_LONG) || defined(RS_REAL_QUAD)
#define OVER "1.7e1231"
#define UNDER_LIMIT "1.6e1231"
#define OVER_MSG "number '1.7e1231' is beyond ±1.6e+1231, the largest a scene's number can be in " \
                 RS_REAL_NAME " (the intersections raise lengths to the fourth power)"
#define TINY "1e-4940"
#define TINY_MSG "number '1e-4940' underflows in " RS_REAL_NAME ": its smallest normal number is " \
                 "3.4e-4932"
#else
#define OVER "1.9e75"
#define UNDER_LIMIT "1.8e75"
#define OVER_MSG "number '1.9e75' is beyond ±1.8e+75, the largest a scene's number can be in double " \
                 "(the intersections raise lengths to the fourth power); --precision long can hold it"
#define TINY "1e-310"
#define TINY_MSG "number '1e-310' underflows in double: its smallest normal number is 2.2e-308; " \
                 "--precision long can hold it"
#endif

#define FAR_CAMERA "observer 0 0 0\ntarget 0 0 -1\nangle 60\nscreen 1 1\nup 0 1 0\n"

static void expect_refused(const char *text, int line, int col, const char *msg)
{
    rs_scene s;
    rs_error e;
    memset(&e, 0, sizeof e);
    cr_assert_eq(rs_scene_parse(&s, text, strlen(text), "t.scene", &e), RS_ERR_PARSE,
                 "accepted in %s: %s", RS_REAL_NAME, text);
    cr_expect_eq(e.line, line, "line %d, want %d: %s", e.line, line, e.msg);
    cr_expect_eq(e.col, col, "col %d, want %d: %s", e.col, col, e.msg);
    if (msg)
        cr_expect_str_eq(e.msg, msg);
}

/* A number beyond the limit is refused where it is written, with the limit
 * and the precision that can hold it; so is one that underflows, and so
 * are the sphere at 10²⁰⁰ and the camera at 10¹⁶⁰ where the precision
 * cannot hold them (long double and quad can). */
Test(hard, overflow_refused_per_precision)
{
    expect_refused(FAR_CAMERA "sphere center 0 0 " OVER " radius 1\n", 6, 19, OVER_MSG);
    expect_refused(FAR_CAMERA "sphere center 0 0 -5 radius " TINY "\n", 6, 29, TINY_MSG);
    expect_refused("observer " OVER " 0 0\ntarget 0 0 0\nangle 60\nscreen 1 1\n", 1, 10, NULL);
    const char *huge = FAR_CAMERA "sphere center 0 0 -1e200 radius 1e199\n";
    const char *cam = "observer 1e160 0 0\ntarget 0 0 0\nangle 60\nscreen 1 1\nup 0 1 0\n";
    rs_scene s;
    rs_error e;
    if (RS_REAL_DIG <= 17) {
        expect_refused(huge, 6, 19, NULL);
        expect_refused(cam, 1, 10, NULL);
        return;
    }
    /* long double and quad: the sphere's near pole at s = 9·10¹⁹⁹, finite */
    cr_assert_eq(rs_scene_parse(&s, huge, strlen(huge), "t.scene", &e), RS_OK, "%s", e.msg);
    rs_hit h;
    cr_assert_eq(far_hit(&s, &h), 0);
    cr_expect(r_fabs(h.s - R("9e199")) <= (real)TOL(16) * R("9e199"), "s = %Lg", (long double)h.s);
    rs_scene_free(&s);
    cr_assert_eq(rs_scene_parse(&s, cam, strlen(cam), "t.scene", &e), RS_OK, "%s", e.msg);
    rs_camera c;
    cr_expect_eq(rs_scene_camera(&s, rs_reading_fixed(), &c, &e), RS_OK, "%s", e.msg);
    rs_scene_free(&s);
}

/* A camera given to the core without the parser (a host's own numbers) is
 * refused for its size, not for VV ∥ UP: |VV × UP| would overflow to ∞. */
Test(hard, camera_beyond_the_limit_is_not_parallel)
{
    rs_camera_data d = {.Po = v3(R(HUGE_TEXT), 0, 0), .Pa = v3(0, 0, 0), .alpha = 60, .Tx = 4,
                        .Ty = 3, .UP = v3(0, 1, 0)};
    rs_camera c;
    rs_error e;
    cr_assert_eq(rs_camera_build(&c, &d, rs_reading_fixed(), &e), RS_ERR_CAMERA);
    cr_expect(strstr(e.msg, "is beyond ±") && !strstr(e.msg, "parallel"), "%s", e.msg);
    cr_expect(strstr(e.msg, RS_REAL_NAME) != NULL, "%s", e.msg);
}

/* Just within the limit L the hit is finite and right: a sphere about −L·ẑ
 * of radius L/2 (halved exactly after parsing) seen from the origin has its
 * near pole at s = L/2 (V = −ẑ: VV of length 1 on a 1 × 1 screen). */
Test(hard, numbers_at_the_limit_stay_finite)
{
    const char *text = FAR_CAMERA "sphere center 0 0 -" UNDER_LIMIT " radius " UNDER_LIMIT "\n";
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_parse(&s, text, strlen(text), "t.scene", &e), RS_OK, "%s", e.msg);
    s.objects[0].u.sphere.radius /= 2;
    rs_hit h;
    cr_assert_eq(far_hit(&s, &h), 0);
    const real L = R(UNDER_LIMIT);
    cr_expect(isfinite(h.s) && r_fabs(h.s - L / 2) <= (real)TOL(16) * L, "s = %Lg", (long double)h.s);
    rs_scene_free(&s);
}
