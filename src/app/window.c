/*
 * window.c — app: the SDL2 window, the cairo surface drawn for it, and how
 * a frame gets from one to the other: into the window's own surface, or
 * through a streaming texture and a renderer.
 *
 * SDL_PIXELFORMAT_ARGB8888 is a 32-bit word 0xAARRGGBB in native byte order,
 * the layout of cairo's RGB24/ARGB32 on every machine, so the surface's rows
 * go to the texture as they are. RGB24 leaves the top byte undefined, hence
 * the texture's blend mode NONE: the byte is never read as an alpha, and
 * SDL_PIXELFORMAT_RGB888 (the same word, its top byte ignored) when the rows
 * are copied into the window's surface.
 *
 * The window's own surface is used wherever the window has as many pixels
 * as units: a renderer copies the whole texture to the screen and presents
 * it each frame, which under X11 without a GPU (Xvfb, a projector's laptop)
 * took as long as drawing the frame, while the window's surface sends the
 * screen only the rectangles that changed. A HiDPI window, whose surface
 * SDL would scale, keeps the renderer.
 */
#include "app/window.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "draw/png.h"

/* 1 if the window has as many pixels as units and a surface of its own:
 * frames go there, with no renderer (which the surface excludes). SDL
 * would back the surface of an X11 window with an OpenGL texture of its
 * own, copied whole and presented at each update as a renderer's is;
 * SDL_FRAMEBUFFER_ACCELERATION 0 keeps the X11 surface itself (a
 * shared-memory image), whose updates send only the rectangles given. A
 * driver with no surface of its own (Wayland) then has none, and the
 * window keeps its renderer. The environment's SDL_FRAMEBUFFER_ACCELERATION
 * still wins. */
static int own_surface(const rs_window *w)
{
    SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
    int ww, wh, pw, ph;
    SDL_GetWindowSize(w->win, &ww, &wh);
    SDL_GetWindowSizeInPixels(w->win, &pw, &ph);
    return ww == pw && wh == ph && SDL_GetWindowSurface(w->win) != NULL;
}

rs_status rs_window_open(rs_window *w, const char *title, int width, int height, rs_error *e)
{
    memset(w, 0, sizeof *w);
    w->win = SDL_CreateWindow(title, SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height,
                              SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI | SDL_WINDOW_SHOWN);
    if (w->win && !own_surface(w))
        w->ren = SDL_CreateRenderer(w->win, -1, 0);
    if (!w->win || (!w->ren && !SDL_GetWindowSurface(w->win))) {
        rs_error_set(e, RS_ERR_IO, NULL, 0, 0, "cannot open a window: %s", SDL_GetError());
        rs_window_close(w);
        return RS_ERR_IO;
    }
    return RS_OK;
}

void rs_window_close(rs_window *w)
{
    if (w->cr)
        cairo_destroy(w->cr);
    if (w->surface)
        cairo_surface_destroy(w->surface);
    if (w->tex)
        SDL_DestroyTexture(w->tex);
    if (w->ren)
        SDL_DestroyRenderer(w->ren);
    if (w->win)
        SDL_DestroyWindow(w->win);
    memset(w, 0, sizeof *w);
}

/* The scale is the drawable's width over the window's: 2 on a Retina-style
 * screen, 1 elsewhere (and under X11, which scales nothing itself). */
void rs_window_size(const rs_window *w, int *lw, int *lh, double *scale)
{
    int ww, wh, pw, ph;
    SDL_GetWindowSize(w->win, &ww, &wh);
    if (SDL_GetRendererOutputSize(w->ren, &pw, &ph) != 0 || pw <= 0)
        pw = ww, ph = wh;
    *lw = ww > 0 ? ww : 1;
    *lh = wh > 0 ? wh : 1;
    *scale = ww > 0 ? (double)pw / ww : 1;
}

/* Makes the surface and the texture match the drawable size pw × ph,
 * reallocating only when it changed. Returns 0 if either cannot be made. */
