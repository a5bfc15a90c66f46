/*
 * app.c — app: the debugger window's main loop: events and the --actions
 * list to commands, and the frames.
 *
 * Every input becomes a command (commands.c maps the keys, mouse.c the
 * mouse), applied to the debugger or run by its row of the command table
 * (app_view.c for what is shown). A move that needs the whole frame rendered (to the end, a slip toggled, F5 on a
 * long frame) goes to a render job on its own thread (app_job.c, worker.c)
 * while the window keeps answering, and shows its progress.
 * The loop sleeps in SDL_WaitEventTimeout while nothing runs, and redraws
 * only when an action, a tick, the pointer or the window changed something,
 * and then only what changed (rs_draw_window_changes).
 */
#include <stdio.h>

#include "app/app_internal.h"
#include "draw/layout.h"
#include "draw/layout_report.h"
#include "draw/text.h"

#define FRAME_S (1.0 / 60) /* a running debugger's frame: ticks come this often */
#define MAX_TICK_S 0.1     /* longest time one tick may account for */
#define FULL_SLICE_MS 12.0 /* time a full-speed run takes per frame, leaving some for drawing */
#define FULL_CHUNK_S 2e-4  /* host seconds per slice: RS_DBG_SPEED_FULL·2e-4 = 20000 sub-steps */
#define WATCH_MS 100       /* longest idle sleep while the scene file is watched: a save shows this soon */

/* ---- actions ------------------------------------------------------------------- */

/* The row of the table that runs command id in the window. */
static const rs_command *row_of(rs_cmd_id id)
{
    for (int i = 0; i < rs_ncommands; i++)
        if (rs_commands[i].id == id && (rs_commands[i].hosts & RS_HOST_WINDOW))
            return &rs_commands[i];
    return NULL;
}

int rs_app_input(rs_app *a, const rs_input *in)
{
    a->dirty = 1;
    rs_app_clear_message(a);
    const int answers_quit = a->view.confirm_quit;
    a->view.confirm_quit = 0; /* any other key than a second Esc means stay */
    if (answers_quit && in->id == RS_CMD_QUIT && in->index == 1) {
        a->quit = 1;
        return RS_OK;
    }
    if (answers_quit)
        return RS_OK; /* the key answered the question; it does nothing else */
    if (in->id == RS_CMD_DEBUGGER)
        return rs_app_apply_debugger(a, in);
    if (rs_app_compare_refuses(a, in->id))
        return RS_ERR_USAGE;
    const rs_command *c = row_of(in->id);
    const rs_status st = c ? c->run(a, in) : RS_OK;
    rs_app_compare_follow(a); /* the view's commands apply to both columns */
    return st;
}

int rs_app_apply(rs_app *a, const rs_action *act)
{
    const rs_input in = rs_input_of(*act);
    return rs_app_input(a, &in);
}

/* Applies the --actions list, word by word, as keys pressed one after the
 * other: a full-speed run a word starts (F5) goes on to where it stops before
 * the next word comes, as it has when the next key is pressed live, so that
 * a second F5 continues past the breakpoint the first one reached. Returns 0,
 * or 2 after printing the word that is not an action. */
int rs_app_apply_list(rs_app *a, const char *list)
{
    for (const char *p = list; p && *p;) {
        const char *end = strchr(p, ',');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        while (len && *p == ' ')
            p++, len--;
        while (len && p[len - 1] == ' ')
            len--;
        rs_input in;
        rs_error e;
        if (len) {
            if (rs_commands_parse_word(p, len, &in, &e) != RS_OK) {
                char m[sizeof e.msg * 2];
                rs_error_text(&e, rs_tr, m, sizeof m);
                rs_app_say(_("raystep: --actions: %s\n"), m);
                return 2;
            }
            if (rs_app_input(a, &in) != RS_OK && in.id != RS_CMD_QUIT) {
                rs_app_say(_("raystep: --actions: %.*s: %s\n"), (int)len, p,
                           a->msg.kind == APP_MSG_ERROR ? a->msg.text : "");
                return 2;
            }
            const rs_core_state *s = rs_app_state(a);
            if (s->running && !s->settings->animate) {
                a->door->tick(a->core, 1e9);
                rs_app_compare_follow(a);
            }
        }
        p = end ? end + 1 : NULL;
    }
    return 0;
}

