/*
 * mouse.h — app: the mouse's events as commands (the keys are rows of the
 * command table, commands.h).
 *
 * The mouse acts by panel: in the picture a click runs to the pixel, a right
 * click toggles its breakpoint, a drag pans and the wheel zooms; in the
 * schematic a drag orbits and the wheel zooms; over the equations the wheel
 * scrolls.
 */
#ifndef RS_APP_MOUSE_H
#define RS_APP_MOUSE_H

#include <SDL.h>

#include "app/commands.h"
#include "draw/view.h"

/* What the mouse is doing across events: a press becomes a click or a drag. */
typedef struct rs_pointer {
    double x, y;    /* last known position, window units */
    int button;     /* button held, 0 if none */
    int panel;      /* RS_PANEL_* the press began in, −1 if none */
    double x0, y0;  /* where it began */
    int dragged;    /* 1 once it has moved far enough to be a drag */
} rs_pointer;

/* Maps one mouse event to at most one command, for a window of w × h units
 * showing view v; keeps *p up to date. Returns 1 and fills *in if the event
 * makes a command. */
int rs_pointer_map(rs_pointer *p, const SDL_Event *ev, const rs_view *v, double w, double h,
                   rs_input *in);

#endif
