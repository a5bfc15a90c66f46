/*
 * file.c — draw: files written atomically (temporary file, fsync, rename),
 * never over an input, and no temporary left by a signal.
 */
#define _XOPEN_SOURCE 700 /* realpath is XSI, beyond the POSIX base the build asks for */

#include "draw/file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- temporaries removed on a signal ---------------------------------------------
 * A signal handler may call unlink() and raise() (both async-signal-safe)
 * and read lock-free atomics, nothing else of ours: the names are copied
 * into fixed slots, each with an atomic state, so the handler never reads
 * memory that malloc or free could be changing. A slot is written only
 * while FREE → CLAIMED (the handler skips it) and read by the handler once
 * IN_USE. Slots are taken round the table, so one just released is not
 * written again while a handler on another thread may still be reading it. */
#if ATOMIC_INT_LOCK_FREE != 2
#error "the signal handler's table needs lock-free atomic ints"
#endif
enum { SLOT_FREE, SLOT_CLAIMED, SLOT_IN_USE };
static struct {
    atomic_int state;
    char path[PATH_MAX];
} temps[RS_FILE_MAX_OPEN];
static atomic_int next_slot;

/* The handler: removes every temporary, then ends the process by the same
 * signal (SA_RESETHAND put back the default action; the signal is blocked
 * until the handler returns, and is then delivered), so the exit status
 * still says which signal it was. */
static void on_signal(int sig)
{
    const int saved = errno;
    for (int i = 0; i < RS_FILE_MAX_OPEN; i++)
        if (atomic_load(&temps[i].state) == SLOT_IN_USE)
            unlink(temps[i].path);
    raise(sig);
    errno = saved;
}

static const int caught[] = {SIGINT, SIGTERM, SIGHUP};

/* Installs the handler, once, for each of the signals that still has its
 * default action: an ignored one (nohup) stays ignored, and one that the
 * program handles itself (SDL turns SIGINT and SIGTERM into a quit event,
 * after which the window finishes or abandons its file the usual way)
 * keeps its handler. */
static void install(void)
{
    static atomic_flag done = ATOMIC_FLAG_INIT;
    if (atomic_flag_test_and_set(&done))
        return;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof caught / sizeof *caught; i++)
        sigaddset(&sa.sa_mask, caught[i]); /* one handler at a time */
    for (size_t i = 0; i < sizeof caught / sizeof *caught; i++) {
        struct sigaction old;
        if (sigaction(caught[i], NULL, &old) == 0 && !(old.sa_flags & SA_SIGINFO) &&
            old.sa_handler == SIG_DFL)
            sigaction(caught[i], &sa, NULL);
    }
}

/* Creates the temporary from template t (mkstemp) and names it in a slot.
 * The three signals are held off in this thread meanwhile, so the file
 * cannot exist unnamed when one arrives here. (One that another thread
 * takes in those few instructions, a render's idle worker, would miss it.)
 * Returns the descriptor (−1 with errno set) and the slot in *slot. */
static int create_temp(char *t, int *slot)
{
    *slot = -1;
    if (strlen(t) >= PATH_MAX) {
        errno = ENAMETOOLONG;
        return -1;
    }
    int i = -1;
    for (int k = 0; k < RS_FILE_MAX_OPEN && i < 0; k++) {
        const int j = (int)((unsigned)atomic_fetch_add(&next_slot, 1) % RS_FILE_MAX_OPEN);
        int expect = SLOT_FREE;
        if (atomic_compare_exchange_strong(&temps[j].state, &expect, SLOT_CLAIMED))
            i = j;
    }
    if (i < 0) {
        errno = EMFILE;
        return -1;
    }
    install();
    sigset_t block, old;
    sigemptyset(&block);
    for (size_t k = 0; k < sizeof caught / sizeof *caught; k++)
        sigaddset(&block, caught[k]);
    pthread_sigmask(SIG_BLOCK, &block, &old);
    const int fd = mkstemp(t);
    const int err = errno;
    if (fd >= 0) {
        strcpy(temps[i].path, t);
        atomic_store(&temps[i].state, SLOT_IN_USE);
        *slot = i;
    } else {
        atomic_store(&temps[i].state, SLOT_FREE);
    }
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    errno = err;
    return fd;
}

/* Forgets the slot *slot names, once its temporary is gone (renamed or
 * removed). */
static void release(int *slot)
{
    if (*slot >= 0)
        atomic_store(&temps[*slot].state, SLOT_FREE);
    *slot = -1;
}

/* ---- inputs ------------------------------------------------------------------------ */

/* The files this run reads (rs_file_input), by name: looked at again at
 * each check, so that what is at the name now is what is protected. */
