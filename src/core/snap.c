/*
 * snap.c — core: fills the snapshot (snap.h) from a stepper, in the core's
 * own precision, so the panels above never see `real`.
 *
 * Every value is taken from the stepper as it stands or computed here from
 * it with the core's own functions (a light's term, the mirror and the
 * refracted ray), and only then rounded to double: what a panel shows is
 * what the core computed, in its precision.
 */
#include "snap_fill.h"

#include <stdlib.h>
#include <string.h>

#include "accel.h"
#include "tree_build.h"

static dvec3 dv(vec3 v) { return d3((double)v.x, (double)v.y, (double)v.z); }
static dcolor dc(rs_color c) { return (dcolor){(double)c.r, (double)c.g, (double)c.b}; }

/* Grows *p (of *cap elements of size sz) to hold n; 0 when memory runs out. */
static int grow(void *p, size_t *cap, size_t n, size_t sz)
{
    if (n <= *cap)
        return 1;
    size_t c = *cap ? *cap : 16;
    while (c < n)
        c *= 2;
    void *q = realloc(*(void **)p, c * sz);
    if (!q)
        return 0;
    *(void **)p = q;
    *cap = c;
    return 1;
}

/* ---- the scene's part: objects, their outlines, lights, camera -------------------- */

typedef struct recorder {
    rs_snap_scene *s;
    size_t *scap, *ccap;
    int ok;
} recorder;

static rs_snap_stroke *add_stroke(recorder *r, rs_pen pen)
{
    rs_snap_scene *s = r->s;
    if (!r->ok || !grow(&s->strokes, r->scap, (size_t)s->nstrokes + 1, sizeof *s->strokes)) {
        r->ok = 0;
        return NULL;
    }
    rs_snap_stroke *k = &s->strokes[s->nstrokes++];
    memset(k, 0, sizeof *k);
    k->pen = pen;
    return k;
}

static void pen_anchor(void *ctx, vec3 q)
{
    rs_snap_stroke *k = add_stroke(ctx, RS_PEN_ANCHOR);
    if (k)
        k->a = dv(q);
}

static void pen_segment(void *ctx, vec3 a, vec3 b)
{
    rs_snap_stroke *k = add_stroke(ctx, RS_PEN_SEGMENT);
    if (k) {
        k->a = dv(a);
        k->b = dv(b);
    }
}

static void ring(void *ctx, rs_pen pen, vec3 c, vec3 n, real rad)
{
    rs_snap_stroke *k = add_stroke(ctx, pen);
    if (k) {
        k->a = dv(c);
        k->b = dv(n);
        k->r = (double)rad;
    }
}

static void pen_circle(void *ctx, vec3 c, vec3 n, real r) { ring(ctx, RS_PEN_CIRCLE, c, n, r); }
static void pen_disc(void *ctx, vec3 c, vec3 n, real r) { ring(ctx, RS_PEN_DISC, c, n, r); }

static void pen_polygon(void *ctx, const vec3 *q, int n)
{
    recorder *r = ctx;
    rs_snap_scene *s = r->s;
    rs_snap_stroke *k = add_stroke(r, RS_PEN_POLYGON);
    if (!k || n < 0 || !grow(&s->corners, r->ccap, (size_t)s->ncorners + (size_t)n, sizeof *s->corners)) {
        r->ok = 0;
        return;
    }
    k->first = s->ncorners;
    k->n = n;
    for (int i = 0; i < n; i++)
        s->corners[s->ncorners++] = dv(q[i]);
}

static void pen_ball(void *ctx, vec3 c, real rad)
{
    rs_snap_stroke *k = add_stroke(ctx, RS_PEN_BALL);
    if (k) {
        k->a = dv(c);
        k->r = (double)rad;
    }
}

static void pen_plane(void *ctx, vec3 q, vec3 n)
{
    rs_snap_stroke *k = add_stroke(ctx, RS_PEN_PLANE);
    if (k) {
        k->a = dv(q);
        k->b = dv(n);
    }
}

