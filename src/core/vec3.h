/*
 * vec3.h — core: three-component vectors, the lecture's V(Xv, Yv, Zv).
 *
 * Header-only so that the scan loop's additions (V = V + DXTF) inline into
 * the hot path.
 */
#ifndef RS_VEC3_H
#define RS_VEC3_H

#include "real.h"

/* A point or a direction in scene space; which one is said by the name. */
typedef struct vec3 {
    real x, y, z;
} vec3;

static inline vec3 v3(real x, real y, real z) { vec3 v = {x, y, z}; return v; }
static inline vec3 v3_add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline vec3 v3_sub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline vec3 v3_scale(vec3 a, real k) { return v3(a.x * k, a.y * k, a.z * k); }
static inline vec3 v3_neg(vec3 a) { return v3(-a.x, -a.y, -a.z); }
static inline real v3_dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline vec3 v3_cross(vec3 a, vec3 b) /* a × b, right-handed */
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline real v3_len(vec3 a) { return r_sqrt(v3_dot(a, a)); }
static inline vec3 v3_norm(vec3 a) { return v3_scale(a, 1 / v3_len(a)); } /* a/|a|; a must not be 0 */
static inline vec3 v3_at(vec3 P, vec3 V, real s) /* the lecture's line: P + s·V */
{
    return v3(P.x + s * V.x, P.y + s * V.y, P.z + s * V.z);
}
static inline int v3_isfinite(vec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }

#endif
