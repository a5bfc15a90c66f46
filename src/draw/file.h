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
 *
 * An output never replaces an input: the files a run reads are named with
 * rs_file_input, and a file to be replaced that is one of them (the same
 * st_dev and st_ino: the same path, a symbolic link or a hard link to it)
 * is refused. A replaced file keeps its permissions; a read-only one is
 * refused unless the caller says to replace it (the command's --force).
 *
 * A temporary file is named in a fixed table until it takes its name or is
 * removed, and SIGINT, SIGTERM and SIGHUP (where they still have their
 * default action) remove every one named there before the signal ends the
 * process, so an interrupted run leaves no hidden temporary behind.
 */
#ifndef RS_DRAW_FILE_H
#define RS_DRAW_FILE_H

#include <cairo.h>

#include "core/error.h"

/* One file being written. Plain data; only the functions below change it. */
/* Temporary files that can exist at once (the signal handler's table);
 * rs_file_open refuses one more. */
#define RS_FILE_MAX_OPEN 128

typedef struct rs_file {
    char *path;  /* the name asked for (a copy), as messages say it */
    char *dest;  /* what is renamed over: path, or the file a symbolic link path points to */
    char *tmp;   /* the temporary beside it, NULL when writing directly */
    int fd;      /* −1 once closed */
    int err;     /* errno of the first failed write, 0 if none */
    int failed;  /* 1 once anything went wrong: the file must not take its name */
    int mode;    /* the permissions to give it: the replaced file's, or −1 for the usual ones */
    int slot;    /* its place in the signal handler's table, −1 if none */
} rs_file;

/* Names a file this run reads (a scene, a lesson), so that no output
 * replaces it. The name is kept and looked at again whenever a file is
 * about to be replaced, so a file renamed over it later (a live reload)
 * is protected too. Out of memory, the name is not kept. */
void rs_file_input(const char *path);

/* Starts writing path: creates the temporary file (or opens a device).
 * An existing file at path that is an input (rs_file_input) is refused,
 * and so is a read-only one unless force is 1. Returns RS_OK, or
 * RS_ERR_IO/RS_ERR_NOMEM with e->file = path and e->msg = "cannot write:
 * <reason>" (nothing created): "the output would replace the input
 * INPUT", "the file is read-only", an errno's words. */
rs_status rs_file_open(rs_file *f, const char *path, int force, rs_error *e);

/* 1 if e is rs_file_open's refusal of a read-only file, which a command
 * may follow with how to ask for it (--force). */
int rs_file_read_only(const rs_error *e);

/* The refusals of rs_file_open that need no file to be created: path is an
 * input, or read-only without force. Lets a command refuse before long
 * work (a large render). Returns RS_OK or the error as rs_file_open. */
rs_status rs_file_check(const char *path, int force, rs_error *e);

/* A cairo_write_func_t: appends len bytes to the rs_file given as closure,
 * retrying short writes; on failure records errno and returns
 * CAIRO_STATUS_WRITE_ERROR, which puts the cairo surface in error. */
cairo_status_t rs_file_write(void *closure, const unsigned char *data, unsigned int len);

/* Ends writing: checks cs (the status of the cairo surface or stream that
 * wrote the file), then puts the bytes on disk (fsync), gives the file the
 * permissions of the file it replaces, or the usual ones for a new name
 * (0666 less the umask), and closes it. The file keeps its
 * temporary name until rs_file_commit. On failure the temporary is removed
 * and the error filled as for rs_file_open. */
rs_status rs_file_finish(rs_file *f, cairo_status_t cs, rs_error *e);

/* Gives a finished file its name (rename) and frees f; refused, as in
 * rs_file_open, if the name now is an input. On failure the temporary is
 * removed. */
rs_status rs_file_commit(rs_file *f, rs_error *e);

/* Abandons f at any stage before commit: closes it, removes the temporary,
 * frees f. Safe to call twice. */
void rs_file_discard(rs_file *f);

#endif
