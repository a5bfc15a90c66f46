/*
 * state.h — base: a step of the debugger window as text, to hand to a class
 * and reopen exactly (docs/share.md).
 *
 * A state is a list of fields `key=value`, the first `raystep=1` (the
 * format's version). Its file form (.raystep) puts one field a line, with
 * `#` comment lines; its line form (the clipboard's, an exported figure's
 * metadata) separates the same fields with `;`. Values are percent-encoded
 * (%XX) outside letters, digits and `-_.,/:+~`, so that neither form ever
 * holds a separator, a space, a quote or a byte that is not ASCII inside a
 * value. One parser reads both, and says of anything wrong the field and
 * its position (line and column in a file, column in a line).
 *
 * The scene is named by a path (scene=), relative to the state's folder
 * when the scene lies inside it, else absolute; a relative path never
 * climbs out of that folder (no `..`), and it must end in ".scene"
 * (rs_state_scene_path). Its text's hash (FNV-1a, 64 bits) tells a changed
 * scene; a short scene's text may come too (scene-text=), for a state
 * opened where the file is not.
 */
#ifndef RS_BASE_STATE_H
#define RS_BASE_STATE_H

#include <stddef.h>
#include <stdint.h>

#include "core/action.h"
#include "core/error.h"

#define RS_STATE_VERSION 1
#define RS_STATE_TEXT_MAX 4096 /* a scene's text a state carries at most (the file form, a figure) */
#define RS_STATE_PATH_MAX 1024 /* the scene's path */
#define RS_STATE_MAX (64 * 1024) /* a state's text at most, whatever form */

/* Everything the window's picture is made from: plain data, laid out alike
 * in every build; −1 in an int means "not said" where a default exists. */
typedef struct rs_state {
    char scene[RS_STATE_PATH_MAX]; /* the path as written in the state */
    int scene_line, scene_col;     /* where its value began in the text read, for messages */
    uint64_t hash;                 /* FNV-1a 64 of the scene's text */
    char text[RS_STATE_TEXT_MAX + 1]; /* the scene's text, if has_text */
    size_t text_len;
    int has_text;
    /* the reading */
    unsigned errata;  /* RS_SLIP_* bits */
    int stepping;     /* rs_stepping */
    int formula;      /* rs_formula */
    int precision;    /* rs_precision */
    /* the step: a position is one integer (core/door.h's seek) */
    long long step;   /* sub-steps from the frame's start */
    int camera;       /* camera steps built (step.h's rs_cam_step), RS_CAM_STEPS once built */
    int stop;         /* rs_stop: why the last run stopped, as the status bar says it */
    long long mark;   /* the range export's mark, −1 if none */
    rs_dbg_settings settings; /* breakpoints, speed, animate */
    /* the view */
    int width, height; /* the window's size, logical units */
    int theme, lang;
    double font_scale, zoom, pan_x, pan_y, yaw, pitch, distance, eq_scroll;
    int preset, maximized;
    int eq_expand, show_boxes, error_view, eq_compare, show_help;
} rs_state;

/* The form a state is written in. */
typedef enum rs_state_form {
    RS_STATE_LINE, /* one line, fields separated by ';', no scene text: the clipboard's */
    RS_STATE_META, /* one line with the scene's text when short: a figure's metadata */
    RS_STATE_FILE  /* one field a line, with a comment: a .raystep file */
} rs_state_form;

/* The defaults a state's view starts from: the window's (draw/view.h's rs_view_init). */
void rs_state_init(rs_state *s);

/* FNV-1a, 64 bits, of n bytes. */
uint64_t rs_state_hash(const void *p, size_t n);

/* Writes s in form f into buf (n bytes, NUL-terminated when n > 0).
 * Returns the length the whole text needs, as snprintf does. */
size_t rs_state_write(const rs_state *s, rs_state_form f, char *buf, size_t n);

/* Reads a state of either form from text (len bytes, not NUL-terminated)
 * into s, named `name` in messages (a file's name; NULL for a line, whose
 * position is then a column alone). RS_OK, or RS_ERR_PARSE with e saying
 * the field and where: "name:3:7: field 'step': 'x12' is not a whole
 * number". Nothing outside text is read. */
rs_status rs_state_parse(rs_state *s, const char *text, size_t len, const char *name, rs_error *e);

/* The scene file s names, under the rule of docs/share.md (a refusal
 * names the state `name`, NULL for a line, and the scene field's place): an absolute
 * path as it is; a relative one from folder dir ("" or NULL: the current
 * folder), refused if one of its parts is "..", or if it is empty; and
 * either must end in ".scene". Writes the path to open into out; RS_OK or
 * RS_ERR_PARSE naming the field. */
rs_status rs_state_scene_path(const rs_state *s, const char *name, const char *dir, char *out, size_t n,
                              rs_error *e);

/* What a state written into folder dir (NULL: the current folder) calls
 * the scene at path: its path relative to dir when the scene lies inside
 * it, else its absolute path. Writes it into s->scene; 0, or −1 if the
 * scene cannot be found (s->scene is then path as given). */
int rs_state_name_scene(rs_state *s, const char *path, const char *dir);

/* The folder of path, with its trailing '/', into out ("" for a bare name). */
void rs_state_dir_of(const char *path, char *out, size_t n);

#endif
