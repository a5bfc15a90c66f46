/*
 * snap.h — core: the door between a precision's core and the layers drawn
 * once above it: a snapshot of one position of the scan, precision-neutral.
 *
 * The core fills an rs_snap (snap.c, compiled once per precision) from its
 * stepper; the panels (draw/) read nothing else. Every number is a double:
 * the panels show at most 17 digits and draw their geometry in double, so
 * what a precision holds beyond a double is the business of the trace and
 * the lessons, which ask the core itself. A panel that needs a new number
 * gets it added here once, filled in snap.c, and never recomputes it.
 *
 * Two parts, as they change: the scene's part (rs_snap_scene: its objects,
 * their outlines, its lights, the camera) is made once per scene and
 * reading; the step's part (rs_snap) at every position shown.
 */
#ifndef RS_SNAP_H
#define RS_SNAP_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "step.h"
#include "tree.h"

/* A point or direction in scene space, as the panels draw it. */
typedef struct dvec3 {
    double x, y, z;
} dvec3;

static inline dvec3 d3(double x, double y, double z) { dvec3 v = {x, y, z}; return v; }
static inline dvec3 d3_add(dvec3 a, dvec3 b) { return d3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline dvec3 d3_sub(dvec3 a, dvec3 b) { return d3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline dvec3 d3_scale(dvec3 a, double k) { return d3(a.x * k, a.y * k, a.z * k); }
static inline dvec3 d3_neg(dvec3 a) { return d3(-a.x, -a.y, -a.z); }
static inline double d3_dot(dvec3 a, dvec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline dvec3 d3_cross(dvec3 a, dvec3 b)
{
    return d3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline double d3_len(dvec3 a) { return sqrt(d3_dot(a, a)); }
static inline dvec3 d3_norm(dvec3 a) { return d3_scale(a, 1 / d3_len(a)); } /* a must not be 0 */
static inline dvec3 d3_at(dvec3 P, dvec3 V, double s) { return d3(P.x + s * V.x, P.y + s * V.y, P.z + s * V.z); }
static inline int d3_isfinite(dvec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }

/* A colour, channels in [0, 1] (linear where the scene's effects are). */
typedef struct dcolor {
    double r, g, b;
} dcolor;

/* ---- the scene's part ------------------------------------------------------------ */

/* One pen of an object's outline (object.h's rs_outline), recorded. */
typedef enum rs_pen {
    RS_PEN_ANCHOR,  /* a: where the object's number goes */
    RS_PEN_SEGMENT, /* a to b */
    RS_PEN_CIRCLE,  /* a ring: centre a, unit normal b, radius r */
    RS_PEN_DISC,    /* a filled disc: the same */
    RS_PEN_POLYGON, /* corners corner[first .. first + n) of the scene's part */
    RS_PEN_BALL,    /* a solid sphere: centre a, radius r */
    RS_PEN_PLANE    /* an infinite plane through a, unit normal b */
} rs_pen;

typedef struct rs_snap_stroke {
    rs_pen pen;
    dvec3 a, b;
    double r;
    int first, n; /* RS_PEN_POLYGON */
} rs_snap_stroke;

/* One object as the panels know it. */
typedef struct rs_snap_object {
    int kind;             /* rs_kind */
    const char *name;     /* its statement, "sphere" (the kind table's own string) */
    dcolor color, color2; /* `cor` and the checker's second colour */
    int checker;          /* 1 if the object is checkered */
    double mat[RS_MAT_COUNT]; /* diffuse, specular, shininess, reflect, transmit, ior */
    int bounded;          /* 1 if it has a box: lo, hi */
    dvec3 lo, hi;
    int first, nstrokes;  /* its outline: strokes[first .. first + nstrokes) (none past
                             the first RS_SNAP_OUTLINED objects) */
} rs_snap_object;

typedef struct rs_snap_light {
    dvec3 position;
    dcolor color;
} rs_snap_light;

/* The camera the lecture builds, with the data it was built from. */
typedef struct rs_snap_camera {
    dvec3 Po, Pa, UP;
    double alpha;
    int Tx, Ty;
    rs_reading reading;
    dvec3 VV, DXTV, DYTV;
    double W, H, RX, RY;
    dvec3 DXTF, DYTF, VV1, VV0, S;
    /* the construction's intermediate numbers, for its steps (step.h's rs_cam_step) */
    dvec3 cross_x, cross_y; /* VV × UP, and the cross product DYTV normalises (the reading's) */
    double len_x, len_y;    /* their lengths */
    double len_VV;          /* |VV| */
    double tan_half;        /* tan(α/2) */
} rs_snap_camera;

#define RS_SNAP_OUTLINED 256 /* objects whose outlines are recorded: the figure draws no more */

typedef struct rs_snap_scene {
    const char *file;      /* as messages name it */
    rs_snap_camera cam;
    dcolor background;
    int nobjects;
    rs_snap_object *objects;
    int nlights;
    rs_snap_light *lights;
    unsigned effects;      /* RS_FX_* bits */
    int reflection_depth, refraction_depth, antialias;
    double ambient;
    int nstrokes;
    rs_snap_stroke *strokes;
    int ncorners;
    dvec3 *corners;
    int hierarchy_boxes;   /* boxes of the full-speed render's hierarchy, 0 without one */
    int hierarchy_min;     /* spheres a scene needs before it gets a hierarchy (RS_BVH_MIN) */
} rs_snap_scene;

/* ---- the step's part ------------------------------------------------------------- */

/* One named number or vector of a derivation (trace.h's rs_term). */
typedef struct rs_snap_term {
    const char *name; /* lecture notation: static text of the core's */
    int dim;          /* 1 or 3 */
    double v[3];
} rs_snap_term;

/* What the line P + s·V did with one object (trace.h's rs_trace_object). */
typedef struct rs_snap_record {
    int object;
    const char *kind, *method, *equation, *substituted, *why; /* the core's static text */
    const rs_derive_line *derive; /* how the coefficients are formed (step.h), or NULL */
    int nterms;
    rs_snap_term terms[RS_TRACE_TERMS];
    int nroots;
    double roots[RS_TRACE_ROOTS];
    int chosen;
    int hit;
    double s;
    dvec3 point, normal;
    int negative_root, nan;
} rs_snap_record;

/* The first term named `name` of r, or NULL. */
const rs_snap_term *rs_snap_term_find(const rs_snap_record *r, const char *name);

/* A light as seen from one hit (shade.h's rs_light_geom and the term it gives). */
typedef struct rs_snap_lit {
    int faces;  /* N·L > 0 */
    double NL, NH;
    dcolor term; /* the lambert or phong term (lights that face the hit) */
} rs_snap_lit;

#define RS_SNAP_LIGHTS 64 /* lights whose terms a hit's shading shows */

/* One ray of the current pixel's stack (stepper.h's rs_ray_frame) and, once
 * it has chosen a hit, that hit's shading as the effects compute it. */
typedef struct rs_snap_ray {
    rs_ray_kind kind;
    dvec3 P, V;
    double smax;
    int dr, dt;          /* reflection and refraction rays on the path so far */
    int k, best;         /* objects tested; nearest so far (a shadow ray's blocker) */
    double s;            /* its hit's parameter */
    dvec3 X, N, D;       /* after CHOOSE: the hit, its normal towards the origin, V/|V| */
    int light;           /* next light to consider */
    unsigned long long lit; /* bit j: light j added its term */
    dcolor c;            /* colour so far */
    int tir;
    double n1, n2;
    /* the shading of the hit (best ≥ 0), as the panels set it out: */
    dcolor albedo;       /* the object's colour at X, linear */
    int nlit;            /* lights in lit_at[] */
    rs_snap_lit lit_at[RS_SNAP_LIGHTS];
    double VN;           /* V·N, and the mirror ray R */
    dvec3 R;
    double t_n1, t_n2, sin1, sin2; /* the refraction through the hit: n₁ sin θ₁ = n₂ sin θ₂ */
    dvec3 T;
    int t_tir;
} rs_snap_ray;

/* A secondary ray of the current pixel (stepper.h's rs_secondary). */
typedef struct rs_snap_secondary {
    rs_ray_kind kind;
    int depth, sample, from, light;
    dvec3 origin, dir;
    double smax;
    int hit;
    double s;
    int done, tir;
    double n1, n2;
} rs_snap_secondary;

#define RS_SNAP_BOXES 64 /* hierarchy boxes the current ray enters that the figure draws */

typedef struct rs_snap_box {
    dvec3 lo, hi;
    int leaf; /* 1 for a leaf (its spheres are the ones asked) */
} rs_snap_box;

/* One position of the scan, as every panel shows it. */
typedef struct rs_snap {
    rs_snap_scene scene_part;   /* what *scene points at once filled */
    const rs_snap_scene *scene; /* NULL in an empty snapshot (zeroed, or filled from nothing) */
    int precision;              /* rs_precision of the core that filled it */
    rs_formula formula;
    long long pos, total;       /* sub-steps executed, and in the frame */
    int camera;                 /* camera steps built (step.h's rs_cam_step): RS_CAM_STEPS
                                 * but at position 0 while the camera is being built */
    rs_substep last;            /* the sub-step that led to pos */
    rs_phase phase;             /* the next sub-step */
    int x, y, k;                /* the loop's variables */
    dvec3 V;                    /* the current ray direction */
    rs_progress progress;       /* of the last sub-step's pixel (rs_stepper_progress) */
    long long written_pixels;   /* pixels written, the first ones in scan order */
    int best, winner, chosen, written;
    double best_s;              /* the nearest hit so far: s and normal */
    dvec3 best_normal;
    uint32_t color;             /* colour written, or about to be */
    rs_ray_counts counts;
    int fx, linear;             /* effects on; colours linear and encoded to sRGB at WRITE */
    int samples, sample;
    /* the picture: Tx·Ty pixels, row-major; rows before the position are final */
    int w, h;
    const uint32_t *px;
    /* the records of each ray of the stack: nobjects for each of nrecords depths */
    int nrecords;
    rs_snap_record *records;
    size_t records_cap;         /* records allocated */
    int nrays;
    rs_snap_ray rays[RS_RAY_STACK];
    int nsec;                   /* secondary rays cast (at most RS_SECONDARY_MAX kept) */
    rs_snap_secondary sec[RS_SECONDARY_MAX];
    int boxes_entered;          /* hierarchy boxes the current ray enters (−1: no hierarchy) */
    int nboxes;                 /* the first of them, at most RS_SNAP_BOXES */
    rs_snap_box boxes[RS_SNAP_BOXES];
    size_t objects_cap, lights_cap, strokes_cap, corners_cap; /* the scene part's arrays */
    /* the current ray's hit as the panels show it: the winner once chosen
     * (its record's s and normal), else the nearest so far (best_s, best_normal) */
    int hit;                    /* its object, −1 for none */
    double hit_s;
    dvec3 hit_normal;
    rs_tree *tree;              /* why this colour: the current pixel's ray tree and its
                                 * terms (tree.h), its x −1 before the first pixel */
} rs_snap;

/* How a host's core fills a snapshot of its position: a door the layers
 * compiled once call without knowing the core's precision (as a view's
 * fill, draw/view.h). Returns as rs_snap_fill does (snap_fill.h). */
typedef rs_status (*rs_snap_fill_fn)(rs_snap *o, const void *core, rs_error *e);

/* Releases what a filled snapshot holds, leaving it empty (snap_free.c,
 * compiled once: a snapshot filled by one precision's core is released by
 * whoever holds it). */
void rs_snap_free(rs_snap *s);

/* The record of object k's test by the ray at depth `depth` of the stack. */
static inline const rs_snap_record *rs_snap_record_at(const rs_snap *s, int depth, int k)
{
    return &s->records[(size_t)depth * (size_t)s->scene->nobjects + (size_t)k];
}

/* The ray the next sub-step works on; NULL at a pixel boundary of a flat scene. */
static inline const rs_snap_ray *rs_snap_ray_now(const rs_snap *s)
{
    return s->fx && s->nrays > 0 ? &s->rays[s->nrays - 1] : 0;
}

/* 1 if pixel (x, y) has been written. */
static inline int rs_snap_written(const rs_snap *s, int x, int y)
{
    return (long long)y * s->scene->cam.Tx + x < s->written_pixels;
}

/* The pixel the last sub-step belongs to, −1, −1 at position 0. */
static inline void rs_snap_current(const rs_snap *s, int *x, int *y)
{
    *x = s->progress.x;
    *y = s->progress.y;
}

#endif
