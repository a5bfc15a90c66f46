/*
 * input.h — core: a file opened to be read (a scene, a lesson, a list of
 * lessons), regular files only.
 *
 * C's fopen blocks until a writer comes when the name is a named pipe
 * (FIFO), and a device such as /dev/zero or a terminal never ends or waits
 * for typing: a window reloading its scene, or a lesson loading one, would
 * freeze. The file is therefore opened without blocking and looked at
 * before any byte is read; only a regular file is read.
 */
#ifndef RS_INPUT_H
#define RS_INPUT_H

#include <stdio.h>

#include "error.h"

/* Opens path for reading ("rb") if it is a regular file. Returns RS_OK
 * and the stream in *f, or *f = NULL and the error (e->file = path):
 * RS_ERR_IO "cannot read: <reason>" when it cannot be opened, "cannot
 * read: <a named pipe (FIFO), a directory, a device...>, not a regular
 * file" when it is something else, RS_ERR_NOMEM when memory runs out.
 * Never blocks. */
rs_status rs_input_open(FILE **f, const char *path, rs_error *e);

#endif
