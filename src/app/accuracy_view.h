/*
 * accuracy_view.h — app: what the window shows of accuracy: the error map
 * of the current precision, stepping and formula against quad (Shift+H), and the
 * current pixel's numbers in this precision and another (C).
 *
 * The map is asked of the builds of the one program (rs_prec_builds): the
 * samples of the window's precision, the reference of the quad build. The
 * numbers are asked of two cores through their doors: the window's own,
 * and one of the other precision, opened on the scene file when they are
 * first asked and opened again only when the scene's generation or the
 * reading changes, so that a pixel costs no reading of the file. Results
 * are kept until what they depend on (scene generation, reading, formula,
 * pixel) changes.
 */
#ifndef RS_APP_ACCURACY_VIEW_H
#define RS_APP_ACCURACY_VIEW_H

#include <stddef.h>

#include "core/door.h"
#include "core/precision.h"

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
    const rs_door *other_door; /* the core of num_prec[1], or NULL */
    rs_core *other;
    rs_accuracy_key other_key; /* what it was opened for */
} rs_accuracy_view;

void rs_accuracy_view_init(rs_accuracy_view *av);
void rs_accuracy_view_free(rs_accuracy_view *av);

/* Brings av->map up to date for the scene file (its `generation`, a count
 * of reloads), read in door's precision with r and formula f. 0, or 1 with
 * a message in err. */
int rs_accuracy_view_map(rs_accuracy_view *av, const rs_door *door, const char *scene,
                         long generation, rs_reading r, rs_formula f, char *err, size_t errn);

/* Brings av->num up to date for pixel (x, y) of core c (its scene read
 * from the file `scene`, `generation`): c's numbers, and those of the same
 * pixel in the other precision. 0, or 1 with a message. */
int rs_accuracy_view_numbers(rs_accuracy_view *av, const rs_door *door, const rs_core *c,
                             const char *scene, long generation, int x, int y, char *err,
                             size_t errn);

#endif
