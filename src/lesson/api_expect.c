/*
 * api_expect.c — lesson: the values a lesson reads and the ones it asserts:
 * value(), sign(), expect() and predict{}.
 *
 * A failed expectation or answer key is raised through the sandbox's abort,
 * so that a pcall in the script cannot hide it.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lesson/api_internal.h"

/* The traced value called name now, computed by the core in the lesson's
 * precision (door->quantity); 0 with why in the lesson's language if it has
 * none, or no scene is loaded yet. */
static int quantity(const rs_lesson *l, const char *name, rs_quantity *q, char *why, size_t n)
{
    if (!l->core) {
        snprintf(why, n, "%s", rs_tr_in(l->lang, N_("no scene yet: call scene() first")));
        return 0;
    }
    return l->door->quantity(l->core, name, q, rs_tr_in, l->lang, why, n);
}

/* name with the lecture's symbols for their ASCII spellings, a part
 * between dots at a time: "object[1].delta" is "object[1].Δ",
 * "light[0].NdotL" "light[0].N·L", for an editor or keyboard without them. */
static void lecture_spelling(const char *name, char *b, size_t n)
{
    static const char *const ascii[][2] = {{"delta", "Δ"}, {"NdotL", "N·L"}, {"NdotH", "N·H"}};
    size_t at = 0;
    b[0] = '\0';
    for (const char *p = name; at < n;) {
        const size_t len = strcspn(p, ".");
        const char *part = NULL;
        for (size_t i = 0; i < sizeof ascii / sizeof ascii[0] && !part; i++)
            if (strlen(ascii[i][0]) == len && strncmp(p, ascii[i][0], len) == 0)
                part = ascii[i][1];
        at += (size_t)snprintf(b + at, n - at, "%s%.*s", p == name ? "" : ".", part ? (int)strlen(part) : (int)len,
                               part ? part : p);
        if (!p[len])
            break;
        p += len + 1;
    }
}

/* What is at idx as a quantity: a name looked up, a number, a vector table
 * ({x=, y=, z=} or {1, 2, 3}), a string. `name` gets what to call it. */
static void operand(lua_State *L, rs_lesson *l, int idx, rs_quantity *q, char *name, size_t n,
                    int lookup)
{
    memset(q, 0, sizeof *q);
    snprintf(name, n, "%s", tr(L, N_("value")));
    switch (lua_type(L, idx)) {
    case LUA_TNUMBER:
        q->dim = 1;
        q->v[0] = lua_tonumber(L, idx);
        return;
    case LUA_TBOOLEAN:
        q->dim = 1;
        q->v[0] = lua_toboolean(L, idx);
        return;
    case LUA_TSTRING: {
        const char *s = lua_tostring(L, idx);
        char why[600], spelt[200];
        if (!lookup) {
            q->dim = 0;
            snprintf(q->text, sizeof q->text, "%s", s);
            return;
        }
        lecture_spelling(s, spelt, sizeof spelt);
        if (!quantity(l, spelt, q, why, sizeof why))
            luaL_error(L, "%s", why);
        snprintf(name, n, "%s", s);
        return;
    }
    case LUA_TTABLE: {
        static const char *const xyz[] = {"x", "y", "z"};
        q->dim = 3;
        for (int i = 0; i < 3; i++) {
            lua_getfield(L, idx, xyz[i]);
            if (lua_isnil(L, -1)) {
                lua_pop(L, 1);
                lua_rawgeti(L, idx, i + 1);
            }
            if (!lua_isnumber(L, -1))
                luaL_error(L, "%s", tr(L, N_("a vector is {x, y, z} or {x = ..., y = ..., z = ...}")));
            q->v[i] = lua_tonumber(L, -1);
            lua_pop(L, 1);
        }
        return;
    }
    default: luaL_error(L, "%s", tr(L, N_("expected a value's name, a number, a vector or a text"))); return;
    }
}

/* The verdict of one expectation or prediction, at the script's line: to
 * the host's check callback if it has one (and a failure lets the run go
 * on), else a failure (msg) ends the run through the sandbox's abort. */
static void verdict(lua_State *L, rs_lesson *l, int ok, const char *msg)
{
    if (!l->check_fn) {
        if (!ok)
            rs_sandbox_abort(L, l, RS_ABORT_FAIL, msg);
        return;
    }
    lua_Debug d;
    const char *file = l->path;
    int line = 0;
    for (int level = 1; !line && lua_getstack(L, level, &d); level++) /* past a pcall's C frame */
        if (lua_getinfo(L, "Sl", &d) && d.currentline > 0) {
            file = d.source && d.source[0] == '@' ? d.source + 1 : d.short_src;
            line = d.currentline;
        }
    l->check_fn(l->check_user, file, line, ok, msg);
}

