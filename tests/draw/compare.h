/*
 * compare.h — tests/draw: comparing a rendering with a reference PNG.
 *
 * Layer: tests (header only). Depends on cairo.
 *
 * Two images match when they have the same size and, channel by channel,
 * differ by at most `tol` (0..255) everywhere except in at most `max_bad`
 * pixels. The allowance is for text: freetype and pango versions rasterise
 * glyph edges a little differently, and only there.
 */
#ifndef RS_TESTS_DRAW_COMPARE_H
#define RS_TESTS_DRAW_COMPARE_H

#include <stdint.h>
#include <stdlib.h>

#include <cairo.h>

typedef struct cmp_result {
    int same_size;
    long bad;     /* pixels with some channel off by more than tol */
    int worst;    /* largest channel difference seen */
    double mean;  /* mean absolute channel difference */
} cmp_result;

/* Compares two image surfaces (RGB24 or ARGB32; alpha is ignored). */
static inline cmp_result cmp_surfaces(cairo_surface_t *a, cairo_surface_t *b, int tol)
{
    cmp_result r = {0, 0, 0, 0};
    int w = cairo_image_surface_get_width(a), h = cairo_image_surface_get_height(a);
    if (w != cairo_image_surface_get_width(b) || h != cairo_image_surface_get_height(b))
        return r;
    r.same_size = 1;
    cairo_surface_flush(a);
    cairo_surface_flush(b);
    const unsigned char *da = cairo_image_surface_get_data(a), *db = cairo_image_surface_get_data(b);
    int sa = cairo_image_surface_get_stride(a), sb = cairo_image_surface_get_stride(b);
    double sum = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint32_t pa = ((const uint32_t *)(const void *)(da + (size_t)y * sa))[x];
            uint32_t pb = ((const uint32_t *)(const void *)(db + (size_t)y * sb))[x];
            int off = 0;
            for (int c = 0; c < 24; c += 8) {
                int d = abs((int)((pa >> c) & 0xff) - (int)((pb >> c) & 0xff));
                sum += d;
                off |= d > tol;
                if (d > r.worst)
                    r.worst = d;
            }
            r.bad += off;
        }
    r.mean = sum / (3.0 * w * h);
    return r;
}

#endif
