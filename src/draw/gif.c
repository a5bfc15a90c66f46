/*
 * gif.c — draw: animated GIFs through giflib (gif.h): a screen of the
 * frames' size, the NETSCAPE2.0 extension that loops it, and per frame a
 * graphics control block (its delay), a local colour map and the indices.
 */
#include "draw/gif.h"

#include <gif_lib.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

struct rs_gif {
    GifFileType *file;
    int w, h, delay_cs;
    int started;              /* 1 once the screen and the loop are written */
    cairo_write_func_t write; /* where the bytes go */
    void *closure;
    cairo_status_t status;    /* the first error */
    uint32_t *last;           /* the previous frame's pixels (0xRRGGBB), w × h, or NULL before the first */
};

/* giflib's output function: hands the bytes to the cairo writer. */
static int put(GifFileType *f, const GifByteType *bytes, int n)
{
    rs_gif *g = f->UserData;
    if (g->status != CAIRO_STATUS_SUCCESS)
        return 0;
    g->status = g->write(g->closure, bytes, (unsigned)n);
    return g->status == CAIRO_STATUS_SUCCESS ? n : 0;
}

rs_gif *rs_gif_open(int w, int h, int delay_cs, cairo_write_func_t write, void *closure)
{
    rs_gif *g = calloc(1, sizeof *g);
    if (!g)
        return NULL;
    *g = (rs_gif){NULL, w, h, delay_cs, 0, write, closure, CAIRO_STATUS_SUCCESS, NULL};
    int err = 0;
    g->file = EGifOpen(g, put, &err);
    if (!g->file) {
        free(g);
        return NULL;
    }
    EGifSetGifVersion(g->file, true); /* GIF89a: delays and looping */
    return g;
}

/* The screen (no global colours: each frame brings its own) and the
 * application extension that repeats the animation for ever. */
static int start(rs_gif *g)
{
    static const GifByteType loop[3] = {1, 0, 0}; /* sub-block 1: repeat count 0, for ever */
    return EGifPutScreenDesc(g->file, g->w, g->h, 8, 0, NULL) == GIF_OK &&
           EGifPutExtensionLeader(g->file, APPLICATION_EXT_FUNC_CODE) == GIF_OK &&
           EGifPutExtensionBlock(g->file, 11, "NETSCAPE2.0") == GIF_OK &&
           EGifPutExtensionBlock(g->file, 3, loop) == GIF_OK && EGifPutExtensionTrailer(g->file) == GIF_OK;
}

/* The status after a giflib call failed: the writer's error if it was the
 * writer, else memory (giflib fails only on writes and allocations). */
static cairo_status_t failed(rs_gif *g)
{
    if (g->status == CAIRO_STATUS_SUCCESS)
        g->status = CAIRO_STATUS_NO_MEMORY;
    return g->status;
}

/* ---- a frame's 256 colours ------------------------------------------------------------
 * A page has a few colours over large areas (the background, the panels, the
 * picture's flat cells) and many that cover little (text's antialiasing, a
 * shaded sphere). giflib's median cut (GifQuantizeBuffer) counts colours in
 * 5 bits a channel, so even a flat cell would come out a few levels off. So:
 * a frame of at most 256 colours keeps them exactly; otherwise the POPULAR
 * most frequent colours are kept exactly, the rest of the map is the median
 * cut's, and each colour is shown as its nearest in the map. */
#define POPULAR 192

typedef struct colour {
    uint32_t rgb;   /* 0xRRGGBB | 1 << 24 (0: an empty slot) */
    uint32_t count; /* pixels of it */
    int index;      /* its entry in the colour map */
} colour;

/* The slot of rgb in the table of cap (a power of two) slots, found or empty. */
static colour *slot_of(colour *t, size_t cap, uint32_t rgb)
{
    const uint32_t key = rgb | 1u << 24;
    size_t i = (size_t)(key * 2654435761u) & (cap - 1);
    while (t[i].rgb && t[i].rgb != key)
        i = (i + 1) & (cap - 1);
    t[i].rgb = key;
    return &t[i];
}

