/*
 * test_commands.c — the command table (src/app/commands.c): the words of
 * --actions and lessons keep their meaning; the keys map as the window and
 * the presenter expect; the key-help overlay's lines and the README's key
 * table say the same as the table: every key of the window is documented in
 * both, and every key either names is bound.
 *
 * The help and the README group keys ("Alt+0…9", "Shift+arrows", "1–4"),
 * and print arrows as → ← ↑ ↓ (help) or as words (README); a binding's name
 * is looked for as it is, then as the group that stands for it.
 */
#include <criterion/criterion.h>
#include <SDL.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/commands.h"
#include "base/i18n.h"
#include "core/precision.h"

/* The names a binding may be documented under, NULL-terminated. */
static void spellings(const char *name, const char *out[8])
{
    static char buf[8][48];
    int n = 0;
    out[n++] = name;
    static const char *const arrows[][2] = {{"Right", "→"}, {"Left", "←"}, {"Up", "↑"}, {"Down", "↓"}};
    for (int i = 0; i < 4; i++)
        if (strcmp(name, arrows[i][0]) == 0)
            out[n++] = arrows[i][1];
    for (int i = 0; i < 4; i++) { /* Shift+Left → Shift+arrows, Ctrl+Left → Ctrl+arrows */
        const char *plus = strchr(name, '+');
        if (plus && strcmp(plus + 1, arrows[i][0]) == 0) {
            snprintf(buf[n], sizeof buf[n], "%.*sarrows", (int)(plus + 1 - name), name);
            out[n] = buf[n];
            n++;
        }
    }
    if (strncmp(name, "Alt+", 4) == 0 && name[4] >= '0' && name[4] <= '9' && !name[5]) {
        out[n++] = "Alt+0…9";
        out[n++] = "Alt+0..9";
    }
    if (name[0] >= '1' && name[0] <= '4' && !name[1]) {
        out[n++] = "1  2  3  4";
        out[n++] = "1–4";
    }
    static const char *const same[][2] = {
        {"=", "+"}, {"Keypad+", "+"}, {"Keypad-", "-"}, {"Ctrl++", "Ctrl+="},
        {"Ctrl+Keypad+", "Ctrl+="}, {"Ctrl+Keypad-", "Ctrl+-"},
    };
    for (size_t i = 0; i < sizeof same / sizeof same[0]; i++)
        if (strcmp(name, same[i][0]) == 0)
            out[n++] = same[i][1];
    out[n] = NULL;
}

/* 1 if `key` appears in text as a whole key: bounded by the start or end,
 * spaces, commas, slashes, backticks or "or". */
static int names(const char *text, const char *key)
{
    const size_t len = strlen(key);
    for (const char *p = strstr(text, key); p; p = strstr(p + 1, key)) {
        const char before = p == text ? ' ' : p[-1], after = p[len];
        if (strchr(" ,/`|", before) && (after == '\0' || strchr(" ,/`|", after)))
            return 1;
    }
    return 0;
}

static int in_help(const char *name)
{
    const char *sp[8];
    int n;
    const rs_key_help *help = rs_commands_help(&n);
    spellings(name, sp);
    for (int i = 0; i < n; i++)
        for (int k = 0; sp[k] && help[i].keys; k++)
            if (strstr(help[i].keys, sp[k]) && (names(help[i].keys, sp[k]) || strchr(sp[k], ' ')))
                return 1;
    return 0;
}

/* 1 if tok is how the help or the README spells a key of the window. */
static int bound(const char *tok)
{
    for (int i = 0; i < rs_ncommands; i++)
        if (rs_commands[i].hosts & RS_HOST_WINDOW)
            for (const rs_key *k = rs_commands[i].keys; k < rs_commands[i].keys + RS_COMMAND_KEYS && k->sym; k++) {
                const char *sp[8];
                spellings(k->name, sp);
                for (int s = 0; sp[s]; s++)
                    if (strcmp(sp[s], tok) == 0 || (strchr(sp[s], ' ') && strstr(sp[s], tok)))
                        return 1;
            }
    return 0;
}