static int fit(rs_window *w, int pw, int ph)
{
    if (w->surface && (w->tex || !w->ren) && w->px_w == pw && w->px_h == ph)
        return 1;
    if (w->cr)
        cairo_destroy(w->cr);
    w->cr = NULL;
    if (w->surface)
        cairo_surface_destroy(w->surface);
    if (w->tex)
        SDL_DestroyTexture(w->tex);
    w->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, pw, ph);
    w->tex = w->ren ? SDL_CreateTexture(w->ren, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_STREAMING,
                                        pw, ph)
                    : NULL;
    if (cairo_surface_status(w->surface) != CAIRO_STATUS_SUCCESS || (w->ren && !w->tex)) {
        cairo_surface_destroy(w->surface);
        if (w->tex)
            SDL_DestroyTexture(w->tex);
        w->surface = NULL;
        w->tex = NULL;
        return 0;
    }
    if (w->tex)
        SDL_SetTextureBlendMode(w->tex, SDL_BLENDMODE_NONE);
    w->px_w = pw;
    w->px_h = ph;
    w->fresh = 1;
    return 1;
}

cairo_t *rs_window_begin(rs_window *w)
{
    int lw, lh;
    double scale;
    rs_window_size(w, &lw, &lh, &scale);
    int pw = (int)(lw * scale + 0.5), ph = (int)(lh * scale + 0.5);
    if (!fit(w, pw, ph))
        return NULL;
    /* One cairo_t for the life of the surface: the text layer keeps its
     * pango layout and fonts on it, and making them again each frame cost
     * a fifth of a redraw's CPU time (make bench). */
    if (!w->cr)
        w->cr = cairo_create(w->surface);
    cairo_save(w->cr);
    cairo_identity_matrix(w->cr);
    cairo_scale(w->cr, scale, scale);
    return w->cr;
}

/* Reads back what the window shows, the renderer's target or the window's
 * surface ws (pw × ph pixels), and writes it as a PNG file. */
static rs_status read_back(rs_window *w, SDL_Surface *ws, int pw, int ph, const char *path, rs_error *e)
{
    const size_t n = (size_t)pw * (size_t)ph;
    uint32_t *px = calloc(n, sizeof *px);
    if (!px)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for a %d×%d image", pw, ph);
    rs_status st = RS_OK;
    const int got = ws ? SDL_ConvertPixels(pw, ph, ws->format->format, ws->pixels, ws->pitch,
                                           SDL_PIXELFORMAT_ARGB8888, px, pw * 4)
                       : SDL_RenderReadPixels(w->ren, NULL, SDL_PIXELFORMAT_ARGB8888, px, pw * 4);
    if (got != 0) {
        st = rs_error_set(e, RS_ERR_IO, path, 0, 0, "cannot read the window back: %s",
                          SDL_GetError());
    } else {
        for (size_t i = 0; i < n; i++)
            px[i] &= 0xFFFFFFu; /* the alpha byte is not part of a PNG's pixel (0x00RRGGBB) */
        st = rs_png_write(pw, ph, px, path, 0, e); /* the window has no --force */
    }
    free(px);
    return st;
}

rs_status rs_window_end(rs_window *w, cairo_t *cr, const char *shot, rs_error *e)
{
    static const rs_rect all = {0, 0, 1e9, 1e9}; /* cut to the surface */
    return rs_window_end_rects(w, cr, &all, 1, shot, e);
}

/* Logical rectangle r as the device pixels that hold it, inside the surface. */
static SDL_Rect device_rect(const rs_window *w, rs_rect r, double scale)
{
    int x0 = (int)floor(r.x * scale), y0 = (int)floor(r.y * scale);
    int x1 = (int)ceil((r.x + r.w) * scale), y1 = (int)ceil((r.y + r.h) * scale);
    x0 = x0 < 0 ? 0 : x0;
    y0 = y0 < 0 ? 0 : y0;
    x1 = x1 > w->px_w ? w->px_w : x1;
    y1 = y1 > w->px_h ? w->px_h : y1;
    return (SDL_Rect){x0, y0, x1 > x0 ? x1 - x0 : 0, y1 > y0 ? y1 - y0 : 0};
}

