/*
 * equations_object.c — draw: one tested object in the equations panel: its
 * heading, the implicit equation, the record's terms, the derivation of its
 * coefficients (symbolic form, numbers written in, value), the equation with
 * the line substituted, the roots, which one was taken or why none, X and N.
 *
 * A record holds numbers, never text: its equations are strings with {term}
 * fields, typeset here with the record's numbers rounded.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw/equations_internal.h"

/* An equation string of the core with an arrow over its one-letter vectors:
 * capital letters standing alone that the record does not list as scalars. */
static void equation(rs_eq_line *l, const char *eq, const rs_snap_record *tr)
{
    for (const char *p = eq ? eq : ""; *p;) {
        int alone = *p >= 'A' && *p <= 'Z' && (p == eq || !((p[-1] >= 'A' && p[-1] <= 'Z') || (p[-1] >= 'a' && p[-1] <= 'z'))) &&
                    !((p[1] >= 'A' && p[1] <= 'Z') || (p[1] >= 'a' && p[1] <= 'z') || (p[1] >= '0' && p[1] <= '9'));
        char one[2] = {*p, 0};
        rs_eq_plain(l, one);
        if (alone) {
            const rs_snap_term *m = rs_snap_term_find(tr, one);
            if (!m || m->dim == 3)
                rs_eq_plain(l, ARROW);
        }
        p++;
    }
}

/* The largest scalar of a record: what its coefficients are read against. */
static double scalar_scale(const rs_snap_record *tr)
{
    double m = 0;
    for (int i = 0; i < tr->nterms; i++)
        if (tr->terms[i].dim == 1)
            m = fmax(m, fabs(tr->terms[i].v[0]));
    return m;
}

/* The term named by the field open..close ("{name}", or "{name.x}" for a
 * vector's component, then *comp is 0..2; else −1); NULL if the record has
 * none of that name. */
static const rs_snap_term *field(const rs_snap_record *tr, const char *open, const char *close,
                                 int *comp)
{
    char nm[32];
    const size_t len = (size_t)(close - open - 1);
    *comp = -1;
    if (len >= sizeof nm)
        return NULL;
    memcpy(nm, open + 1, len);
    nm[len] = '\0';
    const rs_snap_term *m = rs_snap_term_find(tr, nm);
    if (!m && len > 2 && nm[len - 2] == '.' && nm[len - 1] >= 'x' && nm[len - 1] <= 'z') {
        *comp = nm[len - 1] - 'x';
        nm[len - 2] = '\0';
        m = rs_snap_term_find(tr, nm);
        if (m && m->dim != 3)
            m = NULL;
    }
    return m;
}

/* 1 if every {field} of tmpl names a term of the record. */
static int complete(const rs_snap_record *tr, const char *tmpl)
{
    int comp;
    for (const char *p = strchr(tmpl, '{'); p; p = strchr(p + 1, '{')) {
        const char *close = strchr(p, '}');
        if (!close || !field(tr, p, close, &comp))
            return 0;
    }
    return 1;
}

/* 1 if the template before `at` closes with an operator that a negative
 * number after it would be misread with ("·", "/", "√", "−"), or if `after`
 * opens with a power: the number is then written in parentheses, as the
 * core writes it for the trace (trace.c). */
static int binds(const char *start, const char *at, const char *after)
{
    const char *end = at > start && at[-1] == ' ' ? at - 1 : at;
    const size_t n = (size_t)(end - start);
    return (n >= 1 && end[-1] == '/') || (n >= 2 && memcmp(end - 2, "·", 2) == 0) ||
           (n >= 3 && (memcmp(end - 3, "−", 3) == 0 || memcmp(end - 3, "√", 3) == 0)) ||
           strncmp(after, "²", 2) == 0 || strncmp(after, "³", 2) == 0 || strncmp(after, "⁴", 3) == 0;
}

/* The length of the name p starts in a formula, "f", "E1" or "s_near": a
 * letter, then letters, digits, '_' and "⊥"; 0 if p starts none. */
