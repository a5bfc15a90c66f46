/*
 * debugger.c — core: the debugger's controller (stepping both ways, running
 * at a speed, breakpoints, reading toggles) and the names of its actions.
 *
 * The stepper makes a position one integer and any position reachable again
 * from its row start, so every step here, forwards or backwards, is a seek to
 * a target position: there is no history to keep and no limit on going back.
 */
#include "debugger.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

rs_status rs_debugger_init(rs_debugger *d, const rs_scene *scene, rs_reading r, rs_formula f,
                           rs_error *e)
{
    return rs_debugger_init_cancel(d, scene, r, f, NULL, e);
}

rs_status rs_debugger_init_cancel(rs_debugger *d, const rs_scene *scene, rs_reading r,
                                  rs_formula f, const rs_cancel *cancel, rs_error *e)
{
    memset(d, 0, sizeof *d);
    rs_status s = rs_stepper_init_cancel(&d->st, scene, r, f, cancel, e);
    if (s != RS_OK)
        return s;
    d->scene = scene;
    d->reading = r;
    d->formula = f;
    d->settings.speed = RS_DBG_SPEED_DEFAULT;
    d->stop_object = -1;
    d->camera = RS_CAM_STEPS;
    return RS_OK;
}

void rs_debugger_free(rs_debugger *d)
{
    rs_stepper_free(&d->st);
}

/* Goes to position `to`, the camera built, and records the events of the
 * sub-step that leads there (none at position 0), so the status bar can
 * say what just happened whichever way the user came. */
static void move_to(rs_debugger *d, long long to)
{
    rs_stepper *st = &d->st;
    if (to > st->total)
        to = st->total;
    d->events = 0;
    d->camera = RS_CAM_STEPS;
    if (to <= 0) {
        rs_stepper_seek(st, 0);
        return;
    }
    rs_stepper_seek_with(st, to - 1, d->frame);
    d->events = rs_stepper_step(st);
}

/* Goes to camera step c (0 .. RS_CAM_STEPS) at position 0: a step of the
 * camera's construction, which raises no event but that it ran. */
static void camera_to(rs_debugger *d, int c)
{
    move_to(d, 0);
    d->camera = c;
    d->events = c > RS_CAM_DATA ? RS_EV_STEP : 0;
}

/* Rebuilds the stepper for a new reading or formula and replays it to the
 * position the user was at, so a slip toggled mid-frame shows at once what the
 * printed lecture would have drawn up to here. On a camera error the old
 * stepper stays. */
static rs_status rebuild(rs_debugger *d, rs_reading r, rs_formula f, rs_error *e)
{
    rs_stepper fresh;
    rs_status s = rs_stepper_init_cancel(&fresh, d->scene, r, f, d->st.cancel, e);
    if (s != RS_OK)
        return s;
    rs_debugger_adopt(d, &fresh, NULL);
    return RS_OK;
}

void rs_debugger_adopt(rs_debugger *d, rs_stepper *fresh, const rs_image *frame)
{
    const long long pos = d->st.pos;
    const int camera = d->camera;
    const rs_cancel *cancel = d->st.cancel; /* the host's, whoever built fresh */
    rs_stepper_free(&d->st);
    d->st = *fresh;
    d->st.cancel = cancel;
    d->reading = fresh->cam.reading;
    d->formula = fresh->formula;
    d->frame = frame;
    move_to(d, pos);
    if (pos == 0)
        d->camera = camera; /* a slip toggled while the camera is built shows it built so */
}

rs_status rs_debugger_reading_for(const rs_debugger *d, const rs_action *a, rs_reading *r,
                                  rs_formula *f, rs_error *e)
{
    *r = d->reading;
    *f = d->formula;
    switch (a->kind) {
    case RS_ACT_TOGGLE_SLIP:
        if (a->index < 0 || a->index > 3)
            return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "no slip %d (slips are 1 to 4)",
                                a->index + 1);
        r->errata ^= 1u << a->index;
        return RS_OK;
    case RS_ACT_TOGGLE_STEPPING:
        /* direct → incremental → kahan → direct */
        r->stepping = r->stepping == RS_STEPPING_DIRECT        ? RS_STEPPING_INCREMENTAL
                      : r->stepping == RS_STEPPING_INCREMENTAL ? RS_STEPPING_KAHAN
                                                               : RS_STEPPING_DIRECT;
        return RS_OK;
    case RS_ACT_TOGGLE_FORMULA:
        *f = *f == RS_FORMULA_STABLE ? RS_FORMULA_NAIVE : RS_FORMULA_STABLE;
        return RS_OK;
    default:
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "action %d changes no reading", (int)a->kind);
    }
}

