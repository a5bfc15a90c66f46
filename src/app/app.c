/*
 * app.c — app: the debugger window's main loop (its options: app_opts.c):
 * events to actions, view actions, the status note, redraws, screenshots and the
 * window benchmark.
 *
 * Layer: app (SDL2 + cairo). Depends on app.h, window.h, keys.h,
 * core/debugger.h, core/scene.h, draw/view.h, draw/layout.h.
 *
 * Every input becomes an rs_action (keys.c maps keys and the mouse), applied
 * to the debugger or, for view actions, to the rs_view here. A move that
 * needs the whole frame rendered (to the end, a slip toggled, F5 on a long
 * frame) goes to a render job on its own thread (worker.c) while the window
 * keeps answering, and shows its progress.
 * The loop sleeps in SDL_WaitEventTimeout while nothing runs, and redraws
 * only when an action, a tick, the pointer or the window changed something,
 * and then only what changed (rs_draw_window_changes).
 */
#include "app/app.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "app/accuracy_view.h"
#include "app/app_opts.h"
#include "app/keys.h"
#include "app/save.h"
#include "app/watch.h"
#include "app/window.h"
#include "app/worker.h"
#include "core/debugger.h"
#include "core/scene.h"
#include "core/utf8.h"
#include "draw/layout.h"
#include "draw/view.h"

#define DEFAULT_W 1280
#define DEFAULT_H 720
#define FRAME_S (1.0 / 60) /* a running debugger's frame: ticks come this often */
#define MAX_TICK_S 0.1     /* longest time one tick may account for */
#define FULL_SLICE_MS 12.0 /* time a full-speed run takes per frame, leaving some for drawing */
#define FULL_CHUNK_S 2e-4  /* host seconds per slice: RS_DBG_SPEED_FULL·2e-4 = 20000 sub-steps */
#define PI 3.14159265358979323846
#define WATCH_MS 100       /* longest idle sleep while the scene file is watched: a save shows this soon */

struct rs_app {
    app_opts o;
    rs_scene scene;
    rs_debugger dbg;
    rs_view view;
    rs_window win;
    rs_redraw redraw; /* what the last frame was drawn from: the next draws only what changed */
    int dirty;     /* something changed since the last frame */
    int quit;
    int frames;
    int was_running;
    Uint64 last;   /* performance counter at the last tick */
    rs_pointer ptr; /* clicks and drags in progress */
    char note[640];  /* the status bar's run-state text */
    char error[512]; /* why the last action failed, until the next one */
    char said[160];  /* what the last breakpoint action did, until the next action */
    char told[640];  /* what the last export wrote, or why not, until the next action */
    long long mark;  /* position marked for a range export (Ctrl+M), −1 if none */
    rs_watch watch;  /* the scene file's folder: a save reloads the scene */
    char reload_error[640]; /* why the file as saved is not shown, until a save fixes it */
    long generation;        /* scene reloads so far: what the accuracy views were made of */
    rs_accuracy_view acc;   /* the error map (Shift+H) and the side-by-side numbers (C) */
    int hand_to;            /* Shift+P: the precision the window goes on in; −1 while it stays */
    const char *actions_left; /* the --actions after the one that handed the window over */
    rs_worker job;   /* the full-speed render under way, if job.active */
    rs_image frame;  /* the last one finished: dbg.frame while its reading is shown */
};

static double ms_since(Uint64 t0)
{
    return 1e3 * (double)(SDL_GetPerformanceCounter() - t0) / (double)SDL_GetPerformanceFrequency();
}

/* ---- the status note ------------------------------------------------------------ */

/* Appends one item to the list in b (n bytes, *at used): the heading before
 * the first item, a comma before the others. Output that does not fit is cut. */
