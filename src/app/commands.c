/*
 * commands.c — app: the command table, and what reads it: key presses and
 * key names, the words of --actions and of a lesson's action(), and the
 * key help's lines.
 *
 * Stepping follows the debuggers teachers already know (F10 over, F11 into,
 * Shift+F11 out, F5 continue) and doubles on keys every keyboard has (arrows,
 * PgUp/PgDn), since laptops and desktops often take the F-keys for themselves.
 * The presenter's keys are a presenter remote's (PgDn, PgUp, and the keys
 * such a remote sends for its other buttons).
 */
#include "app/commands.h"

#include <SDL.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "app/app_internal.h"
#include "base/i18n.h"
#include "core/precision.h"

#define K(name, sym, mods) {name, sym, mods, -1, 0, 0, 0}
#define KI(name, sym, mods, index) {name, sym, mods, index, 0, 0, 0}
#define KD(name, sym, mods, dx, dy) {name, sym, mods, -1, dx, dy, 0}
#define KF(name, sym, mods, f) {name, sym, mods, -1, 0, 0, f}
#define S RS_MOD_SHIFT
#define C RS_MOD_CTRL
#define A RS_MOD_ALT
#define W RS_HOST_WINDOW
#define WL (RS_HOST_WINDOW | RS_HOST_LESSON)
#define P RS_HOST_PRESENTER
#define PAN 48.0  /* window units per key press */
#define TURN 0.15 /* radians per key press */
#define ZOOM 1.25

/* A debugger action's row; a window command's; a presenter command's. */
#define DBG(kind, run, hk, help, ...) {NULL, RS_CMD_DEBUGGER, kind, NULL, 0, 0, W, run, {__VA_ARGS__}, hk, help}
#define WIN(id, word, min, max, hosts, run, hk, help, ...) \
    {NULL, id, RS_ACT_NONE, word, min, max, hosts, run, {__VA_ARGS__}, hk, help}
#define PRE(id, word, ...) {NULL, id, RS_ACT_NONE, word, 0, 0, P, NULL, {__VA_ARGS__}, NULL, NULL}
#define TOPIC(t) {t, RS_CMD_COUNT, RS_ACT_NONE, NULL, 0, 0, 0, NULL, {{0}}, NULL, NULL}

#define DB rs_app_apply_debugger
#define VW rs_app_apply_view
#define EX rs_app_apply_export

/* Every command, in the key help's order. A row of TOPIC opens a heading of
 * the help; a row whose help_keys is NULL is said by the line above it. To
 * add a key, add it to its command's row (and to the README's table, which
 * tests/app/test_commands.c holds to this one). */
