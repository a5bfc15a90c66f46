/*
 * camera.h — core: the lecture's camera, from the data (Po, Pa, alpha, Tx, Ty,
 * UP) to the vectors that aim every ray (VV, DXTV, DYTV, RX, RY, DXTF, DYTF,
 * VV1, VV0).
 *
 * Two readings of the lecture are built from one set of formulas: the fixed
 * reading (default) and the lecture as printed, with each of its slips behind
 * its own switch (rs_reading.errata), so a student can turn one slip on at a
 * time and see what it does. docs/lecture.md explains each slip.
 */
#ifndef RS_CAMERA_H
#define RS_CAMERA_H

#include "error.h"
#include "step.h"
#include "vec3.h"


/* The lecture's data ("Dados"). */
typedef struct rs_camera_data {
    vec3 Po;    /* observer position */
    vec3 Pa;    /* target position */
    real alpha; /* horizontal viewing angle, degrees, in (0, 180) */
    int Tx, Ty; /* physical screen, pixels, each in 1..16384 */
    vec3 UP;    /* the scene's up direction, (0,1,0) in the lecture */
} rs_camera_data;


/* Everything the lecture computes before the scan loop, under its names. */
typedef struct rs_camera {
    rs_camera_data d;   /* the data it was built from */
    rs_reading reading; /* the reading it was built for */
    vec3 VV;            /* view vector Pa − Po, deliberately not unit length */
    vec3 DXTV, DYTV;    /* unit displacements on the virtual screen */
    real W, H;          /* virtual screen width and height */
    real RX, RY;        /* W/Tx and H/Ty: virtual units per physical pixel */
    vec3 DXTF, DYTF;    /* one physical pixel right and one down (DXTV·RX, DYTV·RY) */
    vec3 VV1;           /* VV − Tx/2·DXTF */
    vec3 VV0;           /* VV1 − Ty/2·DYTF: the initial vector, a corner of the screen */
    vec3 S;             /* V of pixel (0,0): VV0, or VV0 + ½DXTF + ½DYTF at pixel centres */
} rs_camera;

/* Which datum a camera error is about, so a scene can point at its statement. */
typedef enum rs_camera_field {
    RS_FIELD_NONE,
    RS_FIELD_OBSERVER,
    RS_FIELD_TARGET,
    RS_FIELD_ANGLE,
    RS_FIELD_SCREEN,
    RS_FIELD_UP
} rs_camera_field;

/* Checks the data alone (see rs_camera_build); *bad names the datum at fault. */
rs_status rs_camera_check(const rs_camera_data *d, rs_camera_field *bad, rs_error *e);

/* Checks the data and computes every vector of the reading r into c.
 * On bad data (any NaN or infinity, Po = Pa, VV parallel to UP, alpha outside
 * (0°, 180°), Tx or Ty outside 1..16384) returns RS_ERR_CAMERA with a one-line
 * message that names the value and suggests a fix, and leaves c unspecified. */
rs_status rs_camera_build(rs_camera *c, const rs_camera_data *d, rs_reading r, rs_error *e);

/* V for pixel (x, y) computed directly from VV0, with no accumulated rounding:
 * S + x·DXTF + y·DYTF, or, under the row-reset slip, the closed form of the
 * printed loop's drift (the x reset loses each row's DYTF.x; y and z keep the
 * row's Tx·DXTF). Incremental stepping must agree with it up to rounding. */
vec3 rs_camera_ray(const rs_camera *c, int x, int y);

/* The start of row y that rs_camera_ray adds x·DXTF to, for a caller that
 * forms many rays of one row (the packets of packet.c). */
vec3 rs_camera_row_start(const rs_camera *c, int y);

/* V at the start of row y+1 given V just after the last pixel of row y (that is,
 * after its final V = V + DXTF) and the start of row y: the printed loop's end-of-
 * row code, with or without the row-reset slip. */
vec3 rs_camera_next_row(const rs_camera *c, vec3 V_end, vec3 row_start);

/* Kahan's compensated sum V + D, component by component: *comp holds what
 * rounding took from the earlier additions (start it at 0), and is added
 * back before each new one, so n additions err by about 2ε·|V| in all
 * instead of n·ε·|V| (Kahan 1965; Higham, Accuracy and Stability of
 * Numerical Algorithms, 2002, §4.3). Needs -ffp-contract=off (Makefile). */
static inline vec3 rs_kahan_add(vec3 V, vec3 D, vec3 *comp)
{
    vec3 y = v3_sub(D, *comp), t = v3_add(V, y);
    *comp = v3_sub(v3_sub(t, V), y);
    return t;
}

/* V = V + DXTF for the incremental steppings: plain, or compensated under
 * RS_STEPPING_KAHAN with *comp the row's compensation (0 at x = 0). */
static inline vec3 rs_camera_step(const rs_camera *c, vec3 V, vec3 *comp)
{
    return c->reading.stepping == RS_STEPPING_KAHAN ? rs_kahan_add(V, c->DXTF, comp)
                                                    : v3_add(V, c->DXTF);
}

/* rs_camera_next_row for the incremental steppings. Under RS_STEPPING_KAHAN
 * the row starts are summed with their own compensation *comp (0 at the
 * first row); the row-reset slip's printed code is kept as it is. */
vec3 rs_camera_next_row_step(const rs_camera *c, vec3 V_end, vec3 row_start, vec3 *comp);

/* The scan loop's walk over the pixels, row by row, with V as the reading's
 * stepping builds it: for loops that need no stepper (full-speed render,
 * accuracy samples). */
typedef struct rs_walk {
    const rs_camera *c;
    int x, y;                    /* the current pixel; y == Ty at the end */
    vec3 V;                      /* its ray */
    vec3 start, comp, comp_row;  /* row start and the Kahan compensations */
} rs_walk;

void rs_walk_begin(rs_walk *w, const rs_camera *c); /* at pixel (0, 0) */
void rs_walk_next(rs_walk *w);                      /* to the next pixel */

#endif
