/*
 * layout.h — draw: what the panels share, and the pieces of each panel that
 * tests and exporters read without drawing.
 *
 * The panels are drawn from data built here first (the code listing and its
 * current line, the equations' lines, the picture's placement, the
 * schematic's projection), so that what a panel shows can be checked as text
 * and numbers, not only as pixels.
 */
#ifndef RS_DRAW_LAYOUT_H
#define RS_DRAW_LAYOUT_H

#include "base/i18n.h"
#include "draw/project.h"
#include "draw/theme.h"
#include "draw/view.h"

/* A UI message in the view's language (po/README.md); the lecture's names
 * are never translated. */
#define RS_TR(v, msgid) rs_tr_in((v) ? (v)->lang : rs_lang_current(), (msgid))
/* The same for a message with a count n, in its singular or plural form. */
#define RS_NTR(v, msgid, plural, n) \
    rs_ntr_in((v) ? (v)->lang : rs_lang_current(), (msgid), (plural), (n))

/* ---- frames (layout.c) ---------------------------------------------------- */
/* Fills panel r with the theme's panel colour, draws its frame and title
 * (markup) and returns the rectangle left for the content. A figure's
 * panel (v->figure) draws none of it: its content is r. */
rs_rect rs_panel_frame(cairo_t *cr, rs_rect r, const rs_view *v, const char *title);

/* The content rectangle rs_panel_frame returns for panel r, without drawing:
 * for picking and fitting outside a draw. */
rs_rect rs_panel_content(rs_rect r, const rs_view *v);

/* A tooltip box with markup text next to window point (x, y), kept inside bounds. */
void rs_draw_tooltip(cairo_t *cr, rs_rect bounds, double x, double y, double em,
                     const rs_view *v, const char *markup);

/* Where the current pixel's work stands (the snapshot's progress; s may be
 * NULL or empty). */
rs_progress rs_progress_of(const rs_snap *s);

/* One line of the key-help overlay (rs_view.help). */
typedef struct rs_key_help {
    const char *keys; /* as printed on the keyboard: "Shift+F11" (a message if it holds words); NULL starts a topic */
    const char *what; /* what it does (or the topic), a message */
} rs_key_help;

/* The status bar's text (plain UTF-8) into buf. */
void rs_status_text(const rs_view *v, char *buf, size_t n);
/* Its first part, s's reading, formula and precision ("as written (…) ·
 * incremental · stable · double"), into buf; "" without a scene. */
void rs_status_reading(const rs_view *v, const rs_snap *s, char *buf, size_t n);

/* ---- image panel (panel_image.c) ------------------------------------------ */
/* Where the picture goes inside panel r: its rectangle (possibly larger than
 * the panel when zoomed) and the side of one pixel cell. Returns 0 if there
 * is no picture to draw, or no room to draw it in. */
int rs_image_place(const rs_view *v, rs_rect panel, rs_rect *pic, double *cell);

/* Paints img, one texel a screen pixel, into pic at cell units a pixel,
 * each pixel a sharp square (nearest filter), clipped to pic. */
void rs_image_paint_cells(cairo_t *cr, rs_rect pic, double cell, cairo_surface_t *img);

/* For a vector page (SVG, PDF), whose viewers smooth an embedded bitmap
 * whatever filter it asks for (librsvg 2.54 ignores image-rendering): img
 * made k times larger, each pixel a k × k block of its colour, times alpha
 * (an ARGB32 surface with the alpha in it when alpha < 1, so no mask is
 * needed to paint it translucent). k is chosen from `cell`, the side a
 * pixel is shown at in page units, so that a block is about one device
 * pixel of the page at its natural size and only a block's rim can be
 * smoothed, never a cell's middle; within 8192 a side and 2²⁴ pixels.
 * Sets *k; NULL when out of memory. The caller destroys it. */
cairo_surface_t *rs_image_blocks(cairo_surface_t *img, double cell, double alpha, int *k);