const rs_command rs_commands[] = {
    TOPIC(N_("Stepping")),
    DBG(RS_ACT_STEP_INTO, DB, "F11  .", N_("step into: one sub-step (first the camera's, VV to VV0)"),
        K("F11", SDLK_F11, 0), K(".", SDLK_PERIOD, 0)),
    DBG(RS_ACT_STEP_OVER, DB, "F10  →  PgDn", N_("next pixel (step over)"),
        K("F10", SDLK_F10, 0), K("Right", SDLK_RIGHT, 0), K("PgDn", SDLK_PAGEDOWN, 0)),
    DBG(RS_ACT_STEP_OUT, DB, "Shift+F11", N_("step out: finish the pixel, or the camera"), K("Shift+F11", SDLK_F11, S)),
    DBG(RS_ACT_NEXT_ROW, DB, "↓  End", N_("the same pixel a row down / to the end of the frame"),
        K("Down", SDLK_DOWN, 0)),
    DBG(RS_ACT_RUN_TO_END, DB, NULL, NULL, K("End", SDLK_END, 0)),
    DBG(RS_ACT_BACK_SUB, DB, "Backspace  ,", N_("one sub-step back"),
        K("Backspace", SDLK_BACKSPACE, 0), K(",", SDLK_COMMA, 0)),
    DBG(RS_ACT_BACK_PIXEL, DB, "Shift+F10  ←  PgUp", N_("one pixel back"),
        K("Shift+F10", SDLK_F10, S), K("Left", SDLK_LEFT, 0), K("PgUp", SDLK_PAGEUP, 0)),
    DBG(RS_ACT_BACK_ROW, DB, "↑  Home", N_("the same pixel a row up / to the start: the data"), K("Up", SDLK_UP, 0)),
    DBG(RS_ACT_BACK_FRAME, DB, NULL, NULL, K("Home", SDLK_HOME, 0)),
    TOPIC(N_("Running")),
    DBG(RS_ACT_CONTINUE, DB, "F5", N_("full speed to a breakpoint or the frame's end; any key stops"),
        K("F5", SDLK_F5, 0)),
    DBG(RS_ACT_ANIMATE, DB, N_("A  Space  P"), N_("animate: a slow run / animate or pause / pause"),
        K("A", SDLK_a, 0)),
    DBG(RS_ACT_RUN_PAUSE, DB, NULL, NULL, K("Space", SDLK_SPACE, 0)),
    DBG(RS_ACT_PAUSE, DB, NULL, NULL, K("P", SDLK_p, 0)),
    DBG(RS_ACT_SPEED_UP, DB, "+  -", N_("animation faster / slower"),
        K("+", SDLK_EQUALS, S), K("=", SDLK_EQUALS, 0), K("Keypad+", SDLK_KP_PLUS, 0)),
    DBG(RS_ACT_SPEED_DOWN, DB, NULL, NULL, K("-", SDLK_MINUS, 0), K("Keypad-", SDLK_KP_MINUS, 0)),
    DBG(RS_ACT_RUN_TO_PIXEL, DB, N_("click"), N_("run to the pixel clicked"), {0}),
    TOPIC(N_("The lecture's reading")),
    DBG(RS_ACT_TOGGLE_SLIP, DB, "1  2  3  4",
        N_("the text's slips: row reset, upside down; its readings: square screen, corner rays"),
        KI("1", SDLK_1, 0, 0), KI("2", SDLK_2, 0, 1), KI("3", SDLK_3, 0, 2), KI("4", SDLK_4, 0, 3)),
    DBG(RS_ACT_TOGGLE_STEPPING, DB, "S", N_("stepping: direct / incremental / kahan"), K("S", SDLK_s, 0)),
    WIN(RS_CMD_AS_WRITTEN, "as-written", 0, 0, W, rs_app_apply_as_written, "W",
        N_("the lecture exactly as printed / back"), K("W", SDLK_w, 0)),
    DBG(RS_ACT_TOGGLE_FORMULA, DB, "Q", N_("formulas: stable / naive"), K("Q", SDLK_q, 0)),
    WIN(RS_CMD_PRECISION, "precision", 0, 1, W, rs_app_apply_precision, "Shift+P",
        N_("precision: float / double / long / quad"), K("Shift+P", SDLK_p, S)),
    WIN(RS_CMD_ERROR_VIEW, "error-view", 0, 0, W, VW, "Shift+H",
        N_("the picture / its error against quad, as a heat map"), K("Shift+H", SDLK_h, S)),
    WIN(RS_CMD_COST_VIEW, "cost-view", 0, 0, W, VW, "Shift+K",
        N_("the picture / its cost: ray–object tests per pixel, as a heat map"), K("Shift+K", SDLK_k, S)),
    WIN(RS_CMD_EQ_COMPARE, "equations-compare", 0, 0, W, VW, "C",
        N_("the pixel's numbers in this precision and in quad, side by side"), K("C", SDLK_c, 0)),
    WIN(RS_CMD_NEXT_DIVERGENCE, "next-divergence", 0, 0, W, rs_app_next_divergence, "D",
        N_("raystep check --debug: the next pixel where the student's numbers differ"),
        K("D", SDLK_d, 0)),
    WIN(RS_CMD_NEXT_DIFFERENCE, "next-difference", 0, 0, W, rs_app_next_difference, "G",
        N_("raystep compare: the next pixel where the two columns differ"), K("G", SDLK_g, 0)),
    TOPIC(N_("Breakpoints")),
    DBG(RS_ACT_BREAK_PIXEL, DB, N_("B  right click"), N_("at this pixel"), K("B", SDLK_b, 0)),
    DBG(RS_ACT_BREAK_HIT, DB, "Alt+0…9", N_("when object k is hit"),
        KI("Alt+0", SDLK_0, A, 0), KI("Alt+1", SDLK_1, A, 1), KI("Alt+2", SDLK_2, A, 2),
        KI("Alt+3", SDLK_3, A, 3), KI("Alt+4", SDLK_4, A, 4), KI("Alt+5", SDLK_5, A, 5),
        KI("Alt+6", SDLK_6, A, 6), KI("Alt+7", SDLK_7, A, 7), KI("Alt+8", SDLK_8, A, 8),
        KI("Alt+9", SDLK_9, A, 9)),
    DBG(RS_ACT_BREAK_EDGE, DB, "E  O  N", N_("at an edge / a root s < 0 / a NaN"), K("E", SDLK_e, 0)),
    DBG(RS_ACT_BREAK_NEG_ROOT, DB, NULL, NULL, K("O", SDLK_o, 0)),
    DBG(RS_ACT_BREAK_NAN, DB, NULL, NULL, K("N", SDLK_n, 0)),
    DBG(RS_ACT_BREAK_CLEAR, DB, "Shift+B", N_("clear all"), K("Shift+B", SDLK_b, S)),
    TOPIC(N_("View")),
    WIN(RS_CMD_IMAGE_ZOOM, "image-zoom", 1, 3, W, VW, N_("[  ]  Z  wheel"), N_("zoom the picture / fit it"),
        KF("]", SDLK_RIGHTBRACKET, 0, ZOOM), KF("[", SDLK_LEFTBRACKET, 0, 1 / ZOOM)),
    WIN(RS_CMD_IMAGE_FIT, "image-fit", 0, 0, WL, VW, NULL, NULL, K("Z", SDLK_z, 0)),
    WIN(RS_CMD_IMAGE_PAN, "image-pan", 2, 2, W, VW, N_("Ctrl+arrows  drag"), N_("pan the picture"),
        KD("Ctrl+Left", SDLK_LEFT, C, PAN, 0), KD("Ctrl+Right", SDLK_RIGHT, C, -PAN, 0),
        KD("Ctrl+Up", SDLK_UP, C, 0, PAN), KD("Ctrl+Down", SDLK_DOWN, C, 0, -PAN)),
    WIN(RS_CMD_ORBIT, "orbit", 2, 2, WL, VW, N_("Shift+arrows  drag"), N_("turn the 3D view"),
        KD("Shift+Left", SDLK_LEFT, S, -TURN, 0), KD("Shift+Right", SDLK_RIGHT, S, TURN, 0),
        KD("Shift+Up", SDLK_UP, S, 0, TURN), KD("Shift+Down", SDLK_DOWN, S, 0, -TURN)),
    WIN(RS_CMD_SCHEMATIC_ZOOM, "schematic-zoom", 1, 1, WL, VW, "Shift+[  Shift+]", N_("zoom the 3D view"),
        KF("Shift+]", SDLK_RIGHTBRACKET, S, ZOOM), KF("Shift+[", SDLK_LEFTBRACKET, S, 1 / ZOOM)),
    WIN(RS_CMD_MAXIMIZE, "maximize", 0, 1, W, VW, "M",
        N_("the panel under the pointer over the whole window / back"), K("M", SDLK_m, 0)),
    WIN(RS_CMD_EQ_SCROLL, "equations-scroll", 1, 1, W, VW, N_("wheel  Ctrl+PgDn  Ctrl+PgUp"),
        N_("scroll the equations"), KD("Ctrl+PgDn", SDLK_PAGEDOWN, C, 0, 5),
        KD("Ctrl+PgUp", SDLK_PAGEUP, C, 0, -5)),
    WIN(RS_CMD_EQ_EXPAND, "equations-expand", 0, 0, W, VW, "X", N_("missed objects: one line each / in full"),
        K("X", SDLK_x, 0)),
    WIN(RS_CMD_BOXES, "show-boxes", 0, 0, W, VW, "H",
        N_("the hierarchy's boxes the ray enters (512 spheres or more)"), K("H", SDLK_h, 0)),
    WIN(RS_CMD_TREE, "ray-tree", 0, 0, W, VW, "Y",
        N_("why this colour: the pixel's ray tree and each term's share"), K("Y", SDLK_y, 0)),
    WIN(RS_CMD_TREE_NODE, "tree-node", 1, 1, W, rs_app_tree_node, N_("click"),
        N_("in the ray tree: step to the sub-step that casts it"), {0}),
    WIN(RS_CMD_VIEW_PRESET, "view-preset", 0, 1, WL, VW, "V  R", N_("next preset view / reset"),
        K("V", SDLK_v, 0)),
    WIN(RS_CMD_VIEW_RESET, "view-reset", 0, 0, WL, VW, NULL, NULL, K("R", SDLK_r, 0)),
    WIN(RS_CMD_FONT_LARGER, "font-larger", 0, 0, WL, VW, "Ctrl+=  Ctrl+-  Ctrl+0",
        N_("text larger / smaller / normal"), K("Ctrl+=", SDLK_EQUALS, C), K("Ctrl++", SDLK_EQUALS, C | S),
        K("Ctrl+Keypad+", SDLK_KP_PLUS, C)),
    WIN(RS_CMD_FONT_SMALLER, "font-smaller", 0, 0, WL, VW, NULL, NULL, K("Ctrl+-", SDLK_MINUS, C),
        K("Ctrl+Keypad-", SDLK_KP_MINUS, C)),
    WIN(RS_CMD_FONT_RESET, "font-reset", 0, 0, WL, VW, NULL, NULL, K("Ctrl+0", SDLK_0, C)),
    WIN(RS_CMD_FULLSCREEN, "fullscreen", 0, 0, W, VW, "F  T  L", N_("fullscreen / theme / language"),
        K("F", SDLK_f, 0)),
    WIN(RS_CMD_THEME, "theme", 0, 0, W, VW, NULL, NULL, K("T", SDLK_t, 0)),
    WIN(RS_CMD_LANGUAGE, "language", 0, 0, W, VW, NULL, NULL, K("L", SDLK_l, 0)),
    WIN(RS_CMD_HELP, "help", 0, 0, WL, VW, "?  F1", N_("this help"), K("?", SDLK_SLASH, S),
        K("F1", SDLK_F1, 0)),
    WIN(RS_CMD_QUIT, "quit", 0, 0, W, VW, "Esc  Ctrl+Q",
        N_("close help, fullscreen, a panel; ask, then quit / quit"), KI("Esc", SDLK_ESCAPE, 0, 1),
        KI("Ctrl+Q", SDLK_q, C, 0)),
    TOPIC(N_("Export (into --export-dir)")),
    WIN(RS_CMD_EXPORT_FRAME, "export-frame", 0, 0, W, EX, "Ctrl+S", N_("this frame, as a file"),
        K("Ctrl+S", SDLK_s, C)),
    WIN(RS_CMD_MARK, "mark", 0, 0, W, EX, "Ctrl+M", N_("mark this step"), K("Ctrl+M", SDLK_m, C)),
    WIN(RS_CMD_EXPORT_RANGE, "export-range", 0, 0, W, EX, "Ctrl+Shift+S",
        N_("the steps from the mark to here"), K("Ctrl+Shift+S", SDLK_s, C | S)),
    WIN(RS_CMD_COPY_STATE, "copy-state", 0, 0, W, rs_app_copy_state, "Ctrl+Shift+C",
        N_("this step as a line of text, to the clipboard (raystep open)"), K("Ctrl+Shift+C", SDLK_c, C | S)),
    /* the lesson presenter (presenter.c runs these; docs/lessons.md lists them) */
    PRE(RS_CMD_NEXT, "next", K("PgDn", SDLK_PAGEDOWN, 0), K("Space", SDLK_SPACE, 0),
        K("Right", SDLK_RIGHT, 0)),
    PRE(RS_CMD_BACK, "back", K("PgUp", SDLK_PAGEUP, 0), K("Left", SDLK_LEFT, 0),
        K("Backspace", SDLK_BACKSPACE, 0)),
    PRE(RS_CMD_FIRST, "first", K("Home", SDLK_HOME, 0)),
    PRE(RS_CMD_LAST, "last", K("End", SDLK_END, 0)),
    PRE(RS_CMD_INDEX, "index", K("I", SDLK_i, 0)),
    PRE(RS_CMD_UP, NULL, K("Up", SDLK_UP, 0)),
    PRE(RS_CMD_DOWN, NULL, K("Down", SDLK_DOWN, 0)),
    PRE(RS_CMD_ENTER, NULL, K("Return", SDLK_RETURN, 0)),
    PRE(RS_CMD_CHOOSE, "choose", KI(NULL, SDLK_1, 0, 0), KI(NULL, SDLK_2, 0, 1), KI(NULL, SDLK_3, 0, 2),
        KI(NULL, SDLK_4, 0, 3), KI(NULL, SDLK_5, 0, 4), KI(NULL, SDLK_6, 0, 5), KI(NULL, SDLK_7, 0, 6),
        KI(NULL, SDLK_8, 0, 7), KI(NULL, SDLK_9, 0, 8), KI(NULL, SDLK_0, 0, 9)),
    PRE(RS_CMD_STUDENT, "student", K("S", SDLK_s, 0)),
    PRE(RS_CMD_LANGUAGE, "language", K("L", SDLK_l, 0)),
    PRE(RS_CMD_THEME, "theme", K("T", SDLK_t, 0)),
    PRE(RS_CMD_FULLSCREEN, NULL, K("F", SDLK_f, 0)),
    PRE(RS_CMD_FONT_LARGER, NULL, K("Ctrl+=", SDLK_EQUALS, C)),
    PRE(RS_CMD_FONT_SMALLER, NULL, K("Ctrl+-", SDLK_MINUS, C)),
    PRE(RS_CMD_FONT_RESET, NULL, K("Ctrl+0", SDLK_0, C)),
    PRE(RS_CMD_ESCAPE, NULL, K("Esc", SDLK_ESCAPE, 0)),
    PRE(RS_CMD_QUIT, "quit", K("Ctrl+Q", SDLK_q, C)),
};
const int rs_ncommands = (int)(sizeof rs_commands / sizeof rs_commands[0]);

