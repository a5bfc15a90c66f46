/*
 * chart_place.h — draw: the accuracy chart's label placement (chart_place.c),
 * shared by the panel that draws them (chart.c) and nothing else.
 */
#ifndef RS_DRAW_CHART_PLACE_H
#define RS_DRAW_CHART_PLACE_H

#include "draw/chart.h"

/* Groups the points of lay (n, px, py set) whose dots overlap, transitively,
 * and sets group, ngroups and each group's centre and reach. */
void rs_chart_group(rs_chart_layout *lay);

/* 1 if the box b lies inside lay's plot, off every dot and off the front's
 * line (n, px, py and the front set): where a label or the legend may go. */
int rs_chart_clear(const rs_chart_layout *lay, rs_chart_box b);

/* Places every group's block of w[g] × h[g] (plot, legend, the dots, the
 * groups and the front set), filling block, leads and lead. */
void rs_chart_place(rs_chart_layout *lay, const double *w, const double *h);

#endif
