/*
 * compare_diff.h — base: two readings of one scene compared pixel by pixel,
 * A (left) against B (right), each a core opened through its own door, so
 * the two may differ in precision as in slips, stepping and formula.
 *
 * What differs at a pixel (docs/compare.md):
 *   colour  the colours written differ in any channel (0x00RRGGBB);
 *   object  the nearest objects differ (the background, −1, is one of them);
 *   hit     one side hits and the other misses;
 *   point   both hit, and their hit points Po + s·V differ once the wider
 *           precision's is rounded to the narrower one (same precision: any
 *           bit). A point is compared whatever the objects hit.
 * The object and the hit point are those of the ray the scan builds for the
 * pixel (with antialias, the lecture's ray, not the samples); the colour is
 * the one the pixel is written with.
 *
 * A diff is made once per pair of frames (rs_cmp_make) and then read as
 * often as wanted (counts, the first pixel, the next one after a pixel);
 * the first quantity that differs at one pixel is asked of the two cores
 * (rs_cmp_first_quantity), which it moves.
 */
#ifndef RS_BASE_COMPARE_DIFF_H
#define RS_BASE_COMPARE_DIFF_H

#include <stddef.h>
#include <stdint.h>

#include "core/door.h"

/* What differs at a pixel, one bit each. */
enum {
    RS_CMP_COLOUR = 1 << 0, /* the colours written */
    RS_CMP_OBJECT = 1 << 1, /* the nearest objects */
    RS_CMP_HIT = 1 << 2,    /* hit against miss */
    RS_CMP_POINT = 1 << 3,  /* both hit, at points that differ */
    RS_CMP_KINDS = 4,
    RS_CMP_ANY = (1 << RS_CMP_KINDS) - 1
};

/* One side of a comparison: a core and the door it was opened through. */
typedef struct rs_cmp_side {
    const rs_door *door;
    rs_core *core;
} rs_cmp_side;

/* The difference of two frames of the same size. */
typedef struct rs_cmp {
    int Tx, Ty;
    unsigned char *kind;         /* Tx·Ty pixels, row by row: RS_CMP_* bits */
    long long count[RS_CMP_KINDS]; /* pixels with bit 1 << i */
    long long differ;            /* pixels with any bit */
    int first_x, first_y;        /* the first of them in scan order; −1, −1 if none */
    uint32_t *px;                /* the left's picture, Tx·Ty pixels 0x00RRGGBB (the map's) */
} rs_cmp;

/* Renders both sides' whole frames (the door's frame_pixels, `threads`
 * threads each) and compares them into *d (free with rs_cmp_free). The
 * cores do not move, and may step meanwhile on another thread, but keep
 * their readings. RS_OK; RS_ERR_USAGE if the screens differ in size;
 * RS_ERR_NOMEM. On failure *d is empty and e says why. */
rs_status rs_cmp_make(rs_cmp *d, rs_cmp_side a, rs_cmp_side b, int threads, rs_error *e);

void rs_cmp_free(rs_cmp *d); /* an empty or zeroed rs_cmp is nothing to free */

/* The RS_CMP_* bits of pixel (x, y); 0 off the screen. */
unsigned rs_cmp_at(const rs_cmp *d, int x, int y);

/* The pixels with any bit of mask: RS_CMP_HIT alone is the JSON's "hit"
 * (hit against miss), RS_CMP_POINT its "point". */
long long rs_cmp_count(const rs_cmp *d, unsigned mask); /* pixels with any bit of mask */

/* The next pixel after (x, y) in scan order (row by row, x first) with any
 * bit of mask, into *nx, *ny: 1; or 0 if there is none after it. Without
 * wrap the scan ends at the frame's last pixel; with wrap it goes on from
 * (0, 0) up to (x, y) itself. (x, y) = (−1, 0) asks for the first. */
int rs_cmp_next(const rs_cmp *d, int x, int y, unsigned mask, int wrap, int *nx, int *ny);

/* The first quantity that differs at a pixel, as its two cores print it. */
#define RS_CMP_NAME 48
#define RS_CMP_VALUE 64
typedef struct rs_cmp_quantity {
    char name[RS_CMP_NAME];   /* quantity.h's name ("DYTV.y", "V.x", "object[1].Δ",
                               * "winner", "color"); "" if none differs */
    char left[RS_CMP_VALUE];  /* its value on each side, every digit of that side's
                               * precision; "" where the side has no such value */
    char right[RS_CMP_VALUE];
} rs_cmp_quantity;

/* Runs both cores to the end of pixel (x, y) (their trace_pixel) and finds
 * the first quantity of the pixel's own work, in the order the lecture
 * computes them, whose values differ: the ray V (by component), then
 * object by object its terms in the order of its derivation, its roots,
 * its hit and, at a hit, s, X and N, then the winner and the colour. The
 * camera, the same for every pixel, is rs_cmp_camera_quantity's. Two
 * numbers differ when, the wider rounded to the narrower precision, they
 * are not equal (NaN equals NaN); a value one side has and the other lacks
 * differs. RS_OK with q->name "" if none differs; RS_ERR_USAGE for a pixel
 * off the screen; RS_ERR_NOMEM. */
rs_status rs_cmp_first_quantity(rs_cmp_side a, rs_cmp_side b, int x, int y, rs_cmp_quantity *q,
                                rs_error *e);

/* The first quantity of the data and the camera (Po, Pa, alpha, Tx, Ty,
 * UP, VV, DXTV, DYTV, W, H, RX, RY, DXTF, DYTF, VV1, VV0, each vector by
 * component) that differs between the two cores, by the same rule: RS_OK
 * with q->name "" if the two build the same camera; an error as
 * rs_cmp_first_quantity's. */
rs_status rs_cmp_camera_quantity(rs_cmp_side a, rs_cmp_side b, rs_cmp_quantity *q, rs_error *e);

/* Every quantity that differs at pixel (x, y), the camera's and then the
 * pixel's, in the same order and by the same rule as
 * rs_cmp_camera_quantity and rs_cmp_first_quantity, each handed to fn(ctx, q) (what
 * the equations panels mark on both sides); fn returns 0 to stop. RS_OK,
 * or an error as rs_cmp_first_quantity's. */
rs_status rs_cmp_each_quantity(rs_cmp_side a, rs_cmp_side b, int x, int y,
                               int (*fn)(void *ctx, const rs_cmp_quantity *q), void *ctx,
                               rs_error *e);

/* Replaces side s's effects by those of an `effects` statement of these
 * words ("lambert shadows"; "none" is the lecture's flat colour), through
 * the door's effects (the debugger built again at position 0 in reading r
 * with formula f), so that its stepping and its full-speed frame both
 * have them. RS_ERR_PARSE if the words are not effects, with the parser's
 * message in e (line 1 of "effects"); the core is then as it was. */
#define RS_CMP_EFFECTS 256 /* the longest words taken, with their NUL */
rs_status rs_cmp_effects(rs_cmp_side s, const char *words, rs_reading r, rs_formula f, rs_error *e);

#endif
