/*
 * view.h — draw: the UI state the debugger's panels read, and the drawing API.
 *
 * Every panel is a function `rs_draw_<panel>(cairo_t *, rs_rect, const rs_view *)`
 * that draws inside its rectangle onto whatever surface the cairo_t targets and
 * never creates a surface of its own, so one code path draws the window, a PNG,
 * an SVG and a PDF page. The host (the SDL2 window, an exporter, a test) owns
 * the rs_view, changes it in response to actions, and redraws.
 *
 * Coordinates: all rectangles and mouse positions are in logical units, the
 * units of the cairo_t as the host hands it over. On a HiDPI surface the host
 * applies cairo_scale(cr, device_scale, device_scale) first and says so in
 * device_scale, which the panels use only to keep hairlines one device pixel
 * wide and grids legible.
 */
#ifndef RS_DRAW_VIEW_H
#define RS_DRAW_VIEW_H

#include <cairo.h>
#include <stdint.h>

#include "core/snap.h"
#include "core/precision.h" /* rs_pixel_error, rs_pixel_numbers */
#include "core/cost_map.h"  /* rs_cost_map: integers only, alike in every precision */
#include "base/i18n.h" /* rs_lang: labels translate; the lecture's names never do */

struct rs_debugger; /* src/core/debugger.h; read only through its functions */

#define RS_DRAW_PI 3.14159265358979323846 /* M_PI is not C11 */

/* An axis-aligned rectangle in logical units (x, y is the top-left corner). */
typedef struct rs_rect {
    double x, y, w, h;
} rs_rect;

/* Colour themes; both use the Okabe-Ito palette and pair colour with line style. */
typedef enum rs_theme_id {
    RS_THEME_DARK,  /* dark background, for projectors (the default) */
    RS_THEME_LIGHT, /* white background, for print and PDF handouts */
    RS_THEME_COUNT
} rs_theme_id;


/* The panels of the window, for rs_layout_panel and click routing. */
typedef enum rs_panel {
    RS_PANEL_IMAGE,     /* the physical screen, built in scan order */
    RS_PANEL_SCHEMATIC, /* the lecture's figure in 3D */
    RS_PANEL_CODE,      /* the scan loop with the current line */
    RS_PANEL_EQUATIONS, /* the current pixel's line, equations, roots */
    RS_PANEL_STATUS,    /* the status bar along the bottom */
    RS_PANEL_COUNT
} rs_panel;

/* Preset views of the schematic's orbit camera. */
typedef enum rs_preset {
    RS_PRESET_BEHIND, /* over the observer's shoulder, well aside and above: a three-quarter view */
    RS_PRESET_SIDE,   /* from the side: VV runs left to right, UP points up */
    RS_PRESET_TOP,    /* from above: looking down along −UP */
    RS_PRESET_COUNT
} rs_preset;

/* What a figure or a lesson's view may leave out (rs_view.hide, one bit each). */
enum {
    RS_HIDE_CAPTIONS = 1u << 0, /* the words under a figure: the schematic's legend, its thinned grid's caption */
    RS_HIDE_NUMBERS = 1u << 1,  /* the objects' numbers */
    RS_HIDE_GRID = 1u << 2,     /* grid lines: the virtual screen's cells, a plane's patch, the picture's pixels */
    RS_HIDE_GROUND = 1u << 3,   /* the planes' patches */
    RS_HIDE_NAMES = 1u << 4,    /* the lecture's names on the figure: VV, UP, Po, DXTF, ... */
};

/* Font scale limits and step (Ctrl+= and Ctrl+- multiply or divide by the step). */
#define RS_FONT_SCALE_MIN 0.5
#define RS_FONT_SCALE_MAX 3.0
#define RS_FONT_SCALE_STEP 1.125

/* Image zoom limits: 1 fits the whole picture in its panel. */
#define RS_ZOOM_MIN 1.0
#define RS_ZOOM_MAX 64.0

/* Schematic zoom limits (the orbit camera's distance): 1 fits the figure. */
#define RS_DISTANCE_MIN 0.25
#define RS_DISTANCE_MAX 16.0

/* What a lesson's prediction hides until its reveal (lesson/api_expect.c,
 * docs/lessons.md "Predictions"): whole panels, fields of the status bar and
 * named values, which every panel that shows them draws as "?". */
#define RS_CONCEAL_NAMES 8 /* named values one prediction may hide */
typedef enum rs_status_field {
    RS_STATUS_READING, /* the reading: "errata: upside-down · direct · stable" */
    RS_STATUS_PIXEL,   /* the current pixel */
    RS_STATUS_RAYS,    /* the rays cast so far */
    RS_STATUS_FIELDS
} rs_status_field;
typedef struct rs_conceal {
    unsigned panels; /* bit 1 << RS_PANEL_*: drawn as a card saying the answer is hidden */
    unsigned status; /* bit 1 << RS_STATUS_*: that field of the status bar reads "?" */
    int n;           /* names in use */
    char names[RS_CONCEAL_NAMES][32]; /* values as the panels name them ("DYTF", "N·L", "V") */
} rs_conceal;