rs_input rs_input_of(rs_action act)
{
    rs_input in = {.id = RS_CMD_DEBUGGER, .act = act, .index = -1, .mx = -1, .my = -1};
    return in;
}

const char *rs_command_word(const rs_command *c)
{
    return c->id == RS_CMD_DEBUGGER ? rs_action_name(c->act) : c->word;
}

/* What key k of row c asks. */
static rs_input from_key(const rs_command *c, const rs_key *k)
{
    rs_input in = {.id = c->id, .index = k->index, .dx = k->dx, .dy = k->dy, .factor = k->factor,
                   .mx = -1, .my = -1};
    in.act = (rs_action){.kind = c->act, .x = -1, .y = -1, .index = k->index};
    return in;
}

int rs_commands_key(const union SDL_Event *ev, unsigned host, rs_input *in)
{
    if (ev->type != SDL_KEYDOWN)
        return 0;
    const Uint16 m = ev->key.keysym.mod;
    unsigned mods = ((m & KMOD_SHIFT) ? S : 0) | ((m & KMOD_CTRL) ? C : 0) | ((m & KMOD_ALT) ? A : 0);
    const unsigned look = host == RS_HOST_PRESENTER ? C : S | C | A; /* a remote's Shift means nothing */
    mods &= look;
    for (int i = 0; i < rs_ncommands; i++) {
        const rs_command *c = &rs_commands[i];
        if (!(c->hosts & host))
            continue;
        for (const rs_key *k = c->keys; k < c->keys + RS_COMMAND_KEYS && k->sym; k++)
            if (k->sym == ev->key.keysym.sym && (k->mods & look) == mods) {
                *in = from_key(c, k);
                return 1;
            }
    }
    return 0;
}

