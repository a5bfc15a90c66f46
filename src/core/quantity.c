/*
 * quantity.c — core: the traced values a lesson can read and expect, by
 * the lecture's names, in this precision (door->quantity, door.h).
 *
 *   Po Pa UP VV DXTV DYTV DXTF DYTF VV1 VV0 S   the camera's vectors
 *   alpha Tx Ty W H RX RY                       its numbers
 *   V x y pos total                             the loop: the current ray, pixel, position
 *   winner s color                              the pixel's nearest object, its s, "#RRGGBB"
 *   object[K].NAME                              object K's record: a term ("a", "Δ", "C"...),
 *                                               hit (0/1), s, roots, root1..root4, kind
 *                                               ("sphere"), and at a hit X (or point)
 *                                               and N (or normal)
 *   pixel[X,Y]                                  a written pixel's colour, "#RRGGBB"
 *   rays.primary .shadow .reflection .refraction  rays cast since the frame began
 *   hit.X hit.N                                 the pixel's primary hit and its normal,
 *                                               turned towards the ray
 *   light[J].NAME                               light J seen from that hit: L, N·L, H, N·H,
 *                                               dist, lit (0/1: its term was added),
 *                                               blocker (the object on its shadow ray, −1),
 *                                               shadow.s .dir .origin .smax (that ray)
 *   boxes                                       hierarchy boxes the current ray enters
 * A vector's component is NAME.x, NAME.y or NAME.z; a colour's is color.r
 * (0..255).
 *
 * Why a name has no value is written through the host's translation (tr in
 * language lang), as the core keeps no catalogue of its own (msg.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "accel.h"
#include "door_lesson.h"
#include "msg.h"
#include "shade.h"

static void vec(rs_quantity *q, vec3 v)
{
    q->dim = 3;
    q->v[0] = (double)v.x;
    q->v[1] = (double)v.y;
    q->v[2] = (double)v.z;
}

static void num(rs_quantity *q, double v)
{
    q->dim = 1;
    q->v[0] = v;
}

static void hex(rs_quantity *q, uint32_t rgb)
{
    q->dim = 0;
    snprintf(q->text, sizeof q->text, "#%06X", (unsigned)(rgb & 0xffffff));
}

/* A camera name, or 0. */
static int camera(const rs_camera *c, const char *n, rs_quantity *q)
{
    static const struct { const char *name; size_t off; } v3s[] = {
        {"Po", offsetof(rs_camera, d.Po)},  {"Pa", offsetof(rs_camera, d.Pa)},
        {"UP", offsetof(rs_camera, d.UP)},  {"VV", offsetof(rs_camera, VV)},
        {"DXTV", offsetof(rs_camera, DXTV)}, {"DYTV", offsetof(rs_camera, DYTV)},
        {"DXTF", offsetof(rs_camera, DXTF)}, {"DYTF", offsetof(rs_camera, DYTF)},
        {"VV1", offsetof(rs_camera, VV1)},  {"VV0", offsetof(rs_camera, VV0)},
        {"S", offsetof(rs_camera, S)},
    };
    for (size_t i = 0; i < sizeof v3s / sizeof v3s[0]; i++)
        if (strcmp(n, v3s[i].name) == 0) {
            vec(q, *(const vec3 *)(const void *)((const char *)c + v3s[i].off));
            return 1;
        }
    if (strcmp(n, "alpha") == 0) num(q, (double)c->d.alpha);
    else if (strcmp(n, "Tx") == 0) num(q, c->d.Tx);
    else if (strcmp(n, "Ty") == 0) num(q, c->d.Ty);
    else if (strcmp(n, "W") == 0) num(q, (double)c->W);
    else if (strcmp(n, "H") == 0) num(q, (double)c->H);
    else if (strcmp(n, "RX") == 0) num(q, (double)c->RX);
    else if (strcmp(n, "RY") == 0) num(q, (double)c->RY);
    else return 0;
    return 1;
}

/* 1 if object record t has a term called name. */
static int has_term(const rs_trace_object *t, const char *name)
{
    for (int i = 0; i < t->nterms; i++)
        if (t->terms[i].name && strcmp(t->terms[i].name, name) == 0)
            return 1;
    return 0;
}

