/*
 * panel_schematic.c — draw: the lecture's missing figure, in 3D.
 *
 * Layer: draw (cairo + pango). Depends on layout.h, project.h, text.h, theme.h,
 * core/accel.h (the hierarchy's boxes).
 *
 * The observer Po, the target Pa, UP, the view vector VV, the virtual screen
 * as Tx × Ty cells (with the picture so far painted on it), VV1 and VV0,
 * DXTF and DYTF at the current pixel, the current ray V and where it hits,
 * and the objects, seen through an orthographic orbit camera fitted to the
 * figure. Each object is drawn as its kind outlines it (the outline of its
 * row of rs_kinds: edges, rings, faces, a ball, a plane), so a new kind needs
 * nothing here. Vectors too short to see (DXTF is one pixel of the virtual screen)
 * are drawn longer and say by how much, so the labels stay honest.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/accel.h"
#include "draw/layout.h"
#include "draw/project.h"
#include "draw/text.h"

#define MAX_FIT 256 /* points gathered to fit the view (8 per object); objects past this are still drawn */
#define MAX_DRAWN 256 /* objects drawn (and able to hide what is behind them); the rest are left out */

/* A panel point. */
typedef struct pt {
    double x, y;
} pt;

/* What one frame of the schematic needs, worked out once. */
typedef struct fig {
    const rs_view *v;
    const rs_stepper *st;
    const rs_camera *c;
    const rs_theme *t;
    rs_theme emphasis; /* t with a lesson's highlighted roles made bolder (rs_theme_highlight) */
    rs_proj p;
    rs_rect in;
    double em;     /* label size */
    double lw;     /* base line width */
    double extent; /* radius of the fitted figure, scene units */
    vec3 centre;   /* its centre */
    int have_x;    /* 1 when the current ray has a hit, at xhit */
    vec3 xhit;
    int ndrawn;                /* objects drawn: the scene's first MAX_DRAWN */
    vec3 anchor[MAX_DRAWN];    /* where each one's number goes (its outline's anchor), */
    int anchored[MAX_DRAWN];   /* if it has one (a plane has not) */
    int nball;                 /* the solid balls of the outlines, which hide what lies behind them */
    struct ball {
        vec3 c;
        real r;
    } ball[MAX_DRAWN];
    int nlab;      /* labels asked for so far, placed together at the end */
    struct lab {
        pt q, from;      /* the point named, and the point the label is pushed away from */
        rs_role role;
        char markup[96];
        int prio;        /* higher is placed first, and dropped last */
        double size;     /* times em */
        int tag;         /* 1: an object's number, on a plain box */
    } lab[RS_SCHEMATIC_MAX_LABELS];
} fig;

static pt at(const fig *f, vec3 q)
{
    pt r;
    rs_proj_point(&f->p, q, &r.x, &r.y);
    return r;
}

/* ---- the points that decide the fit ------------------------------------------------ */

static void add_pt(vec3 *pts, int *n, vec3 q)
{
    if (*n < MAX_FIT && v3_isfinite(q))
        pts[(*n)++] = q;
}

/* The corners of the virtual screen, in scene space: Po + VV0 and the three
 * others, Tx·DXTF and Ty·DYTF away. */
static void screen_corners(const rs_camera *c, vec3 q[4])
{
    vec3 o = v3_add(c->d.Po, c->VV0);
    vec3 X = v3_scale(c->DXTF, (real)c->d.Tx), Y = v3_scale(c->DYTF, (real)c->d.Ty);
    q[0] = o;
    q[1] = v3_add(o, X);
    q[2] = v3_add(v3_add(o, X), Y);
    q[3] = v3_add(o, Y);
}

/* Points of object o's extent: the corners of the box its kind says holds
 * it (the kind table's bounds). Planes are infinite and add nothing; their
 * patch is sized from the rest of the figure. */
static void object_points(const rs_object *o, vec3 *pts, int *n)
{
    rs_bounds b;
    if (!rs_kinds[o->kind] || !rs_kinds[o->kind]->bounds || !rs_kinds[o->kind]->bounds(o, &b))
        return;
    for (int i = 0; i < 8; i++)
        add_pt(pts, n, v3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z));
}

static int gather(const rs_stepper *st, vec3 *pts)
{
    const rs_camera *c = &st->cam;
    int n = 0;
    vec3 q[4];
    screen_corners(c, q);
    add_pt(pts, &n, c->d.Po);
    add_pt(pts, &n, c->d.Pa);
    for (int i = 0; i < 4; i++)
        add_pt(pts, &n, q[i]);
    for (int k = 0; k < st->scene->nobjects; k++)
        object_points(&st->scene->objects[k], pts, &n);
    if (rs_effects_lit(&st->scene->effects))
        for (int j = 0; j < st->scene->nlights; j++)
            add_pt(pts, &n, st->scene->lights[j].position);
    return n;
}

int rs_schematic_proj(const rs_view *v, rs_rect panel, rs_proj *p)
{
    if (!v->st)
        return 0;
    vec3 pts[MAX_FIT];
    int n = gather(v->st, pts);
    rs_proj_orient(p, v->st->cam.VV, v->st->cam.d.UP, v->yaw, v->pitch);
    rs_proj_fit(p, pts, n, rs_panel_content(panel, v), 0.09, v->distance > 0 ? v->distance : 1);
    return 1;
}

/* ---- drawing primitives -------------------------------------------------------------- */

/* A line from a to b with an arrowhead at b (size in panel units). */
static void arrow(cairo_t *cr, pt a, pt b, double head)
{
    double dx = b.x - a.x, dy = b.y - a.y, len = hypot(dx, dy);
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
    cairo_stroke(cr);
    if (len < 1e-9)
        return;
    head = fmin(head, len * 0.6);
    double ux = dx / len, uy = dy / len;
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_move_to(cr, b.x, b.y);
    cairo_line_to(cr, b.x - head * ux + head * 0.45 * uy, b.y - head * uy - head * 0.45 * ux);
    cairo_line_to(cr, b.x - head * ux - head * 0.45 * uy, b.y - head * uy + head * 0.45 * ux);
    cairo_close_path(cr);
    cairo_fill(cr);
    cairo_restore(cr);
}

/* Asks for a label naming panel point q, preferably on the side away from
 * `from` (so it does not sit on the line it names), with priority prio;
 * labels are placed together once everything is drawn (place_labels). */