/* Each key of the window, with its row. */
#define EACH_WINDOW_KEY(c, k)                                                              \
    for (const rs_command *c = rs_commands; c < rs_commands + rs_ncommands; c++)            \
        if (c->hosts & RS_HOST_WINDOW)                                                     \
            for (const rs_key *k = c->keys; k < c->keys + RS_COMMAND_KEYS && k->sym; k++)

/* The keys column of the README's key table, one row per line. */
static char *readme_keys(void)
{
    FILE *f = fopen("README.md", "r");
    cr_assert_not_null(f, "README.md from the top of the tree");
    static char out[16384];
    char line[1024];
    int in = 0;
    out[0] = '\0';
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "| keys | what they do |", 23) == 0)
            in = 1;
        else if (in && line[0] != '|')
            break;
        else if (in) {
            char *bar = strchr(line + 1, '|');
            if (bar)
                strncat(out, line + 1, (size_t)(bar - line - 1) < sizeof out - strlen(out) - 2
                                          ? (size_t)(bar - line - 1) : 0);
            strcat(out, "|");
        }
    }
    fclose(f);
    return out;
}


Test(keys, every_key_is_in_the_help_and_the_readme)
{
    const char *readme = readme_keys();
    cr_assert_gt(strlen(readme), 100, "the README has its key table");
    EACH_WINDOW_KEY(c, k) {
        const char *name = k->name, *sp[8];
        cr_expect(in_help(name), "%s is bound but not in the key help", name);
        spellings(name, sp);
        int found = 0;
        for (int s = 0; sp[s] && !found; s++)
            found = names(readme, sp[s]) || (strchr(sp[s], ' ') == NULL && strstr(readme, sp[s]) && strlen(sp[s]) > 3);
        cr_expect(found, "%s is bound but not in the README's key table", name);
    }
}

/* Every key the help names is bound (or is a mouse gesture). */
Test(keys, every_key_in_the_help_is_bound)
{
    static const char *const mouse[] = {"click", "right", "wheel", "drag", "arrows", "0…9", NULL};
    int n;
    const rs_key_help *help = rs_commands_help(&n);
    cr_assert_gt(n, 40, "the help has its lines");
    for (int i = 0; i < n; i++) {
        const char *keys = help[i].keys;
        if (!keys)
            continue;
        char copy[128];
        snprintf(copy, sizeof copy, "%s", keys);
        for (char *tok = strtok(copy, " "); tok; tok = strtok(NULL, " ")) {
            int ok = 0;
            for (int m = 0; mouse[m] && !ok; m++)
                ok = strstr(tok, mouse[m]) != NULL;
            cr_expect(ok || bound(tok), "the help names '%s' (line \"%s\"), which is not bound", tok, keys);
        }
    }
}

/* Every key the README's table names is bound: its keys column, read word
 * by word, holds keys, the mouse's gestures and "or". */
Test(keys, every_key_in_the_readme_is_bound)
{
    static const char *const other[] = {"click", "right", "wheel", "drag", "over", "the", "equations",
                                        "or", "arrows", "Alt+0..9", "---", NULL};
    char *readme = readme_keys();
    int tokens = 0;
    for (char *tok = strtok(readme, " ,/`|"); tok; tok = strtok(NULL, " ,/`|")) {
        int ok = 0;
        for (int m = 0; other[m] && !ok; m++)
            ok = strcmp(tok, other[m]) == 0;
        if (strncmp(tok, "Alt+", 4) == 0 || strcmp(tok, "1–4") == 0)
            ok = bound(strcmp(tok, "1–4") == 0 ? "1" : "Alt+0") && (strcmp(tok, "1–4") == 0 || strcmp(tok, "Alt+0..9") == 0);
        cr_expect(ok || bound(tok), "the README names '%s', which is not a key of the window", tok);
        tokens++;
    }
    cr_expect_gt(tokens, 60);
}

/* The window maps each key press to one command: no key (with its
 * modifiers) and no key name twice, so the table's order decides nothing. */
