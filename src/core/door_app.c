/*
 * door_app.c — core: what the window asks of a core beyond stepping it
 * (door.h, "for the window"): the full-speed render of the frame, made on
 * the window's render thread and then adopted, so that a move to the end,
 * to a far pixel or into another reading costs one pixel's replay
 * (rs_stepper_seek_with); the stops and runs the window decides itself;
 * the positions of an exported range; and a pixel's numbers in this
 * precision for the side-by-side view.
 */
#include "door_app.h"

#include <stdlib.h>

#include "accuracy.h"
#include "door_core.h"
#include "range.h"
#include "render.h"

_Static_assert(RS_CORE_WARNINGS == RS_SCENE_WARNINGS, "door.h keeps the scene's count of warnings");

struct rs_core_job {
    const rs_scene *scene; /* the core's: nobody changes it while the job runs */
    rs_camera cam;         /* the core's camera (a copy: the window may step meanwhile) */
    rs_reading reading;
    rs_formula formula;
    int rebuild;           /* 1: a reading toggle; the job builds `fresh` first */
    int has_fresh;         /* fresh was built and not handed on */
    rs_status status;
    rs_error error;
    rs_stepper fresh;      /* rebuild: the new reading's stepper */
    rs_image image;        /* the frame */
};

int rs_door_app_job_wanted(const rs_core *c, const rs_action *a)
{
    const rs_debugger *d = &c->dbg;
    const rs_stepper *st = &d->st;
    switch (a->kind) {
    case RS_ACT_TOGGLE_SLIP:
    case RS_ACT_TOGGLE_STEPPING:
    case RS_ACT_TOGGLE_FORMULA: return 1;
    case RS_ACT_RUN_TO_END: return !d->frame && st->pos < st->total;
    case RS_ACT_RUN_TO_PIXEL:
        return !d->frame && a->x >= 0 && a->y >= 0 && a->x < st->cam.d.Tx && a->y < st->cam.d.Ty &&
               rs_stepper_pixel_end(st, a->x, a->y) > st->pos;
    default: return 0;
    }
}

long long rs_door_app_frame_samples(const rs_core *c)
{
    const int N = rs_fx_samples(&c->scene.effects);
    return (long long)c->dbg.st.cam.d.Tx * c->dbg.st.cam.d.Ty * N * N;
}

rs_status rs_door_app_job_new(rs_core *c, const rs_action *a, rs_core_job **out, rs_error *e)
{
    *out = NULL;
    rs_core_job *j = calloc(1, sizeof *j);
    if (!j)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for the render");
    j->scene = &c->scene;
    j->cam = c->dbg.st.cam;
    j->reading = c->dbg.reading;
    j->formula = c->dbg.formula;
    j->rebuild = a->kind == RS_ACT_TOGGLE_SLIP || a->kind == RS_ACT_TOGGLE_STEPPING ||
                 a->kind == RS_ACT_TOGGLE_FORMULA;
    if (j->rebuild) {
        const rs_status st = rs_debugger_reading_for(&c->dbg, a, &j->reading, &j->formula, e);
        if (st != RS_OK) {
            free(j);
            c->dbg.error = *e;
            rs_door_core_sync(c);
            return st;
        }
    }
    *out = j;
    return RS_OK;
}

/* The new reading's stepper if asked (its counting pass is the long part of
 * a toggle in a scene with effects), then the frame. */
void rs_door_app_job_run(rs_core_job *j, int threads, atomic_int *rows_done, const atomic_int *cancel)
{
    const rs_camera *cam = &j->cam;
    j->status = RS_OK;
    if (j->rebuild) {
        j->status = rs_stepper_init(&j->fresh, j->scene, j->reading, j->formula, &j->error);
        j->has_fresh = j->status == RS_OK;
        cam = &j->fresh.cam;
    }
    if (j->status == RS_OK && !(cancel && atomic_load(cancel))) {
        j->status = rs_image_init(&j->image, cam->d.Tx, cam->d.Ty, &j->error);
        if (j->status == RS_OK) {
            const rs_render_opts o = {threads, rows_done, cancel, 0};
            j->status = rs_render_with(j->scene, cam, j->formula, &j->image, NULL, &o);
            if (j->status != RS_OK)
                rs_error_set(&j->error, j->status, NULL, 0, 0, "out of memory for the render");
        }
    }
}

void rs_door_app_job_free(rs_core_job *j)
{
    if (!j)
        return;
    if (j->has_fresh)
        rs_stepper_free(&j->fresh);
    rs_image_free(&j->image);
    free(j);
}

rs_status rs_door_app_job_adopt(rs_core *c, rs_core_job *j, rs_error *e)
{
    const rs_status st = j->status;
    if (st != RS_OK) {
        *e = j->error;
        c->dbg.error = j->error;
        rs_door_app_job_free(j);
        rs_door_core_sync(c);
        return st;
    }
    rs_image_free(&c->frame);
    c->frame = j->image;
    j->image = (rs_image){0, 0, NULL};
    if (j->rebuild) {
        rs_debugger_adopt(&c->dbg, &j->fresh, &c->frame);
        j->has_fresh = 0; /* the debugger's now */
    } else {
        c->dbg.frame = &c->frame;
    }
    rs_door_app_job_free(j);
    rs_door_core_sync(c);
    return RS_OK;
}

void rs_door_app_set_stop(rs_core *c, rs_stop why)
{
    c->dbg.stop = why;
    rs_door_core_sync(c);
}

void rs_door_app_set_running(rs_core *c, int running)
{
    c->dbg.running = running;
    rs_door_core_sync(c);
}

rs_status rs_door_app_range(rs_core *c, long long from, long long to, int per_pixel, long long **pos,
                            long *n, rs_error *e)
{
    const rs_status st =
        rs_range_positions(&c->dbg.st, from, to, per_pixel ? RS_EVERY_PIXEL : RS_EVERY_SUB, pos, n, e);
    rs_door_core_sync(c);
    return st;
}

int rs_door_app_pixel_numbers(const rs_core *c, int x, int y, rs_pixel_numbers *out, char *err,
                              size_t errn)
{
    return rs_accuracy_pixel(&c->scene, &c->dbg.st.cam, (int)c->dbg.formula, x, y, out, err, errn);
}
