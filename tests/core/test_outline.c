/*
 * test_outline.c — tests/core: each kind's 3D outline, as its row of the
 * kind table gives it to the schematic (the outline functions of sphere.c,
 * plane.c, disk.c, triangle.c, box.c, cylinder.c, cone.c, torus.c).
 *
 * A recording set of pens keeps what each outline draws; the shapes are
 * checked against hand-worked values: the anchors, the ball's centre and
 * radius, the box's twelve edges of lengths 1, 2 and 3, the rims and lines
 * of the cylinder and cone at their radius, the torus's rings.
 */
#include <math.h>
#include <string.h>

#include <criterion/criterion.h>

#include "core/object.h"
#include "prec.h"

#define MAXP 32
/* Every coordinate checked is at most 4 in magnitude (the shapes' sizes), and
 * each is a centre plus a radius times a sine or cosine, or a sum of two such
 * terms: at most four roundings of a value below 4, 16ε, against values
 * worked out in double (TOL_D: never below double's ε). Twice that. */
#define EPS TOL_D(32)

/* What one outline drew. */
typedef struct rec {
    int nanchor, nseg, ncircle, ndisc, npoly, nball, nplane;
    vec3 anchor;
    vec3 seg[MAXP][2];
    vec3 cc[MAXP], cn[MAXP];
    real cr[MAXP];
    vec3 poly[8];
    int npoly_pts;
    vec3 ball_c, plane_q, plane_n;
    real ball_r;
} rec;

static void p_anchor(void *c, vec3 q) { rec *r = c; r->anchor = q; r->nanchor++; }
static void p_segment(void *c, vec3 a, vec3 b)
{
    rec *r = c;
    if (r->nseg < MAXP) {
        r->seg[r->nseg][0] = a;
        r->seg[r->nseg][1] = b;
    }
    r->nseg++;
}
static void p_circle(void *c, vec3 ctr, vec3 n, real rad)
{
    rec *r = c;
    if (r->ncircle < MAXP) {
        r->cc[r->ncircle] = ctr;
        r->cn[r->ncircle] = n;
        r->cr[r->ncircle] = rad;
    }
    r->ncircle++;
}
static void p_disc(void *c, vec3 ctr, vec3 n, real rad) { rec *r = c; r->ndisc++; p_circle(c, ctr, n, rad); r->ncircle--; }
static void p_polygon(void *c, const vec3 *q, int n)
{
    rec *r = c;
    r->npoly++;
    r->npoly_pts = n;
    for (int i = 0; i < n && i < 8; i++)
        r->poly[i] = q[i];
}
static void p_ball(void *c, vec3 ctr, real rad) { rec *r = c; r->nball++; r->ball_c = ctr; r->ball_r = rad; }
static void p_plane(void *c, vec3 q, vec3 n) { rec *r = c; r->nplane++; r->plane_q = q; r->plane_n = n; }

static rec outline(const rs_object *o)
{
    rec r;
    memset(&r, 0, sizeof r);
    const rs_outline out = {&r, p_anchor, p_segment, p_circle, p_disc, p_polygon, p_ball, p_plane};
    cr_assert_not_null(rs_kinds[o->kind]->outline, "kind %s has no outline", rs_kinds[o->kind]->name);
    rs_kinds[o->kind]->outline(o, &out);
    return r;
}

static void expect_v(vec3 a, double x, double y, double z, const char *what)
{
    cr_expect(fabs((double)a.x - x) < EPS && fabs((double)a.y - y) < EPS && fabs((double)a.z - z) < EPS,
              "%s: (%g, %g, %g), expected (%g, %g, %g)", what, (double)a.x, (double)a.y, (double)a.z, x, y, z);
}

static double dist(vec3 a, vec3 b) { return (double)v3_len(v3_sub(a, b)); }

Test(outline, every_kind_has_one)
{
    for (int k = 0; k < RS_KIND_COUNT; k++)
        cr_expect_not_null(rs_kinds[k]->outline, "kind %s has no outline", rs_kinds[k]->name);
}

Test(outline, sphere_is_a_ball_numbered_above_its_top)
{
    rs_object o = {.kind = RS_SPHERE};
    o.u.sphere.center = v3(1, 2, 3);
    o.u.sphere.radius = (real)0.5;
    rec r = outline(&o);
    cr_expect_eq(r.nanchor, 1);
    expect_v(r.anchor, 1, 2.5, 3, "anchor");
    cr_expect_eq(r.nball, 1);
    expect_v(r.ball_c, 1, 2, 3, "centre");
    cr_expect_float_eq((double)r.ball_r, 0.5, EPS);
    cr_expect_eq(r.nseg + r.ncircle + r.ndisc + r.npoly + r.nplane, 0);
}

Test(outline, plane_is_a_plane_without_a_number)
{
    rs_object o = {.kind = RS_PLANE};
    o.u.plane.point = v3(0, -1, 0);
    o.u.plane.normal = v3(0, 1, 0);
    rec r = outline(&o);
    cr_expect_eq(r.nanchor, 0, "a plane has no anchor: it is not numbered, and is drawn first");
    cr_expect_eq(r.nplane, 1);
    expect_v(r.plane_q, 0, -1, 0, "point");
    expect_v(r.plane_n, 0, 1, 0, "normal");
}

