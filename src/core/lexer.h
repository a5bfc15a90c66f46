/*
 * lexer.h — core: the words of a scene text, private to the scene parser.
 *
 * Used only by the scene parser (parse*.c).
 *
 * A scene text is read one line at a time; a line is split into words at
 * spaces and tabs, and `#` ends it early. The lexer never reads past the
 * length it is given, so the text need not be NUL-terminated (a fuzzer's
 * input, a slice of an editor buffer). It also turns words into numbers with
 * a strict decimal syntax that does not depend on the C locale, and measures
 * how far a misspelt word is from a known one, so messages can suggest it.
 */
#ifndef RS_LEXER_H
#define RS_LEXER_H

#include <stddef.h>

#include "real.h"

/* One word of a line: a slice of the text, not NUL-terminated. */
typedef struct rs_word {
    const char *p; /* first byte, NULL for "the end of the line" */
    size_t len;    /* bytes */
    int line;      /* 1-based line */
    int col;       /* 1-based byte column; at the end of a line, one past the last word */
} rs_word;

/* Reading position in a scene text. */
typedef struct rs_lexer {
    const char *text;
    size_t len;
    size_t pos;      /* next byte to look at */
    size_t bol;      /* first byte of the current line */
    size_t eol;      /* the current line's '\n', or len */
    size_t last_end; /* one past the last word returned on this line */
    int line;        /* current line, 0 before the first */
} rs_lexer;

void rs_lex_init(rs_lexer *lx, const char *text, size_t len);

/* Moves to the next line that holds a word, skipping what is left of the
 * current one, blank lines and comment lines. Returns 0 at the end of the text. */
int rs_lex_line(rs_lexer *lx);

/* Gives the next word of the current line in *w and returns 1, or returns 0
 * at the end of the line (or at a `#`), with w->p NULL and w->col just after
 * the last word, which is where a missing word would have stood. */
int rs_lex_word(rs_lexer *lx, rs_word *w);

/* 1 if w is exactly the NUL-terminated string s. */
int rs_lex_is(const rs_word *w, const char *s);

/* Writes w for a message: at most about 40 bytes (then "..."), each control
 * byte and each byte that is not UTF-8 shown as "\xNN" (utf8.h), so a
 * message stays one printable line of valid UTF-8. "the end of the
 * line" for a NULL word. */
void rs_lex_quote(const rs_word *w, char *buf, size_t n);

/* Outcome of reading a word as a number. */
typedef enum rs_num {
    RS_NUM_OK,
    RS_NUM_NOT_NUMBER, /* not decimal syntax (or the end of the line) */
    RS_NUM_NONFINITE,  /* nan, inf, infinity, with any case and sign */
    RS_NUM_OVERFLOW,   /* decimal, but too large for `real` (1e999) */
    RS_NUM_UNDERFLOW,  /* decimal and not 0, but below real's smallest normal number (1e-50 in float) */
    RS_NUM_TOO_LONG,   /* decimal-looking, but longer than RS_NUM_MAX bytes */
    RS_NUM_NOT_WHOLE,  /* a number, but not a whole one (rs_lex_whole only) */
    RS_NUM_RANGE       /* a whole number outside the range asked for */
} rs_num;

#define RS_NUM_MAX 63 /* longest number word accepted, in bytes */

/* Reads w as a decimal number: [+-] digits [. digits] [(e|E) [+-] digits],
 * where either side of the point may be empty but not both. Hexadecimal and
 * the C library's other spellings are refused, so a scene means the same on
 * every system, whatever the locale's decimal point is. */
rs_num rs_lex_real(const rs_word *w, real *out);

/* |w| as a long double, for a word rs_lex_real found too large or too small
 * for real: which wider precision could hold it (0 if w is not a number). */
long double rs_lex_magnitude(const rs_word *w);

/* Reads w as a whole number [+-] digits in lo..hi. A decimal that is not in
 * that syntax (320.5, 3e2) gives RS_NUM_NOT_WHOLE. */
rs_num rs_lex_whole(const rs_word *w, long lo, long hi, int *out);

/* Edit distance between the word and name, with case folded and a swap of
 * two neighbours counted as one edit (optimal string alignment). Words longer
 * than 31 bytes are "far": the result is then a large number. */
int rs_lex_distance(const rs_word *w, const char *name);

#endif
