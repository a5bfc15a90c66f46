/*
 * solution.c — a worked answer to students/starter.c, the lecture's fixed
 * reading (pixel centres, DYTV = VV × DXTV, H = W·Ty/Tx, V computed
 * directly), for the tests of `raystep check`; STEPPED steps V by additions
 * instead, from pixel (0, 0)'s centre. The files beside it define
 * one MISTAKE_* before including it, each planting one mistake students make;
 * those in hostile/ define HOOK_VV or HOOK_SCAN to misbehave at one place.
 */
#include <math.h>

#include "raystep/student.h"

static vec3 add(vec3 a, vec3 b) { vec3 v = {a.x + b.x, a.y + b.y, a.z + b.z}; return v; }
static vec3 sub(vec3 a, vec3 b) { vec3 v = {a.x - b.x, a.y - b.y, a.z - b.z}; return v; }
static vec3 mul(vec3 a, double k) { vec3 v = {a.x * k, a.y * k, a.z * k}; return v; }
static double dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec3 cross(vec3 a, vec3 b)
{
    vec3 v = {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    return v;
}
static vec3 unit(vec3 a) { return mul(a, 1 / sqrt(dot(a, a))); }

#ifndef HOOK_VV
#define HOOK_VV
#endif
#ifndef HOOK_SCAN
#define HOOK_SCAN(x, y)
#endif

vec3 calc_VV(vec3 Po, vec3 Pa)
{
    HOOK_VV;
    return sub(Pa, Po);
}

vec3 calc_DXTV(vec3 VV, vec3 UP)
{
#ifdef MISTAKE_CROSS
    return unit(cross(UP, VV));
#else
    return unit(cross(VV, UP));
#endif
}

vec3 calc_DYTV(vec3 VV, vec3 DXTV)
{
#ifdef AS_PRINTED
    return unit(cross(DXTV, VV));
#else
    return unit(cross(VV, DXTV));
#endif
}

void calc_screen(vec3 VV, double alpha, int Tx, int Ty, double *W, double *H)
{
    *W = 2 * sqrt(dot(VV, VV)) * tan(alpha / 2 * acos(-1) / 180);
#ifdef AS_PRINTED
    (void)Tx, (void)Ty;
    *H = *W;
#else
    *H = *W * Ty / Tx;
#endif
}

void calc_RX_RY(double W, double H, int Tx, int Ty, double *RX, double *RY)
{
    *RX = W / Tx;
    *RY = H / Ty;
}

vec3 calc_DXTF(vec3 DXTV, double RX) { return mul(DXTV, RX); }

vec3 calc_DYTF(vec3 DYTV, double RY)
{
#ifdef MISTAKE_DYTF_SIGN
    return mul(DYTV, -RY);
#else
    return mul(DYTV, RY);
#endif
}

vec3 calc_VV1(vec3 VV, vec3 DXTF, int Tx) { return sub(VV, mul(DXTF, Tx / 2.0)); }
vec3 calc_VV0(vec3 VV1, vec3 DYTF, int Ty) { return sub(VV1, mul(DYTF, Ty / 2.0)); }

void scan(vec3 VV0, vec3 DXTF, vec3 DYTF, int Tx, int Ty, void (*cast)(int x, int y, vec3 V))
{
#if defined(AS_PRINTED) || defined(MISTAKE_ROW_RESET) || defined(STEPPED)
    /* V stepped by additions, as printed */
#if defined(MISTAKE_ROW_RESET) || defined(STEPPED)
    vec3 V = add(VV0, mul(add(DXTF, DYTF), 0.5)); /* from the centre of pixel (0, 0) */
#else
    vec3 V = VV0;
#endif
#ifdef STEPPED
    vec3 start = V;
#endif
    for (int y = 0; y < Ty; y++) {
        for (int x = 0; x < Tx; x++) {
            cast(x, y, V);
            V = add(V, DXTF);
        }
#ifdef AS_PRINTED
        V.x = VV0.x;
#endif
#ifdef STEPPED
        V = start; /* back to the start of the row */
#endif
        /* MISTAKE_ROW_RESET: V is not taken back to the start of the row */
        V = add(V, DYTF);
#ifdef STEPPED
        start = V;
#endif
    }
#else
#ifdef MISTAKE_COLUMNS
    for (int x = 0; x < Tx; x++)
        for (int y = 0; y < Ty; y++) {
#else
    for (int y = 0; y < Ty; y++)
        for (int x = 0; x < Tx; x++) {
#endif
#ifdef MISTAKE_HALF_PIXEL
            const double cx = x + 0.5, cy = y;
#else
            const double cx = x + 0.5, cy = y + 0.5;
#endif
            HOOK_SCAN(x, y);
            cast(x, y, add(VV0, add(mul(DXTF, cx), mul(DYTF, cy))));
        }
#endif
}

int intersec_sphere(vec3 P, vec3 V, vec3 C, double r, quadratic *q)
{
    const vec3 f = sub(P, C);
    q->a = dot(V, V);
    q->b = 2 * dot(V, f);
    q->c = dot(f, f) - r * r;
#ifdef MISTAKE_DISCRIMINANT
    q->delta = q->b * q->b - q->a * q->c;
#else
    q->delta = q->b * q->b - 4 * q->a * q->c;
#endif
    if (q->delta < 0)
        return 0;
    const double root = sqrt(q->delta);
    q->s[0] = (-q->b - root) / (2 * q->a);
    q->s[1] = (-q->b + root) / (2 * q->a);
    return q->delta == 0 ? 1 : 2;
}

int intersec_plane(vec3 P, vec3 V, vec3 Q, vec3 N, linear *l)
{
    l->a = dot(N, V);
    l->b = dot(N, sub(P, Q));
    if (l->a == 0)
        return 0;
    l->s = -l->b / l->a;
    return 1;
}

int nearest_s(int n, const double *s, double *s_near)
{
#if defined(MISTAKE_LARGER_ROOT)
    if (n > 0 && s[n - 1] > 0) {
        *s_near = s[n - 1];
        return 1;
    }
    return 0;
#elif defined(MISTAKE_NO_S_TEST)
    if (n > 0) {
        *s_near = s[0];
        return 1;
    }
    return 0;
#else
    for (int i = 0; i < n; i++)
        if (s[i] > 0) {
            *s_near = s[i];
            return 1;
        }
    return 0;
#endif
}

vec3 hit_point(vec3 P, vec3 V, double s) { return add(P, mul(V, s)); }

int intersec(vec3 P, vec3 V, const object *objects, int n, double *s)
{
    int best = -1;
    for (int k = 0; k < n; k++) {
        double roots[2], sk;
        int m;
        if (objects[k].kind == OBJ_SPHERE) {
            quadratic q;
            m = intersec_sphere(P, V, objects[k].C, objects[k].r, &q);
            roots[0] = q.s[0];
            roots[1] = q.s[1];
        } else {
            linear l;
            m = intersec_plane(P, V, objects[k].Q, objects[k].N, &l);
            roots[0] = l.s;
        }
        if (nearest_s(m, roots, &sk) && (best < 0 || sk < *s)) {
            best = k;
            *s = sk;
        }
    }
    return best;
}
