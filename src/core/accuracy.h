/*
 * accuracy.h — core: a frame as precision-neutral samples, and its error
 * against this precision's own reference (direct stepping, stable
 * formulas): what `raystep bench --accuracy` and the window's error view
 * measure.
 *
 * Built once per precision like the rest of the core; the quad build's
 * rs_accuracy_compare is the reference every precision is measured against
 * (docs/accuracy.md).
 */
#ifndef RS_ACCURACY_H
#define RS_ACCURACY_H

#include "precision.h"

/* This build's precision, an rs_precision. */
int rs_prec_current(void);

/* Tx·Ty of the scene at path, or 0 with a one-line message in err. */
size_t rs_accuracy_pixels(const char *scene, char *err, size_t errn);

/* Renders the scene at path, read with the slips `errata`, with stepping
 * and formula (rs_stepping, rs_formula) into out[0 .. Tx·Ty − 1], row by
 * row; n must be Tx·Ty.
 * Returns 0, or 1 with a one-line message in err. */
int rs_accuracy_samples(const char *scene, unsigned errata, int stepping, int formula,
                        rs_sample *out, size_t n, char *err, size_t errn);
/* The same, cancel (cancel.h, may be NULL) asked at every row: 1 with a
 * message if it stopped the render. */
int rs_accuracy_samples_cancel(const char *scene, unsigned errata, int stepping, int formula,
                               rs_sample *out, size_t n, const rs_cancel *cancel, char *err,
                               size_t errn);

/* Renders the reference (direct stepping, stable formulas) in this
 * precision and compares got[] with it: ray error in pixels (|V − V*| over
 * |DXTF*|), hit-point error relative to the scene's size |VV| = |Pa − Po|,
 * over the pixels where both hit the same object, and the pixels whose
 * hit, miss or object differs. Returns 0, or 1 with a message in err. */
int rs_accuracy_compare(const char *scene, const rs_sample *got, size_t n, rs_sample_error *out,
                        char *err, size_t errn);
/* The same, cancel asked at every row of the reference. */
int rs_accuracy_compare_cancel(const char *scene, const rs_sample *got, size_t n,
                               rs_sample_error *out, const rs_cancel *cancel, char *err,
                               size_t errn);

/* The same, pixel by pixel, the reference read with the slips `errata`:
 * what the aggregate of rs_accuracy_compare is taken over (errata 0). */
int rs_accuracy_errors(const char *scene, unsigned errata, const rs_sample *got, size_t n,
                       rs_pixel_error *out, char *err, size_t errn);

/* Pixel (x, y)'s ray, nearest object, s and hit point in this precision,
 * every digit (num.h), of scene s through camera c (an open core's:
 * door_app.c) with formula f, as rs_accuracy_samples computes them. 0, or
 * 1 with a message in err (a pixel off the screen). */
struct rs_scene;
struct rs_camera;
int rs_accuracy_pixel(const struct rs_scene *s, const struct rs_camera *c, int formula, int x, int y,
                      rs_pixel_numbers *out, char *err, size_t errn);

#endif
