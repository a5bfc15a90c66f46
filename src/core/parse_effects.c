/*
 * parse_effects.c — core: the effects statement of a scene text, which
 * effects to compute (docs/scene-format.md, docs/effects.md), also read
 * alone for a host that chooses the effects of a scene already loaded.
 */
#include <stdio.h>
#include <string.h>

#include "parse_internal.h"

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

/* effects WORD...: which effects the scene asks for (docs/scene-format.md). */
rs_status rs_parse_effects(parser *p, const rs_word *stmt)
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
    rs_status st = rs_parse_effects(&p, &w);
    if (st == RS_OK && rs_lex_line(&p.lx))
        return rs_parse_fail(&p, 1, 1, "one 'effects' statement, on one line");
    if (st == RS_OK)
        *fx = s.effects;
    return st;
}
