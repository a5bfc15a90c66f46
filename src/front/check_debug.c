/*
 * check_debug.c — front: `raystep check --debug`, the debugger window
 * opened at a student's first divergence.
 *
 * The check's run is made a second time with the comparison following the
 * reading the student's numbers matched (the door's check_follow), so that every
 * pixel's first divergence, not only the first of all, is collected, with
 * the student's V: plain numbers, all computed in the contained child
 * before the window opens. The window gets them as data
 * (rs_app_set_student) and is started on that reading, at the first
 * divergence's pixel (the first pixel for the camera's), as
 * `raystep SCENE --errata ... --stepping ... --actions run-to-pixel:X:Y`
 * would be.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "check.h"
#include "commands.h"
#include "core/door.h"
#include "draw/student.h"

struct rs_chk_debug {
    rs_student_div *div;
    int n, cap;
    int full; /* memory ran short: the divergences after it are left out */
};

rs_chk_debug *rs_chk_debug_new(void) { return calloc(1, sizeof(rs_chk_debug)); }

void rs_chk_debug_free(rs_chk_debug *d)
{
    if (d)
        free(d->div);
    free(d);
}

/* One divergence of the followed reading: kept if it is the first of its
 * pixel (or of the camera). */
static void seen(void *ctx, const rs_chk_div *d, const double *V)
{
    rs_chk_debug *g = ctx;
    const int x = d->x < 0 ? -1 : d->x, y = d->x < 0 ? -1 : d->y;
    if (g->full || (g->n > 0 && g->div[g->n - 1].x == x && g->div[g->n - 1].y == y))
        return;
    if (x < 0 && g->n > 0)
        return; /* the camera's first only, before any pixel */
    if (g->n == g->cap) {
        const int cap = g->cap ? 2 * g->cap : 256;
        rs_student_div *more = realloc(g->div, (size_t)cap * sizeof *more);
        if (!more) {
            g->full = 1;
            return;
        }
        g->div = more, g->cap = cap;
    }
    rs_student_div *s = &g->div[g->n++];
    memset(s, 0, sizeof *s);
    s->x = x, s->y = y;
    if (d->order)
        snprintf(s->name, sizeof s->name, "x"); /* of the pixel the scan gave */
    else if (d->obj >= 0)
        snprintf(s->name, sizeof s->name, "%s [%d]", rs_chk_name(d->q), d->obj);
    else
        snprintf(s->name, sizeof s->name, "%s", rs_chk_name(d->q));
    s->dim = d->order ? 0 : d->dim;
    memcpy(s->got, d->got, sizeof s->got);
    memcpy(s->exp, d->exp, sizeof s->exp);
    s->got_n = d->got_n, s->exp_n = d->exp_n;
    if (d->order) /* the scan gave pixel (exp_n, got_n) where (x, y) was due */
        s->got_n = d->exp_n, s->exp_n = x;
    if (V) {
        s->have_V = 1;
        memcpy(s->V, V, sizeof s->V);
    }
    s->V_differs = d->q == RS_Q_V && !d->order;
    /* the student's s, where their point X lies: a root taken, an object chosen */
    s->have_s = (d->q == RS_Q_S && d->got_n > 0) || (d->q == RS_Q_NEAREST && d->got_n >= 0);
    s->s = d->got[0];
}

struct rs_chk_cmp *rs_chk_debug_cmp(const rs_door *door, const rs_core *core, int loose,
                                    const rs_chk_result *res, rs_chk_debug *d)
{
    struct rs_chk_cmp *c = door->check_new(core, loose);
    if (c)
        door->check_follow(c, &res->reading, seen, d);
    return c;
}

int rs_chk_debug_open(const char *who, const char *scene, int Tx, const char *precision,
                      const rs_chk_result *res, rs_chk_debug *d, int nwin, char **win)
{
    static char slips[128], at[64], actions[4200];
    char *argv[64];
    int argc = 0;
    argv[argc++] = (char *)scene;
    if (res->reading.slips) {
        rs_errata_format(res->reading.slips, slips, sizeof slips);
        argv[argc++] = "--errata";
        argv[argc++] = slips;
    }
    argv[argc++] = "--stepping";
    argv[argc++] = (char *)rs_stepping_name((rs_stepping)res->reading.stepping);
    argv[argc++] = "--formula";
    argv[argc++] = res->reading.formula == RS_FORMULA_NAIVE ? "naive" : "stable";
    argv[argc++] = "--precision";
    argv[argc++] = (char *)precision;
    /* the first divergence's pixel; the camera's holds at every pixel: the first */
    const rs_chk_div *f = &res->div;
    snprintf(at, sizeof at, "run-to-pixel:%d:%d", f->x >= 0 ? f->x : 0, f->x >= 0 ? f->y : 0);
    const char *more = NULL;
    for (int i = 0; i < nwin && argc < 60; i++) {
        if (strcmp(win[i], "--actions") == 0 && i + 1 < nwin) {
            more = win[++i];
            continue;
        }
        argv[argc++] = win[i];
    }
    snprintf(actions, sizeof actions, "%s%s%s", at, more ? "," : "", more ? more : "");
    argv[argc++] = "--actions";
    argv[argc++] = actions;
    argv[argc] = NULL;
    const rs_student_view view = {who, d->n, d->div, Tx};
    rs_app_set_student(&view);
    const int status = rs_app_main(argc, argv);
    rs_app_set_student(NULL);
    return status;
}