rs_status rs_commands_key_name(const char *name, size_t len, unsigned host, rs_input *in,
                               rs_error *e)
{
    for (int i = 0; i < rs_ncommands; i++) {
        const rs_command *c = &rs_commands[i];
        if (c->hosts & host)
            for (const rs_key *k = c->keys; k < c->keys + RS_COMMAND_KEYS && k->sym; k++)
                if (k->name && strlen(k->name) == len && strncasecmp(k->name, name, len) == 0) {
                    *in = from_key(c, k);
                    return RS_OK;
                }
    }
    return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "'%.*s' is not a key of the window",
                        (int)(len > 40 ? 40 : len), name);
}

/* Stores argument number i (from 0) of window command c's word in *in. */
static int set_arg(const rs_command *c, rs_input *in, int i, const char *text)
{
    if (c->id == RS_CMD_PRECISION) /* by name: precision:quad */
        return (in->index = rs_precision_lookup(text)) >= 0;
    char *end;
    const double v = strtod(text, &end);
    if (end == text || *end != '\0' || !isfinite(v))
        return 0; /* "orbit:nan:0" would turn the view into nothing */
    switch (c->id) {
    case RS_CMD_MAXIMIZE:
    case RS_CMD_VIEW_PRESET:
    case RS_CMD_TREE_NODE:
        if (v != floor(v) || fabs(v) > INT_MAX - 1)
            return 0; /* a whole number that an int holds */
        in->index = (int)v;
        break;
    case RS_CMD_EQ_SCROLL: in->dy = v; break;
    case RS_CMD_IMAGE_ZOOM: *(i == 0 ? &in->factor : i == 1 ? &in->mx : &in->my) = v; break;
    case RS_CMD_SCHEMATIC_ZOOM: in->factor = v; break;
    default: *(i == 0 ? &in->dx : &in->dy) = v; break; /* IMAGE_PAN, ORBIT */
    }
    return 1;
}

