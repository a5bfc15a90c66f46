/*
 * keys.c — app: the key bindings, from SDL key presses and from key names,
 * and the mouse's clicks, drags and wheel turns.
 *
 * Stepping follows the debuggers teachers already know (F10 over, F11 into,
 * Shift+F11 out, F5 continue) and doubles on keys every keyboard has (arrows,
 * PgUp/PgDn), since laptops and desktops often take the F-keys for themselves.
 */
#include "app/keys.h"

#include <math.h>
#include <strings.h>

#define K(name, sym, mods, kind) {name, sym, mods, kind, -1, 0, 0, 0}
#define KI(name, sym, mods, kind, index) {name, sym, mods, kind, index, 0, 0, 0}
#define KD(name, sym, mods, kind, dx, dy) {name, sym, mods, kind, -1, dx, dy, 0}
#define KF(name, sym, mods, kind, f) {name, sym, mods, kind, -1, 0, 0, f}
#define S RS_MOD_SHIFT
#define C RS_MOD_CTRL
#define A RS_MOD_ALT
#define PAN 48.0   /* window units per key press */
#define TURN 0.15  /* radians per key press */
#define ZOOM 1.25
#define DRAG_START 4.0      /* window units the pointer moves before a press is a drag */
#define ORBIT_PER_UNIT 0.01 /* radians of orbit per window unit dragged */