static char **inputs;
static int ninputs, inputs_cap;

void rs_file_input(const char *path)
{
    for (int i = 0; i < ninputs; i++)
        if (strcmp(inputs[i], path) == 0)
            return;
    if (ninputs == inputs_cap) {
        const int cap = inputs_cap ? 2 * inputs_cap : 8;
        char **grown = realloc(inputs, (size_t)cap * sizeof *grown);
        if (!grown)
            return;
        inputs = grown;
        inputs_cap = cap;
    }
    char *copy = malloc(strlen(path) + 1);
    if (copy) {
        strcpy(copy, path);
        inputs[ninputs++] = copy;
    }
}

/* The input that is the file sb describes (the same device and inode, so
 * through any link), or NULL. */
static const char *input_at(const struct stat *sb)
{
    struct stat ib;
    for (int i = 0; i < ninputs; i++)
        if (stat(inputs[i], &ib) == 0 && ib.st_dev == sb->st_dev && ib.st_ino == sb->st_ino)
            return inputs[i];
    return NULL;
}

/* 1 if the existing regular file sb at path may not be written: no write
 * permission for anyone, or none for this user. Root may write anything,
 * so the mode bits decide for root too. */
static int read_only(const char *path, const struct stat *sb)
{
    return (sb->st_mode & 0222) == 0 || access(path, W_OK) != 0;
}

/* The refusals for an existing regular file sb at path. */
static rs_status refuse(const char *path, const struct stat *sb, int force, rs_error *e)
{
    const char *in = input_at(sb);
    if (in)
        return rs_error_set(e, RS_ERR_IO, path, 0, 0,
                            "cannot write: the output would replace the input %s", in);
    if (!force && read_only(path, sb))
        return rs_error_set(e, RS_ERR_IO, path, 0, 0, "cannot write: the file is read-only");
    return RS_OK;
}

int rs_file_read_only(const rs_error *e)
{
    return e->fmt && strcmp(e->fmt, "cannot write: the file is read-only") == 0; /* refuse()'s */
}

rs_status rs_file_check(const char *path, int force, rs_error *e)
{
    struct stat sb;
    return stat(path, &sb) == 0 && S_ISREG(sb.st_mode) ? refuse(path, &sb, force, e) : RS_OK;
}

/* ---- writing ------------------------------------------------------------------------ */

/* The temporary name beside path: "DIR/.BASE.XXXXXX", in path's directory so
 * that rename() stays within one file system and is atomic. Returns a
 * malloc'd template for mkstemp, or NULL when out of memory. */
static char *temp_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    const size_t dir = slash ? (size_t)(slash - path + 1) : 0;
    const size_t n = strlen(path) + sizeof "..XXXXXX";
    char *t = malloc(n);
    if (t)
        snprintf(t, n, "%.*s.%s.XXXXXX", (int)dir, path, path + dir);
    return t;
}

/* The permissions a file created with open(…, 0666) would have had; mkstemp
 * creates 0600, which would make every picture private. */
static mode_t usual_mode(void)
{
    const mode_t mask = umask(022);
    umask(mask);
    return (mode_t)0666 & ~mask;
}

static rs_status fail(rs_file *f, rs_error *e, rs_status st, const char *why)
{
    rs_error_set(e, st, f->path, 0, 0, "cannot write: %s", why);
    rs_file_discard(f);
    return st;
}

/* The failure of a name whose folder is missing ("out/new/a.png" before
 * mkdir out/new): says which folder, the part of the name before its last
 * '/', rather than the bare "No such file or directory". */
static rs_status no_folder(rs_file *f, rs_error *e)
{
    const char *slash = strrchr(f->dest, '/');
    char folder[PATH_MAX];
    snprintf(folder, sizeof folder, "%.*s", slash ? (int)(slash - f->dest) : 1, slash ? f->dest : ".");
    rs_error_set(e, RS_ERR_IO, f->path, 0, 0, "cannot write: the folder %s does not exist", folder);
    rs_file_discard(f);
    return RS_ERR_IO;
}

/* The name the file is renamed to: path itself, or, when path is a symbolic
 * link to an existing file, that file, so that the link stays a link (and
 * /dev/stdout redirected to a file is never replaced by one). malloc'd. */
static char *destination(const char *path)
{
    struct stat lb;
    char *target = lstat(path, &lb) == 0 && S_ISLNK(lb.st_mode) ? realpath(path, NULL) : NULL;
    if (target)
        return target;
    char *copy = malloc(strlen(path) + 1);
    if (copy)
        strcpy(copy, path);
    return copy;
}

