/*
 * window.c — app: the SDL2 window, its streaming texture and the cairo
 * surface drawn into it.
 *
 * SDL_PIXELFORMAT_ARGB8888 is a 32-bit word 0xAARRGGBB in native byte order,
 * the layout of cairo's RGB24/ARGB32 on every machine, so the surface's rows
 * go to the texture as they are. RGB24 leaves the top byte undefined, hence
 * the texture's blend mode NONE: the byte is never read as an alpha.
 */
#include "app/window.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "draw/png.h"

rs_status rs_window_open(rs_window *w, const char *title, int width, int height, rs_error *e)
{
    memset(w, 0, sizeof *w);
    w->win = SDL_CreateWindow(title, SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height,
                              SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI | SDL_WINDOW_SHOWN);
    if (w->win)
        w->ren = SDL_CreateRenderer(w->win, -1, 0);
    if (!w->win || !w->ren) {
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
    if (w->surface && w->tex && w->px_w == pw && w->px_h == ph)
        return 1;
    if (w->cr)
        cairo_destroy(w->cr);
    w->cr = NULL;
    if (w->surface)
        cairo_surface_destroy(w->surface);
    if (w->tex)
        SDL_DestroyTexture(w->tex);
    w->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, pw, ph);
    w->tex = SDL_CreateTexture(w->ren, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_STREAMING, pw,
                               ph);
    if (cairo_surface_status(w->surface) != CAIRO_STATUS_SUCCESS || !w->tex) {
        cairo_surface_destroy(w->surface);
        if (w->tex)
            SDL_DestroyTexture(w->tex);
        w->surface = NULL;
        w->tex = NULL;
        return 0;
    }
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

/* Reads the renderer's target back and writes it as a PNG file. */
static rs_status read_back(rs_window *w, const char *path, rs_error *e)
{
    const size_t n = (size_t)w->px_w * (size_t)w->px_h;
    uint32_t *px = calloc(n, sizeof *px);
    if (!px)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for a %d×%d image", w->px_w,
                            w->px_h);
    rs_status st = RS_OK;
    if (SDL_RenderReadPixels(w->ren, NULL, SDL_PIXELFORMAT_ARGB8888, px, w->px_w * 4) != 0) {
        st = rs_error_set(e, RS_ERR_IO, path, 0, 0, "cannot read the window back: %s",
                          SDL_GetError());
    } else {
        for (size_t i = 0; i < n; i++)
            px[i] &= 0xFFFFFFu; /* the alpha byte is not part of a PNG's pixel (0x00RRGGBB) */
        st = rs_png_write(w->px_w, w->px_h, px, path, 0, e); /* the window has no --force */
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

rs_status rs_window_end_rects(rs_window *w, cairo_t *cr, const rs_rect *rects, int n, const char *shot,
                              rs_error *e)
{
    cairo_restore(cr);
    if (n == 0 && !shot)
        return RS_OK; /* nothing changed: the window shows the frame already */
    cairo_surface_flush(w->surface);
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
    rs_status st = shot ? read_back(w, shot, e) : RS_OK;
    SDL_RenderPresent(w->ren);
    return st;
}

void rs_window_fullscreen(rs_window *w, int on)
{
    if (SDL_SetWindowFullscreen(w->win, on ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0) == 0)
        w->fullscreen = on;
}