static int by_count(const void *a, const void *b)
{
    const colour *x = *(const colour *const *)a, *y = *(const colour *const *)b;
    return x->count != y->count ? (x->count < y->count ? 1 : -1) : (x->rgb > y->rgb) - (x->rgb < y->rgb);
}

/* The map entry nearest rgb among map[0..n−1]. */
static int nearest(const GifColorType *map, int n, uint32_t rgb)
{
    int best = 0;
    long bd = -1;
    for (int i = 0; i < n; i++) {
        const long dr = (long)(rgb >> 16 & 0xff) - map[i].Red, dg = (long)(rgb >> 8 & 0xff) - map[i].Green,
                   db = (long)(rgb & 0xff) - map[i].Blue, d = dr * dr + dg * dg + db * db;
        if (bd < 0 || d < bd)
            bd = d, best = i;
    }
    return best;
}

/* Fills map (256 entries; *used of them) and idx (a pixel's entry) for the
 * w × h pixels px (stride bytes a row). Returns 0 when out of memory. */
static int colours_of(const unsigned char *px, int stride, int w, int h, GifColorType *map, int *used,
                      GifByteType *idx)
{
    const size_t n = (size_t)w * (size_t)h;
    size_t cap = 1024;
    while (cap < 2 * n)
        cap *= 2;
    colour *t = calloc(cap, sizeof *t);
    colour **all = NULL;
    GifByteType *r = NULL, *gr = NULL, *b = NULL;
    int ok = t != NULL, distinct = 0;
    for (int y = 0; ok && y < h; y++) {
        const uint32_t *row = (const uint32_t *)(const void *)(px + (size_t)y * (size_t)stride);
        for (int x = 0; x < w; x++) {
            colour *c = slot_of(t, cap, row[x] & 0xffffff);
            distinct += c->count++ == 0;
        }
    }
    if (ok && (all = malloc((size_t)distinct * sizeof *all)) != NULL) {
        int k = 0;
        for (size_t i = 0; i < cap; i++)
            if (t[i].rgb)
                all[k++] = &t[i];
        qsort(all, (size_t)distinct, sizeof *all, by_count);
        const int exact = distinct <= 256 ? distinct : POPULAR;
        for (int i = 0; i < exact; i++)
            map[i] = (GifColorType){(GifByteType)(all[i]->rgb >> 16), (GifByteType)(all[i]->rgb >> 8),
                                    (GifByteType)all[i]->rgb};
        *used = exact;
        if (distinct > 256) { /* the rest of the map from giflib's median cut of the whole frame */
            r = malloc(n), gr = malloc(n), b = malloc(n);
            ok = r && gr && b;
            for (int y = 0; ok && y < h; y++) {
                const uint32_t *row = (const uint32_t *)(const void *)(px + (size_t)y * (size_t)stride);
                for (int x = 0; x < w; x++) {
                    const size_t i = (size_t)y * (size_t)w + (size_t)x;
                    r[i] = (GifByteType)(row[x] >> 16), gr[i] = (GifByteType)(row[x] >> 8), b[i] = (GifByteType)row[x];
                }
            }
            int more = 256 - POPULAR;
            ok = ok && GifQuantizeBuffer((unsigned)w, (unsigned)h, &more, r, gr, b, idx, map + POPULAR) == GIF_OK;
            *used = POPULAR + more;
        }
        for (int i = 0; ok && i < distinct; i++)
            all[i]->index = i < exact ? i : nearest(map, *used, all[i]->rgb);
        for (int y = 0; ok && y < h; y++) {
            const uint32_t *row = (const uint32_t *)(const void *)(px + (size_t)y * (size_t)stride);
            for (int x = 0; x < w; x++)
                idx[(size_t)y * (size_t)w + (size_t)x] = (GifByteType)slot_of(t, cap, row[x] & 0xffffff)->index;
        }
    } else {
        ok = 0;
    }
    free(r);
    free(gr);
    free(b);
    free(all);
    free(t);
    return ok;
}