/* A debugger action: a move that needs the frame's render waits for it. */
rs_status rs_app_apply_debugger(rs_app *a, const rs_input *in)
{
    const rs_action *act = &in->act;
    if (a->job.active)
        rs_worker_cancel(&a->job); /* the action replaces the render under way */
    if (rs_app_needs_job(a, act))
        return rs_app_start_job(a, act, 1);
    const rs_dbg_settings *set = rs_app_state(a)->settings;
    const int had = set->npixel;
    a->view.eq_scroll = 0; /* the equations follow the loop again */
    rs_status st = rs_app_debugger_apply(a, act);
    set = rs_app_state(a)->settings;
    if (st != RS_OK)
        rs_app_message_error(a, &rs_app_state(a)->error);
    else if (act->kind == RS_ACT_BREAK_PIXEL) {
        /* say which way the toggle went: a removed marker is easy to miss */
        const rs_view *v = &a->view;
        int x = act->x, y = act->y;
        if (set->npixel > had) {
            x = set->pixel[set->npixel - 1].x;
            y = set->pixel[set->npixel - 1].y;
        } else if (x < 0) {
            x = rs_app_state(a)->progress.x;
            y = rs_app_state(a)->progress.y;
        }
        if (set->npixel > had)
            rs_app_message(a, APP_MSG_BREAKPOINT, RS_TR(v, "breakpoint set at (%d, %d)"), x, y);
        else
            rs_app_message(a, APP_MSG_BREAKPOINT, RS_TR(v, "breakpoint at (%d, %d) removed"), x, y);
    }
    return st;
}

/* ---- events -------------------------------------------------------------------- */

/* An action from the keyboard or the mouse: a move that needs the frame's
 * render starts it on its own thread. While one runs, the mouse's view
 * actions (orbit, zoom, pan) apply and a click in the picture stops it;
 * keys stop it before they get here. */
static void submit(rs_app *a, const rs_input *in)
{
    const int view = in->id != RS_CMD_DEBUGGER && in->id != RS_CMD_QUIT;
    if (a->job.active && !view) {
        rs_app_stop_job(a);
        return;
    }
    if (!a->view.confirm_quit && in->id == RS_CMD_DEBUGGER && rs_app_needs_job(a, &in->act)) {
        a->dirty = 1;
        rs_app_clear_message(a);
        rs_app_start_job(a, &in->act, 0);
        return;
    }
    rs_app_input(a, in);
}

/* Every event that means something becomes an action; the pointer's
 * position is also kept in the view, for the equations' tooltips. */
static void handle(rs_app *a, const SDL_Event *ev)
{
    rs_input in;
    int lw, lh;
    double scale;
    rs_window_size(&a->win, &lw, &lh, &scale);
    switch (ev->type) {
    case SDL_QUIT: a->quit = 1; return;
    case SDL_KEYDOWN:
        if (a->job.active) {
            rs_app_stop_job(a);
            return;
        }
        if (rs_app_state(a)->running && !rs_app_state(a)->settings->animate) {
            /* a full-speed run stops at any key, which does nothing else */
            rs_action pause = {.kind = RS_ACT_PAUSE, .x = -1, .y = -1, .index = -1};
            rs_app_apply(a, &pause);
            return;
        }
        if (rs_commands_key(ev, RS_HOST_WINDOW, &in))
            submit(a, &in);
        return;
    case SDL_WINDOWEVENT:
        if (ev->window.event == SDL_WINDOWEVENT_LEAVE)
            a->view.hover = 0;
        a->dirty = 1; /* resized, exposed, restored...: draw again, all of it */
        rs_redraw_reset(&a->redraw);
        return;
    default: break;
    }
    SDL_Event local = *ev;
    if (a->cmp) /* the pointer in the column it is over, laid out as a window of its own */
        rs_app_compare_event(a, &local, &lw, &lh);
    ev = &local;
    if (rs_pointer_map(&a->ptr, ev, &a->view, lw, lh, &in))
        submit(a, &in);
    if (ev->type == SDL_MOUSEMOTION) {
        a->view.hover = 1;
        a->view.mouse_x = a->ptr.x;
        a->view.mouse_y = a->ptr.y;
        a->dirty = 1;
    }
}

/* ---- frames ------------------------------------------------------------------- */

/* The error map, the side-by-side numbers and the cost map, when shown,
 * brought up to date; a failure shows in the status bar and turns the view
 * off. */
static void refresh_accuracy(rs_app *a)
{
    rs_view *v = &a->view;
    char err[640] = "";
    v->error_map = NULL;
    v->compare[0] = v->compare[1] = NULL;
    const rs_core_state *s = rs_app_state(a);
    if (v->error_view && rs_accuracy_view_map(&a->acc, a->door, a->o.scene, a->generation, s->reading,
                                              s->formula, err, sizeof err) == 0)
        v->error_map = a->acc.map;
    else if (v->error_view)
        v->error_view = 0;
    const int x = s->progress.x, y = s->progress.y;
    if (v->eq_compare && x >= 0 &&
        rs_accuracy_view_numbers(&a->acc, a->door, a->core, a->o.scene, a->generation, x, y, err,
                                 sizeof err) == 0) {
        for (int i = 0; i < 2; i++) {
            v->compare[i] = &a->acc.num[i];
            v->compare_name[i] = rs_precision_name(a->acc.num_prec[i]);
        }
    } else if (v->eq_compare && x >= 0) {
        v->eq_compare = 0;
    }
    v->cost_map = NULL;
    v->cost_counting = 0;
    if (v->cost_view && rs_cost_view_map(&a->cost, a->door, a->core, a->generation, err, sizeof err) == 0) {
        v->cost_map = a->cost.valid ? &a->cost.map : NULL;
        v->cost_counting = a->cost.counting;
        v->cost_percent = a->cost.counting ? rs_cost_view_percent(&a->cost) : 0;
    } else if (v->cost_view) {
        v->cost_view = 0;
    } else {
        rs_cost_view_cancel(&a->cost); /* the view left: its count is not wanted */
    }
    if (err[0])
        rs_app_message(a, APP_MSG_ERROR, "%s", err);
}