/* expect(q, expected, tolerance): q is a value's name ("DXTF", "V.x",
 * "object[1].Δ", "color") or a number; tolerance defaults to 1e-9. */
static int l_expect(lua_State *L)
{
    rs_lesson *l = self(L);
    rs_quantity got, want;
    char name[120], wname[120], m[400], msg[480];
    luaL_checkany(L, 2);
    operand(L, l, 1, &got, name, sizeof name, 1);
    operand(L, l, 2, &want, wname, sizeof wname, 0);
    double tol = luaL_optnumber(L, 3, 1e-9);
    if (!(tol >= 0))
        return luaL_error(L, "%s", tr(L, N_("expect: the tolerance must be a number ≥ 0")));
    l->touched = 1;
    const int ok = rs_api_same(l->lang, &got, &want, rs_api_held(tol, l->door->eps, &want), l->door->name, name, m, sizeof m);
    if (ok) /* what a report of every expectation calls it: the C locale's words, as TAP's */
        snprintf(msg, sizeof msg, "expect %s", name);
    else
        snprintf(msg, sizeof msg, tr(L, N_("expected %s")), m);
    verdict(L, l, ok, msg);
    return 0;
}

/* value(q): the value now, a number (an integer when it is whole), a
 * table {x, y, z} or a text. */
static int l_value(lua_State *L)
{
    rs_lesson *l = self(L);
    rs_quantity q;
    char name[120];
    luaL_checktype(L, 1, LUA_TSTRING);
    operand(L, l, 1, &q, name, sizeof name, 1);
    if (q.dim == 0) {
        lua_pushstring(L, q.text);
    } else if (q.dim == 1 && q.v[0] == floor(q.v[0]) && fabs(q.v[0]) < 0x1p53) {
        lua_pushinteger(L, (lua_Integer)q.v[0]); /* a count, an index: "421", not "421.0", in narration */
    } else if (q.dim == 1) {
        lua_pushnumber(L, q.v[0]);
    } else {
        lua_createtable(L, 0, 3);
        static const char *const xyz[] = {"x", "y", "z"};
        for (int i = 0; i < 3; i++) {
            lua_pushnumber(L, q.v[i]);
            lua_setfield(L, -2, xyz[i]);
        }
    }
    return 1;
}

static int l_sign(lua_State *L)
{
    double x = luaL_checknumber(L, 1);
    lua_pushinteger(L, x > 0 ? 1 : x < 0 ? -1 : 0);
    return 1;
}

/* A quantity as the class reads it: "(−2,59; −2,486; −10,47)" in Portuguese. */
static void show(const rs_lesson *l, const rs_quantity *q, char *b, size_t n)
{
    if (q->dim == 0) {
        snprintf(b, n, "%s", q->text);
        return;
    }
    size_t at = 0;
    if (q->dim == 3)
        at += (size_t)snprintf(b, n, "(");
    for (int i = 0; i < q->dim && at < n; i++) {
        char c[40];
        snprintf(c, sizeof c, "%.4g", q->v[i]);
        rs_lang_localize_number(l->lang, c, sizeof c);
        at += (size_t)snprintf(b + at, n - at, "%s%s", i ? rs_lang_list_sep(l->lang) : "", c);
    }
    if (q->dim == 3 && at < n)
        snprintf(b + at, n - at, ")");
}

/* b (n bytes) with each minus sign before a digit written as the real
 * minus U+2212, as the panels write numbers. */
static void real_minus(char *b, size_t n)
{
    for (char *p = b; *p; p++)
        if (*p == '-' && p[1] >= '0' && p[1] <= '9' && strlen(b) + 3 < n) {
            memmove(p + 3, p + 1, strlen(p + 1) + 1);
            memcpy(p, "\xE2\x88\x92", 3);
            p += 2;
        }
}

/* The reveal's line: "Answer: " and the answer. An answer written as "short
 * answer: why" (docs/lessons.md) would read "Answer: no: the point..."; its
 * first ": " becomes a dash, "Answer: no — the point...", so that the line
 * has one colon. */
static void reveal_line(const rs_lesson *l, const char *answer, char *b, size_t n)
{
    const char *colon = strstr(answer, ": ");
    if (!colon) {
        snprintf(b, n, "%s%s", rs_tr_in(l->lang, N_("Answer: ")), answer);
        return;
    }
    char head[200];
    snprintf(head, sizeof head, "%.*s", (int)(colon - answer), answer);
    snprintf(b, n, rs_tr_in(l->lang, N_("Answer: %s — %s")), head, colon + 2);
}

