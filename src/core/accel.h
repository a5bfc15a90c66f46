/*
 * accel.h — core: the scene laid out for the full-speed render (docs/performance.md).
 *
 * The lecture's loop asks every object "do you meet V?" through the kind
 * table. That is the right shape for the stepper, which shows each question;
 * at full speed most of those questions are certain misses. Here the spheres
 * are kept as arrays of their own numbers (centre x, y, z and r² each in its
 * own array), so one loop that the compiler vectorises rules out, without a
 * square root or a division, every sphere the ray surely misses; only the few
 * that remain are asked through their kind's own routine, which is why the
 * answers are those of the lecture's loop bit for bit. Scenes with many
 * spheres also get a bounding volume hierarchy (bvh.c) over them.
 *
 * The public half of the full-speed engine's layout, beside render.h: what
 * the parser (which builds it with the scene), the schematic and the lessons
 * (which show the hierarchy's boxes) read. The searches through it are the
 * engine's own (core/fast/fast.h); the code is core/fast/accel.c and bvh.c.
 */
#ifndef RS_ACCEL_H
#define RS_ACCEL_H

#include <stdint.h>

#include "scene.h"

/* Bins of the linear range [0, 1] for the 8-bit sRGB look-up: fine enough
 * that a bin spans at most two 8-bit values, even where sRGB is steepest. */
#define RS_SRGB8_BINS 4096

/* One node of the bounding volume hierarchy: a box and either two children
 * (first, first + 1) or a run of spheres (start .. start + count − 1 in the
 * arrays' order). */
typedef struct rs_bvh_node {
    real lo[3], hi[3]; /* the box, widened so rounding never loses a hit */
    int first;         /* inner node: index of the left child, the right one follows */
    int start, count;  /* leaf: its spheres; count = 0 for an inner node */
} rs_bvh_node;

/* The scene's objects by kind, for the full-speed render. */
typedef struct rs_accel {
    const rs_object *objects; /* the scene's array it was built from */
    int nobjects;
    int nsph;                 /* spheres, in scene order (or BVH leaf order) */
    real *cx, *cy, *cz, *r2;  /* their centres and squared radii */
    int *sk;                  /* the object index of each */
    int nplane;               /* planes, in scene order, tested inline (rs_plane_hit) */
    int *pk;                  /* their object indices */
    int nrest;                /* every other object, in scene order */
    int *rk;                  /* their object indices */
    int nnodes;               /* 0: no hierarchy, every sphere is tested */
    rs_bvh_node *nodes;
    real srgb8[257];          /* srgb8[i]: least linear value packed to 8-bit i (1..255) */
    unsigned char srgb8_bin[RS_SRGB8_BINS + 1]; /* the 8-bit value at linear j / RS_SRGB8_BINS */
} rs_accel;

/* Spheres from which a hierarchy is built: below it, one vectorised pass
 * over all of them is quicker than walking boxes. */
#define RS_BVH_MIN 512

/* Builds a for the objects of s. Returns RS_ERR_NOMEM if memory runs out
 * (a then holds nothing to free). */
rs_status rs_accel_build(rs_accel *a, const rs_scene *s);
void rs_accel_free(rs_accel *a);

/* 1 if a was built from s's objects as they are now laid out. */
int rs_accel_fits(const rs_accel *a, const rs_scene *s);

/* The hierarchy's boxes the ray P + s·V enters, in the order a nearest-hit
 * search visits them: their node indices into out (at most n), the count
 * visited as the result (which may exceed n). For the debugger. */
int rs_accel_boxes_visited(const rs_accel *a, const rs_scene *s, vec3 P, vec3 V, rs_formula f,
                           int *out, int n);

#endif
