/*
 * schematic_internal.h — draw: private to the schematic panel; the record of
 * one frame of the figure and what its files share.
 *
 * The panel is drawn by panel_schematic.c in layers, each from its own file:
 * the fit of the figure to the panel (schematic_fit.c), the objects and what
 * they hide (schematic_objects.c), the virtual screen (schematic_screen.c),
 * the lecture's vectors and the current ray (schematic_vectors.c), the
 * secondary rays (schematic_secondary.c), the hierarchy's boxes
 * (schematic_boxes.c), with the primitives of schematic_shapes.c, which cut
 * every shape to a box around the panel (schematic_clip.c); what is drawn
 * is recorded as small boxes of ink (schematic_ink.c), and every label is
 * asked for as it comes and placed at the end against them, in rounds,
 * with the legend under the figure (schematic_labels.c).
 */
#ifndef RS_DRAW_SCHEMATIC_INTERNAL_H
#define RS_DRAW_SCHEMATIC_INTERNAL_H

#include "draw/layout.h"
#include "draw/layout_report.h"

/* Objects drawn (and able to hide what is behind them): those whose outlines
 * the snapshot records; the rest are left out. */
#define MAX_DRAWN RS_SNAP_OUTLINED

/* A panel point. */
typedef struct pt {
    double x, y;
} pt;

/* What ink is for the labels (schematic_ink.c). The labels are placed in
 * three rounds, so that each keeps still while the scan steps through a
 * pixel: the camera's and the objects' first (round 0), then those of the
 * current pixel's ray, V, DXTF and DYTF (round 1), then those of its hit,
 * X and the normal N (round 2), which change as the objects are tested.
 * An earlier round does not see the ink of a later one but the room kept
 * for it at this pixel, the same at every sub-step: the ray's whole line
 * (where X, its dot and the ray beyond the screen can be) and, for round 0,
 * DXTF and DYTF magnified. N, which can point anywhere, is drawn after
 * round 1 and stops short of the labels placed. */
enum {
    RS_INK_FIXED,    /* seen by every round */
    RS_INK_RAY,      /* V, DXTF, DYTF: seen by rounds 1 and 2 */
    RS_INK_HIT,      /* X, N, the ray past the screen: seen by round 2 */
    RS_INK_RES_LINE, /* room for the ray's line: seen by rounds 0 and 1, never drawn */
    RS_INK_RES_VEC,  /* room for DXTF and DYTF: seen by round 0, never drawn */
};

#define RS_SCH_INK_MAX 65536 /* boxes of ink one frame records; past it, labels see no more */
#define RS_SCH_GROUPS 1024   /* marks one frame records */

/* One box of ink, in panel units, of mark `group` (−1: of none). */
typedef struct rs_sch_box {
    double x0, y0, x1, y1;
    int group, kind;
} rs_sch_box;

#define RS_SCH_CELLS 32                    /* the ink's index: cells across and down the figure */
#define RS_SCH_ENTRIES (4 * RS_SCH_INK_MAX) /* its entries, a box in a cell each */

/* The ink of one frame: its boxes, its marks and the layout report's index
 * of each (−1: none); and the boxes by where they lie, so that a label's
 * place is tested against the boxes near it, not all of them (a frame has
 * thousands, and each label tries dozens of places). */
typedef struct rs_sch_inks {
    rs_sch_box box[RS_SCH_INK_MAX];
    int n;
    int open;               /* the mark being drawn, −1: none */
    int kind;               /* RS_INK_* of what is drawn now */
    int ngroups;
    int mark[RS_SCH_GROUPS];
    int indexed;            /* boxes [0, indexed) are in the cells; the frame sets 0 */
    int overflow;           /* 1: the entries ran out, every box is looked at */
    double gx, gy, gw, gh;  /* the cells' origin and size, panel units */
    int head[RS_SCH_CELLS * RS_SCH_CELLS]; /* each cell's first entry, −1: none */
    int next[RS_SCH_ENTRIES], of[RS_SCH_ENTRIES]; /* an entry's next in its cell, and its box */
    int nentries;
} rs_sch_inks;