/* object[K].NAME: a term of object K's record for the current pixel. */
static int object(rs_tr_in_fn tr, int lang, const rs_stepper *st, const char *n, rs_quantity *q,
                  char *why, size_t wn)
{
    char *end;
    long k = strtol(n + 7, &end, 10);
    if (end == n + 7 || end[0] != ']' || end[1] != '.') {
        snprintf(why, wn, "%s", tr(lang, N_("write object[K].NAME, e.g. object[1].Δ")));
        return 0;
    }
    if (k < 0 || k >= st->scene->nobjects) {
        snprintf(why, wn, tr(lang, N_("there is no object %ld (the scene has %d)")), k, st->scene->nobjects);
        return 0;
    }
    const rs_trace_object *t = &st->trace[k];
    const char *name = end + 2;
    if (strcmp(name, "hit") == 0) {
        num(q, t->hit);
        return 1;
    }
    if (strcmp(name, "s") == 0 && t->hit) {
        num(q, (double)t->s);
        return 1;
    }
    if (strcmp(name, "roots") == 0) {
        num(q, t->nroots);
        return 1;
    }
    if (strncmp(name, "root", 4) == 0 && name[4] >= '1' && name[4] <= '4' && !name[5]) {
        int i = name[4] - '1';
        if (i >= t->nroots) {
            snprintf(why, wn, tr(lang, N_("object %ld has %d roots for this ray")), k, t->nroots);
            return 0;
        }
        num(q, (double)t->roots[i]);
        return 1;
    }
    for (int i = 0; i < t->nterms; i++)
        if (t->terms[i].name && strcmp(t->terms[i].name, name) == 0) {
            if (t->terms[i].dim == 3)
                vec(q, v3(t->terms[i].v[0], t->terms[i].v[1], t->terms[i].v[2]));
            else
                num(q, (double)t->terms[i].v[0]);
            return 1;
        }
    /* what the object panel shows beside the terms: its kind, and where a
     * hit lies (a term of the same name, a plane's N, is the term) */
    if (strcmp(name, "kind") == 0 && t->kind) {
        q->dim = 0;
        snprintf(q->text, sizeof q->text, "%s", t->kind);
        return 1;
    }
    const int point = strcmp(name, "X") == 0 || strcmp(name, "point") == 0;
    if ((point || strcmp(name, "N") == 0 || strcmp(name, "normal") == 0) && t->hit) {
        vec(q, point ? t->point : t->normal);
        return 1;
    }
    if (t->nterms == 0) {
        snprintf(why, wn, tr(lang, N_("object %ld has no '%s' for this ray (not tested yet, or no such term)")), k,
                 name);
        return 0;
    }
    char list[400] = "";
    size_t at = 0;
    for (int i = 0; i < t->nterms && at < sizeof list; i++)
        if (t->terms[i].name)
            at += (size_t)snprintf(list + at, sizeof list - at, "%s, ", t->terms[i].name);
    const char *more[] = {"hit", t->hit ? "s" : NULL, t->hit && !has_term(t, "X") ? "X" : NULL,
                          t->hit && !has_term(t, "N") ? "N" : NULL, "roots", "kind"};
    for (size_t i = 0; i < sizeof more / sizeof more[0] && at < sizeof list; i++)
        if (more[i])
            at += (size_t)snprintf(list + at, sizeof list - at, "%s%s", more[i], i + 1 < sizeof more / sizeof more[0] ? ", " : "");
    snprintf(why, wn, tr(lang, N_("object %ld has no '%s' for this ray; it has %s")), k, name, list);
    return 0;
}

/* The primary ray of the current pixel once its hit is chosen and the
 * scene's effects have made its surface (docs/effects.md), or NULL and why. */
static const rs_ray_frame *hit_frame(rs_tr_in_fn tr, int lang, const rs_stepper *st, char *why,
                                     size_t wn)
{
    if (!st->fx || !st->linear) {
        snprintf(why, wn, "%s", tr(lang, N_("hit and light values need effects that shade (effects lambert or phong)")));
        return NULL;
    }
    if (!st->chosen) {
        snprintf(why, wn, "%s", tr(lang, N_("the pixel's nearest hit is not chosen yet (step further)")));
        return NULL;
    }
    if (st->winner < 0) {
        snprintf(why, wn, "%s", tr(lang, N_("the ray hit nothing: there is no hit point")));
        return NULL;
    }
    return &st->rays[0];
}

/* The shadow ray light j cast from the primary hit, or NULL. */
static const rs_secondary *shadow_ray(const rs_stepper *st, int j)
{
    const int n = st->nsec < RS_SECONDARY_MAX ? st->nsec : RS_SECONDARY_MAX;
    for (int i = n - 1; i >= 0; i--)
        if (st->sec[i].kind == RS_RAY_SHADOW && st->sec[i].depth == 1 && st->sec[i].light == j)
            return &st->sec[i];
    return NULL;
}

/* light[J].NAME: light J seen from the primary hit, by the same rs_light_at
 * the stepper shades with. */
