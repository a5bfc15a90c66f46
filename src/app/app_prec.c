/*
 * app_prec.c — app: Shift+P, the scene in another precision under the same
 * window: a core of that precision is opened on the same scene file and
 * reading, given the same settings (speed, breakpoints) and place (pixel
 * and sub-step), and the old core is closed; the view, the mark and the
 * rest of the window stay as they were.
 */
#include <stdio.h>

#include "app/app_internal.h"
#include "draw/layout.h"

/* Shift+P: the next precision, or the one named (precision:quad). A scene
 * that no longer loads leaves the old core on screen and says why. */
rs_status rs_app_apply_precision(rs_app *a, const rs_input *in)
{
    const int here = a->door->precision;
    const int to = in->index >= 0 && in->index < RS_PREC_COUNT ? in->index : (here + 1) % RS_PREC_COUNT;
    const rs_door *door = rs_door_of(to);
    if (!door) {
        rs_app_message(a, APP_MSG_ERROR, "%s", RS_TR(&a->view, "this program holds one precision only"));
        return RS_ERR_USAGE;
    }
    if (to == here)
        return RS_OK;
    rs_worker_cancel(&a->job); /* it renders the old core's frame */
    rs_cost_view_cancel(&a->cost); /* and this counts it */
    const rs_core_state *old = rs_app_state(a);
    const rs_core_source src = {.path = a->o.scene};
    rs_error e;
    rs_core *c = door->open(&src, old->reading, old->formula, NULL, &e);
    if (!c) {
        char line[640];
        rs_error_format_tr(&e, rs_tr, line, sizeof line);
        rs_app_message(a, APP_MSG_ERROR, "%s", line);
        return RS_OK;
    }
    *door->state(c)->settings = *old->settings;
    rs_app_go_to_place(door, c, rs_app_place_of(a->door, a->core));
    a->door->close(a->core);
    a->door = door;
    a->core = c;
    rs_app_use_core(a);
    if (a->mark > rs_app_state(a)->total)
        a->mark = -1;
    /* the error views were made in the old precision */
    rs_accuracy_view_free(&a->acc);
    rs_redraw_reset(&a->redraw);
    a->dirty = 1;
    return RS_OK;
}
