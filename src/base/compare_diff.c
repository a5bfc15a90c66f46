/*
 * compare_diff.c — base: two readings of one scene compared pixel by pixel
 * (compare_diff.h), whatever the precisions of their cores.
 *
 * Every number crosses the door exactly, as hi + lo (precision.h's
 * rs_sample, trace_report.h's rs_tnum), so the comparison is made here,
 * compiled once, without losing what either precision holds.
 */
#include "base/compare_diff.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/trace_report.h"

/* 1 if a and b are the same number once rounded to precision p, the
 * narrower of their two: each side's own value is exact in its precision,
 * so rounding the wider one to p is what the narrower could have held.
 * (A quad rounded to float goes through long double first; the double
 * rounding that can make is below float's half unit, at exact ties only.) */
static int same_num(long double ahi, long double alo, long double bhi, long double blo, int p)
{
    if (isnan(ahi) || isnan(bhi))
        return isnan(ahi) && isnan(bhi);
    switch (p) {
    case RS_PREC_FLOAT: return (float)ahi == (float)bhi;
    case RS_PREC_DOUBLE: return (double)ahi == (double)bhi;
    case RS_PREC_LONG: return ahi == bhi;
    default: return ahi == bhi && alo == blo;
    }
}

static int narrower(rs_cmp_side a, rs_cmp_side b)
{
    return a.door->precision < b.door->precision ? a.door->precision : b.door->precision;
}

/* The bits of one pixel from both sides' colours and samples. */
static unsigned pixel_kind(uint32_t ca, uint32_t cb, const rs_sample *sa, const rs_sample *sb, int p)
{
    unsigned k = 0;
    if ((ca & 0xffffffu) != (cb & 0xffffffu))
        k |= RS_CMP_COLOUR;
    if (sa->object != sb->object)
        k |= RS_CMP_OBJECT;
    if ((sa->object >= 0) != (sb->object >= 0))
        k |= RS_CMP_HIT;
    else if (sa->object >= 0)
        for (int i = 0; i < 3; i++)
            if (!same_num(sa->X[i][0], sa->X[i][1], sb->X[i][0], sb->X[i][1], p)) {
                k |= RS_CMP_POINT;
                break;
            }
    return k;
}

rs_status rs_cmp_make(rs_cmp *d, rs_cmp_side a, rs_cmp_side b, int threads, rs_error *e)
{
    memset(d, 0, sizeof *d);
    d->first_x = d->first_y = -1;
    const rs_core_state *sa = a.door->state(a.core), *sb = b.door->state(b.core);
    if (sa->Tx != sb->Tx || sa->Ty != sb->Ty)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0,
                            "the two sides' screens differ: %d×%d and %d×%d", sa->Tx, sa->Ty,
                            sb->Tx, sb->Ty);
    const size_t n = (size_t)sa->Tx * (size_t)sa->Ty;
    uint32_t *px = malloc(2 * n * sizeof *px);
    rs_sample *smp = malloc(2 * n * sizeof *smp);
    d->kind = malloc(n ? n : 1);
    rs_status st = RS_OK;
    if (!px || !smp || !d->kind)
        st = rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for a comparison of %zu pixels", n);
    if (st == RS_OK)
        st = a.door->frame_pixels(a.core, threads, px, smp, e);
    if (st == RS_OK)
        st = b.door->frame_pixels(b.core, threads, px + n, smp + n, e);
    if (st == RS_OK) {
        const int p = narrower(a, b);
        d->Tx = sa->Tx, d->Ty = sa->Ty;
        for (size_t i = 0; i < n; i++) {
            const unsigned k = pixel_kind(px[i], px[n + i], &smp[i], &smp[n + i], p);
            d->kind[i] = (unsigned char)k;
            for (int j = 0; j < RS_CMP_KINDS; j++)
                d->count[j] += (k >> j) & 1u;
            if (k && d->differ++ == 0) {
                d->first_x = (int)(i % (size_t)d->Tx);
                d->first_y = (int)(i / (size_t)d->Tx);
            }
        }
    }
    free(smp);
    /* the left's colours stay, the right's go */
    uint32_t *left = st == RS_OK && n ? realloc(px, n * sizeof *px) : NULL;
    if (left)
        d->px = left;
    else
        free(px);
    if (st == RS_OK && n && !left)
        st = rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for a comparison of %zu pixels", n);
    if (st != RS_OK)
        rs_cmp_free(d);
    return st;
}

