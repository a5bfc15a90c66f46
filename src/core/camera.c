/*
 * camera.c — core: the lecture's camera ("Como calcular os raios?").
 *
 * One set of formulas serves both readings of the lecture: each slip of the
 * printed text is a branch on its own bit of rs_reading.errata, so turning a
 * slip on changes exactly the line of the lecture it is about.
 */
#include "camera.h"
#include "num.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>


/* Marks the field at fault and fills e; the message stays a literal format,
 * so that it can be shown in any language (error.h). */
static rs_status bad(rs_error *e, rs_camera_field *field, rs_camera_field which, const char *fmt,
                     ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

static rs_status bad(rs_error *e, rs_camera_field *field, rs_camera_field which, const char *fmt,
                     ...)
{
    if (field)
        *field = which;
    va_list ap;
    va_start(ap, fmt);
    rs_error_setv(e, RS_ERR_CAMERA, NULL, 0, 0, fmt, ap);
    va_end(ap);
    return RS_ERR_CAMERA;
}

/* |VV × UP| below this fraction of |VV|·|UP| means VV ∥ UP. DXTV = VV × UP
 * normalised has a relative error of about ε/sine, so the sine must stay
 * well above ε: 1e-9 in double and long double (error ≤ 2e-7), 1000ε in
 * float, where 1e-9 would leave DXTV all rounding. */
#define RS_PARALLEL_SINE ((real)1e-9 > 1000 * RS_REAL_EPS ? (real)1e-9 : 1000 * RS_REAL_EPS)

rs_status rs_camera_check(const rs_camera_data *d, rs_camera_field *field, rs_error *e)
{
    static const struct { const char *name, *lecture; rs_camera_field f; } pts[] = {
        {"observer", "Po", RS_FIELD_OBSERVER},
        {"target", "Pa", RS_FIELD_TARGET},
        {"up", "UP", RS_FIELD_UP},
    };
    const vec3 *v[3] = {&d->Po, &d->Pa, &d->UP};
    for (int i = 0; i < 3; i++)
        if (!v3_isfinite(*v[i]))
            return bad(e, field, pts[i].f,
                       "%s %s = (%s, %s, %s) is not finite; give three finite numbers",
                       pts[i].name, pts[i].lecture, RS_G(v[i]->x), RS_G(v[i]->y), RS_G(v[i]->z));
    /* the scene parser refuses such numbers at their place; a camera given
     * otherwise must not reach |VV × UP| = ∞ and be called parallel */
    for (int i = 0; i < 3; i++)
        if (!(r_fabs(v[i]->x) <= RS_REAL_LIMIT && r_fabs(v[i]->y) <= RS_REAL_LIMIT &&
              r_fabs(v[i]->z) <= RS_REAL_LIMIT))
            return bad(e, field, pts[i].f,
                       "%s %s = (%s, %s, %s) is beyond ±%s, the largest a coordinate can be in %s "
                       "(the intersections raise lengths to the fourth power)",
                       pts[i].name, pts[i].lecture, RS_G(v[i]->x), RS_G(v[i]->y), RS_G(v[i]->z),
                       RS_G(RS_REAL_LIMIT), RS_REAL_NAME);
    if (!isfinite(d->alpha) || !(d->alpha > 0 && d->alpha < 180))
        return bad(e, field, RS_FIELD_ANGLE,
                   "angle alpha = %s is outside (0°, 180°): no virtual screen has that width; "
                   "use e.g. angle 60",
                   RS_G(d->alpha));
    if (d->Tx < 1 || d->Tx > RS_SCREEN_MAX || d->Ty < 1 || d->Ty > RS_SCREEN_MAX) {
        int x_bad = d->Tx < 1 || d->Tx > RS_SCREEN_MAX;
        return bad(e, field, RS_FIELD_SCREEN, "screen %s = %d is outside 1..%d; use e.g. screen 320 240",
                   x_bad ? "Tx" : "Ty", x_bad ? d->Tx : d->Ty, RS_SCREEN_MAX);
    }
    vec3 VV = v3_sub(d->Pa, d->Po);
    if (VV.x == 0 && VV.y == 0 && VV.z == 0)
        return bad(e, field, RS_FIELD_TARGET,
                   "observer Po = target Pa = (%s, %s, %s), so VV = Pa - Po = 0 points nowhere; "
                   "move the target away from the observer",
                   RS_G(d->Po.x), RS_G(d->Po.y), RS_G(d->Po.z));
    real lup = v3_len(d->UP);
    if (lup == 0)
        return bad(e, field, RS_FIELD_UP, "up UP = (0, 0, 0) has no direction; use e.g. up 0 1 0");
    if (!(v3_len(v3_cross(VV, d->UP)) > RS_PARALLEL_SINE * v3_len(VV) * lup))
        return bad(e, field,
                   d->UP.x == 0 && d->UP.y == 1 && d->UP.z == 0 ? RS_FIELD_TARGET : RS_FIELD_UP,
                   "VV = Pa - Po = (%s, %s, %s) is parallel to UP = (%s, %s, %s), so VV × UP = 0 "
                   "and DXTV is undefined; move the target sideways or choose another 'up'",
                   RS_G(VV.x), RS_G(VV.y), RS_G(VV.z), RS_G(d->UP.x), RS_G(d->UP.y), RS_G(d->UP.z));
    /* Every ray V = VV + offsets on the screen, of half-width W/2 = |VV|·tan(alpha/2) and
     * half-height at most that times max(1, Ty/Tx) (either reading), is at most as long
     * as a corner's: the formulas stay finite for |V| ≤ 8·RS_REAL_LIMIT (precision.h). */
    const real t = r_tan(d->alpha * RS_PI / 360), m = d->Ty > d->Tx ? (real)d->Ty / (real)d->Tx : 1;
    const real Vmax = v3_len(VV) * (1 + t * r_sqrt(1 + m * m));
    if (!(Vmax <= 8 * RS_REAL_LIMIT))
        return bad(e, field, RS_FIELD_ANGLE,
                   "the rays V reach |V| = %s at the screen's corners, beyond %s, the longest a "
                   "ray can be in %s (8 times its largest number); narrow the angle or bring the "
                   "target nearer",
                   RS_G(Vmax), RS_G(8 * RS_REAL_LIMIT), RS_REAL_NAME);
    if (field)
        *field = RS_FIELD_NONE;
    return RS_OK;
}

rs_status rs_camera_build(rs_camera *c, const rs_camera_data *d, rs_reading r, rs_error *e)
{
    rs_status st = rs_camera_check(d, NULL, e);
    if (st != RS_OK)
        return st;
    memset(c, 0, sizeof *c);
    c->d = *d;
    c->reading = r;
    const real Tx = (real)d->Tx, Ty = (real)d->Ty;

    /* Vetor de Visão: VV = ALVO − OBS, deliberately not unit length. */
    c->VV = v3_sub(d->Pa, d->Po);

    /* Width of the virtual screen from the angle; the printed "width (= height)"
     * is the square-screen slip, the fix keeps the physical screen's aspect. */
    c->W = 2 * v3_len(c->VV) * r_tan(d->alpha * RS_PI / 360);
    c->H = (r.errata & RS_SLIP_SQUARE_SCREEN) ? c->W : c->W * Ty / Tx;
    c->RX = c->W / Tx;
    c->RY = c->H / Ty;

    /* Vetores-deslocamento na tela virtual. DXTV × VV points up when UP does, so
     * the printed DYTV moves V up the picture; VV × DXTV is the fix, pointing down. */
    c->DXTV = v3_norm(v3_cross(c->VV, d->UP));
    c->DYTV = (r.errata & RS_SLIP_UPSIDE_DOWN) ? v3_norm(v3_cross(c->DXTV, c->VV))
                                               : v3_norm(v3_cross(c->VV, c->DXTV));

    /* Vetores-deslocamento na tela física. */
    c->DXTF = v3_scale(c->DXTV, c->RX);
    c->DYTF = v3_scale(c->DYTV, c->RY);

    /* Vetor inicial: VV0 is the corner of the screen (top-left when DYTF points down). */
    c->VV1 = v3_sub(c->VV, v3_scale(c->DXTF, Tx / 2));
    c->VV0 = v3_sub(c->VV1, v3_scale(c->DYTF, Ty / 2));

    /* The printed loop starts at V = VV0, a grid corner; pixel centres are half
     * a pixel in along both displacements. */
    c->S = (r.errata & RS_SLIP_CORNER_RAYS)
               ? c->VV0
               : v3_add(c->VV0, v3_add(v3_scale(c->DXTF, (real)0.5), v3_scale(c->DYTF, (real)0.5)));
    return RS_OK;
}

/* Start of row y. Under the row-reset slip the printed end-of-row code keeps
 * V.y and V.z at the end of the row (Tx additions of DXTF) and sets V.x back
 * to the first ray's x before adding DYTF, so each row drifts by Tx·DXTF in y
 * and z and only ever carries one DYTF in x. */
vec3 rs_camera_row_start(const rs_camera *c, int y)
{
    if (!(c->reading.errata & RS_SLIP_ROW_RESET))
        return v3_add(c->S, v3_scale(c->DYTF, (real)y));
    const real Y = (real)y, T = (real)c->d.Tx;
    return v3(c->S.x + (y > 0 ? c->DYTF.x : 0), c->S.y + Y * (T * c->DXTF.y + c->DYTF.y),
              c->S.z + Y * (T * c->DXTF.z + c->DYTF.z));
}

vec3 rs_camera_ray(const rs_camera *c, int x, int y)
{
    return v3_add(rs_camera_row_start(c, y), v3_scale(c->DXTF, (real)x));
}

vec3 rs_camera_next_row(const rs_camera *c, vec3 V_end, vec3 start)
{
    if (c->reading.errata & RS_SLIP_ROW_RESET) {
        /* V.x = VV0.x ;  then  V = V + DYTF, exactly as printed. */
        V_end.x = c->S.x;
        return v3_add(V_end, c->DYTF);
    }
    return v3_add(start, c->DYTF);
}

vec3 rs_camera_next_row_step(const rs_camera *c, vec3 V_end, vec3 start, vec3 *comp)
{
    if (c->reading.stepping != RS_STEPPING_KAHAN || (c->reading.errata & RS_SLIP_ROW_RESET))
        return rs_camera_next_row(c, V_end, start);
    return rs_kahan_add(start, c->DYTF, comp);
}


void rs_walk_begin(rs_walk *w, const rs_camera *c)
{
    w->c = c;
    w->x = w->y = 0;
    w->V = w->start = c->S;
    w->comp = w->comp_row = v3(0, 0, 0);
}

void rs_walk_next(rs_walk *w)
{
    const rs_camera *c = w->c;
    const int incremental = c->reading.stepping != RS_STEPPING_DIRECT;
    /* V = V + DXTF: one point to the right */
    if (incremental)
        w->V = rs_camera_step(c, w->V, &w->comp);
    if (++w->x < c->d.Tx) {
        if (!incremental)
            w->V = rs_camera_ray(c, w->x, w->y);
        return;
    }
    /* back to the start of the line, then V = V + DYTF: one point down */
    w->x = 0;
    w->y++;
    if (incremental) {
        w->V = w->start = rs_camera_next_row_step(c, w->V, w->start, &w->comp_row);
        w->comp = v3(0, 0, 0);
    } else if (w->y < c->d.Ty) {
        w->V = rs_camera_ray(c, 0, w->y);
    }
}