static void fill_camera(rs_snap_camera *o, const rs_camera *c)
{
    o->Po = dv(c->d.Po);
    o->Pa = dv(c->d.Pa);
    o->UP = dv(c->d.UP);
    o->alpha = (double)c->d.alpha;
    o->Tx = c->d.Tx;
    o->Ty = c->d.Ty;
    o->reading = c->reading;
    o->VV = dv(c->VV);
    o->DXTV = dv(c->DXTV);
    o->DYTV = dv(c->DYTV);
    o->W = (double)c->W;
    o->H = (double)c->H;
    o->RX = (double)c->RX;
    o->RY = (double)c->RY;
    o->DXTF = dv(c->DXTF);
    o->DYTF = dv(c->DYTF);
    o->VV1 = dv(c->VV1);
    o->VV0 = dv(c->VV0);
    o->S = dv(c->S);
    /* the camera's construction worked step by step, in this precision, as
     * camera.c's build makes each vector */
    const vec3 cx = v3_cross(c->VV, c->d.UP);
    const vec3 cy = (c->reading.errata & RS_SLIP_UPSIDE_DOWN) ? v3_cross(c->DXTV, c->VV)
                                                              : v3_cross(c->VV, c->DXTV);
    o->cross_x = dv(cx);
    o->cross_y = dv(cy);
    o->len_x = (double)v3_len(cx);
    o->len_y = (double)v3_len(cy);
    o->len_VV = (double)v3_len(c->VV);
    o->tan_half = (double)r_tan(c->d.alpha * RS_PI / 360);
}

static rs_status fill_scene(rs_snap *snap, const rs_stepper *st, rs_error *e)
{
    rs_snap_scene *s = &snap->scene_part;
    const rs_scene *sc = st->scene;
    s->file = sc->file;
    fill_camera(&s->cam, &st->cam);
    s->background = dc(sc->background);
    s->effects = sc->effects.on;
    s->reflection_depth = sc->effects.reflection_depth;
    s->refraction_depth = sc->effects.refraction_depth;
    s->antialias = sc->effects.antialias;
    s->ambient = (double)sc->effects.ambient;
    s->hierarchy_boxes =
        sc->accel && rs_accel_fits(sc->accel, sc) ? sc->accel->nnodes : 0;
    s->hierarchy_min = RS_BVH_MIN;
    s->nstrokes = s->ncorners = 0;
    if (!grow(&s->objects, &snap->objects_cap, (size_t)sc->nobjects, sizeof *s->objects) ||
        !grow(&s->lights, &snap->lights_cap, (size_t)sc->nlights, sizeof *s->lights))
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
    s->nobjects = sc->nobjects;
    s->nlights = sc->nlights;
    recorder r = {s, &snap->strokes_cap, &snap->corners_cap, 1};
    const rs_outline pens = {&r, pen_anchor, pen_segment, pen_circle, pen_disc, pen_polygon, pen_ball, pen_plane};
    for (int k = 0; k < sc->nobjects; k++) {
        const rs_object *o = &sc->objects[k];
        const rs_kind_info *ki = o->kind >= 0 && o->kind < RS_KIND_COUNT ? rs_kinds[o->kind] : NULL;
        rs_snap_object *so = &s->objects[k];
        memset(so, 0, sizeof *so);
        so->kind = (int)o->kind;
        so->name = rs_kind_name((int)o->kind);
        so->color = dc(o->color);
        so->color2 = dc(o->color2);
        so->checker = o->checker;
        const real m[RS_MAT_COUNT] = {o->mat.diffuse, o->mat.specular, o->mat.shininess,
                                      o->mat.reflect, o->mat.transmit,  o->mat.ior};
        for (int i = 0; i < RS_MAT_COUNT; i++)
            so->mat[i] = (double)m[i];
        rs_bounds b;
        if (ki && ki->bounds && ki->bounds(o, &b)) {
            so->bounded = 1;
            so->lo = dv(b.min);
            so->hi = dv(b.max);
        }
        so->first = s->nstrokes;
        if (ki && ki->outline && k < RS_SNAP_OUTLINED)
            ki->outline(o, &pens);
        so->nstrokes = s->nstrokes - so->first;
    }
    if (!r.ok)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
    for (int j = 0; j < sc->nlights; j++) {
        s->lights[j].position = dv(sc->lights[j].position);
        s->lights[j].color = dc(sc->lights[j].color);
    }
    snap->scene = s;
    return RS_OK;
}

/* ---- the step's part -------------------------------------------------------------- */

