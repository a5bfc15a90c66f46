/*
 * precision.h — core: the precisions one raystep binary holds, named as
 * `--precision` names them, and what each build offers the others.
 *
 * Precision-neutral: it never mentions `real`, so the same declarations serve
 * the float, double, long double and quad builds of the core and the one
 * program that links all four (docs/accuracy.md).
 */
#ifndef RS_PRECISION_H
#define RS_PRECISION_H

#include <stddef.h>
#include <string.h>

#include "cancel.h"

typedef enum rs_precision {
    RS_PREC_FLOAT,  /* IEEE binary32 */
    RS_PREC_DOUBLE, /* IEEE binary64, the default */
    RS_PREC_LONG,   /* x87 80-bit extended (long double on x86-64) */
    RS_PREC_QUAD,   /* IEEE binary128 (__float128 with libquadmath): the reference */
    RS_PREC_COUNT
} rs_precision;

/* "float", "double", "long", "quad" (inline: the program's main, which
 * belongs to no precision, needs them too). */
static inline const char *rs_precision_name(int p)
{
    static const char *const names[RS_PREC_COUNT] = {"float", "double", "long", "quad"};
    return p >= 0 && p < RS_PREC_COUNT ? names[p] : "?";
}

/* The precision named by word, or -1. */
static inline int rs_precision_lookup(const char *word)
{
    for (int p = 0; p < RS_PREC_COUNT; p++)
        if (strcmp(word, rs_precision_name(p)) == 0)
            return p;
    return -1;
}

/*
 * The largest magnitude L a number of a scene may have in precision p
 * (real.h's RS_REAL_LIMIT, there as a real). The intersections raise
 * lengths to the fourth power: the quadratics' Δ = b² − 4ac with a = V·V and
 * c of the order of |P − C|², the torus's quartic. With every coordinate and
 * length at most L, a difference such as P − C is below 4L, and the camera
 * keeps every ray's |V| at most 8L (camera.c), so a product of four lengths
 * is at most 2¹²·L⁴ and, with the formulas' small factors and sums (below
 * 2⁸), every quantity stays below 2²⁰·L⁴. L = 2^((e − 24)/4), where 2^e is
 * the type's overflow threshold, keeps that below 2^(e − 4): 2²⁶ ≈ 6.7·10⁷
 * in float, 2²⁵⁰ ≈ 1.8·10⁷⁵ in double, 2⁴⁰⁹⁰ ≈ 1.6·10¹²³¹ in long double
 * and quad, which share one exponent range.
 * The smallest is the smallest normal number: below it a number keeps fewer
 * digits than the type has, or none (underflow to 0).
 */
static inline long double rs_precision_limit(int p)
{
    static const long double lim[RS_PREC_COUNT] = {0x1p26L, 0x1p250L, 0x1p4090L, 0x1p4090L};
    return p >= 0 && p < RS_PREC_COUNT ? lim[p] : 0;
}

static inline long double rs_precision_tiny(int p)
{
    static const long double tiny[RS_PREC_COUNT] = {0x1p-126L, 0x1p-1022L, 0x1p-16382L, 0x1p-16382L};
    return p >= 0 && p < RS_PREC_COUNT ? tiny[p] : 0;
}

/* One pixel of a frame, as a precision-neutral record: the ray and what it
 * hit, each number as the sum hi + lo of two long doubles, which holds any
 * of the four types exactly (lo = 0 but for quad, whose 113 bits take
 * 64 + 64), so a comparison made in quad loses nothing. */
typedef struct rs_sample {
    long double V[3][2]; /* the ray's direction V as the stepping produced it */
    long double X[3][2]; /* the hit point Po + s·V (0 for a miss) */
    int object;          /* the object hit, -1 for the background */
} rs_sample;

/* The error of a frame of samples against a reference frame. */
typedef struct rs_sample_error {
    double ray_max_px, ray_mean_px; /* |V − V_ref| in pixels (units of |DXTF_ref|) */
    double hit_max_rel;             /* max |X − X_ref| / scene size, over pixels both hit */
    long long pixels_differ;        /* pixels whose hit, miss or object differs */
} rs_sample_error;

/* The error of one pixel against the reference. */
typedef struct rs_pixel_error {
    double ray_px;  /* |V − V_ref| in pixels (units of |DXTF_ref|) */
    double hit_rel; /* |X − X_ref| / scene size where both hit the same object, else 0 */
    int state;      /* RS_PIXEL_HIT, RS_PIXEL_MISS (both missed) or RS_PIXEL_DIFFERS */
} rs_pixel_error;

enum { RS_PIXEL_MISS, RS_PIXEL_HIT, RS_PIXEL_DIFFERS /* hit, miss or object differs */ };

/* One pixel's numbers as its core prints them, every digit of its
 * precision (num.h; door.h's pixel_numbers): the equations panel sets two
 * precisions side by side. */
#define RS_PIXEL_DIGITS 64
typedef struct rs_pixel_numbers {
    char V[3][RS_PIXEL_DIGITS]; /* the ray V as the stepping built it */
    int object;                 /* the nearest object hit, −1 for none */
    char s[RS_PIXEL_DIGITS];    /* its parameter s ("" for none) */
    char X[3][RS_PIXEL_DIGITS]; /* the hit point Po + s·V ("" for none) */
} rs_pixel_numbers;

/* What each precision's build offers the program and the other builds.
 * Every function runs entirely in its build's precision. */
typedef struct rs_prec_build {
    const char *name; /* as rs_precision_name */
    /* Renders SCENE read with the slips `errata` (RS_SLIP_* bits), stepping
     * and formula (rs_stepping, rs_formula as ints) into n = Tx·Ty samples;
     * cancel (may be NULL) is asked at every row. Returns 0, or 1 with a
     * message in err. */
    int (*samples)(const char *scene, unsigned errata, int stepping, int formula, rs_sample *out,
                   size_t n, const rs_cancel *cancel, char *err, size_t errn);
    /* Times `reps` full-speed renders (rs_render) of SCENE; the median
     * frame in *median_ms and the rays per frame in *rays. 0 or 1 as above. */
    int (*time)(const char *scene, int stepping, int formula, int reps, double *median_ms,
                double *rays, char *err, size_t errn);
    /* Tx·Ty of SCENE, or 0 with a message in err. */
    size_t (*pixels)(const char *scene, char *err, size_t errn);
    /* Compares got[] with this build's own reference render of SCENE
     * (direct stepping, stable formulas), in this precision; cancel as for
     * samples. */
    int (*compare)(const char *scene, const rs_sample *got, size_t n, rs_sample_error *out,
                   const rs_cancel *cancel, char *err, size_t errn);
    /* The same comparison pixel by pixel, against the reference read with
     * the slips `errata`, into out[0 .. n − 1]. 0 or 1 as above. */
    int (*errors)(const char *scene, unsigned errata, const rs_sample *got, size_t n,
                  rs_pixel_error *out, char *err, size_t errn);
} rs_prec_build;

/* Every precision's build, indexed by rs_precision, as the program's main
 * sets them (src/one/main.c; door_of.c holds it); NULL in a program that
 * holds one precision alone (the tests). */
extern const rs_prec_build *const *rs_prec_builds;

/* This build's own table (prec.c): only the core, compiled per precision,
 * and the program's main, which takes each build's by its prefix, name it. */
extern const rs_prec_build rs_prec_this;

#endif