const rs_key rs_keys[] = {
    /* stepping */
    K("F11", SDLK_F11, 0, RS_ACT_STEP_INTO),
    K(".", SDLK_PERIOD, 0, RS_ACT_STEP_INTO),
    K("F10", SDLK_F10, 0, RS_ACT_STEP_OVER),
    K("Right", SDLK_RIGHT, 0, RS_ACT_STEP_OVER),
    K("PgDn", SDLK_PAGEDOWN, 0, RS_ACT_STEP_OVER),
    K("Shift+F11", SDLK_F11, S, RS_ACT_STEP_OUT),
    K("Down", SDLK_DOWN, 0, RS_ACT_NEXT_ROW),
    K("End", SDLK_END, 0, RS_ACT_RUN_TO_END),
    K("Backspace", SDLK_BACKSPACE, 0, RS_ACT_BACK_SUB),
    K(",", SDLK_COMMA, 0, RS_ACT_BACK_SUB),
    K("Shift+F10", SDLK_F10, S, RS_ACT_BACK_PIXEL),
    K("Left", SDLK_LEFT, 0, RS_ACT_BACK_PIXEL),
    K("PgUp", SDLK_PAGEUP, 0, RS_ACT_BACK_PIXEL),
    K("Up", SDLK_UP, 0, RS_ACT_BACK_ROW),
    K("Home", SDLK_HOME, 0, RS_ACT_BACK_FRAME),
    /* running */
    K("F5", SDLK_F5, 0, RS_ACT_CONTINUE),
    K("Space", SDLK_SPACE, 0, RS_ACT_RUN_PAUSE),
    K("A", SDLK_a, 0, RS_ACT_ANIMATE),
    K("P", SDLK_p, 0, RS_ACT_PAUSE),
    K("+", SDLK_EQUALS, S, RS_ACT_SPEED_UP),
    K("=", SDLK_EQUALS, 0, RS_ACT_SPEED_UP),
    K("Keypad+", SDLK_KP_PLUS, 0, RS_ACT_SPEED_UP),
    K("-", SDLK_MINUS, 0, RS_ACT_SPEED_DOWN),
    K("Keypad-", SDLK_KP_MINUS, 0, RS_ACT_SPEED_DOWN),
    /* the reading */
    KI("1", SDLK_1, 0, RS_ACT_TOGGLE_SLIP, 0),
    KI("2", SDLK_2, 0, RS_ACT_TOGGLE_SLIP, 1),
    KI("3", SDLK_3, 0, RS_ACT_TOGGLE_SLIP, 2),
    KI("4", SDLK_4, 0, RS_ACT_TOGGLE_SLIP, 3),
    K("S", SDLK_s, 0, RS_ACT_TOGGLE_STEPPING),
    K("Q", SDLK_q, 0, RS_ACT_TOGGLE_FORMULA),
    K("Shift+P", SDLK_p, S, RS_ACT_PRECISION),
    K("Shift+H", SDLK_h, S, RS_ACT_ERROR_VIEW),
    K("C", SDLK_c, 0, RS_ACT_EQ_COMPARE),
    K("D", SDLK_d, 0, RS_ACT_NEXT_DIVERGENCE),
    /* breakpoints */
    K("B", SDLK_b, 0, RS_ACT_BREAK_PIXEL),
    K("Shift+B", SDLK_b, S, RS_ACT_BREAK_CLEAR),
    K("E", SDLK_e, 0, RS_ACT_BREAK_EDGE),
    K("O", SDLK_o, 0, RS_ACT_BREAK_NEG_ROOT),
    K("N", SDLK_n, 0, RS_ACT_BREAK_NAN),
    KI("Alt+0", SDLK_0, A, RS_ACT_BREAK_HIT, 0),
    KI("Alt+1", SDLK_1, A, RS_ACT_BREAK_HIT, 1),
    KI("Alt+2", SDLK_2, A, RS_ACT_BREAK_HIT, 2),
    KI("Alt+3", SDLK_3, A, RS_ACT_BREAK_HIT, 3),
    KI("Alt+4", SDLK_4, A, RS_ACT_BREAK_HIT, 4),
    KI("Alt+5", SDLK_5, A, RS_ACT_BREAK_HIT, 5),
    KI("Alt+6", SDLK_6, A, RS_ACT_BREAK_HIT, 6),
    KI("Alt+7", SDLK_7, A, RS_ACT_BREAK_HIT, 7),
    KI("Alt+8", SDLK_8, A, RS_ACT_BREAK_HIT, 8),
    KI("Alt+9", SDLK_9, A, RS_ACT_BREAK_HIT, 9),
    /* the picture */
    KF("]", SDLK_RIGHTBRACKET, 0, RS_ACT_IMAGE_ZOOM, ZOOM),
    KF("[", SDLK_LEFTBRACKET, 0, RS_ACT_IMAGE_ZOOM, 1 / ZOOM),
    KD("Ctrl+Left", SDLK_LEFT, C, RS_ACT_IMAGE_PAN, PAN, 0),
    KD("Ctrl+Right", SDLK_RIGHT, C, RS_ACT_IMAGE_PAN, -PAN, 0),
    KD("Ctrl+Up", SDLK_UP, C, RS_ACT_IMAGE_PAN, 0, PAN),
    KD("Ctrl+Down", SDLK_DOWN, C, RS_ACT_IMAGE_PAN, 0, -PAN),
    K("Z", SDLK_z, 0, RS_ACT_IMAGE_FIT),
    /* the schematic */
    KD("Shift+Left", SDLK_LEFT, S, RS_ACT_ORBIT, -TURN, 0),
    KD("Shift+Right", SDLK_RIGHT, S, RS_ACT_ORBIT, TURN, 0),
    KD("Shift+Up", SDLK_UP, S, RS_ACT_ORBIT, 0, TURN),
    KD("Shift+Down", SDLK_DOWN, S, RS_ACT_ORBIT, 0, -TURN),
    KF("Shift+]", SDLK_RIGHTBRACKET, S, RS_ACT_SCHEMATIC_ZOOM, ZOOM),
    KF("Shift+[", SDLK_LEFTBRACKET, S, RS_ACT_SCHEMATIC_ZOOM, 1 / ZOOM),
    K("V", SDLK_v, 0, RS_ACT_VIEW_PRESET),
    K("R", SDLK_r, 0, RS_ACT_VIEW_RESET),
    /* the window */
    K("Ctrl+=", SDLK_EQUALS, C, RS_ACT_FONT_LARGER),
    K("Ctrl++", SDLK_EQUALS, C | S, RS_ACT_FONT_LARGER),
    K("Ctrl+Keypad+", SDLK_KP_PLUS, C, RS_ACT_FONT_LARGER),
    K("Ctrl+-", SDLK_MINUS, C, RS_ACT_FONT_SMALLER),
    K("Ctrl+Keypad-", SDLK_KP_MINUS, C, RS_ACT_FONT_SMALLER),
    K("Ctrl+0", SDLK_0, C, RS_ACT_FONT_RESET),
    KD("Ctrl+PgDn", SDLK_PAGEDOWN, C, RS_ACT_EQ_SCROLL, 0, 5),
    KD("Ctrl+PgUp", SDLK_PAGEUP, C, RS_ACT_EQ_SCROLL, 0, -5),
    K("X", SDLK_x, 0, RS_ACT_EQ_EXPAND),
    K("H", SDLK_h, 0, RS_ACT_BOXES),
    K("M", SDLK_m, 0, RS_ACT_MAXIMIZE),
    K("F", SDLK_f, 0, RS_ACT_FULLSCREEN),
    K("T", SDLK_t, 0, RS_ACT_THEME),
    K("L", SDLK_l, 0, RS_ACT_LANGUAGE),
    /* export */
    K("Ctrl+S", SDLK_s, C, RS_ACT_EXPORT_FRAME),
    K("Ctrl+Shift+S", SDLK_s, C | S, RS_ACT_EXPORT_RANGE),
    K("Ctrl+M", SDLK_m, C, RS_ACT_MARK),
    K("?", SDLK_SLASH, S, RS_ACT_HELP),
    K("F1", SDLK_F1, 0, RS_ACT_HELP),
    KI("Esc", SDLK_ESCAPE, 0, RS_ACT_QUIT, 1),
    KI("Ctrl+Q", SDLK_q, C, RS_ACT_QUIT, 0),
};
const int rs_nkeys = (int)(sizeof rs_keys / sizeof rs_keys[0]);

