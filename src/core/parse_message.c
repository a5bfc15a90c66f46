/*
 * parse_message.c — core: the pieces the scene parser's messages share:
 * the file and position of an error, the word that was found, and the
 * nearest known name for a typo.
 */
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "parse_internal.h"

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
