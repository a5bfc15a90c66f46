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

/* rs_cost_frame with the rows shared by o->threads threads (the render's
 * pool, as many as rs_render_threads gives the frame), its progress and a
 * way to stop it (o may be NULL: one thread). Every count is the same on
 * any number of threads: a row is counted whole by one of them. Returns
 * RS_ERR_STOPPED, *m holding nothing, once o->cancel was set. */
rs_status rs_cost_frame_with(const rs_scene *s, const rs_camera *c, rs_formula f, rs_cost_map *m,
                            const rs_cost_opts *o);

#endif
