/*
 * parse.c — core: the scene text format (docs/scene-format.md) into an rs_scene.
 *
 * One statement a line. The camera statements (observer, target, angle,
 * screen, up), background and ambient are one-offs with numbers in a fixed
 * order, read here with the numbers of parse_number.c; effects takes words,
 * also read here; light and the object kinds take named attributes in any
 * order (parse_object.c). Object statements are read from the kind table
 * rs_kinds[], so a new kind needs no change here. Every error names the
 * line and the column of the word at fault, and suggests the nearest known
 * word for a typo. A material attribute whose effect is off, or ambient
 * without a shading effect, is not an error but a warning, kept in
 * s->warnings. Camera geometry (Po = Pa, VV ∥ UP, alpha, Tx and Ty ranges)
 * is not judged here: the camera check does that later and points at the
 * statement's line in s->lines.
 *
 * In reading order: the messages' shared pieces, the one-off statements,
 * the effects statement, a line, the checks after the last line, the text
 * as a whole, and a file read whole with a bound on its size.
 */
#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "accel.h"
#include "input.h"
#include "parse_internal.h"

/* ---- messages: where, what was found, the nearest known name ------------------------- */

rs_status rs_parse_fail(parser *p, int line, int col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    rs_error_setv(p->e, RS_ERR_PARSE, p->file, line, col, fmt, ap);
    va_end(ap);
    return RS_ERR_PARSE;
}

void rs_parse_found(const rs_word *w, char *buf, size_t n)
{
    char q[64];
    rs_lex_quote(w, q, sizeof q);
    snprintf(buf, n, "%s%s%s", w->p ? "'" : "", q, w->p ? "'" : "");
}

/* A typo is one edit for names of up to 3 letters, two for longer ones,
 * and fewer edits than w has letters ("d" is no typo of the triangle's "a"). */
const char *rs_parse_suggest(const rs_word *w, const char *const *names, int n)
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

/* Scene words written in Portuguese, as a student of the lecture may write
 * them ("esfera", "cor"), with the scene's word for each. */
static const struct {
    const char *pt, *scene;
} portuguese[] = {
    {"observador", "observer"}, {"alvo", "target"},        {"ângulo", "angle"},
    {"angulo", "angle"},        {"tela", "screen"},        {"fundo", "background"},
    {"ambiente", "ambient"},    {"luz", "light"},          {"efeitos", "effects"},
    {"esfera", "sphere"},       {"plano", "plane"},        {"disco", "disk"},
    {"triângulo", "triangle"},  {"triangulo", "triangle"}, {"caixa", "box"},
    {"cilindro", "cylinder"},   {"toro", "torus"},         {"cor", "color"},
    {"centro", "center"},       {"raio", "radius"},        {"ponto", "point"},
    {"eixo", "axis"},           {"altura", "height"},      {"vértice", "apex"},
    {"vertice", "apex"},        {"posição", "position"},   {"posicao", "position"},
    {"difusa", "diffuse"},      {"especular", "specular"}, {"brilho", "shininess"},
    {"reflexão", "reflect"},    {"reflexao", "reflect"},   {"transmissão", "transmit"},
    {"transmissao", "transmit"},
};

const char *rs_parse_english(const rs_word *w)
{
    if (!w->p)
        return NULL;
    for (size_t i = 0; i < sizeof portuguese / sizeof portuguese[0]; i++)
        if (strlen(portuguese[i].pt) == w->len && memcmp(w->p, portuguese[i].pt, w->len) == 0)
            return portuguese[i].scene;
    return NULL;
}

void rs_parse_list_names(const char *const *names, int n, char *buf, size_t size)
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

/* ---- the one-off statements: numbers in a fixed order, at most once a text ----------- */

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

/* ---- the effects statement: which effects to compute (docs/effects.md) --------------- */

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
    rs_parse_found(&w, q, sizeof q);
    rs_lex_quote(after, a, sizeof a);
    rs_num r = rs_lex_whole(&w, -1000000000L, 1000000000L, out);
    if (r == RS_NUM_NOT_WHOLE)
        return rs_parse_fail(p, w.line, w.col, "effects: %s %s must be a whole number", a, what);
    if (r != RS_NUM_OK)
        return rs_parse_fail(p, w.line, w.col, "effects: expected %s after '%s', found %s",
                             what, a, q);
    if (*out < lo || *out > hi)
        return rs_parse_fail(p, w.line, w.col, "effects: %s %s %d is outside %d..%d", a, what,
                             *out, lo, hi);
    return RS_OK;
}

