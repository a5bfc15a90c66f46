/*
 * app_reading.c — app: W, the lecture exactly as printed and back. The
 * printed text is four switches and a stepping (keys 1–4 and S); in front of
 * a class one key reaches it (rs_reading_as_written) from whatever reading
 * is in force, and the same key brings that reading back.
 */
#include "app/app_internal.h"

static int same_reading(rs_reading a, rs_reading b)
{
    return a.errata == b.errata && a.stepping == b.stepping;
}

/* Moves the core to reading `to` as keys 1–4 and S would, each toggle a
 * rebuild that keeps the pixel and sub-step (the debugger's rebuild); the
 * stepping key is pressed until the stepping is `to`'s, whatever its cycle.
 * The formula (Q) is left as it is: the notes print none. */
static rs_status go_to(rs_app *a, rs_reading to)
{
    for (int i = 0; i < 4; i++)
        if ((rs_app_state(a)->reading.errata ^ to.errata) & (1u << i)) {
            const rs_action t = {.kind = RS_ACT_TOGGLE_SLIP, .x = -1, .y = -1, .index = i};
            if (a->door->apply(a->core, &t) != RS_OK)
                return RS_ERR_USAGE;
        }
    const rs_action s = {.kind = RS_ACT_TOGGLE_STEPPING, .x = -1, .y = -1, .index = -1};
    for (int i = 0; i < 3 && rs_app_state(a)->reading.stepping != to.stepping; i++)
        if (a->door->apply(a->core, &s) != RS_OK)
            return RS_ERR_USAGE;
    return RS_OK;
}

rs_status rs_app_apply_as_written(rs_app *a, const rs_input *in)
{
    (void)in;
    const rs_reading now = rs_app_state(a)->reading, printed = rs_reading_as_written();
    rs_reading to = printed;
    if (same_reading(now, printed)) {
        /* back to the reading W left, or, if the window opened as written, the fixed one */
        to = a->reading_back_set ? a->reading_back : rs_reading_fixed();
        a->reading_back_set = 0;
    } else {
        a->reading_back = now;
        a->reading_back_set = 1;
    }
    if (a->job.active)
        rs_worker_cancel(&a->job); /* it renders the reading being left */
    rs_cost_view_cancel(&a->cost); /* and this counts it */
    a->view.eq_scroll = 0; /* the equations follow the loop again */
    a->dirty = 1;
    rs_redraw_reset(&a->redraw); /* a new stepper where the old one was */
    const rs_status st = go_to(a, to);
    if (st != RS_OK)
        rs_app_message_error(a, &rs_app_state(a)->error);
    return st;
}
