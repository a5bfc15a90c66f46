/*
 * object.h — core: the objects a ray can hit, and the table that describes
 * each kind (its scene statement, attributes, checks and intersection).
 *
 * Layer: core (C11 + libm). Depends on vec3.h, trace.h, error.h.
 *
 * Each kind lives in its own file (sphere.c, plane.c, ...) and exports one
 * rs_kind_info; the scene parser and the dispatcher only read the table
 * rs_kinds[], so adding a kind is adding a file and a table row.
 */
#ifndef RS_OBJECT_H
#define RS_OBJECT_H

#include <stddef.h>

#include "error.h"
#include "trace.h"
#include "vec3.h"

typedef enum rs_kind {
    RS_SPHERE,
    RS_PLANE,
    RS_DISK,
    RS_TRIANGLE,
    RS_BOX,
    RS_CYLINDER,
    RS_CONE,
    RS_TORUS,
    RS_KIND_COUNT
} rs_kind;

/* A colour with channels in [0, 1]. */
typedef struct rs_color {
    real r, g, b;
} rs_color;

/* Which family of formulas an intersection uses. */
typedef enum rs_formula {
    RS_FORMULA_STABLE, /* cancellation-free (default); see docs/objects.md */
    RS_FORMULA_NAIVE   /* the textbook form, kept to show what it costs */
} rs_formula;

/* One object of the scene. Geometry is in the union member of its kind. */
typedef struct rs_object {
    rs_kind kind;
    rs_color color; /* the lecture's flat `cor` */
    int line;       /* scene line of the statement, for messages */
    union {
        struct { vec3 center; real radius; } sphere;
        struct { vec3 point, normal; } plane;          /* normal is unit after parsing */
        struct { vec3 center, normal; real radius; } disk;
        struct { vec3 a, b, c; } triangle;
        struct { vec3 min, max; } box;
        struct { vec3 base, axis; real radius, height; } cylinder; /* axis unit */
        struct { vec3 apex, axis; real radius, height; } cone;     /* axis unit, apex → base */
        struct { vec3 center, axis; real major, minor; } torus;    /* axis unit, R and r */
    } u;
} rs_object;

/* The nearest hit of a line with one object. */
typedef struct rs_hit {
    real s;      /* parameter: the hit is P + s·V */
    vec3 point;  /* P + s·V */
    vec3 normal; /* unit, facing outward */
} rs_hit;

/* Hits closer than this (in units of s) are ignored, so that a ray leaving a
 * surface does not hit that same surface again. */
#define RS_S_MIN ((real)1e-9)

/* Attribute kinds a statement can carry. */
typedef enum rs_attr_type { RS_ATTR_REAL, RS_ATTR_VEC3 } rs_attr_type;

/* One attribute of a statement: "radius R", "center X Y Z". */
typedef struct rs_attr {
    const char *name;  /* word in the scene file */
    rs_attr_type type; /* how many numbers follow */
    size_t offset;     /* where it goes in rs_object (offsetof) */
} rs_attr;

/* Intersects the line P + s·V with o. Returns 1 and fills *hit with the
 * nearest hit with s > RS_S_MIN, or returns 0. When tr is not NULL, records the
 * derivation in it (tr has already been begun by the caller for this object:
 * the routine only calls rs_trace_begin itself to set its own strings). */
typedef int (*rs_intersect_fn)(const rs_object *o, vec3 P, vec3 V, rs_formula f, rs_hit *hit,
                               rs_trace_object *tr);

/* Checks (and normalises) a parsed object. On bad data returns RS_ERR_PARSE
 * with a message in e->msg and sets *bad_attr to the index of the offending
 * attribute in the kind's attrs (or -1 for the whole statement); the parser
 * adds the file, line and column. */
typedef rs_status (*rs_validate_fn)(rs_object *o, int *bad_attr, rs_error *e);

/* What the parser and the dispatcher know about one kind. */
typedef struct rs_kind_info {
    const char *name;         /* scene statement: "sphere" */
    const rs_attr *attrs;     /* required attributes ("color" is common to all and not listed) */
    int nattrs;
    rs_validate_fn validate;
    rs_intersect_fn intersect;
    const char *equation;     /* implicit equation in the lecture's notation */
} rs_kind_info;

/* The table, indexed by rs_kind: one row per kind. */
extern const rs_kind_info *const rs_kinds[RS_KIND_COUNT];

/* Looks a statement name up; returns its kind or -1. */
int rs_kind_lookup(const char *name, size_t len);

/* Dispatches to the kind's intersection, beginning tr (if any) for index k. */
int rs_object_intersect(const rs_object *o, int k, vec3 P, vec3 V, rs_formula f, rs_hit *hit,
                        rs_trace_object *tr);

/* The formula family's name, as in `--formula`: "stable" or "naive". */
const char *rs_formula_name(rs_formula f);

#endif
