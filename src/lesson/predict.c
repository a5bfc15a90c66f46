/*
 * predict.c — lesson: what a prediction hides until its reveal, what it
 * offers a student to answer with, and the check that its answer is not on
 * the screen before the reveal (docs/lessons.md "Predictions").
 *
 *     predict { ..., conceal = {"DYTF", "panel:schematic", "status.reading"},
 *               choices = {{1, en = "up", pt = "para cima"}, {-1, en = "down", ...}} }
 *
 * conceal names what would give the answer away: a value as the panels name
 * it (drawn "?"), "panel:NAME" (image, schematic, code, equations, status:
 * drawn as a card) or "status.FIELD" (reading, pixel, rays: "?"). The
 * question's step shows the window so; the reveal shows it all again.
 *
 * `lesson --check` then reads the screen as drawn: the window at the
 * question, 1280 × 720, with its narration, through the layout report
 * (draw/layout_report.h), every text run it drew. The answer `actual` reads
 * after the reveal, written as the panels write numbers (3 to 17 significant
 * digits, the language's decimal comma and the real minus), must be in none
 * of them. A whole number (a sign, an object's number, a count) is on
 * every screen ("object 1", "(0, 1, 0)"), so it cannot be looked for: such a
 * prediction must say what gives it away, conceal = {...}, or conceal = {}
 * when nothing does.
 */
#include <lauxlib.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw/layout_report.h"
#include "draw/text.h"
#include "lesson/api_internal.h"

#define SCREEN_W 1280.0 /* the check's window: the presenter's default size */
#define SCREEN_H 720.0

static const char *const status_field[RS_STATUS_FIELDS] = {"reading", "pixel", "rays"};

/* Adds the conceal entry s to c, or raises why it is not one. */
static void conceal_one(lua_State *L, rs_conceal *c, const char *s)
{
    if (strncmp(s, "panel:", 6) == 0) {
        for (int p = 0; p < RS_PANEL_COUNT; p++)
            if (strcmp(s + 6, rs_layout_panel_name(p)) == 0) {
                c->panels |= 1u << p;
                return;
            }
        luaL_error(L, tr(L, N_("predict: conceal: no panel '%s' (image, schematic, code, equations, status)")),
                   s + 6);
    }
    if (strncmp(s, "status.", 7) == 0) {
        for (int f = 0; f < RS_STATUS_FIELDS; f++)
            if (strcmp(s + 7, status_field[f]) == 0) {
                c->status |= 1u << f;
                return;
            }
        luaL_error(L, tr(L, N_("predict: conceal: no status field '%s' (reading, pixel, rays)")), s + 7);
    }
    if (c->n >= RS_CONCEAL_NAMES || strlen(s) >= sizeof c->names[0] || !*s)
        luaL_error(L, tr(L, N_("predict: conceal: at most %d names of at most %d bytes each")),
                   RS_CONCEAL_NAMES, (int)sizeof c->names[0] - 1);
    snprintf(c->names[c->n++], sizeof c->names[0], "%s", s);
}

static int whole(double x) { return fabs(x) < 0x1p53 && x == floor(x); }

/* 1 if every number of q is a whole number: a sign, an object's number, a
 * count, what the screen shows everywhere (pixels, rulers, steps). */
static int all_whole(const rs_quantity *q)
{
    if (q->dim == 0)
        return 0;
    for (int i = 0; i < q->dim; i++)
        if (!whole(q->v[i]))
            return 0;
    return 1;
}

