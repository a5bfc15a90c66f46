/*
 * door_app.h — core: the door's functions for the window (door.h, "for the
 * window"): its full-speed render jobs, the stops and runs it makes itself,
 * an export's range of positions and a pixel's numbers. Only door.c
 * includes it.
 */
#ifndef RS_DOOR_APP_H
#define RS_DOOR_APP_H

#include "door.h"

int rs_door_app_job_wanted(const rs_core *c, const rs_action *a);
long long rs_door_app_frame_samples(const rs_core *c);
rs_status rs_door_app_job_new(rs_core *c, const rs_action *a, rs_core_job **j, rs_error *e);
void rs_door_app_job_run(rs_core_job *j, int threads, atomic_int *rows_done, const atomic_int *cancel);
rs_status rs_door_app_job_adopt(rs_core *c, rs_core_job *j, rs_error *e);
void rs_door_app_job_free(rs_core_job *j);
void rs_door_app_set_stop(rs_core *c, rs_stop why);
void rs_door_app_set_running(rs_core *c, int running);
rs_status rs_door_app_range(rs_core *c, long long from, long long to, int per_pixel, long long **pos,
                            long *n, rs_error *e);
int rs_door_app_pixel_numbers(const rs_core *c, int x, int y, rs_pixel_numbers *out, char *err,
                              size_t errn);

#endif
