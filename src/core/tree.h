/*
 * tree.h — core, precision-neutral: "why this colour?", one pixel's ray
 * tree and its colour as a sum of terms, each with its share of the pixel
 * (docs/effects.md, "Why this colour").
 *
 * A precision's core builds it (tree.c, rs_tree_build) by tracing the pixel
 * again with the same calls in the same order as the stepper, and records
 * every ray it casts (the primary ray of each sample, each shadow ray per
 * light, each reflected and refracted ray) and every term a hit adds
 * (ambient, diffuse and specular per light, a hit's own colour in an unlit
 * scene, the background where a ray escapes), times the factor the pixel
 * gives it: reflect and transmit along the path, 1/N² for N × N samples.
 * Those products add up to the pixel's value in linear light. A term's
 * share is its part of the pixel's luminance, so one number per term and
 * all of them add up to 100 %. The panels, the trace and its JSON read
 * these numbers and compute none.
 */
#ifndef RS_TREE_H
#define RS_TREE_H

#include <stdint.h>

#include "step.h"

#define RS_TREE_NODES 512  /* rays kept per pixel; more is marked truncated */
#define RS_TREE_TERMS 1024 /* terms kept per pixel */

/* What a term is. */
typedef enum rs_tree_term_kind {
    RS_TERM_AMBIENT,    /* ambient·cor */
    RS_TERM_DIFFUSE,    /* diffuse·(N·L)·cor·light_j */
    RS_TERM_SPECULAR,   /* specular·(N·H)^shininess·light_j */
    RS_TERM_COLOUR,     /* the hit's own colour: an unlit scene's cor */
    RS_TERM_BACKGROUND, /* a ray that hits nothing */
    RS_TERM_KINDS
} rs_tree_term_kind;

/* The term's name as the trace and its JSON write it: "ambient", "diffuse",
 * "specular", "colour", "background". */
static inline const char *rs_tree_term_name(int kind)
{
    static const char *const n[RS_TERM_KINDS] = {"ambient", "diffuse", "specular", "colour",
                                                 "background"};
    return kind >= 0 && kind < RS_TERM_KINDS ? n[kind] : "?";
}

/* One term of the pixel's sum. */
typedef struct rs_tree_term {
    int kind;       /* rs_tree_term_kind */
    int light;      /* diffuse and specular: their light; else −1 */
    int node;       /* the ray it belongs to (a shadow ray for a light it reached or not) */
    double rgb[3];  /* what it adds to the pixel, linear: the term times its ray's weight */
    double share;   /* 100·Y(rgb)/Y(pixel), percent; NaN on a black pixel */
    int tenths;     /* share as shown, in tenths of a percent: the terms not removed add
                       up to exactly 1000 (largest remainders); −1 on a black pixel */
    int removed;    /* 1: a blocked shadow ray took it away; not in the sum */
} rs_tree_term;

/* One ray of the tree, in the order the stepper casts them (pre-order):
 * node i's subtree is nodes i .. i + size − 1. */
typedef struct rs_tree_node {
    rs_ray_kind kind;
    int object;        /* object hit (a shadow ray's blocker), −1 for none */
    int light;         /* a shadow ray's light, else −1 */
    int depth;         /* 0 for a primary ray, one more per ray cast from a hit */
    int sample;        /* the antialiasing sample it belongs to */
    int parent;        /* the ray whose hit cast it, −1 for a primary ray */
    int size;          /* nodes in its subtree, itself included */
    int first_term, nterms; /* its own terms: terms[first_term .. first_term + nterms) */
    double weight;     /* the factor of its colour in the pixel */
    double rgb[3];     /* the colour it brings back, linear, before the weight */
    double share;      /* percent of the pixel's Y through it: its terms and its subtree's */
    int tenths;        /* as shown: its and its subtree's terms' tenths, −1 on a black pixel */
    double origin[3], dir[3]; /* the ray origin + s·dir */
    double s;          /* to its hit (a shadow ray: to its blocker, or the light); 0: escapes */
    int tir;           /* a refracted ray that total internal reflection made a mirror ray */
    double n1, n2;     /* a refracted ray's indices */
    long long at;      /* sub-steps of the pixel before the one that casts it (BUILD_V,
                          LIGHT, REFLECT, REFRACT): after at + 1 the ray exists */
} rs_tree_node;

/* The ray tree of one pixel and its colour as the sum of the terms. */
typedef struct rs_tree {
    int x, y;          /* the pixel, −1, −1 for none (nothing built) */
    int linear;        /* 1: shaded in linear light, encoded to sRGB last; 0: the
                          lecture's flat colour, shown as written */
    int samples;       /* primary rays averaged, N² */
    int nnodes, nterms;
    int truncated;     /* 1 if rays or terms past the caps were left out */
    double value[3];   /* the pixel's colour as the stepper computes it (linear, or as written) */
    double sum[3];     /* Σ of the terms not removed: value up to rounding */
    double Y;          /* luminance of value: 0.2126 R + 0.7152 G + 0.0722 B */
    double clipped[3]; /* value clipped to 0..1, as a display shows it */
    double encoded[3]; /* clipped, sRGB-encoded (linear only; else as written) */
    double Y_encoded;  /* the encoding of Y: how bright that light looks */
    uint32_t color;    /* the pixel written, 0xRRGGBB */
    long long steps;   /* the pixel's sub-steps, as the tree counts them */
    long long begin;   /* the position of its first sub-step (rs_tree_current; else 0) */
    rs_tree_node nodes[RS_TREE_NODES];
    rs_tree_term terms[RS_TREE_TERMS];
} rs_tree;

#endif