Test(keys, each_key_and_name_is_bound_once)
{
    EACH_WINDOW_KEY(c, k) EACH_WINDOW_KEY(c2, k2) {
        if (k2 <= k && c2 == c)
            continue;
        if (c2 < c)
            continue;
        cr_expect(k->sym != k2->sym || k->mods != k2->mods, "%s and %s are the same key", k->name, k2->name);
        cr_expect(strcasecmp(k->name, k2->name) != 0, "%s is named twice", k->name);
    }
}

static SDL_Event press(SDL_Keycode sym, Uint16 mod)
{
    SDL_Event ev;
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_KEYDOWN;
    ev.key.keysym.sym = sym;
    ev.key.keysym.mod = mod;
    return ev;
}

Test(keys, presses_map_to_their_commands)
{
    rs_input in;
    SDL_Event ev = press(SDLK_F10, 0);
    cr_assert(rs_commands_key(&ev, RS_HOST_WINDOW, &in));
    cr_expect(in.id == RS_CMD_DEBUGGER && in.act.kind == RS_ACT_STEP_OVER);
    ev = press(SDLK_3, KMOD_LALT);
    cr_assert(rs_commands_key(&ev, RS_HOST_WINDOW, &in));
    cr_expect(in.act.kind == RS_ACT_BREAK_HIT && in.act.index == 3, "Alt+3: a hit of object 3");
    ev = press(SDLK_3, 0);
    cr_assert(rs_commands_key(&ev, RS_HOST_WINDOW, &in));
    cr_expect(in.act.kind == RS_ACT_TOGGLE_SLIP && in.act.index == 2, "3: the third slip");
    ev = press(SDLK_w, 0);
    cr_assert(rs_commands_key(&ev, RS_HOST_WINDOW, &in));
    cr_expect_eq(in.id, RS_CMD_AS_WRITTEN, "W: the lecture as written, and back");
    ev = press(SDLK_LEFT, KMOD_RCTRL);
    cr_assert(rs_commands_key(&ev, RS_HOST_WINDOW, &in));
    cr_expect(in.id == RS_CMD_IMAGE_PAN && in.dx == 48 && in.dy == 0);
    ev = press(SDLK_ESCAPE, 0);
    cr_assert(rs_commands_key(&ev, RS_HOST_WINDOW, &in));
    cr_expect(in.id == RS_CMD_QUIT && in.index == 1, "Esc: the quit that backs out first");
    ev = press(SDLK_PAGEDOWN, KMOD_LSHIFT);
    cr_expect(!rs_commands_key(&ev, RS_HOST_WINDOW, &in), "the window holds modifiers exact");
    /* the presenter: a remote's keys, whatever Shift or Alt are held */
    cr_assert(rs_commands_key(&ev, RS_HOST_PRESENTER, &in));
    cr_expect_eq(in.id, RS_CMD_NEXT);
    ev = press(SDLK_SPACE, 0);
    cr_assert(rs_commands_key(&ev, RS_HOST_PRESENTER, &in));
    cr_expect_eq(in.id, RS_CMD_NEXT, "Space is the presenter's next, the window's run-pause");
    ev = press(SDLK_7, KMOD_LSHIFT);
    cr_assert(rs_commands_key(&ev, RS_HOST_PRESENTER, &in));
    cr_expect(in.id == RS_CMD_CHOOSE && in.index == 6, "7: the seventh lesson of the list");
    ev = press(SDLK_7, KMOD_LCTRL);
    cr_expect(!rs_commands_key(&ev, RS_HOST_PRESENTER, &in));
    ev.type = SDL_KEYUP;
    cr_expect(!rs_commands_key(&ev, RS_HOST_WINDOW, &in), "a release does nothing");
}

/* Every word --actions and lessons took before the window's commands left
 * the core, with its arguments: the words are a contract. */
