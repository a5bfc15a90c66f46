/*
 * parse_object.c — core: the statements of a scene text with named
 * attributes: light and the object kinds, with the material attributes
 * every object takes.
 *
 * An object statement is read from its kind's entry in rs_kinds[], so a new
 * kind needs no change here. Attributes come in any order, each at most
 * once; a complaint from the kind's check points at the attribute it names.
 */
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse_internal.h"

/* One named attribute of a light or object statement while it is read. */
typedef struct slot {
    const char *name;
    arg_type type; /* ARG_REAL, ARG_VEC3 or ARG_COLOR */
    void *dest;
    int required;
    int col; /* column of its name word; 0 until it is given */
} slot;

/* Attributes one statement can have: the kind's own plus "color" and the
 * material's. A kind with more would need a larger bound, which the parser
 * reports rather than overrun. */
#define MAX_SLOTS 20

/* The material attributes, in rs_material's order. */
const material_attr rs_parse_materials[RS_MAT_COUNT] = {
    [RS_MAT_DIFFUSE] = {"diffuse", RS_FX_LAMBERT | RS_FX_PHONG, "lambert or phong", 0, 1, 0},
    [RS_MAT_SPECULAR] = {"specular", RS_FX_PHONG, "phong", 0, 1, 0},
    [RS_MAT_SHININESS] = {"shininess", RS_FX_PHONG, "phong", 0, 10000, 1},
    [RS_MAT_REFLECT] = {"reflect", RS_FX_REFLECTION, "reflection DEPTH", 0, 1, 0},
    [RS_MAT_TRANSMIT] = {"transmit", RS_FX_REFRACTION, "refraction DEPTH", 0, 1, 0},
    [RS_MAT_IOR] = {"ior", RS_FX_REFRACTION, "refraction DEPTH", 0, 100, 1},
};

/* Reports a word that names no attribute of statement `stmt`. */
static rs_status unknown_attr(parser *p, const char *stmt, const rs_word *w, const slot *slots,
                              int n)
{
    const char *names[MAX_SLOTS];
    char list[256], what[80];
    real ignored;
    for (int i = 0; i < n; i++)
        names[i] = slots[i].name;
    rs_parse_found(w, what, sizeof what);
    const char *english = rs_parse_english(w);
    if (english)
        return rs_parse_fail(p, w->line, w->col,
                             "%s: unknown attribute %s (the scene's words are English: %.*s → %s)",
                             stmt, what, (int)w->len, w->p, english);
    const char *near = rs_parse_suggest(w, names, n);
    if (near)
        return rs_parse_fail(p, w->line, w->col, "%s: unknown attribute %s (did you mean '%s'?)",
                             stmt, what, near);
    rs_parse_list_names(names, n, list, sizeof list);
    if (rs_lex_real(w, &ignored) == RS_NUM_OK)
        return rs_parse_fail(p, w->line, w->col,
                             "%s: expected an attribute name (%s), found the number %s", stmt,
                             list, what);
    return rs_parse_fail(p, w->line, w->col, "%s: unknown attribute %s (the attributes are %s)",
                         stmt, what, list);
}

/* Reads the rest of a line as "name numbers" pairs into slots[0..n), each at
 * most once, then checks that every required slot was given. */
static rs_status parse_attrs(parser *p, const char *stmt, const rs_word *sw, slot *slots, int n)
{
    rs_word w;
    while (rs_lex_word(&p->lx, &w)) {
        int i = 0;
        while (i < n && !rs_lex_is(&w, slots[i].name))
            i++;
        if (i == n)
            return unknown_attr(p, stmt, &w, slots, n);
        if (slots[i].col)
            return rs_parse_fail(p, w.line, w.col, "%s: attribute '%s' given twice", stmt,
                                 slots[i].name);
        slots[i].col = w.col;
        rs_status st = rs_parse_arg(p, &w, slots[i].type, slots[i].dest);
        if (st)
            return st;
    }
    for (int i = 0; i < n; i++)
        if (slots[i].required && !slots[i].col)
            return rs_parse_fail(p, sw->line, sw->col, "%s: missing attribute '%s'", stmt,
                                 slots[i].name);
    return RS_OK;
}

/* Room for one more element in an array of *cap elements holding count.
 * Returns the (possibly moved) array, or NULL with the old one intact. */
static void *grow(void *arr, size_t *cap, int count, size_t elem)
{
    if ((size_t)count < *cap)
        return arr;
    if (count == INT_MAX)
        return NULL;
    size_t ncap = *cap ? *cap * 2 : 8;
    if (ncap > SIZE_MAX / elem)
        return NULL;
    void *q = realloc(arr, ncap * elem);
    if (q)
        *cap = ncap;
    return q;
}

