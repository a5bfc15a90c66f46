/*
 * trace_report.h — core, precision-neutral: one pixel's whole derivation as
 * `raystep trace` prints it, handed across the door (door.h, trace_pixel).
 *
 * Every number is the precision's own, carried exactly as a pair of long
 * doubles (hi + lo, as rs_sample's: lo is 0 but for quad), so that the
 * command, compiled once, prints each with as many digits as it likes
 * through the door's num_format: six for reading, every digit of long
 * double and quad in the JSON. The records' text (kind, method, equation,
 * why) is the core's static English, translated where it is shown.
 */
#ifndef RS_TRACE_REPORT_H
#define RS_TRACE_REPORT_H

#include <stdint.h>

#include "step.h"
#include "tree.h"

/* A number of the core's precision, exactly: hi + lo. */
typedef struct rs_tnum {
    long double hi, lo;
} rs_tnum;

typedef struct rs_tvec {
    rs_tnum x, y, z;
} rs_tvec;

/* One named number (dim 1, v[0]) or vector (dim 3) of a derivation. */
typedef struct rs_trace_term {
    const char *name; /* lecture notation, UTF-8 */
    int dim;
    rs_tnum v[3];
} rs_trace_term;

/* What the line P + s·V did with one object (trace.h's rs_trace_object). */
typedef struct rs_trace_rec {
    int object;
    const char *kind, *method, *equation, *why; /* the core's static text; may be NULL */
    char *substituted; /* the equation with its terms' values written in (trace_pixel's digits) */
    int nderive;       /* lines of the derivation whose terms the record has (step.h) */
    char *derive[RS_DERIVE_LINES];           /* each written in, as substituted */
    const char *derive_note[RS_DERIVE_LINES]; /* its note (a message), or NULL */
    int nterms;
    rs_trace_term terms[RS_TRACE_TERMS];
    int nroots;
    rs_tnum roots[RS_TRACE_ROOTS]; /* ascending */
    int chosen;                    /* index into roots, −1 if none */
    int hit;                       /* 1 if hit in front of the observer: s, point, normal */
    rs_tnum s;
    rs_tvec point, normal;
} rs_trace_rec;

/* A secondary ray of the pixel (stepper.h's rs_secondary). */
typedef struct rs_trace_sec {
    rs_ray_kind kind;
    int depth, sample, from, light; /* light: a shadow ray's, else −1 */
    rs_tvec origin, dir;
    int hit;                        /* object hit (a shadow ray's blocker), −1 for none */
    rs_tnum s, smax;                /* that hit's parameter; a shadow ray's distance to the light */
    int tir;                        /* refraction: total internal reflection */
    rs_tnum n1, n2;
} rs_trace_sec;

/* One pixel just after it was written, and what it cost. */
typedef struct rs_trace_report {
    int digits;          /* significant digits of the core's precision (RS_REAL_DIG) */
    rs_reading reading;
    rs_formula formula;
    /* the lecture's data and the camera built from it */
    rs_tvec Po, Pa, UP;
    rs_tnum alpha;
    int Tx, Ty;
    rs_tvec VV, DXTV, DYTV;
    rs_tnum W, H, RX, RY;
    rs_tvec DXTF, DYTF, VV1, VV0;
    rs_tvec V;           /* the pixel's ray */
    int nobjects;
    rs_trace_rec *objects; /* nobjects records, one per object */
    int winner;          /* the object hit nearest, −1 for the background */
    uint32_t color;      /* 0xRRGGBB written */
    rs_ray_counts rays;  /* rays cast for this pixel alone */
    int nsec;            /* secondary rays cast (the first RS_SECONDARY_MAX in sec) */
    rs_trace_sec sec[RS_SECONDARY_MAX];
    rs_tree *tree;       /* why this colour: the pixel's ray tree and its terms (tree.h) */
} rs_trace_report;

#endif