Test(words, every_word_keeps_its_meaning)
{
    static const struct { const char *word; rs_cmd_id id; rs_action_kind kind; } words[] = {
        {"none", RS_CMD_DEBUGGER, RS_ACT_NONE}, {"step-into", RS_CMD_DEBUGGER, RS_ACT_STEP_INTO},
        {"step-over", RS_CMD_DEBUGGER, RS_ACT_STEP_OVER}, {"step-out", RS_CMD_DEBUGGER, RS_ACT_STEP_OUT},
        {"next-row", RS_CMD_DEBUGGER, RS_ACT_NEXT_ROW}, {"run-to-end", RS_CMD_DEBUGGER, RS_ACT_RUN_TO_END},
        {"back-sub", RS_CMD_DEBUGGER, RS_ACT_BACK_SUB}, {"back-pixel", RS_CMD_DEBUGGER, RS_ACT_BACK_PIXEL},
        {"back-row", RS_CMD_DEBUGGER, RS_ACT_BACK_ROW}, {"back-frame", RS_CMD_DEBUGGER, RS_ACT_BACK_FRAME},
        {"continue", RS_CMD_DEBUGGER, RS_ACT_CONTINUE}, {"pause", RS_CMD_DEBUGGER, RS_ACT_PAUSE},
        {"run-pause", RS_CMD_DEBUGGER, RS_ACT_RUN_PAUSE}, {"speed-up", RS_CMD_DEBUGGER, RS_ACT_SPEED_UP},
        {"speed-down", RS_CMD_DEBUGGER, RS_ACT_SPEED_DOWN},
        {"run-to-pixel:3:4", RS_CMD_DEBUGGER, RS_ACT_RUN_TO_PIXEL}, {"animate", RS_CMD_DEBUGGER, RS_ACT_ANIMATE},
        {"toggle-slip:2", RS_CMD_DEBUGGER, RS_ACT_TOGGLE_SLIP},
        {"toggle-stepping", RS_CMD_DEBUGGER, RS_ACT_TOGGLE_STEPPING},
        {"toggle-formula", RS_CMD_DEBUGGER, RS_ACT_TOGGLE_FORMULA},
        {"break-pixel", RS_CMD_DEBUGGER, RS_ACT_BREAK_PIXEL}, {"break-hit:0", RS_CMD_DEBUGGER, RS_ACT_BREAK_HIT},
        {"break-edge", RS_CMD_DEBUGGER, RS_ACT_BREAK_EDGE},
        {"break-neg-root", RS_CMD_DEBUGGER, RS_ACT_BREAK_NEG_ROOT},
        {"break-nan", RS_CMD_DEBUGGER, RS_ACT_BREAK_NAN}, {"break-clear", RS_CMD_DEBUGGER, RS_ACT_BREAK_CLEAR},
        {"image-zoom:2", RS_CMD_IMAGE_ZOOM, RS_ACT_NONE}, {"image-pan:1:2", RS_CMD_IMAGE_PAN, RS_ACT_NONE},
        {"image-fit", RS_CMD_IMAGE_FIT, RS_ACT_NONE}, {"orbit:0.5:-0.25", RS_CMD_ORBIT, RS_ACT_NONE},
        {"schematic-zoom:2", RS_CMD_SCHEMATIC_ZOOM, RS_ACT_NONE}, {"view-reset", RS_CMD_VIEW_RESET, RS_ACT_NONE},
        {"view-preset", RS_CMD_VIEW_PRESET, RS_ACT_NONE}, {"font-larger", RS_CMD_FONT_LARGER, RS_ACT_NONE},
        {"font-smaller", RS_CMD_FONT_SMALLER, RS_ACT_NONE}, {"font-reset", RS_CMD_FONT_RESET, RS_ACT_NONE},
        {"fullscreen", RS_CMD_FULLSCREEN, RS_ACT_NONE}, {"theme", RS_CMD_THEME, RS_ACT_NONE},
        {"help", RS_CMD_HELP, RS_ACT_NONE}, {"language", RS_CMD_LANGUAGE, RS_ACT_NONE},
        {"maximize", RS_CMD_MAXIMIZE, RS_ACT_NONE}, {"equations-scroll:5", RS_CMD_EQ_SCROLL, RS_ACT_NONE},
        {"equations-expand", RS_CMD_EQ_EXPAND, RS_ACT_NONE}, {"precision", RS_CMD_PRECISION, RS_ACT_NONE},
        {"error-view", RS_CMD_ERROR_VIEW, RS_ACT_NONE}, {"equations-compare", RS_CMD_EQ_COMPARE, RS_ACT_NONE},
        {"show-boxes", RS_CMD_BOXES, RS_ACT_NONE}, {"next-divergence", RS_CMD_NEXT_DIVERGENCE, RS_ACT_NONE},
        {"mark", RS_CMD_MARK, RS_ACT_NONE}, {"export-frame", RS_CMD_EXPORT_FRAME, RS_ACT_NONE},
        {"export-range", RS_CMD_EXPORT_RANGE, RS_ACT_NONE}, {"quit", RS_CMD_QUIT, RS_ACT_NONE},
        {"as-written", RS_CMD_AS_WRITTEN, RS_ACT_NONE},
        {"cost-view", RS_CMD_COST_VIEW, RS_ACT_NONE},
    };
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++) {
        rs_input in;
        rs_error e;
        cr_assert_eq(rs_commands_word(words[i].word, strlen(words[i].word), &in, &e), RS_OK, "%s: %s",
                     words[i].word, e.msg);
        cr_expect_eq(in.id, words[i].id, "%s", words[i].word);
        if (in.id == RS_CMD_DEBUGGER)
            cr_expect_eq(in.act.kind, words[i].kind, "%s", words[i].word);
    }
}

