/* app_compare.c — app: the compare window (raystep compare SCENE --left …
 * --right …): a second core beside the window's own, each opened through
 * the door of its own precision, shown as two columns and driven by one
 * cursor.
 *
 * The left column is the window's core (a->door, a->core, a->view), moved
 * by every key as the one-column window moves it. The right one follows:
 * after every command, tick and frame it is brought to the left's place,
 * which is, in this order (docs/compare.md, "The window"):
 *   - a camera step: the same step of the camera's construction;
 *   - before the first pixel: position 0;
 *   - in pixel (x, y), k of its sub-steps done: the same pixel, k of its
 *     sub-steps done, or all of them when the right has fewer, or when the
 *     left has done all of its own (the pixel written on both sides).
 * The pixel is always the same; the sub-step within it the same count, so
 * that "one sub-step back" moves both. A run (F5, A) is the left's: its
 * breakpoints and events stop it, and the right column follows. A reading
 * toggle (1–4, S, Q) is made on both sides, so that what differs between
 * them still differs; W and Shift+P, which would make them alike, and the
 * one-column views (C, Shift+H, D, exports) are refused. Breakpoints and
 * the speed are the left's, copied; so is the view (zoom, orbit, theme...).
 *
 * The difference map is the diff engine's (base/compare_diff.h), made from
 * both sides' whole frames when the window opens and again after a toggle.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app_internal.h"
#include "base/compare_diff.h"
#include "base/i18n.h"
#include "core/options.h"
#include "draw/layout.h"

typedef struct app_compare {
    const rs_door *door;       /* the right column's precision */
    rs_core *core;             /* its scene and debugger */
    rs_view view;              /* its view: the left's, with its own core and marks */
    rs_snap snap[2];           /* each column's snapshot, filled for each frame */
    rs_cmp diff;               /* the two frames' differences, once made */
    int made;                  /* 1 while diff holds the readings below */
    rs_reading reading[2];     /* what it was made of */
    rs_formula formula[2];
    char heading[2][400];      /* the columns' settings, as their headings say them */
    int side;                  /* the column under the pointer, −1 */
    rs_cost_view cost;         /* Shift+K: the right column's cost map (the left's is a->cost) */
} app_compare;

/* A move of the right core: a render job first when the move wants one
 * (a jump far ahead with no full-speed frame in), done here, on every core,
 * as the window does a --actions word's. */
static void right_move(app_compare *c, const rs_action *act)
{
    if (!c->door->job_wanted(c->core, act)) {
        c->door->apply(c->core, act);
        return;
    }
    rs_worker w;
    rs_error e;
    if (rs_worker_start(&w, c->door, c->core, act, 0, 1, &e) != RS_OK)
        return;
    const int rebuild = w.rebuild;
    if (rs_worker_collect(&w, c->core, &e) == RS_OK && !rebuild)
        c->door->apply(c->core, act);
}

/* The right core to the left's place (the rules in the banner). A place
 * more than a row ahead is reached by running to its pixel first, which a
 * full-speed frame makes one pixel's replay; the sub-steps then by a seek
 * within that pixel's row. */
static void place(rs_app *a)
{
    app_compare *c = a->cmp;
    const rs_core_state *r = c->door->state(c->core);
    const app_place p = rs_app_place_of(a->door, a->core);
    if (p.camera < RS_CAM_STEPS) {
        if (r->camera != p.camera || r->pos != 0)
            rs_app_go_to_place(c->door, c->core, p);
        return;
    }
    long long to = 0;
    if (p.x >= 0 && p.x < r->Tx && p.y < r->Ty) {
        const long long steps = c->door->pixel_steps(c->core, p.x, p.y);
        const long long mine = a->door->pixel_steps(a->core, p.x, p.y);
        const long long within = p.within >= mine || p.within > steps ? steps : p.within;
        to = c->door->pixel_begin(c->core, p.x, p.y) + within;
        if (to > r->pos && (r->progress.x < 0 || p.y > r->progress.y + 1)) {
            const rs_action go = {.kind = RS_ACT_RUN_TO_PIXEL, .x = p.x, .y = p.y, .index = -1};
            right_move(c, &go);
        }
    }
    if (r->pos != to || r->camera != RS_CAM_STEPS)
        c->door->seek(c->core, to);
}

/* The right column's view: the left's as the keys left it, with its own
 * core, breakpoints and marks, and none of the one-column views. */
static void sync_view(rs_app *a)
{
    app_compare *c = a->cmp;
    const rs_core_state *r = c->door->state(c->core);
    c->view = a->view;
    c->view.core = c->core;
    c->view.fill = c->door->fill;
    c->view.snap = NULL;
    c->view.break_xy = &r->settings->pixel[0].x;
    c->view.nbreak = &r->settings->npixel;
    c->view.error_view = 0;
    c->view.error_map = NULL;
    c->view.eq_compare = 0;
    c->view.compare[0] = c->view.compare[1] = NULL;
    c->view.student = NULL;
}

