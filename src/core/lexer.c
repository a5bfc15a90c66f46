/*
 * lexer.c — core: lines, words and numbers of a scene text (see lexer.h).
 *
 * Private to the scene parser (parse*.c).
 *
 * Every scan is bounded by the text's length, never by a NUL byte: a NUL in
 * the text is just a byte of a word that matches nothing.
 */
#include "lexer.h"
#include "msg.h"
#include "num.h"
#include "utf8.h"

#include <limits.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* Spaces and tabs separate words; CR, VT and FF count as spaces too, so that
 * a file saved with CRLF line ends reads the same. */
static int is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

static int is_digit(char c) { return c >= '0' && c <= '9'; }

static char fold(char c) { return c >= 'A' && c <= 'Z' ? (char)(c - 'A' + 'a') : c; }

/* 1-based column of byte offset pos on the current line, clamped so that a
 * line longer than INT_MAX bytes cannot overflow it. */
static int column(const rs_lexer *lx, size_t pos)
{
    size_t c = pos - lx->bol + 1;
    return c > INT_MAX ? INT_MAX : (int)c;
}

static void skip_blanks(rs_lexer *lx)
{
    while (lx->pos < lx->eol && is_blank(lx->text[lx->pos]))
        lx->pos++;
}

void rs_lex_init(rs_lexer *lx, const char *text, size_t len)
{
    /* A byte order mark (U+FEFF, as some Windows editors begin a UTF-8
     * file) is not part of the text: skipped, the columns of line 1 count
     * from after it, as an editor shows them. */
    if (text && len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0)
        text += 3, len -= 3;
    lx->text = text;
    lx->len = text ? len : 0;
    lx->pos = lx->bol = lx->eol = lx->last_end = 0;
    lx->line = 0;
}

int rs_lex_line(rs_lexer *lx)
{
    if (lx->line > 0) /* leave the current line, whatever is left of it */
        lx->pos = lx->eol < lx->len ? lx->eol + 1 : lx->len;
    while (lx->pos < lx->len) {
        if (lx->line < INT_MAX)
            lx->line++;
        lx->bol = lx->last_end = lx->pos;
        const char *nl = memchr(lx->text + lx->pos, '\n', lx->len - lx->pos);
        lx->eol = nl ? (size_t)(nl - lx->text) : lx->len;
        skip_blanks(lx);
        if (lx->pos < lx->eol && lx->text[lx->pos] != '#')
            return 1;
        lx->pos = lx->eol < lx->len ? lx->eol + 1 : lx->len;
    }
    return 0;
}

int rs_lex_word(rs_lexer *lx, rs_word *w)
{
    skip_blanks(lx);
    w->line = lx->line;
    if (lx->pos >= lx->eol || lx->text[lx->pos] == '#') {
        w->p = NULL;
        w->len = 0;
        w->col = column(lx, lx->last_end);
        return 0;
    }
    size_t start = lx->pos;
    while (lx->pos < lx->eol && !is_blank(lx->text[lx->pos]) && lx->text[lx->pos] != '#')
        lx->pos++;
    w->p = lx->text + start;
    w->len = lx->pos - start;
    w->col = column(lx, start);
    lx->last_end = lx->pos;
    return 1;
}

int rs_lex_is(const rs_word *w, const char *s)
{
    return w->p && strlen(s) == w->len && memcmp(w->p, s, w->len) == 0;
}

/* Shows at most QUOTE_MAX bytes of a word; a cut never splits a UTF-8
 * character, since a message may be shown by a front end that checks. */
#define QUOTE_MAX 40

void rs_lex_quote(const rs_word *w, char *buf, size_t n)
{
    if (n == 0)
        return;
    if (!w->p) {
        snprintf(buf, n, "%s", N_("the end of the line"));
        return;
    }
    size_t k = w->len;
    int cut = 0;
    if (k > QUOTE_MAX) {
        k = QUOTE_MAX;
        while (k > 0 && ((unsigned char)w->p[k] & 0xC0) == 0x80)
            k--; /* w->p[k] continues a character that started before the cut */
        cut = 1;
    }
    /* room for the three dots of a cut, which escapes may make too */
    if (rs_utf8_escape(w->p, k, buf, n > 3 ? n - 3 : n) < k)
        cut = 1;
    size_t o = strlen(buf);
    for (int i = 0; cut && i < 3 && o + 1 < n; i++)
        buf[o++] = '.';
    buf[o] = '\0';
}

/* 1 if w spells nan, inf or infinity (any case, optional sign): the words
 * the C library would turn into non-finite values. */
static int is_nonfinite_word(const rs_word *w)
{
    const char *p = w->p;
    size_t n = w->len;
    if (n > 0 && (p[0] == '+' || p[0] == '-')) {
        p++;
        n--;
    }
    static const char *const names[] = {"nan", "inf", "infinity"};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
        size_t m = strlen(names[k]), i = 0;
        while (i < n && i < m && fold(p[i]) == names[k][i])
            i++;
        if (i == n && i == m)
            return 1;
    }
    return 0;
}

/* 1 if p[0..n) is decimal syntax (see rs_lex_real); *whole is set to 1 when it
 * is only a sign and digits. */
