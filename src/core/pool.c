/*
 * pool.c — core: threads kept waiting between frames (pool.h).
 *
 * Starting and joining threads for every frame costs a noticeable part of
 * a short frame (docs/performance.md has the figures); a kept thread is
 * woken by a condition variable. The threads wait for the whole life of
 * the process: one who never calls rs_pool_run has none.
 *
 * Two things keep a call from waiting on a thread that brings nothing. A
 * call is open to the kept threads only until the caller's own fn returns:
 * by then the work that fn shares out has all been taken (render.c's rows
 * come from one counter), so a thread woken later, as one is on a core
 * another program holds, skips the call instead of making the caller wait
 * for its wake-up. And a thread that has run a call watches for the next
 * one for a short while before it sleeps, so that frames drawn back to back
 * do not pay a wake-up each.
 */
#include "pool.h"

#include <stdatomic.h>
#include <stdint.h>
#include <threads.h>
#include <time.h>

#define POOL_MAX 256

/* How long a kept thread watches for the next call before it sleeps: long
 * enough to span the gap between frames drawn one after another, short
 * enough that an idle program soon stops using its core. */
#define WATCH_NS 200000L

static struct {
    mtx_t m;
    cnd_t go, done;
    int ready;          /* m, go and done exist */
    int started;        /* kept threads, numbered 1 .. started */
    int busy;           /* a call is using them */
    atomic_uint job;    /* bumped (under m) for each call they serve */
    int want;           /* the threads 1 .. want may run this job */
    int open;           /* the caller's own fn has not returned yet */
    int joined;         /* threads that took this job */
    int finished;       /* of those, how many have returned */
    int sleeping;       /* kept threads waiting on go */
    rs_pool_fn fn;
    void *const *arg;
} P;

static once_flag once = ONCE_FLAG_INIT;

static void init(void)
{
    if (mtx_init(&P.m, mtx_plain) != thrd_success)
        return;
    if (cnd_init(&P.go) != thrd_success) {
        mtx_destroy(&P.m);
        return;
    }
    if (cnd_init(&P.done) != thrd_success) {
        cnd_destroy(&P.go);
        mtx_destroy(&P.m);
        return;
    }
    P.ready = 1;
}

static long long now_ns(void)
{
    struct timespec t;
    timespec_get(&t, TIME_UTC);
    return (long long)t.tv_sec * 1000000000LL + t.tv_nsec;
}

/* Watches P.job, without the lock, for up to WATCH_NS: 1 if it moved on
 * from seen. A clock set back ends the watch too. */
static int watch(unsigned seen)
{
    const long long t0 = now_ns();
    for (;;) {
        for (int i = 0; i < 256; i++)
            if (atomic_load_explicit(&P.job, memory_order_relaxed) != seen)
                return 1;
        const long long t = now_ns();
        if (t - t0 > WATCH_NS || t < t0)
            return 0;
    }
}

static int kept(void *self)
{
    const int id = (int)(intptr_t)self;
    mtx_lock(&P.m);
    /* started by rs_pool_run under the lock, which it holds until it has
     * bumped P.job for the call it starts this thread for: that job is new */
    unsigned seen = atomic_load(&P.job) - 1;
    for (;;) {
        while (atomic_load(&P.job) == seen) {
            mtx_unlock(&P.m);
            const int moved = watch(seen);
            mtx_lock(&P.m);
            if (!moved && atomic_load(&P.job) == seen) {
                P.sleeping++;
                while (atomic_load(&P.job) == seen)
                    cnd_wait(&P.go, &P.m);
                P.sleeping--;
            }
        }
        seen = atomic_load(&P.job);
        if (id > P.want || !P.open)
            continue;
        P.joined++;
        const rs_pool_fn fn = P.fn;
        void *a = P.arg[id];
        mtx_unlock(&P.m);
        fn(a);
        mtx_lock(&P.m);
        if (++P.finished == P.joined && !P.open)
            cnd_signal(&P.done);
    }
    return 0;
}

/* Threads of this call alone: started, run, joined. */
static int run_own(rs_pool_fn fn, void *const *arg, int n)
{
    thrd_t th[POOL_MAX];
    int ran = 1;
    for (int i = 1; i < n && i < POOL_MAX; i++) {
        if (thrd_create(&th[i], fn, arg[i]) != thrd_success)
            break;
        ran++;
    }
    fn(arg[0]);
    for (int i = 1; i < ran; i++)
        thrd_join(th[i], NULL);
    return ran;
}

int rs_pool_run(rs_pool_fn fn, void *const *arg, int n)
{
    if (n <= 1) {
        fn(arg[0]);
        return 1;
    }
    call_once(&once, init);
    if (!P.ready || n > POOL_MAX)
        return run_own(fn, arg, n);
    mtx_lock(&P.m);
    if (P.busy) {
        mtx_unlock(&P.m);
        return run_own(fn, arg, n);
    }
    P.busy = 1;
    while (P.started < n - 1) {
        thrd_t t;
        if (thrd_create(&t, kept, (void *)(intptr_t)(P.started + 1)) != thrd_success)
            break;
        thrd_detach(t);
        P.started++;
    }
    P.fn = fn;
    P.arg = arg;
    P.want = n - 1 < P.started ? n - 1 : P.started;
    P.open = 1;
    P.joined = 0;
    P.finished = 0;
    atomic_fetch_add(&P.job, 1);
    if (P.sleeping)
        cnd_broadcast(&P.go);
    mtx_unlock(&P.m);
    fn(arg[0]);
    mtx_lock(&P.m);
    /* closed: a thread not yet on its way finds nothing left to take */
    P.open = 0;
    while (P.finished < P.joined)
        cnd_wait(&P.done, &P.m);
    const int ran = P.joined + 1;
    P.busy = 0;
    mtx_unlock(&P.m);
    return ran;
}