static void label(cairo_t *cr, fig *f, pt q, pt from, rs_role role, const char *markup)
{
    (void)cr;
    static const struct { const char *name; int prio; } prios[] = {
        {"<b>Po</b>", 12}, {"<b>V</b>", 11}, {"<b>X</b>", 10}, {"<b>X</b>?", 10}, {"<b>Pa</b>", 9},
        {"<b>VV</b>", 8}, {"<b>N" "\xE2\x83\x97" "</b>", 7}, {"<b>DXTF", 6}, {"<b>DYTF", 6},
        {"<b>UP</b>", 5}, {"<b>VV0</b>", 4}, {"<b>VV1</b>", 4},
    };
    if (f->nlab >= RS_SCHEMATIC_MAX_LABELS)
        return;
    struct lab *l = &f->lab[f->nlab++];
    l->q = q;
    l->from = from;
    l->role = role;
    l->size = 1;
    l->tag = 0;
    l->prio = 1;
    for (size_t i = 0; i < sizeof prios / sizeof prios[0]; i++)
        if (strncmp(markup, prios[i].name, strlen(prios[i].name)) == 0)
            l->prio = prios[i].prio;
    snprintf(l->markup, sizeof l->markup, "%s", markup);
}

/* A legend beside a symbol: the lecture's name for what it shows, "Vetor de
 * Visão (VV)", a little smaller. It is placed after every symbol (priority 3),
 * so that in a crowded view a legend gives way and the symbols stay. */
static void legend(cairo_t *cr, fig *f, pt q, pt from, rs_role role, const char *text,
                   const char *names)
{
    char m[96];
    snprintf(m, sizeof m, "%s (<b>%s</b>)", text, names);
    const int n = f->nlab;
    label(cr, f, q, from, role, m);
    if (f->nlab > n) {
        f->lab[n].prio = 3;
        f->lab[n].size = 0.85;
    }
}

/* 1 if boxes a and b (x, y, w, h) overlap. */
static int overlap(const rs_label_box *a, const rs_label_box *b)
{
    return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

/* Places the labels asked for: the most important first, each at the first
 * of 16 candidate places around its point (two rings of eight directions,
 * starting with the one away from `from`) where its box lies inside the
 * panel and meets no label placed before; a label placed on the outer ring
 * gets a leader line to its point; a label with no free place is dropped,
 * so the least important go first. Draws them, and returns the boxes in out
 * (up to max) for tests. */
static int place_labels(cairo_t *cr, fig *f, rs_label_box *out, int max)
{
    int order[RS_SCHEMATIC_MAX_LABELS];
    for (int i = 0; i < f->nlab; i++)
        order[i] = i;
    for (int i = 1; i < f->nlab; i++) /* by priority, stable */
        for (int j = i; j > 0 && f->lab[order[j]].prio > f->lab[order[j - 1]].prio; j--) {
            int tmp = order[j];
            order[j] = order[j - 1];
            order[j - 1] = tmp;
        }
    rs_label_box placed[RS_SCHEMATIC_MAX_LABELS];
    int np = 0;
    const double pad = f->em * 0.2;
    for (int oi = 0; oi < f->nlab; oi++) {
        struct lab *l = &f->lab[order[oi]];
        const double px = f->em * l->size;
        double w, h;
        rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, l->markup, 1), &w, &h);
        w += 2 * pad;
        double dx = l->q.x - l->from.x, dy = l->q.y - l->from.y, len = hypot(dx, dy);
        if (len < 1e-6)
            dx = 1, dy = -1, len = sqrt(2);
        const double a0 = atan2(dy / len, dx / len);
        int done = 0;
        for (int ring = 0; ring < 3 && !done; ring++)
            for (int k = 0; k < 8 && !done; k++) {
                /* away from `from` first, then alternately either side of it */
                const int turn = (k + 1) / 2 * (k % 2 ? 1 : -1);
                const double a = a0 + turn * RS_DRAW_PI / 4;
                const double off = (l->tag ? f->em * 0.5 : f->em * 0.95) * (1 + ring * 1.1);
                /* the box's centre: far enough that its edge, not its centre, is `off` away */
                const double cx = l->q.x + cos(a) * (off + w * 0.5 * fabs(cos(a)) * (ring > 0));
                const double cy = l->q.y + sin(a) * (off + h * 0.5 * fabs(sin(a)) * (ring > 0));
                rs_label_box b = {cx - w / 2, cy - h / 2, w, h, "", l->prio};
                if (b.x < f->in.x || b.y < f->in.y || b.x + b.w > f->in.x + f->in.w ||
                    b.y + b.h > f->in.y + f->in.h)
                    continue;
                int free = 1;
                for (int j = 0; j < np && free; j++)
                    free = !overlap(&b, &placed[j]);
                if (!free)
                    continue;
                snprintf(b.text, sizeof b.text, "%s", l->markup);
                placed[np++] = b;
                done = 1;
                if (ring > 0) { /* a leader line from the point to the box */
                    rs_theme_rgba(cr, f->t->muted, 0.9);
                    cairo_set_line_width(cr, fmax(1, f->lw * 0.6));
                    cairo_set_dash(cr, NULL, 0, 0);
                    const double ex = fmax(b.x, fmin(l->q.x, b.x + b.w)), ey = fmax(b.y, fmin(l->q.y, b.y + b.h));
                    cairo_move_to(cr, l->q.x, l->q.y);
                    cairo_line_to(cr, ex, ey);
                    cairo_stroke(cr);
                }
                const uint32_t col = l->tag ? f->t->fg
                                   : f->t->role_labels && l->role != RS_ROLE_OBJECT ? f->t->role[l->role].rgb
                                                                                      : f->t->fg;
                rs_text_label(cr, RS_FONT_SANS, px, cx, cy, col, f->t->panel, l->tag ? 0.6 : 0.78, l->markup);
            }
    }
    for (int i = 0; i < np && i < max && out; i++)
        out[i] = placed[i];
    return np;
}

static void dot(cairo_t *cr, pt q, double r)
{
    cairo_new_sub_path(cr);
    cairo_arc(cr, q.x, q.y, r, 0, 2 * RS_DRAW_PI);
    cairo_fill(cr);
}

