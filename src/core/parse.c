/*
 * parse.c — core: the scene text format (docs/scene-format.md) into an rs_scene.
 *
 * Layer: core (C11 + libm). Depends on scene.h, object.h, lexer.h.
 *
 * One statement a line. The camera statements (observer, target, angle,
 * screen, up) and background are one-offs with numbers in a fixed order;
 * light and the object kinds take named attributes in any order. Object
 * statements are read from the kind table rs_kinds[], so a new kind needs no
 * change here. Every error names the line and the column of the word at
 * fault, and suggests the nearest known word for a typo. The effects and
 * material statements (effects, ambient, and the material attributes every
 * object takes) are read here too; a material attribute whose effect is off
 * is not an error but a warning, kept in s->warnings. Camera geometry
 * (Po = Pa, VV ∥ UP, alpha, Tx and Ty ranges) is not judged here: the camera
 * check does that later and points at the statement's line in s->lines.
 */
#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "accel.h"
#include "lexer.h"
#include "scene.h"

/* How the numbers after a statement or attribute name are read. */
typedef enum arg_type {
    ARG_REAL,   /* one number */
    ARG_VEC3,   /* three numbers X Y Z */
    ARG_COLOR,  /* three numbers R G B, each in [0, 1] */
    ARG_SCREEN  /* two whole numbers Tx Ty */
} arg_type;

/* A statement that may appear at most once, with its numbers in order. */
typedef struct one_off {
    const char *name;
    arg_type type;
    size_t dest;         /* offsetof(rs_scene, ...) of what it sets */
    const char *missing; /* why it is needed and an example; NULL if optional */
} one_off;

enum { ST_OBSERVER, ST_TARGET, ST_ANGLE, ST_SCREEN, ST_UP, ST_BACKGROUND, ST_AMBIENT, ST_COUNT };

static const one_off one_offs[ST_COUNT] = {
    [ST_OBSERVER] = {"observer", ARG_VEC3, offsetof(rs_scene, camera.Po),
                     "(Po, the observer position), e.g. observer 0 1 10"},
    [ST_TARGET] = {"target", ARG_VEC3, offsetof(rs_scene, camera.Pa),
                   "(Pa, the target position), e.g. target 0 1 0"},
    [ST_ANGLE] = {"angle", ARG_REAL, offsetof(rs_scene, camera.alpha),
                  "(alpha, the horizontal viewing angle in degrees), e.g. angle 60"},
    [ST_SCREEN] = {"screen", ARG_SCREEN, offsetof(rs_scene, camera),
                   "(Tx \u00d7 Ty, the physical screen in pixels), e.g. screen 320 240"},
    [ST_UP] = {"up", ARG_VEC3, offsetof(rs_scene, camera.UP), NULL},
    [ST_BACKGROUND] = {"background", ARG_COLOR, offsetof(rs_scene, background), NULL},
    [ST_AMBIENT] = {"ambient", ARG_REAL, offsetof(rs_scene, effects.ambient), NULL},
};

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

/* The material attributes, in rs_material's order, with the effect each
 * needs, the range it must lie in, and why, for messages. */
static const struct {
    const char *name;
    unsigned effect;   /* RS_FX_* bits, any of which uses it */
    const char *needs; /* the effect words, for the warning */
    real lo, hi;       /* allowed range, inclusive unless lo_open */
    int lo_open;
} materials[RS_MAT_COUNT] = {
    [RS_MAT_DIFFUSE] = {"diffuse", RS_FX_LAMBERT | RS_FX_PHONG, "lambert or phong", 0, 1, 0},
    [RS_MAT_SPECULAR] = {"specular", RS_FX_PHONG, "phong", 0, 1, 0},
    [RS_MAT_SHININESS] = {"shininess", RS_FX_PHONG, "phong", 0, 10000, 1},
    [RS_MAT_REFLECT] = {"reflect", RS_FX_REFLECTION, "reflection DEPTH", 0, 1, 0},
    [RS_MAT_TRANSMIT] = {"transmit", RS_FX_REFRACTION, "refraction DEPTH", 0, 1, 0},
    [RS_MAT_IOR] = {"ior", RS_FX_REFRACTION, "refraction DEPTH", 0, 100, 1},
};

