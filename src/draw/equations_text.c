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
    char s[64];
    rs_text_num(rs_text_denoise(v, scale), digits, s, sizeof s);
    rs_lang_localize_number(t->lang, s, sizeof s);
    int start = l->plain;
    rs_eq_plain(l, s);
    if (t->nvalues < RS_EQ_MAX_VALUES) {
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

/* A vector inline: "(x, y, z)". */
void rs_eq_vec(rs_eq_text *t, rs_eq_line *l, dvec3 v, int digits, const char *name)
{
    const double m = vmax(v);
    rs_eq_plain(l, "(");
    rs_eq_num_in(t, l, v.x, m, digits, name);
    rs_eq_plain(l, rs_lang_list_sep(t->lang));
    rs_eq_num_in(t, l, v.y, m, digits, name);
    rs_eq_plain(l, rs_lang_list_sep(t->lang));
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
 * "s1" → s₁). */
void rs_eq_name(rs_eq_line *l, const char *nm, int dim)
{
    const char *us = strchr(nm, '_');
    size_t base = us ? (size_t)(us - nm) : strlen(nm);
    if (!us)
        while (base > 1 && nm[base - 1] >= '0' && nm[base - 1] <= '9')
            base--;
    char b[64];
    snprintf(b, sizeof b, "%.*s", (int)base, nm);
    rs_eq_tag(l, "<i>");
    rs_eq_plain(l, b);
    if (dim == 3 && g_utf8_strlen(b, -1) == 1)
        rs_eq_plain(l, ARROW);
    rs_eq_tag(l, "</i>");
    const char *sub = us ? us + 1 : nm + base;
    if (*sub) {
        rs_eq_tag(l, RS_SUB);
        rs_eq_plain(l, sub);
        rs_eq_tag(l, RS_SUB_END);
    }
}