rs_status rs_commands_word(const char *word, size_t len, rs_input *in, rs_error *e)
{
    char buf[128];
    if (len >= sizeof buf)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "action '%.40s...' is too long", word);
    memcpy(buf, word, len);
    buf[len] = '\0';
    char *args = strchr(buf, ':');
    if (args)
        *args++ = '\0';
    const rs_command *c = NULL;
    for (int i = 0; i < rs_ncommands && !c; i++)
        if ((rs_commands[i].hosts & RS_HOST_WINDOW) && rs_commands[i].id != RS_CMD_DEBUGGER &&
            rs_commands[i].word && strcmp(rs_commands[i].word, buf) == 0)
            c = &rs_commands[i];
    if (!c) { /* the debugger's words, and what is not a word, are the core's to say */
        rs_action act;
        const rs_status st = rs_action_parse(word, len, &act, e);
        if (st == RS_OK)
            *in = rs_input_of(act);
        return st;
    }
    rs_input r = {.id = c->id, .act = {.kind = RS_ACT_NONE, .x = -1, .y = -1, .index = -1},
                  .index = -1, .mx = -1, .my = -1}; /* image-zoom with no point: the panel's centre */
    int n = 0;
    for (char *p = args; p; n++) {
        char *next = strchr(p, ':');
        if (next)
            *next++ = '\0';
        if (n >= c->max || !set_arg(c, &r, n, p))
            return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "action '%s': bad argument '%s'", c->word, p);
        p = next;
    }
    if (n < c->min)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "action '%s' needs %d argument%s", c->word,
                            c->max, c->max == 1 ? "" : "s");
    *in = r;
    return RS_OK;
}

