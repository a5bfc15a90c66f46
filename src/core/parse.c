/*
 * parse.c — core: the scene text format (docs/scene-format.md) into an rs_scene.
 *
 * One statement a line. The camera statements (observer, target, angle,
 * screen, up) and background are one-offs with numbers in a fixed order,
 * read here; light and the object kinds take named attributes in any order
 * (parse_object.c), effects takes words (parse_effects.c). Object
 * statements are read from the kind table rs_kinds[], so a new kind needs no
 * change here. Every error names the line and the column of the word at
 * fault, and suggests the nearest known word for a typo. The effects and
 * material statements (effects, ambient, and the material attributes every
 * object takes) are read too; a material attribute whose effect is off
 * is not an error but a warning, kept in s->warnings (parse_warn.c). Camera
 * geometry (Po = Pa, VV ∥ UP, alpha, Tx and Ty ranges) is not judged here:
 * the camera check does that later and points at the statement's line in
 * s->lines.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "accel.h"
#include "parse_internal.h"

/* A statement that may appear at most once, with its numbers in order. */
typedef struct one_off {
    const char *name;
    arg_type type;
    size_t dest;         /* offsetof(rs_scene, ...) of what it sets */
    const char *missing; /* why it is needed and an example; NULL if optional */
} one_off;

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

/* A one-off statement: its numbers in order, then nothing else on the line. */
static rs_status parse_one_off(parser *p, const rs_word *stmt, int i)
{
    const one_off *o = &one_offs[i];
    if (p->first[i])
        return rs_parse_fail(p, stmt->line, stmt->col,
                             "duplicate '%s' statement (the first is on line %d)", o->name,
                             p->first[i]);
    p->first[i] = stmt->line;
    rs_status st = rs_parse_arg(p, stmt, o->type, (char *)p->s + o->dest);
    if (st)
        return st;
    rs_word w;
    if (rs_lex_word(&p->lx, &w)) {
        char what[80];
        rs_parse_found(&w, what, sizeof what);
        return rs_parse_fail(p, w.line, w.col, "unexpected %s after the statement", what);
    }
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
    rs_parse_found(w, what, sizeof what);
    if (rs_lex_real(w, &ignored) == RS_NUM_OK)
        return rs_parse_fail(p, w->line, w->col,
                             "expected a statement name, found the number %s (a statement fits "
                             "on one line)", what);
    const char *near = rs_parse_suggest(w, names, n);
    if (near)
        return rs_parse_fail(p, w->line, w->col, "unknown statement %s (did you mean '%s'?)",
                             what, near);
    rs_parse_list_names(names, n, list, sizeof list);
    return rs_parse_fail(p, w->line, w->col, "unknown statement %s (the statements are %s)",
                         what, list);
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
        return rs_parse_effects(p, &w);
    if (rs_lex_is(&w, "light"))
        return rs_parse_light(p, &w);
    int k = rs_kind_lookup(w.p, w.len);
    if (k >= 0)
        return rs_parse_object(p, &w, k);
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
        st = rs_parse_fail(&p, p.first[ST_AMBIENT], p.ambient_col, "ambient %Lg is outside 0..1",
                           (long double)s->effects.ambient);
    if (st == RS_OK)
        rs_parse_check_unused(&p);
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
