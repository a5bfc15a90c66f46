/*
 * pattern.c — lesson: Lua's patterns matched with the work counted (see
 * pattern.h).
 *
 * The rules are the reference manual's (§6.4.1): single-character classes
 * (a byte, '.', %a %c %d %g %l %p %s %u %w %x %z and their upper-case
 * complements, %x for a non-alphanumeric x, sets [...] and [^...] with
 * ranges and classes), each perhaps followed by '*' '+' (longest) '-'
 * (shortest) or '?'; captures '(...)' and positions '()'; %1..%9; %bxy;
 * %f[set]; '$' at the end anchors. A match is searched depth first, the
 * longest repetition first for '*' '+' and the shortest first for '-' and
 * '?' taken before left out, which is the order Lua's matcher uses, so both
 * give the same first match. What the search costs is bounded by the lesson's
 * budget, not by the shape of the pattern: each unit of work is a few
 * nanoseconds, and every RS_PATTERN_SLICE units are spent from the budget.
 */
#include "lesson/pattern.h"

#include <ctype.h>
#include <lauxlib.h>
#include <string.h>

#include "base/i18n.h"

#define ESC '%'

/* The runner's message msgid in the lesson's language (a format). */
static const char *say(const rs_pattern *m, const char *msgid)
{
    return rs_tr_in(m->lesson->lang, msgid);
}

void rs_pattern_begin(rs_pattern *m, lua_State *L, const char *s, size_t ls, const char *p_end)
{
    m->L = L;
    m->lesson = *(rs_lesson **)lua_getextraspace(L);
    m->s0 = s;
    m->s_end = s + ls;
    m->p_end = p_end;
    m->depth = RS_PATTERN_DEPTH;
    m->level = 0;
    m->work = 0;
}

void rs_pattern_work(rs_pattern *m, size_t units)
{
    m->work += units;
    if (m->work >= RS_PATTERN_SLICE) {
        m->work = 0;
        rs_sandbox_spend(m->L, m->lesson, RS_PATTERN_SLICE);
    }
}

/* 1 if byte c belongs to the class of letter cl (%a, %d, ...), an upper-case
 * letter meaning the complement; any other cl stands for itself. */
static int in_class(int c, int cl)
{
    int yes;
    switch (tolower(cl)) {
    case 'a': yes = isalpha(c); break;
    case 'c': yes = iscntrl(c); break;
    case 'd': yes = isdigit(c); break;
    case 'g': yes = isgraph(c); break;
    case 'l': yes = islower(c); break;
    case 'p': yes = ispunct(c); break;
    case 's': yes = isspace(c); break;
    case 'u': yes = isupper(c); break;
    case 'w': yes = isalnum(c); break;
    case 'x': yes = isxdigit(c); break;
    case 'z': yes = c == 0; break; /* Lua 5.1's class of the byte 0, which 5.4 still accepts */
    default: return cl == c;
    }
    yes = yes != 0;
    return isupper(cl) ? !yes : yes;
}

/* 1 if byte c is in the set that opens with the '[' at p and closes with
 * the ']' at close. The first byte after "[" or "[^" is a member even if it
 * is ']'; "a-z" is a range unless the '-' is the set's last byte. */
static int in_set(int c, const char *p, const char *close)
{
    int member = 1;
    p++;
    if (*p == '^') {
        member = 0;
        p++;
    }
    for (; p < close; p++) {
        if (*p == ESC) {
            p++;
            if (in_class(c, (unsigned char)*p))
                return member;
        } else if (p[1] == '-' && p + 2 < close) {
            if ((unsigned char)p[0] <= c && c <= (unsigned char)p[2])
                return member;
            p += 2;
        } else if ((unsigned char)*p == c) {
            return member;
        }
    }
    return !member;
}

/* Just past the single-character class that starts at p: "%x", a whole set,
 * or one byte. A '%' at the pattern's end and a set with no ']' are errors. */
static const char *class_end(rs_pattern *m, const char *p)
{
    if (*p == ESC) {
        if (p + 1 >= m->p_end)
            luaL_error(m->L, say(m, N_("malformed pattern (ends with '%%')")));
        return p + 2;
    }
    if (*p != '[')
        return p + 1;
    p++;
    if (p < m->p_end && *p == '^')
        p++;
    do { /* the set's first byte is taken whatever it is, ']' included */
        if (p >= m->p_end)
            luaL_error(m->L, say(m, N_("malformed pattern (missing ']')")));
        if (*p++ == ESC && p < m->p_end)
            p++;
    } while (p >= m->p_end || *p != ']');
    return p + 1;
}

