/*
 * snap_view.c — draw: the snapshot a view's panels draw from, filled from
 * the view's stepper when the host has not filled one.
 */
#include "draw/view.h"

#include "core/snap_fill.h"

const rs_snap *rs_view_snap(const rs_view *v)
{
    static _Thread_local rs_snap mine;
    if (v->snap)
        return v->snap;
    if (rs_snap_fill(&mine, v->st, NULL) != RS_OK)
        mine.scene = NULL;
    return &mine;
}
