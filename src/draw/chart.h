/*
 * chart.h — draw: the chart of `raystep bench --accuracy --chart`, error
 * against time, with every point labelled and no two labels overlapping.
 *
 * Holds no `real`: the figures arrive as doubles from every precision's
 * build.
 *
 * Both axes are logarithmic: the median CPU time per frame, and the largest
 * hit-point error relative to the scene's size (1: a pixel changed object;
 * 0, the reference itself, is drawn at 10⁻³⁶). The Pareto front, the points
 * nothing is both faster and more accurate than, is a blue line through
 * filled points. Each label is placed beside its point if there is room, or
 * farther off with a leader line to it, never over another label, a point,
 * a leader or the legend, and always inside the plot.
 */
#ifndef RS_DRAW_CHART_H
#define RS_DRAW_CHART_H

#include <cairo.h>

#define RS_CHART_W 960  /* the page, in pixels (PNG) or points (SVG) */
#define RS_CHART_H 600
#define RS_CHART_MAX 64 /* points at most: 4 precisions × 3 steppings × 2 formulas fit */

/* One combination, as the chart shows it. */
typedef struct rs_chart_point {
    const char *label; /* "float·dir·stable" */
    double time_ms;    /* its median CPU time per frame */
    double error;      /* its height: the largest hit-point error / scene size, 1 if a pixel changed object */
} rs_chart_point;

/* A rectangle on the page: left, top, width, height. */
typedef struct rs_chart_box {
    double x, y, w, h;
} rs_chart_box;

/* Where everything went, for tests and for the drawing itself. Points whose
 * dots overlap form a group, labelled by one block: a line per point, in the
 * points' order, beside the group's dots or away with one leader line. */
typedef struct rs_chart_layout {
    rs_chart_box plot;                /* the plot's frame; every label lies inside it */
    rs_chart_box legend;              /* the Pareto front's legend, inside the plot's top right */
    int n;                            /* points */
    double px[RS_CHART_MAX], py[RS_CHART_MAX]; /* each point's centre */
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

#define RS_CHART_DOT 5.0 /* a point's radius */

/* Draws the chart of n points (at most RS_CHART_MAX) onto cr, a page of
 * RS_CHART_W × RS_CHART_H, titled after scene, and fills *out (may be NULL)
 * with where each point and label went. */
void rs_chart_accuracy(cairo_t *cr, const rs_chart_point *p, int n, const char *scene,
                       rs_chart_layout *out);

/* 1 if a and b overlap (touching edges do not). */
int rs_chart_overlap(rs_chart_box a, rs_chart_box b);

#endif