/* A circle in 3D (centre, unit normal, radius) as a polyline. */
static void circle3(cairo_t *cr, const fig *f, vec3 ctr, vec3 nrm, real rad)
{
    vec3 b;
    const vec3 a = rs_outline_across(nrm, &b);
    for (int i = 0; i <= 48; i++) {
        real th = (real)i / 48 * 2 * RS_PI;
        pt q = at(f, v3_add(ctr, v3_add(v3_scale(a, rad * r_cos(th)), v3_scale(b, rad * r_sin(th)))));
        if (i == 0)
            cairo_move_to(cr, q.x, q.y);
        else
            cairo_line_to(cr, q.x, q.y);
    }
}

static void line3(cairo_t *cr, const fig *f, vec3 a, vec3 b)
{
    pt p = at(f, a), q = at(f, b);
    cairo_move_to(cr, p.x, p.y);
    cairo_line_to(cr, q.x, q.y);
}

static void set_rgb(cairo_t *cr, rs_color c, double alpha)
{
    cairo_set_source_rgba(cr, (double)c.r, (double)c.g, (double)c.b, alpha);
}

/* ---- objects ------------------------------------------------------------------------- */

/* A finite patch of an infinite plane: a square around the point of the plane
 * nearest the figure's centre, as wide as the figure, with grid lines. */
static void draw_plane(cairo_t *cr, const fig *f, vec3 Q, vec3 N, rs_color color)
{
    vec3 C = v3_sub(f->centre, v3_scale(N, v3_dot(v3_sub(f->centre, Q), N)));
    vec3 a = v3_norm(v3_cross(N, r_fabs(N.x) < 0.9 ? v3(1, 0, 0) : v3(0, 0, 1)));
    vec3 b = v3_cross(N, a);
    real h = (real)f->extent * 0.8;
    /* a hit far out on the plane lies on the patch, not in the air beyond it */
    if (f->have_x && r_fabs(v3_dot(v3_sub(f->xhit, Q), N)) < (real)1e-6 * (real)(1 + f->extent)) {
        const vec3 d = v3_sub(f->xhit, C);
        const real far = rs_rmax(r_fabs(v3_dot(d, a)), r_fabs(v3_dot(d, b))) * (real)1.1;
        h = rs_rmin(rs_rmax(h, far), (real)f->extent * 6);
    }
    vec3 q[4] = {v3_add(C, v3_add(v3_scale(a, -h), v3_scale(b, -h))),
                 v3_add(C, v3_add(v3_scale(a, h), v3_scale(b, -h))),
                 v3_add(C, v3_add(v3_scale(a, h), v3_scale(b, h))),
                 v3_add(C, v3_add(v3_scale(a, -h), v3_scale(b, h)))};
    for (int i = 0; i < 4; i++) {
        pt p = at(f, q[i]);
        if (i == 0)
            cairo_move_to(cr, p.x, p.y);
        else
            cairo_line_to(cr, p.x, p.y);
    }
    cairo_close_path(cr);
    set_rgb(cr, color, 0.18);
    cairo_fill_preserve(cr);
    set_rgb(cr, color, 0.7);
    cairo_set_line_width(cr, f->lw);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_stroke(cr);
    set_rgb(cr, color, 0.3);
    cairo_set_line_width(cr, f->lw * 0.7);
    for (int i = 1; i < 8; i++) {
        real s = -h + 2 * h * (real)i / 8;
        line3(cr, f, v3_add(C, v3_add(v3_scale(a, s), v3_scale(b, -h))), v3_add(C, v3_add(v3_scale(a, s), v3_scale(b, h))));
        cairo_stroke(cr);
        line3(cr, f, v3_add(C, v3_add(v3_scale(a, -h), v3_scale(b, s))), v3_add(C, v3_add(v3_scale(a, h), v3_scale(b, s))));
        cairo_stroke(cr);
    }
}

/* A sphere is a circle in orthographic projection; the radial fill, lit from
 * the top left of the view, says it is round. */
static void draw_sphere(cairo_t *cr, const fig *f, vec3 centre, real radius, rs_color color)
{
    pt c = at(f, centre);
    double r = (double)radius * f->p.scale;
    cairo_pattern_t *g = cairo_pattern_create_radial(c.x - r * 0.35, c.y - r * 0.4, r * 0.1, c.x, c.y, r);
    cairo_pattern_add_color_stop_rgba(g, 0, fmin(1, color.r + 0.35), fmin(1, color.g + 0.35),
                                      fmin(1, color.b + 0.35), 0.85);
    cairo_pattern_add_color_stop_rgba(g, 1, color.r * 0.55, color.g * 0.55, color.b * 0.55, 0.75);
    cairo_new_sub_path(cr);
    cairo_arc(cr, c.x, c.y, r, 0, 2 * RS_DRAW_PI);
    cairo_set_source(cr, g);
    cairo_fill_preserve(cr);
    cairo_pattern_destroy(g);
    rs_theme_stroke_style(cr, f->t, RS_ROLE_OBJECT, f->lw);
    cairo_stroke(cr);
}

/* The pens an object's outline is drawn with (its kind's row of rs_kinds):
 * edges, rings and the outlines of flat faces gather into one path, stroked
 * in the object's colour once the outline is done; faces are filled lightly
 * as they come, a ball is shaded and the plane gets a patch at once. */
typedef struct pen {
    cairo_t *cr;
    const fig *f;
    const rs_object *o;
    int wire; /* 1 once the path holds something to stroke */
} pen;

static void pen_anchor(void *ctx, vec3 q) { (void)ctx, (void)q; }
static void pen_segment(void *ctx, vec3 a, vec3 b)
{
    pen *p = ctx;
    line3(p->cr, p->f, a, b);
    p->wire = 1;
}
static void pen_circle(void *ctx, vec3 c, vec3 n, real r)
{
    pen *p = ctx;
    circle3(p->cr, p->f, c, n, r);
    p->wire = 1;
}
static void pen_disc(void *ctx, vec3 c, vec3 n, real r)
{
    pen *p = ctx;
    circle3(p->cr, p->f, c, n, r);
    set_rgb(p->cr, p->o->color, 0.35);
    cairo_fill_preserve(p->cr);
    p->wire = 1;
}
static void pen_polygon(void *ctx, const vec3 *q, int n)
{
    pen *p = ctx;
    for (int i = 0; i < n; i++) {
        const pt a = at(p->f, q[i]);
        if (i == 0)
            cairo_move_to(p->cr, a.x, a.y);
        else
            cairo_line_to(p->cr, a.x, a.y);
    }
    cairo_close_path(p->cr);
    set_rgb(p->cr, p->o->color, 0.4);
    cairo_fill_preserve(p->cr);
    p->wire = 1;
}
static void pen_ball(void *ctx, vec3 c, real r)
{
    pen *p = ctx;
    draw_sphere(p->cr, p->f, c, r, p->o->color);
}
static void pen_plane(void *ctx, vec3 q, vec3 n)
{
    pen *p = ctx;
    draw_plane(p->cr, p->f, q, n, p->o->color);
}