/* 1 if the subject byte at s is of the class p..ep (not at the end). */
static int one(rs_pattern *m, const char *s, const char *p, const char *ep)
{
    rs_pattern_work(m, *p == '[' ? (size_t)(ep - p) : 1);
    if (s >= m->s_end)
        return 0;
    const int c = (unsigned char)*s;
    switch (*p) {
    case '.': return 1;
    case ESC: return in_class(c, (unsigned char)p[1]);
    case '[': return in_set(c, p, ep - 1);
    default: return (unsigned char)*p == c;
    }
}

static const char *match(rs_pattern *m, const char *s, const char *p);

/* Class p..ep as many times as it goes from s, then the rest of the
 * pattern, giving back one byte at a time ('*', '+'). */
static const char *longest(rs_pattern *m, const char *s, const char *p, const char *ep)
{
    ptrdiff_t n = 0;
    while (one(m, s + n, p, ep))
        n++;
    for (; n >= 0; n--) {
        const char *r = match(m, s + n, ep + 1);
        if (r)
            return r;
    }
    return NULL;
}

/* The rest of the pattern first, then one more byte of class p..ep ('-'). */
static const char *shortest(rs_pattern *m, const char *s, const char *p, const char *ep)
{
    for (;; s++) {
        const char *r = match(m, s, ep + 1);
        if (r)
            return r;
        if (!one(m, s, p, ep))
            return NULL;
    }
}

/* A capture opened at s (len RS_CAP_OPEN, or RS_CAP_POSITION for "()"),
 * then the rest of the pattern from p. */
static const char *open_capture(rs_pattern *m, const char *s, const char *p, ptrdiff_t len)
{
    if (m->level >= RS_PATTERN_CAPTURES)
        luaL_error(m->L, say(m, N_("too many captures")));
    m->cap[m->level].at = s;
    m->cap[m->level].len = len;
    m->level++;
    const char *r = match(m, s, p);
    if (!r)
        m->level--;
    return r;
}

/* The innermost open capture closed at s, then the rest from p. */
static const char *close_capture(rs_pattern *m, const char *s, const char *p)
{
    int i = m->level - 1;
    while (i >= 0 && m->cap[i].len != RS_CAP_OPEN)
        i--;
    if (i < 0)
        luaL_error(m->L, say(m, N_("invalid pattern capture")));
    m->cap[i].len = s - m->cap[i].at;
    const char *r = match(m, s, p);
    if (!r)
        m->cap[i].len = RS_CAP_OPEN;
    return r;
}

/* %bxy at s (p at x): x, then bytes up to the y that balances it. */
static const char *balanced(rs_pattern *m, const char *s, const char *p)
{
    if (p + 1 >= m->p_end)
        luaL_error(m->L, say(m, N_("malformed pattern (missing arguments to '%%b')")));
    if (s >= m->s_end || *s != p[0])
        return NULL;
    int open = 1;
    for (const char *t = s + 1; t < m->s_end; t++) {
        rs_pattern_work(m, 1);
        if (*t == p[1]) {
            if (--open == 0)
                return t + 1;
        } else if (*t == p[0]) {
            open++;
        }
    }
    return NULL;
}

/* %1..%9 at s: the same bytes as that closed capture. */
static const char *same_as(rs_pattern *m, const char *s, int digit)
{
    const int i = digit - '1';
    if (i < 0 || i >= m->level || m->cap[i].len == RS_CAP_OPEN)
        luaL_error(m->L, say(m, N_("invalid capture index %%%d")), i + 1);
    const size_t len = (size_t)m->cap[i].len; /* a position's is huge: no match */
    if ((size_t)(m->s_end - s) < len)
        return NULL;
    rs_pattern_work(m, len);
    return memcmp(m->cap[i].at, s, len) == 0 ? s + len : NULL;
}

/* %f[set] at s (p at '['): the byte before s is not in the set and the
 * byte at s is (the subject's ends count as byte 0). Returns the pattern
 * after the set, or NULL. */
static const char *frontier(rs_pattern *m, const char *s, const char *p)
{
    if (p >= m->p_end || *p != '[')
        luaL_error(m->L, say(m, N_("missing '[' after '%%f' in pattern")));
    const char *ep = class_end(m, p);
    const int before = s == m->s0 ? 0 : (unsigned char)s[-1];
    const int at = s < m->s_end ? (unsigned char)*s : 0;
    rs_pattern_work(m, (size_t)(ep - p));
    return !in_set(before, p, ep - 1) && in_set(at, p, ep - 1) ? ep : NULL;
}

