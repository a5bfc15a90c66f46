/*
 * file.h — draw: files written atomically, through cairo's stream writers.
 *
 * Every file raystep writes (PNG, SVG, PDF) goes first to a new file beside
 * its final name and is renamed over that name only once every byte is
 * written and on disk, so the name is either untouched or the whole file,
 * never a partial one. Writing is split from renaming so that a sequence of
 * files (a range of frames) can be written in full before any of them takes
 * its name: all of them, or none.
 *
 * A name that already exists and is not a regular file (a device such as
 * /dev/stdout or /dev/full, a pipe) cannot be replaced by a rename; it is
 * written directly, and write errors are reported just the same. A symbolic
 * link to a file is followed: the file it points to is replaced, the link
 * stays.
 */
#ifndef RS_DRAW_FILE_H
#define RS_DRAW_FILE_H

#include <cairo.h>

#include "core/error.h"

/* One file being written. Plain data; only the functions below change it. */
typedef struct rs_file {
    char *path;  /* the name asked for (a copy), as messages say it */
    char *dest;  /* what is renamed over: path, or the file a symbolic link path points to */
    char *tmp;   /* the temporary beside it, NULL when writing directly */
    int fd;      /* −1 once closed */
    int err;     /* errno of the first failed write, 0 if none */
    int failed;  /* 1 once anything went wrong: the file must not take its name */
} rs_file;

/* Starts writing path: creates the temporary file (or opens a device).
 * Returns RS_OK, or RS_ERR_IO/RS_ERR_NOMEM with e->file = path and
 * e->msg = "cannot write: <reason>" (nothing created). */
rs_status rs_file_open(rs_file *f, const char *path, rs_error *e);

/* A cairo_write_func_t: appends len bytes to the rs_file given as closure,
 * retrying short writes; on failure records errno and returns
 * CAIRO_STATUS_WRITE_ERROR, which puts the cairo surface in error. */
cairo_status_t rs_file_write(void *closure, const unsigned char *data, unsigned int len);

/* Ends writing: checks cs (the status of the cairo surface or stream that
 * wrote the file), then puts the bytes on disk (fsync), gives the file the
 * usual permissions (0666 less the umask) and closes it. The file keeps its
 * temporary name until rs_file_commit. On failure the temporary is removed
 * and the error filled as for rs_file_open. */
rs_status rs_file_finish(rs_file *f, cairo_status_t cs, rs_error *e);

/* Gives a finished file its name (rename) and frees f. On failure the
 * temporary is removed. */
rs_status rs_file_commit(rs_file *f, rs_error *e);

/* Abandons f at any stage before commit: closes it, removes the temporary,
 * frees f. Safe to call twice. */
void rs_file_discard(rs_file *f);

#endif