/* Draws object o as its kind outlines it. */
static void draw_object(cairo_t *cr, const fig *f, const rs_object *o)
{
    if (!rs_kinds[o->kind] || !rs_kinds[o->kind]->outline)
        return;
    pen p = {cr, f, o, 0};
    const rs_outline out = {&p, pen_anchor, pen_segment, pen_circle, pen_disc, pen_polygon, pen_ball, pen_plane};
    rs_kinds[o->kind]->outline(o, &out);
    if (!p.wire)
        return;
    cairo_set_line_width(cr, f->lw * 1.4);
    cairo_set_dash(cr, NULL, 0, 0);
    set_rgb(cr, o->color, 1);
    cairo_stroke(cr);
}

/* The survey: each object's outline read once per frame for its anchor and
 * its balls, which the depth order, the numbers and hidden() use. */
typedef struct survey {
    fig *f;
    int k; /* the object being read */
} survey;

static void survey_anchor(void *ctx, vec3 q)
{
    survey *s = ctx;
    s->f->anchor[s->k] = q;
    s->f->anchored[s->k] = 1;
}
static void survey_ball(void *ctx, vec3 c, real r)
{
    survey *s = ctx;
    s->f->ball[s->f->nball].c = c;
    s->f->ball[s->f->nball].r = r;
    s->f->nball++;
}
static void no_segment(void *ctx, vec3 a, vec3 b) { (void)ctx, (void)a, (void)b; }
static void no_ring(void *ctx, vec3 c, vec3 n, real r) { (void)ctx, (void)c, (void)n, (void)r; }
static void no_polygon(void *ctx, const vec3 *q, int n) { (void)ctx, (void)q, (void)n; }
static void no_plane(void *ctx, vec3 q, vec3 n) { (void)ctx, (void)q, (void)n; }

static void survey_objects(fig *f)
{
    const rs_scene *sc = f->st->scene;
    f->ndrawn = sc->nobjects < MAX_DRAWN ? sc->nobjects : MAX_DRAWN;
    f->nball = 0;
    survey s = {f, 0};
    const rs_outline out = {&s, survey_anchor, no_segment, no_ring, no_ring, no_polygon, survey_ball, no_plane};
    for (s.k = 0; s.k < f->ndrawn; s.k++) {
        const rs_object *o = &sc->objects[s.k];
        f->anchored[s.k] = 0;
        if (rs_kinds[o->kind] && rs_kinds[o->kind]->outline && f->nball < MAX_DRAWN)
            rs_kinds[o->kind]->outline(o, &out);
    }
}

/* Draws the objects on one side of the virtual screen's depth (behind: 1
 * for those farther from the viewer than Pa, planes included), far to near,
 * so that the screen can be drawn between the two halves. */
static void draw_objects(cairo_t *cr, const fig *f, int behind)
{
    const rs_scene *s = f->st->scene;
    int order[MAX_DRAWN], n = f->ndrawn;
    double depth[MAX_DRAWN];
    for (int k = 0; k < n; k++) {
        order[k] = k;
        depth[k] = f->anchored[k] ? rs_proj_depth(&f->p, f->anchor[k]) : INFINITY;
    }
    /* Far to near (what has no anchor, the planes, first), insertion sort:
     * scenes have few objects. */
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && depth[order[j]] > depth[order[j - 1]]; j--) {
            int tmp = order[j];
            order[j] = order[j - 1];
            order[j - 1] = tmp;
        }
    const double screen = rs_proj_depth(&f->p, f->c->d.Pa);
    for (int i = 0; i < n; i++) {
        const rs_object *o = &s->objects[order[i]];
        if ((depth[order[i]] >= screen) != behind)
            continue;
        draw_object(cr, f, o);
    }
}

/* Each object's number, the least important labels, above its anchor. */
static void label_objects(cairo_t *cr, fig *f)
{
    char m[64];
    for (int k = 0; k < f->ndrawn && f->nlab < RS_SCHEMATIC_MAX_LABELS; k++) {
        if (!f->anchored[k])
            continue;
        pt q = at(f, f->anchor[k]);
        snprintf(m, sizeof m, "%d", k);
        label(cr, f, q, (pt){q.x, q.y + 1}, RS_ROLE_OBJECT, m);
        f->lab[f->nlab - 1].tag = 1;
        f->lab[f->nlab - 1].size = 0.8;
        f->lab[f->nlab - 1].prio = 0;
    }
}

/* ---- what hides what ------------------------------------------------------------------ */

/* 1 if scene point q is hidden from the viewer by a ball of an outline (the
 * one shape the schematic fills opaquely): q's projection falls on the
 * ball's disc and q lies behind the ball's near surface there. */
static int hidden(const fig *f, vec3 q)
{
    const pt p = at(f, q);
    const double dq = rs_proj_depth(&f->p, q);
    for (int k = 0; k < f->nball; k++) {
        const pt c = at(f, f->ball[k].c);
        const double r = (double)f->ball[k].r * f->p.scale, d = hypot(p.x - c.x, p.y - c.y);
        if (d >= r * 0.999)
            continue;
        const double front = rs_proj_depth(&f->p, f->ball[k].c) - sqrt(r * r - d * d) / f->p.scale;
        if (dq > front + 1e-9 * (1 + fabs(front)))
            return 1;
    }
    return 0;
}

/* The segment from scene point a to b, solid where it is seen and dashed
 * where a sphere hides it, in pieces. The caller sets the colour and width. */