/* The items of the pattern from p against the subject from s: the end of
 * the match, or NULL. Items that leave no choice are taken in this loop;
 * a choice (a capture, a quantifier) recurses through match(). */
static const char *items(rs_pattern *m, const char *s, const char *p)
{
    while (p < m->p_end) {
        rs_pattern_work(m, 1);
        const int next = p + 1 < m->p_end ? p[1] : -1;
        switch (*p) {
        case '(':
            return next == ')' ? open_capture(m, s, p + 2, RS_CAP_POSITION)
                               : open_capture(m, s, p + 1, RS_CAP_OPEN);
        case ')':
            return close_capture(m, s, p + 1);
        case '$':
            if (p + 1 == m->p_end)
                return s == m->s_end ? s : NULL;
            break; /* elsewhere a '$' is itself */
        case ESC:
            if (next == 'b') {
                if (!(s = balanced(m, s, p + 2)))
                    return NULL;
                p += 4;
                continue;
            }
            if (next == 'f') {
                if (!(p = frontier(m, s, p + 2)))
                    return NULL;
                continue;
            }
            if (next >= 0 && isdigit((unsigned char)next)) {
                if (!(s = same_as(m, s, next)))
                    return NULL;
                p += 2;
                continue;
            }
            break;
        default: break;
        }
        /* a single-character class, perhaps quantified */
        const char *ep = class_end(m, p);
        const char q = ep < m->p_end ? *ep : '\0';
        if (!one(m, s, p, ep)) {
            if (q == '*' || q == '?' || q == '-') { /* none is allowed */
                p = ep + 1;
                continue;
            }
            return NULL;
        }
        switch (q) {
        case '?': {
            const char *r = match(m, s + 1, ep + 1);
            if (r)
                return r;
            p = ep + 1;
            continue;
        }
        case '+': return longest(m, s + 1, p, ep);
        case '*': return longest(m, s, p, ep);
        case '-': return shortest(m, s, p, ep);
        default:
            s++;
            p = ep;
            continue;
        }
    }
    return s;
}

/* items(), one level deeper: the depth bounds the C stack. */
static const char *match(rs_pattern *m, const char *s, const char *p)
{
    if (m->depth-- == 0)
        luaL_error(m->L, say(m, N_("pattern too complex")));
    const char *r = items(m, s, p);
    m->depth++;
    return r;
}

const char *rs_pattern_match(rs_pattern *m, const char *s, const char *p)
{
    m->level = 0;
    m->depth = RS_PATTERN_DEPTH;
    return match(m, s, p);
}

const char *rs_pattern_plain(rs_pattern *m, const char *hay, size_t lh, const char *needle,
                             size_t ln)
{
    if (ln == 0)
        return hay;
    if (ln > lh)
        return NULL;
    const char *last = hay + (lh - ln); /* the last place the needle fits */
    for (const char *at = hay; at <= last;) {
        const char *c = memchr(at, needle[0], (size_t)(last - at) + 1);
        if (!c)
            return NULL;
        rs_pattern_work(m, (size_t)(c - at) + ln);
        if (memcmp(c + 1, needle + 1, ln - 1) == 0)
            return c;
        at = c + 1;
    }
    return NULL;
}

ptrdiff_t rs_pattern_capture(rs_pattern *m, int i, const char *s, const char *e, const char **cap)
{
    if (i >= m->level) {
        if (i != 0)
            luaL_error(m->L, say(m, N_("invalid capture index %%%d")), i + 1);
        *cap = s;
        return e - s;
    }
    *cap = m->cap[i].at;
    const ptrdiff_t len = m->cap[i].len;
    if (len == RS_CAP_OPEN)
        luaL_error(m->L, say(m, N_("unfinished capture")));
    if (len == RS_CAP_POSITION)
        lua_pushinteger(m->L, (lua_Integer)(m->cap[i].at - m->s0) + 1);
    return len;
}

int rs_pattern_push(rs_pattern *m, const char *s, const char *e)
{
    const int n = m->level == 0 && s ? 1 : m->level;
    luaL_checkstack(m->L, n, say(m, N_("too many captures")));
    for (int i = 0; i < n; i++) {
        const char *cap;
        const ptrdiff_t len = rs_pattern_capture(m, i, s, e, &cap);
        if (len != RS_CAP_POSITION)
            lua_pushlstring(m->L, cap, (size_t)len);
    }
    return n;
}
