/*
 * gif.h — draw: an animated GIF written a frame at a time through giflib,
 * for slide tools that take no PDF sequence.
 *
 * Each frame is a page drawn on a cairo image surface; only the rectangle
 * that changed since the last frame is written, drawn over it, reduced to
 * its own 256 colours (gif.c) and shown for a fixed delay; the animation
 * loops for ever. The bytes go through a
 * cairo_write_func_t, so that the file is written atomically (file.h) like
 * every other output.
 */
#ifndef RS_DRAW_GIF_H
#define RS_DRAW_GIF_H

#include <cairo.h>

typedef struct rs_gif rs_gif;

/* Starts a GIF of w × h pixels whose frames last delay_cs hundredths of a
 * second each, writing through write(closure, …). Returns NULL when out of
 * memory (nothing is written until the first frame). */
rs_gif *rs_gif_open(int w, int h, int delay_cs, cairo_write_func_t write, void *closure);

/* Appends img (an RGB24 or ARGB32 image surface of the GIF's size) as the
 * next frame. Returns CAIRO_STATUS_SUCCESS, or the write's error
 * (CAIRO_STATUS_WRITE_ERROR) or CAIRO_STATUS_NO_MEMORY. */
cairo_status_t rs_gif_frame(rs_gif *g, cairo_surface_t *img);

/* Ends the GIF (its trailer) and frees g. Returns the first error of the
 * whole file, or CAIRO_STATUS_SUCCESS. */
cairo_status_t rs_gif_close(rs_gif *g);

/* Frees g without finishing the file (it is being abandoned). */
void rs_gif_discard(rs_gif *g);

#endif
