/*
 * cost_view.c — app: the window's cost map, counted through the door, on a
 * thread of its own for a long frame, and kept until its scene, reading,
 * formula or core change (cost_view.h).
 */
#include "app/cost_view.h"

#include <stdio.h>
#include <string.h>

#include "app/worker.h"
#include "base/i18n.h"

void rs_cost_view_init(rs_cost_view *cv)
{
    memset(cv, 0, sizeof *cv);
    cv->key.generation = -1;
    atomic_init(&cv->rows_done, 0);
    atomic_init(&cv->cancel, 0);
    atomic_init(&cv->done, 0);
}

void rs_cost_view_free(rs_cost_view *cv)
{
    rs_cost_view_cancel(cv);
    rs_cost_map_free(&cv->map);
    rs_cost_view_init(cv);
}

static int same(const rs_cost_key *a, const rs_cost_key *b)
{
    return a->core == b->core && a->precision == b->precision && a->generation == b->generation &&
           a->reading.errata == b->reading.errata && a->reading.stepping == b->reading.stepping &&
           a->formula == b->formula;
}

/* The count's thread: every core's share of the rows, then the flag. */
static int count(void *arg)
{
    rs_cost_view *cv = arg;
    const rs_cost_opts o = {rs_worker_cores(), &cv->rows_done, &cv->cancel};
    cv->status = cv->door->cost_job_run(cv->job, &o, &cv->next, &cv->error);
    atomic_store(&cv->done, 1);
    return 0;
}

/* Waits for the count's thread and frees its job; its map stays in next. */
static void join(rs_cost_view *cv)
{
    thrd_join(cv->th, NULL);
    cv->counting = 0;
    cv->door->cost_job_free(cv->job);
    cv->job = NULL;
}

void rs_cost_view_cancel(rs_cost_view *cv)
{
    if (!cv->counting)
        return;
    atomic_store(&cv->cancel, 1);
    join(cv);
    rs_cost_map_free(&cv->next);
}

int rs_cost_view_percent(rs_cost_view *cv)
{
    const int done = atomic_load(&cv->rows_done);
    return cv->rows > 0 ? (int)(100LL * done / cv->rows) : 0;
}

/* The finished count's map as the one shown, or its error into err. */
static int take(rs_cost_view *cv, char *err, size_t errn)
{
    if (cv->status != RS_OK) {
        rs_cost_map_free(&cv->next);
        snprintf(err, errn, "%s", _("out of memory for the cost map"));
        return 1;
    }
    rs_cost_map_free(&cv->map);
    cv->map = cv->next;
    memset(&cv->next, 0, sizeof cv->next);
    cv->key = cv->next_key;
    cv->valid = 1;
    return 0;
}

int rs_cost_view_map(rs_cost_view *cv, const rs_door *door, const rs_core *c, long generation, char *err,
                     size_t errn)
{
    const rs_core_state *s = door->state(c);
    const rs_cost_key now = {c, door->precision, generation, s->reading, s->formula};
    if (cv->counting && same(&cv->next_key, &now)) {
        if (!atomic_load(&cv->done))
            return 0; /* still counting */
        join(cv);
        return take(cv, err, errn);
    }
    rs_cost_view_cancel(cv); /* it counts what is no longer shown */
    if (cv->valid && same(&cv->key, &now))
        return 0;
    rs_cost_map_free(&cv->map);
    cv->valid = 0;
    cv->door = door;
    cv->next_key = now;
    cv->rows = s->Ty;
    atomic_store(&cv->rows_done, 0);
    atomic_store(&cv->cancel, 0);
    atomic_store(&cv->done, 0);
    if (!(cv->job = door->cost_job_new(c))) {
        snprintf(err, errn, "%s", _("out of memory for the cost map"));
        return 1;
    }
    if (rs_worker_long(door, c) && thrd_create(&cv->th, count, cv) == thrd_success) {
        cv->counting = 1;
        return 0;
    }
    count(cv); /* a short frame, or no thread to be had: here, now */
    door->cost_job_free(cv->job);
    cv->job = NULL;
    return take(cv, err, errn);
}