/* 1 if cr draws onto an SVG or PDF surface (a vector page). */
int rs_image_vector_target(cairo_t *cr);

/* The error view (panel_error.c): the decades [lo, hi] the colours span for
 * the n errors of m, a pixel's colour, the room the legend takes at the
 * foot of the picture panel (0 when the view is off), the map painted into
 * the picture's rectangle, and the legend in that room of content area in. */
void rs_error_range(const rs_pixel_error *m, size_t n, double *lo, double *hi);
uint32_t rs_error_rgb(const rs_pixel_error *e, double lo, double hi, const rs_view *v);
double rs_error_legend_height(rs_rect panel, const rs_view *v);
void rs_draw_error_picture(cairo_t *cr, rs_rect pic, double cell, int Tx, int Ty, const rs_view *v);
void rs_draw_error_legend(cairo_t *cr, rs_rect panel, rs_rect in, const rs_view *v, int Tx, int Ty);
/* The colour of t in 0..1 along the heat maps' one scale (viridis). */
uint32_t rs_heat_rgb(double t);
/* That scale as a bar from 10^lo to 10^hi with its decades' labels at size
 * em, at the top of the bottom h units of the legend's box in; returns the
 * bottom of the bar, where the legend's lines go on. */
double rs_heat_scale(cairo_t *cr, const rs_view *v, rs_rect in, double h, double em, double lo,
                     double hi);

/* The cost view (panel_cost.c), as the error view: the decades [lo, hi] of
 * m's tests per pixel, a pixel's colour, the legend's room (0 when the
 * view is off; one line, saying how far, while the map is counted), the
 * map painted into the picture's rectangle, the legend in that room of
 * content area in. */
void rs_cost_range(const rs_cost_map *m, double *lo, double *hi);
uint32_t rs_cost_rgb(uint32_t tests, double lo, double hi, const rs_view *v);
double rs_cost_legend_height(rs_rect panel, const rs_view *v);
void rs_draw_cost_picture(cairo_t *cr, rs_rect pic, double cell, const rs_view *v);
void rs_draw_cost_legend(cairo_t *cr, rs_rect panel, rs_rect in, const rs_view *v);
/* The cost map of m as a PNG file at path (render --cost-map): the map,
 * each pixel a block at least 640 pixels wide in all, the legend under it
 * in language lang, written as rs_png_write writes (png.h): the whole file
 * or none. RS_OK, or the error in e. */
rs_status rs_cost_map_write(const rs_cost_map *m, rs_lang lang, const char *path, int force, rs_error *e);

/* The two precisions side by side (panel_compare.c): how many leading
 * characters two printed numbers share, the room the table takes at the top
 * of the equations panel (0 when v->compare is not set), and the table. */
size_t rs_compare_common(const char *a, const char *b);
double rs_compare_height(rs_rect panel, const rs_view *v);
void rs_draw_compare(cairo_t *cr, rs_rect panel, rs_rect in, const rs_view *v);

/* A student's value beside the lecture's (panel_student.c): the height it
 * takes at the top of the equations panel (0 without v->student), and the
 * lines. */
double rs_student_height(rs_rect panel, const rs_view *v);
void rs_draw_student(cairo_t *cr, rs_rect panel, rs_rect in, const rs_view *v);

/* Where the picture in panel `panel` changed since it showed `written0`
 * pixels written and the current pixel (cx0, cy0) (−1: none), with nothing
 * else changed: up to RS_IMAGE_DAMAGE_MAX rectangles into out (max ≥ that)
 * that hold every changed unit — the cells written or unwritten since, the
 * hatching over the rest of their row (it starts at the first unscanned
 * cell), the old and the new outline of the current pixel. Returns their
 * count (0: nothing changed), or −1 when the whole panel must be drawn (a
 * tooltip under the pointer, no picture). */
