/*
 * raystep/student.h — the lecture's ray caster, as functions a student writes.
 *
 * Plain C11, doubles only, nothing of raystep's own: a file that includes
 * this header compiles with any C compiler, links into the student's own
 * program, and is what `raystep check STUDENT.c` compiles and steps against
 * the lecture's reference, one quantity at a time (docs/students.md).
 *
 * The names are the lecture's: Po, Pa, alpha, Tx, Ty, UP, VV, DXTV, DYTV,
 * the virtual screen's W and H, RX, RY, DXTF, DYTF, VV1, VV0, V, P, s.
 * Every function below is the student's to write (students/starter.c).
 */
#ifndef RAYSTEP_STUDENT_H
#define RAYSTEP_STUDENT_H

/* A point or a direction in scene space, the lecture's (X, Y, Z). */
typedef struct vec3 {
    double x, y, z;
} vec3;

/* The sphere's equation a·s² + b·s + c = 0 for the line P + s·V. */
typedef struct quadratic {
    double a, b, c; /* a = V·V, b = 2·V·(P − C), c = (P − C)·(P − C) − r² */
    double delta;   /* the discriminant Δ = b² − 4ac */
    double s[2];    /* the real roots, the smaller first (as many as returned) */
} quadratic;

/* The plane's equation a·s + b = 0 for the line P + s·V. */
typedef struct linear {
    double a, b; /* a = N·V, b = N·(P − Q) */
    double s;    /* the root −b/a */
} linear;

/* An object of the scene: a sphere (centre C, radius r) or a plane (a point
 * Q on it and its unit normal N). */
enum { OBJ_SPHERE, OBJ_PLANE };
typedef struct object {
    int kind;     /* OBJ_SPHERE or OBJ_PLANE */
    vec3 C;       /* sphere: centre */
    double r;     /* sphere: radius */
    vec3 Q, N;    /* plane: a point, the unit normal */
} object;

/* ---- the camera, before the scan loop ------------------------------------ */
vec3 calc_VV(vec3 Po, vec3 Pa);                 /* VV = Pa − Po (not unit length) */
vec3 calc_DXTV(vec3 VV, vec3 UP);               /* DXTV: one unit right on the virtual screen */
vec3 calc_DYTV(vec3 VV, vec3 DXTV);             /* DYTV: one unit down on the virtual screen */
void calc_screen(vec3 VV, double alpha, int Tx, int Ty, double *W, double *H);
                                                /* the virtual screen's width W and height H;
                                                   alpha is the horizontal angle, in degrees */
void calc_RX_RY(double W, double H, int Tx, int Ty, double *RX, double *RY);
                                                /* virtual units per physical pixel */
vec3 calc_DXTF(vec3 DXTV, double RX);           /* DXTF: one physical pixel right */
vec3 calc_DYTF(vec3 DYTV, double RY);           /* DYTF: one physical pixel down */
vec3 calc_VV1(vec3 VV, vec3 DXTF, int Tx);      /* VV1: VV moved to the left edge */
vec3 calc_VV0(vec3 VV1, vec3 DYTF, int Ty);     /* VV0: the initial vector, top-left corner */

/* ---- the scan loop --------------------------------------------------------- */
/* Calls cast(x, y, V) once for every pixel, row by row from the top (y = 0),
 * each row from the left (x = 0), with V the ray of pixel (x, y): stepped
 * by additions as the lecture prints it, or computed directly. cast stands
 * for the lecture's "if (intersec(V)) putpixel(x, y, cor)". */
void scan(vec3 VV0, vec3 DXTF, vec3 DYTF, int Tx, int Ty, void (*cast)(int x, int y, vec3 V));

/* ---- intersec: the line P + s·V and the objects ----------------------------- */
int intersec_sphere(vec3 P, vec3 V, vec3 C, double r, quadratic *q);
                                                /* fills q; returns the number of real roots
                                                   (0, 1 or 2) stored in q->s */
int intersec_plane(vec3 P, vec3 V, vec3 Q, vec3 N, linear *l);
                                                /* fills l; returns 1, or 0 when N·V = 0 */
int nearest_s(int n, const double *s, double *s_near);
                                                /* of n roots, the smaller first: the one
                                                   the ray hits; returns 0 if none is */
vec3 hit_point(vec3 P, vec3 V, double s);       /* the point P + s·V */
int intersec(vec3 P, vec3 V, const object *objects, int n, double *s);
                                                /* the object the ray hits first: its index,
                                                   with its s, or −1 when it hits none */

#endif
