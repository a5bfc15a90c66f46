/*
 * keys.c — lesson: the keys of the API's tables and the names a script
 * calls, checked against the words the API knows, with the nearest one
 * suggested ("unknown key 'revael' (did you mean 'reveal'?)"), as the scene
 * parser does for its statements; and the lesson's languages, which every
 * text must give.
 *
 * Each function that takes a table lists its keys once (a NULL-ended array
 * beside the function), so a new key is one word added to that list.
 */
#include <stdio.h>
#include <string.h>

#include "lesson/api_internal.h"

/* Edit distance (insertions, deletions, substitutions, and the swap of two
 * neighbours, the commonest slip of typing) between a and b, or a number
 * above limit once it is sure to be; both are short words. */
static int distance(const char *a, const char *b, int limit)
{
    enum { MAX = 40 };
    const int la = (int)strlen(a), lb = (int)strlen(b);
    if (la >= MAX || lb >= MAX || la - lb > limit || lb - la > limit)
        return limit + 1;
    int d[MAX + 1][MAX + 1];
    for (int i = 0; i <= la; i++)
        d[i][0] = i;
    for (int j = 0; j <= lb; j++)
        d[0][j] = j;
    for (int i = 1; i <= la; i++)
        for (int j = 1; j <= lb; j++) {
            int best = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            if (d[i - 1][j] + 1 < best)
                best = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < best)
                best = d[i][j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1;
            d[i][j] = best;
        }
    return d[la][lb];
}

/* The word a slip of w most likely meant: within a third of w's length
 * (rounded up, at most three edits), the closest; NULL if none is. */
static const char *nearest(const char *w, const char *const *names)
{
    int limit = ((int)strlen(w) + 2) / 3;
    limit = limit < 1 ? 1 : limit > 3 ? 3 : limit;
    const char *best = NULL;
    int bd = limit + 1;
    for (int i = 0; names[i]; i++) {
        const int d = distance(w, names[i], limit);
        if (d < bd) {
            bd = d;
            best = names[i];
        }
    }
    return best;
}

const char *rs_api_nearest(const char *w, const char *const *names) { return nearest(w, names); }

/* "a, b, c" of names into b (n bytes). */
void rs_api_list(const char *const *names, char *b, size_t n)
{
    size_t at = 0;
    b[0] = '\0';
    for (int i = 0; names[i] && at < n; i++)
        at += (size_t)snprintf(b + at, n - at, "%s%s", i ? ", " : "", names[i]);
}

/* 1 if key names language code: "pt" gives "pt" and "pt_BR". */
static int speaks(const char *key, const char *code)
{
    const size_t n = strlen(code);
    return strncmp(key, code, n) == 0 && (key[n] == '\0' || key[n] == '_');
}

/* 1 if key is written as a language's code is: "en", "pt", "pt_BR". */
static int looks_like_language(const char *k)
{
    const int two = k[0] >= 'a' && k[0] <= 'z' && k[1] >= 'a' && k[1] <= 'z';
    return two && (k[2] == '\0' || (k[2] == '_' && k[3] >= 'A' && k[3] <= 'Z' && k[4] >= 'A' &&
                                    k[4] <= 'Z' && k[5] == '\0'));
}

/* 1 if key is a language l's texts may be in: one the lesson declared, or,
 * before it declared any, anything written as a language's code. */
static int is_language(const rs_lesson *l, const char *key)
{
    if (l->nlangs == 0)
        return looks_like_language(key);
    for (int i = 0; i < l->nlangs; i++)
        if (speaks(key, l->langs[i]))
            return 1;
    return 0;
}

/* "en, pt": the languages l declared, into b (n bytes). */
static void languages_list(const rs_lesson *l, char *b, size_t n)
{
    const char *names[RS_LESSON_LANGS + 1];
    for (int j = 0; j < l->nlangs; j++)
        names[j] = l->langs[j];
    names[l->nlangs] = NULL;
    rs_api_list(names, b, n);
}