/* predict{en = question, pt = ..., answer = key, actual = name or function,
 * reveal = function, tolerance = 1e-9, explain = {en = ..., pt = ...},
 * answer_text = {en = ..., pt = ...}, conceal = {...}, choices = {...}}:
 * the question ends a step, with what conceal names hidden and choices
 * offered (predict.c); the next step shows the question again, runs
 * reveal(), checks the answer key against actual and shows the answer
 * below it. */
const char *const rs_predict_keys[] = {"answer", "actual", "reveal", "tolerance", "explain",
                                       "answer_text", "conceal", "choices", NULL};

static int l_predict(lua_State *L)
{
    const char *const *keys = rs_predict_keys;
    rs_lesson *l = self(L);
    luaL_checktype(L, 1, LUA_TTABLE);
    char line[1200];
    snprintf(line, sizeof line, "%s%s", rs_tr_in(l->lang, N_("Predict: ")),
             rs_api_pick(L, l, 1, "predict", keys));
    rs_api_narrate(l, line);
    lua_getfield(L, 1, "answer");
    if (lua_isnil(L, -1))
        return luaL_error(L, "%s", tr(L, N_("predict: give the answer key (answer = ...)")));
    lua_pop(L, 1);
    rs_predict_setup(L, l, 1);   /* what the question's step hides and offers */
    rs_predict_screen(L, l);     /* and, for --check, what its window shows */
    rs_api_end_step(L, l);
    l->ask.open = 0;
    memset(&l->view.conceal, 0, sizeof l->view.conceal); /* the reveal shows it all */
    rs_api_narrate(l, line); /* the answer's step, and its slide, keep the question above the answer */
    lua_getfield(L, 1, "reveal");
    if (lua_isfunction(L, -1))
        lua_call(L, 0, 0);
    else
        lua_pop(L, 1);
    rs_quantity want, got;
    char name[120], m[400];
    lua_getfield(L, 1, "answer");
    operand(L, l, lua_gettop(L), &want, name, sizeof name, 0);
    lua_getfield(L, 1, "actual");
    const int computed = lua_isfunction(L, -1); /* then the answer has no name of its own */
    if (computed) {
        lua_call(L, 0, 1);
        operand(L, l, lua_gettop(L), &got, name, sizeof name, 0);
        snprintf(name, sizeof name, "%s", tr(L, N_("the answer")));
    } else if (lua_type(L, -1) == LUA_TSTRING) {
        operand(L, l, lua_gettop(L), &got, name, sizeof name, 1);
    } else {
        return luaL_error(L, "%s", tr(L, N_("predict: actual is a value's name or a function that computes it")));
    }
    lua_getfield(L, 1, "tolerance");
    double tol = luaL_optnumber(L, -1, 1e-9);
    const int ok = rs_api_same(l->lang, &got, &want, rs_api_held(tol, l->door->eps, &want), l->door->name, name, m, sizeof m);
    char msg[480];
    if (ok) {
        snprintf(msg, sizeof msg, "predict %s", name);
    } else if (computed) { /* "the answer key says −1; got 1": no name to repeat */
        char w[200], g[200];
        show(l, &want, w, sizeof w);
        show(l, &got, g, sizeof g);
        real_minus(w, sizeof w);
        real_minus(g, sizeof g);
        snprintf(msg, sizeof msg, tr(L, N_("the answer key says %s; got %s")), w, g);
    } else {
        snprintf(msg, sizeof msg, tr(L, N_("the answer key says %s")), m);
    }
    verdict(L, l, ok, msg);
    rs_predict_look_for(L, l, &got);
    char shown[200];
    lua_getfield(L, 1, "answer_text");
    if (lua_isnil(L, -1))
        show(l, &got, shown, sizeof shown);
    else
        snprintf(shown, sizeof shown, "%s", rs_api_pick(L, l, lua_gettop(L), "predict: answer_text", NULL));
    reveal_line(l, shown, line, sizeof line);
    rs_api_narrate(l, line);
    lua_getfield(L, 1, "explain");
    if (!lua_isnil(L, -1))
        rs_api_narrate(l, rs_api_pick(L, l, lua_gettop(L), "predict: explain", NULL));
    return 0;
}

const luaL_Reg rs_api_expect_fns[] = {
    {"predict", l_predict},  {"expect", l_expect},
    {"value", l_value},      {"sign", l_sign},
    {NULL, NULL},
};
