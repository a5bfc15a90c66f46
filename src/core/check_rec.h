/*
 * check_rec.h — core, precision-neutral: what `raystep check` hands the
 * core's comparison (the door's check_* functions, door_check.c) and what
 * it gets back. A student's numbers travel as records, one quantity each,
 * all doubles; the reference they are compared with is computed in the
 * core's own precision.
 */
#ifndef RS_CHECK_REC_H
#define RS_CHECK_REC_H

#include <stdint.h>

/* The quantities, in the lecture's order: the camera, then per pixel the
 * ray, each object's equation, roots, chosen s and point, and intersec's
 * choice. */
typedef enum rs_chk_q {
    RS_Q_VV, RS_Q_DXTV, RS_Q_DYTV, RS_Q_W, RS_Q_H, RS_Q_RX, RS_Q_RY, RS_Q_DXTF, RS_Q_DYTF,
    RS_Q_VV1, RS_Q_VV0,
    RS_Q_V,       /* the ray of pixel (x, y) */
    RS_Q_A, RS_Q_B, RS_Q_C, RS_Q_DELTA, /* an object's equation (c and Δ: spheres only) */
    RS_Q_ROOTS,   /* n real roots in v[0], v[1] */
    RS_Q_S,       /* nearest_s: n = 1 and v[0], or n = 0 for none */
    RS_Q_POINT,   /* hit_point at that s */
    RS_Q_NEAREST, /* intersec: n the object's index or −1, v[0] its s */
    RS_Q_END,     /* the child got to the end */
    RS_Q_COUNT
} rs_chk_q;

/* One quantity of the student's. */
typedef struct rs_chk_rec {
    int32_t q;      /* rs_chk_q */
    int32_t x, y;   /* the pixel (−1 for the camera) */
    int32_t obj;    /* the object's index (−1 if none) */
    int32_t n;      /* a count, a flag or an index, as q says */
    int32_t line;   /* values file: its line, 0 otherwise */
    double v[3];    /* a vector, or scalars from v[0] */
    double printed; /* values file: half a unit in the last digit written, 0 otherwise */
} rs_chk_rec;

/* A scene as the student's functions see it: doubles only. */
#define RS_CHK_OBJECTS 256
typedef struct rs_chk_scene {
    double Po[3], Pa[3], UP[3], alpha;
    int Tx, Ty;
    int nobjects;
    struct {
        int kind;          /* 0 sphere, 1 plane (student.h's OBJ_*) */
        double C[3], r;    /* sphere */
        double Q[3], N[3]; /* plane */
    } o[RS_CHK_OBJECTS];
} rs_chk_scene;

/* Why a scene cannot be checked (the door's check_scene). */
typedef enum rs_chk_refusal {
    RS_CHK_SCENE_OK,
    RS_CHK_SCENE_CAMERA,  /* its camera cannot be built: the error says why */
    RS_CHK_SCENE_MANY,    /* more than RS_CHK_OBJECTS objects */
    RS_CHK_SCENE_KIND     /* an object the student interface lacks (not a sphere nor a plane) */
} rs_chk_refusal;

/* The object of RS_CHK_SCENE_KIND: its line and its statement. */
typedef struct rs_chk_misfit {
    int line;
    const char *kind; /* the kind table's own name ("cone"), translated where shown */
} rs_chk_misfit;

/* One divergence: the quantity, where, what was expected and what came. */
typedef struct rs_chk_div {
    int q, x, y, obj, line; /* as in the record; line for a values file */
    int dim;                /* 1 or 3 numbers in exp and got; 0: only the counts */
    double exp[3], got[3];
    int exp_n, got_n;       /* roots, found or not, object index: as q says */
    int order;              /* 1: the scan skipped or repeated a pixel, (x, y) expected */
    double tol;             /* the tolerance that was exceeded */
} rs_chk_div;

/* A reading of the lecture as the comparison tries it. */
typedef struct rs_chk_reading {
    unsigned slips; /* RS_SLIP_* bits */
    int stepping;   /* rs_stepping: direct or incremental */
    int formula;    /* rs_formula: stable or naive */
} rs_chk_reading;

/* What the comparison found. */
typedef struct rs_chk_result {
    int agrees;          /* 1: every quantity agreed on the reading below */
    rs_chk_reading reading; /* the reading the numbers follow furthest */
    rs_chk_div div;      /* the first divergence on that reading (agrees = 0) */
    long compared;       /* quantities compared before it, or in all */
    int pixels;          /* pixels whose ray was compared */
} rs_chk_result;

struct rs_chk_cmp; /* a comparison in one precision, every reading at once */

#endif
