/*
 * triangle.c — core: the triangle ABC, X = A + u·(B − A) + v·(C − A) with
 * u, v ≥ 0 and u + v ≤ 1, and the line P + s·V.
 *
 * Stable: the watertight test of Woop, Benthin and Wald (JCGT 2013), which
 * never lets a line slip between two triangles that share an edge. Naive:
 * Möller and Trumbore (1997). Both report the barycentric weights u (of B),
 * v (of C) and w = 1 − u − v (of A). The normal is (B − A) × (C − A), unit:
 * it faces the side from which A, B, C run counter-clockwise, whichever side
 * the ray comes from (docs/objects.md, "Triangle").
 */
#include "solve.h"
#include "msg.h"

static const rs_attr attrs[] = {
    {"a", RS_ATTR_VEC3, offsetof(rs_object, u.triangle.a)},
    {"b", RS_ATTR_VEC3, offsetof(rs_object, u.triangle.b)},
    {"c", RS_ATTR_VEC3, offsetof(rs_object, u.triangle.c)},
};

/* A triangle must span an area. The test is relative, |AB × AC| against
 * |AB|·|AC|, so that it means "collinear to rounding" at any scale; B equal
 * to A is blamed on b, anything else on c. */
static rs_status validate(rs_object *o, int *bad_attr, rs_error *e)
{
    vec3 AB = v3_sub(o->u.triangle.b, o->u.triangle.a);
    vec3 AC = v3_sub(o->u.triangle.c, o->u.triangle.a);
    vec3 n = v3_cross(AB, AC);
    real ab = v3_dot(AB, AB), ac = v3_dot(AC, AC);
    if (!(ab > 0)) {
        *bad_attr = 1;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "triangle is degenerate: vertex b equals vertex a");
    }
    if (!(v3_dot(n, n) > RS_REAL_EPS * RS_REAL_EPS * ab * ac)) {
        *bad_attr = 2;
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0,
                            "triangle is degenerate: its vertices are collinear (zero area)");
    }
    *bad_attr = -1;
    return RS_OK;
}

static real comp(vec3 v, int i) { return i == 0 ? v.x : i == 1 ? v.y : v.z; }

/* a·b − c·d with one rounding (Kahan: fma recovers the error of c·d), so
 * its sign is exact; used when the plain difference rounds to zero. */
static real diff_of_products(real a, real b, real c, real d)
{
    real cd = c * d;
    real err = r_fma(-c, d, cd);
    return r_fma(a, b, -cd) + err;
}

/* The weights and the parameter, the same for both methods. */
typedef struct bary {
    real u, v, w, det, s;
    const char *miss; /* NULL if inside */
    vec3 E1, E2, T, p, q; /* Möller–Trumbore's edges and cross products, for the record */
    real eA, eB, eC;      /* Woop's edge functions U, V, W: det times w, u, v */
} bary;

/*
 * Woop, Benthin, Wald: shear and scale space so that V becomes (0, 0, 1)
 * along its largest axis kz; the line is then the origin of the (kx, ky)
 * plane and the three edge functions U, V, W are 2-D cross products of
 * vertices that both triangles sharing an edge compute from the same
 * numbers, so along a shared edge one sees exactly −(the other's) value and
 * a line cannot miss both. A zero is recomputed with an exact sign.
 */