static int light(rs_tr_in_fn tr, int lang, const rs_stepper *st, const char *n, rs_quantity *q,
                 char *why, size_t wn)
{
    char *end;
    long j = strtol(n + 6, &end, 10);
    if (end == n + 6 || end[0] != ']' || end[1] != '.') {
        snprintf(why, wn, "%s", tr(lang, N_("write light[J].NAME, e.g. light[0].N·L")));
        return 0;
    }
    if (j < 0 || j >= st->scene->nlights) {
        snprintf(why, wn, tr(lang, N_("there is no light %ld (the scene has %d)")), j, st->scene->nlights);
        return 0;
    }
    const rs_ray_frame *f = hit_frame(tr, lang, st, why, wn);
    if (!f)
        return 0;
    const char *name = end + 2;
    rs_light_geom g;
    rs_light_at(&g, &f->sf, &st->scene->lights[j]);
    if (strcmp(name, "L") == 0) vec(q, g.L);
    else if (strcmp(name, "H") == 0) vec(q, g.H);
    else if (strcmp(name, "N·L") == 0) num(q, (double)g.NL);
    else if (strcmp(name, "N·H") == 0) num(q, (double)g.NH);
    else if (strcmp(name, "dist") == 0) num(q, (double)g.dist);
    else if (strcmp(name, "lit") == 0) {
        if (!rs_effects_lit(&st->scene->effects) || f->light <= j) {
            snprintf(why, wn, tr(lang, N_("light %ld is not shaded yet at this hit (step further)")), j);
            return 0;
        }
        num(q, j < 64 ? (double)((f->lit >> j) & 1) : 0);
    } else if (strcmp(name, "blocker") == 0 || strncmp(name, "shadow.", 7) == 0) {
        const rs_secondary *r = shadow_ray(st, (int)j);
        if (!r) {
            snprintf(why, wn, tr(lang, N_("light %ld cast no shadow ray from this hit (shadows off, or N·L ≤ 0)")), j);
            return 0;
        }
        if (!r->done) {
            snprintf(why, wn, tr(lang, N_("the shadow ray to light %ld is not traced yet (step further)")), j);
            return 0;
        }
        /* the shadow ray as trace --json gives it: from the hit towards
         * the light, up to smax, and the s of the blocker it met */
        const char *field = name + 7;
        if (name[0] == 'b') num(q, r->hit);
        else if (strcmp(field, "dir") == 0) vec(q, r->dir);
        else if (strcmp(field, "origin") == 0) vec(q, r->origin);
        else if (strcmp(field, "smax") == 0) num(q, (double)r->smax);
        else if (strcmp(field, "s") == 0 && r->hit >= 0) num(q, (double)r->s);
        else if (strcmp(field, "s") == 0) {
            snprintf(why, wn, tr(lang, N_("the shadow ray to light %ld met nothing: it has no s")), j);
            return 0;
        } else {
            snprintf(why, wn, tr(lang, N_("a shadow ray has s, dir, origin and smax, not '%s'")), field);
            return 0;
        }
    } else {
        snprintf(why, wn, tr(lang, N_("a light has L, N·L, H, N·H, dist, lit, blocker and shadow.s, .dir, "
                                      ".origin, .smax, not '%s'")), name);
        return 0;
    }
    return 1;
}