void rs_api_keys(lua_State *L, int idx, const char *what, const char *const *keys, unsigned flags)
{
    rs_lesson *l = self(L);
    idx = lua_absindex(L, idx);
    for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1)) {
        if (lua_type(L, -2) == LUA_TNUMBER) {
            if (flags & RS_KEYS_LIST)
                continue;
            luaL_error(L, tr(L, N_("%s: takes named keys only (key = value), not a list")), what);
        }
        if (lua_type(L, -2) != LUA_TSTRING)
            luaL_error(L, tr(L, N_("%s: a key is a name (key = value)")), what);
        const char *k = lua_tostring(L, -2);
        int known = (flags & RS_KEYS_TEXTS) && is_language(l, k);
        for (int i = 0; keys && keys[i] && !known; i++)
            known = strcmp(k, keys[i]) == 0;
        if (known)
            continue;
        /* the words it may be a slip of: the keys, then the languages */
        const char *words[48];
        int n = 0;
        for (int i = 0; keys && keys[i] && n < 40; i++)
            words[n++] = keys[i];
        if (flags & RS_KEYS_TEXTS) {
            static const char *const usual[] = {"en", "pt", NULL};
            for (int i = 0; i < l->nlangs && n < 47; i++)
                words[n++] = l->langs[i];
            for (int i = 0; l->nlangs == 0 && usual[i]; i++)
                words[n++] = usual[i];
        }
        words[n] = NULL;
        const char *near = nearest(k, words);
        char list[400];
        if (near)
            luaL_error(L, tr(L, N_("%s: unknown key '%s' (did you mean '%s'?)")), what, k, near);
        if (flags & RS_KEYS_TEXTS && !keys && l->nlangs) {
            languages_list(l, list, sizeof list);
            luaL_error(L, tr(L, N_("%s: unknown key '%s' (the lesson's languages are %s)")), what, k, list);
        }
        rs_api_list(words, list, sizeof list);
        luaL_error(L, tr(L, N_("%s: unknown key '%s' (the keys are %s)")), what, k, list);
    }
}

void rs_api_languages_of(lua_State *L, rs_lesson *l, int idx)
{
    idx = lua_absindex(L, idx);
    l->nlangs = 0;
    for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1)) {
        const int listed = lua_type(L, -2) == LUA_TNUMBER; /* languages{"en", "pt"} or title{en = ...} */
        const char *k = lua_type(L, listed ? -1 : -2) == LUA_TSTRING ? lua_tostring(L, listed ? -1 : -2) : NULL;
        if (!k || !looks_like_language(k))
            luaL_error(L, tr(L, N_("languages: '%s' is not a language's code (en, pt, pt_BR)")), k ? k : "?");
        if (l->nlangs == RS_LESSON_LANGS)
            luaL_error(L, tr(L, N_("languages: a lesson speaks at most %d languages")), RS_LESSON_LANGS);
        /* kept in order ("en, pt"), a table's keys coming in no order of their own */
        int at = l->nlangs++;
        for (; at > 0 && strcmp(l->langs[at - 1], k) > 0; at--)
            memcpy(l->langs[at], l->langs[at - 1], sizeof l->langs[0]);
        snprintf(l->langs[at], sizeof l->langs[0], "%s", k);
    }
}

void rs_api_check_languages(lua_State *L, rs_lesson *l, int idx, const char *what)
{
    idx = lua_absindex(L, idx);
    for (int i = 0; i < l->nlangs; i++) {
        int found = 0;
        for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1))
            if (lua_type(L, -2) == LUA_TSTRING && lua_type(L, -1) == LUA_TSTRING &&
                speaks(lua_tostring(L, -2), l->langs[i]))
                found = 1;
        if (!found) {
            char list[200];
            languages_list(l, list, sizeof list);
            luaL_error(L, tr(L, N_("%s: no text in '%s' (the lesson's languages are %s)")), what,
                       l->langs[i], list);
        }
    }
}
