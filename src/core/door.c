/*
 * door.c — core: this precision's door (door.h), a scene and its debugger
 * behind an opaque handle, with the state a host reads kept current after
 * every call.
 */
#include "door.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "door_app.h"
#include "door_check.h"
#include "door_compare.h"
#include "door_core.h"
#include "door_lesson.h"
#include "door_render.h"
#include "door_trace.h"
#include "msg.h"
#include "snap_fill.h"

/* Copies what a host reads of the debugger and its stepper into the state. */
static void sync(rs_core *c)
{
    const rs_debugger *d = &c->dbg;
    rs_core_state *s = &c->state;
    s->file = c->scene.file;
    s->Tx = d->st.cam.d.Tx;
    s->Ty = d->st.cam.d.Ty;
    s->nobjects = c->scene.nobjects;
    s->nlights = c->scene.nlights;
    s->nwarnings = c->scene.nwarnings;
    s->reading = d->reading;
    s->formula = d->formula;
    s->running = d->running;
    s->stop = d->stop;
    s->stop_object = d->stop_object;
    s->events = d->events;
    s->error = d->error;
    s->has_frame = d->frame != NULL;
    s->settings = &c->dbg.settings;
    if (d->st.pos > 0) /* a host's seek or range left the camera's steps */
        c->dbg.camera = RS_CAM_STEPS;
    s->camera = d->camera;
    s->pos = d->st.pos;
    s->total = d->st.total;
    s->progress = rs_stepper_progress(&d->st);
}

void rs_door_core_sync(rs_core *c) { sync(c); }

rs_status rs_door_scene_read(rs_scene *s, const rs_core_source *src, rs_error *e)
{
    return src->path ? rs_scene_load(s, src->path, e)
                     : rs_scene_parse(s, src->text, src->len, src->file, e);
}

rs_core *rs_door_core_load(const rs_core_source *src, rs_error *e)
{
    rs_core *c = calloc(1, sizeof *c);
    if (!c) {
        rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for a core");
        return NULL;
    }
    if (rs_door_scene_read(&c->scene, src, e) != RS_OK) {
        free(c);
        return NULL;
    }
    /* the scene's part of the state; the debugger's comes with build */
    rs_core_state *s = &c->state;
    s->file = c->scene.file;
    s->Tx = c->scene.camera.Tx;
    s->Ty = c->scene.camera.Ty;
    s->nobjects = c->scene.nobjects;
    s->nlights = c->scene.nlights;
    s->nwarnings = c->scene.nwarnings;
    s->stop_object = -1;
    s->settings = &c->dbg.settings;
    return c;
}

static rs_core *open_core(const rs_core_source *src, rs_reading r, rs_formula f,
                          const rs_cancel *cancel, rs_error *e)
{
    rs_core *c = rs_door_core_load(src, e);
    if (!c)
        return NULL;
    if (rs_debugger_init_cancel(&c->dbg, &c->scene, r, f, cancel, e) != RS_OK) {
        rs_scene_free(&c->scene);
        free(c);
        return NULL;
    }
    sync(c);
    return c;
}

static void close_core(rs_core *c)
{
    if (!c)
        return;
    rs_debugger_free(&c->dbg);
    rs_image_free(&c->frame);
    rs_scene_free(&c->scene);
    free(c);
}

static const rs_core_state *state(const rs_core *c) { return &c->state; }

static void warning(const rs_core *c, int i, rs_error *w) { *w = c->scene.warnings[i].e; }

static rs_status apply(rs_core *c, const rs_action *a)
{
    const rs_status st = rs_debugger_apply(&c->dbg, a);
    sync(c);
    return st;
}

static int tick(rs_core *c, double seconds)
{
    const int r = rs_debugger_tick(&c->dbg, seconds);
    sync(c);
    return r;
}

static long long run(rs_core *c, long long n)
{
    const long long r = rs_debugger_run(&c->dbg, n);
    sync(c);
    return r;
}

static int armed(const rs_core *c) { return rs_debugger_armed(&c->dbg); }

static int breaks_at(const rs_core *c, int x, int y) { return rs_debugger_breaks_at(&c->dbg, x, y); }

static rs_status reading_for(const rs_core *c, const rs_action *a, rs_reading *r, rs_formula *f,
                             rs_error *e)
{
    return rs_debugger_reading_for(&c->dbg, a, r, f, e);
}

static void seek(rs_core *c, long long pos)
{
    rs_stepper_seek(&c->dbg.st, pos);
    c->dbg.camera = RS_CAM_STEPS;
    sync(c);
}

static long long pixel_begin(const rs_core *c, int x, int y)
{
    return rs_stepper_pixel_begin(&c->dbg.st, x, y);
}

