/*
 * app_note.c — app: the status bar's note: what the debugger is doing, the
 * breakpoints armed and the mark, in the view's language; or the message
 * over it: why the last command failed, what it did or wrote, or why the
 * saved scene is not shown. The message is set and cleared here only.
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "app/app_internal.h"
#include "draw/layout.h"
#include "draw/text.h"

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
    const rs_dbg_settings *set = rs_app_state(a)->settings;
    const rs_view *v = &a->view;
    size_t at = 0;
    for (int i = 0; i < set->npixel && i < 4; i++)
        item(v, b, n, &at, "(%d, %d)", set->pixel[i].x, set->pixel[i].y);
    if (set->npixel > 4)
        item(v, b, n, &at, "+%d", set->npixel - 4);
    for (int k = 0; k < RS_DBG_HIT_BREAKS; k++)
        if (set->hit_mask >> k & 1u)
            item(v, b, n, &at, RS_TR(v, "hit %d"), k);
    if (set->on_edge)
        item(v, b, n, &at, "%s", RS_TR(v, "edge"));
    if (set->on_neg_root)
        item(v, b, n, &at, "s < 0");
    if (set->on_nan)
        item(v, b, n, &at, "NaN");
}

/* The most of a message of each kind the bar shows: what each was given
 * room for when it had a string of its own. */
static const size_t room[] = {
    [APP_MSG_NONE] = 1, [APP_MSG_EXPORT] = 640, [APP_MSG_BREAKPOINT] = 160,
    [APP_MSG_ERROR] = 512, [APP_MSG_RELOAD] = 640,
};

void rs_app_message(rs_app *a, app_msg_kind kind, const char *fmt, ...)
{
    if (a->msg.kind == APP_MSG_RELOAD && kind != APP_MSG_RELOAD)
        return; /* the scene on screen is not the file's: that is said first */
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(a->msg.text, room[kind], fmt, ap);
    va_end(ap);
    a->msg.kind = kind;
}

void rs_app_message_error(rs_app *a, const rs_error *e)
{
    char m[sizeof a->msg.text];
    rs_error_text(e, rs_tr, m, sizeof m);
    rs_app_message(a, APP_MSG_ERROR, "%s", m);
}

void rs_app_clear_message(rs_app *a)
{
    if (a->msg.kind != APP_MSG_RELOAD)
        a->msg.kind = APP_MSG_NONE;
}

void rs_app_reloaded(rs_app *a)
{
    if (a->msg.kind == APP_MSG_RELOAD)
        a->msg.kind = APP_MSG_NONE;
}

/* What the debugger is doing, in the view's language, for the status bar. */
void rs_app_update_note(rs_app *a)
{
    const rs_core_state *d = rs_app_state(a);
    const rs_view *v = &a->view;
    char *b = a->note;
    const size_t n = sizeof a->note;
    int k = d->stop_object;
    /* the speed as the panels write numbers: 5×10⁶, not printf's 5e+06 */
    char raw[32], speed[64];
    snprintf(raw, sizeof raw, "%g", d->settings->speed);
    rs_text_digits(v->lang, raw, speed, sizeof speed);
    if (a->msg.kind != APP_MSG_NONE && a->msg.text[0]) {
        snprintf(b, n, "%s", a->msg.text);
    } else if (v->confirm_quit) {
        snprintf(b, n, "%s", RS_TR(v, "quit? Esc again quits, any other key stays"));
    } else if (a->job.active) {
        snprintf(b, n, RS_TR(v, "rendering the frame at full speed: %d%% (any key stops)"),
                 (int)(100LL * rs_worker_rows_done(&a->job) / (a->job.rows > 0 ? a->job.rows : 1)));
    } else if (d->running && !d->settings->animate) {
        snprintf(b, n, "%s", RS_TR(v, "running at full speed: any key stops"));
    } else if (d->running) {
        snprintf(b, n, RS_TR(v, "animating, %s sub-steps/s (+ and - change it)"), speed);
    } else {
        switch (d->stop) {
        case RS_STOP_PAUSED: snprintf(b, n, "%s", RS_TR(v, "paused")); break;
        case RS_STOP_FRAME_END:
            snprintf(b, n, "%s", RS_TR(v, "frame complete"));
            break;
        case RS_STOP_PIXEL:
            snprintf(b, n, RS_TR(v, "breakpoint: pixel (%d, %d)"),
                     d->progress.x, d->progress.y);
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
            snprintf(b, n, RS_TR(v, "%s sub-steps/s"), speed);
            break;
        }
    }
    breaks_note(a, b + strlen(b), n - strlen(b));
    if (a->mark >= 0 && strlen(b) + 40 < n) {
        const long long p = a->door->pixel_at(a->core, a->mark > 0 ? a->mark - 1 : 0);
        snprintf(b + strlen(b), n - strlen(b), RS_TR(v, " · mark: (%lld, %lld)"),
                 p % d->Tx, p / d->Tx);
    }
    a->view.note = a->note;
}