/* The rectangle of img's pixels (0xRRGGBB) that differ from the previous
 * frame's, kept in g->last, which then takes img's: a frame drawn over the
 * last (DISPOSE_DO_NOT) needs only that part, as ImageMagick's
 * -layers Optimize writes it. The whole frame the first time; one pixel
 * when nothing changed. Returns 0 when out of memory. */
static int changed(rs_gif *g, const unsigned char *data, int stride, int *x0, int *y0, int *x1, int *y1)
{
    const int first = g->last == NULL;
    if (first && !(g->last = malloc((size_t)g->w * (size_t)g->h * sizeof *g->last)))
        return 0;
    *x0 = g->w, *y0 = g->h, *x1 = -1, *y1 = -1;
    for (int y = 0; y < g->h; y++) {
        const uint32_t *row = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
        uint32_t *old = g->last + (size_t)y * (size_t)g->w;
        for (int x = 0; x < g->w; x++) {
            const uint32_t c = row[x] & 0xffffff;
            if (first || old[x] != c) {
                *x0 = x < *x0 ? x : *x0, *x1 = x > *x1 ? x : *x1;
                *y0 = y < *y0 ? y : *y0, *y1 = y > *y1 ? y : *y1;
                old[x] = c;
            }
        }
    }
    if (*x1 < 0)
        *x0 = *y0 = *x1 = *y1 = 0;
    return 1;
}

cairo_status_t rs_gif_frame(rs_gif *g, cairo_surface_t *img)
{
    if (g->status != CAIRO_STATUS_SUCCESS)
        return g->status;
    if (!g->started && !(g->started = start(g)))
        return failed(g);
    cairo_surface_flush(img);
    const unsigned char *data = cairo_image_surface_get_data(img);
    const int stride = cairo_image_surface_get_stride(img);
    int x0, y0, x1, y1;
    if (!changed(g, data, stride, &x0, &y0, &x1, &y1))
        return failed(g);
    const int w = x1 - x0 + 1, h = y1 - y0 + 1;
    GifByteType *idx = malloc((size_t)w * (size_t)h);
    ColorMapObject *map = GifMakeMapObject(256, NULL);
    int used = 0;
    int ok = idx && map &&
             colours_of(data + (size_t)y0 * (size_t)stride + (size_t)x0 * 4, stride, w, h, map->Colors, &used, idx);
    for (int i = used; ok && i < 256; i++)
        map->Colors[i] = (GifColorType){0, 0, 0}; /* unused entries, written as black */
    /* the delay, and the changed part drawn over the last frame */
    GraphicsControlBlock gcb = {DISPOSE_DO_NOT, false, g->delay_cs, NO_TRANSPARENT_COLOR};
    GifByteType ext[4];
    const size_t len = EGifGCBToExtension(&gcb, ext);
    ok = ok && EGifPutExtension(g->file, GRAPHICS_EXT_FUNC_CODE, (int)len, ext) == GIF_OK &&
         EGifPutImageDesc(g->file, x0, y0, w, h, false, map) == GIF_OK;
    for (int y = 0; ok && y < h; y++)
        ok = EGifPutLine(g->file, idx + (size_t)y * (size_t)w, w) == GIF_OK;
    GifFreeMapObject(map);
    free(idx);
    return ok ? CAIRO_STATUS_SUCCESS : failed(g);
}

cairo_status_t rs_gif_close(rs_gif *g)
{
    int err = 0;
    const int ok = g->status == CAIRO_STATUS_SUCCESS && g->started;
    /* EGifCloseFile writes the trailer and frees the file, error or not */
    const int closed = EGifCloseFile(g->file, &err) == GIF_OK;
    cairo_status_t st = g->status != CAIRO_STATUS_SUCCESS ? g->status
                        : !ok                             ? CAIRO_STATUS_WRITE_ERROR
                        : closed                          ? CAIRO_STATUS_SUCCESS
                                                          : failed(g);
    free(g->last);
    free(g);
    return st;
}

void rs_gif_discard(rs_gif *g)
{
    if (!g)
        return;
    int err = 0;
    g->status = CAIRO_STATUS_WRITE_ERROR; /* the trailer is not written: put() refuses it */
    EGifCloseFile(g->file, &err);
    free(g->last);
    free(g);
}
