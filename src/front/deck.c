/*
 * deck.c — front: a lesson as a slide deck, one page per step the lesson
 * marks with slide().
 *
 * The lesson runs headless to its end (rs_lesson_run); at each slide the
 * callback draws a page from the debugger and the view the lesson set up,
 * under the lesson's title, with the step's narration in the lesson's
 * language in the band below (rs_export_slide): a narration too long for
 * its band goes on over further pages of the same step.
 */
#include "front/deck.h"

#include <stdio.h>
#include <string.h>

#include "front/commands.h"
#include "lesson/lesson.h"

/* What the callback carries from slide to slide. */
typedef struct deck {
    const rs_deck_look *look;
    const rs_lesson *l; /* for its title, on every page (title{} may come at any step) */
    rs_export *x;
    rs_status st; /* of the first page that failed; the rest are skipped */
    rs_error e;
} deck;

/* One slide: the lesson's view, with the export's own look over it. */
static void on_slide(void *user, int index, const rs_view *v, const char *narration)
{
    deck *k = user;
    if (k->st != RS_OK)
        return;
    rs_view view = *v;
    view.theme = k->look->theme;
    view.font_scale = k->look->font_scale;
    if (k->look->preset >= 0)
        rs_view_preset(&view, k->look->preset);
    if (k->look->orbit) {
        view.yaw = k->look->yaw;
        view.pitch = k->look->pitch;
        view.distance = k->look->zoom;
    }
    rs_view_clamp(&view);
    /* a narration longer than its band goes on over more pages of the same step */
    const char *text = narration ? narration : "";
    size_t from = 0;
    do
        k->st = rs_export_slide(k->x, &view, rs_lesson_title(k->l), text, &from, &k->e);
    while (k->st == RS_OK && from < strlen(text));
    if (k->st == RS_OK)
        rs_report_progress(index + 1, -1, rs_export_path(k->x), 0);
}

int rs_export_deck(const char *path, const char *out, const rs_export_opts *o,
                   const rs_deck_look *look)
{
    rs_lesson *l;
    rs_error e;
    if (rs_lesson_open(&l, path, rs_lang_current(), &e) != RS_OK) {
        rs_report_error(&e);
        return RS_EXIT_INPUT;
    }
    rs_export_opts seq = *o;
    seq.sequence = 1;
    deck k;
    memset(&k, 0, sizeof k);
    k.look = look;
    k.l = l;
    if (rs_export_open(&k.x, &seq, out, &e) != RS_OK) {
        rs_report_error(&e);
        rs_lesson_close(l);
        return e.file[0] ? RS_EXIT_IO : RS_EXIT_INPUT;
    }
    int status = RS_EXIT_OK;
    if (rs_lesson_run(l, on_slide, &k, &e) != RS_OK) {
        fprintf(stderr, "%s\n", e.msg); /* "FILE:LINE: message", as lesson --check says it */
        status = RS_EXIT_INPUT;
    } else if (k.st != RS_OK) {
        rs_report_error(&k.e);
        status = RS_EXIT_IO;
    } else if (rs_export_count(k.x) == 0) {
        rs_report("export: %s marks no step as a slide (call slide() in a step)", path);
        status = RS_EXIT_INPUT;
    }
    if (status != RS_EXIT_OK) {
        rs_export_discard(k.x); /* all or nothing */
    } else {
        rs_export_title(k.x, rs_lesson_title(l));
        rs_report_progress(rs_export_count(k.x), -1, rs_export_path(k.x), 1);
        if (rs_export_close(k.x, &e) != RS_OK) {
            rs_report_error(&e);
            status = RS_EXIT_IO;
        }
    }
    rs_lesson_close(l);
    return status;
}
