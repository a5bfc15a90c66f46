/*
 * chart.h — draw: the chart of `raystep bench --accuracy --chart`, error
 * against time in two panels side by side, with every point labelled and
 * no two labels overlapping.
 *
 * Precision-neutral: the figures arrive as doubles from every precision's
 * build.
 *
 * Both panels share the time axis, the median CPU time per frame. The left
 * one's height is the largest hit-point error relative to the scene's size,
 * over the pixels where the row and the reference hit the same object: what
 * the formulas and the type buy. The right one's is the largest ray error
 * |V − V*| in pixels: what the stepping buys (Kahan against incremental),
 * which the hit error hides wherever the formulas' error is the larger.
 * Both axes are logarithmic; 0, the reference itself, is drawn on the
 * bottom line, labelled 0. A row whose pixels land on another object than
 * the reference's somewhere is drawn as a square, at its error over the
 * pixels that agree, and its left label says how many pixels differ.
 *
 * In each panel the Pareto front, the points nothing is both faster and
 * more accurate than, is a blue line through filled points; on the left,
 * fewer differing pixels is more accurate before a smaller error is. Each
 * label is placed beside its point if there is room, or farther off with a
 * leader line to it, never over another label, a point, a leader or the
 * legend, and always inside its plot (chart_place.c).
 */
#ifndef RS_DRAW_CHART_H
#define RS_DRAW_CHART_H

#include <cairo.h>
#include <stddef.h>

#include "base/i18n.h"

#define RS_CHART_W 1920 /* the page, in pixels (PNG) or points (SVG): a projector's 16:9 */
#define RS_CHART_H 1080
#define RS_CHART_MAX 64 /* points at most: 4 precisions × 3 steppings × 2 formulas fit */

/* The two panels, left to right. */
typedef enum rs_chart_axis {
    RS_CHART_HIT, /* largest hit-point error / scene size, over the pixels that agree */
    RS_CHART_RAY, /* largest ray error |V − V*|, in pixels */
    RS_CHART_PANELS
} rs_chart_axis;

/* One combination, as the chart shows it. */
typedef struct rs_chart_point {
    const char *label;   /* "float·dir·stable" */
    double time_ms;      /* its median CPU time per frame */
    double hit_error;    /* largest |X − X*| / scene size, over the pixels that hit the same object */
    double ray_error;    /* largest |V − V*| in pixels (units of |DXTF*|) */
    long long differ;    /* pixels whose hit, miss or object differs from the reference's */
} rs_chart_point;

/* A rectangle on the page: left, top, width, height. */
typedef struct rs_chart_box {
    double x, y, w, h;
} rs_chart_box;

/* Where everything of one panel went, for tests and for the drawing itself.
 * Points whose dots overlap form a group, labelled by one block: a line per
 * point, in the points' order, beside the group's dots or away with one
 * leader line. */
typedef struct rs_chart_layout {
    rs_chart_box plot;                /* the plot's frame; every label lies inside it */
    rs_chart_box legend;              /* the legend's lines, inside the plot's top right */
    double e0, e1;                    /* log10 of the errors on the bottom line (drawn 0) and the top one */
    double y0, y1;                    /* those lines' rows, inside the plot: room for labels beyond them */
    int n;                            /* points */
    double px[RS_CHART_MAX], py[RS_CHART_MAX]; /* each point's centre */
    int square[RS_CHART_MAX];         /* 1: the row changes pixels, drawn as a square */
    char text[RS_CHART_MAX][96];      /* each point's label as drawn (with the count on the left) */
    rs_chart_box label[RS_CHART_MAX]; /* each point's line: its ink, with a pixel of margin */
    int group[RS_CHART_MAX];          /* the group each point is in */
    int ngroups;
    double gx[RS_CHART_MAX], gy[RS_CHART_MAX], gr[RS_CHART_MAX]; /* each group's centre, its dots' reach */
    rs_chart_box block[RS_CHART_MAX]; /* each group's lines together */
    int leads[RS_CHART_MAX];          /* 1 if the group's block sits away, joined by a leader */
    double lead[RS_CHART_MAX][4];     /* that leader: x0, y0 at the dots' reach, x1, y1 on the block */
    int front[RS_CHART_MAX];          /* the Pareto front's points, fastest first */
    int nfront;
} rs_chart_layout;

#define RS_CHART_DOT 7.0 /* a point's radius, and a square's half side */

/* Draws the chart of n points (at most RS_CHART_MAX) onto cr, a page of
 * RS_CHART_W × RS_CHART_H, titled after scene, the hit-point panel left and
 * the ray panel right, and fills out[RS_CHART_HIT] and out[RS_CHART_RAY]
 * (out may be NULL) with where each point and label went. */
void rs_chart_accuracy(cairo_t *cr, const rs_chart_point *p, int n, const char *scene,
                       rs_chart_layout out[RS_CHART_PANELS]);

/* Draws one panel into the rectangle `where` of the page: its title, axes,
 * front, points and labels. */
void rs_chart_panel(cairo_t *cr, rs_chart_box where, const rs_chart_point *p, int n,
                    rs_chart_axis axis, rs_chart_layout *out);

/* The height a point of error e is drawn at in a plot spanning the decades
 * e0 (bottom, where 0 goes) to e1 (top) from y0 down to y0 + h: below
 * 10^e0 (0 included) on the bottom line, above 10^e1 or not finite on the
 * top one. */
double rs_chart_height(double e, double e0, double e1, double y0, double h);

/* The time axis's tick at 10^lt ms in language lang, into buf (n bytes): a
 * plain decimal from 0.001 to 100000 ("0,001" in Portuguese), else the power
 * of ten as the error axes write it ("10⁶", "10⁻⁴"). */
void rs_chart_time_tick(int lt, rs_lang lang, char *buf, size_t n);

/* 1 if a and b overlap (touching edges do not). */
int rs_chart_overlap(rs_chart_box a, rs_chart_box b);

#endif