int rs_debugger_armed(const rs_debugger *d)
{
    const rs_dbg_settings *s = &d->settings;
    return s->npixel || s->hit_mask || s->on_edge || s->on_neg_root || s->on_nan;
}

/* Winner of the pixel to the left of the one being computed at the current
 * position: an object, -1 for a miss, or -2 at the start of a row (no left
 * neighbour). A seek there and back costs at most one pixel's replay, and
 * the stepper rebuilds both positions exactly. */
static int left_winner(rs_debugger *d)
{
    rs_stepper *st = &d->st;
    const long long pos = st->pos;
    const long long p = rs_stepper_pixel_at(st, pos); /* pixel being computed (or next) */
    if (p % st->cam.d.Tx == 0 || p >= (long long)st->cam.d.Tx * st->cam.d.Ty)
        return -2;
    if (rs_stepper_at_pixel_boundary(st))
        return st->winner; /* pixel p−1 has just been written */
    rs_stepper_seek(st, rs_stepper_pixel_start(st, p));
    const int w = st->winner;
    rs_stepper_seek(st, pos);
    return w;
}

/* Decides whether the sub-step just executed (events ev) meets an armed
 * breakpoint, and records why. *left is the winner of the last pixel written
 * in this row, kept up to date for the edge breakpoint. */
static int should_stop(rs_debugger *d, unsigned ev, int *left)
{
    const rs_stepper *st = &d->st;
    const rs_substep *last = &st->last;
    const int k = last->phase == RS_PHASE_TEST ? last->k : -1; /* object of a TEST sub-step */
    d->stop_object = -1;
    if ((ev & RS_EV_NAN) && d->settings.on_nan) {
        d->stop = RS_STOP_NAN;
        d->stop_object = k;
        return 1;
    }
    if ((ev & RS_EV_NEG_ROOT) && d->settings.on_neg_root) {
        d->stop = RS_STOP_NEG_ROOT;
        d->stop_object = k;
        return 1;
    }
    if ((ev & RS_EV_HIT) && k >= 0 && k < RS_DBG_HIT_BREAKS && (d->settings.hit_mask >> k & 1u)) {
        d->stop = RS_STOP_HIT;
        d->stop_object = k;
        return 1;
    }
    if ((ev & RS_EV_PIXEL) && d->settings.on_edge) {
        int x, y;
        rs_stepper_current(st, &x, &y);
        const int was = *left;
        *left = st->winner;
        if (x > 0 && was != st->winner) {
            d->stop = RS_STOP_EDGE;
            d->stop_object = st->winner;
            return 1;
        }
    }
    if (last->phase == RS_PHASE_BUILD_V && last->ray == RS_RAY_PRIMARY && d->settings.npixel &&
        rs_debugger_breaks_at(d, st->x, st->y)) {
        d->stop = RS_STOP_PIXEL;
        return 1;
    }
    return 0;
}

long long rs_debugger_run(rs_debugger *d, long long n)
{
    rs_stepper *st = &d->st;
    const long long start = st->pos;
    int left = d->settings.on_edge ? left_winner(d) : -2;
    d->stop = RS_STOP_NONE;
    d->stop_object = -1;
    long long built = 0; /* the camera's steps, which come first */
    for (; built < n && d->camera < RS_CAM_STEPS; built++) {
        d->camera++;
        d->events = RS_EV_STEP;
    }
    for (long long i = built; i < n && st->pos < st->total; i++) {
        if (i % RS_CANCEL_SLICE == RS_CANCEL_SLICE - 1 && rs_cancel_asked(st->cancel))
            break;
        const unsigned ev = rs_stepper_step(st);
        d->events = ev;
        if (should_stop(d, ev, &left))
            break;
    }
    return built + st->pos - start;
}

int rs_debugger_tick(rs_debugger *d, double seconds)
{
    if (!d->running || seconds <= 0)
        return 0;
    rs_stepper *st = &d->st;
    const long long before = st->pos;
    const int camera = d->camera;
    const long long room = st->total - st->pos + (RS_CAM_STEPS - d->camera);
    double want = (d->settings.animate ? d->settings.speed : RS_DBG_SPEED_FULL) * seconds + d->carry;
    if (want > (double)room)
        want = (double)room;
    const long long n = (long long)want;
    d->carry = want - (double)n;
    if (n > 0)
        rs_debugger_run(d, n);
    if (d->stop != RS_STOP_NONE) {
        d->running = 0;
        d->carry = 0;
    } else if (st->pos >= st->total) {
        d->running = 0;
        d->carry = 0;
        d->stop = RS_STOP_FRAME_END;
    }
    return st->pos != before || d->camera != camera;
}

int rs_debugger_breaks_at(const rs_debugger *d, int x, int y)
{
    for (int i = 0; i < d->settings.npixel; i++)
        if (d->settings.pixel[i].x == x && d->settings.pixel[i].y == y)
            return 1;
    return 0;
}

