/*
 * app_student.c — app: a student's divergences in the window (`raystep
 * check --debug`): the data the check hands over, and D, the next pixel
 * where the student's numbers differ.
 *
 * The numbers were all computed before the window opened, in the check's
 * contained child (src/front/check_run.c); the window only reads them.
 */
#include <stdio.h>

#include "app/app_internal.h"
#include "draw/layout.h"
#include "draw/student.h"

static const rs_student_view *handed;

void rs_app_set_student(const struct rs_student_view *s) { handed = s; }

const struct rs_student_view *rs_app_student(void) { return handed; }

rs_status rs_app_next_divergence(rs_app *a, const rs_input *in)
{
    (void)in;
    const rs_view *v = &a->view;
    const rs_progress p = rs_app_state(a)->progress;
    int rank = 0;
    const rs_student_div *d = rs_student_next(v->student, p.x, p.y, &rank);
    if (!d) {
        rs_app_message(a, APP_MSG_BREAKPOINT, "%s",
                       v->student ? RS_TR(v, "no pixel differs")
                                 : RS_TR(v, "no student's numbers (raystep check --debug)"));
        return RS_OK;
    }
    const rs_action run = {.kind = RS_ACT_RUN_TO_PIXEL, .x = d->x, .y = d->y};
    const rs_status st = rs_app_apply(a, &run);
    if (st == RS_OK)
        rs_app_message(a, APP_MSG_BREAKPOINT, RS_TR(v, "difference %d of %d: pixel (%d, %d)"), rank,
                       rs_student_pixels(v->student), d->x, d->y);
    return st;
}
