/*
 * door_render.h — core: the door's functions for render, bench and export
 * (door.h), implemented in door_render.c; only door.c includes this.
 */
#ifndef RS_DOOR_RENDER_H
#define RS_DOOR_RENDER_H

#include "door.h"

rs_shot *rs_door_render_shot_open(const rs_core_source *src, rs_error *e);
void rs_door_render_shot_close(rs_shot *s);
const rs_shot_info *rs_door_render_shot_info(const rs_shot *s);
void rs_door_render_shot_warning(const rs_shot *s, int i, rs_error *w);
rs_status rs_door_render_shot_camera(rs_shot *s, rs_reading r, int Tx, int Ty, rs_error *e);
rs_status rs_door_render_shot_frame(rs_shot *s, rs_error *e);
rs_status rs_door_render_shot_render(rs_shot *s, rs_formula f, int threads, rs_ray_counts *counts);
rs_status rs_door_render_mark_pos(rs_core *c, const rs_mark *m, long long *pos, rs_error *e);
rs_status rs_door_render_range_positions(rs_core *c, long long from, long long to, rs_every every,
                                         long long **out, long *n, rs_error *e);
rs_status rs_door_render_shot_cost(const rs_shot *s, rs_formula f, rs_cost_map *m, rs_error *e);
rs_status rs_door_render_core_cost(const rs_core *c, rs_cost_map *m, rs_error *e);
rs_cost_job *rs_door_render_cost_job_new(const rs_core *c);
rs_status rs_door_render_cost_job_run(const rs_cost_job *j, const rs_cost_opts *o, rs_cost_map *m,
                                      rs_error *e);
void rs_door_render_cost_job_free(rs_cost_job *j);

#endif