rs_status rs_commands_parse_word(const char *word, size_t len, rs_input *in, rs_error *e)
{
    if (rs_commands_key_name(word, len, RS_HOST_WINDOW, in, NULL) == RS_OK)
        return RS_OK;
    if (rs_commands_word(word, len, in, NULL) == RS_OK)
        return RS_OK;
    return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0,
                        "'%.*s' is neither a key (F10, Shift+F11, Space...) nor an action "
                        "(step-into, run-to-pixel:X:Y...)",
                        (int)(len > 40 ? 40 : len), word);
}

int rs_commands_presenter_word(const char *w, size_t len, rs_input *in)
{
    if (len > 7 && strncmp(w, "choose:", 7) == 0) {
        *in = (rs_input){.id = RS_CMD_CHOOSE, .index = atoi(w + 7) - 1, .mx = -1, .my = -1};
        return in->index >= 0;
    }
    if (rs_commands_key_name(w, len, RS_HOST_PRESENTER, in, NULL) == RS_OK)
        return 1;
    for (int i = 0; i < rs_ncommands; i++) {
        const rs_command *c = &rs_commands[i];
        if ((c->hosts & RS_HOST_PRESENTER) && c->word && c->id != RS_CMD_CHOOSE &&
            strlen(c->word) == len && strncasecmp(c->word, w, len) == 0) {
            *in = (rs_input){.id = c->id, .index = -1, .mx = -1, .my = -1};
            return 1;
        }
    }
    return 0;
}

