/*
 * app_state.c — app: the window's step as a state (base/state.h,
 * docs/share.md): Ctrl+Shift+C copies it as one line to the clipboard,
 * --save-state FILE writes it as a .raystep file once the --actions are
 * done, and a window opened by `raystep open` starts from the state it was
 * handed (rs_app_set_state).
 */
#include <stdio.h>
#include <string.h>

#include "app/app_internal.h"
#include "base/i18n.h"
#include "draw/file.h"
#include "draw/layout.h"
#include "draw/state_view.h"

static const rs_state *handed; /* what the next window opens to, or NULL */

void rs_app_set_state(const struct rs_state *s) { handed = s; }

/* The window's state now, its scene named as a state in folder dir names
 * it (NULL: the current folder). */
static rs_status state_of(rs_app *a, const char *dir, int with_text, rs_state *s, rs_error *e)
{
    int lw, lh;
    double scale;
    rs_window_size(&a->win, &lw, &lh, &scale);
    rs_state_init(s);
    rs_state_capture(s, a->door, a->core, &a->view, lw, lh, a->mark);
    return rs_state_scene(s, a->o.scene, dir, with_text, e);
}

/* Ctrl+Shift+C: the line to the clipboard, its scene named from the
 * current folder; the status bar says so, or why not. */
rs_status rs_app_copy_state(rs_app *a, const rs_input *in)
{
    (void)in;
    static rs_state s;
    static char line[RS_STATE_MAX];
    rs_error e;
    if (state_of(a, NULL, 0, &s, &e) != RS_OK) {
        rs_app_message_error(a, &e);
        return RS_ERR_IO;
    }
    rs_state_write(&s, RS_STATE_LINE, line, sizeof line);
    if (SDL_SetClipboardText(line) != 0) {
        rs_app_message(a, APP_MSG_ERROR, RS_TR(&a->view, "cannot copy the state: %s"), SDL_GetError());
        return RS_ERR_IO;
    }
    rs_app_message(a, APP_MSG_EXPORT, RS_TR(&a->view, "state copied: raystep open '%s' reopens this step"),
                   line);
    return RS_OK;
}

int rs_app_save_state(rs_app *a, const char *path)
{
    static rs_state s;
    static char text[3 * RS_STATE_MAX];
    char dir[4096];
    rs_error e;
    rs_state_dir_of(path, dir, sizeof dir);
    rs_file f;
    if (state_of(a, dir, 1, &s, &e) != RS_OK || rs_file_open(&f, path, 0, &e) != RS_OK) {
        rs_app_report(&e);
        return 1;
    }
    const size_t n = rs_state_write(&s, RS_STATE_FILE, text, sizeof text);
    const cairo_status_t cs = rs_file_write(&f, (const unsigned char *)text, (unsigned)n);
    if (rs_file_finish(&f, cs, &e) != RS_OK || rs_file_commit(&f, &e) != RS_OK) {
        rs_app_report(&e);
        return 1;
    }
    return 0;
}

int rs_app_open_state(rs_app *a)
{
    if (!handed)
        return 0;
    int clamped;
    rs_state_to_view(handed, &a->view);
    rs_state_to_core(handed, a->door, a->core, &clamped);
    const rs_core_state *st = rs_app_state(a);
    a->mark = handed->mark <= st->total ? handed->mark : -1;
    if (clamped)
        rs_app_say(_("raystep: warning: step %lld is past the end of this scene's frame (%lld sub-steps); "
                     "the window opens at its end\n"),
                   handed->step, st->total);
    handed = NULL;
    return 1;
}
