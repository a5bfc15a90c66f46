/*
 * state_view.h — draw: a state (base/state.h) made from a core and a view,
 * and given back to them: what the window, its exports and `raystep export`
 * write into a figure, and what `raystep open` and a lesson's state() open.
 */
#ifndef RS_DRAW_STATE_VIEW_H
#define RS_DRAW_STATE_VIEW_H

#include "base/state.h"
#include "core/door.h"
#include "draw/view.h"

/* Fills s from core c (its reading, precision, position, stop,
 * breakpoints), the view v and a window of w × h logical units (kept to
 * 64..8192); mark is the range export's, −1 if none. The scene's fields are
 * rs_state_scene's. */
void rs_state_capture(rs_state *s, const rs_door *door, const rs_core *c, const rs_view *v, int w, int h,
                      long long mark);

/* Names the scene file at path in s as a state written into folder dir
 * (NULL: the current folder) names it (rs_state_name_scene), with its
 * text's hash, and its text when with_text and it is at most
 * RS_STATE_TEXT_MAX bytes. RS_OK, or RS_ERR_IO if the file cannot be read. */
rs_status rs_state_scene(rs_state *s, const char *path, const char *dir, int with_text, rs_error *e);

/* The state of a page exported to out_path from core c and view v at
 * w × h: its line form with the scene's text when short (RS_STATE_META),
 * the scene file at scene named from out_path's folder, into buf. RS_OK,
 * or the error reading the scene. */
rs_status rs_state_line_for(char *buf, size_t n, const rs_door *door, const rs_core *c, const rs_view *v, int w,
                            int h, const char *scene, const char *out_path, rs_error *e);

/* The view fields of s into v (then brought into range, rs_view_clamp). */
void rs_state_to_view(const rs_state *s, rs_view *v);

/* The debugger's part of s into core c: its settings, the position (the
 * camera's step, or the step; a step past the frame's end is the end, and
 * *clamped then 1), and the stop the status bar shows. */
void rs_state_to_core(const rs_state *s, const rs_door *door, rs_core *c, int *clamped);

/* The text of the file at path (at most max bytes) in a malloc'd buffer,
 * NUL-terminated, *n its length; NULL with e set (RS_ERR_IO) otherwise. A
 * path that is not a regular file (a device, a pipe, a folder) is refused
 * before it is read. */
char *rs_state_read_file(const char *path, size_t max, size_t *n, rs_error *e);

#endif
