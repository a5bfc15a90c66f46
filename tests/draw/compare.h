/*
 * compare.h — tests/draw: comparing a rendering with a reference PNG.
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

/* Holds `got` against the reference PNG `name` with the reference
 * pictures' tolerance: every channel within 24 in all but 0.2 % of the
 * pixels, mean difference under 1. With RS_REGEN_REF set, `got` is written
 * as the new reference instead. On a mismatch `got` is kept as `keep` (if
 * not NULL) to be looked at. For Criterion tests: the file including this
 * includes <criterion/criterion.h> first. */
#ifdef cr_expect
static inline void cmp_expect_reference(cairo_surface_t *got, const char *name, const char *keep)
{
    const int w = cairo_image_surface_get_width(got), h = cairo_image_surface_get_height(got);
    if (getenv("RS_REGEN_REF")) {
        cr_assert_eq(cairo_surface_write_to_png(got, name), CAIRO_STATUS_SUCCESS, "writing %s", name);
        return;
    }
    cairo_surface_t *ref = cairo_image_surface_create_from_png(name);
    cr_assert_eq(cairo_surface_status(ref), CAIRO_STATUS_SUCCESS, "%s: cannot read it", name);
    const cmp_result r = cmp_surfaces(got, ref, 24);
    const long allowed = (long)w * h / 500;
    cr_expect(r.same_size, "%s: not %d × %d", name, w, h);
    cr_expect_leq(r.bad, allowed, "%s: %ld pixels off by more than 24 (worst %d)", name, r.bad, r.worst);
    cr_expect_lt(r.mean, 1.0, "%s: mean difference %g", name, r.mean);
    if (keep && (!r.same_size || r.bad > allowed || r.mean >= 1.0))
        cairo_surface_write_to_png(got, keep);
    cairo_surface_destroy(ref);
}
#endif

#endif