static size_t token(const char *p)
{
    if (!((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z')))
        return 0;
    size_t n = 1;
    for (;;) {
        const char c = p[n];
        if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')
            n++;
        else if (strncmp(p + n, "⊥", 3) == 0)
            n += 3;
        else
            return n;
    }
}

/* 1 if p is inside a name (the byte before it is a letter or '_'; a digit
 * before it is a factor, as in "4a"). */
static int in_name(const char *start, const char *p)
{
    if (p == start)
        return 0;
    const char c = p[-1];
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}

/* A name of a formula, upright as the implicit equation's: a vector's
 * with its arrow (over the letter of "f⊥"), a capital letter that names no
 * scalar as a vector, and a name with a subscript ("s_near", "E1") as the
 * terms are typeset. m: the term of that name, or NULL. */
static void name(rs_eq_line *l, const char *nm, const rs_snap_term *m)
{
    const size_t n = strlen(nm);
    const int one = n == 1 || (n == 4 && strcmp(nm + 1, "⊥") == 0);
    if (m && !one && (strchr(nm, '_') || (nm[n - 1] >= '0' && nm[n - 1] <= '9'))) {
        rs_eq_name(l, nm, m->dim);
        return;
    }
    char first[2] = {nm[0], 0};
    rs_eq_plain(l, one ? first : nm);
    if (one && ((m && m->dim == 3) || (!m && *nm >= 'A' && *nm <= 'Z')))
        rs_eq_plain(l, ARROW);
    if (one)
        rs_eq_plain(l, nm + 1);
}

/*
 * A template with each {term} as a rounded, remembered number; "+ {b}" with
 * b < 0 is written "− |b|", as one would on the board, and a negative number
 * that an operator binds gets parentheses. names: the text between fields
 * is a formula whose names are typeset (name()); else it is written as it
 * stands.
 */
static void fill(rs_eq_text *t, rs_eq_line *l, const rs_snap_record *tr, const char *tmpl,
                 int digits, int names)
{
    const double scale = scalar_scale(tr);
    const char *p = tmpl ? tmpl : "";
    while (*p) {
        const char *close = *p == '{' ? strchr(p, '}') : NULL;
        int comp;
        if (!close) {
            /* Hold back "+ " to see whether a negative field follows. */
            if (p[0] == '+' && p[1] == ' ' && p[2] == '{') {
                const char *c2 = strchr(p + 2, '}');
                const rs_snap_term *m = c2 ? field(tr, p + 2, c2, &comp) : NULL;
                if (m && m->dim == 1 && rs_text_denoise(m->v[0], scale) < 0) {
                    rs_eq_plain(l, "− ");
                    rs_eq_num_in(t, l, -m->v[0], scale, digits, m->name);
                    p = c2 + 1;
                    continue;
                }
            }
            const size_t n = names && !in_name(tmpl, p) ? token(p) : 0;
            if (n > 0) {
                char nm[32];
                snprintf(nm, sizeof nm, "%.*s", (int)n, p);
                name(l, nm, rs_snap_term_find(tr, nm));
                p += n;
                continue;
            }
            char one[2] = {*p, 0};
            rs_eq_plain(l, one);
            p++;
            continue;
        }
        const rs_snap_term *m = field(tr, p, close, &comp);
        if (m && m->dim == 3 && comp < 0) {
            rs_eq_vec(t, l, d3(m->v[0], m->v[1], m->v[2]), digits, m->name);
        } else if (m) {
            const double v = m->v[comp < 0 ? 0 : comp];
            const double sc =
                comp < 0 ? scale : fmax(fabs(m->v[0]), fmax(fabs(m->v[1]), fabs(m->v[2])));
            const int paren = rs_text_denoise(v, sc) < 0 && binds(tmpl, p, close + 1);
            if (paren)
                rs_eq_plain(l, "(");
            rs_eq_num_in(t, l, v, sc, digits, m->name);
            if (paren)
                rs_eq_plain(l, ")");
        } else {
            rs_eq_plain(l, "?");
        }
        p = close + 1;
    }
}

/* 1 if a line of the record's derivation that is shown sets term nm: its
 * form opens "nm = ". Such a term is read there, not among the terms. */
static int derived(const rs_snap_record *tr, const char *nm)
{
    const size_t n = strlen(nm);
    for (const rs_derive_line *d = tr->derive; d && d->form; d++)
        if (strncmp(d->form, nm, n) == 0 && strncmp(d->form + n, " = ", 3) == 0 &&
            complete(tr, d->form))
            return 1;
    return 0;
}

/* The record's derivation: each coefficient as its symbolic form, the form
 * with the numbers written in, and its value, with a note under the line
 * that names something new or rearranges the textbook's formula. */
static void derivation(rs_eq_text *t, const rs_snap_record *tr, int k, int digits, rs_lang lang)
{
    for (const rs_derive_line *d = tr->derive; d && d->form; d++) {
        if (!complete(tr, d->form))
            continue;
        rs_eq_line *l = rs_eq_add_line(t, RS_EQ_BODY, k);
        if (!l)
            return;
        fill(t, l, tr, d->form, digits, 1);
        if (d->note && (l = rs_eq_add_line(t, RS_EQ_NOTE, k)))
            rs_eq_plain(l, rs_tr_in(lang, d->note));
    }
}

static int is_input(const char *nm) { return !strcmp(nm, "P") || !strcmp(nm, "V"); }

/* The record's terms other than P and V (shown once for the pixel) and
 * those its derivation sets: vectors one to a line in columns, scalars
 * three to a line; with a derivation, which follows and is long, the few
 * left (the object's data) after the equation on its line `eq`. */
static void terms(rs_eq_text *t, const rs_snap_record *tr, int k, int digits, rs_eq_line *eq)
{
    rs_eq_line *row = tr->derive ? eq : NULL;
    int on_row = 0;
    const double scale = scalar_scale(tr);
    for (int i = 0; i < tr->nterms; i++) {
        const rs_snap_term *m = &tr->terms[i];
        if (is_input(m->name) || derived(tr, m->name))
            continue;
        if (tr->derive) {
            if (row)
                rs_eq_plain(row, ",   ");
            else if (!(row = rs_eq_add_line(t, RS_EQ_BODY, k)))
                return;
            rs_eq_name(row, m->name, m->dim);
            rs_eq_plain(row, " = ");
            if (m->dim == 3)
                rs_eq_vec(t, row, d3(m->v[0], m->v[1], m->v[2]), digits, m->name);
            else
                rs_eq_num_in(t, row, m->v[0], scale, digits, m->name);
            continue;
        }
        if (m->dim == 3) {
            rs_eq_line *l = rs_eq_add_line(t, RS_EQ_BODY, k);
            if (!l)
                return;
            rs_eq_name(l, m->name, 3);
            rs_eq_plain(l, " =");
            rs_eq_vec_cols(t, l, d3(m->v[0], m->v[1], m->v[2]), digits, m->name);
            row = NULL;
            continue;
        }
        if (!row || on_row == 3) {
            if (!(row = rs_eq_add_line(t, RS_EQ_BODY, k)))
                return;
            row->tabs = RS_EQ_TABS_SCALAR;
            on_row = 0;
        } else {
            rs_eq_plain(row, "\t");
        }
        rs_eq_name(row, m->name, 1);
        rs_eq_plain(row, " = ");
        rs_eq_num_in(t, row, m->v[0], scale, digits, m->name);
        on_row++;
    }
}

/* One tested object: heading, equation, numbers, roots, outcome. compact:
 * heading and outcome only, and for a missed object both on one line. The
 * record is that of the ray at stack depth `depth` (0: the primary ray). */
void rs_eq_object(rs_eq_text *t, const rs_snap *s, int depth, int k, int winner, int digits,
                  int compact, rs_lang lang)
{
    const rs_snap_record *tr = rs_snap_record_at(s, depth, k);
    const rs_view lv = {.lang = lang};
    const rs_view *v = &lv;
    char b[160];
    rs_eq_line *l = rs_eq_add_line(t, RS_EQ_HEAD, k);
    if (!l)
        return;
    l->winner = winner;
    snprintf(b, sizeof b, "%s %s %d  ", winner ? "★" : tr->hit ? "●" : "○", RS_TR(v, "object"), k);
    rs_eq_plain(l, b);
    rs_eq_tag(l, "<b>");
    rs_eq_plain(l, rs_tr_in(lang, tr->kind ? tr->kind : s->scene->objects[k].name));
    rs_eq_tag(l, "</b>");
    if (tr->hit) {
        rs_eq_plain(l, RS_TR(v, "   hit at s = "));
        rs_eq_num(t, l, tr->s, digits, "s");
    } else {
        rs_eq_plain(l, RS_TR(v, "   missed"));
    }
    if (winner)
        rs_eq_plain(l, RS_TR(v, "   ★ nearest"));
    if (!compact) {
        if ((l = rs_eq_add_line(t, RS_EQ_BODY, k)))
            equation(l, rs_tr_in(lang, tr->equation), tr);
        terms(t, tr, k, digits, l);
        derivation(t, tr, k, digits, lang);
        if (tr->substituted && (l = rs_eq_add_line(t, RS_EQ_BODY, k)))
            fill(t, l, tr, tr->substituted, digits, 0);
        if (tr->nroots > 0 && (l = rs_eq_add_line(t, RS_EQ_BODY, k))) {
            l->tabs = RS_EQ_TABS_SCALAR;
            for (int i = 0; i < tr->nroots; i++) {
                char nm[16];
                snprintf(nm, sizeof nm, "s%d", i + 1);
                if (i > 0)
                    rs_eq_plain(l, "\t");
                if (i == tr->chosen)
                    rs_eq_tag(l, "<b>");
                rs_eq_name(l, nm, 1);
                rs_eq_plain(l, " = ");
                rs_eq_num(t, l, tr->roots[i], digits, "s");
                if (i == tr->chosen) {
                    rs_eq_tag(l, "</b>");
                    rs_eq_plain(l, " ✔");
                }
            }
        }
    }
    if (compact && !tr->hit) {
        l->missed = 1;
        if (tr->why && *tr->why) {
            rs_eq_plain(l, "  → ");
            rs_eq_plain(l, rs_tr_in(lang, tr->why));
        }
        return;
    }
    if (tr->why && *tr->why && (l = rs_eq_add_line(t, RS_EQ_NOTE, k))) {
        l->winner = winner;
        l->missed = !tr->hit;
        rs_eq_plain(l, "→ ");
        rs_eq_plain(l, rs_tr_in(lang, tr->why));
    }
    if (!compact && tr->hit) {
        if ((l = rs_eq_add_line(t, RS_EQ_BODY, k))) {
            rs_eq_name(l, "X", 3);
            rs_eq_plain(l, " =");
            rs_eq_vec_cols(t, l, tr->point, digits, "X");
        }
        if ((l = rs_eq_add_line(t, RS_EQ_BODY, k))) {
            rs_eq_name(l, "N", 3);
            rs_eq_plain(l, " =");
            rs_eq_vec_cols(t, l, tr->normal, digits, "N");
        }
    }
}
