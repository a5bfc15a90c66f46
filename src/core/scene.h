/*
 * scene.h — core: a scene (the lecture's data plus objects and lights) and
 * its text format, documented in docs/scene-format.md.
 */
#ifndef RS_SCENE_H
#define RS_SCENE_H

#include <stddef.h>

#include "camera.h"
#include "error.h"
#include "object.h"

/* A point light. Unused by the flat lecture colour; it does not fade with
 * distance (as in POV-Ray by default). */
typedef struct rs_light {
    vec3 position;
    rs_color color;
    int line; /* scene line, for messages */
} rs_light;

/* Where each camera statement stood, so camera errors can point at it. */
typedef struct rs_camera_lines {
    int observer, target, angle, screen, up; /* 0 if the statement was absent */
} rs_camera_lines;

typedef struct rs_effects {
    unsigned on;          /* RS_FX_* bits */
    int reflection_depth; /* reflection rays a path may hold (with RS_FX_REFLECTION) */
    int refraction_depth; /* refraction rays a path may hold (with RS_FX_REFRACTION) */
    int antialias;        /* N: N×N rays per pixel; 1 without `antialias` */
    real ambient;         /* ambient factor K, 0.1 unless `ambient` says otherwise */
} rs_effects;


/* 1 if the scene asks for nothing but the lecture's flat colour, one ray a pixel. */
static inline int rs_effects_flat(const rs_effects *fx)
{
    return fx->on == 0 && fx->antialias <= 1; /* 0: a scene built in code, not parsed */
}

/* 1 if some effect lights surfaces (lambert or phong). */
static inline int rs_effects_lit(const rs_effects *fx)
{
    return (fx->on & (RS_FX_LAMBERT | RS_FX_PHONG)) != 0;
}

/* A warning the parser gives while it goes on: file:line:col: warning: msg.
 * It is an rs_error, so that it can be shown in any language. */
typedef struct rs_warning {
    rs_error e;
} rs_warning;
#define RS_SCENE_WARNINGS 8 /* kept; more are counted in nwarnings only */

struct rs_accel;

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
    rs_effects effects;
    int nwarnings;                          /* warnings given (may exceed the kept ones) */
    rs_warning warnings[RS_SCENE_WARNINGS]; /* the first ones */
    struct rs_accel *accel; /* the objects laid out for the full-speed render (accel.h),
                               built by the parser; NULL in a scene made by hand, which
                               the render then lays out for itself each frame */
} rs_scene;

/* Parses `len` bytes of scene text (not necessarily NUL-terminated). `file` is
 * the name used in messages. On a malformed statement returns RS_ERR_PARSE with
 * e->file, e->line and e->col set; on success *s owns its arrays. On failure
 * *s holds nothing to free. */
rs_status rs_scene_parse(rs_scene *s, const char *text, size_t len, const char *file,
                         rs_error *e);

/* Reads one `effects` statement, "effects phong shadows ...", by the scene
 * file's rules, into fx (its ambient is kept): for a host that chooses the
 * effects of a scene already loaded, as a lesson does. On RS_ERR_PARSE, e
 * holds the message, at line 1 of `file`; fx is unchanged. */
rs_status rs_effects_parse(rs_effects *fx, const char *text, size_t len, const char *file,
                           rs_error *e);

/* Writes warning i of s as "file:line:col: warning: msg" into buf, in English. */
void rs_scene_warning_format(const rs_scene *s, int i, char *buf, size_t n);

/* Largest scene file rs_scene_load reads: far above any scene written by
 * hand or by a script, far below what would strain memory. */
#define RS_SCENE_MAX_BYTES (16 << 20)

/* Reads and parses the file at path (RS_ERR_IO if it cannot be read,
 * RS_ERR_PARSE if it is larger than RS_SCENE_MAX_BYTES). */
rs_status rs_scene_load(rs_scene *s, const char *path, rs_error *e);

/* Builds the camera of s for reading r; camera errors carry the scene's file
 * name and the line of the statement at fault. */
rs_status rs_scene_camera(const rs_scene *s, rs_reading r, rs_camera *c, rs_error *e);

void rs_scene_free(rs_scene *s);

#endif
