/*
 * window.h — app: one SDL2 window that shows a cairo image surface.
 *
 * The window is drawn in logical units (SDL's window coordinates, those of
 * mouse events) onto an image surface the size of the drawable, which on a
 * HiDPI screen has more pixels than the window has units. Where the window
 * has as many pixels as units (X11, the dummy and offscreen drivers), the
 * rectangles that changed are copied into the window's own surface and
 * only they are sent to the screen (SDL_UpdateWindowSurfaceRects: under
 * X11 a shared-memory put of each); elsewhere the surface is uploaded to a
 * streaming texture of the same size and copied 1:1. Either way no pixel
 * is ever resampled.
 */
#ifndef RS_APP_WINDOW_H
#define RS_APP_WINDOW_H

#include <SDL.h>
#include <cairo.h>

#include "core/error.h"
#include "draw/view.h"

typedef struct rs_window {
    SDL_Window *win;
    SDL_Renderer *ren;        /* NULL when frames go to the window's own surface */
    SDL_Texture *tex;         /* streaming, SDL_PIXELFORMAT_ARGB8888, px_w × px_h */
    const void *shown;        /* the window surface's pixels last written: another means it holds no frame */
    cairo_surface_t *surface; /* CAIRO_FORMAT_RGB24, px_w × px_h: what was last drawn */
    cairo_t *cr;              /* on surface, kept from frame to frame (its text cache with it) */
    int px_w, px_h;           /* drawable size in pixels */
    int fullscreen;           /* 1 while in desktop fullscreen */
    int fresh;                /* 1 once the surface is (re)made: it holds no frame yet (the host clears it) */
} rs_window;

/* Opens a resizable, HiDPI-aware window of w × h logical units, shown, with
 * a renderer unless its pixels are its units (then its own surface is
 * written). SDL's video subsystem must be initialised. Returns RS_ERR_IO
 * with SDL's reason on failure (nothing left open). */
rs_status rs_window_open(rs_window *w, const char *title, int width, int height, rs_error *e);
void rs_window_close(rs_window *w);

/* The window's logical size and device pixels per logical unit. */
void rs_window_size(const rs_window *w, int *lw, int *lh, double *scale);

/* Starts a frame: (re)allocates the surface and texture to the drawable's
 * current size and returns the window's cairo context on the surface (kept
 * across frames, state saved), scaled so that drawing is in logical units.
 * NULL if memory ran out. */
cairo_t *rs_window_begin(rs_window *w);

/* Ends a frame begun with rs_window_begin: restores cr's state, uploads the surface,
 * copies it to the window and presents it. If shot is not NULL, the frame is
 * read back from the renderer or the window's surface before presenting
 * (what the window shows, not what was drawn) and written to that PNG file. */
rs_status rs_window_end(rs_window *w, cairo_t *cr, const char *shot, rs_error *e);

/* The same, uploading only the n rectangles of the surface that changed
 * (logical units, as rs_draw_window_changes gives them); with n = 0 and no
 * shot nothing changed and nothing is presented. */
rs_status rs_window_end_rects(rs_window *w, cairo_t *cr, const rs_rect *rects, int n, const char *shot,
                              rs_error *e);

/* Switches desktop fullscreen on or off. */
void rs_window_fullscreen(rs_window *w, int on);

#endif
