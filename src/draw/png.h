/*
 * png.h — draw: writing the physical screen to a PNG file through cairo.
 */
#ifndef RS_DRAW_PNG_H
#define RS_DRAW_PNG_H

#include <stdint.h>

#include "core/error.h"

/* Writes the w × h picture px (row-major from the top row, 0x00RRGGBB words,
 * as the core's pictures are) to the PNG file at path, atomically: the
 * picture goes to a new file in path's directory, which is renamed over path
 * only once complete, so path is either untouched or the whole picture, never
 * a partial file. The file keeps the permissions of the one it replaces, or
 * gets the usual ones (0666 less the umask); an input of the run is never
 * replaced, nor a read-only file unless force is 1 (file.h).
 * Returns RS_OK, or RS_ERR_IO (or RS_ERR_NOMEM) with e->file = path and
 * e->msg = "cannot write: <reason>"; nothing is left behind on failure. */
rs_status rs_png_write(int w, int h, const uint32_t *px, const char *path, int force, rs_error *e);

#endif
