/*
 * check_run.c — front: a student's submission run in a contained child
 * process, its records passed on as they come.
 *
 * What holds, in order of set-up in the child (docs/students.md):
 *   - its own process group, which raystep kills whole at the end, and
 *     PR_SET_PDEATHSIG, so that it dies with raystep;
 *   - its working folder an empty temporary one, stdin /dev/null, no file
 *     descriptor of raystep's but the pipe back and stdout/stderr;
 *   - RLIMIT_CPU (SIGXCPU, then SIGKILL a second later), RLIMIT_AS (what
 *     raystep's own image takes plus mem_mib: an allocation beyond fails),
 *     RLIMIT_FSIZE, no core file;
 *   - the system-call filter (check_filter.c);
 *   - and raystep's wall-clock limit, which catches a loop that sleeps.
 * Only then is the shared object loaded, so its constructors run contained.
 */
#define _GNU_SOURCE /* close_range, pipe2, on_exit */
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "check.h"

/* Bytes of address space the process has now (/proc/self/statm's first
 * field), 0 if unknown. */
static unsigned long long vm_size(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    unsigned long long pages = 0;
    if (f) {
        if (fscanf(f, "%llu", &pages) != 1)
            pages = 0;
        fclose(f);
    }
    return pages * (unsigned long long)sysconf(_SC_PAGESIZE);
}

static void limit(int what, rlim_t soft, rlim_t hard)
{
    struct rlimit r = {soft, hard};
    setrlimit(what, &r);
}

/* exit() called by the submission: its status goes to raystep through the
 * shared record, and the process ends at once, before the handlers that a
 * sanitizer's runtime registered first (LeakSanitizer's would start a
 * thread, which the filter forbids). */
static rs_chk_where *exiting;
static void on_exit_call(int status, void *arg)
{
    (void)arg;
    exiting->exit_status = status;
    _exit(8);
}

