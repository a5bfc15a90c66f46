/*
 * app_view.c — app: the actions that change only what is shown: the
 * picture's zoom and pan, the schematic's orbit, zoom and preset views, the
 * font size, fullscreen, theme, help, a maximised panel, the equations'
 * scrolling, the error views, the language, and Esc backing out.
 */
#include <math.h>

#include "app/app_internal.h"
#include "draw/layout.h"

/* Panel `panel`'s rectangle in the window as it is now. */
static rs_rect panel_of(rs_app *a, int panel)
{
    int lw, lh;
    double scale;
    rs_window_size(&a->win, &lw, &lh, &scale);
    return rs_layout_view_panel(&a->view, lw, lh, panel);
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

/* Applies a command that only changes what is shown. */
rs_status rs_app_apply_view(rs_app *a, const rs_input *in)
{
    rs_view *v = &a->view;
    const rs_core_state *st = rs_app_state(a);
    rs_rect img = panel_of(a, RS_PANEL_IMAGE);
    switch (in->id) {
    case RS_CMD_IMAGE_ZOOM: {
        double mx = in->mx >= 0 ? in->mx : img.x + img.w / 2;
        double my = in->my >= 0 ? in->my : img.y + img.h / 2;
        if (in->factor > 0)
            rs_view_zoom_at(v, img, mx, my, in->factor);
        break;
    }
    case RS_CMD_IMAGE_PAN: {
        rs_rect pic;
        double cell;
        if (!rs_image_place(v, img, &pic, &cell) || cell <= 0)
            break;
        if (v->pan_x < 0 || v->pan_y < 0) {
            v->pan_x = st->Tx / 2.0;
            v->pan_y = st->Ty / 2.0;
        }
        v->pan_x = clamp(v->pan_x - in->dx / cell, 0, st->Tx);
        v->pan_y = clamp(v->pan_y - in->dy / cell, 0, st->Ty);
        break;
    }
    case RS_CMD_IMAGE_FIT:
        v->zoom = 1;
        v->pan_x = v->pan_y = -1;
        break;
    case RS_CMD_ORBIT:
        v->yaw = fmod(v->yaw + in->dx, 2 * RS_DRAW_PI);
        v->pitch = clamp(v->pitch + in->dy, -(RS_DRAW_PI / 2 - 0.01), RS_DRAW_PI / 2 - 0.01);
        break;
    case RS_CMD_SCHEMATIC_ZOOM:
        if (in->factor > 0)
            v->distance = clamp(v->distance * in->factor, RS_DISTANCE_MIN, RS_DISTANCE_MAX);
        break;
    case RS_CMD_VIEW_RESET:
        rs_view_preset(v, RS_PRESET_BEHIND);
        v->zoom = 1;
        v->pan_x = v->pan_y = -1;
        break;
    case RS_CMD_VIEW_PRESET:
        rs_view_preset(v, in->index >= 0 ? in->index : ((int)v->preset + 1) % RS_PRESET_COUNT);
        break;
    case RS_CMD_FONT_LARGER: rs_view_font_step(v, +1); break;
    case RS_CMD_FONT_SMALLER: rs_view_font_step(v, -1); break;
    case RS_CMD_FONT_RESET: rs_view_font_step(v, 0); break;
    case RS_CMD_FULLSCREEN: rs_window_fullscreen(&a->win, !a->win.fullscreen); break;
    case RS_CMD_THEME: v->theme = (rs_theme_id)((v->theme + 1) % RS_THEME_COUNT); break;
    case RS_CMD_HELP: v->show_help = !v->show_help; break;
    case RS_CMD_MAXIMIZE: {
        int p = in->index;
        if (p < 0 && v->maximized < 0) {
            int lw, lh;
            double scale;
            rs_window_size(&a->win, &lw, &lh, &scale);
            p = v->hover ? rs_layout_view_hit(v, lw, lh, v->mouse_x, v->mouse_y) : -1;
            if (p < 0 || p >= RS_PANEL_STATUS)
                p = RS_PANEL_SCHEMATIC; /* the panel a projector most needs large */
        }
        v->maximized = p < 0 || p >= RS_PANEL_STATUS || p == v->maximized ? -1 : p;
        break;
    }
    case RS_CMD_EQ_SCROLL:
        v->eq_scroll = clamp(v->eq_scroll + in->dy, -RS_EQ_MAX_LINES, RS_EQ_MAX_LINES);
        break;
    case RS_CMD_EQ_EXPAND: v->eq_expand = !v->eq_expand; break;
    case RS_CMD_ERROR_VIEW:
        v->error_view = !v->error_view;
        v->cost_view = v->error_view ? 0 : v->cost_view;
        break;
    case RS_CMD_EQ_COMPARE: v->eq_compare = !v->eq_compare; break;
    case RS_CMD_BOXES: v->show_boxes = !v->show_boxes; break;
    case RS_CMD_COST_VIEW: /* one heat map at a time: the cost's replaces the error's */
        v->cost_view = !v->cost_view;
        v->error_view = v->cost_view ? 0 : v->error_view;
        break;
    case RS_CMD_TREE: v->show_tree = !v->show_tree; break;
    case RS_CMD_LANGUAGE:
        v->lang = (v->lang + 1) % rs_lang_count();
        rs_lang_set(v->lang); /* messages formatted outside the panels follow */
        break;
    case RS_CMD_QUIT:
        /* Esc backs out of the overlay, fullscreen and a maximised panel
         * before it closes, and asks first when there is a scan to lose */
        if (in->index == 1 && v->show_help)
            v->show_help = 0;
        else if (in->index == 1 && a->win.fullscreen)
            rs_window_fullscreen(&a->win, 0);
        else if (in->index == 1 && v->maximized >= 0)
            v->maximized = -1;
        else if (in->index == 1 && st->pos > 0 && !v->confirm_quit)
            v->confirm_quit = 1;
        else
            a->quit = 1;
        break;
    default: break;
    }
    rs_view_clamp(v); /* an action's argument (--actions) may be anything */
    return RS_OK;
}
