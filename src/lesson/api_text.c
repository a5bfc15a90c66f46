/*
 * api_text.c — lesson: text in the lesson's language: a core error's
 * message, an author's text picked by language (and refused if it is not
 * UTF-8), the step's narration.
 */
#include <stdio.h>
#include <string.h>

#include "core/utf8.h"
#include "lesson/api_internal.h"

/* A core error's message (rs_error keeps its format and arguments) in the
 * lesson's language. Hosts run a lesson in the current language (rs_lang_set),
 * whose catalogue rs_error_text can read; in any other it stays English. */
void rs_api_core_text(const rs_lesson *l, const rs_error *e, int where, char *b, size_t n)
{
    const rs_translate_fn t = l->lang == rs_lang_current() ? rs_tr : NULL;
    if (where)
        rs_error_format_tr(e, t, b, n);
    else
        rs_error_text(e, t, b, n);
}

/* Refuses a text that is not UTF-8, in whichever language it is written,
 * so `lesson --check` finds it before a class sees it garbled. */
static void check_utf8(lua_State *L, int idx, const char *what, const char *lang)
{
    size_t n;
    const char *s = lua_tolstring(L, idx, &n);
    const size_t at = rs_utf8_check(s, n);
    if (at < n) {
        char m[200]; /* Lua's own formats have no %X */
        char in[40] = "";
        if (lang)
            snprintf(in, sizeof in, tr(L, N_(" in '%.20s'")), lang);
        snprintf(m, sizeof m, tr(L, N_("%.40s: the text%s is not UTF-8 (byte %zu is 0x%02X); save the "
                                      "lesson as UTF-8")),
                 what, in, at + 1, (unsigned)(unsigned char)s[at]);
        luaL_error(L, "%s", m);
    }
}

/* The string of table t (at index idx) for the lesson's language: its code
 * ("pt_BR"), its language ("pt"), then English. A plain string is itself. */
const char *rs_api_pick(lua_State *L, rs_lesson *l, int idx, const char *what, const char *const *keys)
{
    return rs_api_pick_in(L, l, idx, what, keys, RS_KEYS_TEXTS);
}

const char *rs_api_pick_in(lua_State *L, rs_lesson *l, int idx, const char *what, const char *const *keys,
                           unsigned flags)
{
    idx = lua_absindex(L, idx);
    if (lua_type(L, idx) == LUA_TSTRING) {
        check_utf8(L, idx, what, NULL);
        return lua_tostring(L, idx);
    }
    if (lua_istable(L, idx)) {
        for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1))
            if (lua_type(L, -1) == LUA_TSTRING && lua_type(L, -2) == LUA_TSTRING)
                check_utf8(L, -1, what, lua_tostring(L, -2));
    }
    if (!lua_istable(L, idx)) {
        luaL_error(L, tr(L, N_("%s: give a text, or a table of texts by language {en = ..., pt = ...}")), what);
        return NULL;
    }
    rs_api_keys(L, idx, what, keys, flags | RS_KEYS_TEXTS);
    rs_api_check_languages(L, l, idx, what);
    const char *code = rs_lang_code(l->lang);
    char lang2[4] = {code[0], code[1], 0, 0};
    const char *tried[] = {code, lang2, "en"};
    for (int i = 0; i < 3; i++) {
        lua_getfield(L, idx, tried[i]);
        if (lua_type(L, -1) == LUA_TSTRING) {
            const char *s = lua_tostring(L, -1);
            lua_pop(L, 1); /* the table keeps the string alive */
            return s;
        }
        lua_pop(L, 1);
    }
    luaL_error(L, tr(L, N_("%s: no text in English (en = ...)")), what);
    return NULL;
}

void rs_api_narrate(rs_lesson *l, const char *s)
{
    l->touched = 1;
    size_t n = strlen(l->narration);
    if (n && n + 1 < sizeof l->narration)
        l->narration[n++] = '\n';
    snprintf(l->narration + n, sizeof l->narration - n, "%s", s);
}