#define RS_IMAGE_DAMAGE_MAX 3
int rs_image_damage(const rs_view *v, rs_rect panel, long long written0, int cx0, int cy0, rs_rect *out,
                    int max);

/* ---- schematic panel (panel_schematic.c; the fit: schematic_fit.c) -------- */
/* The projection the schematic uses in panel r for v's orbit. Returns 0 if
 * there is no stepper to show. */
int rs_schematic_proj(const rs_view *v, rs_rect panel, rs_proj *p);

/* Where one label of the schematic went: its box (x, y, w, h) and markup. */
#define RS_SCHEMATIC_MAX_LABELS 48
typedef struct rs_label_box {
    double x, y, w, h;
    char text[32];
    int priority; /* higher: placed first, dropped last */
} rs_label_box;

/* Draws the schematic as rs_draw_schematic does and reports where its
 * labels went (up to max boxes into out), in the order placed. Returns the
 * boxes: they lie inside the figure (the panel's content above the legend
 * under it), no two overlap and none lies on a mark it does not name;
 * labels with no room left are dropped, the least important first. */
int rs_schematic_labels(cairo_t *cr, rs_rect r, const rs_view *v, rs_label_box *out, int max);

/* ---- code panel (code_listing.c) ----------------------------------------- */
#define RS_CODE_MAX_LINES 48

/* The scan loop as shown for a reading, after the camera's construction
 * (the lecture's formulas, one step a line): the lecture's code verbatim
 * for the as-written reading, a corrected loop otherwise. */
typedef enum rs_code_role {
    RS_CODE_OTHER,  /* braces, loop heads, comments */
    RS_CODE_START,  /* V = VV0 (or S): the first V */
    RS_CODE_STEP,   /* V = V + DXTF: one pixel right */
    RS_CODE_ROW,    /* the end-of-row code that starts the next row */
    RS_CODE_DIRECT, /* V = VV0 + (x+½)·DXTF + (y+½)·DYTF */
    RS_CODE_TEST,   /* if (intersec(V)) putpixel(x,y,cor); with effects, cor = trace(Po, V, 0) */
    /* with effects, the trace function that replaces putpixel's flat cor: */
    RS_CODE_WRITE,  /* putpixel(x,y,cor); */
    RS_CODE_HIT,    /* X = the nearest hit of P + s·V (a secondary ray's tests) */
    RS_CODE_LIGHT,  /* the loop over the lights, with the shadow ray */
    RS_CODE_REFLECT, /* the mirror ray */
    RS_CODE_REFRACT, /* the refracted ray */
    RS_CODE_SHADE,   /* return c: the sum */
    RS_CODE_CAMERA   /* the camera's construction, before the loops: VV, DXTV, … VV0 */
} rs_code_role;

typedef struct rs_code {
    int n;
    const char *line[RS_CODE_MAX_LINES]; /* plain text, UTF-8 */
    rs_code_role role[RS_CODE_MAX_LINES];
    int verbatim; /* 1 if this is the printed text, extra brace and all */
    rs_lang lang; /* the language its comments (and the trace function) are in */
} rs_code;
void rs_code_listing(rs_reading r, rs_lang lang, rs_code *c);

/* For a scene with effects: replaces the listing's putpixel(x,y,cor) by the
 * call of a trace function, listed after the loops, whose lines are the
 * effects `on` (RS_FX_* bits) asks for. Nothing changes for a flat scene
 * (no effect and one ray a pixel: antialias ≤ 1). */
void rs_code_listing_effects(unsigned on, int antialias, rs_code *c);

/* The part of the listing that the next sub-step executes: lines
 * line..line+nlines−1, and on a single line the byte columns col0..col1
 * (col1 = −1: to the end). line = −1 when the frame is done. On a line
 * whose branch is not taken (putpixel after a miss: the lecture calls it
 * only when intersec(V) is true), skip0..skip1 are the byte columns of
 * what does not run, and the mark is the condition that decided it. */