/* A lesson's view, changed as a lesson's action() changes it: no window,
 * so no panel to zoom about, and the lesson's own view{} ranges. */
static void lesson_view(rs_view *v, const rs_input *in)
{
    switch (in->id) {
    case RS_CMD_VIEW_PRESET:
        rs_view_preset(v, in->index >= 0 ? in->index : ((int)v->preset + 1) % RS_PRESET_COUNT);
        break;
    case RS_CMD_VIEW_RESET: rs_view_preset(v, RS_PRESET_BEHIND); v->zoom = 1; v->pan_x = v->pan_y = -1; break;
    case RS_CMD_IMAGE_FIT: v->zoom = 1; v->pan_x = v->pan_y = -1; break;
    case RS_CMD_ORBIT:
        v->yaw += in->dx;
        v->pitch = fmax(-RS_DRAW_PI / 2, fmin(RS_DRAW_PI / 2, v->pitch + in->dy));
        break;
    case RS_CMD_SCHEMATIC_ZOOM: if (in->factor > 0) v->distance *= in->factor; break; /* as the window */
    case RS_CMD_FONT_LARGER: rs_view_font_step(v, 1); break;
    case RS_CMD_FONT_SMALLER: rs_view_font_step(v, -1); break;
    case RS_CMD_FONT_RESET: rs_view_font_step(v, 0); break;
    default: v->show_help = !v->show_help; break; /* RS_CMD_HELP */
    }
    rs_view_clamp(v); /* "schematic-zoom:1e308" zooms as far as the window's keys do */
}

rs_status rs_commands_lesson_word(const char *word, size_t len, rs_view *v, rs_action *a,
                                  rs_lesson_word *what, rs_error *e)
{
    rs_input in;
    const rs_status st = rs_commands_word(word, len, &in, e);
    if (st != RS_OK)
        return st;
    *what = RS_WORD_ELSEWHERE;
    if (in.id == RS_CMD_DEBUGGER) {
        *a = in.act;
        *what = RS_WORD_DEBUGGER;
        return RS_OK;
    }
    for (int i = 0; i < rs_ncommands; i++)
        if (rs_commands[i].id == in.id && (rs_commands[i].hosts & RS_HOST_LESSON)) {
            lesson_view(v, &in);
            *what = RS_WORD_VIEW;
        }
    return RS_OK;
}

const rs_key_help *rs_commands_help(int *n)
{
    static rs_key_help lines[sizeof rs_commands / sizeof rs_commands[0]];
    static int count;
    if (!count)
        for (int i = 0; i < rs_ncommands; i++) {
            const rs_command *c = &rs_commands[i];
            if (c->topic)
                lines[count++] = (rs_key_help){NULL, c->topic};
            else if (c->help_keys)
                lines[count++] = (rs_key_help){c->help_keys, c->help};
        }
    *n = count;
    return lines;
}