static rs_action from_key(const rs_key *k)
{
    rs_action a = {.kind = k->kind, .x = -1, .y = -1, .index = k->index, .dx = k->dx,
                   .dy = k->dy, .factor = k->factor, .mx = -1, .my = -1};
    return a;
}

int rs_keys_map(const SDL_Event *ev, rs_action *a)
{
    if (ev->type != SDL_KEYDOWN)
        return 0;
    const Uint16 m = ev->key.keysym.mod;
    const unsigned mods = ((m & KMOD_SHIFT) ? S : 0) | ((m & KMOD_CTRL) ? C : 0) |
                          ((m & KMOD_ALT) ? A : 0);
    for (int i = 0; i < rs_nkeys; i++)
        if (rs_keys[i].sym == ev->key.keysym.sym && rs_keys[i].mods == mods) {
            *a = from_key(&rs_keys[i]);
            return 1;
        }
    return 0;
}

/* A press and release in the same place of the picture: the left button runs
 * to the pixel under it, the right one toggles its breakpoint. */
static int click(const rs_pointer *p, int button, const rs_view *v, double w, double h,
                 rs_action *a)
{
    int x, y;
    if (p->dragged || p->panel != RS_PANEL_IMAGE ||
        (button != SDL_BUTTON_LEFT && button != SDL_BUTTON_RIGHT) ||
        !rs_pick_pixel(v, rs_layout_view_panel(v, w, h, RS_PANEL_IMAGE), p->x, p->y, &x, &y))
        return 0;
    rs_action c = {.kind = button == SDL_BUTTON_LEFT ? RS_ACT_RUN_TO_PIXEL : RS_ACT_BREAK_PIXEL,
                   .x = x, .y = y, .index = -1, .mx = -1, .my = -1};
    *a = c;
    return 1;
}

/* A left drag, by (dx, dy) since the last motion: pans the picture or orbits
 * the schematic, whichever it began in. */
