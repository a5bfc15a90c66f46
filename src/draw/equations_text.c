/*
 * equations_text.c — draw: the pieces of a line of the equations panel:
 * markup, plain text, the lecture's names typeset, and numbers that remember
 * where they sit and their exact value.
 *
 * A line's markup grows piece by piece; `plain` counts the bytes of its text
 * without the markup, which are the columns pango reports under the pointer,
 * so that each number shown rounded can be found again for its tooltip.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw/equations_internal.h"

/* Markup that adds no plain text. */
void rs_eq_tag(rs_eq_line *l, const char *markup) { rs_text_cat(l->markup, sizeof l->markup, "%s", markup); }

/* Plain text, escaped; counts towards the byte columns of values. */
void rs_eq_plain(rs_eq_line *l, const char *s)
{
    char esc[512];
    rs_text_escape(s, esc, sizeof esc);
    size_t before = strlen(l->markup);
    rs_text_cat(l->markup, sizeof l->markup, "%s", esc);
    if (strlen(l->markup) > before)
        l->plain += (int)strlen(s);
}

rs_eq_line *rs_eq_add_line(rs_eq_text *t, rs_eq_kind kind, int object)
{
    if (t->n >= RS_EQ_MAX_LINES)
        return NULL;
    rs_eq_line *l = &t->lines[t->n++];
    memset(l, 0, sizeof *l);
    l->kind = kind;
    l->object = object;
    return l;
}

/* A number rounded to `digits`, remembered with its place and its exact
 * value for the tooltip; round-off noise, a value below RS_TEXT_NOISE times
 * `scale` (the largest of the numbers it is read with), is shown as 0. */
void rs_eq_num_in(rs_eq_text *t, rs_eq_line *l, double v, double scale, int digits,
                  const char *name)
{
    char s[64] = "?";
    const int hidden = rs_conceals(t->conceal, name);
    if (!hidden) {
        rs_text_num(rs_text_denoise(v, scale), digits, s, sizeof s);
        rs_lang_localize_number(t->lang, s, sizeof s);
    }
    int start = l->plain;
    rs_eq_plain(l, s);
    if (!hidden && t->nvalues < RS_EQ_MAX_VALUES) { /* no tooltip gives a hidden value away */
        rs_eq_value *val = &t->values[t->nvalues++];
        val->line = (int)(l - t->lines);
        val->start = start;
        val->end = l->plain;
        val->v = v;
        val->name = name;
    }
}

void rs_eq_num(rs_eq_text *t, rs_eq_line *l, double v, int digits, const char *name)
{
    rs_eq_num_in(t, l, v, fabs(v), digits, name);
}

static double vmax(dvec3 v) { return fmax(fabs(v.x), fmax(fabs(v.y), fabs(v.z))); }

/* A vector inline: "(x, y, z)", its separators' spaces no-break spaces so
 * that a line wraps between tuples, never inside one. */
void rs_eq_vec(rs_eq_text *t, rs_eq_line *l, dvec3 v, int digits, const char *name)
{
    const double m = vmax(v);
    char sep[16];
    snprintf(sep, sizeof sep, "%s", rs_lang_list_sep(t->lang));
    char *sp = strchr(sep, ' ');
    if (sp && strlen(sep) + 2 < sizeof sep) { /* U+00A0 for the space */
        memmove(sp + 2, sp + 1, strlen(sp + 1) + 1);
        sp[0] = '\xC2';
        sp[1] = '\xA0';
    }
    rs_eq_plain(l, "(");
    rs_eq_num_in(t, l, v.x, m, digits, name);
    rs_eq_plain(l, sep);
    rs_eq_num_in(t, l, v.y, m, digits, name);
    rs_eq_plain(l, sep);
    rs_eq_num_in(t, l, v.z, m, digits, name);
    rs_eq_plain(l, ")");
}

/* A vector in the columns of RS_EQ_TABS_VECTOR, after its "name =". */
void rs_eq_vec_cols(rs_eq_text *t, rs_eq_line *l, dvec3 v, int digits, const char *name)
{
    const double m = vmax(v);
    l->tabs = RS_EQ_TABS_VECTOR;
    /* the separator's first character: "," or ";" where the comma is the decimal one */
    const char sep[3] = {rs_lang_list_sep(t->lang)[0], '\t', '\0'};
    rs_eq_plain(l, "\t(\t");
    rs_eq_num_in(t, l, v.x, m, digits, name);
    rs_eq_plain(l, sep);
    rs_eq_num_in(t, l, v.y, m, digits, name);
    rs_eq_plain(l, sep);
    rs_eq_num_in(t, l, v.z, m, digits, name);
    rs_eq_plain(l, ")");
}

/* A term's name typeset: vectors of one letter get an arrow, a suffix after
 * '_' or trailing digits become a subscript ("s_near" → s with "near" below,
 * "s1" → s₁); "f⊥" gets its arrow over the f. */
void rs_eq_name(rs_eq_line *l, const char *nm, int dim)
{
    const char *us = strchr(nm, '_');
    size_t base = us ? (size_t)(us - nm) : strlen(nm);
    if (!us)
        while (base > 1 && nm[base - 1] >= '0' && nm[base - 1] <= '9')
            base--;
    char b[64];
    snprintf(b, sizeof b, "%.*s", (int)base, nm);
    /* "f⊥", the part of f across an axis: the arrow over f, before the ⊥ */
    const size_t perp = base > 3 && strcmp(b + base - 3, "\xE2\x8A\xA5") == 0 ? base - 3 : base;
    rs_eq_tag(l, "<i>");
    if (dim == 3 && g_utf8_strlen(b, (gssize)perp) == 1) {
        char one[8];
        snprintf(one, sizeof one, "%.*s", (int)perp, b);
        rs_eq_plain(l, one);
        rs_eq_plain(l, ARROW);
        rs_eq_plain(l, b + perp);
    } else {
        rs_eq_plain(l, b);
    }
    rs_eq_tag(l, "</i>");
    const char *sub = us ? us + 1 : nm + base;
    if (*sub) {
        rs_eq_tag(l, RS_SUB);
        rs_eq_plain(l, sub);
        rs_eq_tag(l, RS_SUB_END);
    }
}
