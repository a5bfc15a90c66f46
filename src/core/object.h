/*
 * object.h — core: the objects a ray can hit, and the table that describes
 * each kind (its scene statement, attributes, checks and intersection).
 *
 * Each kind lives in its own file (sphere.c, plane.c, ...) and exports one
 * rs_kind_info; the scene parser and the dispatcher only read the table
 * rs_kinds[], and so does the schematic (each kind's outline), so adding a
 * kind is adding a file and a table row.
 */
#ifndef RS_OBJECT_H
#define RS_OBJECT_H

#include <stddef.h>

#include "error.h"
#include "trace.h"
#include "vec3.h"


/* A colour with channels in [0, 1]. */
typedef struct rs_color {
    real r, g, b;
} rs_color;


/* How a surface answers light, in the attributes every object kind accepts
 * (docs/scene-format.md). Each is used only by the effect that needs it. */
typedef struct rs_material {
    real diffuse;   /* Lambert factor, lambert and phong (default 1) */
    real specular;  /* highlight factor, phong (default 0.5) */
    real shininess; /* highlight exponent, phong (default 20) */
    real reflect;   /* share of the mirror ray, reflection (default 0: none cast) */
    real transmit;  /* share of the refracted ray, refraction (default 0: none cast) */
    real ior;       /* index of refraction, refraction (default 1.5) */
} rs_material;


/* The defaults above. */
rs_material rs_material_default(void);

/* One object of the scene. Geometry is in the union member of its kind. */
typedef struct rs_object {
    rs_kind kind;
    rs_color color; /* the lecture's flat `cor` */
    rs_material mat;
    int line;       /* scene line of the statement, for messages */
    int mat_col[RS_MAT_COUNT]; /* column of each material attribute written, 0 if absent */
    int checker;    /* column of `checker` if written: squares of color and color2 */
    rs_color color2; /* the checker's second colour */
    real square;    /* the checker's square side (`square`, default 1) */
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
    real err;    /* a bound on the point's distance from the true surface, where the kind's
                    own rounding can exceed what rs_ray_origin's offset covers; else 0 */
    int object;  /* index of the object hit (set by rs_scene_nearest for the nearest hit) */
    const rs_material *mat; /* and its material (likewise) */
} rs_hit;

/* An axis-aligned box around an object, for quick rejection of rays. */
typedef struct rs_bounds {
    vec3 min, max;
} rs_bounds;

static inline real rs_rmin(real a, real b) { return a < b ? a : b; }
static inline real rs_rmax(real a, real b) { return a > b ? a : b; }

/* The cutoff of a ray that leaves a surface (a shadow, mirror or refracted
 * ray): its roots at s <= RS_S_MIN are the surface it leaves, not a hit. Such
 * a ray's V is unit, so s is a distance and the cutoff is 10^-9 scene units,
 * beyond the ray's origin, which is already offset off the surface
 * (rs_ray_origin). A ray from the observer leaves no surface, and its V is
 * the lecture's, of any length: it takes every root s > 0 (RS_S_EYE), so the
 * picture does not depend on where Pa lies along the view line
 * (docs/objects.md, "Conventions"). */
#define RS_S_MIN ((real)1e-9)
#define RS_S_EYE ((real)0)

/* The stable plane test, without a record: the line P + s·V against the
 * plane through Q with unit normal N, s = −N·(P − Q)/(N·V). Fills hit's s,
 * point and normal and returns 1 for s > smin (RS_S_EYE or RS_S_MIN), else 0. plane.c answers
 * through it, and the full-speed render calls it inline, so both compute
 * the same numbers in the same order. */
static inline int rs_plane_hit(vec3 Q, vec3 N, vec3 P, vec3 V, real smin, rs_hit *hit)
{
    const real a = v3_dot(N, V), b = v3_dot(N, v3_sub(P, Q));
    if (a == 0)
        return 0;
    const real s = -b / a;
    if (!(s > smin))
        return 0;
    hit->s = s;
    hit->point = v3_at(P, V, s);
    hit->normal = N;
    hit->err = 0;
    return 1;
}

/* Attribute kinds a statement can carry. */
typedef enum rs_attr_type { RS_ATTR_REAL, RS_ATTR_VEC3 } rs_attr_type;

/* One attribute of a statement: "radius R", "center X Y Z". */
typedef struct rs_attr {
    const char *name;  /* word in the scene file */
    rs_attr_type type; /* how many numbers follow */
    size_t offset;     /* where it goes in rs_object (offsetof) */
} rs_attr;

/* Intersects the line P + s·V with o. Returns 1 and fills *hit with the
 * nearest hit with s > smin (RS_S_EYE from the observer, RS_S_MIN from a
 * surface), or returns 0. When tr is not NULL, records the derivation in it
 * (tr has already been begun by the caller for this object: the routine only
 * calls rs_trace_begin itself to set its own strings). */
typedef int (*rs_intersect_fn)(const rs_object *o, vec3 P, vec3 V, real smin, rs_formula f,
                               rs_hit *hit, rs_trace_object *tr);

