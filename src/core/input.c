/*
 * input.c — core: a file opened to be read, regular files only (see
 * input.h).
 */
#include "input.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "msg.h"

/* What a file that is not a regular one is, in words for the message. */
static const char *kind_of(mode_t m)
{
    if (S_ISFIFO(m))
        return N_("a named pipe (FIFO)");
    if (S_ISDIR(m))
        return N_("a directory");
    if (S_ISCHR(m) || S_ISBLK(m))
        return N_("a device");
    if (S_ISSOCK(m))
        return N_("a socket");
    return N_("a special file");
}

rs_status rs_input_open(FILE **f, const char *path, rs_error *e)
{
    *f = NULL;
    /* O_NONBLOCK makes open() return at once on a FIFO with no writer;
     * the descriptor is then looked at, not the name, so nothing can be
     * swapped in between. */
    const int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return rs_error_set(e, RS_ERR_IO, path, 0, 0, "cannot read: %s", strerror(errno));
    struct stat sb;
    if (fstat(fd, &sb) != 0) {
        const int err = errno;
        close(fd);
        return rs_error_set(e, RS_ERR_IO, path, 0, 0, "cannot read: %s", strerror(err));
    }
    if (!S_ISREG(sb.st_mode)) {
        close(fd);
        return rs_error_set(e, RS_ERR_IO, path, 0, 0, "cannot read: %s, not a regular file",
                            kind_of(sb.st_mode));
    }
    /* A regular file's reads do not block anyway; blocking reads are what
     * the callers' stdio loops expect. */
    const int flags = fcntl(fd, F_GETFL);
    if (flags >= 0)
        fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    *f = fdopen(fd, "rb");
    if (!*f) {
        const int err = errno;
        close(fd);
        return rs_error_set(e, err == ENOMEM ? RS_ERR_NOMEM : RS_ERR_IO, path, 0, 0,
                            "cannot read: %s", strerror(err));
    }
    return RS_OK;
}