static void item(const rs_view *v, char *b, size_t n, size_t *at, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;
static void item(const rs_view *v, char *b, size_t n, size_t *at, const char *fmt, ...)
{
    int w = snprintf(b + *at, n - *at, "%s", *at ? ", " : RS_TR(v, " · break: "));
    if (w > 0 && (size_t)w < n - *at)
        *at += (size_t)w;
    va_list ap;
    va_start(ap, fmt);
    w = vsnprintf(b + *at, n - *at, fmt, ap);
    va_end(ap);
    if (w > 0 && (size_t)w < n - *at)
        *at += (size_t)w;
}

/* Appends the armed breakpoints to the note: " · break: (3, 9), hit 1, edge". */
static void breaks_note(const rs_app *a, char *b, size_t n)
{
    const rs_debugger *d = &a->dbg;
    const rs_view *v = &a->view;
    size_t at = 0;
    for (int i = 0; i < d->npixel && i < 4; i++)
        item(v, b, n, &at, "(%d, %d)", d->pixel[i].x, d->pixel[i].y);
    if (d->npixel > 4)
        item(v, b, n, &at, "+%d", d->npixel - 4);
    for (int k = 0; k < RS_DBG_HIT_BREAKS; k++)
        if (d->hit_mask >> k & 1u)
            item(v, b, n, &at, RS_TR(v, "hit %d"), k);
    if (d->on_edge)
        item(v, b, n, &at, "%s", RS_TR(v, "edge"));
    if (d->on_neg_root)
        item(v, b, n, &at, "s < 0");
    if (d->on_nan)
        item(v, b, n, &at, "NaN");
}

/* What the debugger is doing, in the view's language, for the status bar. */
static void update_note(rs_app *a)
{
    const rs_debugger *d = &a->dbg;
    const rs_view *v = &a->view;
    char *b = a->note;
    const size_t n = sizeof a->note;
    int k = d->stop_object;
    if (a->reload_error[0]) {
        snprintf(b, n, "%s", a->reload_error);
    } else if (a->error[0]) {
        snprintf(b, n, "%s", a->error);
    } else if (a->said[0]) {
        snprintf(b, n, "%s", a->said);
    } else if (a->told[0]) {
        snprintf(b, n, "%s", a->told);
    } else if (v->confirm_quit) {
        snprintf(b, n, "%s", RS_TR(v, "quit? Esc again quits, any other key stays"));
    } else if (a->job.active) {
        snprintf(b, n, RS_TR(v, "rendering the frame at full speed: %d%% (any key stops)"),
                 (int)(100LL * rs_worker_rows_done(&a->job) / (a->job.rows > 0 ? a->job.rows : 1)));
    } else if (d->running && !d->animate) {
        snprintf(b, n, "%s", RS_TR(v, "running at full speed: any key stops"));
    } else if (d->running) {
        snprintf(b, n, RS_TR(v, "animating, %g sub-steps/s (+ and - change it)"),
                 d->speed);
    } else {
        switch (d->stop) {
        case RS_STOP_PAUSED: snprintf(b, n, "%s", RS_TR(v, "paused")); break;
        case RS_STOP_FRAME_END:
            snprintf(b, n, "%s", RS_TR(v, "frame complete"));
            break;
        case RS_STOP_PIXEL:
            snprintf(b, n, RS_TR(v, "breakpoint: pixel (%d, %d)"),
                     d->st.x, d->st.y);
            break;
        case RS_STOP_HIT:
            snprintf(b, n, RS_TR(v, "breakpoint: object %d hit"),
                     k);
            break;
        case RS_STOP_EDGE:
            snprintf(b, n, "%s", RS_TR(v, "breakpoint: silhouette edge"));
            break;
        case RS_STOP_NEG_ROOT:
            snprintf(b, n,
                     RS_TR(v, "breakpoint: object %d has a root s < 0 (behind the observer)"),
                     k);
            break;
        case RS_STOP_NAN: snprintf(b, n, "%s", RS_TR(v, "breakpoint: NaN")); break;
        default:
            snprintf(b, n, RS_TR(v, "%g sub-steps/s"),
                     d->speed);
            break;
        }
    }
    breaks_note(a, b + strlen(b), n - strlen(b));
    if (a->mark >= 0 && strlen(b) + 40 < n) {
        rs_stepper *st = &a->dbg.st;
        const long long p = rs_stepper_pixel_at(st, a->mark > 0 ? a->mark - 1 : 0);
        snprintf(b + strlen(b), n - strlen(b), RS_TR(v, " · mark: (%lld, %lld)"),
                 p % st->cam.d.Tx, p / st->cam.d.Tx);
    }
    a->view.note = a->note;
}

/* ---- view actions ------------------------------------------------------------- */

static rs_rect panel_of(rs_app *a, int panel)
{
    int lw, lh;
    double scale;
    rs_window_size(&a->win, &lw, &lh, &scale);
    return rs_layout_view_panel(&a->view, lw, lh, panel);
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

/* The window's export settings, for the frame as shown now. */
static rs_save save_of(rs_app *a)
{
    int lw, lh;
    double scale;
    rs_window_size(&a->win, &lw, &lh, &scale);
    rs_save s = {a->o.scene, a->o.export_dir, a->o.export_format, &a->dbg, &a->view, lw, lh,
                 scale > 0 ? scale : 1};
    return s;
}

/* Ctrl+M, Ctrl+S, Ctrl+Shift+S: mark, export the frame, export the range.
 * The status bar says what was written, or why not (a->told). */
static rs_status apply_export(rs_app *a, const rs_action *act)
{
    const rs_view *v = &a->view;
    rs_save s = save_of(a);
    rs_status st = RS_OK;
    switch (act->kind) {
    case RS_ACT_MARK:
        a->mark = a->mark == a->dbg.st.pos ? -1 : a->dbg.st.pos;
        snprintf(a->told, sizeof a->told, "%s",
                 a->mark < 0 ? RS_TR(v, "mark removed")
                             : RS_TR(v, "marked: Ctrl+Shift+S exports from here to where you stop"));
        break;
    case RS_ACT_EXPORT_FRAME:
        st = rs_save_frame(&s, a->told, sizeof a->told);
        break;
    default:
        if (a->mark < 0) {
            snprintf(a->told, sizeof a->told, "%s",
                     RS_TR(v, "no mark: Ctrl+M marks where the range starts"));
            st = RS_ERR_USAGE;
        } else {
            st = rs_save_range(&s, a->mark, a->dbg.st.pos, a->told, sizeof a->told);
        }
        break;
    }
    if (st != RS_OK) { /* shown as the failure it is, and reported by --actions */
        snprintf(a->error, sizeof a->error, "%.*s", (int)sizeof a->error - 1, a->told);
        a->told[0] = '\0';
    }
    return st;
}

/* Applies an action that only changes what is shown. */
static void apply_view(rs_app *a, const rs_action *act)
{
    rs_view *v = &a->view;
    const rs_stepper *st = &a->dbg.st;
    rs_rect img = panel_of(a, RS_PANEL_IMAGE);
    switch (act->kind) {
    case RS_ACT_IMAGE_ZOOM: {
        double mx = act->mx >= 0 ? act->mx : img.x + img.w / 2;
        double my = act->my >= 0 ? act->my : img.y + img.h / 2;
        if (act->factor > 0)
            rs_view_zoom_at(v, img, mx, my, act->factor);
        break;
    }
    case RS_ACT_IMAGE_PAN: {
        rs_rect pic;
        double cell;
        if (!rs_image_place(v, img, &pic, &cell) || cell <= 0)
            break;
        if (v->pan_x < 0 || v->pan_y < 0) {
            v->pan_x = st->cam.d.Tx / 2.0;
            v->pan_y = st->cam.d.Ty / 2.0;
        }
        v->pan_x = clamp(v->pan_x - act->dx / cell, 0, st->cam.d.Tx);
        v->pan_y = clamp(v->pan_y - act->dy / cell, 0, st->cam.d.Ty);
        break;
    }
    case RS_ACT_IMAGE_FIT:
        v->zoom = 1;
        v->pan_x = v->pan_y = -1;
        break;
    case RS_ACT_ORBIT:
        v->yaw = fmod(v->yaw + act->dx, 2 * PI);
        v->pitch = clamp(v->pitch + act->dy, -(PI / 2 - 0.01), PI / 2 - 0.01);
        break;
    case RS_ACT_SCHEMATIC_ZOOM:
        if (act->factor > 0)
            v->distance = clamp(v->distance * act->factor, 0.25, 16);
        break;
    case RS_ACT_VIEW_RESET:
        rs_view_preset(v, RS_PRESET_BEHIND);
        v->zoom = 1;
        v->pan_x = v->pan_y = -1;
        break;
    case RS_ACT_VIEW_PRESET:
        rs_view_preset(v, act->index >= 0 ? act->index : ((int)v->preset + 1) % RS_PRESET_COUNT);
        break;
    case RS_ACT_FONT_LARGER: rs_view_font_step(v, +1); break;
    case RS_ACT_FONT_SMALLER: rs_view_font_step(v, -1); break;
    case RS_ACT_FONT_RESET: rs_view_font_step(v, 0); break;
    case RS_ACT_FULLSCREEN: rs_window_fullscreen(&a->win, !a->win.fullscreen); break;
    case RS_ACT_THEME: v->theme = (rs_theme_id)((v->theme + 1) % RS_THEME_COUNT); break;
    case RS_ACT_HELP: v->show_help = !v->show_help; break;
    case RS_ACT_MAXIMIZE: {
        int p = act->index;
        if (p < 0 && v->maximized < 0) {
            int lw, lh;
            double scale;
            rs_window_size(&a->win, &lw, &lh, &scale);
            p = v->hover ? rs_layout_view_hit(v, lw, lh, v->mouse_x, v->mouse_y) : -1;
            if (p < 0 || p >= RS_PANEL_STATUS)
                p = RS_PANEL_SCHEMATIC; /* the panel a projector most needs large */
        }
        v->maximized = p < 0 || p >= RS_PANEL_STATUS || p == v->maximized ? -1 : p;
        break;
    }
    case RS_ACT_EQ_SCROLL:
        v->eq_scroll = clamp(v->eq_scroll + act->dy, -RS_EQ_MAX_LINES, RS_EQ_MAX_LINES);
        break;
    case RS_ACT_EQ_EXPAND: v->eq_expand = !v->eq_expand; break;
    case RS_ACT_ERROR_VIEW: v->error_view = !v->error_view; break;
    case RS_ACT_EQ_COMPARE: v->eq_compare = !v->eq_compare; break;
    case RS_ACT_BOXES: v->show_boxes = !v->show_boxes; break;
    case RS_ACT_LANGUAGE:
        v->lang = (v->lang + 1) % rs_lang_count();
        rs_lang_set(v->lang); /* messages formatted outside the panels follow */
        break;
    case RS_ACT_QUIT:
        /* Esc backs out of the overlay, fullscreen and a maximised panel
         * before it closes, and asks first when there is a scan to lose */
        if (act->index == 1 && v->show_help)
            v->show_help = 0;
        else if (act->index == 1 && a->win.fullscreen)
            rs_window_fullscreen(&a->win, 0);
        else if (act->index == 1 && v->maximized >= 0)
            v->maximized = -1;
        else if (act->index == 1 && st->pos > 0 && !v->confirm_quit)
            v->confirm_quit = 1;
        else
            a->quit = 1;
        break;
    default: break;
    }
}

/* Shift+P: the window goes on in the next precision's build, or the one
 * named (precision:quad): the loop ends here, and rs_app_main hands the
 * window over (hand_over). */
static rs_status apply_precision(rs_app *a, const rs_action *act)
{
    if (!rs_prec_builds) {
        snprintf(a->error, sizeof a->error, "%s", RS_TR(&a->view, "this program holds one precision only"));
        return RS_ERR_USAGE;
    }
    const int here = rs_prec_current();
    const int to = act->index >= 0 && act->index < RS_PREC_COUNT ? act->index : (here + 1) % RS_PREC_COUNT;
    if (to != here) {
        a->hand_to = to;
        a->quit = 1;
    }
    return RS_OK;
}

/* ---- full-speed renders ------------------------------------------------------ */

/* F5 on a long frame with no breakpoint armed: nothing can stop the run
 * before the end, so it is the frame's render, and the end at once. */
static int full_run(const rs_app *a, const rs_action *act)
{
    return act->kind == RS_ACT_CONTINUE && !rs_debugger_armed(&a->dbg) && rs_worker_long(&a->dbg);
}

/* 1 if act must wait for a render of the whole frame. */
static int needs_job(const rs_app *a, const rs_action *act)
{
    return rs_worker_wants(&a->dbg, act) || (full_run(a, act) && !a->dbg.frame);
}

/* Applies a debugger action, a full run as the jump to the end it is. */
static rs_status debugger_apply(rs_app *a, const rs_action *act)
{
    if (full_run(a, act) && a->dbg.frame) {
        const rs_action end = {.kind = RS_ACT_RUN_TO_END, .x = -1, .y = -1, .index = -1};
        const rs_status st = rs_debugger_apply(&a->dbg, &end);
        a->dbg.stop = RS_STOP_FRAME_END;
        return st;
    }
    return rs_debugger_apply(&a->dbg, act);
}

/* Puts a failed job's error where a failed action's goes. */
static void job_failed(rs_app *a, const rs_error *e)
{
    a->dbg.error = *e;
    rs_error_text(e, rs_tr, a->error, sizeof a->error);
}

/* Takes a finished job's frame (and a toggle's new reading), then makes the
 * move it was started for. */
static rs_status collect_job(rs_app *a)
{
    const rs_action act = a->job.act;
    const int rebuild = a->job.rebuild;
    rs_error e;
    a->dirty = 1;
    rs_redraw_reset(&a->redraw); /* perhaps a new stepper, where the old one was */
    rs_status st = rs_worker_collect(&a->job, &a->dbg, &a->frame, &e);
    if (st != RS_OK)
        job_failed(a, &e);
    else if (!rebuild && (st = debugger_apply(a, &act)) != RS_OK)
        rs_error_text(&a->dbg.error, rs_tr, a->error, sizeof a->error);
    return st;
}

/* Starts the job act needs: on its own thread if `here` is 0 and the frame
 * is long, else done before returning. */
static rs_status start_job(rs_app *a, const rs_action *act, int here)
{
    rs_error e;
    a->view.eq_scroll = 0; /* the equations follow the loop again */
    rs_status st = rs_worker_start(&a->job, &a->dbg, act, 0, here, &e);
    if (st != RS_OK)
        job_failed(a, &e);
    else if (!a->job.threaded)
        st = collect_job(a);
    return st;
}

/* A key or a click while a render runs stops it, as it stops a full-speed
 * run, and does nothing else. */
static void stop_job(rs_app *a)
{
    rs_worker_cancel(&a->job);
    a->dbg.stop = RS_STOP_PAUSED;
    a->dirty = 1;
}

int rs_app_apply(rs_app *a, const rs_action *act)
{
    a->dirty = 1;
    a->error[0] = '\0';
    const int asked = a->view.confirm_quit;
    a->view.confirm_quit = 0; /* any other key than a second Esc means stay */
    if (asked && act->kind == RS_ACT_QUIT && act->index == 1) {
        a->quit = 1;
        return RS_OK;
    }
    if (asked)
        return RS_OK; /* the key answered the question; it does nothing else */
    a->told[0] = '\0';
    a->said[0] = '\0';
    if (act->kind == RS_ACT_MARK || act->kind == RS_ACT_EXPORT_FRAME ||
        act->kind == RS_ACT_EXPORT_RANGE)
        return apply_export(a, act);
    if (act->kind == RS_ACT_PRECISION)
        return apply_precision(a, act);
    if (rs_action_is_view(act->kind)) {
        apply_view(a, act);
        return RS_OK;
    }
    if (a->job.active)
        rs_worker_cancel(&a->job); /* the action replaces the render under way */
    if (needs_job(a, act))
        return start_job(a, act, 1);
    const int had = a->dbg.npixel;
    a->view.eq_scroll = 0; /* the equations follow the loop again */
    rs_status st = debugger_apply(a, act);
    if (st != RS_OK)
        rs_error_text(&a->dbg.error, rs_tr, a->error, sizeof a->error);
    else if (act->kind == RS_ACT_BREAK_PIXEL) {
        /* say which way the toggle went: a removed marker is easy to miss */
        const rs_view *v = &a->view;
        int x = act->x, y = act->y;
        if (a->dbg.npixel > had) {
            x = a->dbg.pixel[a->dbg.npixel - 1].x;
            y = a->dbg.pixel[a->dbg.npixel - 1].y;
        } else if (x < 0) {
            rs_stepper_current(&a->dbg.st, &x, &y);
        }
        if (a->dbg.npixel > had)
            snprintf(a->said, sizeof a->said, RS_TR(v, "breakpoint set at (%d, %d)"), x, y);
        else
            snprintf(a->said, sizeof a->said, RS_TR(v, "breakpoint at (%d, %d) removed"), x, y);
    }
    return st;
}

/* ---- events -------------------------------------------------------------------- */

/* An action from the keyboard or the mouse: a move that needs the frame's
 * render starts it on its own thread. While one runs, the mouse's view
 * actions (orbit, zoom, pan) apply and a click in the picture stops it;
 * keys stop it before they get here. */
static void submit(rs_app *a, const rs_action *act)
{
    const int view = rs_action_is_view(act->kind) && act->kind != RS_ACT_QUIT;
    if (a->job.active && !view) {
        stop_job(a);
        return;
    }
    if (!a->view.confirm_quit && needs_job(a, act)) {
        a->dirty = 1;
        a->error[0] = a->told[0] = a->said[0] = '\0';
        start_job(a, act, 0);
        return;
    }
    rs_app_apply(a, act);
}

/* Every event that means something becomes an action; the pointer's
 * position is also kept in the view, for the equations' tooltips. */
static void handle(rs_app *a, const SDL_Event *ev)
{
    rs_action act;
    int lw, lh;
    double scale;
    rs_window_size(&a->win, &lw, &lh, &scale);
    switch (ev->type) {
    case SDL_QUIT: a->quit = 1; return;
    case SDL_KEYDOWN:
        if (a->job.active) {
            stop_job(a);
            return;
        }
        if (a->dbg.running && !a->dbg.animate) {
            /* a full-speed run stops at any key, which does nothing else */
            rs_action pause = {.kind = RS_ACT_PAUSE, .x = -1, .y = -1, .index = -1};
            rs_app_apply(a, &pause);
            return;
        }
        if (rs_keys_map(ev, &act))
            submit(a, &act);
        return;
    case SDL_WINDOWEVENT:
        if (ev->window.event == SDL_WINDOWEVENT_LEAVE)
            a->view.hover = 0;
        a->dirty = 1; /* resized, exposed, restored...: draw again, all of it */
        rs_redraw_reset(&a->redraw);
        return;
    default: break;
    }
    if (rs_pointer_map(&a->ptr, ev, &a->view, lw, lh, &act))
        submit(a, &act);
    if (ev->type == SDL_MOUSEMOTION) {
        a->view.hover = 1;
        a->view.mouse_x = a->ptr.x;
        a->view.mouse_y = a->ptr.y;
        a->dirty = 1;
    }
}

/* ---- live reload ---------------------------------------------------------------- */

/* The pixel and the sub-step within it of a debugger, so that a reloaded
 * scene opens where the old one was. */
typedef struct place {
    int x, y;         /* pixel of the last sub-step executed; x < 0 at position 0 */
    long long within; /* sub-steps of that pixel executed */
} place;

static place place_of(const rs_stepper *st)
{
    place p = {-1, -1, 0};
    rs_stepper_current(st, &p.x, &p.y);
    if (p.x >= 0)
        p.within = st->pos - rs_stepper_pixel_begin(st, p.x, p.y);
    return p;
}

/* The same place in another stepper: the same pixel (if the new screen has
 * it) and as many of its sub-steps as it still has. */
static void go_to_place(rs_stepper *st, place p)
{
    if (p.x < 0 || p.x >= st->cam.d.Tx || p.y >= st->cam.d.Ty)
        return;
    long long steps = rs_stepper_pixel_steps(st, p.x, p.y);
    rs_stepper_seek(st, rs_stepper_pixel_begin(st, p.x, p.y) + (p.within < steps ? p.within : steps));
}

/* Reads the scene file again after a save. A scene that parses and builds a
 * camera replaces the one shown, at the same pixel and sub-step, with the
 * same reading, breakpoints, speed and view. One that does not leaves the
 * last good scene on screen and its error (file:line:col: message) in the
 * status bar until a later save is good. */
static void reload(rs_app *a)
{
    rs_scene ns;
    rs_error e;
    a->dirty = 1;
    rs_redraw_reset(&a->redraw); /* the same stepper, another scene in it */
    if (a->job.active)
        stop_job(a); /* it reads the scene about to be replaced */
    rs_status st = rs_scene_load(&ns, a->o.scene, &e);
    if (st == RS_OK) {
        /* The old scene and debugger are kept aside until the new ones work. */
        const rs_scene old_scene = a->scene;
        const rs_debugger old = a->dbg;
        const place at = place_of(&old.st);
        a->scene = ns;
        st = rs_debugger_init(&a->dbg, &a->scene, old.reading, old.formula, &e);
        if (st != RS_OK) {
            rs_scene_free(&a->scene);
            a->scene = old_scene;
            a->dbg = old;
        } else {
            rs_debugger *d = &a->dbg;
            d->running = old.running;
            d->animate = old.animate;
            d->speed = old.speed;
            d->npixel = old.npixel;
            memcpy(d->pixel, old.pixel, sizeof d->pixel);
            d->hit_mask = old.hit_mask;
            d->on_edge = old.on_edge;
            d->on_neg_root = old.on_neg_root;
            d->on_nan = old.on_nan;
            go_to_place(&d->st, at);
            rs_debugger old_dbg = old;
            rs_debugger_free(&old_dbg);
            rs_scene old_s = old_scene;
            rs_scene_free(&old_s);
            if (a->mark > d->st.total)
                a->mark = -1;
            a->reload_error[0] = '\0';
            a->generation++;
            return;
        }
    }
    if (!e.file[0])
        snprintf(e.file, sizeof e.file, "%s", a->o.scene);
    char line[1024], shown[560];
    rs_error_format_tr(&e, rs_tr, line, sizeof line);
    rs_utf8_escape(line, strlen(line), shown, sizeof shown);
    snprintf(a->reload_error, sizeof a->reload_error, RS_TR(&a->view, "%s (the last good scene is shown)"),
             shown);
}

/* ---- frames ------------------------------------------------------------------- */

/* The error map and the side-by-side numbers, when shown, brought up to
 * date; a failure shows in the status bar and turns the view off. */
static void refresh_accuracy(rs_app *a)
{
    rs_view *v = &a->view;
    char err[640] = "";
    v->error_map = NULL;
    v->compare[0] = v->compare[1] = NULL;
    if (v->error_view && rs_accuracy_view_map(&a->acc, a->o.scene, a->generation, a->dbg.reading,
                                              a->dbg.formula, err, sizeof err) == 0)
        v->error_map = a->acc.map;
    else if (v->error_view)
        v->error_view = 0;
    int x, y;
    rs_stepper_current(&a->dbg.st, &x, &y);
    if (v->eq_compare && x >= 0 &&
        rs_accuracy_view_numbers(&a->acc, a->o.scene, a->generation, a->dbg.reading,
                                 a->dbg.formula, x, y, err, sizeof err) == 0) {
        for (int i = 0; i < 2; i++) {
            v->compare[i] = &a->acc.num[i];
            v->compare_name[i] = rs_precision_name(a->acc.num_prec[i]);
        }
    } else if (v->eq_compare && x >= 0) {
        v->eq_compare = 0;
    }
    if (err[0])
        snprintf(a->error, sizeof a->error, "%.*s", (int)sizeof a->error - 1, err);
}

/* Draws what changed in the window since the last frame and presents it;
 * with shot, also writes it as a PNG file. A new surface (the first frame,
 * a new size) starts from nothing, so it is drawn whole. */
static rs_status draw(rs_app *a, const char *shot, rs_error *e)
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
    refresh_accuracy(a);
    update_note(a);
    rs_rect changed[RS_REDRAW_RECTS];
    const int n = rs_draw_window_changes(cr, lw, lh, &a->view, &a->redraw, changed, RS_REDRAW_RECTS);
    rs_status st = rs_window_end_rects(&a->win, cr, changed, n, shot, e);
    a->frames++;
    a->dirty = 0;
    /* shown in the next frame; screenshots leave it out so they can be compared */
    if (!a->o.screenshot)
        a->view.frame_ms = 1e3 * (double)(SDL_GetPerformanceCounter() - t0) /
                           (double)SDL_GetPerformanceFrequency();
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
               : a->dbg.running || a->job.active ? (int)(1e3 * (FRAME_S - since))
               : wait_ms < 0            ? (a->watch.fd >= 0 ? WATCH_MS : 500)
                                        : wait_ms;
    if (wait > 0 && SDL_WaitEventTimeout(&ev, wait))
        handle(a, &ev);
    while (!a->quit && SDL_PollEvent(&ev))
        handle(a, &ev);
    if (rs_watch_saved(&a->watch))
        reload(a);
    if (rs_worker_ready(&a->job))
        collect_job(a);
    else if (a->job.active)
        a->dirty = 1; /* the progress moves on */
    const Uint64 now = SDL_GetPerformanceCounter();
    if (a->dbg.running && !a->dbg.animate) {
        /* full speed: short slices until the frame's time is used, so that
         * keys are still read between frames */
        while (a->dbg.running && ms_since(now) < FULL_SLICE_MS)
            rs_debugger_tick(&a->dbg, FULL_CHUNK_S);
        a->dirty = 1;
    } else if (a->dbg.running) {
        /* the first tick of a run starts the clock, so idle time does not count */
        double dt = a->was_running ? (double)(now - a->last) / (double)SDL_GetPerformanceFrequency() : 0;
        if (rs_debugger_tick(&a->dbg, dt > MAX_TICK_S ? MAX_TICK_S : dt) || !a->dbg.running)
            a->dirty = 1;
    }
    a->was_running = a->dbg.running;
    a->last = now;
    if (a->dirty && !a->quit) {
        rs_error e;
        if (draw(a, NULL, &e) != RS_OK)
            rs_app_report(&e);
    }
    return !a->quit;
}

/* ---- opening and closing ------------------------------------------------------ */

static const char NO_DISPLAY[] =
    N_("raystep: no display; try: xvfb-run -a build/raystep SCENE, or the CLI: "
       "raystep render SCENE -o out.png / raystep trace SCENE --pixel X,Y\n");

/* 1 if SDL can be expected to find a display: a driver was named, or an X11
 * or Wayland session is there. Elsewhere (macOS, Windows) SDL decides. */
static int display_expected(void)
{
#if defined(__unix__) && !defined(__APPLE__)
    return getenv("SDL_VIDEODRIVER") || getenv("DISPLAY") || getenv("WAYLAND_DISPLAY");
#else
    return 1;
#endif
}

/* The window's title: "raystep — lecture.scene". */
static void title_of(const char *path, char *buf, size_t n)
{
    const char *base = strrchr(path, '/');
    snprintf(buf, n, "raystep \u2014 %s", base ? base + 1 : path);
}

/* Applies the --actions list, word by word. Returns 0, or 2 after printing
 * the word that is not an action. */
static int apply_list(rs_app *a, const char *list)
{
    for (const char *p = list; p && *p;) {
        const char *end = strchr(p, ',');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        while (len && *p == ' ')
            p++, len--;
        while (len && p[len - 1] == ' ')
            len--;
        rs_action act;
        rs_error e;
        if (len) {
            if (rs_keys_parse_word(p, len, &act, &e) != RS_OK) {
                char m[sizeof e.msg * 2];
                rs_error_text(&e, rs_tr, m, sizeof m);
                fprintf(stderr, _("raystep: --actions: %s\n"), m);
                return 2;
            }
            if (rs_app_apply(a, &act) != RS_OK && act.kind != RS_ACT_QUIT) {
                fprintf(stderr, _("raystep: --actions: %.*s: %s\n"), (int)len, p, a->error);
                return 2;
            }
            if (a->hand_to >= 0) { /* the rest is applied in the next precision */
                a->actions_left = end ? end + 1 : NULL;
                return 0;
            }
        }
        p = end ? end + 1 : NULL;
    }
    return 0;
}

int rs_app_open(rs_app **out, int argc, char **argv)
{
    *out = NULL;
    rs_app *a = calloc(1, sizeof *a);
    if (!a) {
        fputs(_("raystep: out of memory\n"), stderr);
        return 1;
    }
    a->watch.fd = -1;
    a->hand_to = -1;
    rs_accuracy_view_init(&a->acc);
    int status = rs_app_parse_opts(&a->o, argc, argv);
    if (status) {
        free(a);
        return status;
    }
    rs_error e;
    char line[1024];
    if (rs_scene_load(&a->scene, a->o.scene, &e) != RS_OK) {
        rs_error_format_tr(&e, rs_tr, line, sizeof line);
        fprintf(stderr, "%s\n", line);
        free(a);
        return 2;
    }
    for (int i = 0; i < a->scene.nwarnings && i < RS_SCENE_WARNINGS; i++) {
        const rs_error *w = &a->scene.warnings[i].e;
        rs_error_text(w, rs_tr, line, sizeof line);
        fprintf(stderr, "%s:%d:%d: %s %s\n", a->scene.file, w->line, w->col, _("warning:"), line);
    }
    const rs_status dst = rs_debugger_init(&a->dbg, &a->scene, a->o.reading, a->o.formula, &e);
    if (dst != RS_OK) {
        rs_error_format_tr(&e, rs_tr, line, sizeof line);
        fprintf(stderr, "%s\n", line);
        rs_scene_free(&a->scene);
        free(a);
        return dst == RS_ERR_NOMEM ? 1 : 2; /* memory, as render says it; else the scene's camera */
    }
    /* a desktop tool, not a game: keep the compositor and the screensaver */
    SDL_SetHint(SDL_HINT_VIDEO_X11_NET_WM_BYPASS_COMPOSITOR, "0");
    SDL_SetHint(SDL_HINT_VIDEO_ALLOW_SCREENSAVER, "1");
    if (!display_expected() || SDL_Init(SDL_INIT_VIDEO) != 0) {
        if (display_expected())
            fprintf(stderr, _("raystep: SDL: %s\n"), SDL_GetError());
        fputs(_(NO_DISPLAY), stderr);
        rs_app_close(a);
        return 1;
    }
    int w = a->o.width ? a->o.width : DEFAULT_W, h = a->o.height ? a->o.height : DEFAULT_H;
    SDL_Rect usable;
    if (!a->o.width && SDL_GetDisplayUsableBounds(0, &usable) == 0 && usable.w > 0 &&
        (usable.w < w || usable.h < h)) {
        w = usable.w * 9 / 10;
        h = usable.h * 9 / 10;
    }
    char title[300];
    title_of(a->o.scene, title, sizeof title);
    if (rs_window_open(&a->win, title, w, h, &e) != RS_OK) {
        rs_app_report(&e);
        fputs(_(NO_DISPLAY), stderr);
        rs_app_close(a);
        return 1;
    }
    rs_view_init(&a->view);
    a->ptr.panel = -1;
    a->mark = -1;
    a->view.st = &a->dbg.st;
    a->view.dbg = &a->dbg;
    if (a->o.theme >= 0)
        a->view.theme = (rs_theme_id)a->o.theme;
    /* --lang, else the environment (or the program's --lang, rs_lang_set) */
    a->view.lang = a->o.lang >= 0 ? a->o.lang : rs_lang_current();
    rs_lang_set(a->view.lang);
    a->dirty = 1;
    if (!a->o.screenshot && !a->o.bench)
        rs_watch_open(&a->watch, a->o.scene); /* without it, no live reload, but a window */
    if ((status = apply_list(a, a->o.actions)) != 0) {
        rs_app_close(a);
        return status;
    }
    *out = a;
    return 0;
}

/* Stops a render under way and frees what the app holds but the window
 * and SDL. */
static void release(rs_app *a)
{
    rs_worker_cancel(&a->job);
    rs_image_free(&a->frame);
    rs_watch_close(&a->watch);
    rs_accuracy_view_free(&a->acc);
    rs_debugger_free(&a->dbg);
    rs_scene_free(&a->scene);
    free(a);
}

void rs_app_close(rs_app *a)
{
    if (!a)
        return;
    if (a->win.win)
        rs_window_close(&a->win);
    if (SDL_WasInit(SDL_INIT_VIDEO))
        SDL_Quit();
    release(a);
}

struct rs_debugger *rs_app_debugger(rs_app *a) { return &a->dbg; }
struct rs_view *rs_app_view(rs_app *a) { return &a->view; }
int rs_app_frames(const rs_app *a) { return a->frames; }
int rs_app_rendering(const rs_app *a) { return a->job.active; }

long rs_app_frame_pixel(const rs_app *a, double x, double y)
{
    if (!a->win.surface)
        return -1;
    int lw, lh;
    double scale;
    rs_window_size(&a->win, &lw, &lh, &scale);
    const int px = (int)floor(x * scale), py = (int)floor(y * scale);
    if (px < 0 || py < 0 || px >= a->win.px_w || py >= a->win.px_h)
        return -1;
    cairo_surface_flush(a->win.surface);
    const unsigned char *row = cairo_image_surface_get_data(a->win.surface) +
                               (size_t)py * (size_t)cairo_image_surface_get_stride(a->win.surface);
    uint32_t v;
    memcpy(&v, row + (size_t)px * 4, 4);
    return (long)(v & 0xFFFFFFu);
}

/* ---- the benchmark ---------------------------------------------------------------- */

/* This thread's CPU time in ms: unlike the wall clock, it does not grow
 * when other programs share the machine. */
static double cpu_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

/* Times steps with a redraw each at w × h: into, over, back by a pixel, in
 * turn, from the middle of the frame, where the picture, the schematic and
 * the equations all have the most to show. whole: every frame drawn and
 * uploaded whole, as before the window drew only what changed; else as the
 * window draws. Each step is split into the debugger's work, drawing, and
 * uploading and presenting. Returns the mean CPU time per step. */
static double bench_size(rs_app *a, int w, int h, int whole)
{
    static const rs_action_kind cycle[3] = {RS_ACT_STEP_INTO, RS_ACT_STEP_OVER, RS_ACT_BACK_PIXEL};
    SDL_SetWindowSize(a->win.win, w, h);
    rs_action mid = {.kind = RS_ACT_RUN_TO_PIXEL, .x = a->dbg.st.cam.d.Tx / 2,
                     .y = a->dbg.st.cam.d.Ty / 2};
    rs_app_apply(a, &mid);
    rs_error e;
    draw(a, NULL, &e); /* the first frame allocates the surface and loads the fonts */
    double sum = 0, max = 0, part[3] = {0, 0, 0}, cpu = 0;
    for (int i = 0; i < a->o.bench; i++) {
        const double c0 = cpu_ms();
        const Uint64 t0 = SDL_GetPerformanceCounter();
        rs_action act = {.kind = cycle[i % 3]};
        rs_app_apply(a, &act);
        const double t_step = ms_since(t0);
        cairo_t *cr = rs_window_begin(&a->win);
        int lw, lh;
        rs_window_size(&a->win, &lw, &lh, &a->view.device_scale);
        update_note(a);
        if (whole)
            rs_redraw_reset(&a->redraw);
        rs_rect changed[RS_REDRAW_RECTS];
        const int n = rs_draw_window_changes(cr, lw, lh, &a->view, &a->redraw, changed, RS_REDRAW_RECTS);
        cairo_surface_flush(a->win.surface);
        const double t_draw = ms_since(t0);
        rs_window_end_rects(&a->win, cr, changed, n, NULL, &e);
        const double ms = ms_since(t0);
        cpu += cpu_ms() - c0;
        part[0] += t_step;
        part[1] += t_draw - t_step;
        part[2] += ms - t_draw;
        sum += ms;
        max = ms > max ? ms : max;
    }
    const double n = a->o.bench;
    printf("window %dx%d (%dx%d pixels), %s: %d steps, mean %.2f ms, max %.2f ms"
           " (step %.2f, draw %.2f, upload and present %.2f); CPU time %.2f ms per step\n",
           w, h, a->win.px_w, a->win.px_h, whole ? "whole redraw" : "redraw of what changed", a->o.bench,
           sum / n, max, part[0] / n, part[1] / n, part[2] / n, cpu / n);
    return cpu / n;
}

/* Both ways at one size, in one run, and their ratio. */
static void bench_both(rs_app *a, int w, int h)
{
    const double whole = bench_size(a, w, h, 1), changed = bench_size(a, w, h, 0);
    printf("window %dx%d: drawing only what changed takes %.2f of the whole redraw's CPU time"
           " (%.2f against %.2f ms per step)\n", w, h, whole > 0 ? changed / whole : 0, changed, whole);
}

/* Runs the window as the command line asked: the benchmark, one
 * screenshot, or the interactive loop until it is closed or handed over. */
static int run(rs_app *a)
{
    rs_error e;
    int status = 0;
    if (a->hand_to >= 0) {
        /* --actions handed the window over: the next build goes on */
    } else if (a->o.bench) {
        SDL_RendererInfo info;
        if (SDL_GetRendererInfo(a->win.ren, &info) != 0)
            info.name = "?";
        printf("scene %s, %d×%d pixels, %d objects; video driver %s, renderer %s\n", a->o.scene,
               a->dbg.st.cam.d.Tx, a->dbg.st.cam.d.Ty, a->scene.nobjects,
               SDL_GetCurrentVideoDriver(), info.name);
        if (a->o.width) {
            bench_both(a, a->o.width, a->o.height);
        } else {
            bench_both(a, 1024, 768);
            bench_both(a, 1920, 1080);
        }
    } else if (a->o.screenshot) {
        /* a run the actions started goes on, as if time passed, to where it stops */
        if (a->dbg.running)
            rs_debugger_tick(&a->dbg, 1e9);
        if (draw(a, a->o.screenshot, &e) != RS_OK) {
            rs_app_report(&e);
            status = 1;
        }
    } else {
        while (rs_app_iterate(a, -1))
            ;
    }
    return status;
}

/* ---- another precision --------------------------------------------------------- */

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
    place at;      /* the pixel and sub-step shown */
    int animate;
    double speed;
    int npixel;
    int pixel[RS_DBG_PIXEL_BREAKS][2];
    unsigned long long hit_mask;
    int on_edge, on_neg_root, on_nan;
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
    c->at = place_of(&d->st);
    c->animate = d->animate;
    c->speed = d->speed;
    c->npixel = d->npixel;
    for (int i = 0; i < d->npixel && i < RS_DBG_PIXEL_BREAKS; i++) {
        c->pixel[i][0] = d->pixel[i].x;
        c->pixel[i][1] = d->pixel[i].y;
    }
    c->hit_mask = d->hit_mask;
    c->on_edge = d->on_edge;
    c->on_neg_root = d->on_neg_root;
    c->on_nan = d->on_nan;
    c->mark = a->mark;
    c->frames = a->frames;
    c->from = rs_prec_current();
    release(a);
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
    d->animate = c->animate;
    d->speed = c->speed;
    d->npixel = c->npixel;
    for (int i = 0; i < c->npixel && i < RS_DBG_PIXEL_BREAKS; i++) {
        d->pixel[i].x = c->pixel[i][0];
        d->pixel[i].y = c->pixel[i][1];
    }
    d->hit_mask = c->hit_mask;
    d->on_edge = c->on_edge;
    d->on_neg_root = c->on_neg_root;
    d->on_nan = c->on_nan;
    go_to_place(&d->st, c->at);
    a->win = c->win;
    a->view = c->view;
    a->view.st = &d->st;
    a->view.dbg = d;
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
        fprintf(stderr, "raystep: %s\n", c->refused);
        rs_window_close(&c->win);
        SDL_Quit();
        return 2;
    }
    if (c->bounced)
        snprintf(a->error, sizeof a->error, "%.*s", (int)sizeof a->error - 1, c->refused);
    c->bounced = 0;
    int status = apply_list(a, a->o.actions);
    if (status == 0)
        status = run(a);
    if (a->hand_to >= 0 && status == 0) {
        *to = a->hand_to;
        hand_over(a, c);
    } else {
        rs_app_close(a);
    }
    return status;
}

int rs_app_main(int argc, char **argv)
{
    rs_app *a;
    int status = rs_app_open(&a, argc, argv);
    if (status)
        return status;
    status = run(a);
    if (a->hand_to < 0 || status) {
        rs_app_close(a);
        return status;
    }
    /* Shift+P: each build in turn goes on with the window until one closes it */
    carry *c = calloc(1, sizeof *c);
    if (!c) {
        fputs(_("raystep: out of memory\n"), stderr);
        rs_app_close(a);
        return 1;
    }
    int to = a->hand_to;
    hand_over(a, c);
    const rs_prec_build *const *all = rs_prec_builds;
    while (to >= 0)
        status = all[to]->window(c, &to, all);
    free(c);
    return status;
}
