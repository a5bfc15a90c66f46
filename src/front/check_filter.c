/*
 * check_filter.c — front: the system-call filter a student's submission
 * runs under (seccomp, Linux's own, no privilege needed once
 * PR_SET_NO_NEW_PRIVS is set).
 *
 * The submission is a student's ray caster: it needs memory and arithmetic,
 * nothing else. raystep runs as root on lab machines, where neither file
 * permissions nor RLIMIT_NPROC hold, so the filter forbids what could reach
 * beyond the child: opening a file for writing, making, renaming or removing
 * one, making a process or thread, running a program, signalling another
 * process, raising a limit, sockets, and the administrator's calls. A
 * forbidden call raises SIGSYS (SECCOMP_RET_TRAP); the handler records which
 * call in the memory raystep shares with the child and ends it, and changing
 * SIGSYS's handler is itself forbidden. docs/students.md lists what holds.
 */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stddef.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "check.h"

#if defined(__linux__) && (defined(__x86_64__) || defined(__aarch64__))
#include <linux/audit.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#define RS_HAVE_FILTER 1
#if defined(__x86_64__)
#define RS_AUDIT_ARCH AUDIT_ARCH_X86_64
#else
#define RS_AUDIT_ARCH AUDIT_ARCH_AARCH64
#endif
#endif

#define SYS(name) {__NR_##name, #name}

/* Calls forbidden whatever their arguments. */
static const struct {
    int nr;
    const char *name;
} forbidden[] = {
#ifdef RS_HAVE_FILTER
#ifdef __NR_fork
    SYS(fork), SYS(vfork),
#endif
#ifdef __NR_creat
    SYS(creat), SYS(unlink), SYS(rmdir), SYS(rename), SYS(link), SYS(symlink), SYS(mkdir),
    SYS(mknod), SYS(chmod), SYS(chown), SYS(lchown), SYS(utimes), SYS(futimesat),
#endif
#ifdef __NR_clone3
    SYS(clone3),
#endif
#ifdef __NR_openat2
    SYS(openat2),
#endif
#ifdef __NR_io_uring_setup
    SYS(io_uring_setup),
#endif
#ifdef __NR_fchmodat2
    SYS(fchmodat2),
#endif
    SYS(clone), SYS(execve), SYS(execveat), SYS(unlinkat), SYS(renameat), SYS(renameat2),
    SYS(linkat), SYS(symlinkat), SYS(mkdirat), SYS(mknodat), SYS(truncate), SYS(ftruncate),
    SYS(fchmod), SYS(fchmodat), SYS(fchown), SYS(fchownat), SYS(utimensat),
    SYS(setxattr), SYS(lsetxattr), SYS(fsetxattr), SYS(removexattr), SYS(lremovexattr),
    SYS(fremovexattr), SYS(socket), SYS(socketpair), SYS(ptrace), SYS(process_vm_writev),
    SYS(setrlimit), SYS(prlimit64), SYS(setpriority), SYS(mount), SYS(umount2),
    SYS(pivot_root), SYS(chroot), SYS(unshare), SYS(setns), SYS(reboot), SYS(swapon),
    SYS(swapoff), SYS(init_module), SYS(finit_module), SYS(delete_module), SYS(kexec_load),
    SYS(sethostname), SYS(setdomainname), SYS(settimeofday), SYS(clock_settime),
    SYS(adjtimex), SYS(acct), SYS(quotactl), SYS(bpf), SYS(perf_event_open),
    SYS(userfaultfd), SYS(fanotify_init), SYS(name_to_handle_at), SYS(open_by_handle_at),
    SYS(keyctl), SYS(add_key), SYS(request_key), SYS(rt_sigqueueinfo),
    SYS(rt_tgsigqueueinfo), SYS(pidfd_open), SYS(pidfd_send_signal), SYS(setuid),
    SYS(setgid), SYS(setreuid), SYS(setregid), SYS(setresuid), SYS(setresgid),
    SYS(setgroups), SYS(capset), SYS(syslog), SYS(fsopen), SYS(fsmount), SYS(move_mount),
    SYS(open_tree), SYS(memfd_create), SYS(sync), SYS(syncfs),
#endif
};
#define NFORBIDDEN (sizeof forbidden / sizeof forbidden[0])

/* Calls whose arguments decide. */
static const struct {
    int nr;
    const char *name;
} guarded[] = {
#ifdef RS_HAVE_FILTER
#ifdef __NR_open
    SYS(open),
#endif
    SYS(openat), SYS(kill), SYS(tkill), SYS(tgkill), SYS(rt_sigaction),
#endif
};

const char *rs_chk_syscall_name(int nr)
{
    for (size_t i = 0; i < NFORBIDDEN; i++)
        if (forbidden[i].nr == nr)
            return forbidden[i].name;
    for (size_t i = 0; i < sizeof guarded / sizeof guarded[0]; i++)
        if (guarded[i].nr == nr)
            return guarded[i].name;
    return NULL;
}