/* Copies the n rectangles of the surface (logical units) into the window's
 * own surface ws, all of it if ws holds no frame yet, sends them to the
 * screen and, with shot, writes what it shows. */
static rs_status end_own(rs_window *w, SDL_Surface *ws, const rs_rect *rects, int n, const char *shot,
                         rs_error *e)
{
    static const rs_rect all = {0, 0, 1e9, 1e9};
    if (ws->pixels != w->shown) {
        rects = &all; /* a new window surface: the frame, whole */
        n = 1;
    }
    const unsigned char *px = cairo_image_surface_get_data(w->surface);
    const int stride = cairo_image_surface_get_stride(w->surface);
    const int bpp = ws->format->BytesPerPixel;
    SDL_Rect sent[RS_REDRAW_RECTS];
    int ns = 0;
    if (SDL_MUSTLOCK(ws) && SDL_LockSurface(ws) != 0)
        return rs_error_set(e, RS_ERR_IO, NULL, 0, 0, "cannot draw into the window: %s", SDL_GetError());
    for (int i = 0; i < n; i++) {
        SDL_Rect d = device_rect(w, rects[i], 1);
        d.w = d.x + d.w > ws->w ? ws->w - d.x : d.w; /* a surface SDL has not resized yet */
        d.h = d.y + d.h > ws->h ? ws->h - d.y : d.h;
        if (d.w <= 0 || d.h <= 0)
            continue;
        SDL_ConvertPixels(d.w, d.h, SDL_PIXELFORMAT_RGB888,
                          px + (size_t)d.y * (size_t)stride + (size_t)d.x * 4, stride, ws->format->format,
                          (unsigned char *)ws->pixels + (size_t)d.y * (size_t)ws->pitch + (size_t)d.x * (size_t)bpp,
                          ws->pitch);
        if (ns == RS_REDRAW_RECTS)
            SDL_UnionRect(&sent[ns - 1], &d, &sent[ns - 1]);
        else
            sent[ns++] = d;
    }
    if (SDL_MUSTLOCK(ws))
        SDL_UnlockSurface(ws);
    w->shown = ws->pixels;
    rs_status st = shot ? read_back(w, ws, ws->w, ws->h, shot, e) : RS_OK;
    if (ns > 0)
        SDL_UpdateWindowSurfaceRects(w->win, sent, ns);
    return st;
}

rs_status rs_window_end_rects(rs_window *w, cairo_t *cr, const rs_rect *rects, int n, const char *shot,
                              rs_error *e)
{
    cairo_restore(cr);
    SDL_Surface *ws = w->ren ? NULL : SDL_GetWindowSurface(w->win);
    if (!w->ren && !ws)
        return rs_error_set(e, RS_ERR_IO, NULL, 0, 0, "cannot draw into the window: %s", SDL_GetError());
    if (n == 0 && !shot && (!ws || ws->pixels == w->shown))
        return RS_OK; /* nothing changed: the window shows the frame already */
    cairo_surface_flush(w->surface);
    if (ws)
        return end_own(w, ws, rects, n, shot, e);
    int lw, lh;
    double scale;
    rs_window_size(w, &lw, &lh, &scale);
    const unsigned char *px = cairo_image_surface_get_data(w->surface);
    const int stride = cairo_image_surface_get_stride(w->surface);
    for (int i = 0; i < n; i++) {
        const SDL_Rect d = device_rect(w, rects[i], scale);
        if (d.w > 0 && d.h > 0)
            SDL_UpdateTexture(w->tex, &d, px + (size_t)d.y * (size_t)stride + (size_t)d.x * 4, stride);
    }
    SDL_RenderClear(w->ren);
    SDL_RenderCopy(w->ren, w->tex, NULL, NULL);
    rs_status st = shot ? read_back(w, NULL, w->px_w, w->px_h, shot, e) : RS_OK;
    SDL_RenderPresent(w->ren);
    return st;
}

void rs_window_fullscreen(rs_window *w, int on)
{
    if (SDL_SetWindowFullscreen(w->win, on ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0) == 0)
        w->fullscreen = on;
}
