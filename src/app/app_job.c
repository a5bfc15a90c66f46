/*
 * app_job.c — app: the window's full-speed renders: a move that needs the
 * whole frame (to the end, a slip toggled, F5 with nothing to stop it) is
 * started on the render worker's thread, collected when done and then made;
 * a key stops it.
 */
#include "app/app_internal.h"
#include "base/i18n.h"

/* F5 on a long frame with no breakpoint armed: nothing can stop the run
 * before the end, so it is the frame's render, and the end at once. */
static int full_run(const rs_app *a, const rs_action *act)
{
    return act->kind == RS_ACT_CONTINUE && !a->door->armed(a->core) &&
           rs_worker_long(a->door, a->core);
}

/* 1 if act must wait for a render of the whole frame. */
int rs_app_needs_job(const rs_app *a, const rs_action *act)
{
    return a->door->job_wanted(a->core, act) || (full_run(a, act) && !rs_app_state(a)->has_frame);
}

/* Applies a debugger action, a full run as the jump to the end it is. */
rs_status rs_app_debugger_apply(rs_app *a, const rs_action *act)
{
    rs_status st;
    if (full_run(a, act) && rs_app_state(a)->has_frame) {
        const rs_action end = {.kind = RS_ACT_RUN_TO_END, .x = -1, .y = -1, .index = -1};
        st = a->door->apply(a->core, &end);
        a->door->set_stop(a->core, RS_STOP_FRAME_END);
    } else {
        st = a->door->apply(a->core, act);
    }
    if (st == RS_OK)
        rs_app_compare_did(a, act); /* raystep compare: the right column too */
    return st;
}

/* Takes a finished job's frame (and a toggle's new reading), then makes the
 * move it was started for. A failed job's error is the core's, as a failed
 * action's is. */
rs_status rs_app_collect_job(rs_app *a)
{
    const rs_action act = a->job.act;
    const int rebuild = a->job.rebuild;
    rs_error e;
    a->dirty = 1;
    rs_redraw_reset(&a->redraw); /* perhaps a new stepper, where the old one was */
    rs_status st = rs_worker_collect(&a->job, a->core, &e);
    if (st != RS_OK)
        rs_app_message_error(a, &e);
    else if (rebuild)
        rs_app_compare_did(a, &act); /* the toggle, made on the right column too */
    else if ((st = rs_app_debugger_apply(a, &act)) != RS_OK)
        rs_app_message_error(a, &rs_app_state(a)->error);
    return st;
}

/* Starts the job act needs: on its own thread if `here` is 0 and the frame
 * is long, else done before returning. */
rs_status rs_app_start_job(rs_app *a, const rs_action *act, int here)
{
    rs_error e;
    a->view.eq_scroll = 0; /* the equations follow the loop again */
    rs_status st = rs_worker_start(&a->job, a->door, a->core, act, 0, here, &e);
    if (st != RS_OK)
        rs_app_message_error(a, &e);
    else if (!a->job.threaded)
        st = rs_app_collect_job(a);
    return st;
}

/* A key or a click while a render runs stops it, as it stops a full-speed
 * run, and does nothing else. */
void rs_app_stop_job(rs_app *a)
{
    rs_worker_cancel(&a->job);
    a->door->set_stop(a->core, RS_STOP_PAUSED);
    a->dirty = 1;
}
