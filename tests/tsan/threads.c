/*
 * threads.c — tests: C11 threads seen by ThreadSanitizer (`make test TSAN=1`).
 *
 * glibc's <threads.h> functions call the POSIX thread functions inside the C
 * library, past the entry points ThreadSanitizer intercepts (gcc 12's and
 * clang 14's runtimes alike): a thread made by thrd_create is unknown to it
 * and crashes in its first instrumented call, and a join or a lock through
 * mtx_* would order nothing. The TSAN=1 build links with
 * -Wl,--wrap=thrd_create,... so that every call the program makes lands here
 * and goes through the intercepted pthread_* call. glibc's thrd_t is its
 * pthread_t, mtx_t and cnd_t have pthread_mutex_t's and pthread_cond_t's
 * layout: the C11 objects are passed on as they are.
 */
#include <errno.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <threads.h>

/* What a new thread runs: the C11 start function and its argument. */
typedef struct start {
    thrd_start_t func;
    void *arg;
} start;

static void *run_start(void *p)
{
    const start s = *(start *)p;
    free(p);
    return (void *)(intptr_t)s.func(s.arg);
}

static int status(int e)
{
    return e == 0 ? thrd_success : e == ENOMEM ? thrd_nomem : e == EBUSY ? thrd_busy
                                                          : e == ETIMEDOUT ? thrd_timedout : thrd_error;
}

int __wrap_thrd_create(thrd_t *t, thrd_start_t func, void *arg);
int __wrap_thrd_join(thrd_t t, int *res);
int __wrap_thrd_detach(thrd_t t);
void __wrap_call_once(once_flag *f, void (*fn)(void));
int __wrap_mtx_init(mtx_t *m, int type);
int __wrap_mtx_lock(mtx_t *m);
int __wrap_mtx_trylock(mtx_t *m);
int __wrap_mtx_unlock(mtx_t *m);
void __wrap_mtx_destroy(mtx_t *m);
int __wrap_cnd_init(cnd_t *c);
int __wrap_cnd_signal(cnd_t *c);
int __wrap_cnd_broadcast(cnd_t *c);
int __wrap_cnd_wait(cnd_t *c, mtx_t *m);
int __wrap_cnd_timedwait(cnd_t *c, mtx_t *m, const struct timespec *until);
void __wrap_cnd_destroy(cnd_t *c);

int __wrap_thrd_create(thrd_t *t, thrd_start_t func, void *arg)
{
    start *s = malloc(sizeof *s);
    if (!s)
        return thrd_nomem;
    *s = (start){func, arg};
    const int e = pthread_create(t, NULL, run_start, s);
    if (e)
        free(s);
    return status(e);
}

int __wrap_thrd_join(thrd_t t, int *res)
{
    void *r;
    const int e = pthread_join(t, &r);
    if (!e && res)
        *res = (int)(intptr_t)r;
    return status(e);
}

int __wrap_thrd_detach(thrd_t t) { return status(pthread_detach(t)); }

/* glibc's once_flag holds its pthread_once_t */
void __wrap_call_once(once_flag *f, void (*fn)(void)) { pthread_once((pthread_once_t *)f, fn); }

int __wrap_mtx_init(mtx_t *m, int type)
{
    pthread_mutexattr_t a;
    pthread_mutexattr_init(&a);
    if (type & mtx_recursive)
        pthread_mutexattr_settype(&a, PTHREAD_MUTEX_RECURSIVE);
    const int e = pthread_mutex_init((pthread_mutex_t *)m, &a);
    pthread_mutexattr_destroy(&a);
    return status(e);
}

int __wrap_mtx_lock(mtx_t *m) { return status(pthread_mutex_lock((pthread_mutex_t *)m)); }
int __wrap_mtx_trylock(mtx_t *m) { return status(pthread_mutex_trylock((pthread_mutex_t *)m)); }
int __wrap_mtx_unlock(mtx_t *m) { return status(pthread_mutex_unlock((pthread_mutex_t *)m)); }
void __wrap_mtx_destroy(mtx_t *m) { pthread_mutex_destroy((pthread_mutex_t *)m); }
int __wrap_cnd_init(cnd_t *c) { return status(pthread_cond_init((pthread_cond_t *)c, NULL)); }
int __wrap_cnd_signal(cnd_t *c) { return status(pthread_cond_signal((pthread_cond_t *)c)); }
int __wrap_cnd_broadcast(cnd_t *c) { return status(pthread_cond_broadcast((pthread_cond_t *)c)); }
void __wrap_cnd_destroy(cnd_t *c) { pthread_cond_destroy((pthread_cond_t *)c); }

int __wrap_cnd_wait(cnd_t *c, mtx_t *m)
{
    return status(pthread_cond_wait((pthread_cond_t *)c, (pthread_mutex_t *)m));
}

int __wrap_cnd_timedwait(cnd_t *c, mtx_t *m, const struct timespec *until)
{
    return status(pthread_cond_timedwait((pthread_cond_t *)c, (pthread_mutex_t *)m, until));
}