/* What the statements of one text share while it is read. */
typedef struct parser {
    rs_scene *s;
    rs_lexer lx;
    const char *file;
    rs_error *e;
    int first[ST_COUNT]; /* line of each one-off statement, 0 until seen */
    int ambient_col;     /* column of the ambient statement's word */
    int effects_line;    /* line of the effects statement, 0 until seen */
    size_t cap_objects, cap_lights;
} parser;

/* Fills the error with the file and position and returns RS_ERR_PARSE. */
static rs_status fail(parser *p, int line, int col, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

static rs_status fail(parser *p, int line, int col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    rs_error_setv(p->e, RS_ERR_PARSE, p->file, line, col, fmt, ap);
    va_end(ap);
    return RS_ERR_PARSE;
}

/* "'abc'" for a word, "the end of the line" for none: what was found. */
static void found(const rs_word *w, char *buf, size_t n)
{
    char q[64];
    rs_lex_quote(w, q, sizeof q);
    snprintf(buf, n, "%s%s%s", w->p ? "'" : "", q, w->p ? "'" : "");
}

/* The closest of names[0..n) to w, or NULL if none is close enough to be a
 * typo of it: one edit for names of up to 3 letters, two for longer ones,
 * and fewer edits than w has letters ("d" is no typo of the triangle's "a"). */
static const char *suggest(const rs_word *w, const char *const *names, int n)
{
    const char *best = NULL;
    int best_d = INT_MAX;
    for (int i = 0; i < n; i++) {
        int d = rs_lex_distance(w, names[i]);
        int limit = strlen(names[i]) <= 3 ? 1 : 2;
        if (d <= limit && d < (int)w->len && d < best_d) {
            best = names[i];
            best_d = d;
        }
    }
    return best;
}

/* Writes names[0..n) as "a, b, c" for a message. */
static void list_names(const char *const *names, int n, char *buf, size_t size)
{
    size_t o = 0;
    buf[0] = '\0';
    for (int i = 0; i < n && o < size; i++) {
        int k = snprintf(buf + o, size - o, "%s%s", i ? ", " : "", names[i]);
        if (k < 0)
            break;
        o += (size_t)k;
    }
}

/* The number a word means when it is written with a decimal comma, as in
 * Portuguese ("0,5" gives "0.5" in buf): digits, one comma, digits. Returns
 * 0 for any other word. */
static int comma_number(const rs_word *w, char *buf, size_t n)
{
    size_t digits = 0, commas = 0, at = 0;
    if (!w->p || w->len >= 40)
        return 0;
    for (size_t i = 0; i < w->len; i++) {
        const char c = w->p[i];
        if (c == ',')
            commas++, at = i;
        else if ((c >= '0' && c <= '9') || (i == 0 && (c == '-' || c == '+')))
            digits += c >= '0' && c <= '9';
        else
            return 0;
    }
    if (commas != 1 || digits == 0 || at == 0 || at + 1 == w->len)
        return 0;
    snprintf(buf, n, "%.*s.%.*s", (int)at, w->p, (int)(w->len - at - 1), w->p + at + 1);
    return 1;
}

/* Reports a word that should have been a number. `after` is the statement or
 * attribute name it follows; `count` and `names` say what was expected. */
static rs_status number_error(parser *p, const rs_word *w, rs_num r, const rs_word *after,
                              int count, const char *names)
{
    char what[80], a[64];
    found(w, what, sizeof what);
    rs_lex_quote(after, a, sizeof a);
    switch (r) {
    case RS_NUM_NONFINITE:
        return fail(p, w->line, w->col, "non-finite number %s", what);
    case RS_NUM_OVERFLOW:
        return fail(p, w->line, w->col, "number %s is too large", what);
    case RS_NUM_TOO_LONG:
        return fail(p, w->line, w->col, "number %s has more than %d characters", what,
                    RS_NUM_MAX);
    default: {
        char fix[48];
        if (comma_number(w, fix, sizeof fix)) {
            if (count == 1)
                return fail(p, w->line, w->col,
                            "expected a number after '%s', found %s; write %s (a decimal point, "
                            "not a comma)",
                            a, what, fix);
            return fail(p, w->line, w->col,
                        "expected %d numbers after '%s' (%s), found %s; write %s (a decimal "
                        "point, not a comma)",
                        count, a, names, what, fix);
        }
        if (count == 1)
            return fail(p, w->line, w->col, "expected a number after '%s', found %s", a, what);
        return fail(p, w->line, w->col, "expected %d numbers after '%s' (%s), found %s", count,
                    a, names, what);
    }
    }
}

/* Reads one number of a `count`-number argument into *out. */
static rs_status read_real(parser *p, const rs_word *after, int count, const char *names,
                           real *out)
{
    rs_word w;
    rs_lex_word(&p->lx, &w);
    rs_num r = rs_lex_real(&w, out);
    return r == RS_NUM_OK ? RS_OK : number_error(p, &w, r, after, count, names);
}

static rs_status read_vec3(parser *p, const rs_word *after, vec3 *v)
{
    rs_status st;
    if ((st = read_real(p, after, 3, "X Y Z", &v->x)) ||
        (st = read_real(p, after, 3, "X Y Z", &v->y)) ||
        (st = read_real(p, after, 3, "X Y Z", &v->z)))
        return st;
    return RS_OK;
}

/* One colour channel: a number in [0, 1]. A whole number in 2..255 is most
 * likely a 0..255 value, so the message shows the division that converts it. */
static rs_status read_channel(parser *p, const rs_word *after, real *out)
{
    rs_word w;
    rs_lex_word(&p->lx, &w);
    rs_num r = rs_lex_real(&w, out);
    if (r != RS_NUM_OK)
        return number_error(p, &w, r, after, 3, "R G B");
    if (*out >= 0 && *out <= 1)
        return RS_OK;
    char a[64], v[64];
    rs_lex_quote(after, a, sizeof a);
    rs_lex_quote(&w, v, sizeof v);
    if (*out > 1 && *out <= 255 && *out == r_floor(*out))
        return fail(p, w.line, w.col,
                    "'%s' value %s is outside 0..1 (for 0..255 values, divide by 255: "
                    "%s/255 = %.3f)",
                    a, v, v, (double)(*out / 255));
    return fail(p, w.line, w.col, "'%s' value %s is outside 0..1 (each of R G B is 0..1)", a, v);
}

static rs_status read_color(parser *p, const rs_word *after, rs_color *c)
{
    rs_status st;
    if ((st = read_channel(p, after, &c->r)) || (st = read_channel(p, after, &c->g)) ||
        (st = read_channel(p, after, &c->b)))
        return st;
    return RS_OK;
}

/* Tx or Ty: any whole number that fits, so that the camera check, not the
 * parser, explains why 0 or 20000 pixels cannot be a screen. */
static rs_status read_screen_side(parser *p, const char *side, int *out)
{
    rs_word w;
    rs_lex_word(&p->lx, &w);
    rs_num r = rs_lex_whole(&w, -1000000000L, 1000000000L, out);
    char what[80];
    found(&w, what, sizeof what);
    switch (r) {
    case RS_NUM_OK:
        return RS_OK;
    case RS_NUM_NOT_WHOLE:
        return fail(p, w.line, w.col, "screen: %s must be a whole number", side);
    case RS_NUM_RANGE:
        rs_lex_quote(&w, what, sizeof what);
        return fail(p, w.line, w.col, "screen: %s = %s is out of range (a screen has 1..%d "
                    "pixels a side)", side, what, RS_SCREEN_MAX);
    case RS_NUM_NONFINITE:
        return fail(p, w.line, w.col, "non-finite number %s", what);
    default:
        return fail(p, w.line, w.col, "expected 2 whole numbers after 'screen' (Tx Ty), found %s",
                    what);
    }
}

/* Reads the numbers of one argument of the given type into dest. */
static rs_status read_arg(parser *p, const rs_word *after, arg_type t, void *dest)
{
    switch (t) {
    case ARG_REAL:
        return read_real(p, after, 1, "", dest);
    case ARG_VEC3:
        return read_vec3(p, after, dest);
    case ARG_COLOR:
        return read_color(p, after, dest);
    case ARG_SCREEN: {
        rs_camera_data *d = dest;
        rs_status st = read_screen_side(p, "Tx", &d->Tx);
        return st ? st : read_screen_side(p, "Ty", &d->Ty);
    }
    }
    return RS_OK;
}

/* A one-off statement: its numbers in order, then nothing else on the line. */
static rs_status parse_one_off(parser *p, const rs_word *stmt, int i)
{
    const one_off *o = &one_offs[i];
    if (p->first[i])
        return fail(p, stmt->line, stmt->col, "duplicate '%s' statement (the first is on line %d)",
                    o->name, p->first[i]);
    p->first[i] = stmt->line;
    rs_status st = read_arg(p, stmt, o->type, (char *)p->s + o->dest);
    if (st)
        return st;
    rs_word w;
    if (rs_lex_word(&p->lx, &w)) {
        char what[80];
        found(&w, what, sizeof what);
        return fail(p, w.line, w.col, "unexpected %s after the statement", what);
    }
    return RS_OK;
}

/* Reports a word that names no attribute of statement `stmt`. */
static rs_status unknown_attr(parser *p, const char *stmt, const rs_word *w, const slot *slots,
                              int n)
{
    const char *names[MAX_SLOTS];
    char list[256], what[80];
    real ignored;
    for (int i = 0; i < n; i++)
        names[i] = slots[i].name;
    found(w, what, sizeof what);
    const char *near = suggest(w, names, n);
    if (near)
        return fail(p, w->line, w->col, "%s: unknown attribute %s (did you mean '%s'?)", stmt,
                    what, near);
    list_names(names, n, list, sizeof list);
    if (rs_lex_real(w, &ignored) == RS_NUM_OK)
        return fail(p, w->line, w->col, "%s: expected an attribute name (%s), found the number %s",
                    stmt, list, what);
    return fail(p, w->line, w->col, "%s: unknown attribute %s (the attributes are %s)", stmt,
                what, list);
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
            return fail(p, w.line, w.col, "%s: attribute '%s' given twice", stmt, slots[i].name);
        slots[i].col = w.col;
        rs_status st = read_arg(p, &w, slots[i].type, slots[i].dest);
        if (st)
            return st;
    }
    for (int i = 0; i < n; i++)
        if (slots[i].required && !slots[i].col)
            return fail(p, sw->line, sw->col, "%s: missing attribute '%s'", stmt, slots[i].name);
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

static rs_status parse_light(parser *p, const rs_word *stmt)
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
static rs_status parse_object(parser *p, const rs_word *stmt, int k)
{
    const rs_kind_info *ki = rs_kinds[k];
    if (ki->nattrs < 0 || ki->nattrs > MAX_SLOTS - 3 - RS_MAT_COUNT)
        return fail(p, stmt->line, stmt->col, "%s: kind has %d attributes, more than %d", ki->name,
                    ki->nattrs, MAX_SLOTS - 3 - RS_MAT_COUNT);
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
        slots[n + 1 + i] = (slot){materials[i].name, ARG_REAL, mat + i, 0, 0};
    o.square = 1;
    const int nc = n + 1 + RS_MAT_COUNT; /* then the checker's two */
    slots[nc] = (slot){"checker", ARG_COLOR, &o.color2, 0, 0};
    slots[nc + 1] = (slot){"square", ARG_REAL, &o.square, 0, 0};
    rs_status st = parse_attrs(p, ki->name, stmt, slots, nc + 2);
    if (st)
        return st;
    o.checker = slots[nc].col;
    if (!(o.square > 0) || !isfinite(o.square))
        return fail(p, stmt->line, slots[nc + 1].col, "%s: square %Lg must be above 0", ki->name,
                    (long double)o.square);
    for (int i = 0; i < RS_MAT_COUNT; i++) {
        const slot *sl = &slots[n + 1 + i];
        o.mat_col[i] = sl->col;
        const real v = mat[i];
        if (sl->col && (v > materials[i].hi || v < materials[i].lo ||
                        (materials[i].lo_open && v == materials[i].lo)))
            return materials[i].lo_open
                       ? fail(p, stmt->line, sl->col, "%s: %s %Lg must be above %g and at most %g",
                              ki->name, materials[i].name, (long double)v, (double)materials[i].lo,
                              (double)materials[i].hi)
                       : fail(p, stmt->line, sl->col, "%s: %s %Lg is outside %g..%g", ki->name,
                              materials[i].name, (long double)v, (double)materials[i].lo,
                              (double)materials[i].hi);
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

/* A statement name that is none of the known ones: suggest the nearest. */
static rs_status unknown_statement(parser *p, const rs_word *w)
{
    const char *names[ST_COUNT + 2 + RS_KIND_COUNT];
    int n = 0;
    char what[80], list[400];
    real ignored;
    for (int i = 0; i < ST_COUNT; i++)
        names[n++] = one_offs[i].name;
    names[n++] = "light";
    names[n++] = "effects";
    for (int k = 0; k < RS_KIND_COUNT; k++)
        if (rs_kinds[k]->name)
            names[n++] = rs_kinds[k]->name;
    found(w, what, sizeof what);
    if (rs_lex_real(w, &ignored) == RS_NUM_OK)
        return fail(p, w->line, w->col,
                    "expected a statement name, found the number %s (a statement fits on one line)",
                    what);
    const char *near = suggest(w, names, n);
    if (near)
        return fail(p, w->line, w->col, "unknown statement %s (did you mean '%s'?)", what, near);
    list_names(names, n, list, sizeof list);
    return fail(p, w->line, w->col, "unknown statement %s (the statements are %s)", what, list);
}

/* The effect words, in the order of their bits after "flat". */
static const char *const effect_words[] = {"flat",      "lambert",   "phong",    "shadows",
                                           "reflection", "refraction", "antialias"};
enum { EW_FLAT, EW_LAMBERT, EW_PHONG, EW_SHADOWS, EW_REFLECTION, EW_REFRACTION, EW_ANTIALIAS,
       EW_COUNT };

/* The whole number after an effect word, in lo..hi. */
static rs_status effect_number(parser *p, const rs_word *after, int lo, int hi, const char *what,
                               int *out)
{
    rs_word w;
    rs_lex_word(&p->lx, &w);
    char q[80], a[64];
    found(&w, q, sizeof q);
    rs_lex_quote(after, a, sizeof a);
    rs_num r = rs_lex_whole(&w, -1000000000L, 1000000000L, out);
    if (r == RS_NUM_NOT_WHOLE)
        return fail(p, w.line, w.col, "effects: %s %s must be a whole number", a, what);
    if (r != RS_NUM_OK)
        return fail(p, w.line, w.col, "effects: expected %s after '%s', found %s", what, a, q);
    if (*out < lo || *out > hi)
        return fail(p, w.line, w.col, "effects: %s %s %d is outside %d..%d", a, what, *out, lo, hi);
    return RS_OK;
}

/* effects WORD...: which effects the scene asks for (docs/scene-format.md). */
static rs_status parse_effects(parser *p, const rs_word *stmt)
{
    if (p->effects_line)
        return fail(p, stmt->line, stmt->col,
                    "duplicate 'effects' statement (the first is on line %d)", p->effects_line);
    p->effects_line = stmt->line;
    rs_effects *fx = &p->s->effects;
    int seen[EW_COUNT] = {0}, nwords = 0;
    rs_word w;
    while (rs_lex_word(&p->lx, &w)) {
        int i = 0;
        while (i < EW_COUNT && !rs_lex_is(&w, effect_words[i]))
            i++;
        char what[80], list[160];
        if (i == EW_COUNT) {
            found(&w, what, sizeof what);
            const char *near = suggest(&w, effect_words, EW_COUNT);
            if (near)
                return fail(p, w.line, w.col, "effects: unknown effect %s (did you mean '%s'?)",
                            what, near);
            list_names(effect_words, EW_COUNT, list, sizeof list);
            return fail(p, w.line, w.col, "effects: unknown effect %s (the effects are %s)", what,
                        list);
        }
        if (seen[i])
            return fail(p, w.line, w.col, "effects: '%s' given twice", effect_words[i]);
        seen[i] = w.col;
        nwords++;
        rs_status st = RS_OK;
        switch (i) {
        case EW_LAMBERT: fx->on |= RS_FX_LAMBERT; break;
        case EW_PHONG: fx->on |= RS_FX_PHONG; break;
        case EW_SHADOWS: fx->on |= RS_FX_SHADOWS; break;
        case EW_REFLECTION:
            fx->on |= RS_FX_REFLECTION;
            st = effect_number(p, &w, 0, RS_DEPTH_MAX, "DEPTH", &fx->reflection_depth);
            break;
        case EW_REFRACTION:
            fx->on |= RS_FX_REFRACTION;
            st = effect_number(p, &w, 0, RS_DEPTH_MAX, "DEPTH", &fx->refraction_depth);
            break;
        case EW_ANTIALIAS:
            st = effect_number(p, &w, 1, RS_ANTIALIAS_MAX, "N", &fx->antialias);
            break;
        default: break; /* flat: the lecture's colour, the default */
        }
        if (st)
            return st;
    }
    if (!nwords) {
        char list[160];
        list_names(effect_words, EW_COUNT, list, sizeof list);
        return fail(p, w.line, w.col, "effects: expected at least one effect (%s)", list);
    }
    if (seen[EW_FLAT] && (seen[EW_LAMBERT] || seen[EW_PHONG]))
        return fail(p, stmt->line, seen[EW_LAMBERT] ? seen[EW_LAMBERT] : seen[EW_PHONG],
                    "effects: '%s' shades surfaces, 'flat' does not: give one of them",
                    seen[EW_LAMBERT] ? "lambert" : "phong");
    if (seen[EW_SHADOWS] && !rs_effects_lit(fx))
        return fail(p, stmt->line, seen[EW_SHADOWS],
                    "effects: 'shadows' needs 'lambert' or 'phong' (a flat colour has no light to block)");
    return RS_OK;
}

rs_status rs_effects_parse(rs_effects *fx, const char *text, size_t len, const char *file,
                           rs_error *e)
{
    rs_scene s;
    memset(&s, 0, sizeof s);
    snprintf(s.file, sizeof s.file, "%s", file ? file : "");
    s.effects.antialias = 1;
    s.effects.ambient = fx->ambient;
    parser p;
    memset(&p, 0, sizeof p);
    p.s = &s;
    p.file = s.file;
    p.e = e;
    rs_lex_init(&p.lx, text, len);
    rs_word w = {0};
    if (!rs_lex_line(&p.lx) || (rs_lex_word(&p.lx, &w), !rs_lex_is(&w, "effects")))
        return fail(&p, 1, w.col ? w.col : 1, "expected an 'effects' statement");
    rs_status st = parse_effects(&p, &w);
    if (st == RS_OK && rs_lex_line(&p.lx))
        return fail(&p, 1, 1, "one 'effects' statement, on one line");
    if (st == RS_OK)
        *fx = s.effects;
    return st;
}

/* Warnings for what the scene says but its effects do not use. */
static void warn(rs_scene *s, int line, int col, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

static void warn(rs_scene *s, int line, int col, const char *fmt, ...)
{
    if (s->nwarnings < RS_SCENE_WARNINGS) {
        va_list ap;
        va_start(ap, fmt);
        rs_error_setv(&s->warnings[s->nwarnings].e, RS_OK, s->file, line, col, fmt, ap);
        va_end(ap);
    }
    s->nwarnings++;
}

static void check_unused(parser *p)
{
    rs_scene *s = p->s;
    const unsigned on = s->effects.on;
    if (p->first[ST_AMBIENT] && !rs_effects_lit(&s->effects))
        warn(s, p->first[ST_AMBIENT], p->ambient_col,
             "'ambient' has no effect without 'effects lambert' or 'effects phong'");
    for (int k = 0; k < s->nobjects; k++) {
        const rs_object *o = &s->objects[k];
        /* in the order they stand on the line */
        for (int after = 0;;) {
            int i = -1;
            for (int m = 0; m < RS_MAT_COUNT; m++)
                if (o->mat_col[m] > after && (i < 0 || o->mat_col[m] < o->mat_col[i]))
                    i = m;
            if (i < 0)
                break;
            after = o->mat_col[i];
            if (!(on & materials[i].effect))
                warn(s, o->line, o->mat_col[i], "%s: '%s' has no effect without 'effects %s'",
                     rs_kinds[o->kind]->name, materials[i].name, materials[i].needs);
        }
    }
}

void rs_scene_warning_format(const rs_scene *s, int i, char *buf, size_t n)
{
    const rs_error *w = &s->warnings[i].e;
    snprintf(buf, n, "%s:%d:%d: warning: %s", s->file, w->line, w->col, w->msg);
}

int rs_effects_flat(const rs_effects *fx)
{
    return fx->on == 0 && fx->antialias <= 1; /* 0: a scene built in code, not parsed */
}

/* One line that holds a word: dispatch on its first word. */
static rs_status parse_statement(parser *p)
{
    rs_word w;
    rs_lex_word(&p->lx, &w);
    for (int i = 0; i < ST_COUNT; i++)
        if (rs_lex_is(&w, one_offs[i].name)) {
            if (i == ST_AMBIENT)
                p->ambient_col = w.col;
            return parse_one_off(p, &w, i);
        }
    if (rs_lex_is(&w, "effects"))
        return parse_effects(p, &w);
    if (rs_lex_is(&w, "light"))
        return parse_light(p, &w);
    int k = rs_kind_lookup(w.p, w.len);
    if (k >= 0)
        return parse_object(p, &w, k);
    return unknown_statement(p, &w);
}

/* The lecture's data cannot be guessed: each of Po, Pa, alpha and Tx × Ty
 * must be given. The message says what the statement means, with an example. */
static rs_status check_required(parser *p)
{
    for (int i = 0; i < ST_COUNT; i++)
        if (one_offs[i].missing && !p->first[i])
            return rs_error_set(p->e, RS_ERR_PARSE, p->file, 0, 0, "missing '%s' statement %s",
                                one_offs[i].name, one_offs[i].missing);
    return RS_OK;
}

rs_status rs_scene_parse(rs_scene *s, const char *text, size_t len, const char *file,
                         rs_error *e)
{
    memset(s, 0, sizeof *s);
    snprintf(s->file, sizeof s->file, "%s", file ? file : "");
    s->camera.UP = v3(0, 1, 0);
    s->background = (rs_color){0, 0, 0};
    s->effects.antialias = 1;
    s->effects.ambient = (real)0.1;

    parser p;
    memset(&p, 0, sizeof p);
    p.s = s;
    p.file = s->file;
    p.e = e;
    rs_lex_init(&p.lx, text, len);

    rs_status st = RS_OK;
    while (st == RS_OK && rs_lex_line(&p.lx))
        st = parse_statement(&p);
    if (st == RS_OK)
        st = check_required(&p);
    if (st == RS_OK && (s->effects.ambient < 0 || s->effects.ambient > 1))
        st = fail(&p, p.first[ST_AMBIENT], p.ambient_col, "ambient %Lg is outside 0..1",
                  (long double)s->effects.ambient);
    if (st == RS_OK)
        check_unused(&p);
    if (st != RS_OK) {
        rs_scene_free(s);
        return st;
    }
    s->lines.observer = p.first[ST_OBSERVER];
    s->lines.target = p.first[ST_TARGET];
    s->lines.angle = p.first[ST_ANGLE];
    s->lines.screen = p.first[ST_SCREEN];
    s->lines.up = p.first[ST_UP];
    /* the bounding volume hierarchy and the arrays by kind, once, at load */
    s->accel = malloc(sizeof *s->accel);
    if (!s->accel || rs_accel_build(s->accel, s) != RS_OK) {
        free(s->accel);
        s->accel = NULL;
        rs_scene_free(s);
        return rs_error_set(e, RS_ERR_NOMEM, s->file, 0, 0, "out of memory");
    }
    return RS_OK;
}

/* Reads all of f into a new buffer (*text, *len), but no more than max + 1
 * bytes, so that a stream with no end (/dev/zero) or a huge file is refused
 * without first filling memory. Returns 0 with errno set on a read error or
 * when memory runs out. */
static int read_all(FILE *f, size_t max, char **text, size_t *len)
{
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    if (!buf)
        return 0;
    for (;;) {
        n += fread(buf + n, 1, cap - n, f);
        if (ferror(f)) {
            int err = errno ? errno : EIO;
            free(buf);
            errno = err;
            return 0;
        }
        if (feof(f) || n > max)
            break;
        if (n == cap) {
            char *q = cap > SIZE_MAX / 2 ? NULL : realloc(buf, cap * 2);
            if (!q) {
                free(buf);
                errno = ENOMEM;
                return 0;
            }
            buf = q;
            cap *= 2;
        }
    }
    *text = buf;
    *len = n;
    return 1;
}

rs_status rs_scene_load(rs_scene *s, const char *path, rs_error *e)
{
    memset(s, 0, sizeof *s);
    errno = 0;
    FILE *f = fopen(path, "rb");
    char *text = NULL;
    size_t len = 0;
    if (!f || !read_all(f, RS_SCENE_MAX_BYTES, &text, &len)) {
        int err = errno ? errno : EIO;
        if (f)
            fclose(f);
        return rs_error_set(e, err == ENOMEM ? RS_ERR_NOMEM : RS_ERR_IO, path, 0, 0,
                            "cannot read: %s", strerror(err));
    }
    fclose(f);
    if (len > RS_SCENE_MAX_BYTES) {
        free(text);
        return rs_error_set(e, RS_ERR_PARSE, path, 0, 0,
                            "the file is larger than %d MiB, too large for a scene",
                            RS_SCENE_MAX_BYTES >> 20);
    }
    rs_status st = rs_scene_parse(s, text, len, path, e);
    free(text);
    return st;
}

void rs_scene_free(rs_scene *s)
{
    if (s->accel)
        rs_accel_free(s->accel);
    free(s->accel);
    s->accel = NULL;
    free(s->objects);
    free(s->lights);
    s->objects = NULL;
    s->lights = NULL;
    s->nobjects = 0;
    s->nlights = 0;
}