void rs_app_compare_follow(rs_app *a)
{
    app_compare *c = a->cmp;
    if (!c)
        return;
    *c->door->state(c->core)->settings = *rs_app_state(a)->settings; /* breakpoints, speed */
    place(a);
    sync_view(a);
}

void rs_app_compare_did(rs_app *a, const rs_action *act)
{
    app_compare *c = a->cmp;
    if (!c)
        return;
    if (act->kind == RS_ACT_TOGGLE_SLIP || act->kind == RS_ACT_TOGGLE_STEPPING ||
        act->kind == RS_ACT_TOGGLE_FORMULA)
        c->door->apply(c->core, act); /* the debugger's rebuild, at the same position */
    rs_app_compare_follow(a);
}

int rs_app_compare_refuses(rs_app *a, rs_cmd_id id)
{
    if (!a->cmp)
        return 0;
    switch (id) {
    case RS_CMD_AS_WRITTEN:
    case RS_CMD_PRECISION:
    case RS_CMD_ERROR_VIEW:
    case RS_CMD_EQ_COMPARE:
    case RS_CMD_NEXT_DIVERGENCE:
    case RS_CMD_MARK:
    case RS_CMD_EXPORT_FRAME:
    case RS_CMD_EXPORT_RANGE:
        rs_app_message(a, APP_MSG_ERROR, "%s",
                       RS_TR(&a->view, "not in the compare window: --left and --right set each column"));
        return 1;
    default: return 0;
    }
}

int rs_app_compare_effects(const rs_door *d, rs_core *c, const rs_options *o, const char *side)
{
    if (!o->effects[0])
        return 0;
    rs_error e;
    const rs_cmp_side s = {d, c};
    const rs_status st = rs_cmp_effects(s, o->effects, o->reading, o->formula, &e);
    if (st == RS_OK)
        return 0;
    char msg[1024];
    rs_error_text(&e, rs_tr, msg, sizeof msg);
    const char *m = strncmp(msg, "effects: ", 9) == 0 ? msg + 9 : msg; /* said once */
    rs_app_say(_("raystep: compare: %s: --effects \"%s\": %s\n"), side, o->effects, m);
    return st == RS_ERR_NOMEM ? 1 : 2;
}

int rs_app_compare_open(rs_app *a)
{
    const rs_options *right = &a->o.sides[1];
    const int prec = right->precision >= 0 ? right->precision : a->o.precision;
    app_compare *c = calloc(1, sizeof *c);
    if (!c) {
        rs_app_say("%s", _("raystep: out of memory\n"));
        return 1;
    }
    c->side = -1;
    rs_cost_view_init(&c->cost);
    if (!(c->door = rs_door_of(prec))) {
        rs_app_say("raystep: %s\n", _("this program holds one precision only"));
        free(c);
        return 2;
    }
    const rs_core_source src = {.path = a->o.scene};
    rs_error e;
    if (!(c->core = c->door->open(&src, right->reading, right->formula, NULL, &e))) {
        char line[1024];
        rs_error_format_tr(&e, rs_tr, line, sizeof line);
        rs_app_say("%s\n", line);
        free(c);
        return e.status == RS_ERR_NOMEM ? 1 : 2;
    }
    const int status = rs_app_compare_effects(c->door, c->core, right, "--right");
    if (status) {
        c->door->close(c->core);
        free(c);
        return status;
    }
    a->cmp = c;
    rs_app_compare_follow(a);
    return 0;
}

void rs_app_compare_close(rs_app *a)
{
    app_compare *c = a->cmp;
    if (!c)
        return;
    rs_cmp_free(&c->diff);
    rs_cost_view_free(&c->cost);
    for (int i = 0; i < 2; i++)
        rs_snap_free(&c->snap[i]);
    c->door->close(c->core);
    free(c);
    a->cmp = NULL;
}

/* Makes the difference map of the two readings shown, again when a toggle
 * changed either: 0, or 1 with the reason in the status bar. */
static int make_map(rs_app *a)
{
    app_compare *c = a->cmp;
    const rs_core_state *s[2] = {rs_app_state(a), c->door->state(c->core)};
    int same = c->made;
    for (int i = 0; i < 2 && same; i++)
        same = s[i]->reading.errata == c->reading[i].errata &&
               s[i]->reading.stepping == c->reading[i].stepping && s[i]->formula == c->formula[i];
    if (same)
        return 0;
    rs_cmp_free(&c->diff);
    c->made = 0;
    rs_error e;
    const rs_cmp_side l = {a->door, a->core}, r = {c->door, c->core};
    if (rs_cmp_make(&c->diff, l, r, 0, &e) != RS_OK) {
        rs_app_message_error(a, &e);
        return 1;
    }
    c->made = 1;
    for (int i = 0; i < 2; i++) {
        c->reading[i] = s[i]->reading;
        c->formula[i] = s[i]->formula;
    }
    return 0;
}

