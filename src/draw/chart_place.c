/*
 * chart_place.c — draw: where the accuracy chart's labels go (chart_place.h):
 * points whose dots overlap grouped, and each group's block of labels
 * placed so that none covers another, a point, a leader line, the front's
 * line or the legend.
 *
 * Points whose dots overlap (the same figures, or nearly) form a group,
 * labelled by one block: a line per point. The blocks are placed greedily,
 * the most crowded first: each takes the first free place among candidates
 * ordered by distance, first the eight places touching its dots (right of
 * them preferred, where a reader looks first), then rings 12 pixels apart,
 * 24 directions each, out to the plot's diagonal, joined to its dots by a
 * leader line. A place is free when the block lies inside the plot, off every
 * dot, block, leader, the front's line and the legend, and its own leader
 * crosses no block, no other group's dot and not the legend. A greedy order
 * can wall a crowd in, so other fixed orders are tried until one places
 * every block; failing them all, leaders may cross blocks, and a block with
 * no free place at all goes beside its dots. The chart's test
 * (tests/draw/test_chart.c) checks the rules on the charts raystep draws and on a pile.
 */
#include <math.h>
#include <string.h>

#include "draw/chart.h"
#include "draw/chart_place.h"

#define CHART_PI 3.14159265358979323846
#define RING 12.0     /* pixels between rings of candidate places */
#define DIRECTIONS 24 /* candidate directions on a ring */

