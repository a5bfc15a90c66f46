/*
 * scene_camera.c — core: a scene's camera, with errors that point at the
 * scene statement at fault.
 */
#include "scene.h"

#include <stdio.h>

rs_status rs_scene_camera(const rs_scene *s, rs_reading r, rs_camera *c, rs_error *e)
{
    rs_camera_field field = RS_FIELD_NONE;
    rs_status st = rs_camera_check(&s->camera, &field, e);
    if (st == RS_OK)
        return rs_camera_build(c, &s->camera, r, e);
    if (e) {
        const int lines[] = {0, s->lines.observer, s->lines.target, s->lines.angle,
                             s->lines.screen, s->lines.up};
        /* The message (and its arguments) stays; the place becomes the statement's. */
        snprintf(e->file, sizeof e->file, "%s", s->file);
        e->line = lines[field];
        e->col = 0;
    }
    return st;
}
