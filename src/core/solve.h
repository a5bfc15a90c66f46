/*
 * solve.h — core (private to the object kinds): the root finders the
 * intersections share, the helpers that close a derivation record, and the
 * candidate list of the piecewise surfaces (cylinder, cone).
 *
 * Every kind substitutes the line P + s·V into its own equation and gets a
 * polynomial in s; this is where the polynomial is solved, once, in both
 * formula families (RS_FORMULA_STABLE and RS_FORMULA_NAIVE), so the kinds
 * differ only in their geometry. The stable torus is the exception: its
 * quartic cancels on a thin tube, so torus.c solves the tube's distance
 * form instead. docs/objects.md derives each method.
 */
#ifndef RS_SOLVE_H
#define RS_SOLVE_H

#include "msg.h"
#include "object.h"

/* Σ x[i]·y[i] (n ≥ 1) as accurately as if it were computed in twice the
 * working precision and rounded once: Ogita, Rump and Oishi's Dot2 (2005),
 * with each product's error recovered exactly by fma and each sum's by
 * TwoSum. |error| ≤ ε·|Σ| + γ(n)²·Σ|x[i]·y[i]|, γ(n) = nε/(1 − nε), so a
 * difference such as |f|² − r² keeps its leading digits even when the two
 * terms agree in all but the last few (docs/objects.md). */
real rs_dot2(const real *x, const real *y, int n);

/* Kahan's compensated discriminant below, and one more rule: a Δ that is
 * negative by less than its own rounding bound, 16ε·(b² + 4|ac|), is a
 * double root (a tangent line, or a line through a cone's apex) that
 * rounding pushed below zero, and is returned as 0. A double root is only
 * determined to about √ε of the scale anyway; this keeps it from vanishing.
 * The naive family does neither. */
real rs_discriminant_clamped(real a, real b, real c, rs_formula f);

/* b² − 4ac. Naive: as written. Stable: Kahan's compensated form, which
 * recovers the low parts of b² and 4ac with fma so that a difference of two
 * nearly equal products keeps its leading digits. */
real rs_discriminant(real a, real b, real c, rs_formula f);

/* Real roots of a·s² + b·s + c = 0 (a ≠ 0) given its discriminant disc ≥ 0,
 * written ascending into s[]. Returns 1 for a double root (disc == 0), else 2.
 * Naive: (−b ± √Δ)/2a. Stable: q = −(b + sign(b)·√Δ)/2, roots q/a and c/q,
 * so neither root is the difference of two nearly equal numbers. */
int rs_quadratic_roots(real a, real b, real c, real disc, rs_formula f, real s[2]);

/* The intermediate numbers of Ferrari's solve, for a derivation record. */
typedef struct rs_quartic_steps {
    real p, q, r0; /* the depressed quartic y⁴ + p·y² + q·y + r0, x = y − c3/4c4 */
    real m;        /* the root of Ferrari's resolvent cubic (0 if q = 0) */
} rs_quartic_steps;

/* Real roots of c[4]·t⁴ + c[3]·t³ + c[2]·t² + c[1]·t + c[0] = 0 (c[4] ≠ 0),
 * ascending, into t[]; returns how many (0 to 4). Fills *st if not NULL.
 * Ferrari's closed form through a resolvent cubic, as the textbook writes
 * it: the naive torus's solver (the stable torus solves its distance form
 * instead, torus.c). */
int rs_quartic_roots(const real c[5], real t[4], rs_quartic_steps *st);

/* Index of the first of the n ascending roots s[] with s > smin, or, when
 * there is none: RS_AHEAD_CUT if some root lies in (0, smin] (the surface a
 * ray leaves), else -1. */
enum { RS_AHEAD_CUT = -2 };
int rs_first_ahead(const real *s, int n, real smin);

/* The reason for a miss whose only roots ahead lie within RS_S_MIN of the
 * ray's start: the surface the ray leaves. */
#define RS_WHY_CUT N_("the only roots ahead are within 10⁻⁹ of the ray's start: the surface it leaves")

/* Why root i of n ascending roots of a closed surface was taken (i ≥ 0): the
 * roots behind the observer are crossings already made, so an odd number of
 * them puts the observer inside. For i = RS_AHEAD_CUT returns RS_WHY_CUT;
 * for i = -1, `behind` if n > 0 and `none` if there is no root at all. */
const char *rs_why_root(int i, int n, const char *behind, const char *none);

/* Closes a record for a hit: hit, s, point, normal, chosen (the index of
 * h->s among the recorded roots) and why. tr must not be NULL. */
void rs_record_hit(rs_trace_object *tr, const rs_hit *h, const char *why);

/* Closes a record for a miss with the reason why. tr must not be NULL. */
void rs_record_miss(rs_trace_object *tr, const char *why);

/* The most candidates a piecewise surface (side and caps) can give a line. */
#define RS_CAND_MAX 4

/* One point where the line meets one piece of a piecewise surface, with the
 * outward normal of that piece there. */
typedef struct rs_cand {
    real s;
    vec3 normal;
} rs_cand;

/* Inserts c into the ascending list l of *n candidates (*n < RS_CAND_MAX),
 * so that the pieces, found one after another, end up in line order. */
void rs_cand_insert(rs_cand *l, int *n, rs_cand c);

/* Closes the intersection of a piecewise surface from its n ascending
 * candidates l[] (n ≤ RS_CAND_MAX): records them as roots, takes the first
 * with s > smin into *hit (point P + s·V, the candidate's normal)
 * and closes tr, if not NULL, with the hit or with rs_why_root's
 * `behind`/`none` reason. Returns 1 on a hit, 0 on a miss. */
int rs_cand_close(const rs_cand *l, int n, vec3 P, vec3 V, real smin, const char *behind,
                  const char *none, rs_hit *hit, rs_trace_object *tr);

#endif
