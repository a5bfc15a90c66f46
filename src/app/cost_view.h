/*
 * cost_view.h — app: what the window shows of a frame's cost (Shift+K): the
 * counts of the window's core (core/cost_map.h), made when the view is
 * first shown and again only when what they depend on changes (the scene's
 * generation, the reading, the formula, the core itself: Shift+P).
 */
#ifndef RS_APP_COST_VIEW_H
#define RS_APP_COST_VIEW_H

#include <stddef.h>

#include "core/door.h"

typedef struct rs_cost_view {
    rs_cost_map map;
    int valid;           /* 1 once map holds counts */
    const rs_core *core; /* what they were counted of */
    rs_precision precision;
    long generation;
    rs_reading reading;
    rs_formula formula;
} rs_cost_view;

void rs_cost_view_init(rs_cost_view *cv);
void rs_cost_view_free(rs_cost_view *cv);

/* Brings cv->map up to date for core c of door (its scene at reload
 * `generation`, in its present reading and formula). 0, or 1 with a
 * message in err. */
int rs_cost_view_map(rs_cost_view *cv, const rs_door *door, const rs_core *c, long generation, char *err,
                     size_t errn);

#endif
