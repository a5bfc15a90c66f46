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

/* Where stepper st is: the pixel of its last sub-step, and how many of
 * that pixel's sub-steps are done. */
app_place rs_app_place_of(const rs_stepper *st)
{
    app_place p = {-1, -1, 0};
    rs_stepper_current(st, &p.x, &p.y);
    if (p.x >= 0)
        p.within = st->pos - rs_stepper_pixel_begin(st, p.x, p.y);
    return p;
}

/* The same place in another stepper: the same pixel (if the new screen has
 * it) and as many of its sub-steps as it still has. */
void rs_app_go_to_place(rs_stepper *st, app_place p)
{
    if (p.x < 0 || p.x >= st->cam.d.Tx || p.y >= st->cam.d.Ty)
        return;
    long long steps = rs_stepper_pixel_steps(st, p.x, p.y);
    rs_stepper_seek(st, rs_stepper_pixel_begin(st, p.x, p.y) + (p.within < steps ? p.within : steps));
}

/* Reads the scene file again after a save. A scene that parses and builds a
 * camera replaces the one shown, at the same pixel and sub-step, with the
 * same reading, breakpoints, speed and view. One that does not leaves the
 * last good scene on screen and its error (file:line:col: message) in the
 * status bar until a later save is good. */
void rs_app_reload(rs_app *a)
{
    rs_scene ns;
    rs_error e;
    a->dirty = 1;
    rs_redraw_reset(&a->redraw); /* the same stepper, another scene in it */
    if (a->job.active)
        rs_app_stop_job(a); /* it reads the scene about to be replaced */
    rs_status st = rs_scene_load(&ns, a->o.scene, &e);
    if (st == RS_OK) {
        /* The old scene and debugger are kept aside until the new ones work. */
        const rs_scene old_scene = a->scene;
        const rs_debugger old = a->dbg;
        const app_place at = rs_app_place_of(&old.st);
        a->scene = ns;
        st = rs_debugger_init(&a->dbg, &a->scene, old.reading, old.formula, &e);
        if (st != RS_OK) {
            rs_scene_free(&a->scene);
            a->scene = old_scene;
            a->dbg = old;
        } else {
            rs_debugger *d = &a->dbg;
            d->settings = old.settings;
            d->running = old.running;
            rs_app_go_to_place(&d->st, at);
            rs_debugger old_dbg = old;
            rs_debugger_free(&old_dbg);
            rs_scene old_s = old_scene;
            rs_scene_free(&old_s);
            if (a->mark > d->st.total)
                a->mark = -1;
            rs_app_reloaded(a);
            a->generation++;
            return;
        }
    }
    if (!e.file[0])
        snprintf(e.file, sizeof e.file, "%s", a->o.scene);
    char line[1024], shown[560];
    rs_error_format_tr(&e, rs_tr, line, sizeof line);
    rs_utf8_escape(line, strlen(line), shown, sizeof shown);
    rs_app_message(a, APP_MSG_RELOAD, RS_TR(&a->view, "%s (the last good scene is shown)"), shown);
}