static bary woop(vec3 A, vec3 B, vec3 C, vec3 P, vec3 V)
{
    bary r = {0};
    int kz = r_fabs(V.x) > r_fabs(V.y) ? (r_fabs(V.x) > r_fabs(V.z) ? 0 : 2)
                                       : (r_fabs(V.y) > r_fabs(V.z) ? 1 : 2);
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (comp(V, kz) < 0) { /* keep the winding of the 2-D view */
        int t = kx;
        kx = ky;
        ky = t;
    }
    real Sx = comp(V, kx) / comp(V, kz), Sy = comp(V, ky) / comp(V, kz), Sz = 1 / comp(V, kz);
    vec3 a = v3_sub(A, P), b = v3_sub(B, P), c = v3_sub(C, P);
    real Ax = comp(a, kx) - Sx * comp(a, kz), Ay = comp(a, ky) - Sy * comp(a, kz);
    real Bx = comp(b, kx) - Sx * comp(b, kz), By = comp(b, ky) - Sy * comp(b, kz);
    real Cx = comp(c, kx) - Sx * comp(c, kz), Cy = comp(c, ky) - Sy * comp(c, kz);
    real U = Cx * By - Cy * Bx, Vw = Ax * Cy - Ay * Cx, W = Bx * Ay - By * Ax;
    if (U == 0 || Vw == 0 || W == 0) {
        U = diff_of_products(Cx, By, Cy, Bx);
        Vw = diff_of_products(Ax, Cy, Ay, Cx);
        W = diff_of_products(Bx, Ay, By, Ax);
    }
    r.det = U + Vw + W;
    r.eA = U, r.eB = Vw, r.eC = W;
    if (r.det != 0) {
        r.w = U / r.det;
        r.u = Vw / r.det;
        r.v = W / r.det;
        real T = U * Sz * comp(a, kz) + Vw * Sz * comp(b, kz) + W * Sz * comp(c, kz);
        r.s = T / r.det;
    }
    if ((U < 0 || Vw < 0 || W < 0) && (U > 0 || Vw > 0 || W > 0))
        r.miss = (U < 0) == (r.det > 0) && U != 0   ? N_("outside the triangle (barycentric w < 0)")
                 : (Vw < 0) == (r.det > 0) && Vw != 0 ? N_("outside the triangle (barycentric u < 0)")
                                                      : N_("outside the triangle (barycentric v < 0)");
    else if (r.det == 0)
        r.miss = N_("V ∥ triangle (det = 0): no intersection");
    return r;
}

/* Möller and Trumbore: Cramer's rule on A + u·(B − A) + v·(C − A) = P + s·V,
 * with early exits; each triangle computes its own edge numbers, so a line
 * through a shared edge can fall between the two. */
static bary moller(vec3 A, vec3 B, vec3 C, vec3 P, vec3 V)
{
    bary r = {0};
    vec3 E1 = v3_sub(B, A), E2 = v3_sub(C, A);
    vec3 p = v3_cross(V, E2);
    r.det = v3_dot(E1, p);
    r.E1 = E1, r.E2 = E2, r.p = p;
    if (r.det == 0) {
        r.miss = N_("V ∥ triangle (det = 0): no intersection");
        return r;
    }
    vec3 T = v3_sub(P, A), q = v3_cross(T, E1);
    r.E1 = E1, r.E2 = E2, r.T = T, r.p = p, r.q = q;
    r.u = v3_dot(T, p) / r.det;
    r.v = v3_dot(V, q) / r.det;
    r.w = 1 - r.u - r.v;
    r.s = v3_dot(E2, q) / r.det;
    if (r.u < 0)
        r.miss = N_("outside the triangle (barycentric u < 0)");
    else if (r.v < 0)
        r.miss = N_("outside the triangle (barycentric v < 0)");
    else if (r.u + r.v > 1)
        r.miss = N_("outside the triangle (barycentric w < 0)");
    return r;
}

/* How the weights and s come from the inputs (step.h's rs_derive_line). */
static const rs_derive_line derive_naive[] = {
    {"E1 = B − A = {B} − {A} = {E1}", N_("E1, E2: the edges from A; Cramer's rule solves A + u·E1 + v·E2 = P + s·V")},
    {"E2 = C − A = {C} − {A} = {E2}", NULL},
    {"T = P − A = {P} − {A} = {T}", NULL},
    {"p = V × E2 = {V} × {E2} = {p}", NULL},
    {"q = T × E1 = {T} × {E1} = {q}", NULL},
    {"det = E1·p = {E1}·{p} = {det}", NULL},
    {"u = T·p/det = {T}·{p}/{det} = {u}", NULL},
    {"v = V·q/det = {V}·{q}/{det} = {v}", NULL},
    {"w = 1 − u − v = 1 − {u} − {v} = {w}", NULL},
    {"s = E2·q/det = {E2}·{q}/{det} = {s}", NULL},
    {NULL, NULL}};
static const rs_derive_line derive_stable[] = {
    {"det = e_A + e_B + e_C = {e_A} + {e_B} + {e_C} = {det}",
     N_("e_A, e_B, e_C: edge functions, 2-D cross products of the vertices once V is sheared onto an axis; triangles sharing an edge compute it from the same numbers, so no line slips between them")},
    {"u = T·(V × E2)/det = e_B/det = {e_B}/{det} = {u}", NULL},
    {"v = V·(T × E1)/det = e_C/det = {e_C}/{det} = {v}", NULL},
    {"w = 1 − u − v = e_A/det = {e_A}/{det} = {w}", NULL},
    {"s = E2·(T × E1)/det = {s}", NULL},
    {NULL, NULL}};

