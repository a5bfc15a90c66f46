/*
 * starter.c — the lecture's ray caster, to be written by you.
 *
 * Each function marked TODO is one step of the lecture; the comment above
 * it says what it computes. Check your work, one quantity at a time,
 * against the lecture's reference:
 *
 *     raystep check starter.c                      (the lecture's scene)
 *     raystep check starter.c scenes/shapes.scene  (another one)
 *
 * raystep reports the first number that differs, at which step and pixel,
 * and the lecture's formula for it. The declarations, and what each
 * argument means, are in raystep/student.h; docs/students.md is the
 * assignment. Keep to C11 and <math.h>: the file must not write files,
 * start processes or keep state between calls.
 */
#include <math.h>

#include <raystep/student.h>

/* VV, the view vector: from the observer Po to the target Pa. */
vec3 calc_VV(vec3 Po, vec3 Pa)
{
    vec3 VV = {0, 0, 0}; /* TODO */
    (void)Po, (void)Pa;
    return VV;
}

/* DXTV: the unit vector one step right on the virtual screen, across VV
 * and UP (a cross product, normalised). */
vec3 calc_DXTV(vec3 VV, vec3 UP)
{
    vec3 DXTV = {0, 0, 0}; /* TODO */
    (void)VV, (void)UP;
    return DXTV;
}

/* DYTV: the unit vector one step down the virtual screen, across VV and
 * DXTV. Row 0 of the picture is its top. */
vec3 calc_DYTV(vec3 VV, vec3 DXTV)
{
    vec3 DYTV = {0, 0, 0}; /* TODO */
    (void)VV, (void)DXTV;
    return DYTV;
}

/* The virtual screen's width W, from |VV| and the horizontal angle alpha
 * (degrees), and its height H, so that a pixel is square. */
void calc_screen(vec3 VV, double alpha, int Tx, int Ty, double *W, double *H)
{
    *W = 0; /* TODO */
    *H = 0; /* TODO */
    (void)VV, (void)alpha, (void)Tx, (void)Ty;
}

/* RX and RY: virtual units per physical pixel, across and down. */
void calc_RX_RY(double W, double H, int Tx, int Ty, double *RX, double *RY)
{
    *RX = 0; /* TODO */
    *RY = 0; /* TODO */
    (void)W, (void)H, (void)Tx, (void)Ty;
}

/* DXTF: one physical pixel to the right. */
vec3 calc_DXTF(vec3 DXTV, double RX)
{
    vec3 DXTF = {0, 0, 0}; /* TODO */
    (void)DXTV, (void)RX;
    return DXTF;
}

/* DYTF: one physical pixel down. */
vec3 calc_DYTF(vec3 DYTV, double RY)
{
    vec3 DYTF = {0, 0, 0}; /* TODO */
    (void)DYTV, (void)RY;
    return DYTF;
}

/* VV1: VV moved half the screen to the left. */
vec3 calc_VV1(vec3 VV, vec3 DXTF, int Tx)
{
    vec3 VV1 = {0, 0, 0}; /* TODO */
    (void)VV, (void)DXTF, (void)Tx;
    return VV1;
}

/* VV0: VV1 moved half the screen up: the top-left corner of the screen. */
vec3 calc_VV0(vec3 VV1, vec3 DYTF, int Ty)
{
    vec3 VV0 = {0, 0, 0}; /* TODO */
    (void)VV1, (void)DYTF, (void)Ty;
    return VV0;
}

/* The scan loop: cast(x, y, V) for every pixel, row by row from the top,
 * V through the centre of pixel (x, y). */
void scan(vec3 VV0, vec3 DXTF, vec3 DYTF, int Tx, int Ty, void (*cast)(int x, int y, vec3 V))
{
    /* TODO: two loops, y outside, x inside */
    (void)VV0, (void)DXTF, (void)DYTF, (void)Tx, (void)Ty, (void)cast;
}

/* The sphere of centre C and radius r against the line P + s·V: the
 * coefficients of a·s² + b·s + c = 0, its discriminant, and its real roots,
 * the smaller first. Returns how many roots there are. */
int intersec_sphere(vec3 P, vec3 V, vec3 C, double r, quadratic *q)
{
    q->a = q->b = q->c = q->delta = 0; /* TODO */
    (void)P, (void)V, (void)C, (void)r;
    return 0;
}

/* The plane through Q with unit normal N against the line P + s·V:
 * a·s + b = 0 and its root. Returns 0 when the line runs along the plane. */
int intersec_plane(vec3 P, vec3 V, vec3 Q, vec3 N, linear *l)
{
    l->a = l->b = l->s = 0; /* TODO */
    (void)P, (void)V, (void)Q, (void)N;
    return 0;
}

/* Of the n roots s[0] ≤ s[1] ≤ ..., the one where the ray meets the object:
 * in front of the observer, and nearest. Returns 0 if there is none. */
int nearest_s(int n, const double *s, double *s_near)
{
    *s_near = 0; /* TODO */
    (void)n, (void)s;
    return 0;
}

/* The point of the line at parameter s. */
vec3 hit_point(vec3 P, vec3 V, double s)
{
    vec3 point = {0, 0, 0}; /* TODO */
    (void)P, (void)V, (void)s;
    return point;
}

/* intersec(V): the object of the n that the ray P + s·V hits first; its
 * index, and its s in *s; −1 if the ray hits none. */
int intersec(vec3 P, vec3 V, const object *objects, int n, double *s)
{
    /* TODO: intersec_sphere or intersec_plane, then nearest_s, for each object */
    (void)P, (void)V, (void)objects, (void)n, (void)s;
    return -1;
}