static void fill_record(rs_snap_record *o, const rs_trace_object *t)
{
    o->object = t->object;
    o->kind = t->kind;
    o->method = t->method;
    o->equation = t->equation;
    o->substituted = t->substituted;
    o->derive = t->derive;
    o->why = t->why;
    o->nterms = t->nterms < RS_TRACE_TERMS ? t->nterms : RS_TRACE_TERMS;
    for (int i = 0; i < o->nterms; i++) {
        o->terms[i].name = t->terms[i].name;
        o->terms[i].dim = t->terms[i].dim;
        for (int c = 0; c < 3; c++)
            o->terms[i].v[c] = (double)t->terms[i].v[c];
    }
    o->nroots = t->nroots < RS_TRACE_ROOTS ? t->nroots : RS_TRACE_ROOTS;
    for (int i = 0; i < o->nroots; i++)
        o->roots[i] = (double)t->roots[i];
    o->chosen = t->chosen;
    o->hit = t->hit;
    o->s = (double)t->s;
    o->point = dv(t->point);
    o->normal = dv(t->normal);
    o->negative_root = t->negative_root;
    o->nan = t->nan;
}

/* The shading of frame f's hit, as the effects compute it (shade.h). */
static void fill_shading(rs_snap_ray *o, const rs_stepper *st, const rs_ray_frame *f)
{
    const rs_scene *s = st->scene;
    const rs_object *ob = &s->objects[f->best];
    const rs_material *m = &ob->mat;
    /* the colour the shading used: the object's own at X, a checker's square included */
    const rs_color albedo = st->fxc.albedo ? rs_fx_albedo(&st->fxc, f->best, f->sf.X) : ob->color;
    o->albedo = dc(albedo);
    o->nlit = s->nlights < RS_SNAP_LIGHTS ? s->nlights : RS_SNAP_LIGHTS;
    for (int j = 0; j < o->nlit; j++) {
        rs_light_geom g;
        rs_snap_lit *l = &o->lit_at[j];
        l->faces = rs_light_at(&g, &f->sf, &s->lights[j]);
        l->NL = (double)g.NL;
        l->NH = (double)g.NH;
        if (l->faces && st->fxc.light) {
            const rs_color term = s->effects.on & RS_FX_PHONG
                                      ? rs_phong_term(&g, m, albedo, st->fxc.light[j])
                                      : rs_lambert_term(&g, m, albedo, st->fxc.light[j]);
            l->term = dc(term);
        } else
            l->term = (dcolor){0, 0, 0};
    }
    o->VN = (double)v3_dot(f->sf.D, f->sf.N);
    o->R = dv(rs_reflect(f->sf.D, f->sf.N));
    vec3 T;
    rs_media mi;
    real n1, n2;
    int tir;
    rs_transmit(&f->sf, m->ior, &f->media, &T, &mi, &n1, &n2, &tir);
    const real c1 = -v3_dot(f->sf.D, f->sf.N), s1 = r_sqrt(r_fabs(1 - c1 * c1));
    o->t_n1 = (double)n1;
    o->t_n2 = (double)n2;
    o->sin1 = (double)s1;
    o->sin2 = (double)(n1 / n2 * s1);
    o->T = dv(T);
    o->t_tir = tir;
}

static void fill_ray(rs_snap_ray *o, const rs_stepper *st, const rs_ray_frame *f)
{
    memset(o, 0, sizeof *o);
    o->kind = f->kind;
    o->P = dv(f->P);
    o->V = dv(f->V);
    o->smax = (double)f->smax;
    o->dr = f->dr;
    o->dt = f->dt;
    o->k = f->k;
    o->best = f->best;
    o->s = (double)f->hit.s;
    o->X = dv(f->sf.X);
    o->N = dv(f->sf.N);
    o->D = dv(f->sf.D);
    o->light = f->light;
    o->lit = f->lit;
    o->c = dc(f->c);
    o->tir = f->tir;
    o->n1 = (double)f->n1;
    o->n2 = (double)f->n2;
    if (f->best >= 0 && f->best < st->scene->nobjects)
        fill_shading(o, st, f);
}

static void fill_secondary(rs_snap_secondary *o, const rs_secondary *r)
{
    o->kind = r->kind;
    o->depth = r->depth;
    o->sample = r->sample;
    o->from = r->from;
    o->light = r->light;
    o->origin = dv(r->origin);
    o->dir = dv(r->dir);
    o->smax = (double)r->smax;
    o->hit = r->hit;
    o->s = (double)r->s;
    o->done = r->done;
    o->tir = r->tir;
    o->n1 = (double)r->n1;
    o->n2 = (double)r->n2;
}

