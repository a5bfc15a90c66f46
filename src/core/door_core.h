/*
 * door_core.h — core: what a core is (door.h keeps it opaque), for the
 * per-precision files that implement the door's functions.
 */
#ifndef RS_DOOR_CORE_H
#define RS_DOOR_CORE_H

#include "debugger.h"
#include "door.h"
#include "image.h"
#include "scene.h"

struct rs_core {
    rs_scene scene;
    rs_debugger dbg;
    rs_core_state state;
    rs_image frame; /* the last full-speed render adopted (door_app.c): dbg.frame while its reading is in force */
};

/* Copies what a host reads of the debugger and its stepper into c->state:
 * every function of the door that changes c calls it last. */
void rs_door_core_sync(rs_core *c);

/* Reads the scene src names into s (rs_scene_load or rs_scene_parse). */
rs_status rs_door_scene_read(rs_scene *s, const rs_core_source *src, rs_error *e);

/* A core holding src's scene and no debugger yet (the door's load): the
 * scene's part of its state set; NULL with e set on failure. */
rs_core *rs_door_core_load(const rs_core_source *src, rs_error *e);

#endif