int rs_chart_overlap(rs_chart_box a, rs_chart_box b)
{
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

static int inside(rs_chart_box outer, rs_chart_box b)
{
    return b.x >= outer.x && b.y >= outer.y && b.x + b.w <= outer.x + outer.w &&
           b.y + b.h <= outer.y + outer.h;
}

/* 1 if the segment (x0, y0)–(x1, y1) passes through the inside of b
 * (Liang and Barsky's clipping of the segment's parameter to b's slabs). */
static int crosses(double x0, double y0, double x1, double y1, rs_chart_box b)
{
    const double dx = x1 - x0, dy = y1 - y0;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {x0 - b.x, b.x + b.w - x0, y0 - b.y, b.y + b.h - y0};
    double t0 = 0, t1 = 1;
    for (int k = 0; k < 4; k++) {
        if (p[k] == 0) {
            if (q[k] <= 0)
                return 0;
            continue;
        }
        const double t = q[k] / p[k];
        if (p[k] < 0 && t > t0)
            t0 = t;
        else if (p[k] > 0 && t < t1)
            t1 = t;
    }
    return t0 < t1;
}

/* A point's dot, with the hollow ring's stroke and a pixel around it. */
static rs_chart_box dot_box(double x, double y)
{
    const double r = RS_CHART_DOT + 1;
    return (rs_chart_box){x - r, y - r, 2 * r, 2 * r};
}

/* The blocks being placed, and the leaders of those already placed. */
typedef struct placer {
    rs_chart_layout *lay;
    int strict;                /* 0: leaders may cross blocks and dots */
    int placed[RS_CHART_MAX];  /* per group */
} placer;

/* Where group g's leader runs to box b: from the edge of its dots' circle to
 * b's nearest point. */
static void leader_of(const rs_chart_layout *lay, int g, rs_chart_box b, double *seg)
{
    const double x = lay->gx[g], y = lay->gy[g];
    seg[2] = fmin(fmax(x, b.x), b.x + b.w);
    seg[3] = fmin(fmax(y, b.y), b.y + b.h);
    const double d = hypot(seg[2] - x, seg[3] - y);
    seg[0] = d > 0 ? x + (seg[2] - x) / d * lay->gr[g] : x;
    seg[1] = d > 0 ? y + (seg[3] - y) / d * lay->gr[g] : y;
}

int rs_chart_clear(const rs_chart_layout *lay, rs_chart_box b)
{
    if (!inside(lay->plot, b))
        return 0;
    for (int j = 0; j < lay->n; j++)
        if (rs_chart_overlap(b, dot_box(lay->px[j], lay->py[j])))
            return 0;
    for (int f = 1; f < lay->nfront; f++) { /* the front's line, 4 pixels wide */
        const int a = lay->front[f - 1], z = lay->front[f];
        const rs_chart_box wide = {b.x - 2, b.y - 2, b.w + 4, b.h + 4};
        if (crosses(lay->px[a], lay->py[a], lay->px[z], lay->py[z], wide))
            return 0;
    }
    return 1;
}

/* 1 if group g's block may go at b (with a leader when lead is set). */
static int free_at(const placer *pl, int g, rs_chart_box b, int lead)
{
    const rs_chart_layout *lay = pl->lay;
    if (!rs_chart_clear(lay, b) || rs_chart_overlap(b, lay->legend))
        return 0;
    for (int h = 0; h < lay->ngroups; h++) {
        if (!pl->placed[h])
            continue;
        if (rs_chart_overlap(b, lay->block[h]))
            return 0;
        const double *s = lay->lead[h];
        if (lay->leads[h] && crosses(s[0], s[1], s[2], s[3], b))
            return 0;
    }
    if (!lead || !pl->strict)
        return 1;
    double s[4];
    leader_of(lay, g, b, s);
    if (crosses(s[0], s[1], s[2], s[3], lay->legend))
        return 0;
    for (int j = 0; j < lay->n; j++)
        if (lay->group[j] != g && crosses(s[0], s[1], s[2], s[3], dot_box(lay->px[j], lay->py[j])))
            return 0;
    for (int h = 0; h < lay->ngroups; h++)
        if (pl->placed[h] && crosses(s[0], s[1], s[2], s[3], lay->block[h]))
            return 0;
    return 1;
}

/* Group g's block of w × h at candidate k: 0..7 touch its dots, then ring
 * by ring. Returns 0 past the last candidate. */
static int candidate(const rs_chart_layout *lay, int g, double w, double h, int k, rs_chart_box *b,
                     int *lead)
{
    const double x = lay->gx[g], y = lay->gy[g], gap = lay->gr[g] + 2, c = gap * 0.7;
    static const double near[8][2] = {{1, 0}, {1, -1}, {1, 1}, {0, -1}, {0, 1}, {-1, -1}, {-1, 1}, {-1, 0}};
    *lead = k >= 8;
    if (k < 8) {
        const double ux = near[k][0], uy = near[k][1], d = ux && uy ? c : gap;
        b->x = ux > 0 ? x + d : ux < 0 ? x - d - w : x - w / 2;
        b->y = uy > 0 ? y + d : uy < 0 ? y - d - h : y - h / 2;
    } else {
        const int ring = (k - 8) / DIRECTIONS + 1, dir = (k - 8) % DIRECTIONS;
        const double d = gap + RING * ring;
        if (d > hypot(lay->plot.w, lay->plot.h))
            return 0;
        /* directions from the right, alternately below and above it */
        const double a = (dir % 2 ? 1 : -1) * ((dir + 1) / 2) * 2 * CHART_PI / DIRECTIONS;
        b->x = x + (d + w / 2) * cos(a) - w / 2;
        b->y = y + (d + h / 2) * sin(a) - h / 2;
    }
    b->w = w;
    b->h = h;
    if (*lead) { /* a wide block on the first ring, at a slant, can come as near as those beside */
        const double dx = fmax(fmax(b->x - x, 0), x - (b->x + w)), dy = fmax(fmax(b->y - y, 0), y - (b->y + h));
        *lead = hypot(dx, dy) > lay->gr[g] + 3;
    }
    return 1;
}

/* One greedy pass over the groups in the given order; with strict = 0 a
 * leader may cross blocks and dots (a block never covers a block or a dot).
 * Returns how many blocks found no free place and went beside their dots
 * regardless. */
static int pass(rs_chart_layout *lay, const double *w, const double *h, const int *order, int strict)
{
    placer pl;
    memset(&pl, 0, sizeof pl);
    pl.lay = lay;
    pl.strict = strict;
    int missed = 0;
    for (int o = 0; o < lay->ngroups; o++) {
        const int g = order[o];
        rs_chart_box b;
        int lead, found = 0;
        for (int k = 0; !found && candidate(lay, g, w[g], h[g], k, &b, &lead); k++)
            found = free_at(&pl, g, b, lead);
        if (!found) {
            candidate(lay, g, w[g], h[g], 0, &b, &lead);
            missed++;
        }
        lay->block[g] = b;
        lay->leads[g] = lead;
        if (lead)
            leader_of(lay, g, b, lay->lead[g]);
        pl.placed[g] = 1;
    }
    return missed;
}

/* Places every group's block of w[g] × h[g] (the groups already made). A
 * greedy pass can wall a crowd in: the first blocks, beside their dots,
 * leave no way out for the leaders of the rest. So passes are tried in
 * several orders — the most crowded first, the least, by x and by y either
 * way, then shuffles from a fixed seed, the same chart every time — until
 * one places every block; failing all of them, leaders may cross blocks. */
void rs_chart_place(rs_chart_layout *lay, const double *w, const double *h)
{
    const int n = lay->ngroups;
    int order[RS_CHART_MAX];
    double key[RS_CHART_MAX];
    unsigned seed = 1;
    for (int attempt = 0; attempt < 48; attempt++) {
        for (int g = 0; g < n; g++) {
            int crowd = 0; /* other groups within 50 pixels */
            for (int e = 0; e < n; e++)
                crowd += e != g && hypot(lay->gx[g] - lay->gx[e], lay->gy[g] - lay->gy[e]) < 50;
            seed = seed * 1103515245u + 12345u;
            const double k[6] = {-crowd, crowd, lay->gx[g], -lay->gx[g], lay->gy[g], -lay->gy[g]};
            key[g] = attempt < 6 ? k[attempt] : (double)(seed >> 8);
            order[g] = g;
        }
        for (int a = 1; a < n; a++) /* stable: ties keep the groups' order */
            for (int b = a; b > 0 && key[order[b - 1]] > key[order[b]]; b--) {
                const int t = order[b];
                order[b] = order[b - 1];
                order[b - 1] = t;
            }
        if (pass(lay, w, h, order, 1) == 0)
            return;
    }
    for (int g = 0; g < n; g++)
        order[g] = g;
    pass(lay, w, h, order, 0);
}

/* Groups the points whose dots overlap (the same figures, or nearly: a
 * leader could not tell them apart), transitively: each group is labelled by
 * one block, a line per point in the points' order. Sets group, ngroups and
 * each group's centre and radius (its dots' reach from the centre). */
void rs_chart_group(rs_chart_layout *lay)
{
    const int n = lay->n;
    for (int i = 0; i < n; i++)
        lay->group[i] = -1;
    lay->ngroups = 0;
    for (int i = 0; i < n; i++) {
        if (lay->group[i] >= 0)
            continue;
        const int g = lay->ngroups++;
        lay->group[i] = g;
        for (int grew = 1; grew;) { /* add every dot overlapping one of g's */
            grew = 0;
            for (int j = 0; j < n; j++)
                for (int k = 0; lay->group[j] < 0 && k < n; k++)
                    if (lay->group[k] == g &&
                        rs_chart_overlap(dot_box(lay->px[j], lay->py[j]), dot_box(lay->px[k], lay->py[k]))) {
                        lay->group[j] = g;
                        grew = 1;
                    }
        }
        double sx = 0, sy = 0;
        int m = 0;
        for (int j = 0; j < n; j++)
            if (lay->group[j] == g) {
                sx += lay->px[j];
                sy += lay->py[j];
                m++;
            }
        lay->gx[g] = sx / m;
        lay->gy[g] = sy / m;
        lay->gr[g] = 0;
        for (int j = 0; j < n; j++)
            if (lay->group[j] == g)
                lay->gr[g] = fmax(lay->gr[g], hypot(lay->px[j] - lay->gx[g], lay->py[j] - lay->gy[g]) + RS_CHART_DOT);
    }
}
