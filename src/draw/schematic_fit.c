/*
 * schematic_fit.c — draw: the schematic's view fitted to its panel: the
 * points that must be seen (Po, Pa, the virtual screen's corners, every
 * object's box, the lights), the orbit camera fitted to them, and the
 * figure's centre and size.
 */
#include <math.h>

#include "draw/schematic_internal.h"

#define MAX_FIT 256 /* points gathered to fit the view (8 per object); objects past this are still drawn */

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

/* The box of the fitted points: its centre, and half its diagonal (1 if
 * the points are all one). */
void rs_sch_measure(fig *f)
{
    vec3 pts[MAX_FIT];
    int n = gather(f->st, pts);
    vec3 lo = pts[0], hi = pts[0];
    for (int i = 1; i < n; i++) {
        lo = v3(fmin(lo.x, pts[i].x), fmin(lo.y, pts[i].y), fmin(lo.z, pts[i].z));
        hi = v3(fmax(hi.x, pts[i].x), fmax(hi.y, pts[i].y), fmax(hi.z, pts[i].z));
    }
    f->centre = v3_scale(v3_add(lo, hi), (real)0.5);
    f->extent = (double)v3_len(v3_sub(hi, lo)) / 2;
    if (!(f->extent > 0))
        f->extent = 1;
}
