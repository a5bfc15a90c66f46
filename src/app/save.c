/*
 * save.c — app: the window's export keys, through draw/export.c. A range
 * is drawn from the window's own core, moved from step to step and put
 * back where it was.
 */
#include "app/save.h"

#include "draw/state_view.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw/layout.h"

/* The scene's file name without its folder and ".scene". */
static void stem_of(const char *scene, char *buf, size_t n)
{
    const char *base = strrchr(scene, '/');
    base = base ? base + 1 : scene;
    size_t len = strlen(base);
    if (len > 6 && strcmp(base + len - 6, ".scene") == 0)
        len -= 6;
    snprintf(buf, n, "%.*s", (int)len, base);
}

/* "x5-y3" for the pixel of the core's position, "-s2" after it when only 2
 * of its sub-steps are done; "start" at position 0. */
static void here_name(const rs_save *s, char *buf, size_t n)
{
    const rs_core_state *st = s->door->state(s->core);
    const rs_progress p = st->progress;
    if (p.x < 0) {
        snprintf(buf, n, "start");
        return;
    }
    const long long done = st->pos - s->door->pixel_begin(s->core, p.x, p.y);
    if (p.written)
        snprintf(buf, n, "x%d-y%d", p.x, p.y);
    else
        snprintf(buf, n, "x%d-y%d-s%lld", p.x, p.y, done);
}

/* here_name of position pos: moves the core there. */
static void step_name(const rs_save *s, long long pos, char *buf, size_t n)
{
    s->door->seek(s->core, pos);
    here_name(s, buf, n);
}

/* The state of the page about to be drawn, which the file carries
 * (docs/share.md); a scene that cannot be read now leaves it without. */
static void carry_state(rs_export *x, const rs_save *s, const rs_view *v, const char *path)
{
    static char line[RS_STATE_MAX];
    rs_error e;
    if (rs_state_line_for(line, sizeof line, s->door, s->core, v, (int)s->w, (int)s->h, s->scene, path, &e) ==
        RS_OK)
        rs_export_state(x, line);
}

/* Opens an export of the window's page to path, draws the positions given
 * (none: the core where it is), closes it. */
static rs_status write_pages(const rs_save *s, const char *path, const long long *pos, long npos,
                             rs_error *e)
{
    rs_export_opts o = {s->format, RS_EXPORT_ALL, s->w, s->h, s->scale, pos != NULL, s->scene,
                        0 /* no --force in the window */};
    rs_export *x;
    rs_status r = rs_export_open(&x, &o, path, e);
    if (r != RS_OK)
        return r;
    rs_export_as_window(x); /* the file is the frame shown, pixel for pixel */
    rs_view v = *s->view;
    v.note = NULL; /* the export's own message is not part of the picture */
    if (!pos) {
        carry_state(x, s, &v, path);
        r = rs_export_page(x, &v, NULL, e);
    } else {
        for (long i = 0; i < npos && r == RS_OK; i++) {
            s->door->seek(s->core, pos[i]);
            carry_state(x, s, &v, path);
            r = rs_export_page(x, &v, NULL, e);
        }
    }
    if (r != RS_OK) {
        rs_export_discard(x);
        return r;
    }
    return rs_export_close(x, e);
}

static void say_error(const rs_error *e, char *msg, size_t n)
{
    char line[1024];
    rs_error_format_tr(e, rs_tr, line, sizeof line);
    snprintf(msg, n, "%s", line);
}

rs_status rs_save_frame(const rs_save *s, char *msg, size_t n)
{
    rs_error e;
    char stem[256], step[64], path[4096];
    stem_of(s->scene, stem, sizeof stem);
    here_name(s, step, sizeof step);
    snprintf(path, sizeof path, "%s/%s-%s.%s", s->dir, stem, step, rs_format_name(s->format));
    rs_status r = write_pages(s, path, NULL, 0, &e);
    if (r == RS_OK)
        snprintf(msg, n, RS_TR(s->view, "exported %s"), path);
    else
        say_error(&e, msg, n);
    return r;
}

rs_status rs_save_range(const rs_save *s, long long from, long long to, char *msg, size_t n)
{
    rs_error e;
    const rs_door *door = s->door;
    const long long back = door->state(s->core)->pos;
    if (from > to) {
        long long t = from;
        from = to;
        to = t;
    }
    /* one pixel's sub-steps, or one frame per pixel */
    const long long pa = door->pixel_at(s->core, from > 0 ? from - 1 : 0);
    const long long pb = door->pixel_at(s->core, to > 0 ? to - 1 : 0);
    long long *pos = NULL;
    long npos = 0;
    rs_status r = door->range(s->core, from, to, pa != pb, &pos, &npos, &e);
    char stem[256], a[64], b[64], path[4096], first[4200];
    stem_of(s->scene, stem, sizeof stem);
    step_name(s, from, a, sizeof a);
    step_name(s, to, b, sizeof b);
    snprintf(path, sizeof path, "%s/%s-%s-to-%s.%s", s->dir, stem, a, b, rs_format_name(s->format));
    if (r == RS_OK && npos > RS_SAVE_MAX_FRAMES) {
        snprintf(msg, n,
                 RS_TR(s->view, "%ld frames: more than %d, use raystep export --range"),
                 npos, RS_SAVE_MAX_FRAMES);
        r = RS_ERR_USAGE;
    } else if (r == RS_OK) {
        r = write_pages(s, path, pos, npos, &e);
        if (s->format == RS_FORMAT_PDF)
            snprintf(first, sizeof first, "%s", path);
        else
            rs_export_numbered(path, 0, first, sizeof first);
        if (r == RS_OK && s->format == RS_FORMAT_PDF)
            snprintf(msg, n, RS_TR(s->view, "exported %ld pages: %s"),
                     npos, first);
        else if (r == RS_OK)
            snprintf(msg, n, RS_TR(s->view, "exported %ld files: %s …"),
                     npos, first);
        else
            say_error(&e, msg, n);
    } else {
        say_error(&e, msg, n);
    }
    free(pos);
    door->seek(s->core, back); /* the window shows where it was */
    return r;
}