typedef struct rs_code_mark {
    int line, nlines;
    int col0, col1;
    int skip0, skip1; /* skip1 = −1: every part of the marked lines runs */
} rs_code_mark;
rs_code_mark rs_code_current(const rs_snap *s, const rs_code *c);
int rs_code_current_line(const rs_snap *s, rs_lang lang); /* mark.line for s's reading */

/* The statement the last executed sub-step ran (the panel lights it): the
 * same pixel as the status bar and the equations. line = −1 at position 0;
 * the last line (the loops' closing brace) at the frame's end. */
rs_code_mark rs_code_done(const rs_snap *s, const rs_code *c);

/* The loop's variables as C holds them once the lit statement has run. */
typedef struct rs_code_vars {
    int set;  /* 0 at position 0: nothing has run, x, y and V hold no value */
    int x, y; /* the pixel being computed; TX and TY once both loops have ended */
    dvec3 V;
} rs_code_vars;
rs_code_vars rs_code_state(const rs_snap *s);

/* ---- equations panel (panel_equations.c, equations_*.c) ------------------- */
#define RS_EQ_MAX_LINES 128  /* every object of a pixel in full, each with its derivation */
#define RS_EQ_MAX_VALUES 480 /* a torus's coefficients name V, f and A a dozen times each */

/* How a line of the equations panel is set. */
typedef enum rs_eq_kind {
    RS_EQ_HEAD,   /* a heading: the pixel, an object */
    RS_EQ_BODY,   /* an equation or a row of numbers */
    RS_EQ_NOTE,   /* a remark in prose: why a root was taken, why the ray missed */
    RS_EQ_WINNER, /* the line that says which object gives the colour */
    RS_EQ_MISS    /* the line that says the ray hit nothing */
} rs_eq_kind;

/* A number shown rounded, with where it sits, for the full-precision tooltip. */
typedef struct rs_eq_value {
    int line;       /* index into lines */
    int start, end; /* byte range in the line's plain text */
    double v;
    const char *name; /* what it is: "s", "Δ", "V.x" */
    int differs;      /* raystep compare: 1 if the other column's same number is another */
    int agree;        /* then the bytes of its text both columns print alike */
} rs_eq_value;

/* Tab stops a line is set with, so numbers line up from line to line. */
typedef enum rs_eq_tabs {
    RS_EQ_TABS_NONE,
    RS_EQ_TABS_VECTOR, /* "name =⇥(⇥x,⇥y,⇥z)": components right-aligned in columns */
    RS_EQ_TABS_SCALAR, /* "a = 1⇥b = 2⇥c = 3": three left-aligned columns */
    RS_EQ_TABS_LINE    /* "X = Xp + s·Xv =⇥4⇥+ s·(−5.862)": Po's component right-aligned */
} rs_eq_tabs;

typedef struct rs_eq_line {
    rs_eq_kind kind;
    rs_eq_tabs tabs;
    int object; /* object index it is about, −1 for the pixel's own lines */
    int winner; /* 1 if it is about the winning object */
    int missed; /* 1 if it says why an object was missed */
    char markup[1024];
    int plain; /* bytes of plain text so far (markup with the tags left out) */
} rs_eq_line;

typedef struct rs_eq_text {
    rs_lang lang; /* numbers with its decimal separator, vectors with its list separator */
    const rs_conceal *conceal; /* named values shown as "?" (a prediction's answer), or NULL */
    int n;
    rs_eq_line lines[RS_EQ_MAX_LINES];
    int nvalues;
    rs_eq_value values[RS_EQ_MAX_VALUES];
} rs_eq_text;

/* Builds the equations panel's lines for the current pixel of st (nothing
 * but a prompt before the first sub-step), numbers with `digits`
 * significant digits. */
void rs_equations_build(const rs_snap *s, rs_lang lang, int digits, rs_eq_text *out);

#endif
