/*
 * project.c — draw: orthographic orbit projection for the schematic.
 */
#include "draw/project.h"

#include <math.h>

static void unit(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > 0)
        for (int i = 0; i < 3; i++)
            v[i] /= l;
}

/*
 * The frame: u = UP, and f = VV made horizontal (perpendicular to UP), so the
 * scene's up stays up on the panel however the orbit turns, and "from above"
 * looks straight down UP. With r = f × u, yaw turns the viewing direction
 * about u and pitch tilts it down from above:
 *     dir   = cos(pitch)·(cos(yaw)·f + sin(yaw)·r) − sin(pitch)·u
 *     right = cos(yaw)·r − sin(yaw)·f           (always horizontal)
 *     up    = right × dir
 * Taking right from yaw alone keeps the axes defined even looking straight
 * down (pitch = ±π/2), where dir × u would vanish. VV ∥ UP never reaches
 * here: the camera refuses it.
 */
void rs_proj_orient(rs_proj *p, dvec3 fwd, dvec3 upv, double yaw, double pitch)
{
    double f[3] = {fwd.x, fwd.y, fwd.z};
    double u[3] = {upv.x, upv.y, upv.z};
    unit(u);
    double fu = f[0] * u[0] + f[1] * u[1] + f[2] * u[2];
    for (int i = 0; i < 3; i++)
        f[i] -= fu * u[i];
    unit(f);
    double r[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2], f[0] * u[1] - f[1] * u[0]};
    double cy = cos(yaw), sy = sin(yaw), cp = cos(pitch), sp = sin(pitch);
    for (int i = 0; i < 3; i++) {
        p->dir[i] = cp * (cy * f[i] + sy * r[i]) - sp * u[i];
        p->right[i] = cy * r[i] - sy * f[i];
    }
    unit(p->dir);
    unit(p->right);
    const double *a = p->right, *b = p->dir;
    p->up[0] = a[1] * b[2] - a[2] * b[1];
    p->up[1] = a[2] * b[0] - a[0] * b[2];
    p->up[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot(const double a[3], dvec3 q) { return a[0] * q.x + a[1] * q.y + a[2] * q.z; }

void rs_proj_fit(rs_proj *p, const dvec3 *pts, int n, rs_rect r, double margin, double zoom)
{
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int i = 0; i < n; i++) {
        if (!d3_isfinite(pts[i]))
            continue;
        double a = dot(p->right, pts[i]), b = dot(p->up, pts[i]);
        if (!isfinite(a) || !isfinite(b)) /* a point near the largest double, turned */
            continue;
        x0 = fmin(x0, a);
        x1 = fmax(x1, a);
        y0 = fmin(y0, b);
        y1 = fmax(y1, b);
    }
    if (!(x1 >= x0)) {
        x0 = y0 = -1;
        x1 = y1 = 1;
    }
    double m = margin * fmin(r.w, r.h);
    /* half extents, which cannot overflow however far apart the points are */
    double sw = x1 / 2 - x0 / 2, sh = y1 / 2 - y0 / 2;
    double ext = fmax(sw, sh);
    if (!(ext > 0))
        ext = 1;
    /* A figure flat in one axis (a top view of a flat scene) must not blow up:
     * the smaller extent is floored at a tenth of the larger. */
    sw = fmax(sw, ext * 0.1);
    sh = fmax(sh, ext * 0.1);
    double s = fmin((r.w - 2 * m) / 2 / sw, (r.h - 2 * m) / 2 / sh);
    if (!(s > 0))
        s = 1;
    s *= zoom > 0 ? zoom : 1;
    double mx = x0 / 2 + x1 / 2, my = y0 / 2 + y1 / 2;
    p->scale = s;
    p->cx = r.x + r.w / 2 - s * mx;
    p->cy = r.y + r.h / 2 + s * my;
}

void rs_proj_point(const rs_proj *p, dvec3 q, double *x, double *y)
{
    *x = p->cx + p->scale * dot(p->right, q);
    *y = p->cy - p->scale * dot(p->up, q);
}

double rs_proj_depth(const rs_proj *p, dvec3 q) { return dot(p->dir, q); }