void rs_cmp_free(rs_cmp *d)
{
    free(d->kind);
    free(d->px);
    memset(d, 0, sizeof *d);
    d->first_x = d->first_y = -1;
}

unsigned rs_cmp_at(const rs_cmp *d, int x, int y)
{
    if (!d->kind || x < 0 || y < 0 || x >= d->Tx || y >= d->Ty)
        return 0;
    return d->kind[(size_t)y * (size_t)d->Tx + (size_t)x];
}

long long rs_cmp_count(const rs_cmp *d, unsigned mask)
{
    if (!d->kind)
        return 0;
    long long n = 0;
    const size_t N = (size_t)d->Tx * (size_t)d->Ty;
    for (size_t i = 0; i < N; i++)
        n += (d->kind[i] & mask) != 0;
    return n;
}

int rs_cmp_next(const rs_cmp *d, int x, int y, unsigned mask, int wrap, int *nx, int *ny)
{
    const long long N = (long long)d->Tx * d->Ty;
    if (!d->kind || N == 0)
        return 0;
    long long at = (long long)y * d->Tx + x; /* (−1, 0) is −1: just before the first */
    if (at < -1)
        at = -1;
    if (at >= N)
        at = N - 1;
    /* without wrap, the pixels after at; with it, then those up to at itself */
    const long long steps = wrap ? N : N - 1 - at;
    for (long long i = 1; i <= steps; i++) {
        const long long j = (at + i) % N;
        if (d->kind[j] & mask) {
            *nx = (int)(j % d->Tx);
            *ny = (int)(j / d->Tx);
            return 1;
        }
    }
    return 0;
}

/* ---- the first quantity that differs ---- */

/* One value of a pixel's derivation, in the lecture's order. */
typedef struct item {
    char name[RS_CMP_NAME];
    int is_num;  /* 1: v; 0: the whole number i */
    rs_tnum v;
    long i;
} item;

typedef struct items {
    item *at;
    int n, cap;
} items;

static int push(items *l, const char *name, int is_num, rs_tnum v, long i)
{
    if (l->n == l->cap) {
        const int cap = l->cap ? 2 * l->cap : 64;
        item *m = realloc(l->at, (size_t)cap * sizeof *m);
        if (!m)
            return 0;
        l->at = m, l->cap = cap;
    }
    item *it = &l->at[l->n++];
    snprintf(it->name, sizeof it->name, "%s", name);
    it->is_num = is_num, it->v = v, it->i = i;
    return 1;
}

static int num(items *l, const char *name, rs_tnum v) { return push(l, name, 1, v, 0); }

static int whole(items *l, const char *name, long i)
{
    const rs_tnum z = {0, 0};
    return push(l, name, 0, z, i);
}

static int vec(items *l, const char *name, rs_tvec v)
{
    char n[RS_CMP_NAME];
    const rs_tnum *c[3] = {&v.x, &v.y, &v.z};
    for (int i = 0; i < 3; i++) {
        snprintf(n, sizeof n, "%s.%c", name, "xyz"[i]);
        if (!num(l, n, *c[i]))
            return 0;
    }
    return 1;
}

/* Object k's record: its terms as its derivation names them, its roots,
 * whether it is hit and, at a hit, s, the point X and the normal N. */
