/*
 * app_export.c — app: the window's exports: Ctrl+M marks a step, Ctrl+S
 * writes the frame shown, Ctrl+Shift+S the steps from the mark to here; the
 * status bar says what was written, or why not.
 */
#include <stdio.h>

#include "app/app_internal.h"
#include "app/save.h"
#include "draw/layout.h"

/* The window's export settings, for the frame as shown now. */
static rs_save save_of(rs_app *a)
{
    int lw, lh;
    double scale;
    rs_window_size(&a->win, &lw, &lh, &scale);
    rs_save s = {a->o.scene, a->o.export_dir, a->o.export_format, a->door, a->core, &a->view, lw, lh,
                 scale > 0 ? scale : 1};
    return s;
}

/* Ctrl+M, Ctrl+S, Ctrl+Shift+S: mark, export the frame, export the range.
 * The status bar says what was written, or why not. */
rs_status rs_app_apply_export(rs_app *a, const rs_input *in)
{
    const rs_view *v = &a->view;
    rs_save s = save_of(a);
    rs_status st = RS_OK;
    char outcome[sizeof a->msg.text];
    switch (in->id) {
    case RS_CMD_MARK:
        a->mark = a->mark == rs_app_state(a)->pos ? -1 : rs_app_state(a)->pos;
        snprintf(outcome, sizeof outcome, "%s",
                 a->mark < 0 ? RS_TR(v, "mark removed")
                             : RS_TR(v, "marked: Ctrl+Shift+S exports from here to where you stop"));
        break;
    case RS_CMD_EXPORT_FRAME:
        st = rs_save_frame(&s, outcome, sizeof outcome);
        break;
    default:
        if (a->mark < 0) {
            snprintf(outcome, sizeof outcome, "%s", RS_TR(v, "no mark: Ctrl+M marks where the range starts"));
            st = RS_ERR_USAGE;
        } else {
            st = rs_save_range(&s, a->mark, rs_app_state(a)->pos, outcome, sizeof outcome);
        }
        break;
    }
    /* a failure is shown as the failure it is, and reported by --actions */
    rs_app_message(a, st == RS_OK ? APP_MSG_EXPORT : APP_MSG_ERROR, "%s", outcome);
    return st;
}