Test(words, arguments)
{
    rs_input in;
    rs_error e;
    cr_assert_eq(rs_commands_word("image-zoom:2:100:50", 19, &in, NULL), RS_OK);
    cr_expect(in.factor == 2 && in.mx == 100 && in.my == 50);
    cr_assert_eq(rs_commands_word("image-zoom:2", 12, &in, NULL), RS_OK);
    cr_expect(in.mx < 0 && in.my < 0, "no point: the panel's centre");
    cr_assert_eq(rs_commands_word("orbit:0.5:-0.25", 15, &in, NULL), RS_OK);
    cr_expect(in.dx == 0.5 && in.dy == -0.25);
    cr_assert_eq(rs_commands_word("view-preset", 11, &in, NULL), RS_OK);
    cr_expect_eq(in.index, -1, "no preset: the next one");
    cr_assert_eq(rs_commands_word("precision:quad", 14, &in, NULL), RS_OK);
    cr_expect_eq(in.index, RS_PREC_QUAD);
    cr_assert_eq(rs_commands_word("equations-scroll:-3", 19, &in, NULL), RS_OK);
    cr_expect_eq(in.dy, -3);
    cr_assert_eq(rs_commands_word("run-to-pixel:3:4", 16, &in, NULL), RS_OK);
    cr_expect(in.act.x == 3 && in.act.y == 4, "a debugger word is the core's");
    cr_expect_eq(rs_commands_word("precision:2", 11, &in, &e), RS_ERR_USAGE, "precisions by name");
    cr_expect_str_eq(e.msg, "action 'precision': bad argument '2'");
    cr_expect_eq(rs_commands_word("maximize:1.5", 12, &in, NULL), RS_ERR_USAGE, "whole panels only");
    cr_expect_eq(rs_commands_word("orbit:nan:0", 11, &in, NULL), RS_ERR_USAGE);
    cr_expect_eq(rs_commands_word("image-zoom:1:2:3:4", 18, &in, &e), RS_ERR_USAGE);
    cr_expect_str_eq(e.msg, "action 'image-zoom': bad argument '4'");
    cr_expect_eq(rs_commands_word("image-pan:1", 11, &in, &e), RS_ERR_USAGE);
    cr_expect_str_eq(e.msg, "action 'image-pan' needs 2 arguments");
    cr_expect_eq(rs_commands_word("help:1", 6, &in, &e), RS_ERR_USAGE);
    cr_expect_eq(rs_commands_word("jump", 4, &in, &e), RS_ERR_USAGE);
    cr_expect_str_eq(e.msg, "unknown action 'jump'");
    /* --actions: a key name (either case), else a word */
    cr_assert_eq(rs_commands_parse_word("shift+f11", 9, &in, NULL), RS_OK);
    cr_expect_eq(in.act.kind, RS_ACT_STEP_OUT);
    cr_expect_eq(rs_commands_parse_word("next", 4, &in, &e), RS_ERR_USAGE, "the presenter's, not the window's");
}