/* What one frame of the schematic needs, worked out once. */
typedef struct rs_figure {
    const rs_view *v;
    const rs_snap *s; /* the position drawn; its scene is not NULL */
    const rs_theme *t;
    rs_theme emphasis; /* t with a lesson's highlighted roles made bolder (rs_theme_highlight) */
    rs_proj p;
    rs_rect in;    /* the figure: the panel's content above the legend's strip */
    rs_rect strip; /* the legend and the thinned grid's caption, below the figure */
    rs_sch_inks *ink; /* what is drawn so far (writable through a const figure) */
    rs_rect guard; /* in widened by its larger side all round: what is drawn is cut to it (schematic_clip.c) */
    double em;     /* label size */
    double body;   /* the body text's size (rs_text_body): no label or legend is set smaller */
    double lw;     /* base line width */
    double extent; /* radius of the fitted figure, scene units */
    dvec3 centre;  /* its centre */
    int have_pixel; /* 1 when a pixel is current: its ray by the lecture's formula, */
    dvec3 Vpix;     /* VV0 + (x + ½)·DXTF + (y + ½)·DYTF, the same at every sub-step */
    int ndrawn;                /* objects drawn: the scene's first MAX_DRAWN */
    dvec3 anchor[MAX_DRAWN];   /* where each one's number goes (its outline's anchor), */
    int anchored[MAX_DRAWN];   /* if it has one (a plane has not) */
    int mark[MAX_DRAWN];       /* each one's outline in the layout report (−1: none) */
    int nball;                 /* the solid balls of the outlines, which hide what lies behind them */
    struct ball {
        dvec3 c;
        double r;
    } ball[MAX_DRAWN];
    int kx, ky;                /* the screen's grid drawn every kx × ky cells (schematic_screen.c) */
    double k;                  /* the one factor DXTF and DYTF are drawn magnified by */
    /* the camera's marks, for their labels (−1: none) */
    int mark_VV, mark_VV0, mark_VV1, mark_UP;
    /* While the camera is built, what it has not built yet is drawn as a
     * ghost: onto `ghost`, a context whose paint is thrown away and which
     * has no layout report, so that its ink and its labels' places are
     * kept and nothing shows; every label of the camera then keeps its
     * place from one step of the construction to the next. */
    cairo_t *ghost;
    int ghosting;  /* 1 while a ghost is drawn: its labels are placed, not drawn */
    int nlab;      /* labels asked for so far, placed together at the end */
    struct lab {
        pt q, from;      /* the point named, and the point the label is pushed away from */
        pt seek;         /* where its places are looked for: q, or a point near it (rs_sch_seek) */
        rs_role role;
        char markup[96];
        int prio;        /* higher is placed first, and dropped last */
        double size;     /* times em */
        int tag;         /* 1: an object's number, on a plain box */
        int round;       /* 0, 1 or 2: the round it is placed in (RS_INK_* above) */
        int mark;        /* the mark it names (rs_sch_end's), −1: none */
        int ghost;       /* 1: a ghost's, placed but not drawn */
    } lab[RS_SCHEMATIC_MAX_LABELS];
    rs_label_box placed[RS_SCHEMATIC_MAX_LABELS]; /* the labels placed so far */
    int placed_ghost[RS_SCHEMATIC_MAX_LABELS];    /* 1 where placed[i] is a ghost's */
    int np;
    struct normal {                 /* N at the hit, drawn after round 1 (rs_sch_draw_normal) */
        int have, hidden;
        pt from, to;
    } normal;
} rs_figure;

/* The panel point of scene point q. */
static inline pt panel_point(const rs_figure *f, dvec3 q)
{
    pt r;
    rs_proj_point(&f->p, q, &r.x, &r.y);
    return r;
}

/* ---- ink (schematic_ink.c) ------------------------------------------------------- */

/* A mark is drawn as the layout report records one (layout_report.h):
 * begun, each path given before it is stroked or filled, ended; rs_sch_end
 * returns the mark's number in this frame (−1: none), which labels name. */
void rs_sch_begin(cairo_t *cr, const rs_figure *f, rs_mark_kind kind);
void rs_sch_ink(cairo_t *cr, const rs_figure *f, int fill);
int rs_sch_end(cairo_t *cr, const rs_figure *f);

/* Records the current path as room kept for the ray (kind RS_INK_RES_*)
 * and clears it: nothing is drawn. */
void rs_sch_reserve(cairo_t *cr, const rs_figure *f, int fill, int kind);