static void seen_segment(cairo_t *cr, const fig *f, vec3 a, vec3 b)
{
    enum { PIECES = 40 };
    const double dash[2] = {f->lw * 2.5, f->lw * 2.5};
    int i = 0;
    while (i < PIECES) {
        const int hid = hidden(f, v3_add(a, v3_scale(v3_sub(b, a), (real)((i + 0.5) / PIECES))));
        int j = i + 1;
        while (j < PIECES && hidden(f, v3_add(a, v3_scale(v3_sub(b, a), (real)((j + 0.5) / PIECES)))) == hid)
            j++;
        const pt p = at(f, v3_add(a, v3_scale(v3_sub(b, a), (real)((double)i / PIECES))));
        const pt q = at(f, v3_add(a, v3_scale(v3_sub(b, a), (real)((double)j / PIECES))));
        cairo_set_dash(cr, hid ? dash : NULL, hid ? 2 : 0, 0);
        cairo_move_to(cr, p.x, p.y);
        cairo_line_to(cr, q.x, q.y);
        cairo_stroke(cr);
        i = j;
    }
    cairo_set_dash(cr, NULL, 0, 0);
}

/* Where the segment from panel point a (inside r) to b (outside) leaves r. */
static pt exit_point(pt a, pt b, rs_rect r)
{
    double t = 1;
    const double dx = b.x - a.x, dy = b.y - a.y;
    if (dx > 0) t = fmin(t, (r.x + r.w - a.x) / dx);
    if (dx < 0) t = fmin(t, (r.x - a.x) / dx);
    if (dy > 0) t = fmin(t, (r.y + r.h - a.y) / dy);
    if (dy < 0) t = fmin(t, (r.y - a.y) / dy);
    t = fmax(0, t);
    return (pt){a.x + dx * t, a.y + dy * t};
}

static int inside(pt q, rs_rect r) { return q.x >= r.x && q.y >= r.y && q.x <= r.x + r.w && q.y <= r.y + r.h; }

/* ---- the virtual screen ----------------------------------------------------------------- */

/* The map from pixel space (x right, y down, one unit per pixel) to the panel:
 * orthographic projection is affine, so a cairo matrix does it exactly.
 * Returns 0 when the screen is seen edge-on and the map cannot be inverted. */
static int screen_matrix(const fig *f, cairo_matrix_t *m)
{
    const rs_camera *c = f->c;
    vec3 o = v3_add(c->d.Po, c->VV0);
    pt O = at(f, o), X = at(f, v3_add(o, c->DXTF)), Y = at(f, v3_add(o, c->DYTF));
    cairo_matrix_init(m, X.x - O.x, X.y - O.y, Y.x - O.x, Y.y - O.y, O.x, O.y);
    double det = m->xx * m->yy - m->xy * m->yx;
    double area = (double)c->d.Tx * c->d.Ty * fabs(det);
    return area > 4.0; /* at least a few square panel units, or it is a line */
}

static void screen_path(cairo_t *cr, const fig *f, double x0, double y0, double x1, double y1)
{
    const rs_camera *c = f->c;
    vec3 o = v3_add(c->d.Po, c->VV0);
    vec3 q[4] = {v3_add(o, v3_add(v3_scale(c->DXTF, (real)x0), v3_scale(c->DYTF, (real)y0))),
                 v3_add(o, v3_add(v3_scale(c->DXTF, (real)x1), v3_scale(c->DYTF, (real)y0))),
                 v3_add(o, v3_add(v3_scale(c->DXTF, (real)x1), v3_scale(c->DYTF, (real)y1))),
                 v3_add(o, v3_add(v3_scale(c->DXTF, (real)x0), v3_scale(c->DYTF, (real)y1)))};
    for (int i = 0; i < 4; i++) {
        pt p = at(f, q[i]);
        if (i == 0)
            cairo_move_to(cr, p.x, p.y);
        else
            cairo_line_to(cr, p.x, p.y);
    }
    cairo_close_path(cr);
}

/* Grid lines: every k-th, so at most ~24 lines each way; the current row and
 * cell are always outlined, whatever the thinning, and a caption says how
 * thin the grid is so no one counts its cells as pixels. */
static void draw_screen(cairo_t *cr, const fig *f, int cx, int cy, const rs_view *v)
{
    const rs_stepper *st = f->st;
    const int Tx = f->c->d.Tx, Ty = f->c->d.Ty;
    cairo_matrix_t m;
    screen_path(cr, f, 0, 0, Tx, Ty);
    rs_theme_rgba(cr, f->t->panel, 0.35);
    cairo_fill(cr);

    /* The picture so far, painted onto the screen through the affine map. */
    long long written = rs_stepper_pixels_written(st);
    if (written > 0 && screen_matrix(f, &m)) {
        cairo_surface_t *src = cairo_image_surface_create_for_data((unsigned char *)st->image.px,
                                                                   CAIRO_FORMAT_RGB24, Tx, Ty, Tx * 4);
        cairo_save(cr);
        int fy = (int)(written / Tx), fx = (int)(written % Tx);
        screen_path(cr, f, 0, 0, Tx, fy);
        if (fx > 0 && fy < Ty)
            screen_path(cr, f, 0, fy, fx, fy + 1);
        cairo_clip(cr);
        cairo_transform(cr, &m);
        cairo_set_source_surface(cr, src, 0, 0);
        cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
        cairo_paint_with_alpha(cr, 0.8);
        cairo_restore(cr);
        cairo_surface_destroy(src);
    }

    const int kx = Tx > 24 ? (Tx + 23) / 24 : 1, ky = Ty > 24 ? (Ty + 23) / 24 : 1;
    const rs_camera *c = f->c;
    vec3 o = v3_add(c->d.Po, c->VV0);
    vec3 X = v3_scale(c->DXTF, (real)Tx), Y = v3_scale(c->DYTF, (real)Ty);
    /* One stroke per line: cairo rasterises many short strokes faster than
     * one path of crossing lines. */
    rs_theme_stroke_style(cr, f->t, RS_ROLE_GRID, f->lw);
    for (int i = 0; i <= Tx; i += kx) {
        vec3 a = v3_add(o, v3_scale(c->DXTF, (real)i));
        line3(cr, f, a, v3_add(a, Y));
        cairo_stroke(cr);
    }
    for (int j = 0; j <= Ty; j += ky) {
        vec3 a = v3_add(o, v3_scale(c->DYTF, (real)j));
        line3(cr, f, a, v3_add(a, X));
        cairo_stroke(cr);
    }
    if (kx > 1 || ky > 1) {
        char note[128];
        snprintf(note, sizeof note, RS_TR(v, "virtual screen %d × %d: grid lines every %d × %d pixels"),
                 Tx, Ty, kx, ky);
        rs_text(cr, RS_FONT_SANS, f->em * 0.8, f->in.x + f->em * 0.3, f->in.y + f->in.h - f->em * 1.2, 0,
                f->t->muted, note);
    }
    screen_path(cr, f, 0, 0, Tx, Ty);
    rs_theme_stroke_style(cr, f->t, RS_ROLE_OBJECT, f->lw);
    cairo_stroke(cr);
    if (cy >= 0 && cy < Ty) {
        screen_path(cr, f, 0, cy, Tx, cy + 1);
        rs_theme_stroke_style(cr, f->t, RS_ROLE_CURRENT, f->lw * 0.5);
        cairo_stroke(cr);
        screen_path(cr, f, cx, cy, cx + 1, cy + 1);
        rs_theme_rgba(cr, f->t->role[RS_ROLE_CURRENT].rgb, 0.55);
        cairo_fill_preserve(cr);
        rs_theme_stroke_style(cr, f->t, RS_ROLE_CURRENT, f->lw);
        cairo_stroke(cr);
    }
}