/* 1 if c hides the value the panels call name: one of c->names, or
 * a longer name of the lesson's that ends in ".name" ("light[0].N·L" hides
 * "N·L"). Trailing spaces of name (the code panel's aligned "V   ") are not
 * part of it. */
int rs_conceals(const rs_conceal *c, const char *name);

/* What the panels draw from. Plain data: the host may change any field. */
/* In rs_view.highlight: the shadow rays, drawn bolder; a bit above every
 * role's, as they have no role of their own (their dashes tell them apart). */
#define RS_HIGHLIGHT_SHADOW (1u << 31)

typedef struct rs_view {
    /* The loop being shown: a snapshot the host filled, or the host's core
     * and how it fills one (core/snap.h), which the panels call once a frame
     * or a page. Neither (NULL): empty panels. */
    const rs_snap *snap;
    const void *core;
    rs_snap_fill_fn fill;
    const struct rs_debugger *dbg;  /* the debugger showing it, for the host; may be NULL */
    /* Pixel breakpoints to mark in the picture: *nbreak pairs x, y at break_xy
     * (the debugger's own list, so one set or cleared shows at the next frame);
     * either NULL: none. */
    const int *break_xy;
    const int *nbreak;
    rs_theme_id theme;
    rs_lang lang;
    double font_scale;   /* 1 = default text size (Ctrl+0); RS_FONT_SCALE_MIN..MAX */
    double device_scale; /* device pixels per logical unit (2 on HiDPI), 1 by default */
    /* Image panel. */
    double zoom;         /* 1 = fit the panel; RS_ZOOM_MIN..MAX */
    double pan_x, pan_y; /* image pixel shown at the panel's centre; <0 = the picture's centre */
    /* Schematic panel: an orbit camera around the figure's centre. */
    double yaw;      /* radians about UP; 0 looks along VV (made horizontal) */
    double pitch;    /* radians the viewer is raised above the horizontal, −π/2..π/2 (π/2: from above) */
    double distance; /* zoom: 1 = the figure fits the panel, 2 = twice as large */
    rs_preset preset; /* the preset last chosen (yaw/pitch may since have changed) */
    /* Pointer, for full-precision tooltips: the value under it is shown with
     * 17 significant digits. In the same logical units as the rectangles. */
    int hover;             /* 1 if the pointer is inside the window */
    double mouse_x, mouse_y;
    int show_help;      /* 1: the key-help overlay is drawn over everything */
    const struct rs_key_help *help; /* its lines (the window's command table, app/commands.c) */
    int nhelp;                      /* and how many */
    int confirm_quit;   /* 1: Esc was pressed away from the start; the next Esc quits */
    int page;           /* 1: drawn for a page (export), not a window: no window-only hint ("? keys") */
    int maximized;      /* RS_PANEL_* drawn over the whole window (M), −1: the four panels */
    double eq_scroll;   /* equations panel: lines scrolled down (+) or up (−) from where the
                           object being worked on shows (wheel, Ctrl+PgDn, Ctrl+PgUp) */
    int eq_expand;      /* 1: missed objects' equations in full; 0: one line each (X) */
    int show_boxes;     /* 1: the schematic draws the hierarchy's boxes the current ray enters (H) */
    double frame_ms;    /* time the last frame took to draw, for the status bar; <0 hides it */
    const char *note;   /* short run-state text for the status bar ("running", "breakpoint"), or NULL */
    unsigned highlight; /* bit 1 << RS_ROLE_*: schematic elements a lesson points at, drawn bolder; RS_HIGHLIGHT_SHADOW */
    const char *narration; /* a lesson's narration, drawn large over the panels' foot, or NULL */
    /* Accuracy against quad (core/precision.h, which holds no `real`, so the
     * view stays alike in every precision's build and can be handed over). */
    int error_view;                    /* Shift+H: the picture panel shows the error map */
    const rs_pixel_error *error_map;   /* Tx·Ty errors to show, or NULL (not computed) */
    int eq_compare;                    /* C: the equations panel sets two precisions side by side */
    const rs_pixel_numbers *compare[2]; /* the current pixel in each, or NULL */
    const char *compare_name[2];       /* their names: "double", "quad" */
    const struct rs_student_view *student; /* raystep check --debug: a student's divergences
                                              (draw/student.h), or NULL */
    /* A figure for a slide (export --figure): panels drawn bare, text in absolute size. */
    int figure;         /* 1: no card, frame or title around a panel; its content fills its rectangle */
    unsigned hide;      /* RS_HIDE_* bits: what the panels leave out */
    double figure_em;   /* > 0: the em every panel's text is sized from, in logical units
                           (points on a figure's page), before font_scale */
    double line_scale;  /* the schematic's line widths times this; 0 or 1: as the window draws them */
    double window_em; /* the window's text size, before font_scale, that every panel's text
                         is sized from (rs_draw_window sets it); 0: each panel's own */
    rs_conceal conceal; /* a lesson's prediction: what stays hidden until its reveal; zero: nothing */
    /* What the frame cost (core/cost_map.h). */
    int cost_view;                 /* Shift+K: the picture panel shows the cost map */
    const rs_cost_map *cost_map;   /* the frame's counts to show, or NULL (not counted) */
    int cost_counting;             /* 1 while they are counted (a long frame, off the window's thread) */
    int cost_percent;              /* the frame's rows counted so far, in percent, while counting */
    /* raystep compare: this view is one of two columns stepped together (layout_compare.c). */
    const char *column;          /* the column's heading (its settings), or NULL: not a column */
    const unsigned char *differ; /* Tx·Ty, non-zero where the two columns' pixels differ, or NULL */
    long ndiffer;                /* how many do */
    const rs_snap *versus;       /* the other column at the same place: the equations mark every
                                    number that differs from its own there; NULL: none */
    int show_tree;      /* Y: the equations' place shows why this colour, the pixel's ray tree,
                           and the schematic draws the tree's rays over the rest, dimmed */
} rs_view;

