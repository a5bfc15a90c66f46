/*
 * cost.h — core: the counting pass of what a frame cost (cost_map.h),
 * separate from the full-speed render so that the render counts nothing.
 */
#ifndef RS_COST_H
#define RS_COST_H

#include "camera.h"
#include "cost_map.h"
#include "scene.h"

/* Counts, pixel by pixel, the work of rendering s through camera c with
 * formula f: the rays the render casts (aimed as it aims them, one
 * reading's V for each pixel and sample), the ray–object tests the per-ray
 * engine makes for them and the hierarchy's boxes it opens, into *m (its
 * arrays allocated here; free them with rs_cost_map_free). Returns RS_OK,
 * or RS_ERR_NOMEM with *m holding nothing. */
rs_status rs_cost_frame(const rs_scene *s, const rs_camera *c, rs_formula f, rs_cost_map *m);

#endif