/* effects WORD...: which effects the scene asks for (docs/scene-format.md),
 * at most one such statement a text. */
static rs_status parse_effects(parser *p, const rs_word *stmt)
{
    if (p->effects_line)
        return rs_parse_fail(p, stmt->line, stmt->col,
                             "duplicate 'effects' statement (the first is on line %d)",
                             p->effects_line);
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
            rs_parse_found(&w, what, sizeof what);
            const char *near = rs_parse_suggest(&w, effect_words, EW_COUNT);
            if (near)
                return rs_parse_fail(p, w.line, w.col,
                                     "effects: unknown effect %s (did you mean '%s'?)", what, near);
            rs_parse_list_names(effect_words, EW_COUNT, list, sizeof list);
            return rs_parse_fail(p, w.line, w.col,
                                 "effects: unknown effect %s (the effects are %s)", what, list);
        }
        if (seen[i])
            return rs_parse_fail(p, w.line, w.col, "effects: '%s' given twice", effect_words[i]);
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
        rs_parse_list_names(effect_words, EW_COUNT, list, sizeof list);
        return rs_parse_fail(p, w.line, w.col, "effects: expected at least one effect (%s)", list);
    }
    if (seen[EW_FLAT] && (seen[EW_LAMBERT] || seen[EW_PHONG]))
        return rs_parse_fail(p, stmt->line, seen[EW_LAMBERT] ? seen[EW_LAMBERT] : seen[EW_PHONG],
                             "effects: '%s' shades surfaces, 'flat' does not: give one of them",
                             seen[EW_LAMBERT] ? "lambert" : "phong");
    if (seen[EW_SHADOWS] && !rs_effects_lit(fx))
        return rs_parse_fail(p, stmt->line, seen[EW_SHADOWS],
                             "effects: 'shadows' needs 'lambert' or 'phong' (a flat colour has no "
                             "light to block)");
    return RS_OK;
}

/* ---- a line: dispatch on its first word ---------------------------------------------- */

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
    const char *english = rs_parse_english(w);
    if (english)
        return rs_parse_fail(p, w->line, w->col,
                             "unknown statement %s (the scene's words are English: %.*s → %s)", what,
                             (int)w->len, w->p, english);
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
        return parse_effects(p, &w);
    if (rs_lex_is(&w, "light"))
        return rs_parse_light(p, &w);
    int k = rs_kind_lookup(w.p, w.len);
    if (k >= 0)
        return rs_parse_object(p, &w, k);
    return unknown_statement(p, &w);
}

/* ---- after the last line: what is missing, what the effects leave unused ------------- */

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

/* One warning more in s: kept while there is room, counted always. */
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

/* Warnings in p->s for what the scene says but its effects do not use
 * (ambient without a shading effect, a material attribute whose effect is
 * off). The scene is read all the same. */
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
            const material_attr *mat = &rs_parse_materials[i];
            if (!(on & mat->effect))
                warn(s, o->line, o->mat_col[i], "%s: '%s' has no effect without 'effects %s'",
                     rs_kinds[o->kind]->name, mat->name, mat->needs);
        }
    }
}

/* ---- the text as a whole ------------------------------------------------------------- */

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
        return rs_parse_fail(&p, 1, w.col ? w.col : 1, "expected an 'effects' statement");
    rs_status st = parse_effects(&p, &w);
    if (st == RS_OK && rs_lex_line(&p.lx))
        return rs_parse_fail(&p, 1, 1, "one 'effects' statement, on one line");
    if (st == RS_OK)
        *fx = s.effects;
    return st;
}

void rs_scene_warning_format(const rs_scene *s, int i, char *buf, size_t n)
{
    const rs_error *w = &s->warnings[i].e;
    snprintf(buf, n, "%s:%d:%d: warning: %s", s->file, w->line, w->col, w->msg);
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

/* ---- a file: read whole, with a bound on its size ------------------------------------ */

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
    FILE *f;
    const rs_status opened = rs_input_open(&f, path, e);
    if (opened != RS_OK)
        return opened;
    char *text = NULL;
    size_t len = 0;
    errno = 0;
    if (!read_all(f, RS_SCENE_MAX_BYTES, &text, &len)) {
        int err = errno ? errno : EIO;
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
