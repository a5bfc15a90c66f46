/*
 * schematic_ink.c — draw: what the schematic has drawn, as small boxes that
 * its labels keep off and that the layout report lists as its marks' parts.
 *
 * Every path the figure strokes or fills as part of a mark is flattened and
 * recorded as axis-aligned boxes a few pixels long: a stroke as a chain of
 * boxes along each of its segments, its width included; a fill as bands a
 * few pixels high across it. A diagonal arrow is then a staircase of small
 * boxes rather than the rectangle it crosses, so a label can sit in the
 * angle between two vectors. The same boxes go to the layout report
 * (rs_layout_report_part), so that what the labels avoided and what the
 * checker tests are one thing.
 */
#include <math.h>

#include "draw/layout_report.h"
#include "draw/schematic_internal.h"

/* Longest piece of a segment, and height of a band, in panel units: small
 * enough that a piece's box holds little that is not ink. */
#define PIECE 4.0
#define BAND 3.0

static void add(const rs_figure *f, double x0, double y0, double x1, double y1, int group, int kind)
{
    rs_sch_inks *k = f->ink;
    const rs_rect r = f->in;
    x0 = fmax(x0, r.x), y0 = fmax(y0, r.y), x1 = fmin(x1, r.x + r.w), y1 = fmin(y1, r.y + r.h);
    if (!(x1 > x0 && y1 > y0) || k->n >= RS_SCH_INK_MAX)
        return; /* outside the figure, which the labels never leave */
    k->box[k->n++] = (rs_sch_box){x0, y0, x1, y1, group, kind};
}

/* A segment p–q of half width hw as a chain of boxes. */
static void segment(const rs_figure *f, double px, double py, double qx, double qy, double hw, int group,
                    int kind)
{
    const double len = hypot(qx - px, qy - py);
    if (!isfinite(len))
        return;
    const int n = (int)fmin(4096, ceil(len / PIECE));
    for (int i = 0; i < (n > 0 ? n : 1); i++) {
        const double t0 = n > 0 ? (double)i / n : 0, t1 = n > 0 ? (double)(i + 1) / n : 0;
        const double ax = px + (qx - px) * t0, ay = py + (qy - py) * t0;
        const double bx = px + (qx - px) * t1, by = py + (qy - py) * t1;
        add(f, fmin(ax, bx) - hw, fmin(ay, by) - hw, fmax(ax, bx) + hw, fmax(ay, by) + hw, group, kind);
    }
}

/* The polygon's edges e (pairs of points, n of them) as bands: in each band
 * of height BAND, the span of what the edges cross in it (for a path of
 * several pieces the span covers the gaps between them). */
static void bands(const rs_figure *f, const double *e, int n, int group, int kind)
{
    double y0 = INFINITY, y1 = -INFINITY;
    for (int i = 0; i < n; i++) {
        y0 = fmin(y0, fmin(e[4 * i + 1], e[4 * i + 3]));
        y1 = fmax(y1, fmax(e[4 * i + 1], e[4 * i + 3]));
    }
    y0 = fmax(y0, f->in.y);
    y1 = fmin(y1, f->in.y + f->in.h);
    for (double y = y0; y < y1; y += BAND) {
        const double b0 = y, b1 = fmin(y + BAND, y1);
        double lo = INFINITY, hi = -INFINITY;
        for (int i = 0; i < n; i++) {
            double ax = e[4 * i], ay = e[4 * i + 1], bx = e[4 * i + 2], by = e[4 * i + 3];
            if (ay > by) {
                double t = ax;
                ax = bx, bx = t, t = ay, ay = by, by = t;
            }
            if (by < b0 || ay > b1)
                continue;
            /* the part of the edge within the band */
            const double dy = by - ay;
            const double ta = dy > 0 ? fmax(0, (b0 - ay) / dy) : 0, tb = dy > 0 ? fmin(1, (b1 - ay) / dy) : 1;
            const double xa = ax + (bx - ax) * ta, xb = ax + (bx - ax) * tb;
            lo = fmin(lo, fmin(xa, xb));
            hi = fmax(hi, fmax(xa, xb));
        }
        if (hi >= lo)
            add(f, lo, b0, fmax(hi, lo + 0.5), b1, group, kind);
    }
}

static void record(cairo_t *cr, const rs_figure *f, int fill, int group, int kind)
{
    cairo_path_t *p = cairo_copy_path_flat(cr);
    if (!p)
        return;
    if (p->status == CAIRO_STATUS_SUCCESS) {
        enum { EDGES = 4096 };
        static double e[4 * EDGES];
        int ne = 0;
        const double hw = fill ? 0 : cairo_get_line_width(cr) / 2;
        double sx = 0, sy = 0, cx = 0, cy = 0;
        int have = 0;
        for (int i = 0; i < p->num_data; i += p->data[i].header.length) {
            const cairo_path_data_t *d = &p->data[i];
            double nx = cx, ny = cy;
            switch (d->header.type) {
            case CAIRO_PATH_MOVE_TO:
                sx = cx = d[1].point.x, sy = cy = d[1].point.y;
                have = 1;
                if (!fill)
                    segment(f, cx, cy, cx, cy, hw, group, kind); /* a dot's cap */
                continue;
            case CAIRO_PATH_LINE_TO: nx = d[1].point.x, ny = d[1].point.y; break;
            case CAIRO_PATH_CLOSE_PATH: nx = sx, ny = sy; break;
            default: continue; /* no curves in a flattened path */
            }
            if (!have)
                continue;
            if (fill) {
                if (ne < EDGES) {
                    e[4 * ne] = cx, e[4 * ne + 1] = cy, e[4 * ne + 2] = nx, e[4 * ne + 3] = ny;
                    ne++;
                }
            } else {
                segment(f, cx, cy, nx, ny, hw, group, kind);
            }
            cx = nx, cy = ny;
        }
        if (fill && ne > 0)
            bands(f, e, ne, group, kind);
    }
    cairo_path_destroy(p);
}

