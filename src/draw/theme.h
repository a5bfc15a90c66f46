/*
 * theme.h — draw: the colours and line styles of the two themes.
 *
 * Every element of the panels has a role (the current pixel, VV, DXTF, ...),
 * and a theme gives each role a colour and a dash pattern. Colours come from
 * the Okabe-Ito palette, which stays distinguishable under the common kinds of
 * colour blindness; on white only its blue and vermillion are dark enough for
 * thin lines, so the light theme tells the other roles apart by line style.
 */
#ifndef RS_DRAW_THEME_H
#define RS_DRAW_THEME_H

#include "draw/view.h"

/* The Okabe-Ito palette, 0xRRGGBB. */
#define RS_OI_ORANGE 0xE69F00
#define RS_OI_SKY 0x56B4E9
#define RS_OI_GREEN 0x009E73
#define RS_OI_YELLOW 0xF0E442
#define RS_OI_BLUE 0x0072B2
#define RS_OI_VERMILLION 0xD55E00
#define RS_OI_PURPLE 0xCC79A7

/* What an element is, which decides how it looks. */
typedef enum rs_role {
    RS_ROLE_CURRENT, /* the current pixel, cell, code line and ray V */
    RS_ROLE_VV,      /* the view vector VV */
    RS_ROLE_DXTF,    /* DXTF (and DXTV) */
    RS_ROLE_DYTF,    /* DYTF (and DYTV) */
    RS_ROLE_UP,      /* UP */
    RS_ROLE_CORNER,  /* VV1 and VV0 */
    RS_ROLE_NORMAL,  /* the normal at the hit point */
    RS_ROLE_OBJECT,  /* object outlines */
    RS_ROLE_GRID,    /* the virtual screen's cells, the image panel's grid */
    RS_ROLE_WINNER,  /* the object that gives the pixel its colour */
    RS_ROLE_MISS,    /* a ray that misses, an object that is missed */
    RS_ROLE_COUNT
} rs_role;

/* How one role is drawn. */
typedef struct rs_style {
    uint32_t rgb;      /* 0xRRGGBB */
    double width;      /* multiple of the panel's base line width */
    double dash[2];    /* on, off in units of the line width; {0, 0} is solid */
} rs_style;

/* A theme: the surfaces and text colours, then one style per role. */
typedef struct rs_theme {
    const char *name;  /* "dark" or "light" */
    uint32_t bg;       /* window background */
    uint32_t panel;    /* panel background */
    uint32_t border;   /* panel frames and separators */
    uint32_t fg;       /* body text */
    uint32_t muted;    /* secondary text: comments, units, captions */
    uint32_t title;    /* panel titles */
    uint32_t hl_bg;    /* background of the current code line and winner row */
    uint32_t unscanned; /* wash over the cells the loop has not reached */
    double unscanned_alpha;
    uint32_t tip_bg, tip_fg; /* tooltips */
    int role_labels;   /* 1: labels take their element's colour; 0: body text (too pale on white) */
    rs_style role[RS_ROLE_COUNT];
} rs_theme;

const rs_theme *rs_theme_get(rs_theme_id id); /* the theme for id; dark if out of range */

void rs_theme_rgb(cairo_t *cr, uint32_t rgb);                /* sets an opaque source colour */
void rs_theme_rgba(cairo_t *cr, uint32_t rgb, double alpha); /* sets a translucent one */

/* Sets the source colour, line width (lw, logical units, times the style's
 * width) and dash of role r. */
void rs_theme_stroke_style(cairo_t *cr, const rs_theme *t, rs_role r, double lw);

/* The theme t with the roles in mask (bit 1 << RS_ROLE_*) drawn bolder and
 * solid, as a lesson points at them: returns t itself for an empty mask,
 * else *copy filled from t. */
const rs_theme *rs_theme_highlight(const rs_theme *t, unsigned mask, rs_theme *copy);

/* Writes "#RRGGBB" for pango markup into buf (at least 8 bytes). */
void rs_theme_hex(uint32_t rgb, char *buf);

#endif
