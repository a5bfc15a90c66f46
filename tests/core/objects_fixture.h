/*
 * objects_fixture.h — the shared fixture of the object kind tests
 * (tests/core/test_sphere.c, test_plane.c, test_disk.c, test_triangle.c,
 * test_box.c, test_cylinder.c, test_cone.c, test_torus.c): the tolerance of
 * the hand-worked values, the near-equality checks, both formula families,
 * and the construction of an object through its kind's own validate.
 */
#ifndef RS_OBJECTS_FIXTURE_H
#define RS_OBJECTS_FIXTURE_H

#include <criterion/criterion.h>
#include <string.h>

#include "core/object.h"
#include "prec.h"

/* Hand-worked values of size up to ~10, reached in a few dozen operations from
 * inputs written as double literals (so never better than double): 1024 units
 * of rounding (absolute) hold them: 1.2e-4 in float, 2.3e-13 from double on. */
#define EPS ((real)TOL_D(1024))
#define cr_expect_near(x, y, tol)                                                            \
    cr_expect(r_fabs((real)(x) - (real)(y)) <= (tol), "%s = %.17Lg, want %.17Lg", #x,      \
              (long double)(x), (long double)(y))
#define expect_vec(v, X, Y, Z)           \
    do {                                 \
        cr_expect_near((v).x, (X), EPS); \
        cr_expect_near((v).y, (Y), EPS); \
        cr_expect_near((v).z, (Z), EPS); \
    } while (0)

/* Every intersection test runs in both families, so a hand-worked value
 * checks the stable and the naive method alike. */
static const rs_formula formulas[] = {RS_FORMULA_STABLE, RS_FORMULA_NAIVE};

/* Returns o after its kind's validate, which normalises directions as a
 * parsed scene would; the test stops if validate rejects o, since every
 * expected value below assumes a valid object. */
static inline rs_object validated(rs_object o)
{
    int bad;
    rs_error e;
    cr_assert_eq(rs_kinds[o.kind]->validate(&o, &bad, &e), RS_OK);
    return o;
}

/* The line of t's derivation that sets `lhs` ("a" for "a = V·V = ..."),
 * expanded with 6 digits into buf; NULL if t's derivation has none, and
 * "?" where it names a term that t did not record. */
static inline const char *derived(const rs_trace_object *t, const char *lhs, char *buf, size_t n)
{
    const size_t k = strlen(lhs);
    for (const rs_derive_line *d = t->derive; d && d->form; d++)
        if (strncmp(d->form, lhs, k) == 0 && strncmp(d->form + k, " = ", 3) == 0) {
            rs_trace_expand(t, d->form, 6, buf, n);
            return buf;
        }
    return NULL;
}

#endif
