/*
 * cost_map.h — core, precision-neutral: what a frame cost, pixel by pixel
 * (docs/performance.md, "What a frame costs").
 *
 * The counts of a separate pass over the frame (cost.c), never of the
 * full-speed render itself, which counts nothing it is not asked to: the
 * same rays the render casts, each asking the objects the per-ray engine
 * asks (the hierarchy's leaves it opens, then the objects that are not
 * spheres), beside what the lecture's loop asks, every object for every ray.
 */
#ifndef RS_COST_MAP_H
#define RS_COST_MAP_H

#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>

#include "step.h"

typedef struct rs_cost_map {
    int Tx, Ty;
    int N;           /* the scene's objects: the lecture's loop asks each of them per ray */
    int bvh;         /* 1 if the rays walk a hierarchy (accel.h), so boxes are counted */
    int samples;     /* rays aimed per pixel: N² of `antialias`, 1 without */
    uint32_t *tests; /* Tx·Ty: a pixel's ray–object tests, every ray of it (saturated at 2³²−1) */
    uint32_t *boxes; /* Tx·Ty: the hierarchy's boxes its rays opened (all 0 without one) */
    uint32_t *rays;  /* Tx·Ty: the rays it cast, of every kind */
    unsigned long long tests_total, boxes_total; /* the frame's sums, unsaturated */
    rs_ray_counts rays_total; /* the frame's rays by kind: what the render counts */
    /* The lecture's count: Tx·Ty·samples primary rays, each of them and each
     * secondary ray testing all N objects. */
    unsigned long long lecture_primary, lecture_tests;
} rs_cost_map;

/* How a count runs: on how many threads, telling its progress, stopped by
 * whom (the window counts on a thread of its own, app/cost_view.c). */
typedef struct rs_cost_opts {
    int threads;              /* threads sharing the rows; ≤ 1: the calling thread alone */
    atomic_int *rows_done;    /* if not NULL: rows counted, added to as they are */
    const atomic_int *cancel; /* if not NULL: once non-zero, rows not begun are skipped */
} rs_cost_opts;

/* Frees m's arrays (m itself is the caller's); a zeroed map is nothing. */
static inline void rs_cost_map_free(rs_cost_map *m)
{
    free(m->tests);
    free(m->boxes);
    free(m->rays);
    m->tests = m->boxes = m->rays = NULL;
}

#endif
