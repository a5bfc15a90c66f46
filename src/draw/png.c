/*
 * png.c — draw: the physical screen as a PNG file, written through cairo.
 *
 * Layer: draw (cairo). Depends on png.h, core/image.h, cairo, POSIX
 * (mkstemp, fchmod, fsync, rename).
 *
 * rs_image's pixels are 0x00RRGGBB words, which is exactly cairo's
 * CAIRO_FORMAT_RGB24, so the buffer is wrapped rather than converted whenever
 * cairo's row stride allows it.
 */
#include "png.h"

#include <cairo.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Where cairo's stream writer puts the bytes, and the errno of the first
 * failed write (cairo itself only reports "write error"). */
typedef struct png_sink {
    FILE *f;
    int err;
} png_sink;

static cairo_status_t sink_write(void *closure, const unsigned char *data, unsigned int len)
{
    png_sink *k = closure;
    if (fwrite(data, 1, len, k->f) != len) {
        if (!k->err)
            k->err = errno ? errno : EIO;
        return CAIRO_STATUS_WRITE_ERROR;
    }
    return CAIRO_STATUS_SUCCESS;
}

/* A cairo surface showing im. When cairo's stride for this width is the
 * image's own row length the buffer is shared (cairo only reads it here);
 * otherwise the rows are copied into a surface cairo allocates, since cairo
 * requires its own stride. The caller destroys the surface and checks its
 * status. */
static cairo_surface_t *surface_of(const rs_image *im)
{
    const int row = im->w * (int)sizeof *im->px;
    const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_RGB24, im->w);
    if (stride == row)
        return cairo_image_surface_create_for_data((unsigned char *)im->px, CAIRO_FORMAT_RGB24,
                                                   im->w, im->h, stride);
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, im->w, im->h);
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS)
        return s;
    cairo_surface_flush(s);
    unsigned char *data = cairo_image_surface_get_data(s);
    const size_t own = (size_t)cairo_image_surface_get_stride(s);
    for (int y = 0; y < im->h; y++)
        memcpy(data + (size_t)y * own, im->px + (size_t)y * (size_t)im->w, (size_t)row);
    cairo_surface_mark_dirty(s);
    return s;
}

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

rs_status rs_png_write(const rs_image *im, const char *path, rs_error *e)
{
    char *tmp = temp_name(path);
    if (!tmp)
        return rs_error_set(e, RS_ERR_NOMEM, path, 0, 0, "cannot write: out of memory");
    int fd = mkstemp(tmp);
    if (fd < 0) {
        int err = errno;
        free(tmp);
        return rs_error_set(e, RS_ERR_IO, path, 0, 0, "cannot write: %s", strerror(err));
    }
    png_sink k = {fdopen(fd, "wb"), 0};
    const char *why = NULL;
    rs_status st = RS_ERR_IO;
    if (!k.f) {
        k.err = errno;
        close(fd);
    } else {
        cairo_surface_t *s = surface_of(im);
        cairo_status_t cs = cairo_surface_status(s);
        if (cs == CAIRO_STATUS_SUCCESS)
            cs = cairo_surface_write_to_png_stream(s, sink_write, &k);
        cairo_surface_destroy(s);
        if (cs == CAIRO_STATUS_NO_MEMORY)
            st = RS_ERR_NOMEM;
        if (cs != CAIRO_STATUS_SUCCESS && !k.err)
            why = cairo_status_to_string(cs);
        /* The bytes must be on disk before the name points at them, or a
         * crash could leave a complete name over an empty file. */
        if (!why && !k.err && fflush(k.f) != 0)
            k.err = errno;
        if (!why && !k.err && fsync(fd) != 0 && errno != EINVAL)
            k.err = errno;
        if (!why && !k.err && fchmod(fd, usual_mode()) != 0)
            k.err = errno;
        if (fclose(k.f) != 0 && !why && !k.err)
            k.err = errno;
    }
    if (!why && !k.err && rename(tmp, path) != 0)
        k.err = errno;
    if (why || k.err) {
        unlink(tmp);
        free(tmp);
        return rs_error_set(e, st, path, 0, 0, "cannot write: %s", why ? why : strerror(k.err));
    }
    free(tmp);
    return RS_OK;
}