static int record(items *l, int k, const rs_trace_rec *r)
{
    char n[RS_CMP_NAME];
    int ok = 1;
    for (int i = 0; ok && i < r->nterms; i++) {
        snprintf(n, sizeof n, "object[%d].%s", k, r->terms[i].name ? r->terms[i].name : "?");
        if (r->terms[i].dim == 3) {
            const rs_tvec v = {r->terms[i].v[0], r->terms[i].v[1], r->terms[i].v[2]};
            ok = vec(l, n, v);
        } else {
            ok = num(l, n, r->terms[i].v[0]);
        }
    }
    snprintf(n, sizeof n, "object[%d].roots", k);
    ok = ok && whole(l, n, r->nroots);
    for (int i = 0; ok && i < r->nroots; i++) {
        snprintf(n, sizeof n, "object[%d].root%d", k, i + 1);
        ok = num(l, n, r->roots[i]);
    }
    snprintf(n, sizeof n, "object[%d].hit", k);
    ok = ok && whole(l, n, r->hit);
    if (ok && r->hit) {
        snprintf(n, sizeof n, "object[%d].s", k);
        ok = num(l, n, r->s);
        snprintf(n, sizeof n, "object[%d].X", k);
        ok = ok && vec(l, n, r->point);
        snprintf(n, sizeof n, "object[%d].N", k);
        ok = ok && vec(l, n, r->normal);
    }
    return ok;
}

/* The parts of a pixel's derivation a walk lists (walk()). */
enum { PART_CAMERA = 1, PART_PIXEL = 2 };

/* The pixel's values in the lecture's order: with PART_CAMERA the data and
 * the camera built from them, with PART_PIXEL the pixel's own work (the
 * ray, each object's record, the winner and the colour). */
static int lecture_order(items *l, const rs_trace_report *t, unsigned parts)
{
    int ok = 1;
    if (parts & PART_CAMERA)
        ok = vec(l, "Po", t->Po) && vec(l, "Pa", t->Pa) && num(l, "alpha", t->alpha) &&
             whole(l, "Tx", t->Tx) && whole(l, "Ty", t->Ty) && vec(l, "UP", t->UP) &&
             vec(l, "VV", t->VV) && vec(l, "DXTV", t->DXTV) && vec(l, "DYTV", t->DYTV) &&
             num(l, "W", t->W) && num(l, "H", t->H) && num(l, "RX", t->RX) &&
             num(l, "RY", t->RY) && vec(l, "DXTF", t->DXTF) && vec(l, "DYTF", t->DYTF) &&
             vec(l, "VV1", t->VV1) && vec(l, "VV0", t->VV0);
    if (!(parts & PART_PIXEL))
        return ok;
    ok = ok && vec(l, "V", t->V);
    for (int k = 0; ok && k < t->nobjects; k++)
        ok = record(l, k, &t->objects[k]);
    return ok && whole(l, "winner", t->winner) && whole(l, "color", (long)(t->color & 0xffffffu));
}

/* The item of l called name at or after *from, or NULL. */
static const item *find(const items *l, int from, const char *name)
{
    for (int i = from; i < l->n; i++)
        if (strcmp(l->at[i].name, name) == 0)
            return &l->at[i];
    return NULL;
}

static int same_item(const item *a, const item *b, int p)
{
    if (a->is_num != b->is_num)
        return 0;
    return a->is_num ? same_num(a->v.hi, a->v.lo, b->v.hi, b->v.lo, p) : a->i == b->i;
}

/* An item's value as its side prints it: every digit of its precision. */
static void value(const rs_door *door, const item *it, char *buf, size_t n)
{
    if (!it)
        buf[0] = '\0';
    else if (it->is_num)
        door->num_format(&it->v, 0, buf, n);
    else if (strcmp(it->name, "color") == 0)
        snprintf(buf, n, "#%06lX", (unsigned long)it->i);
    else
        snprintf(buf, n, "%ld", it->i);
}

static void found(rs_cmp_quantity *q, rs_cmp_side a, rs_cmp_side b, const item *ia, const item *ib)
{
    snprintf(q->name, sizeof q->name, "%s", ia ? ia->name : ib->name);
    value(a.door, ia, q->left, sizeof q->left);
    value(b.door, ib, q->right, sizeof q->right);
}

/* The differences of two lists in the lecture's order, each handed to fn
 * until it returns 0. Where the lists name different values (two
 * formulas' terms), a value one side has and the other lacks is a
 * difference, the left's first; the walk then goes on past it. */