/* The whole name, without a component suffix. */
static int whole(const rs_stepper *st, rs_tr_in_fn tr, int lang, const char *n, rs_quantity *q,
                 char *why, size_t wn)
{
    if (camera(&st->cam, n, q))
        return 1;
    int cx, cy;
    rs_stepper_current(st, &cx, &cy);
    if (strcmp(n, "V") == 0) vec(q, st->V);
    else if (strcmp(n, "x") == 0) num(q, cx);
    else if (strcmp(n, "y") == 0) num(q, cy);
    else if (strcmp(n, "pos") == 0) num(q, (double)st->pos);
    else if (strcmp(n, "total") == 0) num(q, (double)st->total);
    else if (strcmp(n, "rays.primary") == 0) num(q, (double)st->counts.primary);
    else if (strcmp(n, "rays.shadow") == 0) num(q, (double)st->counts.shadow);
    else if (strcmp(n, "rays.reflection") == 0) num(q, (double)st->counts.reflection);
    else if (strcmp(n, "rays.refraction") == 0) num(q, (double)st->counts.refraction);
    else if (strcmp(n, "boxes") == 0) {
        const rs_accel *A = st->scene->accel;
        if (!A || !rs_accel_fits(A, st->scene) || A->nnodes == 0) {
            snprintf(why, wn, tr(lang, N_("the scene has no hierarchy (it needs %d spheres or more)")), RS_BVH_MIN);
            return 0;
        }
        num(q, rs_accel_boxes_visited(A, st->scene, st->cam.d.Po, st->V, st->formula, NULL, 0));
    }
    else if (strcmp(n, "winner") == 0 || strcmp(n, "s") == 0 || strcmp(n, "color") == 0) {
        if (!st->chosen) {
            snprintf(why, wn, "%s", tr(lang, N_("the pixel's nearest hit is not chosen yet (step further)")));
            return 0;
        }
        if (n[0] == 'w')
            num(q, st->winner);
        else if (n[0] == 'c' && st->fx && !st->written && st->phase != RS_PHASE_WRITE) {
            /* shading is under way: st->color is not this pixel's yet */
            snprintf(why, wn, "%s", tr(lang, N_("the pixel's colour is not shaded yet (step further)")));
            return 0;
        } else if (n[0] == 'c')
            hex(q, st->color);
        else if (st->winner < 0) {
            snprintf(why, wn, "%s", tr(lang, N_("the ray hit nothing: there is no s")));
            return 0;
        } else
            num(q, (double)st->trace[st->winner].s);
    } else if ((strcmp(n, "hit.X") == 0 || strcmp(n, "hit.N") == 0) && !st->fx && st->chosen && st->winner >= 0) {
        /* a flat scene: the nearest object's hit, its normal turned towards the ray */
        const rs_trace_object *t = &st->trace[st->winner];
        const vec3 N = v3_dot(t->normal, st->V) > 0 ? v3_neg(t->normal) : t->normal;
        vec(q, n[4] == 'X' ? t->point : N);
    } else if (strcmp(n, "hit.X") == 0 || strcmp(n, "hit.N") == 0) {
        const rs_ray_frame *f = hit_frame(tr, lang, st, why, wn);
        if (!f)
            return 0;
        vec(q, n[4] == 'X' ? f->sf.X : f->sf.N);
    } else if (strncmp(n, "light[", 6) == 0) {
        return light(tr, lang, st, n, q, why, wn);
    } else if (strncmp(n, "object[", 7) == 0) {
        return object(tr, lang, st, n, q, why, wn);
    } else if (strncmp(n, "pixel[", 6) == 0) {
        /* read as long, so that pixel[4294967299,1] is off the screen, not (3, 1) */
        const char *xs = n + 6, *ys = NULL;
        char *end;
        const long x = strtol(xs, &end, 10);
        long y = -1;
        if (end != xs && *end == ',') {
            ys = end + 1;
            y = strtol(ys, &end, 10);
        }
        if (!ys || end == ys || end[0] != ']' || end[1] != '\0' || x < 0 || y < 0 || x >= st->cam.d.Tx ||
            y >= st->cam.d.Ty) {
            snprintf(why, wn, tr(lang, N_("write pixel[X,Y] with a pixel of the %d×%d screen")), st->cam.d.Tx,
                     st->cam.d.Ty);
            return 0;
        }
        if (!rs_stepper_written(st, (int)x, (int)y)) {
            snprintf(why, wn, tr(lang, N_("pixel (%d, %d) is not written yet")), (int)x, (int)y);
            return 0;
        }
        hex(q, st->image.px[(size_t)y * (size_t)st->image.w + (size_t)x]);
    } else {
        snprintf(why, wn, tr(lang, N_("no value is called '%s' (see docs/lessons.md)")), n);
        return 0;
    }
    return 1;
}

int rs_door_lesson_quantity(const rs_stepper *st, const char *name, rs_quantity *q, rs_tr_in_fn tr,
                            int lang, char *why, size_t n)
{
    memset(q, 0, sizeof *q);
    why[0] = '\0';
    if (whole(st, tr, lang, name, q, why, n))
        return 1;
    /* NAME.x, NAME.y, NAME.z of a vector; color.r, .g, .b */
    size_t len = strlen(name);
    if (len < 3 || name[len - 2] != '.' || len >= 96)
        return 0;
    char base[96];
    memcpy(base, name, len - 2);
    base[len - 2] = '\0';
    char c = name[len - 1], w2[200];
    rs_quantity b;
    if (!whole(st, tr, lang, base, &b, w2, sizeof w2))
        return 0;
    const char *comp = b.dim == 3 ? "xyz" : b.dim == 0 && b.text[0] == '#' ? "rgb" : "";
    const char *at = c ? strchr(comp, c) : NULL;
    if (!at) {
        snprintf(why, n, tr(lang, N_("'%s' has no component '%c'")), base, c);
        return 0;
    }
    why[0] = '\0';
    if (b.dim == 3) {
        num(q, b.v[at - comp]);
    } else {
        unsigned rgb = (unsigned)strtoul(b.text + 1, NULL, 16);
        num(q, (double)((rgb >> (16 - 8 * (at - comp))) & 0xff));
    }
    return 1;
}
