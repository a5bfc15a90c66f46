/*
 * door_compare.c — core: a core's whole frame as `raystep compare` and the
 * window's difference map read it (door.h, frame_pixels), in this
 * precision: the colours of the full-speed render, and each pixel's ray,
 * nearest object and hit point as the accuracy samples take them.
 */
#include "door_compare.h"

#include <string.h>

#include "door_core.h"
#include "render.h"

/* x as hi + lo, both long double, exactly (precision.h's rs_sample). */
static void split(real x, long double out[2])
{
    out[0] = (long double)x;
    out[1] = (long double)(x - (real)out[0]);
}

/* The same walk (rs_walk) and the same nearest-hit search as the
 * full-speed render, through the core's own camera, so that the objects
 * and points are those the picture is made of. */
static void samples(const rs_core *c, rs_sample *out)
{
    const rs_camera *cam = &c->dbg.st.cam;
    rs_walk w;
    for (rs_walk_begin(&w, cam); w.y < cam->d.Ty; rs_walk_next(&w)) {
        rs_hit hit;
        rs_sample *o = &out[(size_t)w.y * (size_t)cam->d.Tx + (size_t)w.x];
        o->object = rs_scene_nearest(&c->scene, cam->d.Po, w.V, RS_S_EYE, c->dbg.formula, &hit);
        const vec3 X = o->object >= 0 ? hit.point : v3(0, 0, 0);
        split(w.V.x, o->V[0]);
        split(w.V.y, o->V[1]);
        split(w.V.z, o->V[2]);
        split(X.x, o->X[0]);
        split(X.y, o->X[1]);
        split(X.z, o->X[2]);
    }
}

rs_status rs_door_compare_frame(const rs_core *c, int threads, uint32_t *px, rs_sample *smp,
                                rs_error *e)
{
    const rs_camera *cam = &c->dbg.st.cam;
    if (px) {
        rs_image im;
        if (rs_image_init(&im, cam->d.Tx, cam->d.Ty, e) != RS_OK)
            return RS_ERR_NOMEM;
        const rs_render_opts o = {threads, NULL, NULL, 0};
        const rs_status st = rs_render_with(&c->scene, cam, c->dbg.formula, &im, NULL, &o);
        if (st != RS_OK) {
            rs_image_free(&im);
            return rs_error_set(e, st, NULL, 0, 0, "out of memory for the effects of %s", c->scene.file);
        }
        memcpy(px, im.px, (size_t)cam->d.Tx * (size_t)cam->d.Ty * sizeof *px);
        rs_image_free(&im);
    }
    if (smp)
        samples(c, smp);
    return RS_OK;
}