static void differences(const items *la, const items *lb, int p, rs_cmp_side a, rs_cmp_side b,
                        int (*fn)(void *ctx, const rs_cmp_quantity *q), void *ctx)
{
    int i = 0, j = 0;
    rs_cmp_quantity q;
    while (i < la->n || j < lb->n) {
        const item *ia = i < la->n ? &la->at[i] : NULL, *ib = j < lb->n ? &lb->at[j] : NULL;
        if (ia && ib && strcmp(ia->name, ib->name) == 0) {
            i++, j++;
            if (same_item(ia, ib, p))
                continue;
            found(&q, a, b, ia, ib);
        } else if (ia && !find(lb, j, ia->name)) {
            found(&q, a, b, ia, NULL); /* the left's alone */
            i++;
        } else if (ib && !find(la, i, ib->name)) {
            found(&q, a, b, NULL, ib); /* the right's alone */
            j++;
        } else { /* both hold both, in other orders: the left's next, then on */
            const item *in_b = find(lb, j, ia->name);
            found(&q, a, b, ia, in_b);
            i++;
            j = (int)(in_b - lb->at) + 1;
        }
        if (!fn(ctx, &q))
            return;
    }
}

/* Both cores' traces of (x, y), as lists in the lecture's order, handed to
 * differences(). */
static rs_status walk(rs_cmp_side a, rs_cmp_side b, int x, int y, unsigned parts,
                      int (*fn)(void *ctx, const rs_cmp_quantity *q), void *ctx, rs_error *e)
{
    const rs_core_state *sa = a.door->state(a.core), *sb = b.door->state(b.core);
    if (x < 0 || y < 0 || x >= sa->Tx || y >= sa->Ty || x >= sb->Tx || y >= sb->Ty)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "pixel (%d, %d) is off the %d×%d screen", x,
                            y, sa->Tx, sa->Ty);
    rs_trace_report ta, tb;
    rs_status st = a.door->trace_pixel(a.core, x, y, 6, &ta, e);
    if (st != RS_OK)
        return st;
    st = b.door->trace_pixel(b.core, x, y, 6, &tb, e);
    if (st != RS_OK) {
        a.door->trace_free(&ta);
        return st;
    }
    items la = {NULL, 0, 0}, lb = {NULL, 0, 0};
    if (lecture_order(&la, &ta, parts) && lecture_order(&lb, &tb, parts))
        differences(&la, &lb, narrower(a, b), a, b, fn, ctx);
    else
        st = rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
    free(la.at);
    free(lb.at);
    a.door->trace_free(&ta);
    b.door->trace_free(&tb);
    return st;
}

/* fn for the first difference alone: keeps it and stops. */
static int keep_first(void *ctx, const rs_cmp_quantity *q)
{
    *(rs_cmp_quantity *)ctx = *q;
    return 0;
}

rs_status rs_cmp_first_quantity(rs_cmp_side a, rs_cmp_side b, int x, int y, rs_cmp_quantity *q,
                                rs_error *e)
{
    memset(q, 0, sizeof *q);
    return walk(a, b, x, y, PART_PIXEL, keep_first, q, e);
}

rs_status rs_cmp_camera_quantity(rs_cmp_side a, rs_cmp_side b, rs_cmp_quantity *q, rs_error *e)
{
    memset(q, 0, sizeof *q); /* the camera is the frame's: any pixel's trace holds it */
    return walk(a, b, 0, 0, PART_CAMERA, keep_first, q, e);
}

rs_status rs_cmp_each_quantity(rs_cmp_side a, rs_cmp_side b, int x, int y,
                               int (*fn)(void *ctx, const rs_cmp_quantity *q), void *ctx,
                               rs_error *e)
{
    return walk(a, b, x, y, PART_CAMERA | PART_PIXEL, fn, ctx, e);
}


rs_status rs_cmp_effects(rs_cmp_side s, const char *words, rs_reading r, rs_formula f, rs_error *e)
{
    char text[RS_CMP_EFFECTS + 16];
    const int n = snprintf(text, sizeof text, "effects %s", strcmp(words, "none") == 0 ? "flat" : words);
    if (n < 0 || (size_t)n >= sizeof text)
        return rs_error_set(e, RS_ERR_PARSE, NULL, 0, 0, "the effects' words are longer than %d bytes",
                            RS_CMP_EFFECTS - 1);
    return s.door->effects(s.core, text, (size_t)n, NULL, r, f, NULL, e);
}
