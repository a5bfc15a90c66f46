/*
 * door_lesson.c — core: a lesson's effects{} on the scene of a core, in
 * this precision (door->effects, door.h).
 */
#include "door_lesson.h"

/* The effects are parsed onto a copy, so words that are not effects leave
 * the scene as it was; the debugger is rebuilt beside the old one, which
 * stays if the rebuild fails (the time limit's cancel, no memory). The
 * pixels' lists of sub-steps change with the effects: the frame starts
 * again from its first sub-step, as with a new scene. */
rs_status rs_door_lesson_effects(rs_scene *s, rs_debugger *d, const char *text, size_t len,
                                 const double *ambient, rs_reading r, rs_formula f,
                                 const rs_cancel *cancel, rs_error *e)
{
    rs_effects fx = s->effects;
    if (ambient)
        fx.ambient = (real)*ambient;
    rs_status st = rs_effects_parse(&fx, text, len, "effects", e);
    if (st != RS_OK)
        return st;
    const rs_effects was = s->effects;
    rs_debugger old = *d;
    s->effects = fx;
    st = rs_debugger_init_cancel(d, s, r, f, cancel, e);
    if (st != RS_OK) {
        s->effects = was;
        *d = old;
        return st;
    }
    rs_debugger_free(&old);
    return RS_OK;
}