/* ---- vectors ------------------------------------------------------------------------------ */

/* A factor 1, 2, 5, 10, 20, ... that makes a vector of panel length len at
 * least `want` long. */
static double magnify(double len, double want)
{
    if (!(len > 0) || len >= want)
        return 1;
    double k = 1;
    static const double ladder[3] = {2, 5, 10};
    for (double decade = 1; k * len < want && decade < 1e12; decade *= 10)
        for (int i = 0; i < 3 && k * len < want; i++)
            k = ladder[i] * decade;
    return k;
}

/* A vector d drawn from scene point from, magnified to be visible, labelled
 * with its name and the magnification. The factor is chosen from d's true
 * length, not its projection, so a vector seen end-on stays short rather than
 * being stretched a billion times. Returns its tip, in the panel. */
static pt vector_at(cairo_t *cr, fig *f, vec3 from, vec3 d, rs_role role, const char *nm)
{
    pt a = at(f, from), b;
    double k = magnify((double)v3_len(d) * f->p.scale, f->em * 2.6);
    b = at(f, v3_add(from, v3_scale(d, (real)k)));
    rs_theme_stroke_style(cr, f->t, role, f->lw);
    arrow(cr, a, b, f->em * 0.6);
    char m[64];
    if (k > 1)
        snprintf(m, sizeof m, "<b>%s</b> ×%g", nm, k);
    else
        snprintf(m, sizeof m, "<b>%s</b>", nm);
    label(cr, f, b, a, role, m);
    return b;
}

/* How a secondary ray is drawn: by dashes and a label, never by colour
 * alone (dashes in units of the line width; the body text's colour). */
static const struct {
    double dash[4];
    int ndash;
    const char *label;
} ray_style[RS_RAY_KIND_COUNT] = {
    [RS_RAY_PRIMARY] = {{0}, 0, "V"},
    [RS_RAY_SHADOW] = {{1.5, 2.5}, 2, "L"},
    [RS_RAY_REFLECTION] = {{7, 3}, 2, "R"},
    [RS_RAY_REFRACTION] = {{7, 2.5, 1.5, 2.5}, 4, "T"},
};

/* The lights (with shading), and the secondary rays of the current pixel's
 * sample: each from its origin to what it hits, to its light, or out of the
 * figure, dashed by kind and labelled L (shadow), R (mirror), T (refracted),
 * with the depth as an index beyond the first generation. */
static void draw_secondary(cairo_t *cr, fig *f)
{
    const rs_stepper *st = f->st;
    if (!st->fx)
        return;
    const rs_scene *s = st->scene;
    if (rs_effects_lit(&s->effects))
        for (int j = 0; j < s->nlights; j++) {
            pt q = at(f, s->lights[j].position);
            rs_theme_rgb(cr, f->t->fg);
            dot(cr, q, f->em * 0.3);
            char n[40], m[48];
            snprintf(n, sizeof n, RS_TR(f->v, "light %d"), j);
            snprintf(m, sizeof m, "<b>%s</b>", n);
            label(cr, f, q, (pt){q.x, q.y + f->em}, RS_ROLE_OBJECT, m);
        }
    for (int i = 0; i < st->nsec && i < RS_SECONDARY_MAX; i++) {
        const rs_secondary *r = &st->sec[i];
        if (r->sample != st->sample && st->phase != RS_PHASE_WRITE)
            continue;
        real len;
        if (r->kind == RS_RAY_SHADOW)
            len = r->hit >= 0 && r->done ? r->s : r->smax;
        else if (r->hit >= 0)
            len = r->s;
        else
            len = (real)(2 * f->extent);
        const pt a = at(f, r->origin), b = at(f, v3_at(r->origin, r->dir, len));
        double d[4];
        const double w = f->lw * 0.8;
        for (int k = 0; k < ray_style[r->kind].ndash; k++)
            d[k] = ray_style[r->kind].dash[k] * w;
        rs_theme_rgb(cr, f->t->fg);
        cairo_set_line_width(cr, w);
        cairo_set_dash(cr, d, ray_style[r->kind].ndash, 0);
        arrow(cr, a, b, f->em * 0.45);
        cairo_set_dash(cr, NULL, 0, 0);
        char m[64];
        const char *blocked = r->kind == RS_RAY_SHADOW && r->done && r->hit >= 0 ? " ✕" : "";
        if (r->depth > 1)
            snprintf(m, sizeof m, "<b>%s</b><sub>%d</sub>%s", ray_style[r->kind].label, r->depth, blocked);
        else
            snprintf(m, sizeof m, "<b>%s</b>%s", ray_style[r->kind].label, blocked);
        const pt mid = {(a.x + b.x) / 2, (a.y + b.y) / 2};
        label(cr, f, mid, (pt){mid.x - (b.y - a.y), mid.y + (b.x - a.x)}, RS_ROLE_OBJECT, m);
    }
}

/* ---- the hierarchy's boxes -------------------------------------------------------- */

#define BOXES_SHOWN 64 /* boxes drawn for one ray; a deep walk's count is still told in full */

