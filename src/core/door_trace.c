/*
 * door_trace.c — core: one pixel's derivation for `raystep trace`, in this
 * precision's own numbers (trace_report.h), and their digits.
 *
 * The stepper is run to the pixel's first sub-step and then through it, so
 * that the rays counted are this one derivation's, and what it recorded is
 * copied out number for number: the command that prints it is compiled
 * once and asks for the digits it shows through rs_door_trace_num. A core
 * is opened in two steps, the scene and then its debugger, so that the
 * command says the scene's warnings before a camera's error.
 */
#include "door_trace.h"

#include <stdlib.h>
#include <string.h>

#include "num.h"
#include "tree_build.h"

/* Digits of the substituted equations' numbers in a JSON trace: every
 * digit of this precision, and at least as many as round-trip a double. */
#define EQ_DIGITS (RS_REAL_DIG > 17 ? RS_REAL_DIG : 17)
#define EQ_BUF 4096

/* v exactly as hi + lo: a long double holds float, double and long double
 * whole, and quad's 113 bits in two. */
static rs_tnum tnum(real v)
{
    rs_tnum t;
    t.hi = (long double)v;
    t.lo = (long double)(v - (real)t.hi);
    return t;
}

static rs_tvec tvec(vec3 v)
{
    rs_tvec t = {tnum(v.x), tnum(v.y), tnum(v.z)};
    return t;
}

const char *rs_door_trace_num(const rs_tnum *v, int digits, char *buf, size_t n)
{
    /* lo = 0 is left out of the sum, which would turn −0 into +0 */
    const real r = v->lo != 0 ? (real)v->hi + (real)v->lo : (real)v->hi;
    return rs_num_format(r, digits, buf, n);
}

static void free_record(rs_trace_rec *o)
{
    free(o->substituted);
    for (int i = 0; i < o->nderive; i++)
        free(o->derive[i]);
    o->substituted = NULL;
    o->nderive = 0;
}

/* Copies record t, its equation and the lines of its derivation whose terms
 * it has, expanded with `digits` digits. */
static rs_status copy_record(const rs_trace_object *t, int digits, rs_trace_rec *o, rs_error *e)
{
    memset(o, 0, sizeof *o);
    o->substituted = malloc(EQ_BUF);
    if (!o->substituted)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
    rs_trace_expand(t, t->substituted, digits, o->substituted, EQ_BUF);
    for (const rs_derive_line *d = t->derive; d && d->form && o->nderive < RS_DERIVE_LINES; d++) {
        char *line = malloc(EQ_BUF);
        if (!line) {
            free_record(o);
            return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
        }
        if (rs_trace_expand(t, d->form, digits, line, EQ_BUF) > 0) {
            free(line); /* a term this ray did not reach */
            continue;
        }
        o->derive_note[o->nderive] = d->note;
        o->derive[o->nderive++] = line;
    }
    o->object = t->object;
    o->kind = t->kind, o->method = t->method, o->equation = t->equation, o->why = t->why;
    o->nterms = t->nterms;
    for (int i = 0; i < t->nterms; i++) {
        o->terms[i].name = t->terms[i].name;
        o->terms[i].dim = t->terms[i].dim;
        for (int j = 0; j < t->terms[i].dim; j++) /* a scalar's v[1], v[2] are not set */
            o->terms[i].v[j] = tnum(t->terms[i].v[j]);
    }
    o->nroots = t->nroots;
    for (int i = 0; i < t->nroots; i++)
        o->roots[i] = tnum(t->roots[i]);
    o->chosen = t->chosen;
    o->hit = t->hit;
    o->s = tnum(t->s);
    o->point = tvec(t->point);
    o->normal = tvec(t->normal);
    return RS_OK;
}

static void copy_secondary(const rs_secondary *r, rs_trace_sec *o)
{
    o->kind = r->kind;
    o->depth = r->depth, o->sample = r->sample, o->from = r->from, o->light = r->light;
    o->origin = tvec(r->origin), o->dir = tvec(r->dir);
    o->hit = r->hit;
    o->s = tnum(r->s), o->smax = tnum(r->smax);
    o->tir = r->tir;
    o->n1 = tnum(r->n1), o->n2 = tnum(r->n2);
}

/* Rays of b that a does not have, kind by kind. */
static rs_ray_counts counts_since(rs_ray_counts a, rs_ray_counts b)
{
    rs_ray_counts d = {b.primary - a.primary, b.shadow - a.shadow, b.reflection - a.reflection,
                       b.refraction - a.refraction};
    return d;
}

rs_status rs_door_trace_build(rs_core *c, rs_reading r, rs_formula f, rs_error *e)
{
    const rs_status st = rs_debugger_init_cancel(&c->dbg, &c->scene, r, f, NULL, e);
    if (st == RS_OK)
        rs_door_core_sync(c);
    return st;
}

rs_status rs_door_trace_pixel(rs_core *c, int x, int y, int eq_digits, rs_trace_report *o,
                              rs_error *e)
{
    rs_stepper *st = &c->dbg.st;
    memset(o, 0, sizeof *o);
    const long long end = rs_stepper_pixel_end(st, x, y);
    rs_stepper_seek(st, rs_stepper_pixel_begin(st, x, y));
    const rs_ray_counts before = st->counts;
    rs_stepper_seek(st, end);
    rs_door_core_sync(c);
    const rs_camera *cam = &st->cam;
    o->digits = RS_REAL_DIG;
    o->reading = cam->reading;
    o->formula = st->formula;
    o->Po = tvec(cam->d.Po), o->Pa = tvec(cam->d.Pa), o->UP = tvec(cam->d.UP);
    o->alpha = tnum(cam->d.alpha);
    o->Tx = cam->d.Tx, o->Ty = cam->d.Ty;
    o->VV = tvec(cam->VV), o->DXTV = tvec(cam->DXTV), o->DYTV = tvec(cam->DYTV);
    o->W = tnum(cam->W), o->H = tnum(cam->H), o->RX = tnum(cam->RX), o->RY = tnum(cam->RY);
    o->DXTF = tvec(cam->DXTF), o->DYTF = tvec(cam->DYTF);
    o->VV1 = tvec(cam->VV1), o->VV0 = tvec(cam->VV0);
    o->V = tvec(st->V);
    o->winner = st->winner;
    o->color = st->color;
    o->rays = counts_since(before, st->counts);
    o->nsec = st->nsec;
    for (int i = 0; i < st->nsec && i < RS_SECONDARY_MAX; i++)
        copy_secondary(&st->sec[i], &o->sec[i]);
    o->tree = malloc(sizeof *o->tree);
    if (!o->tree)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
    rs_tree_current(st, o->tree);
    const int n = st->scene->nobjects;
    o->objects = calloc((size_t)n + 1, sizeof *o->objects);
    if (!o->objects) {
        rs_door_trace_free(o);
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
    }
    const int digits = eq_digits > 0 ? eq_digits : EQ_DIGITS;
    for (int k = 0; k < n; k++, o->nobjects++)
        if (copy_record(&st->trace[k], digits, &o->objects[k], e) != RS_OK) {
            rs_door_trace_free(o);
            return RS_ERR_NOMEM;
        }
    return RS_OK;
}

void rs_door_trace_free(rs_trace_report *o)
{
    for (int k = 0; k < o->nobjects; k++)
        free_record(&o->objects[k]);
    free(o->objects);
    o->objects = NULL;
    free(o->tree);
    o->tree = NULL;
    o->nobjects = 0;
}
