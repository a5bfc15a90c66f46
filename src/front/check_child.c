/*
 * check_child.c — front: the child's side of `raystep check`: the student's
 * shared object loaded, its functions called in the lecture's order, each
 * value written to raystep as a record (check.h).
 *
 * The camera is the student's own chain (each function gets what the
 * student's earlier ones computed), as the student's program would run;
 * intersec's functions get the ray V that the student's scan made, and the
 * reference is computed on that same V (core/door_check.c), so a mistake in
 * the camera does not hide one in intersec's formulas.
 */
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "raystep/student.h"

/* The student's functions, found by name. */
typedef struct student_fns {
    vec3 (*VV)(vec3, vec3);
    vec3 (*DXTV)(vec3, vec3);
    vec3 (*DYTV)(vec3, vec3);
    void (*screen)(vec3, double, int, int, double *, double *);
    void (*RX_RY)(double, double, int, int, double *, double *);
    vec3 (*DXTF)(vec3, double);
    vec3 (*DYTF)(vec3, double);
    vec3 (*VV1)(vec3, vec3, int);
    vec3 (*VV0)(vec3, vec3, int);
    void (*scan)(vec3, vec3, vec3, int, int, void (*)(int, int, vec3));
    int (*sphere)(vec3, vec3, vec3, double, quadratic *);
    int (*plane)(vec3, vec3, vec3, vec3, linear *);
    int (*nearest)(int, const double *, double *);
    vec3 (*point)(vec3, vec3, double);
    int (*intersec)(vec3, vec3, const object *, int, double *);
} student_fns;

/* The scan calls back through a plain function pointer with no context, so
 * what cast needs lives here, for the one run of the child process. */
static struct {
    student_fns f;
    int fd;
    rs_chk_where *at;
    vec3 Po;
    object *objects;
    int n;
    int Tx;
    rs_chk_rec buf[256];
    int nbuf;
} C;

static void flush(void)
{
    const char *p = (const char *)C.buf;
    size_t left = (size_t)C.nbuf * sizeof C.buf[0];
    while (left > 0) {
        ssize_t w = write(C.fd, p, left);
        if (w <= 0)
            _exit(4); /* raystep has stopped listening */
        p += w;
        left -= (size_t)w;
    }
    C.nbuf = 0;
}

static void put(int q, int x, int y, int obj, int n, double a, double b, double c)
{
    if (C.nbuf == (int)(sizeof C.buf / sizeof C.buf[0]))
        flush();
    rs_chk_rec *r = &C.buf[C.nbuf++];
    memset(r, 0, sizeof *r);
    r->q = q, r->x = x, r->y = y, r->obj = obj, r->n = n;
    r->v[0] = a, r->v[1] = b, r->v[2] = c;
}

static void put_v(int q, int x, int y, int obj, vec3 v) { put(q, x, y, obj, 0, v.x, v.y, v.z); }

/* Says where the child is before each call into the student's code. */
static void at(int q, int x, int y, int obj)
{
    C.at->q = q, C.at->x = x, C.at->y = y, C.at->obj = obj;
}

static vec3 v3d(const double *a) { vec3 v = {a[0], a[1], a[2]}; return v; }

/* One object's steps for the ray V: the equation and roots, the chosen s,
 * the point there. */
static void object_steps(int x, int y, int k, vec3 V)
{
    const object *o = &C.objects[k];
    double roots[2] = {0, 0}, s = 0;
    int n;
    at(RS_Q_A, x, y, k);
    if (o->kind == OBJ_SPHERE) {
        quadratic q = {0, 0, 0, 0, {0, 0}};
        n = C.f.sphere(C.Po, V, o->C, o->r, &q);
        put(RS_Q_A, x, y, k, 0, q.a, 0, 0);
        put(RS_Q_B, x, y, k, 0, q.b, 0, 0);
        put(RS_Q_C, x, y, k, 0, q.c, 0, 0);
        put(RS_Q_DELTA, x, y, k, 0, q.delta, 0, 0);
        n = n < 0 ? 0 : n > 2 ? 2 : n;
        roots[0] = q.s[0], roots[1] = q.s[1];
    } else {
        linear l = {0, 0, 0};
        n = C.f.plane(C.Po, V, o->Q, o->N, &l) ? 1 : 0;
        put(RS_Q_A, x, y, k, 0, l.a, 0, 0);
        put(RS_Q_B, x, y, k, 0, l.b, 0, 0);
        roots[0] = l.s;
    }
    put(RS_Q_ROOTS, x, y, k, n, roots[0], n > 1 ? roots[1] : 0, 0);
    at(RS_Q_S, x, y, k);
    int found = C.f.nearest(n, roots, &s) ? 1 : 0;
    put(RS_Q_S, x, y, k, found, found ? s : 0, 0, 0);
    if (found) {
        at(RS_Q_POINT, x, y, k);
        put_v(RS_Q_POINT, x, y, k, C.f.point(C.Po, V, s));
    }
}

/* The scan's callback: the lecture's "if (intersec(V)) putpixel(x, y, cor)". */
static void cast(int x, int y, vec3 V)
{
    put_v(RS_Q_V, x, y, -1, V);
    for (int k = 0; k < C.n; k++)
        object_steps(x, y, k, V);
    double s = 0;
    at(RS_Q_NEAREST, x, y, -1);
    int k = C.f.intersec(C.Po, V, C.objects, C.n, &s);
    put(RS_Q_NEAREST, x, y, -1, k < 0 ? -1 : k, k < 0 ? 0 : s, 0, 0);
    flush();
    /* back in the student's scan, on its way to the next pixel */
    if (x + 1 < C.Tx)
        at(RS_Q_V, x + 1, y, -1);
    else
        at(RS_Q_V, 0, y + 1, -1);
}

