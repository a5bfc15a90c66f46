/*
 * render.h — core: the scan loop at full speed, with no stepping and no trace.
 *
 * The same loop as the stepper, written straight so it is fast and so that
 * the two can be checked against each other pixel for pixel. Rows are shared
 * among threads (C11 <threads.h>) as they come free, and objects are asked
 * through the scene's layout by kind (accel.h); neither changes a pixel.
 *
 * The one entry to the full-speed engine, whose code is core/fast/: the
 * program, the stepper (rs_stepper_seek_with takes a frame rendered here) and
 * the accuracy code include this header, and core/accel.h for the layout's
 * boxes the schematic and the lessons show (rs_accel_boxes_visited,
 * rs_accel_fits). The headers in core/fast/ are the engine's own.
 */
#ifndef RS_RENDER_H
#define RS_RENDER_H

#include <stdatomic.h>

#include "camera.h"
#include "image.h"
#include "scene.h"

/* Nearest hit of P + s·V, s > smin, among the scene's objects: returns its
 * index, or -1 for a miss, and fills *hit, with the object and its material.
 * smin is RS_S_EYE for a ray from the observer Po, RS_S_MIN for a ray that
 * leaves a surface (object.h). The colour of a pixel is that object's colour
 * or the background.
 * This is the lecture's loop, every object asked in turn: the reference the
 * full-speed layout (rs_accel_nearest) answers exactly as. */
int rs_scene_nearest(const rs_scene *s, vec3 P, vec3 V, real smin, rs_formula f, rs_hit *hit);

/* How a frame is rendered; every field may be left 0. */
typedef struct rs_render_opts {
    int threads;              /* threads sharing the rows; ≤ 1: the calling thread alone */
    atomic_int *rows_done;    /* if not NULL: rows finished, counted up as they finish */
    const atomic_int *cancel; /* if not NULL: once non-zero, rows not yet begun are skipped */
    int per_thread;           /* the fewest samples a thread is given; 0: RS_SAMPLES_PER_THREAD */
} rs_render_opts;

/* The fewest samples (pixels × antialiasing samples) rs_render_with gives a
 * thread unless told otherwise: waking a kept thread and waiting for its
 * last rows costs some 10 to 20 µs, the time a flat frame takes for about
 * 10 000 pixels, so a small frame runs on fewer threads than asked, and is
 * never slower for being asked more (docs/performance.md). */
#define RS_SAMPLES_PER_THREAD 32768

/* The threads rs_render_with runs a frame of c's Tx × Ty pixels, of N × N
 * samples each, on when asked for `asked`: at most one a row, and at least
 * per_thread samples each (0: RS_SAMPLES_PER_THREAD); 1 at least. */
int rs_render_threads(int asked, const rs_camera *c, int N, int per_thread);

/* V at the start of every row of c under an incremental stepping: the
 * printed loop's own additions (Tx times V = V + DXTF, then its end-of-row
 * code), in order, compensated as the stepping says, so that a row taken
 * out of order starts where it would. Ty vectors (free them), or NULL if
 * memory is short. */
vec3 *rs_render_row_starts(const rs_camera *c);

/* Renders s through camera c into im (which must be c->d.Tx × c->d.Ty), and
 * adds the rays cast to counts (which may be NULL). A scene without effects
 * is the lecture's loop; one with effects goes to its effects path, chosen
 * once for the frame (effects.h). o may be NULL (one thread). Returns
 * RS_ERR_NOMEM if the render cannot get memory, RS_OK otherwise. */
rs_status rs_render_with(const rs_scene *s, const rs_camera *c, rs_formula f, rs_image *im,
                         rs_ray_counts *counts, const rs_render_opts *o);

/* rs_render_with on the calling thread alone. */
rs_status rs_render(const rs_scene *s, const rs_camera *c, rs_formula f, rs_image *im,
                    rs_ray_counts *counts);

#endif