static int intersect(const rs_object *o, vec3 P, vec3 V, real smin, rs_formula fm, rs_hit *hit,
                     rs_trace_object *tr)
{
    vec3 A = o->u.triangle.a, B = o->u.triangle.b, C = o->u.triangle.c;
    if (tr) {
        tr->method = fm == RS_FORMULA_NAIVE
                         ? N_("naive: Möller–Trumbore (Cramer's rule)")
                         : N_("stable: watertight shear-and-scale test (Woop, Benthin, Wald 2013)");
        tr->substituted = "P + {s}·V = {w}·A + {u}·B + {v}·C";
        tr->derive = fm == RS_FORMULA_NAIVE ? derive_naive : derive_stable;
        rs_trace_vector(tr, "P", P);
        rs_trace_vector(tr, "V", V);
        rs_trace_vector(tr, "A", A);
        rs_trace_vector(tr, "B", B);
        rs_trace_vector(tr, "C", C);
    }
    if (v3_dot(V, V) == 0) {
        if (tr)
            rs_record_miss(tr, N_("V = 0: no line to intersect"));
        return 0;
    }
    bary r = fm == RS_FORMULA_NAIVE ? moller(A, B, C, P, V) : woop(A, B, C, P, V);
    if (tr && fm == RS_FORMULA_NAIVE) {
        rs_trace_vector(tr, "E1", r.E1);
        rs_trace_vector(tr, "E2", r.E2);
        if (r.det != 0) {
            rs_trace_vector(tr, "T", r.T);
            rs_trace_vector(tr, "q", r.q);
        }
        rs_trace_vector(tr, "p", r.p);
    } else if (tr) {
        rs_trace_scalar(tr, "e_A", r.eA);
        rs_trace_scalar(tr, "e_B", r.eB);
        rs_trace_scalar(tr, "e_C", r.eC);
    }
    if (tr) {
        rs_trace_scalar(tr, "det", r.det);
        rs_trace_scalar(tr, "u", r.u);
        rs_trace_scalar(tr, "v", r.v);
        rs_trace_scalar(tr, "w", r.w);
        rs_trace_scalar(tr, "s", r.s);
    }
    if (r.miss) {
        if (tr)
            rs_record_miss(tr, r.miss);
        return 0;
    }
    if (tr)
        rs_trace_root(tr, r.s);
    if (!(r.s > smin)) {
        if (tr)
            rs_record_miss(tr, isnan(r.s) ? N_("s is NaN: no intersection")
                               : r.s > 0 ? RS_WHY_CUT : N_("s ≤ 0: the triangle is behind the observer"));
        return 0;
    }
    hit->s = r.s;
    hit->point = v3_at(P, V, r.s);
    hit->normal = v3_norm(v3_cross(v3_sub(B, A), v3_sub(C, A)));
    if (tr)
        rs_record_hit(tr, hit, N_("the one root, s > 0, inside the triangle"));
    return 1;
}

static int bounds(const rs_object *o, rs_bounds *b)
{
    const vec3 A = o->u.triangle.a, B = o->u.triangle.b, C = o->u.triangle.c;
    b->min = v3(rs_rmin(A.x, rs_rmin(B.x, C.x)), rs_rmin(A.y, rs_rmin(B.y, C.y)), rs_rmin(A.z, rs_rmin(B.z, C.z)));
    b->max = v3(rs_rmax(A.x, rs_rmax(B.x, C.x)), rs_rmax(A.y, rs_rmax(B.y, C.y)), rs_rmax(A.z, rs_rmax(B.z, C.z)));
    return 1;
}

/* The filled triangle, its number at its centroid. */
static void outline(const rs_object *o, const rs_outline *out)
{
    const vec3 q[3] = {o->u.triangle.a, o->u.triangle.b, o->u.triangle.c};
    out->anchor(out->ctx, v3_scale(v3_add(q[0], v3_add(q[1], q[2])), (real)(1.0 / 3)));
    out->polygon(out->ctx, q, 3);
}

const rs_kind_info rs_kind_triangle = {
    .name = N_("triangle"), /* the statement, and the kind's name shown (translated there) */
    .attrs = attrs,
    .nattrs = 3,
    .validate = validate,
    .intersect = intersect,
    .bounds = bounds,
    .equation = "P + s·V = A + u·(B − A) + v·(C − A),  u ≥ 0, v ≥ 0, u + v ≤ 1",
    .outline = outline,
};