/* Draws what changed in the window since the last frame and presents it;
 * with shot, also writes it as a PNG file. A new surface (the first frame,
 * a new size) starts from nothing, so it is drawn whole. */
rs_status rs_app_draw(rs_app *a, const char *shot, rs_error *e)
{
    cairo_t *cr = rs_window_begin(&a->win);
    if (!cr)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for the window");
    if (a->win.fresh)
        rs_redraw_reset(&a->redraw);
    a->win.fresh = 0;
    int lw, lh;
    const Uint64 t0 = SDL_GetPerformanceCounter();
    rs_window_size(&a->win, &lw, &lh, &a->view.device_scale);
    /* the window's text size as drawing sets it, so that a click finds the
     * pixel where the picture was drawn (rs_pick_pixel reads the view) */
    a->view.window_em = rs_text_em_of_window(lw, lh);
    if (a->cmp) { /* raystep compare: both columns, drawn whole */
        rs_app_update_note(a);
        const rs_status st = rs_app_compare_draw(a, cr, lw, lh, shot, e);
        a->frames++;
        a->dirty = 0;
        return st;
    }
    refresh_accuracy(a);
    rs_app_update_note(a);
    rs_rect changed[RS_REDRAW_RECTS];
    const int n = rs_draw_window_changes(cr, lw, lh, &a->view, &a->redraw, changed, RS_REDRAW_RECTS);
    /* the layout report first: a screenshot whose report fails is not written */
    rs_status st = shot && a->o.layout_json ? rs_layout_report_window(a->o.layout_json, lw, lh, &a->view, e) : RS_OK;
    const rs_status end = rs_window_end_rects(&a->win, cr, changed, n, st == RS_OK ? shot : NULL, e);
    st = st == RS_OK ? end : st;
    a->frames++;
    a->dirty = 0;
    /* shown in the next frame; screenshots leave it out so they can be compared */
    if (!a->o.screenshot)
        a->view.frame_ms = rs_app_ms_since(t0);
    return st;
}

int rs_app_iterate(rs_app *a, int wait_ms)
{
    SDL_Event ev;
    /* Idle, sleep until an event; running, until the next frame is due, so
     * that a slow run neither spins nor answers keys late. */
    const double since = (double)(SDL_GetPerformanceCounter() - a->last) /
                         (double)SDL_GetPerformanceFrequency();
    int wait = a->dirty || wait_ms == 0      ? 0
               : rs_app_state(a)->running || a->job.active || a->cost.counting
                   ? (int)(1e3 * (FRAME_S - since))
               : wait_ms < 0            ? (a->watch.fd >= 0 ? WATCH_MS : 500)
                                        : wait_ms;
    if (wait > 0 && SDL_WaitEventTimeout(&ev, wait))
        handle(a, &ev);
    while (!a->quit && SDL_PollEvent(&ev))
        handle(a, &ev);
    if (rs_watch_saved(&a->watch))
        rs_app_reload(a);
    if (rs_worker_ready(&a->job))
        rs_app_collect_job(a);
    else if (a->job.active)
        a->dirty = 1; /* the progress moves on */
    if (a->cost.counting)
        a->dirty = 1; /* the count's progress, or its map, to show */
    const Uint64 now = SDL_GetPerformanceCounter();
    const rs_core_state *s = rs_app_state(a);
    if (s->running && !s->settings->animate) {
        /* full speed: short slices until the frame's time is used, so that
         * keys are still read between frames */
        while (s->running && rs_app_ms_since(now) < FULL_SLICE_MS)
            a->door->tick(a->core, FULL_CHUNK_S);
        a->dirty = 1;
    } else if (s->running) {
        /* the first tick of a run starts the clock, so idle time does not count */
        double dt = a->was_running ? (double)(now - a->last) / (double)SDL_GetPerformanceFrequency() : 0;
        if (a->door->tick(a->core, dt > MAX_TICK_S ? MAX_TICK_S : dt) || !s->running)
            a->dirty = 1;
    }
    a->was_running = s->running;
    a->last = now;
    if (a->dirty && !a->quit) {
        rs_error e;
        if (rs_app_draw(a, NULL, &e) != RS_OK)
            rs_app_report(&e);
    }
    return !a->quit;
}