/* The hit the current ray shows (rs_snap's hit): the winner's record once
 * chosen, else the nearest hit so far. */
static void fill_hit(rs_snap *o, const rs_stepper *st)
{
    o->hit = o->progress.chosen ? st->winner : st->best;
    o->hit_s = 0;
    o->hit_normal = d3(0, 0, 0);
    if (o->hit < 0)
        return;
    const rs_trace_object *t = rs_stepper_record(st, 0, o->hit);
    o->hit_s = (double)(o->progress.chosen ? t->s : st->best_hit.s);
    o->hit_normal = dv(o->progress.chosen ? t->normal : st->best_hit.normal);
}

/* The hierarchy's boxes the current ray enters, as its nearest-hit search
 * opens them (rs_accel_boxes_visited). */
static void fill_boxes(rs_snap *o, const rs_stepper *st)
{
    const rs_scene *s = st->scene;
    const rs_accel *A = s->accel;
    o->nboxes = 0;
    if (!A || !rs_accel_fits(A, s) || A->nnodes == 0) {
        o->boxes_entered = -1;
        return;
    }
    int idx[RS_SNAP_BOXES];
    o->boxes_entered = rs_accel_boxes_visited(A, s, st->cam.d.Po, st->V, st->formula, idx, RS_SNAP_BOXES);
    for (int i = 0; i < o->boxes_entered && i < RS_SNAP_BOXES; i++) {
        const rs_bvh_node *b = &A->nodes[idx[i]];
        o->boxes[i].lo = d3((double)b->lo[0], (double)b->lo[1], (double)b->lo[2]);
        o->boxes[i].hi = d3((double)b->hi[0], (double)b->hi[1], (double)b->hi[2]);
        o->boxes[i].leaf = b->count != 0;
        o->nboxes++;
    }
}

rs_status rs_snap_fill(rs_snap *o, const rs_stepper *st, rs_error *e)
{
    o->scene = NULL;
    if (!st || !st->scene)
        return RS_OK;
    rs_status r = fill_scene(o, st, e);
    if (r != RS_OK)
        return r;
    o->precision = RS_REAL_PREC;
    o->formula = st->formula;
    o->pos = st->pos;
    o->camera = RS_CAM_STEPS; /* a debugger building its camera says less (door.c) */
    o->total = st->total;
    o->last = st->last;
    o->phase = st->phase;
    o->x = st->x;
    o->y = st->y;
    o->k = st->k;
    o->V = dv(st->V);
    o->progress = rs_stepper_progress(st);
    o->written_pixels = rs_stepper_pixels_written(st);
    o->best = st->best;
    o->winner = st->winner;
    o->chosen = st->chosen;
    o->written = st->written;
    o->best_s = (double)st->best_hit.s;
    o->best_normal = dv(st->best_hit.normal);
    o->color = st->color;
    o->counts = st->counts;
    o->fx = st->fx;
    o->linear = st->linear;
    o->samples = st->samples;
    o->sample = st->sample;
    o->w = st->image.w;
    o->h = st->image.h;
    o->px = st->image.px;
    const int n = st->scene->nobjects;
    o->nrecords = st->fx && st->nrays > 1 ? st->nrays : 1;
    if (!grow(&o->records, &o->records_cap, (size_t)o->nrecords * (size_t)n, sizeof *o->records)) {
        o->scene = NULL;
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
    }
    for (int d = 0; d < o->nrecords; d++)
        for (int k = 0; k < n; k++)
            fill_record(&o->records[(size_t)d * (size_t)n + (size_t)k], rs_stepper_record(st, d, k));
    o->nrays = st->fx ? st->nrays : 0;
    for (int i = 0; i < o->nrays; i++)
        fill_ray(&o->rays[i], st, &st->rays[i]);
    o->nsec = st->nsec;
    for (int i = 0; i < st->nsec && i < RS_SECONDARY_MAX; i++)
        fill_secondary(&o->sec[i], &st->sec[i]);
    fill_boxes(o, st);
    fill_hit(o, st);
    if (!o->tree && !(o->tree = malloc(sizeof *o->tree))) {
        o->scene = NULL;
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
    }
    return rs_tree_current(st, o->tree);
}

rs_status rs_snap_fill_from(rs_snap *o, const void *stepper, rs_error *e)
{
    return rs_snap_fill(o, stepper, e);
}