/* The answer key at idx as a quantity (a number, a vector, a text). */
static rs_quantity key_of(lua_State *L, int idx)
{
    rs_quantity q;
    memset(&q, 0, sizeof q);
    if (lua_type(L, idx) == LUA_TNUMBER || lua_type(L, idx) == LUA_TBOOLEAN) {
        q.dim = 1;
        q.v[0] = lua_type(L, idx) == LUA_TNUMBER ? lua_tonumber(L, idx) : lua_toboolean(L, idx);
    } else if (lua_type(L, idx) == LUA_TSTRING) {
        snprintf(q.text, sizeof q.text, "%s", lua_tostring(L, idx));
    } else if (lua_istable(L, idx)) {
        static const char *const xyz[] = {"x", "y", "z"};
        q.dim = 3;
        for (int i = 0; i < 3; i++) { /* {x, y, z} or {x = ..., y = ..., z = ...}, as expect() reads it */
            lua_getfield(L, idx, xyz[i]);
            if (lua_isnil(L, -1)) {
                lua_pop(L, 1);
                lua_rawgeti(L, idx, i + 1);
            }
            q.v[i] = lua_tonumber(L, -1);
            lua_pop(L, 1);
        }
    }
    return q;
}

/* choices = {{value, en = ..., pt = ...}, ...}: what the student picks
 * from, and which of them the answer key names; a value true or false says
 * it outright (a vector's answer, a "yes" that stands for any object). */
static void choices(lua_State *L, rs_lesson *l, int t, const rs_quantity *key, double tol)
{
    rs_lesson_ask *a = &l->ask;
    const int n = (int)luaL_len(L, t);
    if (n < 2 || n > RS_LESSON_CHOICES)
        luaL_error(L, tr(L, N_("predict: choices: give from 2 to %d choices")), RS_LESSON_CHOICES);
    for (int i = 0; i < n; i++) {
        lua_rawgeti(L, t, i + 1);
        const int c = lua_gettop(L);
        if (!lua_istable(L, c))
            luaL_error(L, "%s", tr(L, N_("predict: choices: each is {value, en = ..., pt = ...}")));
        snprintf(a->choice[i], sizeof a->choice[i], "%s", rs_api_pick_in(L, l, c, "predict: choices", NULL, RS_KEYS_LIST));
        lua_rawgeti(L, c, 1);
        const int v = lua_gettop(L);
        /* true and false say outright whether the choice is right */
        const int same = lua_isboolean(L, v) ? lua_toboolean(L, v)
                       : key->dim == 0 ? lua_type(L, v) == LUA_TSTRING && strcmp(lua_tostring(L, v), key->text) == 0
                       : key->dim == 1 ? lua_isnumber(L, v) && fabs(lua_tonumber(L, v) - key->v[0]) <= tol
                                       : 0;
        if (lua_isnil(L, v))
            luaL_error(L, "%s", tr(L, N_("predict: choices: each is {value, en = ..., pt = ...}")));
        if (same && a->right < 0)
            a->right = i;
        lua_pop(L, 2);
    }
    a->nchoices = n;
    if (a->right < 0)
        luaL_error(L, "%s", tr(L, N_("predict: choices: none of them is the answer key")));
}

void rs_predict_setup(lua_State *L, rs_lesson *l, int idx)
{
    idx = lua_absindex(L, idx);
    rs_conceal *c = &l->view.conceal;
    memset(c, 0, sizeof *c);
    memset(&l->ask, 0, sizeof l->ask);
    l->ask.right = -1;
    lua_getfield(L, idx, "conceal");
    const int t = lua_gettop(L);
    if (lua_type(L, t) == LUA_TSTRING) {
        conceal_one(L, c, lua_tostring(L, t));
    } else if (lua_istable(L, t)) {
        const int n = (int)luaL_len(L, t);
        for (int i = 1; i <= n; i++) {
            lua_rawgeti(L, t, i);
            if (lua_type(L, -1) != LUA_TSTRING)
                luaL_error(L, "%s", tr(L, N_("predict: conceal is a list of names: {\"DYTF\", \"panel:code\", \"status.reading\"}")));
            conceal_one(L, c, lua_tostring(L, -1));
            lua_pop(L, 1);
        }
    } else if (!lua_isnil(L, t)) {
        luaL_error(L, "%s", tr(L, N_("predict: conceal is a list of names: {\"DYTF\", \"panel:code\", \"status.reading\"}")));
    }
    const int declared = !lua_isnil(L, t);
    lua_getfield(L, idx, "answer");
    const rs_quantity key = key_of(L, lua_gettop(L));
    lua_getfield(L, idx, "tolerance");
    const double tol = luaL_optnumber(L, -1, 1e-9);
    lua_getfield(L, idx, "choices");
    if (lua_istable(L, -1))
        choices(L, l, lua_gettop(L), &key, tol);
    else if (!lua_isnil(L, -1))
        luaL_error(L, "%s", tr(L, N_("predict: choices: each is {value, en = ..., pt = ...}")));
    else if (key.dim == 1)
        l->ask.typed = 1;
    l->ask.answer = key.v[0];
    l->ask.tolerance = tol;
    l->ask.open = 1;
    lua_settop(L, t - 1);
    if (l->check_screen && !declared && all_whole(&key))
        rs_sandbox_abort(L, l, RS_ABORT_FAIL,
                         tr(L, N_("predict: an answer that is a whole number (a sign, an object's number, a "
                                  "count) cannot be looked for on the screen: say what gives it away with "
                                  "conceal = {...}, or write conceal = {} if nothing does")));
}

