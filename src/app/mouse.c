/*
 * mouse.c — app: the mouse's clicks, drags and wheel turns, as commands.
 */
#include "app/mouse.h"

#include <math.h>

#define ZOOM 1.25           /* zoom per wheel notch, as per key press */
#define DRAG_START 4.0      /* window units the pointer moves before a press is a drag */
#define ORBIT_PER_UNIT 0.01 /* radians of orbit per window unit dragged */

/* A press and release in the same place of the picture: the left button runs
 * to the pixel under it, the right one toggles its breakpoint; in the ray
 * tree (Y), the left button steps to the sub-step of the ray under it. */
static int click(const rs_pointer *p, int button, const rs_view *v, double w, double h,
                 rs_input *in)
{
    int x, y;
    if (!p->dragged && button == SDL_BUTTON_LEFT && v->show_tree && p->panel == RS_PANEL_EQUATIONS) {
        /* a ray of the tree: to the sub-step that casts it */
        const int node = rs_tree_pick(rs_layout_view_panel(v, w, h, RS_PANEL_EQUATIONS), v, p->x, p->y);
        if (node < 0)
            return 0;
        *in = rs_input_of((rs_action){.kind = RS_ACT_NONE, .x = -1, .y = -1, .index = -1});
        in->id = RS_CMD_TREE_NODE;
        in->index = node;
        return 1;
    }
    if (p->dragged || p->panel != RS_PANEL_IMAGE ||
        (button != SDL_BUTTON_LEFT && button != SDL_BUTTON_RIGHT) ||
        !rs_pick_pixel(v, rs_layout_view_panel(v, w, h, RS_PANEL_IMAGE), p->x, p->y, &x, &y))
        return 0;
    rs_action c = {.kind = button == SDL_BUTTON_LEFT ? RS_ACT_RUN_TO_PIXEL : RS_ACT_BREAK_PIXEL,
                   .x = x, .y = y, .index = -1};
    *in = rs_input_of(c);
    return 1;
}

/* A left drag, by (dx, dy) since the last motion: pans the picture or orbits
 * the schematic, whichever it began in. */
static int drag(rs_pointer *p, double dx, double dy, rs_input *in)
{
    if (p->button != SDL_BUTTON_LEFT)
        return 0;
    if (!p->dragged && hypot(p->x - p->x0, p->y - p->y0) < DRAG_START)
        return 0;
    p->dragged = 1;
    rs_input d = rs_input_of((rs_action){.kind = RS_ACT_NONE, .x = -1, .y = -1, .index = -1});
    if (p->panel == RS_PANEL_IMAGE) {
        d.id = RS_CMD_IMAGE_PAN;
        d.dx = dx;
        d.dy = dy;
    } else if (p->panel == RS_PANEL_SCHEMATIC) {
        d.id = RS_CMD_ORBIT;
        d.dx = dx * ORBIT_PER_UNIT; /* grab and turn: what is near follows the pointer */
        d.dy = dy * ORBIT_PER_UNIT;
    } else {
        return 0;
    }
    *in = d;
    return 1;
}

/* The wheel zooms the picture or the schematic under the pointer, ZOOM per
 * notch, and scrolls the equations three lines per notch (away: down). */
static int wheel(const rs_pointer *p, int notches, const rs_view *v, double w, double h,
                 rs_input *in)
{
    rs_input z = rs_input_of((rs_action){.kind = RS_ACT_NONE, .x = -1, .y = -1, .index = -1});
    z.factor = pow(ZOOM, notches);
    z.mx = p->x;
    z.my = p->y;
    switch (rs_layout_view_hit(v, w, h, p->x, p->y)) {
    case RS_PANEL_IMAGE: z.id = RS_CMD_IMAGE_ZOOM; break;
    case RS_PANEL_SCHEMATIC: z.id = RS_CMD_SCHEMATIC_ZOOM; break;
    case RS_PANEL_EQUATIONS:
        z.id = RS_CMD_EQ_SCROLL;
        z.dy = -3.0 * notches;
        break;
    default: return 0;
    }
    *in = z;
    return notches != 0;
}

int rs_pointer_map(rs_pointer *p, const SDL_Event *ev, const rs_view *v, double w, double h,
                   rs_input *in)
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
        int made = p->button == ev->button.button && click(p, ev->button.button, v, w, h, in);
        p->button = 0;
        p->dragged = 0;
        return made;
    }
    case SDL_MOUSEMOTION:
        p->x = ev->motion.x;
        p->y = ev->motion.y;
        return drag(p, ev->motion.xrel, ev->motion.yrel, in);
    case SDL_MOUSEWHEEL:
        return wheel(p, ev->wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -ev->wheel.y : ev->wheel.y,
                     v, w, h, in);
    default:
        return 0;
    }
}