rs_status rs_parse_light(parser *p, const rs_word *stmt)
{
    rs_light l = {.position = {0, 0, 0}, .color = {1, 1, 1}, .line = stmt->line};
    slot slots[] = {{"position", ARG_VEC3, &l.position, 1, 0},
                    {"color", ARG_COLOR, &l.color, 0, 0}};
    rs_status st = parse_attrs(p, "light", stmt, slots, 2);
    if (st)
        return st;
    rs_light *q = grow(p->s->lights, &p->cap_lights, p->s->nlights, sizeof *q);
    if (!q)
        return rs_error_set(p->e, RS_ERR_NOMEM, p->file, stmt->line, stmt->col,
                            "out of memory for light %d", p->s->nlights + 1);
    p->s->lights = q;
    q[p->s->nlights++] = l;
    return RS_OK;
}

/* An object statement of kind k: the kind's attributes (all required) and
 * "color" (white if absent), then the kind's own check, whose complaint is
 * placed at the attribute it names. */
rs_status rs_parse_object(parser *p, const rs_word *stmt, int k)
{
    const rs_kind_info *ki = rs_kinds[k];
    if (ki->nattrs < 0 || ki->nattrs > MAX_SLOTS - 3 - RS_MAT_COUNT)
        return rs_parse_fail(p, stmt->line, stmt->col, "%s: kind has %d attributes, more than %d",
                             ki->name, ki->nattrs, MAX_SLOTS - 3 - RS_MAT_COUNT);
    rs_object o;
    memset(&o, 0, sizeof o);
    o.kind = (rs_kind)k;
    o.color = (rs_color){1, 1, 1};
    o.line = stmt->line;
    slot slots[MAX_SLOTS];
    int n = ki->nattrs;
    for (int i = 0; i < n; i++)
        slots[i] = (slot){ki->attrs[i].name, ki->attrs[i].type == RS_ATTR_REAL ? ARG_REAL : ARG_VEC3,
                          (char *)&o + ki->attrs[i].offset, 1, 0};
    slots[n] = (slot){"color", ARG_COLOR, &o.color, 0, 0};
    o.mat = rs_material_default();
    real *mat = &o.mat.diffuse; /* rs_material is RS_MAT_COUNT reals in order */
    for (int i = 0; i < RS_MAT_COUNT; i++)
        slots[n + 1 + i] = (slot){rs_parse_materials[i].name, ARG_REAL, mat + i, 0, 0};
    o.square = 1;
    const int nc = n + 1 + RS_MAT_COUNT; /* then the checker's two */
    slots[nc] = (slot){"checker", ARG_COLOR, &o.color2, 0, 0};
    slots[nc + 1] = (slot){"square", ARG_REAL, &o.square, 0, 0};
    rs_status st = parse_attrs(p, ki->name, stmt, slots, nc + 2);
    if (st)
        return st;
    o.checker = slots[nc].col;
    if (!(o.square > 0) || !isfinite(o.square))
        return rs_parse_fail(p, stmt->line, slots[nc + 1].col, "%s: square %Lg must be above 0",
                             ki->name, (long double)o.square);
    for (int i = 0; i < RS_MAT_COUNT; i++) {
        const slot *sl = &slots[n + 1 + i];
        const material_attr *m = &rs_parse_materials[i];
        o.mat_col[i] = sl->col;
        const real v = mat[i];
        if (sl->col && (v > m->hi || v < m->lo || (m->lo_open && v == m->lo)))
            return m->lo_open
                       ? rs_parse_fail(p, stmt->line, sl->col,
                                       "%s: %s %Lg must be above %g and at most %g", ki->name,
                                       m->name, (long double)v, (double)m->lo, (double)m->hi)
                       : rs_parse_fail(p, stmt->line, sl->col, "%s: %s %Lg is outside %g..%g",
                                       ki->name, m->name, (long double)v, (double)m->lo,
                                       (double)m->hi);
    }
    if (ki->validate) {
        rs_error ve;
        int bad = -1;
        memset(&ve, 0, sizeof ve);
        if (ki->validate(&o, &bad, &ve) != RS_OK) {
            int col = bad >= 0 && bad < n ? slots[bad].col : stmt->col;
            if (p->e) { /* the kind's message, placed at the attribute at fault */
                *p->e = ve;
                snprintf(p->e->file, sizeof p->e->file, "%s", p->file ? p->file : "");
                p->e->line = stmt->line;
                p->e->col = col;
            }
            return RS_ERR_PARSE;
        }
    }
    rs_object *q = grow(p->s->objects, &p->cap_objects, p->s->nobjects, sizeof *q);
    if (!q)
        return rs_error_set(p->e, RS_ERR_NOMEM, p->file, stmt->line, stmt->col,
                            "out of memory for object %d", p->s->nobjects + 1);
    p->s->objects = q;
    q[p->s->nobjects++] = o;
    return RS_OK;
}