/* The box lo..hi as its twelve edges. */
static void box_edges(cairo_t *cr, const fig *f, const real lo[3], const real hi[3])
{
    for (int i = 0; i < 4; i++) {
        const int u = i & 1, w = i >> 1; /* which side of the two other axes */
        const real x = u ? hi[0] : lo[0], y = w ? hi[1] : lo[1];
        const real y2 = u ? hi[1] : lo[1], z = w ? hi[2] : lo[2];
        line3(cr, f, v3(x, y, lo[2]), v3(x, y, hi[2]));   /* along z */
        line3(cr, f, v3(lo[0], y2, z), v3(hi[0], y2, z)); /* along x */
        line3(cr, f, v3(x, lo[1], z), v3(x, hi[1], z));   /* along y */
    }
}

/* With v->show_boxes, the boxes of the bounding volume hierarchy that the
 * current ray enters, in the order the nearest-hit search opens them
 * (rs_accel_boxes_visited): inner boxes dashed, leaves (their spheres are
 * the ones asked) solid and wider, and how many there were. A scene without
 * a hierarchy says why. */
static void draw_boxes(cairo_t *cr, fig *f, const rs_view *v)
{
    const rs_stepper *st = f->st;
    const rs_scene *s = st->scene;
    const rs_accel *A = s->accel;
    const pt po = at(f, f->c->d.Po);
    char m[96];
    if (!A || !rs_accel_fits(A, s) || A->nnodes == 0) {
        snprintf(m, sizeof m, RS_TR(v, "no hierarchy: fewer than %d spheres"), RS_BVH_MIN);
        label(cr, f, (pt){po.x, po.y + 2 * f->em}, po, RS_ROLE_GRID, m);
        return;
    }
    int idx[BOXES_SHOWN];
    const int n = rs_accel_boxes_visited(A, s, f->c->d.Po, st->V, st->formula, idx, BOXES_SHOWN);
    for (int i = 0; i < n && i < BOXES_SHOWN; i++) {
        const rs_bvh_node *b = &A->nodes[idx[i]];
        rs_theme_stroke_style(cr, f->t, b->count ? RS_ROLE_WINNER : RS_ROLE_GRID,
                              b->count ? 2 * f->lw : f->lw);
        if (!b->count) {
            const double dash[2] = {f->lw * 3, f->lw * 2};
            cairo_set_dash(cr, dash, 2, 0);
        }
        box_edges(cr, f, b->lo, b->hi);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
    }
    snprintf(m, sizeof m, RS_TR(v, "<b>BVH</b>: the ray enters %d of %d boxes"), n, A->nnodes);
    label(cr, f, (pt){po.x, po.y + 2 * f->em}, po, RS_ROLE_GRID, m);
}

