/*
 * pool.c — core: threads kept waiting between frames (pool.h).
 *
 * Starting and joining threads for every frame costs a noticeable part of
 * a short frame (docs/performance.md has the figures); a kept thread is
 * woken by a condition variable. The threads
 * wait for the whole life of the process: one who never calls
 * rs_pool_run has none.
 */
#include "pool.h"

#include <stdint.h>
#include <threads.h>

#define POOL_MAX 256

static struct {
    mtx_t m;
    cnd_t go, done;
    int ready;          /* m, go and done exist */
    int started;        /* kept threads, numbered 1 .. started */
    int busy;           /* a call is using them */
    unsigned job;       /* bumped for each call they serve */
    int want;           /* the threads 1 .. want run this job */
    int finished;       /* of those, how many have returned */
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

static int kept(void *self)
{
    const int id = (int)(intptr_t)self;
    mtx_lock(&P.m);
    /* started by rs_pool_run under the lock, which it holds until it has
     * bumped P.job for the call it starts this thread for: that job is new */
    unsigned seen = P.job - 1;
    for (;;) {
        while (P.job == seen)
            cnd_wait(&P.go, &P.m);
        seen = P.job;
        if (id > P.want)
            continue;
        const rs_pool_fn fn = P.fn;
        void *a = P.arg[id];
        mtx_unlock(&P.m);
        fn(a);
        mtx_lock(&P.m);
        if (++P.finished == P.want)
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
    const int want = n - 1 < P.started ? n - 1 : P.started;
    P.fn = fn;
    P.arg = arg;
    P.want = want;
    P.finished = 0;
    P.job++;
    cnd_broadcast(&P.go);
    mtx_unlock(&P.m);
    fn(arg[0]);
    mtx_lock(&P.m);
    while (P.finished < want)
        cnd_wait(&P.done, &P.m);
    P.busy = 0;
    mtx_unlock(&P.m);
    return want + 1;
}
