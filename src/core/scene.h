/*
 * scene.h — core: a scene (the lecture's data plus objects and lights) and
 * its text format, documented in docs/scene-format.md.
 *
 * Layer: core (C11 + libm). Depends on camera.h, object.h, error.h.
 */
#ifndef RS_SCENE_H
#define RS_SCENE_H

#include <stddef.h>

#include "camera.h"
#include "error.h"
#include "object.h"

/* A point light. Unused by the flat lecture colours; kept for shading. */
typedef struct rs_light {
    vec3 position;
    rs_color color;
    int line; /* scene line, for messages */
} rs_light;

/* Where each camera statement stood, so camera errors can point at it. */
typedef struct rs_camera_lines {
    int observer, target, angle, screen, up; /* 0 if the statement was absent */
} rs_camera_lines;

/* A parsed scene. Owns its arrays; release with rs_scene_free. */
typedef struct rs_scene {
    char file[256];        /* name used in messages ("scenes/lecture.scene") */
    rs_camera_data camera; /* observer, target, angle, screen, up */
    rs_camera_lines lines;
    rs_color background;   /* colour where no object is hit; black by default */
    rs_object *objects;
    int nobjects;
    rs_light *lights;
    int nlights;
} rs_scene;

/* Parses `len` bytes of scene text (not necessarily NUL-terminated). `file` is
 * the name used in messages. On a malformed statement returns RS_ERR_PARSE with
 * e->file, e->line and e->col set; on success *s owns its arrays. On failure
 * *s holds nothing to free. */
rs_status rs_scene_parse(rs_scene *s, const char *text, size_t len, const char *file,
                         rs_error *e);

/* Reads and parses the file at path (RS_ERR_IO if it cannot be read). */
rs_status rs_scene_load(rs_scene *s, const char *path, rs_error *e);

/* Builds the camera of s for reading r; camera errors carry the scene's file
 * name and the line of the statement at fault. */
rs_status rs_scene_camera(const rs_scene *s, rs_reading r, rs_camera *c, rs_error *e);

void rs_scene_free(rs_scene *s);

#endif