/* The child, up to the student's code. Never returns. */
static void child(const char *so, const char *dir, const rs_chk_scene *sc,
                  const rs_chk_limits *lim, int fd, rs_chk_where *at)
{
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() == 1) /* raystep died before the line above */
        _exit(7);
    /* a crash kills the child with its signal, even where a sanitizer's
     * runtime would catch it, report it and exit */
    const int crashes[] = {SIGPIPE, SIGSEGV, SIGBUS, SIGFPE, SIGILL};
    for (size_t i = 0; i < sizeof crashes / sizeof crashes[0]; i++)
        signal(crashes[i], SIG_DFL);
    if (chdir(dir) != 0)
        _exit(7);
    const int null = open("/dev/null", O_RDWR);
    if (null < 0 || dup2(null, 0) < 0 || dup2(fd, 3) < 0)
        _exit(7);
    if (dup2(lim->quiet ? null : 2, 1) < 0 || (lim->quiet && dup2(null, 2) < 0))
        _exit(7);
    if (close_range(4, ~0u, 0) != 0) /* a kernel before 5.9 */
        for (int i = 4; i < 1024; i++)
            close(i);
    const rlim_t cpu = (rlim_t)lim->cpu_s;
    limit(RLIMIT_CPU, cpu, cpu + 1);
    const unsigned long long as = vm_size() + ((unsigned long long)lim->mem_mib << 20);
    limit(RLIMIT_AS, (rlim_t)as, (rlim_t)as);
    limit(RLIMIT_FSIZE, 1 << 20, 1 << 20);
    limit(RLIMIT_CORE, 0, 0);
    limit(RLIMIT_NOFILE, 64, 64);
    exiting = at;
    on_exit(on_exit_call, NULL);
    at->filtered = rs_chk_filter(at);
    _exit(rs_chk_child(so, sc, 3, at));
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Reads records from fd until the end, a stop from take, or the wall-clock
 * limit, which counts only the time spent waiting for the child (not the
 * comparison's, however large the scene). Returns 0 at the end of the
 * stream before RS_Q_END, 1 stopped, 2 out of time, 3 at RS_Q_END. */
static int pump(int fd, double wall, int (*take)(void *, const rs_chk_rec *), void *ctx)
{
    char buf[sizeof(rs_chk_rec) * 512];
    size_t have = 0;
    double waited = 0;
    for (;;) {
        if (waited >= wall)
            return 2;
        struct pollfd p = {fd, POLLIN, 0};
        const double t0 = now();
        int r = poll(&p, 1, (int)((wall - waited) * 1000) + 1);
        waited += now() - t0;
        if (r <= 0)
            continue; /* EINTR, or the time is up: tested above */
        ssize_t n = read(fd, buf + have, sizeof buf - have);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return 0;
        have += (size_t)n;
        size_t used = 0;
        while (have - used >= sizeof(rs_chk_rec)) {
            rs_chk_rec rec;
            memcpy(&rec, buf + used, sizeof rec);
            used += sizeof rec;
            if (take(ctx, &rec))
                return 1;
            if (rec.q == RS_Q_END)
                return 3;
        }
        memmove(buf, buf + used, have - used);
        have -= used;
    }
}

void rs_chk_run(const char *so, const char *dir, const rs_chk_scene *sc,
                const rs_chk_limits *lim, int (*take)(void *ctx, const rs_chk_rec *r), void *ctx,
                rs_chk_outcome *out)
{
    memset(out, 0, sizeof *out);
    rs_chk_where *at = mmap(NULL, sizeof *at, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    int fds[2];
    if (at == MAP_FAILED) {
        out->end = RS_END_SETUP;
        snprintf(out->msg, sizeof out->msg, "mmap: %s", strerror(errno));
        return;
    }
    memset(at, 0, sizeof *at);
    at->q = at->x = at->y = at->obj = at->syscall = at->exit_status = -1;
    if (pipe2(fds, O_CLOEXEC) != 0) {
        out->end = RS_END_SETUP;
        snprintf(out->msg, sizeof out->msg, "pipe: %s", strerror(errno));
        munmap(at, sizeof *at);
        return;
    }
    fflush(NULL); /* nothing buffered of raystep's is written twice */
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        child(so, dir, sc, lim, fds[1], at);
    }
    close(fds[1]);
    if (pid < 0) {
        out->end = RS_END_SETUP;
        snprintf(out->msg, sizeof out->msg, "fork: %s", strerror(errno));
        close(fds[0]);
        munmap(at, sizeof *at);
        return;
    }
    setpgid(pid, pid); /* as the child does, whichever runs first */
    const int how = pump(fds[0], lim->wall_s, take, ctx);
    kill(-pid, SIGKILL); /* the child's group: whatever it left running */
    kill(pid, SIGKILL);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
        ;
    close(fds[0]);
    out->at = *at;
    out->contained = at->filtered;
    if (how == 3)
        out->end = RS_END_DONE;
    else if (how == 1)
        out->end = RS_END_STOPPED;
    else if (how == 2)
        out->end = RS_END_WALL;
    else if (at->syscall >= 0)
        out->end = RS_END_FORBIDDEN;
    else if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGXCPU ||
                                     (WTERMSIG(status) == SIGKILL)))
        out->end = RS_END_CPU;
    else if (WIFSIGNALED(status))
        out->end = RS_END_SIGNAL, out->sig = WTERMSIG(status);
    else if (WIFEXITED(status) && (WEXITSTATUS(status) == 3 || WEXITSTATUS(status) == 5)) {
        out->end = RS_END_LOAD;
        snprintf(out->msg, sizeof out->msg, "%s", at->msg);
        out->sig = WEXITSTATUS(status);
    } else
        out->end = RS_END_EXIT, out->sig = at->exit_status >= 0 ? at->exit_status
                                          : WIFEXITED(status) ? WEXITSTATUS(status) : 0;
    munmap(at, sizeof *at);
}