/* The layout report's index of mark `group`, −1: none. */
int rs_sch_mark_of(const rs_figure *f, int group);

/* 1 if the box x0..x1 × y0..y1 meets ink of a mark other than `own`, as a
 * label of round `round` sees it. */
int rs_sch_ink_hits(const rs_figure *f, double x0, double y0, double x1, double y1, int own, int round);

/* ---- the fit (schematic_fit.c) ------------------------------------------------------ */

/* Sets f->centre and f->extent: the centre and radius, in scene space, of
 * the points the view is fitted to (the plane's patch and the lengths of UP
 * and the normal are sized from them). */
void rs_sch_measure(rs_figure *f);

/* The view of v fitted to panel, from snapshot s (rs_schematic_proj). */
int rs_sch_proj(const rs_view *v, const rs_snap *s, rs_rect panel, rs_proj *p);

/* The text size of the legend and the caption under the figure, for labels
 * of size em and body text of size body: 0.85 em, never under the body. */
static inline double rs_sch_legend_px(double em, double body) { return em * 0.85 > body ? em * 0.85 : body; }

/* The figure's part of content, the panel's content, for labels of size
 * em and body text of size body: all of it but a strip at the bottom for the
 * legend and the caption (in *strip). */
rs_rect rs_sch_area(rs_rect content, double em, double body, rs_rect *strip);

/* The factor DXTF and DYTF are drawn magnified by: one for both, from the
 * scene alone (1, 2, 5, 10, 20, ...), so that they are drawn a sixth of the
 * virtual screen's larger side long, whatever the window's size. */
double rs_sch_magnify(const rs_snap_camera *c);

/* ---- the guard box (schematic_clip.c) ---------------------------------------------- */

#define RS_SCH_POLY_MAX 64 /* vertices of a polygon rs_sch_polygon takes */

/* What rs_sch_disc made of a disc. */
enum {
    RS_SCH_DISC_NONE,   /* nothing: it misses the guard box, or is not a number */
    RS_SCH_DISC_WHOLE,  /* its whole circle, as cairo_arc draws it */
    RS_SCH_DISC_ARC,    /* a circle far larger than the box: its arc across it, closed inside */
    RS_SCH_DISC_COVERS, /* the guard box, which it covers */
};

int rs_sch_in_guard(const rs_figure *f, pt p);                                   /* 1 if p lies in the guard box */
int rs_sch_clip_segment(const rs_figure *f, pt *a, pt *b);                       /* cuts a–b to the box; 0: nothing left */
void rs_sch_segment(cairo_t *cr, const rs_figure *f, pt a, pt b);                /* the path of a–b, cut to the box */
void rs_sch_polygon(cairo_t *cr, const rs_figure *f, const pt *q, int n);        /* a closed path, cut to the box */
int rs_sch_disc(cairo_t *cr, const rs_figure *f, pt c, double r);                /* a disc's path in the box: RS_SCH_DISC_* */

/* ---- primitives (schematic_shapes.c) ------------------------------------------------ */

/* The primitives a layout report records as marks of their own return the
 * mark's index (−1: no report, or nothing shows); rs_sch_dot is a part of a
 * mark its caller begins and ends (layout_report.h). */
int rs_sch_arrow(cairo_t *cr, const rs_figure *f, pt a, pt b, double head);      /* a to b, arrowhead at b */
void rs_sch_dot(cairo_t *cr, const rs_figure *f, pt q, double r);                /* a filled disc */
int rs_sch_point(cairo_t *cr, const rs_figure *f, pt q, double r);               /* a dot as a point mark */
void rs_sch_line3(cairo_t *cr, const rs_figure *f, dvec3 a, dvec3 b);            /* the path of a segment */
void rs_sch_circle3(cairo_t *cr, const rs_figure *f, dvec3 ctr, dvec3 nrm, double rad); /* a 3D circle's path */
void rs_sch_poly3(cairo_t *cr, const rs_figure *f, const dvec3 *q, int n);       /* a closed polygon's path */
void rs_sch_set_rgb(cairo_t *cr, dcolor c, double alpha);                        /* a scene colour as the source */

/* ---- labels (schematic_labels.c) ---------------------------------------------------- */

/* Asks for a label naming panel point q, on the side away from `from`. */
void rs_sch_label(rs_figure *f, pt q, pt from, rs_role role, const char *markup);

