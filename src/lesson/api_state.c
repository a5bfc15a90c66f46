/*
 * api_state.c — lesson: state "step.raystep", a lesson that starts from a
 * step someone handed over (docs/share.md): its scene, reading, precision,
 * position, breakpoints and view, as `raystep open` opens them.
 *
 * The state is a file beside the lesson (a relative path ending in
 * .raystep, never out of the lesson's folder) or a state's line written in
 * the lesson, whose scene is then relative to the lesson's folder. Unlike
 * the window, a lesson refuses a scene that has changed since the state
 * was made: its expectations are about the scene the state was made on.
 * Whatever is wrong is a Lua error with the lesson's FILE:LINE and the
 * state's field and position, so `lesson --check` refuses it.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/state.h"
#include "draw/state_view.h"
#include "lesson/api_internal.h"

/* The lesson's folder, with its '/', into b. */
static void lesson_dir(const rs_lesson *l, char *b, size_t n) { rs_state_dir_of(l->path, b, n); }

/* The error of e (a state's or a file's) as the lesson says it: "state: ...". */
static int refuse(lua_State *L, rs_lesson *l, const rs_error *e)
{
    char m[1200];
    rs_api_core_text(l, e, 1, m, sizeof m);
    return luaL_error(L, tr(L, N_("state: %s")), m);
}

static int l_state(lua_State *L)
{
    rs_lesson *l = self(L);
    static _Thread_local rs_state s; /* 5 kB, off the Lua C stack */
    size_t len;
    const char *arg = luaL_checklstring(L, 1, &len);
    char dir[600], path[1200], scene[2400];
    rs_error e;
    lesson_dir(l, dir, sizeof dir);
    const int line = strncmp(arg, "raystep=", 8) == 0;
    if (line) {
        if (rs_state_parse(&s, arg, len, NULL, &e) != RS_OK)
            return refuse(L, l, &e);
    } else {
        rs_state probe; /* the file's name under the scene's rule, but for .raystep */
        const size_t n = strlen(arg);
        snprintf(probe.scene, sizeof probe.scene, "%.*s.scene", (int)(n > 8 ? n - 8 : 0), arg);
        probe.scene_line = probe.scene_col = 0;
        if (n != len || n < 9 || strcmp(arg + n - 8, ".raystep") != 0 || arg[0] == '/' ||
            rs_state_scene_path(&probe, NULL, dir, path, sizeof path, &e) != RS_OK)
            return luaL_error(L, tr(L, N_("state: '%s' is neither a state's line (raystep=1;...) nor a "
                                          "relative path to a .raystep file in the lesson's folder")),
                              arg);
        snprintf(path, sizeof path, "%s%s", dir, arg);
        size_t got;
        char *text = rs_state_read_file(path, RS_STATE_MAX, &got, &e);
        if (!text)
            return refuse(L, l, &e);
        const rs_status st = rs_state_parse(&s, text, got, path, &e);
        free(text);
        if (st != RS_OK)
            return refuse(L, l, &e);
        rs_state_dir_of(path, dir, sizeof dir);
    }
    if (rs_state_scene_path(&s, line ? NULL : path, dir, scene, sizeof scene, &e) != RS_OK)
        return refuse(L, l, &e);
    size_t n;
    char *text = rs_state_read_file(scene, 1u << 30, &n, &e);
    const int have_file = text != NULL;
    if (!have_file && !s.has_text)
        return refuse(L, l, &e);
    const uint64_t h = have_file ? rs_state_hash(text, n) : rs_state_hash(s.text, s.text_len);
    free(text);
    char m[2800]; /* lua_pushfstring knows no %llx: the message is made here */
    if (h != s.hash) {
        snprintf(m, sizeof m, tr(L, N_("state: %s has changed since the state was made (its text hashes to "
                                       "%016llx, the state's to %016llx)")),
                 scene, (unsigned long long)h, (unsigned long long)s.hash);
        return luaL_error(L, "%s", m);
    }
    const rs_door *door = rs_door_of(s.precision);
    if (!door)
        return luaL_error(L, tr(L, N_("state: this program holds no %s core")), rs_precision_name(s.precision));
    rs_lesson_drop_scene(l);
    l->door = door;
    l->opts.reading = (rs_reading){s.errata, (rs_stepping)s.stepping};
    l->opts.formula = (rs_formula)s.formula;
    rs_core_source src = {.path = scene};
    if (!have_file) /* the file is gone: the text the state carries */
        src = (rs_core_source){.text = s.text, .len = s.text_len, .file = "scene-text"};
    rs_api_open_core(L, l, &src);
    if (strlen(scene) >= sizeof l->scene_path || !have_file)
        scene[0] = '\0'; /* accuracy{} then says it measures a scene file */
    memcpy(l->scene_path, scene, strlen(scene) + 1);
    int clamped;
    rs_state_to_core(&s, l->door, l->core, &clamped);
    if (clamped) {
        snprintf(m, sizeof m, tr(L, N_("state: step %lld is past the end of the scene's frame")), s.step);
        return luaL_error(L, "%s", m);
    }
    const rs_lang lang = l->view.lang;
    rs_state_to_view(&s, &l->view);
    l->view.lang = lang; /* the lesson speaks its own language */
    return 0;
}

const luaL_Reg rs_api_state_fns[] = {
    {"state", l_state},
    {NULL, NULL},
};
