/* equations_versus.c — draw: the compare window's marks in the equations
 * panel: which numbers of one column's current pixel differ from the other
 * column's, and how many of their printed characters agree.
 *
 * The two columns stand at the same pixel but may be at different
 * sub-steps of it, or test its objects in another reading, so their lines
 * are not matched by position: a number is matched with the number of the
 * same name, about the same object, met as often before it in the other
 * column's lines ("V.x" of object 2, the second time). One with no
 * counterpart (the other column has not got there) is not marked.
 */
#include <string.h>

#include "draw/equations_internal.h"

/* The plain text of line l (its markup without the tags) into buf. */
static void plain_of(const rs_eq_line *l, char *buf, size_t n)
{
    char *text = NULL;
    buf[0] = '\0';
    if (pango_parse_markup(l->markup, -1, 0, NULL, &text, NULL, NULL) && text)
        g_strlcpy(buf, text, n);
    g_free(text);
}

static int same_name(const char *a, const char *b) { return a == b || (a && b && strcmp(a, b) == 0); }

/* Value j of t's key: its line's object and name, and how many values with
 * both came before it. */
static int seen_before(const rs_eq_text *t, int j)
{
    const rs_eq_value *x = &t->values[j];
    int n = 0;
    for (int i = 0; i < j; i++)
        n += same_name(t->values[i].name, x->name) &&
             t->lines[t->values[i].line].object == t->lines[x->line].object;
    return n;
}

/* The value of t matching key (object, name, nth), or −1. */
static int find(const rs_eq_text *t, int object, const char *name, int nth)
{
    for (int i = 0; i < t->nvalues; i++)
        if (same_name(t->values[i].name, name) && t->lines[t->values[i].line].object == object && nth-- == 0)
            return i;
    return -1;
}

/* The text of value x of t, whose line's plain text is line. */
static void text_of(const rs_eq_value *x, const char *line, char *buf, size_t n)
{
    const size_t len = strlen(line);
    const size_t a = (size_t)x->start < len ? (size_t)x->start : len;
    const size_t b = (size_t)x->end < len ? (size_t)x->end : len;
    g_strlcpy(buf, line + a, b - a + 1 < n ? b - a + 1 : n);
}

void rs_eq_versus(rs_eq_text *mine, const rs_eq_text *other)
{
    static char lm[RS_EQ_MAX_LINES][1024], lo[RS_EQ_MAX_LINES][1024]; /* drawing is single-threaded */
    for (int i = 0; i < mine->n; i++)
        plain_of(&mine->lines[i], lm[i], sizeof lm[i]);
    for (int i = 0; i < other->n; i++)
        plain_of(&other->lines[i], lo[i], sizeof lo[i]);
    for (int j = 0; j < mine->nvalues; j++) {
        rs_eq_value *x = &mine->values[j];
        x->differs = 0;
        const int k = find(other, mine->lines[x->line].object, x->name, seen_before(mine, j));
        if (k < 0)
            continue;
        const rs_eq_value *y = &other->values[k];
        if (x->v == y->v || (x->v != x->v && y->v != y->v))
            continue; /* the same number (NaN against NaN too) */
        char a[64], b[64];
        text_of(x, lm[x->line], a, sizeof a);
        text_of(y, lo[y->line], b, sizeof b);
        x->differs = 1;
        size_t agree = rs_compare_common(a, b);
        while (agree > 0 && ((unsigned char)a[agree] & 0xC0) == 0x80)
            agree--; /* not inside a character: "−" against "…" share a byte */
        x->agree = (int)agree;
    }
}