/* The label asked for last is looked for around panel point at rather than
 * around its point, pushed away from `from`, and joined to its point by a
 * leader: for a point on the virtual screen or in a disc, a place just
 * outside it that moves little from pixel to pixel. */
void rs_sch_seek(rs_figure *f, pt at, pt from);

/* The label asked for last names mark (rs_sch_end's, −1: none). */
void rs_sch_names(rs_figure *f, int mark);

/* The label asked for last is placed in round `round` (1: the ray's, 2:
 * its hit's; labels are asked for in round 0). */
void rs_sch_round(rs_figure *f, int round);

/* The legend under the figure: the lecture's words for its symbols, once. */
void rs_sch_draw_legend(cairo_t *cr, rs_figure *f);

/* Places and draws the labels of round `round`, after those placed before
 * (f->placed). */
void rs_sch_place_labels(cairo_t *cr, rs_figure *f, int round);

/* ---- objects (schematic_objects.c) -------------------------------------------------- */

/* Reads each object's outline once for its anchor and its balls. */
void rs_sch_survey_objects(rs_figure *f);

/* Draws the objects behind the virtual screen (behind = 1) or before it. */
void rs_sch_draw_objects(cairo_t *cr, rs_figure *f, int behind);

/* Asks for each object's number, above its anchor. */
void rs_sch_label_objects(rs_figure *f);

/* 1 if scene point q is hidden from the viewer by a ball of an outline. */
int rs_sch_hidden(const rs_figure *f, dvec3 q);

/* The path a to b stroked solid where seen, dashed where a ball hides it. */
void rs_sch_seen_segment(cairo_t *cr, const rs_figure *f, dvec3 a, dvec3 b);

/* ---- the virtual screen (schematic_screen.c) ---------------------------------------- */

/* The screen's cells, the picture so far on them, the current row and pixel
 * (cx, cy); the caption of a thinned grid goes under the figure. */
void rs_sch_draw_screen(cairo_t *cr, rs_figure *f, int cx, int cy);

/* ---- the lecture's vectors (schematic_vectors.c) ------------------------------------ */

/* What draws the camera's part built at step `step` (step.h): cr once the
 * camera has built it, else the ghost context (f->ghosting set to say so). */
cairo_t *rs_sch_pen(cairo_t *cr, rs_figure *f, int step);

/* VV, VV1, VV0 and UP from Po. */
void rs_sch_draw_camera(cairo_t *cr, rs_figure *f);

/* While the camera is built: DXTV, DYTV, DXTF and DYTF at their places as
 * each is made (nothing once the scan is under way). */
void rs_sch_draw_construction(cairo_t *cr, rs_figure *f);

/* The current ray V of progress pr, its hit X, DXTF and DYTF; the normal at
 * X is kept in f->normal. */
void rs_sch_draw_ray(cairo_t *cr, rs_figure *f, rs_progress pr);

/* The normal N kept by rs_sch_draw_ray, stopped short of the labels placed
 * so far, and its label. */
void rs_sch_draw_normal(cairo_t *cr, rs_figure *f);

/* The room the first round of labels keeps for the ray of pixel (x, y):
 * its line from Po through the pixel's centre on the screen (and the ray
 * drawn, if another), and DXTF and DYTF magnified from the pixel's centre. */
void rs_sch_reserve_ray(cairo_t *cr, rs_figure *f, int x, int y);

/* A student's own V at this pixel, beside the ray, when v->student has one
 * (schematic_student.c). */
void rs_sch_draw_student(cairo_t *cr, rs_figure *f, rs_progress pr);

/* The dots of Po and Pa, and the names of the camera's points and vectors. */
void rs_sch_name_camera(cairo_t *cr, rs_figure *f);

/* ---- effects and the hierarchy (schematic_secondary.c, schematic_boxes.c) ----------- */

/* The lights and the current sample's secondary rays. */
void rs_sch_draw_secondary(cairo_t *cr, rs_figure *f);

/* The hierarchy's boxes that the current ray enters. */
void rs_sch_draw_boxes(cairo_t *cr, rs_figure *f, const rs_view *v);

/* Why this colour (v->show_tree): the pixel's whole ray tree in its kinds'
 * colours over the rest, dimmed (schematic_tree.c). */
void rs_sch_draw_tree(cairo_t *cr, rs_figure *f);

#endif