static int drag(rs_pointer *p, double dx, double dy, rs_action *a)
{
    if (p->button != SDL_BUTTON_LEFT)
        return 0;
    if (!p->dragged && hypot(p->x - p->x0, p->y - p->y0) < DRAG_START)
        return 0;
    p->dragged = 1;
    rs_action d = {.kind = RS_ACT_NONE, .x = -1, .y = -1, .index = -1, .mx = -1, .my = -1};
    if (p->panel == RS_PANEL_IMAGE) {
        d.kind = RS_ACT_IMAGE_PAN;
        d.dx = dx;
        d.dy = dy;
    } else if (p->panel == RS_PANEL_SCHEMATIC) {
        d.kind = RS_ACT_ORBIT;
        d.dx = dx * ORBIT_PER_UNIT; /* grab and turn: what is near follows the pointer */
        d.dy = dy * ORBIT_PER_UNIT;
    } else {
        return 0;
    }
    *a = d;
    return 1;
}

/* The wheel zooms the picture or the schematic under the pointer, ZOOM per
 * notch, and scrolls the equations three lines per notch (away: down). */
static int wheel(const rs_pointer *p, int notches, const rs_view *v, double w, double h,
                 rs_action *a)
{
    rs_action z = {.kind = RS_ACT_NONE, .x = -1, .y = -1, .index = -1,
                   .factor = pow(ZOOM, notches), .mx = p->x, .my = p->y};
    switch (rs_layout_view_hit(v, w, h, p->x, p->y)) {
    case RS_PANEL_IMAGE: z.kind = RS_ACT_IMAGE_ZOOM; break;
    case RS_PANEL_SCHEMATIC: z.kind = RS_ACT_SCHEMATIC_ZOOM; break;
    case RS_PANEL_EQUATIONS:
        z.kind = RS_ACT_EQ_SCROLL;
        z.dy = -3.0 * notches;
        break;
    default: return 0;
    }
    *a = z;
    return notches != 0;
}

int rs_pointer_map(rs_pointer *p, const SDL_Event *ev, const rs_view *v, double w, double h,
                   rs_action *a)
{
    switch (ev->type) {
    case SDL_MOUSEBUTTONDOWN:
        p->x = p->x0 = ev->button.x;
        p->y = p->y0 = ev->button.y;
        p->button = ev->button.button;
        p->panel = rs_layout_view_hit(v, w, h, p->x, p->y);
        p->dragged = 0;
        return 0;
    case SDL_MOUSEBUTTONUP: {
        p->x = ev->button.x;
        p->y = ev->button.y;
        int made = p->button == ev->button.button && click(p, ev->button.button, v, w, h, a);
        p->button = 0;
        p->dragged = 0;
        return made;
    }
    case SDL_MOUSEMOTION:
        p->x = ev->motion.x;
        p->y = ev->motion.y;
        return drag(p, ev->motion.xrel, ev->motion.yrel, a);
    case SDL_MOUSEWHEEL:
        return wheel(p, ev->wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -ev->wheel.y : ev->wheel.y,
                     v, w, h, a);
    default:
        return 0;
    }
}

rs_status rs_keys_parse(const char *name, size_t len, rs_action *a, rs_error *e)
{
    for (int i = 0; i < rs_nkeys; i++)
        if (strlen(rs_keys[i].name) == len && strncasecmp(rs_keys[i].name, name, len) == 0) {
            *a = from_key(&rs_keys[i]);
            return RS_OK;
        }
    return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "'%.*s' is not a key of the window",
                        (int)(len > 40 ? 40 : len), name);
}

rs_status rs_keys_parse_word(const char *word, size_t len, rs_action *a, rs_error *e)
{
    if (rs_keys_parse(word, len, a, NULL) == RS_OK)
        return RS_OK;
    if (rs_action_parse(word, len, a, NULL) == RS_OK)
        return RS_OK;
    return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0,
                        "'%.*s' is neither a key (F10, Shift+F11, Space...) nor an action "
                        "(step-into, run-to-pixel:X:Y...)",
                        (int)(len > 40 ? 40 : len), word);
}