/* The snapshot the panels draw from: v->snap, or one v->fill fills from
 * v->core for this thread, kept until the next call (snap_view.c); its
 * scene is NULL when there is nothing to show. */
const rs_snap *rs_view_snap(const rs_view *v);

/* A copy of v whose snap is rs_view_snap(v): what a whole window or page is
 * drawn from, so that its panels share one snapshot. */
rs_view rs_view_snapped(const rs_view *v);

/* ---- view state (layout.c) ------------------------------------------------ */
void rs_view_init(rs_view *v);                 /* defaults: dark, English, scale 1, fit, behind */
void rs_view_preset(rs_view *v, int preset);   /* sets yaw/pitch/distance of an RS_PRESET_* */
void rs_view_font_step(rs_view *v, int dir);   /* dir > 0 larger, < 0 smaller, 0 reset to 1 */
/* Brings every factor of the view into its range, wherever it came from (a
 * key, an action's argument, a lesson, an option): zoom RS_ZOOM_*, distance
 * RS_DISTANCE_*, font_scale RS_FONT_SCALE_*, pitch −π/2..π/2, yaw modulo 2π,
 * pan onto the picture, eq_scroll ±RS_EQ_MAX_LINES; a factor that is not a
 * number takes its default. */
void rs_view_clamp(rs_view *v);

/* ---- whole window (layout.c) ---------------------------------------------- */
/* Draws the four panels, the status bar, a lesson's narration under them
 * and, if v->show_help, the key help, filling the w × h rectangle at the
 * origin. */
void rs_draw_window(cairo_t *cr, double w, double h, const rs_view *v);

/* A lesson's narration v->narration (if any) in a band across the foot of
 * a w × h window, and that band's height (0 without a narration);
 * rs_draw_window lays the panels out above it (narration.c). */
void rs_draw_narration(cairo_t *cr, double w, double h, const rs_view *v);
double rs_narration_height(cairo_t *cr, double w, double h, const rs_view *v);

/* The rectangle of panel p (an RS_PANEL_*) in a w × h window, for routing clicks. */
rs_rect rs_layout_panel(double w, double h, int panel);

/* Panel under window point (mx, my), or -1. */
int rs_layout_hit(double w, double h, double mx, double my);

/* The same for the window as v shows it: with v->maximized ≥ 0 that panel
 * takes the whole window above the status bar and the others are empty. */
rs_rect rs_layout_view_panel(const rs_view *v, double w, double h, int panel);
int rs_layout_view_hit(const rs_view *v, double w, double h, double mx, double my);

/* ---- two columns stepped together (layout_compare.c) ---------------------- */
/* The rectangle of column `side`'s panels (0 left, 1 right) in a w × h
 * compare window, under the column's heading: its panels and status bar are
 * laid out in it as in a window of that size (rs_layout_view_panel). */
rs_rect rs_compare_column(const rs_view *v, double w, double h, int side);
/* The window text size the columns' panels are drawn at (rs_view.window_em). */
double rs_compare_em(double w, double h);
/* The column whose panels hold window point (mx, my): 0 or 1, or −1. */
int rs_compare_hit(const rs_view *v, double w, double h, double mx, double my);
/* Draws both columns, each from its own view, under their headings (the
 * views' `column`), and the left view's key help or question over them. */