Test(outline, disk_and_triangle_are_filled_faces)
{
    rs_object d = {.kind = RS_DISK};
    d.u.disk.center = v3(0, 1.5, -3);
    d.u.disk.normal = v3(0, 0, 1);
    d.u.disk.radius = (real)1.3;
    rec r = outline(&d);
    expect_v(r.anchor, 0, 1.5, -3, "disk anchor");
    cr_expect_eq(r.ndisc, 1);
    expect_v(r.cc[0], 0, 1.5, -3, "disc centre");
    cr_expect_float_eq((double)r.cr[0], 1.3, EPS);

    rs_object t = {.kind = RS_TRIANGLE};
    t.u.triangle.a = v3(0, 0, 0);
    t.u.triangle.b = v3(3, 0, 0);
    t.u.triangle.c = v3(0, 3, 0);
    r = outline(&t);
    expect_v(r.anchor, 1, 1, 0, "centroid");
    cr_expect_eq(r.npoly, 1);
    cr_expect_eq(r.npoly_pts, 3);
    expect_v(r.poly[1], 3, 0, 0, "corner b");
}

Test(outline, box_has_twelve_edges_between_its_corners)
{
    rs_object o = {.kind = RS_BOX};
    o.u.box.min = v3(0, 0, 0);
    o.u.box.max = v3(1, 2, 3);
    rec r = outline(&o);
    expect_v(r.anchor, 0.5, 1, 1.5, "centre");
    cr_assert_eq(r.nseg, 12);
    int len[4] = {0, 0, 0, 0};
    for (int i = 0; i < 12; i++) {
        const double l = dist(r.seg[i][0], r.seg[i][1]);
        cr_assert(fabs(l - round(l)) < EPS && l >= 1 && l <= 3, "edge %d is %g long", i, l);
        len[(int)round(l)]++;
        for (int e = 0; e < 2; e++) {
            const vec3 q = r.seg[i][e];
            cr_expect((q.x == 0 || q.x == 1) && (q.y == 0 || q.y == 2) && (q.z == 0 || q.z == 3),
                      "edge %d ends off the corners", i);
        }
    }
    cr_expect(len[1] == 4 && len[2] == 4 && len[3] == 4, "4 edges of each length: %d %d %d", len[1], len[2],
              len[3]);
}

Test(outline, cylinder_has_two_rims_and_eight_lines_on_its_side)
{
    rs_object o = {.kind = RS_CYLINDER};
    o.u.cylinder.base = v3(1, 0, 1);
    o.u.cylinder.axis = v3(0, 1, 0);
    o.u.cylinder.radius = 2;
    o.u.cylinder.height = 3;
    rec r = outline(&o);
    expect_v(r.anchor, 1, 0, 1, "anchor at the base");
    cr_assert_eq(r.ncircle, 2);
    expect_v(r.cc[0], 1, 0, 1, "bottom rim");
    expect_v(r.cc[1], 1, 3, 1, "top rim");
    cr_expect_float_eq((double)r.cr[1], 2, EPS);
    cr_assert_eq(r.nseg, 8);
    for (int i = 0; i < 8; i++) {
        const vec3 a = r.seg[i][0], b = r.seg[i][1];
        cr_expect_float_eq(dist(a, b), 3, EPS, "line %d runs the height", i);
        cr_expect_float_eq((double)a.y, 0, EPS);
        cr_expect_float_eq(hypot((double)a.x - 1, (double)a.z - 1), 2, EPS, "line %d on the side", i);
        cr_expect_float_eq((double)a.x, (double)b.x, EPS, "line %d along the axis", i);
    }
}

Test(outline, cone_has_a_rim_and_eight_lines_from_its_apex)
{
    rs_object o = {.kind = RS_CONE};
    o.u.cone.apex = v3(0, 2, 0);
    o.u.cone.axis = v3(0, -1, 0);
    o.u.cone.radius = 1;
    o.u.cone.height = 2;
    rec r = outline(&o);
    expect_v(r.anchor, 0, 2, 0, "anchor at the apex");
    cr_assert_eq(r.ncircle, 1);
    expect_v(r.cc[0], 0, 0, 0, "rim at the base");
    cr_assert_eq(r.nseg, 8);
    for (int i = 0; i < 8; i++) {
        expect_v(r.seg[i][0], 0, 2, 0, "from the apex");
        const vec3 b = r.seg[i][1];
        cr_expect_float_eq((double)b.y, 0, EPS);
        cr_expect_float_eq(hypot((double)b.x, (double)b.z), 1, EPS, "line %d ends on the rim", i);
    }
}

Test(outline, torus_has_four_rings_and_eight_sections)
{
    rs_object o = {.kind = RS_TORUS};
    o.u.torus.center = v3(0, 0, 0);
    o.u.torus.axis = v3(0, 0, 1);
    o.u.torus.major = 2;
    o.u.torus.minor = (real)0.5;
    rec r = outline(&o);
    expect_v(r.anchor, 0, 0, 0, "anchor at the centre");
    cr_assert_eq(r.ncircle, 12);
    const double want[4] = {2.5, 1.5, 2, 2};
    for (int i = 0; i < 4; i++)
        cr_expect_float_eq((double)r.cr[i], want[i], EPS, "ring %d", i);
    expect_v(r.cc[2], 0, 0, 0.5, "top ring");
    expect_v(r.cc[3], 0, 0, -0.5, "bottom ring");
    for (int i = 4; i < 12; i++) {
        cr_expect_float_eq((double)r.cr[i], 0.5, EPS, "section %d is the tube", i);
        cr_expect_float_eq(hypot((double)r.cc[i].x, (double)r.cc[i].y), 2, EPS, "section %d on the core circle", i);
        cr_expect_float_eq((double)r.cc[i].z, 0, EPS);
        /* the section's plane holds the axis: its normal is across it */
        cr_expect_float_eq((double)v3_dot(r.cn[i], o.u.torus.axis), 0, EPS);
    }
}
