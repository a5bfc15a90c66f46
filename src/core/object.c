/*
 * object.c — core: the table of object kinds, statement look-up, and the
 * intersection dispatcher.
 */
#include "object.h"

#include <string.h>

#include "kernel.h"

extern const rs_kind_info rs_kind_sphere, rs_kind_plane, rs_kind_disk, rs_kind_triangle,
    rs_kind_box, rs_kind_cylinder, rs_kind_cone, rs_kind_torus;

const rs_kind_info *const rs_kinds[RS_KIND_COUNT] = {
    [RS_SPHERE] = &rs_kind_sphere,
    [RS_PLANE] = &rs_kind_plane,
    [RS_DISK] = &rs_kind_disk,
    [RS_TRIANGLE] = &rs_kind_triangle,
    [RS_BOX] = &rs_kind_box,
    [RS_CYLINDER] = &rs_kind_cylinder,
    [RS_CONE] = &rs_kind_cone,
    [RS_TORUS] = &rs_kind_torus,
};

/* The statement word is not NUL-terminated (it points into the scene text),
 * so it matches a name only if the lengths agree as well as the bytes. */
int rs_kind_lookup(const char *name, size_t len)
{
    for (int k = 0; k < RS_KIND_COUNT; k++) {
        const char *n = rs_kinds[k]->name;
        if (strlen(n) == len && memcmp(n, name, len) == 0)
            return k;
    }
    return -1;
}

const char *rs_kind_name(int kind)
{
    if (kind < 0 || kind >= RS_KIND_COUNT || !rs_kinds[kind] || !rs_kinds[kind]->name)
        return "?";
    return rs_kinds[kind]->name; /* a message: the panels show rs_tr_in(lang, it) */
}

/* Begins the record with the kind's own name and equation, so every kind's
 * routine only adds its method, its template and its numbers. */
int rs_object_intersect_from(const rs_object *o, int k, vec3 P, vec3 V, real smin, rs_formula f,
                             rs_hit *hit, rs_trace_object *tr)
{
    const rs_kind_info *info = rs_kinds[o->kind];
    if (tr)
        rs_trace_begin(tr, k, info->name, NULL, info->equation, NULL);
    /* a tail call: the hit's object and material are the caller's to note,
     * once for the nearest hit, so the lecture's loop pays nothing for them;
     * err is 0 unless the kind (cone, torus) bounds its own */
    hit->err = 0;
    return info->intersect(o, P, V, smin, f, hit, tr);
}

int rs_object_intersect(const rs_object *o, int k, vec3 P, vec3 V, rs_formula f, rs_hit *hit,
                        rs_trace_object *tr)
{
    return rs_object_intersect_from(o, k, P, V, RS_S_EYE, f, hit, tr);
}

rs_material rs_material_default(void)
{
    rs_material m = {1, (real)0.5, 20, 0, 0, (real)1.5};
    return m;
}

/* The slab test: the line's parameter interval inside each pair of planes,
 * intersected (rs_slab, which the packets' shadow rays run too). */
static int meets_box(const rs_bounds *b, vec3 P, vec3 V, real smax)
{
    real t0 = 0, t1 = smax;
    const int in = rs_slab(b->min.x, b->max.x, P.x, V.x, &t0, &t1) &
                   rs_slab(b->min.y, b->max.y, P.y, V.y, &t0, &t1) &
                   rs_slab(b->min.z, b->max.z, P.z, V.z, &t0, &t1);
    return in & (t0 <= t1);
}

int rs_object_any_hit(const rs_object *o, vec3 P, vec3 V, real smax, rs_formula f)
{
    const rs_kind_info *info = rs_kinds[o->kind];
    rs_bounds b;
    if (info->bounds && info->bounds(o, &b)) {
        /* widened by a relative margin so that rounding in the box never
         * rejects a ray that grazes the object */
        const vec3 pad = v3_scale(v3(1, 1, 1), 64 * RS_REAL_EPS *
                                                   (r_fabs(b.min.x) + r_fabs(b.min.y) + r_fabs(b.min.z) +
                                                    r_fabs(b.max.x) + r_fabs(b.max.y) + r_fabs(b.max.z) + 1));
        b.min = v3_sub(b.min, pad);
        b.max = v3_add(b.max, pad);
        if (!meets_box(&b, P, V, smax))
            return 0;
    }
    if (info->any_hit)
        return info->any_hit(o, P, V, smax, f);
    rs_hit h;
    return info->intersect(o, P, V, RS_S_MIN, f, &h, NULL) && h.s < smax;
}

int rs_object_odd(const rs_object *o, vec3 X)
{
    if (!o->checker)
        return 0;
    const real S = o->square;
    return rs_checker_odd(X.x / S, X.y / S, X.z / S);
}

rs_color rs_object_color_at(const rs_object *o, vec3 X)
{
    return rs_object_odd(o, X) ? o->color2 : o->color;
}

vec3 rs_outline_across(vec3 A, vec3 *b)
{
    const vec3 a = v3_norm(v3_cross(A, r_fabs(A.x) < (real)0.9 ? v3(1, 0, 0) : v3(0, 1, 0)));
    *b = v3_cross(A, a);
    return a;
}