void rs_draw_compare_window(cairo_t *cr, double w, double h, const rs_view *left, const rs_view *right);

/* ---- redrawing what changed (redraw.c) ------------------------------------ */
/* What the last frame was drawn from, so that the next draws again only the
 * panels whose inputs changed, and of the picture only the cells the scan
 * moved over. Zeroed (or rs_redraw_reset) it draws the next frame whole. */
#define RS_REDRAW_RECTS 8 /* rectangles a frame's changes are reported in, at most */
typedef struct rs_redraw {
    int valid;                      /* 0: the next frame is drawn whole */
    double w, h;                    /* the window it was drawn at */
    uint64_t window;                /* key of what covers or moves every panel */
    uint64_t panel[RS_PANEL_COUNT]; /* key of each panel's inputs */
    uint64_t picture;               /* the picture panel's key, less the scan's progress */
    long long written;              /* pixels written at that frame */
    int cx, cy;                     /* its current pixel, −1 if none */
} rs_redraw;

/* The next frame is drawn whole: after anything the keys do not see (a
 * scene reloaded into the same stepper, a surface that lost its pixels). */
void rs_redraw_reset(rs_redraw *m);

/* Draws the window as rs_draw_window does, onto cr whose surface still
 * holds the frame last drawn with m, but only where it differs from it.
 * The rectangles drawn (logical units, widened to whole device pixels) go
 * to out, up to max (past max the last one grows to hold the rest), and
 * their count is returned: 0 when nothing changed, 1 (the window) when it
 * was drawn whole. */
int rs_draw_window_changes(cairo_t *cr, double w, double h, const rs_view *v, rs_redraw *m, rs_rect *out,
                           int max);

/* ---- panels --------------------------------------------------------------- */
/* The card a panel hidden by v->conceal shows instead (conceal.c). */
void rs_draw_concealed(cairo_t *cr, rs_rect r, const rs_view *v);
void rs_draw_image(cairo_t *cr, rs_rect r, const rs_view *v);      /* panel_image.c */
void rs_draw_schematic(cairo_t *cr, rs_rect r, const rs_view *v);  /* panel_schematic.c */
void rs_draw_code(cairo_t *cr, rs_rect r, const rs_view *v);       /* panel_code.c */
void rs_draw_equations(cairo_t *cr, rs_rect r, const rs_view *v);  /* panel_equations.c */
/* The equations panel for a file: every line, in columns, no scroll note; object ≥ 0: that object's lines alone */
void rs_draw_equations_page(cairo_t *cr, rs_rect r, const rs_view *v, int object); /* equations_page.c */
void rs_draw_status(cairo_t *cr, rs_rect r, const rs_view *v);     /* layout.c */
void rs_draw_help(cairo_t *cr, rs_rect r, const rs_view *v);       /* layout.c: key-help overlay */
void rs_draw_question(cairo_t *cr, rs_rect r, const rs_view *v, const char *question); /* layout.c: a question box */

/* ---- picking -------------------------------------------------------------- */
/* Maps window point (mx, my) to the pixel of the picture drawn in the image
 * panel `panel` (as returned by rs_layout_panel). Returns 1 and sets *x, *y
 * if the point is on the picture, 0 otherwise (x, y untouched). */
int rs_pick_pixel(const rs_view *v, rs_rect panel, double mx, double my, int *x, int *y);

/* Changes v->zoom by factor k keeping the picture point under (mx, my) fixed:
 * mouse-wheel zoom in the image panel. */
void rs_view_zoom_at(rs_view *v, rs_rect panel, double mx, double my, double k);

/* ---- why this colour (panel_tree.c) ----------------------------------------- */
/* The current pixel's ray tree (the snapshot's tree, core/tree.h): each ray
 * with the terms it adds and their shares of the pixel, the sum in linear
 * light and the sRGB encoding last. v->show_tree draws it in the equations'
 * place; export --panel tree alone. */
void rs_draw_tree(cairo_t *cr, rs_rect r, const rs_view *v);

/* One row of the tree panel: ray `node`, or its term `term` (−1: the ray's own row). */
typedef struct rs_tree_row {
    int node, term;
} rs_tree_row;

/* The rows the tree panel drawn in r shows, at most max, in order; *more
 * says how many did not fit. */
int rs_tree_rows(rs_rect r, const rs_view *v, rs_tree_row *rows, int max, int *more);

/* The ray of the tree panel drawn in r whose row is under (x, y), −1 for none. */
int rs_tree_pick(rs_rect r, const rs_view *v, double x, double y);

/* The colour a ray kind is drawn in, in the tree panel and the figure. */
uint32_t rs_tree_kind_rgb(const rs_view *v, int kind);

#endif