/* Adds or removes the pixel breakpoint at (x, y). */
static rs_status toggle_pixel_break(rs_debugger *d, int x, int y, rs_error *e)
{
    for (int i = 0; i < d->settings.npixel; i++)
        if (d->settings.pixel[i].x == x && d->settings.pixel[i].y == y) {
            d->settings.pixel[i] = d->settings.pixel[--d->settings.npixel];
            return RS_OK;
        }
    if (d->settings.npixel == RS_DBG_PIXEL_BREAKS)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0,
                            "at most %d pixel breakpoints; clear some first", RS_DBG_PIXEL_BREAKS);
    d->settings.pixel[d->settings.npixel].x = x;
    d->settings.pixel[d->settings.npixel].y = y;
    d->settings.npixel++;
    return RS_OK;
}

/* The speed ladder 1, 2, 5, 10, 20, 50, ...: the next rung above (dir > 0)
 * or below (dir < 0) the current speed, within the limits. */
static double speed_step(double speed, int dir)
{
    static const double mant[3] = {1, 2, 5};
    double best = dir > 0 ? RS_DBG_SPEED_MAX : RS_DBG_SPEED_MIN;
    for (double decade = 1; decade <= RS_DBG_SPEED_MAX; decade *= 10)
        for (int i = 0; i < 3; i++) {
            const double rung = mant[i] * decade;
            if (rung > RS_DBG_SPEED_MAX)
                break;
            if (dir > 0 && rung > speed * 1.0001 && rung < best)
                best = rung;
            if (dir < 0 && rung < speed * 0.9999 && rung > best)
                best = rung;
        }
    return best;
}

static int on_screen(const rs_stepper *st, int x, int y)
{
    return x >= 0 && y >= 0 && x < st->cam.d.Tx && y < st->cam.d.Ty;
}

static long long pixel_start(const rs_stepper *st, int x, int y)
{
    return rs_stepper_pixel_start(st, (long long)y * st->cam.d.Tx + x);
}

/* The position `dir` rows down (+1) or up (−1) at the same pixel column and
 * the same sub-step within the pixel, so that Down then Up comes back to
 * where it started. Before the first pixel the column is 0 and the place is
 * the pixel's start; past the last row Down goes to the frame's end, above
 * the first Up goes to its start. */
static long long row_away(const rs_stepper *st, int dir)
{
    int x, y;
    rs_stepper_current(st, &x, &y);
    long long off = 0;
    if (x < 0) {
        x = 0;
        y = dir > 0 ? -1 : 0;
        off = rs_stepper_pixel_end(st, 0, 0); /* a whole pixel: its end */
    } else {
        off = st->pos - pixel_start(st, x, y);
    }
    const int to = y + dir;
    if (to < 0)
        return 0;
    if (to >= st->cam.d.Ty)
        return st->total;
    const long long start = pixel_start(st, x, to), len = rs_stepper_pixel_end(st, x, to) - start;
    return start + (off < len ? off : len);
}

/* The stepping and running actions: each ends paused except CONTINUE and ANIMATE. */
static rs_status apply_motion(rs_debugger *d, const rs_action *a, rs_error *e)
{
    rs_stepper *st = &d->st;
    d->running = 0;
    d->stop = RS_STOP_NONE;
    d->stop_object = -1;
    switch (a->kind) {
    case RS_ACT_STEP_INTO:
        if (d->camera < RS_CAM_STEPS)
            camera_to(d, d->camera + 1);
        else
            move_to(d, rs_stepper_target(st, RS_SIZE_SUB, +1));
        break;
    case RS_ACT_STEP_OVER: move_to(d, rs_stepper_target(st, RS_SIZE_PIXEL, +1)); break;
    case RS_ACT_STEP_OUT:
        /* out of the camera's construction: the camera built; at a pixel
         * boundary the current pixel is already finished */
        if (d->camera < RS_CAM_STEPS)
            camera_to(d, RS_CAM_STEPS);
        else if (!rs_stepper_at_pixel_boundary(st))
            move_to(d, rs_stepper_target(st, RS_SIZE_PIXEL, +1));
        break;
    case RS_ACT_NEXT_ROW: move_to(d, row_away(st, +1)); break;
    case RS_ACT_RUN_TO_END: move_to(d, st->total); break;
    case RS_ACT_BACK_SUB:
        /* back from the scan's start into the camera's construction */
        if (st->pos == 0)
            camera_to(d, d->camera > RS_CAM_DATA ? d->camera - 1 : RS_CAM_DATA);
        else
            move_to(d, rs_stepper_target(st, RS_SIZE_SUB, -1));
        break;
    case RS_ACT_BACK_PIXEL: move_to(d, rs_stepper_target(st, RS_SIZE_PIXEL, -1)); break;
    case RS_ACT_BACK_ROW: move_to(d, row_away(st, -1)); break;
    case RS_ACT_BACK_FRAME: camera_to(d, RS_CAM_DATA); break; /* the frame starts with the data */
    case RS_ACT_CAMERA:
        if (a->index < RS_CAM_DATA || a->index > RS_CAM_STEPS)
            return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0,
                                "no camera step %d (steps are VV, DXTV, DYTV, RX, DXTF, DYTF, VV1, VV0)",
                                a->index);
        camera_to(d, a->index);
        break;
    case RS_ACT_RUN_TO_PIXEL:
        if (!on_screen(st, a->x, a->y))
            return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "pixel (%d, %d) is off the %d×%d screen",
                                a->x, a->y, st->cam.d.Tx, st->cam.d.Ty);
        move_to(d, rs_stepper_pixel_end(st, a->x, a->y));
        break;
    case RS_ACT_CONTINUE:
    case RS_ACT_ANIMATE:
        /* at the end, continuing means watching the frame again */
        if (st->pos >= st->total)
            move_to(d, 0);
        d->running = 1;
        d->settings.animate = a->kind == RS_ACT_ANIMATE;
        d->carry = 0;
        break;
    default: break;
    }
    return RS_OK;
}

