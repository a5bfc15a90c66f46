/*
 * file.c — draw: files written atomically (temporary file, fsync, rename).
 */
#define _XOPEN_SOURCE 700 /* realpath is XSI, beyond the POSIX base the build asks for */

#include "draw/file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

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

/* The name the file is renamed to: path itself, or, when path is a symbolic
 * link to an existing file, that file, so that the link stays a link (and
 * /dev/stdout redirected to a file is never replaced by one). malloc'd. */
static char *destination(const char *path)
{
    struct stat lb;
    char *real = lstat(path, &lb) == 0 && S_ISLNK(lb.st_mode) ? realpath(path, NULL) : NULL;
    if (real)
        return real;
    char *copy = malloc(strlen(path) + 1);
    if (copy)
        strcpy(copy, path);
    return copy;
}

rs_status rs_file_open(rs_file *f, const char *path, rs_error *e)
{
    memset(f, 0, sizeof *f);
    f->fd = -1;
    struct stat sb;
    const int exists = stat(path, &sb) == 0;
    const int special = exists && !S_ISREG(sb.st_mode) && !S_ISDIR(sb.st_mode);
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
    f->fd = special ? open(path, O_WRONLY | O_TRUNC) : mkstemp(f->tmp);
    if (f->fd < 0) {
        const int err = errno;
        free(f->tmp); /* nothing was created: nothing to unlink */
        f->tmp = NULL;
        return fail(f, e, RS_ERR_IO, strerror(err));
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
    if (f->tmp && fchmod(f->fd, usual_mode()) != 0)
        return fail(f, e, RS_ERR_IO, strerror(errno));
    const int fd = f->fd;
    f->fd = -1;
    if (close(fd) != 0)
        return fail(f, e, RS_ERR_IO, strerror(errno));
    return RS_OK;
}

rs_status rs_file_commit(rs_file *f, rs_error *e)
{
    if (f->tmp && rename(f->tmp, f->dest) != 0)
        return fail(f, e, RS_ERR_IO, strerror(errno));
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
    free(f->tmp);
    free(f->dest);
    free(f->path);
    f->tmp = f->dest = f->path = NULL;
}