rs_status rs_file_open(rs_file *f, const char *path, int force, rs_error *e)
{
    memset(f, 0, sizeof *f);
    f->fd = -1;
    f->mode = -1;
    f->slot = -1;
    struct stat sb;
    const int exists = stat(path, &sb) == 0;
    const int special = exists && !S_ISREG(sb.st_mode) && !S_ISDIR(sb.st_mode);
    if (exists && S_ISREG(sb.st_mode)) {
        const rs_status st = refuse(path, &sb, force, e);
        if (st != RS_OK)
            return st;
        f->mode = (int)(sb.st_mode & 0777);
    }
    f->path = malloc(strlen(path) + 1);
    if (f->path)
        strcpy(f->path, path);
    if (!special) {
        f->dest = destination(path);
        f->tmp = f->dest ? temp_name(f->dest) : NULL;
    }
    if (!f->path || (!special && !f->tmp)) {
        free(f->path);
        free(f->dest);
        free(f->tmp);
        f->path = f->dest = f->tmp = NULL;
        return rs_error_set(e, RS_ERR_NOMEM, path, 0, 0, "cannot write: out of memory");
    }
    if (exists && S_ISDIR(sb.st_mode)) {
        /* mkstemp would succeed beside it, and only rename would refuse */
        free(f->tmp);
        f->tmp = NULL;
        return fail(f, e, RS_ERR_IO, strerror(EISDIR));
    }
    f->fd = special ? open(path, O_WRONLY | O_TRUNC) : create_temp(f->tmp, &f->slot);
    if (f->fd < 0) {
        const int err = errno;
        free(f->tmp); /* nothing was created: nothing to unlink */
        f->tmp = NULL;
        return err == ENOENT && !special ? no_folder(f, e) : fail(f, e, RS_ERR_IO, strerror(err));
    }
    return RS_OK;
}

cairo_status_t rs_file_write(void *closure, const unsigned char *data, unsigned int len)
{
    rs_file *f = closure;
    while (len > 0 && !f->failed) {
        const ssize_t w = write(f->fd, data, len);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            f->err = w < 0 ? errno : EIO;
            f->failed = 1;
            break;
        }
        data += w;
        len -= (unsigned)w;
    }
    return f->failed ? CAIRO_STATUS_WRITE_ERROR : CAIRO_STATUS_SUCCESS;
}

rs_status rs_file_finish(rs_file *f, cairo_status_t cs, rs_error *e)
{
    if (f->err)
        return fail(f, e, RS_ERR_IO, strerror(f->err));
    if (cs != CAIRO_STATUS_SUCCESS)
        return fail(f, e, cs == CAIRO_STATUS_NO_MEMORY ? RS_ERR_NOMEM : RS_ERR_IO,
                    cairo_status_to_string(cs));
    /* The bytes must be on disk before the name points at them, or a crash
     * could leave a complete name over an empty file. Devices and pipes
     * cannot be synced (EINVAL) and need not be. */
    if (fsync(f->fd) != 0 && errno != EINVAL && errno != EROFS)
        return fail(f, e, RS_ERR_IO, strerror(errno));
    if (f->tmp && fchmod(f->fd, f->mode >= 0 ? (mode_t)f->mode : usual_mode()) != 0)
        return fail(f, e, RS_ERR_IO, strerror(errno));
    const int fd = f->fd;
    f->fd = -1;
    if (close(fd) != 0)
        return fail(f, e, RS_ERR_IO, strerror(errno));
    return RS_OK;
}

rs_status rs_file_commit(rs_file *f, rs_error *e)
{
    /* An input may have come since the file was opened: a lesson loads its
     * scenes as it runs, after its deck's PDF was opened. */
    struct stat sb;
    const char *in = f->tmp && stat(f->dest, &sb) == 0 ? input_at(&sb) : NULL;
    if (in) {
        rs_error_set(e, RS_ERR_IO, f->path, 0, 0,
                     "cannot write: the output would replace the input %s", in);
        rs_file_discard(f);
        return RS_ERR_IO;
    }
    if (f->tmp && rename(f->tmp, f->dest) != 0)
        return fail(f, e, RS_ERR_IO, strerror(errno));
    release(&f->slot);
    free(f->tmp);
    free(f->dest);
    free(f->path);
    f->tmp = f->dest = f->path = NULL;
    return RS_OK;
}

void rs_file_discard(rs_file *f)
{
    if (f->fd >= 0)
        close(f->fd);
    f->fd = -1;
    if (f->tmp)
        unlink(f->tmp);
    release(&f->slot);
    free(f->tmp);
    free(f->dest);
    free(f->path);
    f->tmp = f->dest = f->path = NULL;
}