rs_status rs_app_next_difference(rs_app *a, const rs_input *in)
{
    (void)in;
    const rs_view *v = &a->view;
    app_compare *c = a->cmp;
    if (!c) {
        rs_app_message(a, APP_MSG_BREAKPOINT, "%s",
                       RS_TR(v, "no second column (raystep compare SCENE --left … --right …)"));
        return RS_OK;
    }
    if (make_map(a))
        return RS_OK;
    const rs_progress p = rs_app_state(a)->progress;
    int x, y;
    if (!rs_cmp_next(&c->diff, p.x, p.x < 0 ? 0 : p.y, RS_CMP_ANY, 1, &x, &y)) {
        rs_app_message(a, APP_MSG_BREAKPOINT, "%s", RS_TR(v, "no pixel differs"));
        return RS_OK;
    }
    long rank = 0; /* the differing pixels up to (x, y), in scan order */
    for (long i = 0, at = (long)y * c->diff.Tx + x; i <= at; i++)
        rank += c->diff.kind[i] != 0;
    const rs_action run = {.kind = RS_ACT_RUN_TO_PIXEL, .x = x, .y = y, .index = -1};
    const rs_status st = rs_app_apply(a, &run);
    if (st == RS_OK)
        rs_app_message(a, APP_MSG_BREAKPOINT, RS_TR(v, "difference %ld of %lld: pixel (%d, %d)"), rank,
                       c->diff.differ, x, y);
    return st;
}

void rs_app_compare_event(rs_app *a, SDL_Event *ev, int *lw, int *lh)
{
    app_compare *c = a->cmp;
    int *x = NULL, *y = NULL;
    if (ev->type == SDL_MOUSEMOTION)
        x = &ev->motion.x, y = &ev->motion.y;
    else if (ev->type == SDL_MOUSEBUTTONDOWN || ev->type == SDL_MOUSEBUTTONUP)
        x = &ev->button.x, y = &ev->button.y;
    else if (ev->type != SDL_MOUSEWHEEL)
        return;
    if (x) /* the column the pointer is over now; a wheel turns where it last was */
        c->side = rs_compare_hit(&a->view, *lw, *lh, *x, *y);
    const rs_rect col = rs_compare_column(&a->view, *lw, *lh, c->side < 0 ? 0 : c->side);
    if (x) {
        *x -= (int)col.x;
        *y -= (int)col.y;
    }
    *lw = (int)col.w;
    *lh = (int)col.h;
}

/* Column `side`'s view for this frame: its snapshot, heading, map, the other
 * column to mark its numbers against, and the pointer if it is over it. */
static rs_view column_view(rs_app *a, int side, double em)
{
    app_compare *c = a->cmp;
    rs_view v = side ? c->view : a->view;
    v.snap = &c->snap[side];
    rs_status_reading(&v, v.snap, c->heading[side], sizeof c->heading[side]);
    const char *fx = a->o.sides[side].effects; /* its --effects, which no reading names */
    if (fx[0]) {
        const size_t n = strlen(c->heading[side]);
        snprintf(c->heading[side] + n, sizeof c->heading[side] - n, " \u00b7 effects %s", fx);
    }
    v.column = c->heading[side];
    v.cost_map = !v.cost_view ? NULL : side ? &c->cost.map : &a->cost.map;
    v.differ = c->made ? c->diff.kind : NULL;
    v.ndiffer = c->made ? (long)c->diff.differ : 0;
    v.versus = c->snap[!side].scene ? &c->snap[!side] : NULL;
    v.hover = a->view.hover && c->side == side;
    v.window_em = em;
    return v;
}

rs_status rs_app_compare_draw(rs_app *a, cairo_t *cr, int lw, int lh, const char *shot, rs_error *e)
{
    app_compare *c = a->cmp;
    rs_app_compare_follow(a);
    make_map(a);
    char err[256] = "";
    if (a->view.cost_view && /* Shift+K: each column's own counts, or neither */
        (rs_cost_view_map(&a->cost, a->door, a->core, a->generation, err, sizeof err) != 0 ||
         rs_cost_view_map(&c->cost, c->door, c->core, a->generation, err, sizeof err) != 0)) {
        a->view.cost_view = 0;
        rs_app_message(a, APP_MSG_ERROR, "%s", err);
    }
    const double em = rs_compare_em(lw, lh);
    a->view.window_em = c->view.window_em = em; /* as a click finds its pixel (rs_pick_pixel) */
    if (a->door->fill(&c->snap[0], a->core, NULL) != RS_OK)
        c->snap[0].scene = NULL;
    if (c->door->fill(&c->snap[1], c->core, NULL) != RS_OK)
        c->snap[1].scene = NULL;
    const rs_view left = column_view(a, 0, em), right = column_view(a, 1, em);
    rs_draw_compare_window(cr, lw, lh, &left, &right);
    return rs_window_end(&a->win, cr, shot, e);
}

struct rs_core *rs_app_side_core(rs_app *a, int side, const struct rs_door **door)
{
    if (side == 0) {
        *door = a->door;
        return a->core;
    }
    *door = a->cmp ? a->cmp->door : NULL;
    return a->cmp ? a->cmp->core : NULL;
}
