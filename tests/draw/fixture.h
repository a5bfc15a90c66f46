/*
 * fixture.h — tests/draw: the lecture's 16 × 12 scene at a known position,
 * and reading pixels back from image surfaces.
 *
 * Tests run from the top of the tree (make test), where scenes/ is.
 */
#ifndef RS_TESTS_DRAW_FIXTURE_H
#define RS_TESTS_DRAW_FIXTURE_H

#include <stdint.h>

#include "core/scene.h"
#include "core/snap_fill.h"
#include "core/stepper.h"
#include "draw/view.h"

#define FIXTURE_SCENE "scenes/lecture-16x12.scene"

typedef struct fixture {
    rs_scene scene;
    rs_stepper st;
    rs_view view;
} fixture;

/* Loads the 16 × 12 scene with reading r; the stepper is at position 0 and
 * the view is rs_view_init's, showing it. Returns 0 on failure. */
static inline int fixture_load(fixture *f, rs_reading r)
{
    rs_error e;
    if (rs_scene_load(&f->scene, FIXTURE_SCENE, &e) != RS_OK)
        return 0;
    if (rs_stepper_init(&f->st, &f->scene, r, RS_FORMULA_STABLE, &e) != RS_OK) {
        rs_scene_free(&f->scene);
        return 0;
    }
    rs_view_init(&f->view);
    f->view.core = &f->st;
    f->view.fill = rs_snap_fill_from;
    return 1;
}

static inline void fixture_free(fixture *f)
{
    rs_stepper_free(&f->st);
    rs_scene_free(&f->scene);
}

/* The 0xRRGGBB colour of pixel (x, y) of an RGB24 or ARGB32 image surface. */
static inline uint32_t surface_rgb(cairo_surface_t *s, int x, int y)
{
    cairo_surface_flush(s);
    const unsigned char *d = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    return ((const uint32_t *)(const void *)(d + (size_t)y * (size_t)stride))[x] & 0xffffff;
}

/* 1 if colour rgb occurs exactly within `rad` pixels of (x, y). */
static inline int surface_has_near(cairo_surface_t *s, double x, double y, int rad, uint32_t rgb)
{
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    for (int dy = -rad; dy <= rad; dy++)
        for (int dx = -rad; dx <= rad; dx++) {
            int px = (int)x + dx, py = (int)y + dy;
            if (px >= 0 && py >= 0 && px < w && py < h && surface_rgb(s, px, py) == rgb)
                return 1;
        }
    return 0;
}

/* Counts the pixels of colour rgb inside rectangle r of the surface. */
static inline long surface_count(cairo_surface_t *s, rs_rect r, uint32_t rgb)
{
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    long n = 0;
    for (int y = (int)r.y; y < (int)(r.y + r.h) && y < h; y++)
        for (int x = (int)r.x; x < (int)(r.x + r.w) && x < w; x++)
            if (x >= 0 && y >= 0 && surface_rgb(s, x, y) == rgb)
                n++;
    return n;
}

#endif