/* Looks every function up; names the first one missing in where->msg. */
static int find(void *h, student_fns *f, rs_chk_where *where)
{
    static const char *const names[] = {
        "calc_VV", "calc_DXTV", "calc_DYTV", "calc_screen", "calc_RX_RY", "calc_DXTF",
        "calc_DYTF", "calc_VV1", "calc_VV0", "scan", "intersec_sphere", "intersec_plane",
        "nearest_s", "hit_point", "intersec"};
    void *p[sizeof names / sizeof names[0]];
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (!(p[i] = dlsym(h, names[i]))) {
            snprintf(where->msg, sizeof where->msg, "%s", names[i]);
            return 0;
        }
    /* POSIX lets a data pointer from dlsym become a function pointer; memcpy
     * says so without the cast ISO C does not define. */
    memcpy(&f->VV, &p[0], sizeof p[0]);
    memcpy(&f->DXTV, &p[1], sizeof p[0]);
    memcpy(&f->DYTV, &p[2], sizeof p[0]);
    memcpy(&f->screen, &p[3], sizeof p[0]);
    memcpy(&f->RX_RY, &p[4], sizeof p[0]);
    memcpy(&f->DXTF, &p[5], sizeof p[0]);
    memcpy(&f->DYTF, &p[6], sizeof p[0]);
    memcpy(&f->VV1, &p[7], sizeof p[0]);
    memcpy(&f->VV0, &p[8], sizeof p[0]);
    memcpy(&f->scan, &p[9], sizeof p[0]);
    memcpy(&f->sphere, &p[10], sizeof p[0]);
    memcpy(&f->plane, &p[11], sizeof p[0]);
    memcpy(&f->nearest, &p[12], sizeof p[0]);
    memcpy(&f->point, &p[13], sizeof p[0]);
    memcpy(&f->intersec, &p[14], sizeof p[0]);
    return 1;
}

int rs_chk_child(const char *so, const rs_chk_scene *sc, int fd, rs_chk_where *where)
{
    static object objects[RS_CHK_OBJECTS];
    C.fd = fd;
    C.at = where;
    at(-1, -1, -1, -1);
    void *h = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        snprintf(where->msg, sizeof where->msg, "%s", dlerror());
        return 3;
    }
    if (!find(h, &C.f, where))
        return 5;
    for (int k = 0; k < sc->nobjects; k++) {
        objects[k].kind = sc->o[k].kind ? OBJ_PLANE : OBJ_SPHERE;
        objects[k].C = v3d(sc->o[k].C);
        objects[k].r = sc->o[k].r;
        objects[k].Q = v3d(sc->o[k].Q);
        objects[k].N = v3d(sc->o[k].N);
    }
    C.objects = objects;
    C.n = sc->nobjects;
    C.Po = v3d(sc->Po);
    const vec3 Pa = v3d(sc->Pa), UP = v3d(sc->UP);
    const int Tx = sc->Tx, Ty = sc->Ty;
    C.Tx = Tx;

    /* The camera, each step from the student's own earlier ones. */
    at(RS_Q_VV, -1, -1, -1);
    const vec3 VV = C.f.VV(C.Po, Pa);
    put_v(RS_Q_VV, -1, -1, -1, VV);
    at(RS_Q_DXTV, -1, -1, -1);
    const vec3 DXTV = C.f.DXTV(VV, UP);
    put_v(RS_Q_DXTV, -1, -1, -1, DXTV);
    at(RS_Q_DYTV, -1, -1, -1);
    const vec3 DYTV = C.f.DYTV(VV, DXTV);
    put_v(RS_Q_DYTV, -1, -1, -1, DYTV);
    double W = 0, H = 0, RX = 0, RY = 0;
    at(RS_Q_W, -1, -1, -1);
    C.f.screen(VV, sc->alpha, Tx, Ty, &W, &H);
    put(RS_Q_W, -1, -1, -1, 0, W, 0, 0);
    put(RS_Q_H, -1, -1, -1, 0, H, 0, 0);
    at(RS_Q_RX, -1, -1, -1);
    C.f.RX_RY(W, H, Tx, Ty, &RX, &RY);
    put(RS_Q_RX, -1, -1, -1, 0, RX, 0, 0);
    put(RS_Q_RY, -1, -1, -1, 0, RY, 0, 0);
    at(RS_Q_DXTF, -1, -1, -1);
    const vec3 DXTF = C.f.DXTF(DXTV, RX);
    put_v(RS_Q_DXTF, -1, -1, -1, DXTF);
    at(RS_Q_DYTF, -1, -1, -1);
    const vec3 DYTF = C.f.DYTF(DYTV, RY);
    put_v(RS_Q_DYTF, -1, -1, -1, DYTF);
    at(RS_Q_VV1, -1, -1, -1);
    const vec3 VV1 = C.f.VV1(VV, DXTF, Tx);
    put_v(RS_Q_VV1, -1, -1, -1, VV1);
    at(RS_Q_VV0, -1, -1, -1);
    const vec3 VV0 = C.f.VV0(VV1, DYTF, Ty);
    put_v(RS_Q_VV0, -1, -1, -1, VV0);
    flush();

    /* The scan loop, the student's, with cast for every pixel. */
    at(RS_Q_V, 0, 0, -1);
    C.f.scan(VV0, DXTF, DYTF, Tx, Ty, cast);
    put(RS_Q_END, -1, -1, -1, 0, 0, 0, 0);
    flush();
    return 0;
}
