/*
 * keys.h — app: SDL events as actions (the keyboard and the mouse).
 *
 * One table binds each key (with its modifiers) to an rs_action, and gives
 * it the name printed in the help and accepted by --actions ("F10",
 * "Shift+F11", "Ctrl+=", "Space", "1"). Key presses and key names go through
 * the same table, so a scripted session presses exactly the keys a user does.
 * The mouse acts by panel: in the picture a click runs to the pixel, a right
 * click toggles its breakpoint, a drag pans and the wheel zooms; in the
 * schematic a drag orbits and the wheel zooms.
 */
#ifndef RS_APP_KEYS_H
#define RS_APP_KEYS_H

#include <SDL.h>
#include <stddef.h>

#include "core/debugger.h"
#include "core/error.h"
#include "draw/view.h"

/* Modifier bits of a binding; left and right keys are the same. */
enum { RS_MOD_SHIFT = 1, RS_MOD_CTRL = 2, RS_MOD_ALT = 4 };

/* One binding of the table. */
typedef struct rs_key {
    const char *name;    /* as printed on the keyboard: "Shift+F11" */
    SDL_Keycode sym;     /* key, without modifiers */
    unsigned mods;       /* RS_MOD_* that must be held (and no others) */
    rs_action_kind kind; /* what it does */
    int index;           /* slip, object, preset or QUIT's "soft" flag */
    double dx, dy;       /* IMAGE_PAN (window units) and ORBIT (radians) */
    double factor;       /* IMAGE_ZOOM, SCHEMATIC_ZOOM */
} rs_key;

extern const rs_key rs_keys[]; /* the bindings, in the help's order */
extern const int rs_nkeys;

/* Maps a key press to its action. Returns 1 and fills *a for a bound key,
 * 0 for any other event (key releases, unbound keys). Repeats count, so a
 * held F10 keeps stepping. */
int rs_keys_map(const SDL_Event *ev, rs_action *a);

/* What the mouse is doing across events: a press becomes a click or a drag. */
typedef struct rs_pointer {
    double x, y;    /* last known position, window units */
    int button;     /* button held, 0 if none */
    int panel;      /* RS_PANEL_* the press began in, −1 if none */
    double x0, y0;  /* where it began */
    int dragged;    /* 1 once it has moved far enough to be a drag */
} rs_pointer;

/* Maps one mouse event to at most one action, for a window of w × h units
 * showing view v; keeps *p up to date. Returns 1 and fills *a if the event
 * makes an action. */
int rs_pointer_map(rs_pointer *p, const SDL_Event *ev, const rs_view *v, double w, double h,
                   rs_action *a);

/* Parses one key name ("Shift+F10", "ctrl+=", "?") into its action. Returns
 * RS_ERR_USAGE if the name is not a bound key. */
rs_status rs_keys_parse(const char *name, size_t len, rs_action *a, rs_error *e);

/* Parses one --actions word: a key name, else an action name with its
 * arguments ("run-to-pixel:3:4", see rs_action_parse). */
rs_status rs_keys_parse_word(const char *word, size_t len, rs_action *a, rs_error *e);

#endif
