/*
 * cost_view.h — app: what the window shows of a frame's cost (Shift+K): the
 * counts of the window's core (core/cost_map.h), made when the view is
 * first shown and again only when what they depend on changes (the scene's
 * generation, the reading, the formula, the core itself: Shift+P).
 *
 * A long frame (more samples than RS_WORKER_INLINE, as the render worker
 * decides, app/worker.h) is counted on a thread of its own, its rows shared
 * by the render's pool: the window keeps answering, the panel says how far
 * the count is, and the map is taken when it is done. A short one is
 * counted at once.
 *
 * Threads: the count reads the job's copy of the core's camera and formula
 * (door.h, cost_job_new) and the core's scene, which the window must not
 * change or free while it runs: rs_cost_view_cancel before a reload, a
 * change of precision or closing. The window thread alone calls these
 * functions; the count's thread writes `next`, `status` and `error`, then
 * `done` (an atomic store the window reads before it joins the thread).
 */
#ifndef RS_APP_COST_VIEW_H
#define RS_APP_COST_VIEW_H

#include <stdatomic.h>
#include <stddef.h>
#include <threads.h>

#include "core/door.h"

/* What a map was counted of. */
typedef struct rs_cost_key {
    const rs_core *core;
    rs_precision precision;
    long generation;
    rs_reading reading;
    rs_formula formula;
} rs_cost_key;

typedef struct rs_cost_view {
    rs_cost_map map;
    int valid;           /* 1 once map holds counts */
    rs_cost_key key;     /* what they were counted of */
    /* The count under way, if counting. */
    int counting;        /* 1 while a count runs on `th` */
    rs_cost_key next_key; /* what it counts */
    thrd_t th;
    const rs_door *door;
    rs_cost_job *job;
    int rows;            /* the frame's rows, for the progress */
    rs_cost_map next;    /* the count's output, once done */
    rs_status status;
    rs_error error;
    atomic_int rows_done;
    atomic_int cancel;
    atomic_int done;
} rs_cost_view;

void rs_cost_view_init(rs_cost_view *cv);
/* Stops a count under way and frees the map. */
void rs_cost_view_free(rs_cost_view *cv);

/* Brings cv->map up to date for core c of door (its scene at reload
 * `generation`, in its present reading and formula): at once for a short
 * frame, else by starting the count on its thread, or taking it when it is
 * done (call again each frame: cv->counting says it is still under way,
 * cv->valid that the map is in). 0, or 1 with a message in err. */
int rs_cost_view_map(rs_cost_view *cv, const rs_door *door, const rs_core *c, long generation, char *err,
                     size_t errn);

/* The percentage of the frame's rows counted so far, while counting. */
int rs_cost_view_percent(rs_cost_view *cv);

/* Stops a count under way and waits for its thread; the map in, if any,
 * stays. */
void rs_cost_view_cancel(rs_cost_view *cv);

#endif
