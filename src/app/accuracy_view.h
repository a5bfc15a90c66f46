/*
 * accuracy_view.h — app: what the window shows of accuracy: the error map
 * of the current precision, stepping and formula against quad (Shift+H), and the
 * current pixel's numbers in this precision and another (C).
 *
 * Both are asked of the builds of the one program (rs_prec_builds): the
 * samples of this build, the reference of the quad build, the numbers of
 * each build in its own precision. Results are kept until what they depend
 * on (scene generation, reading, formula, pixel) changes.
 */
#ifndef RS_APP_ACCURACY_VIEW_H
#define RS_APP_ACCURACY_VIEW_H

#include <stddef.h>

#include "core/accuracy.h"
#include "core/camera.h"
#include "core/object.h"

/* What a result was computed for: the scene file's generation (a count of
 * reloads; −1: nothing yet), the reading and the formula. */
typedef struct rs_accuracy_key {
    long generation;
    rs_reading reading;
    rs_formula formula;
} rs_accuracy_key;

typedef struct rs_accuracy_view {
    rs_pixel_error *map; /* Tx·Ty errors of the mode below, or NULL */
    size_t n;
    rs_accuracy_key map_key;
    rs_pixel_numbers num[2]; /* [0] this precision, [1] the other (quad, or double in quad) */
    int num_prec[2];
    int num_x, num_y;        /* the pixel they are of; num_x < 0: none */
    rs_accuracy_key num_key;
} rs_accuracy_view;

void rs_accuracy_view_init(rs_accuracy_view *av);
void rs_accuracy_view_free(rs_accuracy_view *av);

/* Brings av->map up to date for the scene file (its `generation`, a count
 * of reloads), read with r and formula f. 0, or 1 with a message in err. */
int rs_accuracy_view_map(rs_accuracy_view *av, const char *scene, long generation, rs_reading r,
                         rs_formula f, char *err, size_t errn);

/* Brings av->num up to date for pixel (x, y). 0, or 1 with a message. */
int rs_accuracy_view_numbers(rs_accuracy_view *av, const char *scene, long generation,
                             rs_reading r, rs_formula f, int x, int y, char *err, size_t errn);

#endif