Test(words, the_presenter_has_its_own)
{
    rs_input in;
    cr_assert(rs_commands_presenter_word("NEXT", 4, &in), "either case");
    cr_expect_eq(in.id, RS_CMD_NEXT);
    cr_assert(rs_commands_presenter_word("PgUp", 4, &in));
    cr_expect_eq(in.id, RS_CMD_BACK);
    cr_assert(rs_commands_presenter_word("choose:3", 8, &in));
    cr_expect(in.id == RS_CMD_CHOOSE && in.index == 2, "lessons are numbered from 1");
    cr_expect(!rs_commands_presenter_word("choose:0", 8, &in));
    cr_expect(!rs_commands_presenter_word("fullscreen", 10, &in), "F only, in the presenter");
    cr_expect(!rs_commands_presenter_word("1", 1, &in), "the digits choose by key, not by name");
    cr_expect(!rs_commands_presenter_word("step-into", 9, &in));
}

/* A lesson's action(): the debugger's words, its view's, and the window's
 * it has no use for. */
Test(words, a_lessons_words)
{
    rs_view v;
    rs_view_init(&v);
    rs_action a;
    rs_lesson_word what;
    rs_error e;
    cr_assert_eq(rs_commands_lesson_word("step-into", 9, &v, &a, &what, &e), RS_OK);
    cr_expect(what == RS_WORD_DEBUGGER && a.kind == RS_ACT_STEP_INTO);
    const double pitch = v.pitch;
    cr_assert_eq(rs_commands_lesson_word("orbit:0:0.25", 12, &v, &a, &what, &e), RS_OK);
    cr_expect_eq(what, RS_WORD_VIEW);
    cr_expect_float_eq(v.pitch, pitch + 0.25, 1e-12, "the lesson's view turned");
    cr_assert_eq(rs_commands_lesson_word("help", 4, &v, &a, &what, &e), RS_OK);
    cr_expect(what == RS_WORD_VIEW && v.show_help);
    cr_assert_eq(rs_commands_lesson_word("fullscreen", 10, &v, &a, &what, &e), RS_OK);
    cr_expect_eq(what, RS_WORD_ELSEWHERE);
    cr_expect_eq(rs_commands_lesson_word("jump", 4, &v, &a, &what, &e), RS_ERR_USAGE);
}

/* Each line of the key help has its Portuguese; the export keys are there. */
Test(help, every_line_is_translated)
{
    int n;
    const rs_key_help *help = rs_commands_help(&n);
    for (int i = 0; i < n; i++)
        cr_expect(help[i].what && strcmp(rs_tr_in(RS_LANG_PT, help[i].what), help[i].what),
                  "line %d has a Portuguese translation", i);
    static const char *const keys[] = {"F10", "F11", "Shift+F11", "Shift+F10", "F5", "Space", "PgDn",
                                       "PgUp", "Ctrl+=", "Ctrl+-", "Ctrl+0", "T", "?", "←", "→"};
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
        int found = 0;
        for (int i = 0; i < n && !found; i++) {
            const char *s = help[i].keys;
            /* Keys are separated by two spaces in a row. */
            for (const char *p = s ? strstr(s, keys[k]) : NULL; p && !found; p = strstr(p + 1, keys[k])) {
                size_t len = strlen(keys[k]);
                found = (p == s || p[-1] == ' ') && (p[len] == '\0' || p[len] == ' ');
            }
        }
        cr_expect(found, "key %s is in the help", keys[k]);
    }
}