/* Draws the schematic into panel r; its labels' boxes go to out (up to max). */
static int draw(cairo_t *cr, rs_rect r, const rs_view *v, rs_label_box *out, int max)
{
    static fig f; /* large; drawing is single-threaded per process */
    memset(&f, 0, sizeof f);
    f.v = v;
    f.t = rs_theme_highlight(rs_theme_get(v->theme), v->highlight, &f.emphasis);
    f.in = rs_panel_frame(cr, r, v, RS_TR(v, "Observer, virtual screen and objects"));
    if (!rs_schematic_proj(v, r, &f.p))
        return 0;
    f.st = v->st;
    f.c = &v->st->cam;
    f.em = rs_text_em(r, v) * 0.8;
    f.lw = fmax(1, f.em / 12);
    /* Centre and radius of the figure in scene space, for the plane's patch
     * and the length of UP and the normal. */
    vec3 pts[MAX_FIT];
    int n = gather(f.st, pts);
    vec3 lo = pts[0], hi = pts[0];
    for (int i = 1; i < n; i++) {
        lo = v3(fmin(lo.x, pts[i].x), fmin(lo.y, pts[i].y), fmin(lo.z, pts[i].z));
        hi = v3(fmax(hi.x, pts[i].x), fmax(hi.y, pts[i].y), fmax(hi.z, pts[i].z));
    }
    f.centre = v3_scale(v3_add(lo, hi), (real)0.5);
    f.extent = (double)v3_len(v3_sub(hi, lo)) / 2;
    if (!(f.extent > 0))
        f.extent = 1;
    survey_objects(&f);

    cairo_save(cr);
    cairo_rectangle(cr, f.in.x, f.in.y, f.in.w, f.in.h);
    cairo_clip(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

    const rs_camera *c = f.c;
    const vec3 Po = c->d.Po;
    rs_progress pr = rs_progress_of(f.st);
    if (pr.built && pr.x >= 0) {
        const int h = pr.chosen ? f.st->winner : f.st->best;
        if (h >= 0) {
            f.have_x = 1;
            f.xhit = v3_at(Po, f.st->V, pr.chosen ? f.st->trace[h].s : f.st->best_hit.s);
        }
    }
    draw_objects(cr, &f, 1);
    draw_screen(cr, &f, pr.x, pr.y, v);
    draw_objects(cr, &f, 0);

    /* VV, VV1, VV0 from Po; UP at Po, one tenth of the figure long. */
    pt po = at(&f, Po);
    rs_theme_stroke_style(cr, f.t, RS_ROLE_CORNER, f.lw);
    arrow(cr, po, at(&f, v3_add(Po, c->VV1)), f.em * 0.5);
    arrow(cr, po, at(&f, v3_add(Po, c->VV0)), f.em * 0.5);
    rs_theme_stroke_style(cr, f.t, RS_ROLE_VV, f.lw);
    arrow(cr, po, at(&f, c->d.Pa), f.em * 0.7);
    vec3 up = v3_scale(v3_norm(c->d.UP), (real)(f.extent * 0.22));
    rs_theme_stroke_style(cr, f.t, RS_ROLE_UP, f.lw);
    arrow(cr, po, at(&f, v3_add(Po, up)), f.em * 0.6);

    /* The current ray: V from Po to the screen, then on along the line Po + s·V
     * to the hit, or out of the figure on a miss. */
    int have_ray = pr.built && pr.x >= 0;
    vec3 V = f.st->V;
    int hit = -1;
    if (have_ray) {
        hit = pr.chosen ? f.st->winner : f.st->best;
        real s_end;
        if (hit >= 0)
            s_end = pr.chosen ? f.st->trace[hit].s : f.st->best_hit.s;
        else
            s_end = (real)(1 + 3 * f.extent / fmax(1e-300, (double)v3_len(V)));
        pt ps = at(&f, v3_add(Po, V)), pe = at(&f, v3_at(Po, V, s_end));
        if (hit >= 0) {
            rs_theme_stroke_style(cr, f.t, RS_ROLE_CURRENT, f.lw * 0.6);
        } else {
            rs_theme_stroke_style(cr, f.t, RS_ROLE_MISS, f.lw * 0.8);
        }
        if (hit >= 0)
            seen_segment(cr, &f, v3_add(Po, V), v3_at(Po, V, s_end)); /* dashed behind spheres */
        else {
            cairo_move_to(cr, ps.x, ps.y);
            cairo_line_to(cr, pe.x, pe.y);
            cairo_stroke(cr);
        }
        rs_theme_stroke_style(cr, f.t, RS_ROLE_CURRENT, f.lw);
        arrow(cr, po, ps, f.em * 0.7);
        if (hit >= 0 && !inside(pe, f.in)) {
            /* the hit lies outside the view: an arrowhead where the ray leaves it, and a label that says so */
            const pt e = exit_point(ps, pe, f.in);
            const double d = hypot(pe.x - ps.x, pe.y - ps.y);
            const pt back = {e.x - (pe.x - ps.x) / d * f.em * 1.2, e.y - (pe.y - ps.y) / d * f.em * 1.2};
            rs_theme_stroke_style(cr, f.t, RS_ROLE_CURRENT, f.lw);
            arrow(cr, back, e, f.em * 0.8);
            label(cr, &f, back, e, RS_ROLE_CURRENT, RS_TR(v, "<b>X</b> off view"));
        } else if (hit >= 0) {
            vec3 X = v3_at(Po, V, s_end);
            vec3 N = pr.chosen ? f.st->trace[hit].normal : f.st->best_hit.normal;
            const int hid = hidden(&f, X);
            pt px = at(&f, X);
            rs_theme_stroke_style(cr, f.t, RS_ROLE_NORMAL, f.lw);
            pt pn = at(&f, v3_add(X, v3_scale(N, (real)(f.extent * 0.18))));
            if (hid) {
                const double dash[2] = {f.lw * 2, f.lw * 2};
                cairo_set_dash(cr, dash, 2, 0);
            }
            arrow(cr, px, pn, f.em * 0.55);
            cairo_set_dash(cr, NULL, 0, 0);
            rs_theme_rgb(cr, f.t->role[RS_ROLE_CURRENT].rgb);
            if (hid) { /* hidden behind a sphere: a ring, not a dot */
                cairo_new_sub_path(cr);
                cairo_arc(cr, px.x, px.y, f.em * 0.28, 0, 2 * RS_DRAW_PI);
                cairo_set_line_width(cr, f.lw);
                cairo_stroke(cr);
            } else {
                dot(cr, px, f.em * 0.28);
                rs_theme_rgb(cr, f.t->panel);
                dot(cr, px, f.em * 0.12);
            }
            label(cr, &f, pn, px, RS_ROLE_NORMAL, "<b>N" "\xE2\x83\x97" "</b>");
            label(cr, &f, px, pn, RS_ROLE_CURRENT, pr.chosen ? "<b>X</b>" : "<b>X</b>?");
        }
        /* DXTF and DYTF where V meets the screen. */
        const pt tip = vector_at(cr, &f, v3_add(Po, V), c->DXTF, RS_ROLE_DXTF, "DXTF");
        vector_at(cr, &f, v3_add(Po, V), c->DYTF, RS_ROLE_DYTF, "DYTF");
        legend(cr, &f, tip, ps, RS_ROLE_DXTF, RS_TR(v, "displacement vectors"), "DXTF, DYTF");
        pt mid = {(po.x + ps.x) / 2, (po.y + ps.y) / 2};
        label(cr, &f, mid, (pt){mid.x - (ps.y - po.y), mid.y + (ps.x - po.x)}, RS_ROLE_CURRENT, "<b>V</b>");
    }

    draw_secondary(cr, &f);
    if (v->show_boxes && have_ray)
        draw_boxes(cr, &f, v);

    /* Points and labels last, over everything. */
    label_objects(cr, &f);
    rs_theme_rgb(cr, f.t->fg);
    dot(cr, po, f.em * 0.25);
    pt pa = at(&f, c->d.Pa);
    dot(cr, pa, f.em * 0.2);
    label(cr, &f, po, at(&f, v3_add(Po, v3_scale(c->VV, (real)0.3))), RS_ROLE_OBJECT, "<b>Po</b>");
    label(cr, &f, pa, (pt){pa.x + f.em, pa.y + f.em}, RS_ROLE_OBJECT, "<b>Pa</b>");
    pt vv_mid = at(&f, v3_add(Po, v3_scale(c->VV, (real)0.62)));
    label(cr, &f, vv_mid, (pt){vv_mid.x, vv_mid.y + 1}, RS_ROLE_VV, "<b>VV</b>");
    pt p1 = at(&f, v3_add(Po, c->VV1)), p0 = at(&f, v3_add(Po, c->VV0));
    label(cr, &f, p1, po, RS_ROLE_CORNER, "<b>VV1</b>");
    label(cr, &f, p0, po, RS_ROLE_CORNER, "<b>VV0</b>");
    label(cr, &f, at(&f, v3_add(Po, up)), po, RS_ROLE_UP, "<b>UP</b>");
    /* the lecture's own names beside the symbols (OBS and ALVO are its words for Po and Pa) */
    legend(cr, &f, vv_mid, (pt){vv_mid.x, vv_mid.y + 1}, RS_ROLE_VV, RS_TR(v, "view vector"), "VV");
    legend(cr, &f, p0, po, RS_ROLE_CORNER, RS_TR(v, "initial vector"), "VV0");
    legend(cr, &f, po, at(&f, v3_add(Po, v3_scale(c->VV, (real)0.3))), RS_ROLE_OBJECT, "OBS", "Po");
    legend(cr, &f, pa, (pt){pa.x + f.em, pa.y + f.em}, RS_ROLE_OBJECT, "ALVO", "Pa");
    const int placed = place_labels(cr, &f, out, max);
    cairo_restore(cr);
    return placed;
}

void rs_draw_schematic(cairo_t *cr, rs_rect r, const rs_view *v) { draw(cr, r, v, NULL, 0); }

int rs_schematic_labels(cairo_t *cr, rs_rect r, const rs_view *v, rs_label_box *out, int max)
{
    return draw(cr, r, v, out, max);
}
