/*
 * schematic_fit.c — draw: the schematic's view fitted to its panel: the
 * points that must be seen (Po, Pa, the virtual screen's corners, every
 * object's box, the lights), the orbit camera fitted to them, and the
 * figure's centre and size.
 */
#include <math.h>

#include "draw/schematic_internal.h"
#include "draw/text.h"

#define MAX_FIT 256 /* points gathered to fit the view (8 per object); objects past this are still drawn */

static void add_pt(dvec3 *pts, int *n, dvec3 q)
{
    if (*n < MAX_FIT && d3_isfinite(q))
        pts[(*n)++] = q;
}

/* The corners of the virtual screen, in scene space: Po + VV0 and the three
 * others, Tx·DXTF and Ty·DYTF away. */
static void screen_corners(const rs_snap_camera *c, dvec3 q[4])
{
    dvec3 o = d3_add(c->Po, c->VV0);
    dvec3 X = d3_scale(c->DXTF, (double)c->Tx), Y = d3_scale(c->DYTF, (double)c->Ty);
    q[0] = o;
    q[1] = d3_add(o, X);
    q[2] = d3_add(d3_add(o, X), Y);
    q[3] = d3_add(o, Y);
}

/* Points of object o's extent: the corners of the box its kind says holds
 * it (the kind table's bounds). Planes are infinite and add nothing; their
 * patch is sized from the rest of the figure. */
static void object_points(const rs_snap_object *o, dvec3 *pts, int *n)
{
    if (!o->bounded)
        return;
    for (int i = 0; i < 8; i++)
        add_pt(pts, n, d3(i & 1 ? o->hi.x : o->lo.x, i & 2 ? o->hi.y : o->lo.y, i & 4 ? o->hi.z : o->lo.z));
}

static int gather(const rs_snap_scene *sc, dvec3 *pts)
{
    const rs_snap_camera *c = &sc->cam;
    int n = 0;
    dvec3 q[4];
    screen_corners(c, q);
    add_pt(pts, &n, c->Po);
    add_pt(pts, &n, c->Pa);
    for (int i = 0; i < 4; i++)
        add_pt(pts, &n, q[i]);
    for (int k = 0; k < sc->nobjects; k++)
        object_points(&sc->objects[k], pts, &n);
    if (sc->effects & (RS_FX_LAMBERT | RS_FX_PHONG)) /* the lights are drawn */
        for (int j = 0; j < sc->nlights; j++)
            add_pt(pts, &n, sc->lights[j].position);
    return n;
}

int rs_sch_proj(const rs_view *v, const rs_snap *s, rs_rect panel, rs_proj *p)
{
    if (!s->scene)
        return 0;
    dvec3 pts[MAX_FIT];
    int n = gather(s->scene, pts);
    rs_proj_orient(p, s->scene->cam.VV, s->scene->cam.UP, v->yaw, v->pitch);
    rs_rect strip;
    const rs_rect area =
        rs_sch_area(rs_panel_content(panel, v), rs_text_em(panel, v) * 0.8, rs_text_body(panel, v), &strip);
    rs_proj_fit(p, pts, n, area, 0.09, v->distance > 0 ? v->distance : 1);
    return 1;
}

/* Three lines of the legend's size: the caption and a legend of two. */
rs_rect rs_sch_area(rs_rect content, double em, double body, rs_rect *strip)
{
    const double h = fmin(content.h * 0.3, rs_sch_legend_px(em, body) * 1.25 * 3 + em * 0.3);
    rs_rect a = content;
    a.h = fmax(0, content.h - h);
    *strip = (rs_rect){content.x, content.y + a.h + em * 0.3, content.w, fmax(0, h - em * 0.3)};
    return a;
}

int rs_schematic_proj(const rs_view *v, rs_rect panel, rs_proj *p)
{
    return rs_sch_proj(v, rs_view_snap(v), panel, p);
}

/* The box of the fitted points: its centre, and half its diagonal (1 if
 * the points are all one). */
void rs_sch_measure(rs_figure *f)
{
    dvec3 pts[MAX_FIT];
    int n = gather(f->s->scene, pts);
    dvec3 lo = pts[0], hi = pts[0];
    for (int i = 1; i < n; i++) {
        lo = d3(fmin(lo.x, pts[i].x), fmin(lo.y, pts[i].y), fmin(lo.z, pts[i].z));
        hi = d3(fmax(hi.x, pts[i].x), fmax(hi.y, pts[i].y), fmax(hi.z, pts[i].z));
    }
    f->centre = d3_scale(d3_add(lo, hi), 0.5);
    f->extent = d3_len(d3_sub(hi, lo)) / 2;
    if (!(f->extent > 0))
        f->extent = 1;
}
