/*
 * png.c — draw: the physical screen as a PNG file, written through cairo.
 *
 * The picture's pixels are 0x00RRGGBB words, which is exactly cairo's
 * CAIRO_FORMAT_RGB24, so the buffer is wrapped rather than converted whenever
 * cairo's row stride allows it.
 */
#include "png.h"

#include <cairo.h>
#include <string.h>

#include "draw/file.h"

/* A cairo surface showing the w × h picture px. When cairo's stride for this width is the
 * image's own row length the buffer is shared (cairo only reads it here);
 * otherwise the rows are copied into a surface cairo allocates, since cairo
 * requires its own stride. The caller destroys the surface and checks its
 * status. */
static cairo_surface_t *surface_of(int w, int h, const uint32_t *px)
{
    const int row = w * (int)sizeof *px;
    const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_RGB24, w);
    if (stride == row)
        return cairo_image_surface_create_for_data((unsigned char *)px, CAIRO_FORMAT_RGB24, w, h,
                                                   stride);
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS)
        return s;
    cairo_surface_flush(s);
    unsigned char *data = cairo_image_surface_get_data(s);
    const size_t own = (size_t)cairo_image_surface_get_stride(s);
    for (int y = 0; y < h; y++)
        memcpy(data + (size_t)y * own, px + (size_t)y * (size_t)w, (size_t)row);
    cairo_surface_mark_dirty(s);
    return s;
}

rs_status rs_png_write(int w, int h, const uint32_t *px, const char *path, int force, rs_error *e)
{
    rs_file f;
    rs_status st = rs_file_open(&f, path, force, e);
    if (st != RS_OK)
        return st;
    cairo_surface_t *s = surface_of(w, h, px);
    cairo_status_t cs = cairo_surface_status(s);
    if (cs == CAIRO_STATUS_SUCCESS)
        cs = cairo_surface_write_to_png_stream(s, rs_file_write, &f);
    cairo_surface_destroy(s);
    st = rs_file_finish(&f, cs, e);
    return st == RS_OK ? rs_file_commit(&f, e) : st;
}
