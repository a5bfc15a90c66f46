/*
 * state_view.c — draw: a state from a core and a view, and back
 * (state_view.h). The view's enumerations are the state's names in order:
 * the asserts below hold base/state.c's lists to draw/view.h.
 */
#include "draw/state_view.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/i18n.h"

_Static_assert(RS_THEME_DARK == 0 && RS_THEME_LIGHT == 1, "state.c's themes: dark, light");
_Static_assert(RS_PRESET_BEHIND == 0 && RS_PRESET_SIDE == 1 && RS_PRESET_TOP == 2, "state.c's presets");
_Static_assert(RS_PANEL_IMAGE == 0 && RS_PANEL_SCHEMATIC == 1 && RS_PANEL_CODE == 2 && RS_PANEL_EQUATIONS == 3,
               "state.c's panels");
_Static_assert(RS_STOP_NAN == 7, "state.c's stops: none .. nan");

static int within(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }

void rs_state_capture(rs_state *s, const rs_door *door, const rs_core *c, const rs_view *v, int w, int h,
                      long long mark)
{
    const rs_core_state *st = door->state(c);
    s->errata = st->reading.errata;
    s->stepping = (int)st->reading.stepping;
    s->formula = (int)st->formula;
    s->precision = (int)door->precision;
    s->camera = st->camera;
    s->step = st->pos;
    s->stop = (int)st->stop;
    s->mark = mark;
    s->settings = *st->settings;
    s->width = within(w, 64, 8192);
    s->height = within(h, 64, 8192);
    s->theme = (int)v->theme;
    s->lang = v->lang == RS_LANG_PT ? RS_LANG_PT : RS_LANG_EN;
    s->font_scale = v->font_scale;
    s->zoom = v->zoom;
    s->pan_x = v->pan_x < 0 ? -1 : v->pan_x;
    s->pan_y = v->pan_y < 0 ? -1 : v->pan_y;
    s->yaw = v->yaw;
    s->pitch = v->pitch;
    s->distance = v->distance;
    s->eq_scroll = v->eq_scroll;
    s->preset = (int)v->preset;
    s->maximized = v->maximized;
    s->eq_expand = v->eq_expand != 0;
    s->show_boxes = v->show_boxes != 0;
    s->error_view = v->error_view != 0;
    s->eq_compare = v->eq_compare != 0;
    s->show_help = v->show_help != 0;
}

char *rs_state_read_file(const char *path, size_t max, size_t *n, rs_error *e)
{
    /* O_NONBLOCK: a pipe named where a file should be does not hang the open */
    const int fd = open(path, O_RDONLY | O_NONBLOCK);
    struct stat sb;
    if (fd < 0 || fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
        const int err = fd < 0 ? errno : 0;
        if (fd >= 0)
            close(fd);
        return rs_error_set(e, RS_ERR_IO, path, 0, 0, "cannot read: %s",
                            err ? strerror(err) : "not a regular file"),
               NULL;
    }
    if ((unsigned long long)sb.st_size > max) {
        close(fd);
        return rs_error_set(e, RS_ERR_IO, path, 0, 0, "cannot read: larger than %zu bytes", max), NULL;
    }
    char *b = malloc((size_t)sb.st_size + 1);
    size_t got = 0;
    while (b && got < (size_t)sb.st_size) {
        const ssize_t r = read(fd, b + got, (size_t)sb.st_size - got);
        if (r <= 0)
            break;
        got += (size_t)r;
    }
    close(fd);
    if (!b)
        return rs_error_set(e, RS_ERR_NOMEM, path, 0, 0, "cannot read: out of memory"), NULL;
    b[got] = '\0';
    *n = got;
    return b;
}

rs_status rs_state_scene(rs_state *s, const char *path, const char *dir, int with_text, rs_error *e)
{
    size_t n;
    char *text = rs_state_read_file(path, 1u << 30, &n, e);
    if (!text)
        return RS_ERR_IO;
    rs_state_name_scene(s, path, dir);
    s->hash = rs_state_hash(text, n);
    s->has_text = with_text && n <= RS_STATE_TEXT_MAX;
    s->text_len = s->has_text ? n : 0;
    if (s->has_text)
        memcpy(s->text, text, n + 1);
    free(text);
    return RS_OK;
}

void rs_state_to_view(const rs_state *s, rs_view *v)
{
    v->theme = (rs_theme_id)s->theme;
    v->lang = s->lang < rs_lang_count() ? s->lang : RS_LANG_EN;
    v->font_scale = s->font_scale;
    v->zoom = s->zoom;
    v->pan_x = s->pan_x;
    v->pan_y = s->pan_y;
    v->preset = (rs_preset)s->preset;
    v->yaw = s->yaw;
    v->pitch = s->pitch;
    v->distance = s->distance;
    v->eq_scroll = s->eq_scroll;
    v->maximized = s->maximized;
    v->eq_expand = s->eq_expand;
    v->show_boxes = s->show_boxes;
    v->error_view = s->error_view;
    v->eq_compare = s->eq_compare;
    v->show_help = s->show_help;
    rs_view_clamp(v);
}

void rs_state_to_core(const rs_state *s, const rs_door *door, rs_core *c, int *clamped)
{
    const rs_core_state *st = door->state(c);
    *st->settings = s->settings;
    *clamped = 0;
    if (s->step == 0) { /* at the start, where the camera's construction is stepped */
        const rs_action step = {.kind = RS_ACT_CAMERA, .x = -1, .y = -1, .index = s->camera};
        door->apply(c, &step);
    } else {
        *clamped = s->step > st->total;
        door->seek(c, *clamped ? st->total : s->step);
    }
    door->set_stop(c, (rs_stop)s->stop);
}

rs_status rs_state_line_for(char *buf, size_t n, const rs_door *door, const rs_core *c, const rs_view *v, int w,
                            int h, const char *scene, const char *out_path, rs_error *e)
{
    static _Thread_local rs_state s; /* 5 kB, off the stack */
    char dir[4096];
    rs_state_dir_of(out_path, dir, sizeof dir);
    rs_state_init(&s);
    rs_state_capture(&s, door, c, v, w, h, -1);
    const rs_status st = rs_state_scene(&s, scene, dir, 1, e);
    if (st == RS_OK)
        rs_state_write(&s, RS_STATE_META, buf, n);
    return st;
}