static int decimal_syntax(const char *p, size_t n, int *whole)
{
    size_t i = 0, digits = 0;
    *whole = 1;
    if (i < n && (p[i] == '+' || p[i] == '-'))
        i++;
    for (; i < n && is_digit(p[i]); i++)
        digits++;
    if (i < n && p[i] == '.') {
        *whole = 0;
        for (i++; i < n && is_digit(p[i]); i++)
            digits++;
    }
    if (digits == 0)
        return 0;
    if (i < n && (p[i] == 'e' || p[i] == 'E')) {
        size_t exp_digits = 0;
        *whole = 0;
        i++;
        if (i < n && (p[i] == '+' || p[i] == '-'))
            i++;
        for (; i < n && is_digit(p[i]); i++)
            exp_digits++;
        if (exp_digits == 0)
            return 0;
    }
    return i == n;
}

/* The number word w as the C library reads it, NUL-terminated in buf[n]:
 * the syntax is checked by the caller, and the library only converts. It
 * reads the locale's decimal point, so the scene's '.' is written as that
 * point. Returns the length, or 0 if buf is too short. */
static size_t c_text(const rs_word *w, char *buf, size_t n)
{
    const char *point = localeconv()->decimal_point;
    const size_t plen = strlen(point);
    size_t o = 0;
    for (size_t i = 0; i < w->len; i++) {
        const char *piece = w->p[i] == '.' ? point : &w->p[i];
        const size_t k = w->p[i] == '.' ? plen : 1;
        if (o + k >= n)
            return 0;
        memcpy(buf + o, piece, k);
        o += k;
    }
    buf[o] = '\0';
    return o;
}

long double rs_lex_magnitude(const rs_word *w)
{
    char buf[RS_NUM_MAX + 16];
    if (!w->p || w->len > RS_NUM_MAX || !c_text(w, buf, sizeof buf))
        return 0;
    return fabsl(strtold(buf, NULL));
}

/* 1 if the digits before the exponent of a number word are not all 0: a
 * number that reads as 0 only because the type cannot hold it. */
static int nonzero_digits(const rs_word *w)
{
    for (size_t i = 0; i < w->len && w->p[i] != 'e' && w->p[i] != 'E'; i++)
        if (w->p[i] >= '1' && w->p[i] <= '9')
            return 1;
    return 0;
}

rs_num rs_lex_real(const rs_word *w, real *out)
{
    int whole;
    if (!w->p)
        return RS_NUM_NOT_NUMBER;
    if (is_nonfinite_word(w))
        return RS_NUM_NONFINITE;
    if (!decimal_syntax(w->p, w->len, &whole))
        return RS_NUM_NOT_NUMBER;
    if (w->len > RS_NUM_MAX)
        return RS_NUM_TOO_LONG;
    char buf[RS_NUM_MAX + 16];
    const size_t o = c_text(w, buf, sizeof buf);
    if (!o)
        return RS_NUM_TOO_LONG;
    char *end;
    real v = rs_num_parse(buf, &end); /* rounded once, to real */
    if (end != buf + o)
        return RS_NUM_NOT_NUMBER;
    if (!isfinite(v))
        return RS_NUM_OVERFLOW;
    if (r_fabs(v) < RS_REAL_TINY && nonzero_digits(w))
        return RS_NUM_UNDERFLOW;
    *out = v;
    return RS_NUM_OK;
}

rs_num rs_lex_whole(const rs_word *w, long lo, long hi, int *out)
{
    int whole;
    if (!w->p)
        return RS_NUM_NOT_NUMBER;
    if (is_nonfinite_word(w))
        return RS_NUM_NONFINITE;
    if (!decimal_syntax(w->p, w->len, &whole))
        return RS_NUM_NOT_NUMBER;
    if (!whole)
        return RS_NUM_NOT_WHOLE;

    /* Digits accumulate until the value is far outside any int range, then
     * stop growing, so no number of digits can overflow the sum. */
    size_t i = 0;
    int neg = 0;
    if (w->p[0] == '+' || w->p[0] == '-')
        neg = w->p[i++] == '-';
    long long v = 0;
    for (; i < w->len; i++)
        if (v < 1000000000000LL)
            v = v * 10 + (w->p[i] - '0');
    if (neg)
        v = -v;
    if (v < lo || v > hi)
        return RS_NUM_RANGE;
    *out = (int)v;
    return RS_NUM_OK;
}

#define DIST_MAX 31 /* longest word compared; longer ones are never suggestions */

int rs_lex_distance(const rs_word *w, const char *name)
{
    size_t n = w->len, m = strlen(name);
    if (!w->p || n > DIST_MAX || m > DIST_MAX)
        return INT_MAX;
    int d[DIST_MAX + 1][DIST_MAX + 1];
    for (size_t i = 0; i <= n; i++)
        d[i][0] = (int)i;
    for (size_t j = 0; j <= m; j++)
        d[0][j] = (int)j;
    for (size_t i = 1; i <= n; i++) {
        for (size_t j = 1; j <= m; j++) {
            int cost = fold(w->p[i - 1]) != fold(name[j - 1]);
            int best = d[i - 1][j - 1] + cost;
            if (d[i - 1][j] + 1 < best)
                best = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < best)
                best = d[i][j - 1] + 1;
            if (i > 1 && j > 1 && fold(w->p[i - 1]) == fold(name[j - 2]) &&
                fold(w->p[i - 2]) == fold(name[j - 1]) && d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1; /* two neighbours swapped: "raduis" */
            d[i][j] = best;
        }
    }
    return d[n][m];
}
