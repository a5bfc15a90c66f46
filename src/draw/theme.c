/*
 * theme.c — draw: the dark (projector) and light (print) themes.
 *
 * The dark theme gives every role its own Okabe-Ito colour; yellow, the
 * brightest, marks what is current. The light theme keeps only blue and
 * vermillion for thin lines (the other hues are too pale on white) and tells
 * roles apart by dash patterns as well; green is used only for thick marks.
 */
#include "draw/theme.h"

#include <stdio.h>

#define SOLID {0, 0}
#define DASHED {4, 2.5}
#define DOTTED {1, 2}
#define LONGDASH {7, 3}

static const rs_theme themes[RS_THEME_COUNT] = {
    [RS_THEME_DARK] = {
        .name = "dark",
        .bg = 0x121418, .panel = 0x1c1f26, .border = 0x3b414d,
        .fg = 0xf2f2f2, .muted = 0xa3a9b3, .title = RS_OI_SKY,
        .hl_bg = 0x4a4620, .unscanned = 0x1c1f26, .unscanned_alpha = 0.78,
        .tip_bg = 0xf2f2f2, .tip_fg = 0x111111, .role_labels = 1,
        .role = {
            [RS_ROLE_CURRENT] = {RS_OI_YELLOW, 3.0, SOLID},
            [RS_ROLE_VV] = {RS_OI_SKY, 2.2, SOLID},
            [RS_ROLE_DXTF] = {RS_OI_ORANGE, 2.2, SOLID},
            [RS_ROLE_DYTF] = {RS_OI_PURPLE, 2.2, SOLID},
            [RS_ROLE_UP] = {RS_OI_GREEN, 2.2, SOLID},
            [RS_ROLE_CORNER] = {RS_OI_SKY, 1.6, DASHED},
            [RS_ROLE_NORMAL] = {RS_OI_GREEN, 2.2, SOLID},
            [RS_ROLE_OBJECT] = {0xd8d8d8, 1.4, SOLID},
            [RS_ROLE_GRID] = {0x6a707c, 0.8, SOLID},
            [RS_ROLE_WINNER] = {RS_OI_GREEN, 2.5, SOLID},
            [RS_ROLE_MISS] = {RS_OI_VERMILLION, 2.0, DASHED},
        },
    },
    [RS_THEME_LIGHT] = {
        .name = "light",
        .bg = 0xe9e9e9, .panel = 0xffffff, .border = 0xb0b0b0,
        .fg = 0x111111, .muted = 0x555555, .title = RS_OI_BLUE,
        .hl_bg = 0xfbe3c9, .unscanned = 0xffffff, .unscanned_alpha = 0.80,
        .tip_bg = 0x222222, .tip_fg = 0xffffff, .role_labels = 0,
        .role = {
            [RS_ROLE_CURRENT] = {RS_OI_VERMILLION, 3.0, SOLID},
            [RS_ROLE_VV] = {RS_OI_BLUE, 2.2, SOLID},
            [RS_ROLE_DXTF] = {RS_OI_VERMILLION, 2.2, LONGDASH},
            [RS_ROLE_DYTF] = {RS_OI_BLUE, 2.2, DASHED},
            [RS_ROLE_UP] = {0x111111, 2.0, DOTTED},
            [RS_ROLE_CORNER] = {0x555555, 1.5, DASHED},
            [RS_ROLE_NORMAL] = {0x007a5a, 2.6, SOLID},
            [RS_ROLE_OBJECT] = {0x333333, 1.4, SOLID},
            [RS_ROLE_GRID] = {0xa0a0a0, 0.8, SOLID},
            [RS_ROLE_WINNER] = {0x007a5a, 2.6, SOLID},
            [RS_ROLE_MISS] = {RS_OI_VERMILLION, 2.0, DASHED},
        },
    },
};

const rs_theme *rs_theme_get(rs_theme_id id)
{
    return (unsigned)id < RS_THEME_COUNT ? &themes[id] : &themes[RS_THEME_DARK];
}

void rs_theme_rgba(cairo_t *cr, uint32_t rgb, double alpha)
{
    cairo_set_source_rgba(cr, ((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0,
                          (rgb & 0xff) / 255.0, alpha);
}

void rs_theme_rgb(cairo_t *cr, uint32_t rgb) { rs_theme_rgba(cr, rgb, 1); }

void rs_theme_stroke_style(cairo_t *cr, const rs_theme *t, rs_role r, double lw)
{
    const rs_style *s = &t->role[r];
    double w = lw * s->width;
    rs_theme_rgb(cr, s->rgb);
    cairo_set_line_width(cr, w);
    if (s->dash[0] > 0) {
        double d[2] = {s->dash[0] * w, s->dash[1] * w};
        cairo_set_dash(cr, d, 2, 0);
    } else {
        cairo_set_dash(cr, NULL, 0, 0);
    }
}

/* Three times as wide: bold enough to be seen from the back of a room next
 * to the other lines, which keep their own widths. */
#define HIGHLIGHT_WIDTH 3.0

const rs_theme *rs_theme_highlight(const rs_theme *t, unsigned mask, rs_theme *copy)
{
    if (!mask)
        return t;
    *copy = *t;
    for (int r = 0; r < RS_ROLE_COUNT; r++)
        if (mask & (1u << r)) {
            copy->role[r].width *= HIGHLIGHT_WIDTH;
            copy->role[r].dash[0] = copy->role[r].dash[1] = 0;
        }
    return copy;
}

void rs_theme_hex(uint32_t rgb, char *buf) { snprintf(buf, 8, "#%06X", (unsigned)(rgb & 0xffffff)); }
