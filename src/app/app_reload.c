/*
 * app_reload.c — app: the live reload: a save of the scene file shows the
 * new scene at the same pixel and sub-step, with the same reading,
 * breakpoints and view; a scene that does not load leaves the last good one
 * on screen and says why.
 */
#include <stdio.h>
#include <string.h>

#include "app/app_internal.h"
#include "core/utf8.h"
#include "draw/layout.h"

/* Where core c is: the pixel of its last sub-step, and how many of that
 * pixel's sub-steps are done. */
app_place rs_app_place_of(const rs_door *door, const rs_core *c)
{
    const rs_core_state *s = door->state(c);
    app_place p = {s->progress.x, s->progress.y, 0, s->camera};
    if (p.x >= 0)
        p.within = s->pos - door->pixel_begin(c, p.x, p.y);
    return p;
}

/* The same place in another core: the same pixel (if the new screen has
 * it) and as many of its sub-steps as it still has. */
void rs_app_go_to_place(const rs_door *door, rs_core *c, app_place p)
{
    const rs_core_state *s = door->state(c);
    if (p.camera < RS_CAM_STEPS) { /* in the camera's construction: the same step */
        const rs_action step = {.kind = RS_ACT_CAMERA, .index = p.camera};
        door->apply(c, &step);
        return;
    }
    if (p.x < 0 || p.x >= s->Tx || p.y >= s->Ty)
        return;
    long long steps = door->pixel_steps(c, p.x, p.y);
    door->seek(c, door->pixel_begin(c, p.x, p.y) + (p.within < steps ? p.within : steps));
}

/* Reads the scene file again after a save. A scene that parses and builds a
 * camera replaces the one shown, at the same pixel and sub-step, with the
 * same reading, breakpoints, speed and view. One that does not leaves the
 * last good scene on screen and its error (file:line:col: message) in the
 * status bar until a later save is good. */
void rs_app_reload(rs_app *a)
{
    rs_error e;
    a->dirty = 1;
    rs_redraw_reset(&a->redraw); /* another scene where the old one was */
    if (a->job.active)
        rs_app_stop_job(a); /* it reads the scene about to be replaced */
    rs_cost_view_cancel(&a->cost); /* as does the cost map's count */
    /* The old core is kept until the new one works. */
    const rs_core_state *old = rs_app_state(a);
    const rs_core_source src = {.path = a->o.scene};
    rs_core *c = a->door->open(&src, old->reading, old->formula, NULL, &e);
    if (c) {
        const rs_core_state *s = a->door->state(c);
        *s->settings = *old->settings;
        a->door->set_running(c, old->running);
        rs_app_go_to_place(a->door, c, rs_app_place_of(a->door, a->core));
        a->door->close(a->core);
        a->core = c;
        rs_app_use_core(a);
        if (a->mark > s->total)
            a->mark = -1;
        rs_app_reloaded(a);
        a->generation++;
        return;
    }
    if (!e.file[0])
        snprintf(e.file, sizeof e.file, "%s", a->o.scene);
    char line[1024], shown[560];
    rs_error_format_tr(&e, rs_tr, line, sizeof line);
    rs_utf8_escape(line, strlen(line), shown, sizeof shown);
    rs_app_message(a, APP_MSG_RELOAD, RS_TR(&a->view, "%s (the last good scene is shown)"), shown);
}
