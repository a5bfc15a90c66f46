/*
 * save.h — app: the window's export keys: the frame on screen, or the
 * marked range of steps, written into the export folder.
 *
 * What is written is what the window shows (its size, theme, language,
 * views), without the pointer's tooltip or the key help, through the same
 * exporter as `raystep export`.
 */
#ifndef RS_APP_SAVE_H
#define RS_APP_SAVE_H

#include <stddef.h>

#include "core/door.h"
#include "draw/export.h"
#include "draw/view.h"

#define RS_SAVE_MAX_FRAMES 1000 /* a longer range is for `raystep export`: the window would freeze */

/* Where and how the window exports. */
typedef struct rs_save {
    const char *scene;      /* the scene's path: its name starts the files' names */
    const char *dir;        /* the export folder */
    rs_format format;
    const rs_door *door;
    rs_core *core;          /* the frame shown: a range moves it, and puts it back */
    const rs_view *view;    /* as shown */
    double w, h, scale;     /* the window's logical size and device pixels per unit */
} rs_save;

/* Writes the frame shown as DIR/SCENE-xX-yY[-sN].EXT (N: sub-steps done in
 * pixel (X, Y) when it is not yet written; SCENE-start before the first).
 * msg gets the status bar's line: the path written, or why not. */
rs_status rs_save_frame(const rs_save *s, char *msg, size_t n);

/* Writes the steps from position `from` to `to` (either order): one frame
 * per pixel written, or per sub-step when both ends are in one pixel, as
 * numbered files DIR/SCENE-xX-yY-to-xX-yY-0001.EXT… or one PDF. The
 * core is left where it was. */
rs_status rs_save_range(const rs_save *s, long long from, long long to, char *msg, size_t n);

#endif
