/*
 * snap_view.c — draw: the snapshot a view's panels draw from, the host's or
 * one filled through the view's door to the host's core (view.h).
 */
#include "draw/view.h"

const rs_snap *rs_view_snap(const rs_view *v)
{
    static _Thread_local rs_snap mine;
    if (v->snap)
        return v->snap;
    if (!v->fill || !v->core || v->fill(&mine, v->core, NULL) != RS_OK)
        mine.scene = NULL;
    return &mine;
}

rs_view rs_view_snapped(const rs_view *v)
{
    rs_view w = *v;
    w.snap = rs_view_snap(v);
    return w;
}