void rs_sch_begin(cairo_t *cr, const rs_figure *f, rs_mark_kind kind)
{
    rs_sch_inks *k = f->ink;
    rs_layout_report_begin(cr, kind);
    k->open = k->ngroups < RS_SCH_GROUPS ? k->ngroups++ : -1;
    if (k->open >= 0)
        k->mark[k->open] = -1;
}

void rs_sch_ink(cairo_t *cr, const rs_figure *f, int fill)
{
    rs_layout_report_path(cr, fill);
    record(cr, f, fill, f->ink->open, f->ink->kind);
}

void rs_sch_reserve(cairo_t *cr, const rs_figure *f, int fill, int kind)
{
    record(cr, f, fill, -1, kind);
    cairo_new_path(cr);
}

int rs_sch_end(cairo_t *cr, const rs_figure *f)
{
    rs_sch_inks *k = f->ink;
    const int g = k->open, m = rs_layout_report_end(cr);
    k->open = -1;
    if (g < 0)
        return -1;
    k->mark[g] = m;
    rs_layout_report_parted(cr, m);
    if (m >= 0)
        for (int i = 0; i < k->n; i++)
            if (k->box[i].group == g)
                rs_layout_report_part(cr, m, k->box[i].x0, k->box[i].y0, k->box[i].x1, k->box[i].y1);
    return g;
}

int rs_sch_mark_of(const rs_figure *f, int group)
{
    return group >= 0 && group < f->ink->ngroups ? f->ink->mark[group] : -1;
}

/* The cells from a to b along an axis of cells of size d from o, clamped
 * to the grid: monotone, so two boxes that overlap share a cell. */
static void cells(double a, double b, double o, double d, int *c0, int *c1)
{
    const double lo = floor((a - o) / d), hi = floor((b - o) / d);
    *c0 = lo < 0 ? 0 : lo > RS_SCH_CELLS - 1 ? RS_SCH_CELLS - 1 : (int)lo;
    *c1 = hi < 0 ? 0 : hi > RS_SCH_CELLS - 1 ? RS_SCH_CELLS - 1 : (int)hi;
}

/* Puts the boxes recorded since the last call into the cells they reach. */
static void index_boxes(const rs_figure *f)
{
    rs_sch_inks *k = f->ink;
    if (k->indexed == 0) {
        k->gx = f->in.x, k->gy = f->in.y;
        k->gw = fmax(f->in.w, 1) / RS_SCH_CELLS, k->gh = fmax(f->in.h, 1) / RS_SCH_CELLS;
        for (int i = 0; i < RS_SCH_CELLS * RS_SCH_CELLS; i++)
            k->head[i] = -1;
        k->nentries = 0;
        k->overflow = 0;
    }
    for (; k->indexed < k->n && !k->overflow; k->indexed++) {
        const rs_sch_box *b = &k->box[k->indexed];
        int x0, x1, y0, y1;
        cells(b->x0, b->x1, k->gx, k->gw, &x0, &x1);
        cells(b->y0, b->y1, k->gy, k->gh, &y0, &y1);
        if (k->nentries + (x1 - x0 + 1) * (y1 - y0 + 1) > RS_SCH_ENTRIES) {
            k->overflow = 1;
            break;
        }
        for (int cy = y0; cy <= y1; cy++)
            for (int cx = x0; cx <= x1; cx++) {
                const int c = cy * RS_SCH_CELLS + cx, e = k->nentries++;
                k->of[e] = k->indexed;
                k->next[e] = k->head[c];
                k->head[c] = e;
            }
    }
}

/* 1 if box b is ink that round `round` sees (schematic_internal.h), of a
 * mark other than own, and meets x0..x1 × y0..y1. */
static int hit(const rs_sch_box *b, double x0, double y0, double x1, double y1, int own, int round)
{
    static const unsigned seen_by[] = {
        [RS_INK_FIXED] = 7, [RS_INK_RAY] = 6, [RS_INK_HIT] = 4, [RS_INK_RES_LINE] = 3, [RS_INK_RES_VEC] = 1,
    };
    if ((b->group == own && own >= 0) || !(seen_by[b->kind] & (1u << round)))
        return 0;
    return b->x0 < x1 && x0 < b->x1 && b->y0 < y1 && y0 < b->y1;
}

int rs_sch_ink_hits(const rs_figure *f, double x0, double y0, double x1, double y1, int own, int round)
{
    const rs_sch_inks *k = f->ink;
    index_boxes(f);
    if (k->overflow || !(isfinite(x0) && isfinite(x1) && isfinite(y0) && isfinite(y1))) {
        for (int i = 0; i < k->n; i++)
            if (hit(&k->box[i], x0, y0, x1, y1, own, round))
                return 1;
        return 0;
    }
    int cx0, cx1, cy0, cy1;
    cells(x0, x1, k->gx, k->gw, &cx0, &cx1);
    cells(y0, y1, k->gy, k->gh, &cy0, &cy1);
    for (int cy = cy0; cy <= cy1; cy++)
        for (int cx = cx0; cx <= cx1; cx++)
            for (int e = k->head[cy * RS_SCH_CELLS + cx]; e >= 0; e = k->next[e])
                if (hit(&k->box[k->of[e]], x0, y0, x1, y1, own, round))
                    return 1;
    return 0;
}