/* Checks (and normalises) a parsed object. On bad data returns RS_ERR_PARSE
 * with a message in e->msg and sets *bad_attr to the index of the offending
 * attribute in the kind's attrs (or -1 for the whole statement); the parser
 * adds the file, line and column. */
typedef rs_status (*rs_validate_fn)(rs_object *o, int *bad_attr, rs_error *e);

/* Fills *b with a box that holds all of o and returns 1, or returns 0 for an
 * object without bounds (the plane). */
typedef int (*rs_bounds_fn)(const rs_object *o, rs_bounds *b);

/* 1 if the line P + s·V meets o for some s in (RS_S_MIN, smax): the question a
 * shadow ray asks, which needs neither the nearest root nor a normal. */
typedef int (*rs_any_hit_fn)(const rs_object *o, vec3 P, vec3 V, real smax, rs_formula f);

/* A kind's 3D outline, in scene space, for the schematic (draw/panel_schematic.c):
 * the kind calls the pens that make its shape, the drawing side projects and
 * strokes them, so the core says what the shape is and draw/ how it looks. A
 * host fills every pen (a pen it does not need does nothing). */
typedef struct rs_outline {
    void *ctx;                                         /* the drawing side's own state */
    void (*anchor)(void *ctx, vec3 q);                 /* where the object's number is written */
    void (*segment)(void *ctx, vec3 a, vec3 b);        /* an edge from a to b */
    void (*circle)(void *ctx, vec3 c, vec3 n, real r); /* a ring: centre, unit normal, radius */
    void (*disc)(void *ctx, vec3 c, vec3 n, real r);   /* a flat disc, filled */
    void (*polygon)(void *ctx, const vec3 *q, int n);  /* a flat polygon of n corners, filled */
    void (*ball)(void *ctx, vec3 c, real r);           /* a solid sphere: it hides what is behind it */
    void (*plane)(void *ctx, vec3 q, vec3 n);          /* an infinite plane through q, unit normal n */
} rs_outline;

/* Draws o's outline with out's pens: its anchor first, then its shape. */
typedef void (*rs_outline_fn)(const rs_object *o, const rs_outline *out);

/* Two unit vectors a and *b across the unit axis A (a = A × x̂ or A × ŷ,
 * normalised; b = A × a): the frame rings and the lines along a surface of
 * revolution are drawn in. */
vec3 rs_outline_across(vec3 A, vec3 *b);

/* What the parser and the dispatcher know about one kind. */
typedef struct rs_kind_info {
    const char *name;         /* scene statement: "sphere" */
    const rs_attr *attrs;     /* required attributes ("color" is common to all and not listed) */
    int nattrs;
    rs_validate_fn validate;
    rs_intersect_fn intersect;
    const char *equation;     /* implicit equation in the lecture's notation */
    rs_bounds_fn bounds;      /* box around an object of the kind */
    rs_any_hit_fn any_hit;    /* shadow-ray test; NULL: the nearest hit answers it */
    rs_outline_fn outline;    /* its 3D outline, for the schematic */
} rs_kind_info;

/* The table, indexed by rs_kind: one row per kind. */
extern const rs_kind_info *const rs_kinds[RS_KIND_COUNT];

/* Looks a statement name up; returns its kind or -1. */
int rs_kind_lookup(const char *name, size_t len);

/* The statement name of an object kind ("sphere"), "?" for a kind not built. */
const char *rs_kind_name(int kind);

/* Dispatches to the kind's intersection, beginning tr (if any) for index k:
 * the hit of a ray from the observer (cutoff RS_S_EYE). */
int rs_object_intersect(const rs_object *o, int k, vec3 P, vec3 V, rs_formula f, rs_hit *hit,
                        rs_trace_object *tr);

/* The same for any ray: roots at s <= smin are not taken (RS_S_MIN for a ray
 * that leaves a surface). */
int rs_object_intersect_from(const rs_object *o, int k, vec3 P, vec3 V, real smin, rs_formula f,
                             rs_hit *hit, rs_trace_object *tr);

/* The shadow ray's question for object o: a hit with s in (RS_S_MIN, smax)?
 * Rays that miss o's bounds are rejected before the kind's own test. */
int rs_object_any_hit(const rs_object *o, vec3 P, vec3 V, real smax, rs_formula f);

/* The colour of o at the point X of its surface: `cor`, or on a checkered
 * object the colour of the square X lies in. The squares are the unit cubes
 * of side `square` (POV-Ray's checker pattern): X is on a color2 square when
 * ⌊x/S + δ⌋ + ⌊y/S + δ⌋ + ⌊z/S + δ⌋ is odd, δ = 10⁻⁶ keeping a plane laid on a
 * cube face (y = −4, S = 2) on one side of it despite the hit's rounding. */
int rs_object_odd(const rs_object *o, vec3 X);
rs_color rs_object_color_at(const rs_object *o, vec3 X);


#endif
