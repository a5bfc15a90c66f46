/*
 * compare_sides.h — front: the two settings of `raystep compare` and of
 * `raystep export --left … --right …`, read from the command line.
 *
 *   --left "WORDS", --right "WORDS"  each side's reading options, the words
 *                                    split as a shell splits them
 *   --effects "WORDS" (in a side's words, or on the line for both)
 *                                    the words of an `effects` statement
 *                                    that replace the scene's, "none" flat
 *   reading options on the line      both sides', before each side's own,
 *                                    but --as-written, which is the left's
 *                                    alone (as written against fixed)
 * With neither --left nor --right the left is read as written: the
 * comparison is then the lecture as printed against the fixed program.
 */
#ifndef RS_FRONT_COMPARE_SIDES_H
#define RS_FRONT_COMPARE_SIDES_H

#include <stddef.h>

#include "base/compare_diff.h"
#include "core/options.h"

#define RS_SIDES_WORDS 64 /* reading words the line itself may hold */

typedef struct rs_sides {
    const char *left, *right;          /* the --left and --right strings, NULL if not given */
    int as_written;                    /* --as-written on the line */
    int effects;                       /* --effects on the line (kept in words) */
    int nwords;                        /* the other reading words on the line, in order */
    char *words[RS_SIDES_WORDS];
} rs_sides;

/* Reads argv[*i] if it is --left, --right or --effects (with its value; the
 * line's --effects is kept for both sides, as a reading word), into s:
 * 1 with *i past it; 0 if it is neither; −1 after saying what is wrong. */
int rs_sides_take(rs_sides *s, int argc, char **argv, int *i, const char *cmd);

/* Keeps argv[from .. to), a reading option the line itself holds, for
 * both sides: 1, or 0 after saying there are too many. */
int rs_sides_keep(rs_sides *s, char **argv, int from, int to, const char *cmd);

/* Reads argv[*i] if it is --left, --right or a reading option, into s
 * (`cmd` names the command in messages): 1 with *i past it; 0 if it is
 * none of these; −1 after saying what is wrong. */
int rs_sides_arg(rs_sides *s, int argc, char **argv, int *i, const char *cmd);

/* The two sides' options once the line is read: 1, or 0 after saying
 * what is wrong with a side's words (`cmd: --left: ...`). */
int rs_sides_resolve(const rs_sides *s, rs_options *left, rs_options *right, const char *cmd);

/* A side's settings in words, as a title says them: "float, row-reset,
 * incremental, stable" (the precision, the slips or "none", the stepping,
 * the formula). */
void rs_sides_title(const rs_options *o, char *buf, size_t n);

/* Gives side s's core the effects o names (o->effects; nothing when ""),
 * `side` ("--left", "--right") naming it in messages: RS_EXIT_OK, or the
 * exit status after saying which words are wrong and why. */
int rs_sides_effects(rs_cmp_side s, const rs_options *o, const char *cmd, const char *side);

/* Splits text into words as a POSIX shell does with quotes and
 * backslashes (no expansions): blanks separate words, '…' keeps all it
 * holds, "…" keeps all but \" \\ \$ \` (and \newline), a backslash outside
 * quotes keeps the next character. Writes at most max words, each a
 * pointer into buf (n bytes, at least strlen(text) + 1 + max), into
 * words: the count, or −1 for an unclosed quote, −2 for too many words. */
int rs_split_words(const char *text, char *buf, size_t n, char **words, int max);

#endif