#ifdef RS_HAVE_FILTER
static rs_chk_where *where_at;

/* SIGSYS from the filter: which call, then the end. Async-signal-safe. */
static void on_sigsys(int sig, siginfo_t *si, void *uc)
{
    (void)sig, (void)uc;
    where_at->syscall = si->si_syscall;
    _exit(6);
}

#define STMT(code, k) BPF_STMT(code, k)
#define JUMP(code, k, t, f) BPF_JUMP(code, k, t, f)
#define ARG_LO(i) (offsetof(struct seccomp_data, args) + 8 * (i)) /* little-endian low word */

/* How guard tests an argument. */
enum { TRAP_ANY_BIT, TRAP_UNLESS, TRAP_IF };

/* Appends "if nr == N: load argument i; trap if it has a bit of k
 * (TRAP_ANY_BIT), is not k (TRAP_UNLESS) or is k (TRAP_IF)". The block ends
 * by reloading nr for the next test. */
static size_t guard(struct sock_filter *p, size_t n, int nr, int arg, int how, unsigned k)
{
    p[n++] = (struct sock_filter)JUMP(BPF_JMP | BPF_JEQ | BPF_K, (unsigned)nr, 0, 4);
    p[n++] = (struct sock_filter)STMT(BPF_LD | BPF_W | BPF_ABS, ARG_LO(arg));
    if (how == TRAP_ANY_BIT)
        p[n++] = (struct sock_filter)JUMP(BPF_JMP | BPF_JSET | BPF_K, k, 0, 1);
    else if (how == TRAP_UNLESS)
        p[n++] = (struct sock_filter)JUMP(BPF_JMP | BPF_JEQ | BPF_K, k, 1, 0);
    else
        p[n++] = (struct sock_filter)JUMP(BPF_JMP | BPF_JEQ | BPF_K, k, 0, 1);
    p[n++] = (struct sock_filter)STMT(BPF_RET | BPF_K, SECCOMP_RET_TRAP);
    p[n++] = (struct sock_filter)STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(struct seccomp_data, nr));
    return n;
}
#endif

int rs_chk_filter(rs_chk_where *at)
{
#ifdef RS_HAVE_FILTER
    where_at = at;
    at->syscall = -1;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_sigsys;
    sa.sa_flags = SA_SIGINFO;
    sigemptyset(&sa.sa_mask);
    if (sigaction(SIGSYS, &sa, NULL) != 0)
        return 0;
    const unsigned self = (unsigned)getpid();
    const unsigned writes = O_WRONLY | O_RDWR | O_CREAT | O_TRUNC | O_APPEND;
    struct sock_filter p[16 + 2 * NFORBIDDEN + 6 * 8];
    size_t n = 0;
    p[n++] = (struct sock_filter)STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(struct seccomp_data, arch));
    p[n++] = (struct sock_filter)JUMP(BPF_JMP | BPF_JEQ | BPF_K, RS_AUDIT_ARCH, 1, 0);
    p[n++] = (struct sock_filter)STMT(BPF_RET | BPF_K, SECCOMP_RET_KILL_PROCESS);
    p[n++] = (struct sock_filter)STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(struct seccomp_data, nr));
#if defined(__x86_64__)
    /* the x32 calls, numbered from 0x40000000, would pass every test below */
    p[n++] = (struct sock_filter)JUMP(BPF_JMP | BPF_JGE | BPF_K, 0x40000000u, 0, 1);
    p[n++] = (struct sock_filter)STMT(BPF_RET | BPF_K, SECCOMP_RET_KILL_PROCESS);
#endif
    for (size_t i = 0; i < NFORBIDDEN; i++) {
        p[n++] = (struct sock_filter)JUMP(BPF_JMP | BPF_JEQ | BPF_K, (unsigned)forbidden[i].nr, 0, 1);
        p[n++] = (struct sock_filter)STMT(BPF_RET | BPF_K, SECCOMP_RET_TRAP);
    }
#ifdef __NR_open
    n = guard(p, n, __NR_open, 1, TRAP_ANY_BIT, writes);
#endif
    n = guard(p, n, __NR_openat, 2, TRAP_ANY_BIT, writes);
    n = guard(p, n, __NR_kill, 0, TRAP_UNLESS, self);
    n = guard(p, n, __NR_tkill, 0, TRAP_UNLESS, self);
    n = guard(p, n, __NR_tgkill, 0, TRAP_UNLESS, self);
    n = guard(p, n, __NR_rt_sigaction, 0, TRAP_IF, (unsigned)SIGSYS);
    p[n++] = (struct sock_filter)STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW);
    struct sock_fprog prog = {.len = (unsigned short)n, .filter = p};
    if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0)
        return 0;
    return prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &prog) == 0;
#else
    (void)at;
    return 0;
#endif
}
