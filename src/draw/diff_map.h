/*
 * diff_map.h — draw: the difference map of two readings of a scene
 * (base/compare_diff.h): the left's picture faded, each pixel that differs
 * marked in the colour of what differs there, and a legend with the two
 * settings and the counts.
 */
#ifndef RS_DRAW_DIFF_MAP_H
#define RS_DRAW_DIFF_MAP_H

#include <cairo.h>
#include <stdint.h>

#include "base/compare_diff.h"
#include "core/error.h"

/* The colour of each kind (Okabe-Ito), from the most telling: where both
 * kinds hold, a pixel shows the first in this order. */
#define RS_DIFF_HIT_RGB 0x0072B2u    /* blue: hit against miss */
#define RS_DIFF_OBJECT_RGB 0xD55E00u /* vermillion: another object */
#define RS_DIFF_COLOUR_RGB 0xE69F00u /* orange: the colour alone */
#define RS_DIFF_POINT_RGB 0xCC79A7u  /* reddish purple: the hit point alone */

/* What a map shows. */
typedef struct rs_diff_map {
    const rs_cmp *diff;  /* what differs, pixel by pixel */
    const uint32_t *px;  /* the picture under the marks (the left's), Tx·Ty, 0x00RRGGBB */
    char title[2][192];  /* the left's and the right's settings */
} rs_diff_map;

/* The colour a pixel of kind bits k is marked with, or 0xFFFFFFFF for none. */
uint32_t rs_diff_map_rgb(unsigned k);

/* Marks the pixels of d that differ in a kind of mask (RS_CMP_* bits)
 * over a picture of d's screen drawn at (x, y), `cell` units a pixel: a
 * square of its kind's colour each, at opacity alpha. */
void rs_diff_map_marks(cairo_t *cr, const rs_cmp *d, unsigned mask, double x, double y, double cell,
                       double alpha);

/* The outlines of the same squares, in colour rgb, lines lw units wide. */
void rs_diff_map_outline(cairo_t *cr, const rs_cmp *d, unsigned mask, double x, double y,
                         double cell, uint32_t rgb, double lw);

/* The legend's size at text size em, and the legend itself at (x, y):
 * each kind's swatch, its name and its count. */
double rs_diff_map_legend_height(double em);
void rs_diff_map_legend(cairo_t *cr, const rs_cmp *d, double x, double y, double em);

/* Writes the map of m as a PNG at path, whole or not at all (file.h):
 * RS_OK, or the error with e->file = path. */
rs_status rs_diff_map_write(const rs_diff_map *m, const char *path, int force, rs_error *e);

#endif
