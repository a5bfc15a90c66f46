/*
 * equations_internal.h — draw: private to the equations panel; what its
 * files share.
 *
 * The panel's text is built first, line by line, into an rs_eq_text: the
 * pieces of a line (equations_text.c), one tested object
 * (equations_object.c), the secondary rays and the shading of effects
 * (equations_effects.c), the pixel as a whole (equations_build.c). It is then
 * laid out and drawn a line at a time (equations_lines.c) by the panel, which
 * scrolls the lines and pins the outcome (panel_equations.c).
 */
#ifndef RS_DRAW_EQUATIONS_INTERNAL_H
#define RS_DRAW_EQUATIONS_INTERNAL_H

#include "draw/layout.h"
#include "draw/text.h"

#define ARROW "\xE2\x83\x97" /* U+20D7 COMBINING RIGHT ARROW ABOVE */
#define NBSP "\xC2\xA0"       /* U+00A0 NO-BREAK SPACE: where a line must not wrap */

/* ---- the pieces of a line (equations_text.c) ---------------------------------------- */

/* The next line of t, cleared, of this kind and object (−1: none); NULL when
 * t is full. */
rs_eq_line *rs_eq_add_line(rs_eq_text *t, rs_eq_kind kind, int object);

void rs_eq_tag(rs_eq_line *l, const char *markup); /* markup that adds no plain text */
void rs_eq_plain(rs_eq_line *l, const char *s);    /* plain text, escaped */

/* A number rounded to `digits`, remembered for its tooltip; shown as 0 below
 * RS_TEXT_NOISE times `scale`, the largest of the numbers it is read with. */
void rs_eq_num_in(rs_eq_text *t, rs_eq_line *l, double v, double scale, int digits,
                  const char *name);
/* The same, read on its own: scale |v|. */
void rs_eq_num(rs_eq_text *t, rs_eq_line *l, double v, int digits, const char *name);

/* A vector inline, "(x, y, z)"; in the columns of RS_EQ_TABS_VECTOR. */
void rs_eq_vec(rs_eq_text *t, rs_eq_line *l, dvec3 v, int digits, const char *name);
void rs_eq_vec_cols(rs_eq_text *t, rs_eq_line *l, dvec3 v, int digits, const char *name);

/* A term's name typeset, as a vector (dim 3) or a scalar (dim 1). */
void rs_eq_name(rs_eq_line *l, const char *nm, int dim);

/* ---- the text of a pixel (equations_object.c, equations_effects.c, equations_build.c) */

/* One tested object k of the ray at stack depth `depth`: heading, equation,
 * numbers, roots, outcome (compact: heading and outcome only). */
void rs_eq_object(rs_eq_text *t, const rs_snap *s, int depth, int k, int winner, int digits,
                  int compact, rs_lang lang);

/* With effects: the secondary ray being followed and the shading of the hit;
 * 1 if they replace the primary ray's lines. */
int rs_eq_effects(rs_eq_text *out, const rs_snap *s, int digits, int compact,
                  const rs_view *v);

/* While the camera is built (position 0): the step s->camera worked out,
 * the vectors before it, the data and the next step (equations_camera.c). */
void rs_eq_camera(rs_eq_text *out, const rs_snap *s, int digits, const rs_view *v);

/* Builds the lines of s's current pixel into out, objects shown in full
 * (compact 0), missed ones other than the one in focus as their heading
 * (1), or every one but that one as its heading (2); the values conceal
 * names (may be NULL) read "?". */
void rs_eq_build(const rs_snap *s, rs_lang lang, int digits, int compact, const rs_conceal *conceal,
                 rs_eq_text *out);

/* ---- the other column's numbers (equations_versus.c) ------------------------------- */

/* raystep compare: marks every value of mine whose counterpart in other (the
 * same name, of the same object, the same time over) holds another number:
 * its `differs` and `agree` (rs_compare_common of the two texts). */
void rs_eq_versus(rs_eq_text *mine, const rs_eq_text *other);

/* ---- laying out and drawing the lines (equations_lines.c) --------------------------- */

/* The space line i takes: its wrapped height and the gap above it. */
typedef struct eq_box {
    double gap, h;
} eq_box;

/* The layout of line l wrapped at width w, at text size px. */
PangoLayout *rs_eq_line_layout(cairo_t *cr, const rs_eq_line *l, double px, double w);

/* Lays out lines 0..n−1 of eq into box[]; returns their height with the gaps. */
double rs_eq_measure(cairo_t *cr, const rs_eq_text *eq, int n, double px, double w, eq_box *box);

/* Draws line i of eq at y, h high, in panel area in; *tip gets the value
 * under the pointer, if it has none yet. */
void rs_eq_show_line(cairo_t *cr, const rs_eq_text *eq, int i, rs_rect in, double y, double h,
                     double px, const rs_view *v, const rs_eq_value **tip);

#endif
