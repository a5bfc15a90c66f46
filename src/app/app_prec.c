/*
 * app_prec.c — app: the window handed to another precision's build (Shift+P):
 * the loop of one build ends, and the next goes on with the same window, at
 * the same step, with the same breakpoints and view.
 */
#include <stdio.h>
#include <stdlib.h>

#include "app/app_internal.h"
#include "core/snap_fill.h"
#include "draw/layout.h"

/* Shift+P: the window goes on in the next precision's build, or the one
 * named (precision:quad): the loop ends here, and rs_app_main hands the
 * window over (rs_app_pass_on). */
rs_status rs_app_apply_precision(rs_app *a, const rs_input *in)
{
    if (!rs_prec_builds) {
        rs_app_message(a, APP_MSG_ERROR, "%s", RS_TR(&a->view, "this program holds one precision only"));
        return RS_ERR_USAGE;
    }
    const int here = rs_prec_current();
    const int to = in->index >= 0 && in->index < RS_PREC_COUNT ? in->index : (here + 1) % RS_PREC_COUNT;
    if (to != here) {
        a->hand_to = to;
        a->quit = 1;
    }
    return RS_OK;
}

/* What the window carries from one precision's build to another (Shift+P):
 * all but the scene, the debugger and the accuracy views, which hold `real`
 * and are built again from the file. Nothing here holds `real` (app_opts,
 * rs_window and rs_view do not), so the record is laid out alike in the four
 * builds, compiled from this one source, and the next reads what this one
 * wrote. */
typedef struct carry {
    app_opts o;    /* the command line, with the reading and formula now in force */
    rs_window win; /* the open window */
    rs_view view;  /* every view setting */
    app_place at;  /* the pixel and sub-step shown */
    rs_dbg_settings dbg; /* how it runs and where it stops */
    long long mark;
    int frames;
    int from;            /* the precision it comes from */
    int bounced;         /* 1: the build it went to could not take it, and why: */
    char refused[640];
} carry;

/* Fills c from a and frees a, all but the window. */
static void hand_over(rs_app *a, carry *c)
{
    const rs_debugger *d = &a->dbg;
    c->o = a->o;
    c->o.reading = d->reading;
    c->o.formula = d->formula;
    c->o.actions = a->actions_left;
    c->win = a->win;
    c->view = a->view;
    c->at = rs_app_place_of(&d->st);
    c->dbg = d->settings;
    c->mark = a->mark;
    c->frames = a->frames;
    c->from = rs_prec_current();
    rs_app_release(a);
}

/* The app of this build around the window c carries: the scene loaded again
 * and the debugger at the same place, with the same breakpoints. NULL, with
 * the reason in c->refused, if the scene no longer loads. */
static rs_app *take_over(carry *c)
{
    rs_app *a = calloc(1, sizeof *a);
    rs_error e;
    if (!a) {
        snprintf(c->refused, sizeof c->refused, "%s", _("out of memory"));
        return NULL;
    }
    a->watch.fd = -1;
    a->hand_to = -1;
    rs_accuracy_view_init(&a->acc);
    a->o = c->o;
    if (rs_scene_load(&a->scene, a->o.scene, &e) != RS_OK) {
        rs_error_format_tr(&e, rs_tr, c->refused, sizeof c->refused);
        free(a);
        return NULL;
    }
    if (rs_debugger_init(&a->dbg, &a->scene, a->o.reading, a->o.formula, &e) != RS_OK) {
        rs_error_format_tr(&e, rs_tr, c->refused, sizeof c->refused);
        rs_scene_free(&a->scene);
        free(a);
        return NULL;
    }
    rs_debugger *d = &a->dbg;
    d->settings = c->dbg;
    rs_app_go_to_place(&d->st, c->at);
    a->win = c->win;
    a->view = c->view;
    a->view.core = &d->st;
    a->view.fill = rs_snap_fill_from;
    a->view.dbg = d;
    a->view.break_xy = &d->settings.pixel[0].x;
    a->view.nbreak = &d->settings.npixel;
    a->mark = c->mark <= d->st.total ? c->mark : -1;
    a->frames = c->frames;
    a->ptr.panel = -1;
    a->dirty = 1;
    if (!a->o.screenshot && !a->o.bench)
        rs_watch_open(&a->watch, a->o.scene);
    return a;
}

int rs_app_resume(void *cv, int *to, const struct rs_prec_build *const *all)
{
    carry *c = cv;
    rs_prec_builds = all;
    rs_i18n_init();
    rs_lang_set(c->view.lang);
    *to = -1;
    rs_app *a = take_over(c);
    if (!a && !c->bounced) {
        /* back to the build it came from, whose status bar says why */
        c->bounced = 1;
        *to = c->from;
        c->from = rs_prec_current();
        return 0;
    }
    if (!a) { /* the scene loads in neither */
        rs_app_say("raystep: %s\n", c->refused);
        rs_window_close(&c->win);
        SDL_Quit();
        return 2;
    }
    if (c->bounced)
        rs_app_message(a, APP_MSG_ERROR, "%s", c->refused);
    c->bounced = 0;
    int status = rs_app_apply_list(a, a->o.actions);
    if (status == 0)
        status = rs_app_run(a);
    if (a->hand_to >= 0 && status == 0) {
        *to = a->hand_to;
        hand_over(a, c);
    } else {
        rs_app_close(a);
    }
    return status;
}

/* Shift+P: each build in turn goes on with the window until one closes it.
 * Takes a, whose loop has ended with a->hand_to set; returns the exit
 * status of the last build. */
int rs_app_pass_on(rs_app *a)
{
    carry *c = calloc(1, sizeof *c);
    if (!c) {
        rs_app_say("%s", _("raystep: out of memory\n"));
        rs_app_close(a);
        return 1;
    }
    int status = 0;
    int to = a->hand_to;
    hand_over(a, c);
    const rs_prec_build *const *all = rs_prec_builds;
    while (to >= 0)
        status = all[to]->window(c, &to, all);
    free(c);
    return status;
}