/* Appends "panel\ttext\n" of every text of r to a new string. */
static char *texts_of(const rs_layout_report *r)
{
    size_t n = 1;
    for (int i = 0; i < rs_layout_report_texts(r); i++)
        n += strlen(rs_layout_report_text_panel(r, i)) + strlen(rs_layout_report_text_at(r, i)) + 2;
    char *s = malloc(n), *at = s;
    if (!s)
        return NULL;
    for (int i = 0; i < rs_layout_report_texts(r); i++)
        at += sprintf(at, "%s\t%s\n", rs_layout_report_text_panel(r, i), rs_layout_report_text_at(r, i));
    *at = '\0';
    return s;
}

void rs_predict_screen(lua_State *L, rs_lesson *l)
{
    free(l->screen);
    l->screen = NULL;
    if (!l->check_screen)
        return;
    /* the window as the presenter draws this step; drawing is the host's
     * time, not the lesson's, as a slide's is */
    const double t0 = rs_sandbox_now();
    rs_view v = l->view;
    v.narration = l->narration;
    v.frame_ms = -1;
    v.device_scale = 1;
    v.font_scale = 1;
    rs_view_clamp(&v);
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)SCREEN_W, (int)SCREEN_H);
    cairo_t *cr = cairo_create(s);
    rs_layout_report *r = rs_layout_report_new(SCREEN_W, SCREEN_H);
    if (r && cairo_status(cr) == CAIRO_STATUS_SUCCESS) {
        rs_layout_report_attach(cr, r);
        rs_draw_window(cr, SCREEN_W, SCREEN_H, &v);
        rs_layout_report_attach(cr, NULL);
        l->screen = texts_of(r);
    }
    rs_layout_report_free(r);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    l->t0 += rs_sandbox_now() - t0;
    if (!l->screen)
        luaL_error(L, "%s", tr(L, N_("out of memory")));
}

