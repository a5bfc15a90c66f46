/*
 * door_render.c — core: this precision's door for the commands that render
 * whole frames or export steps (door.h, "for render, bench and export"): a
 * shot, a scene read for the full-speed render with its camera and its
 * frame; the positions of an export's marks and ranges on a core; what a
 * frame cost (cost.h), of a shot and of a core.
 */
#include "door_render.h"

#include <stdlib.h>

#include "accel.h"
#include "cost.h"
#include "door_core.h"
#include "range.h"
#include "render.h"
#include "scene.h"

struct rs_shot {
    rs_scene scene;
    rs_camera cam;
    rs_image im;   /* px NULL until shot_frame */
    rs_shot_info info;
};

rs_shot *rs_door_render_shot_open(const rs_core_source *src, rs_error *e)
{
    rs_shot *s = calloc(1, sizeof *s);
    if (!s) {
        rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for a core");
        return NULL;
    }
    if (rs_door_scene_read(&s->scene, src, e) != RS_OK) {
        free(s);
        return NULL;
    }
    const rs_scene *sc = &s->scene;
    rs_shot_info *i = &s->info;
    i->file = sc->file;
    i->nobjects = sc->nobjects;
    i->nwarnings = sc->nwarnings;
    i->nkept = sc->nwarnings < RS_SCENE_WARNINGS ? sc->nwarnings : RS_SCENE_WARNINGS;
    i->bvh_nodes = sc->accel ? sc->accel->nnodes : 0;
    /* Only there does every primary ray ask every sphere (docs/performance.md). */
    i->lecture_spheres = sc->accel && sc->accel->nnodes == 0 && rs_effects_flat(&sc->effects)
                             ? sc->accel->nsph
                             : 0;
    return s;
}

void rs_door_render_shot_close(rs_shot *s)
{
    if (!s)
        return;
    rs_image_free(&s->im);
    rs_scene_free(&s->scene);
    free(s);
}

const rs_shot_info *rs_door_render_shot_info(const rs_shot *s) { return &s->info; }

void rs_door_render_shot_warning(const rs_shot *s, int i, rs_error *w) { *w = s->scene.warnings[i].e; }

rs_status rs_door_render_shot_camera(rs_shot *s, rs_reading r, int Tx, int Ty, rs_error *e)
{
    if (Tx > 0) {
        s->scene.camera.Tx = Tx;
        s->scene.camera.Ty = Ty;
    }
    const rs_status st = rs_scene_camera(&s->scene, r, &s->cam, e);
    if (st == RS_OK) {
        s->info.Tx = s->cam.d.Tx;
        s->info.Ty = s->cam.d.Ty;
    }
    return st;
}

rs_status rs_door_render_shot_frame(rs_shot *s, rs_error *e)
{
    rs_image_free(&s->im);
    s->info.px = NULL;
    const rs_status st = rs_image_init(&s->im, s->cam.d.Tx, s->cam.d.Ty, e);
    if (st == RS_OK)
        s->info.px = s->im.px;
    return st;
}

rs_status rs_door_render_shot_render(rs_shot *s, rs_formula f, int threads, rs_ray_counts *counts)
{
    const rs_render_opts o = {threads, NULL, NULL, 0};
    return rs_render_with(&s->scene, &s->cam, f, &s->im, counts, &o);
}

rs_status rs_door_render_mark_pos(rs_core *c, const rs_mark *m, long long *pos, rs_error *e)
{
    const rs_status st = rs_mark_pos(&c->dbg.st, m, pos, e);
    rs_door_core_sync(c);
    return st;
}

rs_status rs_door_render_range_positions(rs_core *c, long long from, long long to, rs_every every,
                                         long long **out, long *n, rs_error *e)
{
    const rs_status st = rs_range_positions(&c->dbg.st, from, to, every, out, n, e);
    rs_door_core_sync(c);
    return st;
}

rs_status rs_door_render_shot_cost(const rs_shot *s, rs_formula f, rs_cost_map *m, rs_error *e)
{
    if (rs_cost_frame(&s->scene, &s->cam, f, m) != RS_OK)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for the cost map");
    return RS_OK;
}

rs_status rs_door_render_core_cost(const rs_core *c, rs_cost_map *m, rs_error *e)
{
    if (rs_cost_frame(c->dbg.st.scene, &c->dbg.st.cam, c->dbg.st.formula, m) != RS_OK)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for the cost map");
    return RS_OK;
}

/* What the window's count reads of a core, taken on the window's thread:
 * a copy of the camera and the formula (the window may step, or adopt a
 * new reading's stepper, while it counts) and the scene, which nobody
 * changes until the job is freed (the window frees it before a reload). */
struct rs_cost_job {
    const rs_scene *scene;
    rs_camera cam;
    rs_formula formula;
};

rs_cost_job *rs_door_render_cost_job_new(const rs_core *c)
{
    rs_cost_job *j = malloc(sizeof *j);
    if (j) {
        j->scene = c->dbg.st.scene;
        j->cam = c->dbg.st.cam;
        j->formula = c->dbg.st.formula;
    }
    return j;
}

rs_status rs_door_render_cost_job_run(const rs_cost_job *j, const rs_cost_opts *o, rs_cost_map *m,
                                      rs_error *e)
{
    const rs_status st = rs_cost_frame_with(j->scene, &j->cam, j->formula, m, o);
    if (st == RS_ERR_NOMEM)
        return rs_error_set(e, st, NULL, 0, 0, "out of memory for the cost map");
    if (st != RS_OK)
        return rs_error_set(e, st, NULL, 0, 0, "the cost map's count was stopped");
    return RS_OK;
}

void rs_door_render_cost_job_free(rs_cost_job *j) { free(j); }
