/*
 * object.c — core: the table of object kinds, statement look-up, and the
 * intersection dispatcher.
 *
 * Layer: core (C11 + libm). Depends on object.h and on the rs_kind_<name>
 * rows exported by sphere.c, plane.c, disk.c, triangle.c, box.c,
 * cylinder.c, cone.c and torus.c.
 */
#include "object.h"

#include <string.h>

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

/* Begins the record with the kind's own name and equation, so every kind's
 * routine only adds its method, its template and its numbers. */
int rs_object_intersect(const rs_object *o, int k, vec3 P, vec3 V, rs_formula f, rs_hit *hit,
                        rs_trace_object *tr)
{
    const rs_kind_info *info = rs_kinds[o->kind];
    if (tr)
        rs_trace_begin(tr, k, info->name, NULL, info->equation, NULL);
    return info->intersect(o, P, V, f, hit, tr);
}

const char *rs_formula_name(rs_formula f)
{
    return f == RS_FORMULA_NAIVE ? "naive" : "stable";
}
