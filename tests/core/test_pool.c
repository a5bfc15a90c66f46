/*
 * test_pool.c — the kept threads of core/pool.h: every share of a call's
 * work is done exactly once, by the caller if no other thread comes, and
 * the call returns only once every thread that took part has returned,
 * whether the kept threads were watching for the call or asleep, and when
 * two callers use the pool at once.
 */
#include <criterion/criterion.h>
#include <stdatomic.h>
#include <threads.h>
#include <time.h>

#include "core/pool.h"

#define ITEMS 4000
#define THREADS 3

/* One call's work, shared as render.c shares rows: items taken one at a
 * time from a counter until none is left. */
typedef struct work {
    atomic_int next;
    atomic_int done[ITEMS];       /* how many times each item was done */
} work;

/* What each fn is given: the shared work and its own record. */
typedef struct share {
    work *w;
    atomic_int ran, returned;     /* this fn began; it returned */
    int caller;                   /* 1 for arg[0], the caller's own */
    int taken;
} share;

static void pause_us(long us)
{
    const struct timespec t = {0, us * 1000};
    thrd_sleep(&t, NULL);
}

static int take(void *arg)
{
    share *s = arg;
    atomic_store(&s->ran, 1);
    for (;;) {
        const int i = atomic_fetch_add(&s->w->next, 1);
        if (i >= ITEMS)
            break;
        atomic_fetch_add(&s->w->done[i], 1);
        s->taken++;
    }
    atomic_store(&s->returned, 1);
    return 0;
}

/* One call of rs_pool_run on THREADS threads over fresh work w. Returns 0
 * if every item was done once, the caller's fn ran, each fn that began had
 * returned and the count returned is the number of fn run; otherwise a
 * number saying which failed (asserted by the test's own thread). */
static int call_fails(work *w)
{
    share sh[THREADS];
    void *arg[THREADS];
    atomic_init(&w->next, 0);
    for (int i = 0; i < ITEMS; i++)
        atomic_init(&w->done[i], 0);
    for (int t = 0; t < THREADS; t++) {
        sh[t].w = w;
        sh[t].taken = 0;
        sh[t].caller = t == 0;
        atomic_init(&sh[t].ran, 0);
        atomic_init(&sh[t].returned, 0);
        arg[t] = &sh[t];
    }
    const int ran = rs_pool_run(take, arg, THREADS);
    int began = 0, taken = 0;
    for (int t = 0; t < THREADS; t++) {
        began += atomic_load(&sh[t].ran);
        if (atomic_load(&sh[t].returned) != atomic_load(&sh[t].ran))
            return 1; /* a fn that began had not returned */
        taken += sh[t].taken;
    }
    if (!atomic_load(&sh[0].ran))
        return 2; /* the caller runs fn(arg[0]) itself */
    if (ran != began || ran < 1 || ran > THREADS)
        return 3;
    if (taken != ITEMS)
        return 4;
    for (int i = 0; i < ITEMS; i++)
        if (atomic_load(&w->done[i]) != 1)
            return 5; /* an item done twice or never */
    return 0;
}

static work W;

Test(pool, calls_back_to_back_share_all_their_work_once)
{
    for (int k = 0; k < 300; k++)
        cr_assert_eq(call_fails(&W), 0, "call %d", k);
}

Test(pool, calls_after_the_threads_fell_asleep_share_all_their_work_once)
{
    /* a pause longer than the kept threads watch for the next call */
    for (int k = 0; k < 20; k++) {
        cr_assert_eq(call_fails(&W), 0, "call %d", k);
        pause_us(1000);
    }
}

/* A caller whose own fn finds the work already gone, and kept threads
 * that take their time: each one that began is waited for. */
static int slow(void *arg)
{
    share *s = arg;
    atomic_store(&s->ran, 1);
    if (!s->caller) /* a kept thread: the caller's own fn returns at once */
        pause_us(2000);
    atomic_store(&s->returned, 1);
    return 0;
}

Test(pool, the_call_waits_for_every_thread_that_began)
{
    for (int k = 0; k < 20; k++) {
        share sh[THREADS];
        void *arg[THREADS];
        for (int t = 0; t < THREADS; t++) {
            sh[t].caller = t == 0;
            atomic_init(&sh[t].ran, 0);
            atomic_init(&sh[t].returned, 0);
            arg[t] = &sh[t];
        }
        if (k % 2)
            pause_us(1000); /* the kept threads asleep this time */
        const int ran = rs_pool_run(slow, arg, THREADS);
        int began = 0;
        for (int t = 0; t < THREADS; t++) {
            began += atomic_load(&sh[t].ran);
            cr_assert_eq(atomic_load(&sh[t].returned), atomic_load(&sh[t].ran),
                         "fn %d began but had not returned", t);
        }
        cr_assert_eq(ran, began);
    }
}

/* Two callers at once: one finds the kept threads busy and starts threads
 * of its own for that call; both share out all their work. */
typedef struct caller_run {
    work w;
    int failed;
} caller_run;

static int caller(void *arg)
{
    caller_run *c = arg;
    for (int k = 0; k < 100 && !c->failed; k++)
        c->failed = call_fails(&c->w);
    return 0;
}

Test(pool, two_callers_at_once_share_all_their_work_once)
{
    static caller_run a, b;
    thrd_t t;
    cr_assert_eq(thrd_create(&t, caller, &a), thrd_success);
    caller(&b);
    thrd_join(t, NULL);
    cr_expect_eq(a.failed, 0);
    cr_expect_eq(b.failed, 0);
}
