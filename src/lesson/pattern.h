/*
 * pattern.h — lesson: Lua's patterns (the reference manual, §6.4.1), matched
 * with the work counted against the lesson's budget, for the sandbox's
 * string.find, match, gmatch and gsub (strings.c).
 *
 * Lua's own matcher backtracks without bound inside one C call, where the
 * instruction hook never runs: ("a"):rep(400):find(("a-"):rep(3) .. "b")
 * takes seconds, and with 30 000 a's it does not end. This matcher follows
 * the same rules in the same order, so it finds the same matches, and it
 * counts its work as it goes (a subject byte looked at, a byte of a set
 * scanned, a byte a back-reference compares, an item of the pattern
 * entered); every RS_PATTERN_SLICE units it spends them from the lesson's
 * budget (rs_sandbox_spend), and once that is spent the lesson stops there
 * with the budget's message. Errors in a pattern are Lua errors, worded as Lua
 * words them, in the lesson's language.
 */
#ifndef RS_LESSON_PATTERN_H
#define RS_LESSON_PATTERN_H

#include <lua.h>
#include <stddef.h>

#include "lesson/run.h"

#define RS_PATTERN_CAPTURES 32    /* captures in one pattern, as Lua allows */
#define RS_PATTERN_DEPTH 200      /* nested items (a capture, a quantifier) before "pattern too complex", as Lua */
#define RS_PATTERN_SLICE (1 << 16) /* units of work spent from the budget at once: well under a millisecond */

/* A capture's length while it is open, and the length of a position
 * capture "()". */
enum { RS_CAP_OPEN = -1, RS_CAP_POSITION = -2 };

/* One search: the subject, the pattern's end, the captures of the match
 * being tried. Lives on the C stack of one call: an error or the time limit
 * unwinds past it with nothing to free. */
typedef struct rs_pattern {
    lua_State *L;
    rs_lesson *lesson;
    const char *s0, *s_end; /* the subject */
    const char *p_end;      /* the end of the pattern */
    int depth;              /* nested items still allowed */
    int level;              /* captures opened so far */
    struct {
        const char *at;     /* where the capture starts in the subject */
        ptrdiff_t len;      /* its length, or RS_CAP_OPEN, RS_CAP_POSITION */
    } cap[RS_PATTERN_CAPTURES];
    unsigned long work;     /* units not yet spent from the budget */
} rs_pattern;

/* A search of subject s (ls bytes) with the pattern whose end is p_end. */
void rs_pattern_begin(rs_pattern *m, lua_State *L, const char *s, size_t ls, const char *p_end);

/* Counts units of work; spends them from the lesson's budget once they
 * make a slice (the budget's abort does not return). */
void rs_pattern_work(rs_pattern *m, size_t units);

/* The end of the match of pattern p (up to m->p_end) starting exactly at s,
 * or NULL; the captures are in m. */
const char *rs_pattern_match(rs_pattern *m, const char *s, const char *p);

/* The first place of needle (ln bytes) in hay (lh bytes), or NULL: find's
 * plain search, counted as the matcher is. */
const char *rs_pattern_plain(rs_pattern *m, const char *hay, size_t lh, const char *needle,
                             size_t ln);

/* Capture i (0-based) of the match s..e: its text in *cap and its length,
 * or RS_CAP_POSITION with the position pushed. With no captures, capture 0
 * is the whole match. Errors: an index beyond the captures, an unfinished
 * capture. */
ptrdiff_t rs_pattern_capture(rs_pattern *m, int i, const char *s, const char *e, const char **cap);

/* Pushes the captures of the match s..e (the whole match if the pattern
 * has none and s is not NULL); returns how many. */
int rs_pattern_push(rs_pattern *m, const char *s, const char *e);

#endif
