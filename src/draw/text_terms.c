/*
 * text_terms.c — draw: the lecture's names of more than one word ("initial
 * vector", "Vetor Inicial", "vetores-deslocamento") kept whole where a text
 * wraps, so that a line never ends inside one.
 */
#include <glib.h>
#include <stdlib.h>
#include <string.h>

#include "base/i18n.h"
#include "draw/text.h"

#define NBSP "\xC2\xA0"          /* U+00A0 NO-BREAK SPACE */
#define NB_HYPHEN "\xE2\x80\x91" /* U+2011 NON-BREAKING HYPHEN */

/* The names, with their article first where the lecture says it ("the
 * initial vector" before "initial vector", so that the longer is matched and
 * "the" stays with its noun). Each is matched in English and in lang. */
static const char *const terms[] = {
    N_("the initial vector"), N_("the view vector"), N_("initial vector"), N_("view vector"),
    N_("displacement vectors"), N_("virtual screen"), N_("physical screen"),
};
#define NTERMS (sizeof terms / sizeof terms[0])

/* 1 if p (in text s) begins a word: the start, or after a character that
 * is not a letter or digit ("do vetor" does not hold "o vetor"). */
static int word_starts(const char *s, const char *p)
{
    const char *q = p == s ? NULL : g_utf8_find_prev_char(s, p);
    return !q || !g_unichar_isalnum(g_utf8_get_char(q));
}

/* 1 if p ends a word: the end, or before a character that is not a letter
 * or digit. */
static int word_ends(const char *p)
{
    return !*p || !g_unichar_isalnum(g_utf8_get_char(p));
}

/* The length of the term of the list at p (ASCII letters compared without
 * case: "Tela Virtual" is "tela virtual"), or 0 if none starts there and ends
 * a word. */
static size_t term_at(const char *const *list, size_t nlist, const char *s, const char *p)
{
    if (!word_starts(s, p))
        return 0;
    for (size_t i = 0; i < nlist; i++) {
        const size_t n = strlen(list[i]);
        if (n && g_ascii_strncasecmp(p, list[i], n) == 0 && word_ends(p + n))
            return n;
    }
    return 0;
}

char *rs_text_keep_terms(rs_lang lang, const char *text)
{
    if (!text)
        return NULL;
    const char *list[2 * NTERMS];
    for (size_t i = 0; i < NTERMS; i++) {
        list[2 * i] = terms[i];
        list[2 * i + 1] = rs_tr_in(lang, terms[i]);
    }
    /* a space (1 byte) becomes 2, a hyphen 3: at most three times as long */
    char *out = malloc(3 * strlen(text) + 1), *o = out;
    if (!out)
        return NULL;
    for (const char *p = text; *p;) {
        size_t n = term_at(list, 2 * NTERMS, text, p);
        if (!n) {
            *o++ = *p++;
            continue;
        }
        for (; n; n--, p++) {
            if (*p == ' ') {
                memcpy(o, NBSP, 2);
                o += 2;
            } else if (*p == '-') {
                memcpy(o, NB_HYPHEN, 3);
                o += 3;
            } else {
                *o++ = *p;
            }
        }
    }
    *o = '\0';
    return out;
}