static int is_digit(char c) { return c >= '0' && c <= '9'; }
static int is_word(char c) { return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

/* Where the text answer word stands in hay as a word of its own, letter
 * for letter ("direct" in "fixed · direct", but not "ray" in "rays"), or
 * NULL. */
static const char *word_in(const char *hay, const char *word)
{
    const size_t n = strlen(word);
    for (const char *p = strstr(hay, word); p; p = strstr(p + 1, word))
        if ((p == hay || !is_word(p[-1])) && !is_word(p[n]))
            return p;
    return NULL;
}

/* Where number `form` stands in hay as a number of its own (not a part of
 * 10,6 or −0,6 or 0,65), or NULL. */
static const char *number_in(const char *hay, const char *form)
{
    const size_t n = strlen(form);
    for (const char *p = strstr(hay, form); p; p = strstr(p + 1, form)) {
        const char *e = p + n;
        if (p > hay && (is_digit(p[-1]) || p[-1] == '.' || p[-1] == ',' || p[-1] == '-'))
            continue;
        if (p - hay >= 3 && strncmp(p - 3, "−", 3) == 0 && strncmp(form, "−", 3) != 0)
            continue;
        if (is_digit(*e) || ((*e == '.' || *e == ',') && is_digit(e[1])) || strncmp(e, "×10", 4) == 0)
            continue;
        return p;
    }
    return NULL;
}

/* The line of hay holding p, into b: "panel: “text”", the text cut to
 * a readable length, never inside a character. */
static void line_at(const char *hay, const char *p, char *b, size_t n)
{
    const char *s = p;
    while (s > hay && s[-1] != '\n')
        s--;
    const char *tab = strchr(s, '\t'), *text = tab + 1;
    const char *e = strchr(text, '\n');
    size_t len = e ? (size_t)(e - text) : strlen(text), cut = len;
    if (cut > 90) {
        cut = 90;
        while (cut > 0 && ((unsigned char)text[cut] & 0xC0) == 0x80)
            cut--;
    }
    snprintf(b, n, "%.*s: “%.*s%s”", (int)(tab - s), s, (int)cut, text, cut < len ? "…" : "");
}

/* Where number x is on the screen, written with 3 to 17 significant digits
 * as the panels write it, or NULL; its form in form. */
static const char *number_on(const char *hay, rs_lang lang, double x, char *form, size_t n)
{
    for (int d = 3; d <= 17; d++) {
        rs_text_num(x, d, form, n);
        if (!strchr(form, '.') && !strstr(form, "×"))
            continue; /* 10.95 is never shown as 11: the panels keep 4 digits or more */
        rs_lang_localize_number(lang, form, n);
        const char *p = number_in(hay, form);
        if (p)
            return p;
    }
    return NULL;
}

void rs_predict_look_for(lua_State *L, rs_lesson *l, const rs_quantity *got)
{
    if (!l->screen)
        return;
    const char *hay = l->screen, *at = NULL;
    char form[80] = "", where[300];
    if (got->dim == 0) {
        /* a question names the verdicts it asks between: its own words are
         * not looked in for a text, everything else on the screen is */
        const char *q = rs_api_pick(L, l, 1, "predict", rs_predict_keys), *in = q && *q ? strstr(l->screen, q) : NULL;
        if (in)
            memset(l->screen + (in - l->screen), ' ', strlen(q));
        if (got->text[0] && (at = word_in(hay, got->text)))
            snprintf(form, sizeof form, "%s", got->text);
    } else if (!all_whole(got)) {
        /* a vector is on the screen when each of its numbers is */
        for (int i = 0; i < got->dim; i++) {
            char f[80];
            const int w = whole(got->v[i]);
            const char *p = w ? NULL : number_on(hay, l->lang, got->v[i], f, sizeof f);
            if (!w && !p) {
                at = NULL;
                break;
            }
            if (p && !at) {
                at = p;
                snprintf(form, sizeof form, "%s", f);
            }
        }
    }
    if (!at) {
        free(l->screen);
        l->screen = NULL;
        return;
    }
    line_at(hay, at, where, sizeof where);
    char m[500];
    snprintf(m, sizeof m,
             tr(L, N_("predict: its answer %s is on the screen before the reveal, in %s; hide it with "
                      "conceal = {...} (docs/lessons.md)")),
             form, where);
    rs_sandbox_abort(L, l, RS_ABORT_FAIL, m);
}

int rs_lesson_typed_right(const rs_lesson_ask *ask, const char *text)
{
    char b[64];
    snprintf(b, sizeof b, "%s", text);
    for (char *c = b; *c; c++)
        if (*c == ',')
            *c = '.';
    char *end;
    const double x = strtod(b, &end);
    if (end == b || *end || !isfinite(x))
        return -1;
    const char *dot = strchr(b, '.');
    const int decimals = dot ? (int)strlen(dot + 1) : 0;
    const double half = 0.5 * pow(10, -decimals);
    return fabs(x - ask->answer) <= fmax(ask->tolerance, half);
}