/* The breakpoint actions. */
static rs_status apply_break(rs_debugger *d, const rs_action *a, rs_error *e)
{
    const rs_stepper *st = &d->st;
    switch (a->kind) {
    case RS_ACT_BREAK_PIXEL: {
        int x = a->x, y = a->y;
        if (x < 0) {
            rs_stepper_current(st, &x, &y);
            if (x < 0)
                x = y = 0; /* nothing done yet: the first pixel */
        }
        if (!on_screen(st, x, y))
            return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "pixel (%d, %d) is off the %d×%d screen",
                                x, y, st->cam.d.Tx, st->cam.d.Ty);
        return toggle_pixel_break(d, x, y, e);
    }
    case RS_ACT_BREAK_HIT:
        if (a->index < 0 || a->index >= d->scene->nobjects || a->index >= RS_DBG_HIT_BREAKS)
            return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "no object %d (the scene has %d)",
                                a->index, d->scene->nobjects);
        d->settings.hit_mask ^= 1ull << a->index;
        return RS_OK;
    case RS_ACT_BREAK_EDGE: d->settings.on_edge = !d->settings.on_edge; return RS_OK;
    case RS_ACT_BREAK_NEG_ROOT: d->settings.on_neg_root = !d->settings.on_neg_root; return RS_OK;
    case RS_ACT_BREAK_NAN: d->settings.on_nan = !d->settings.on_nan; return RS_OK;
    default: /* RS_ACT_BREAK_CLEAR */
        d->settings.npixel = 0;
        d->settings.hit_mask = 0;
        d->settings.on_edge = d->settings.on_neg_root = d->settings.on_nan = 0;
        return RS_OK;
    }
}

rs_status rs_debugger_apply(rs_debugger *d, const rs_action *a)
{
    rs_error *e = &d->error;
    rs_reading r = d->reading;
    switch (a->kind) {
    case RS_ACT_PAUSE:
        if (d->running) {
            d->running = 0;
            d->stop = RS_STOP_PAUSED;
        }
        return RS_OK;
    case RS_ACT_RUN_PAUSE: {
        rs_action c = *a;
        c.kind = d->running ? RS_ACT_PAUSE : RS_ACT_ANIMATE;
        return rs_debugger_apply(d, &c);
    }
    case RS_ACT_SPEED_UP: d->settings.speed = speed_step(d->settings.speed, +1); return RS_OK;
    case RS_ACT_SPEED_DOWN: d->settings.speed = speed_step(d->settings.speed, -1); return RS_OK;
    case RS_ACT_TOGGLE_SLIP:
    case RS_ACT_TOGGLE_STEPPING:
    case RS_ACT_TOGGLE_FORMULA: {
        rs_formula f;
        const rs_status st = rs_debugger_reading_for(d, a, &r, &f, e);
        return st != RS_OK ? st : rebuild(d, r, f, e);
    }
    case RS_ACT_BREAK_PIXEL:
    case RS_ACT_BREAK_HIT:
    case RS_ACT_BREAK_EDGE:
    case RS_ACT_BREAK_NEG_ROOT:
    case RS_ACT_BREAK_NAN:
    case RS_ACT_BREAK_CLEAR:
        return apply_break(d, a, e);
    default:
        if (a->kind == RS_ACT_NONE)
            return RS_OK;
        if (a->kind < 0 || a->kind >= RS_ACT_COUNT)
            return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "unknown action %d", (int)a->kind);
        return apply_motion(d, a, e);
    }
}