static long long pixel_end(const rs_core *c, int x, int y)
{
    return rs_stepper_pixel_end(&c->dbg.st, x, y);
}

static long long pixel_steps(const rs_core *c, int x, int y)
{
    return rs_stepper_pixel_steps(&c->dbg.st, x, y);
}

static long long pixel_at(const rs_core *c, long long pos)
{
    return rs_stepper_pixel_at(&c->dbg.st, pos);
}

static rs_status fill(rs_snap *o, const void *core, rs_error *e)
{
    const rs_core *c = core;
    const rs_status st = rs_snap_fill(o, &c->dbg.st, e);
    o->camera = c->dbg.camera;
    return st;
}

/* ---- for lessons ---- */
static rs_status lesson_effects(rs_core *c, const char *text, size_t len, const double *ambient,
                                rs_reading r, rs_formula f, const rs_cancel *cancel, rs_error *e)
{
    const rs_status st = rs_door_lesson_effects(&c->scene, &c->dbg, text, len, ambient, r, f, cancel, e);
    sync(c);
    return st;
}

static int lesson_quantity(const rs_core *c, const char *name, rs_quantity *q, rs_tr_in_fn tr,
                           int lang, char *why, size_t n)
{
    char base[16]; /* "DXTF" of "DXTF.x" */
    snprintf(base, sizeof base, "%.*s", (int)strcspn(name, ".["), name);
    const int built = rs_cam_step_parse(base); /* the camera's step that builds it, or −1 */
    if (built > c->dbg.camera) {
        snprintf(why, n, tr(lang, N_("%s is not built yet: the camera's construction is at %s")), base,
                 rs_cam_step_name(c->dbg.camera));
        return 0;
    }
    return rs_door_lesson_quantity(&c->dbg.st, name, q, tr, lang, why, n);
}

const rs_door rs_door_this = {
    .precision = (rs_precision)RS_REAL_PREC,
    .name = RS_REAL_NAME,
    .open = open_core,
    .close = close_core,
    .state = state,
    .warning = warning,
    .apply = apply,
    .tick = tick,
    .run = run,
    .armed = armed,
    .breaks_at = breaks_at,
    .reading_for = reading_for,
    .seek = seek,
    .pixel_begin = pixel_begin,
    .pixel_end = pixel_end,
    .pixel_steps = pixel_steps,
    .pixel_at = pixel_at,
    .fill = fill,
    /* ---- for lessons ---- */
    .eps = (double)RS_REAL_EPS,
    .effects = lesson_effects,
    .quantity = lesson_quantity,
    /* ---- for the window ---- */
    .job_wanted = rs_door_app_job_wanted,
    .frame_samples = rs_door_app_frame_samples,
    .job_new = rs_door_app_job_new,
    .job_run = rs_door_app_job_run,
    .job_adopt = rs_door_app_job_adopt,
    .job_free = rs_door_app_job_free,
    .set_stop = rs_door_app_set_stop,
    .set_running = rs_door_app_set_running,
    .range = rs_door_app_range,
    .pixel_numbers = rs_door_app_pixel_numbers,
    /* ---- for render, bench and export ---- */
    .shot_open = rs_door_render_shot_open,
    .shot_close = rs_door_render_shot_close,
    .shot_info = rs_door_render_shot_info,
    .shot_warning = rs_door_render_shot_warning,
    .shot_camera = rs_door_render_shot_camera,
    .shot_frame = rs_door_render_shot_frame,
    .shot_render = rs_door_render_shot_render,
    .mark_pos = rs_door_render_mark_pos,
    .range_positions = rs_door_render_range_positions,
    /* ---- for trace and check ---- */
    .load = rs_door_core_load,
    .build = rs_door_trace_build,
    .trace_pixel = rs_door_trace_pixel,
    .trace_free = rs_door_trace_free,
    .num_format = rs_door_trace_num,
    .check_scene = rs_door_check_scene,
    .check_new = rs_door_check_new,
    .check_take = rs_door_check_take,
    .check_follow = rs_door_check_follow,
    .check_result = rs_door_check_result,
    .check_free = rs_door_check_free,
    /* ---- what a frame cost ---- */
    .shot_cost = rs_door_render_shot_cost,
    .cost = rs_door_render_core_cost,
    .cost_job_new = rs_door_render_cost_job_new,
    .cost_job_run = rs_door_render_cost_job_run,
    .cost_job_free = rs_door_render_cost_job_free,
    /* ---- for compare ---- */
    .frame_pixels = rs_door_compare_frame,
};

/* Before main: the program finds this precision's door in rs_doors. The
 * Makefile renames rs_door_this per precision, not this reference's slot. */
__attribute__((constructor)) static void enrol(void) { rs_doors[RS_REAL_PREC] = &rs_door_this; }
