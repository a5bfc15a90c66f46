/*
 * layout_report.h — draw: where every text and mark of a picture went, as
 * one JSON object written beside the picture (docs/layout-report.md).
 *
 * A report is attached to the cairo_t a picture is drawn on. Every text
 * shown through rs_text_show is recorded in it with its ink box in device
 * pixels (after every transform in force), its glyph height in device
 * pixels and the role and panel the drawing code set; the schematic and the
 * picture panel record their marks (an object's outline, an arrow, a dot…)
 * with their boxes and the text that names them. With no report attached
 * every call here does nothing, so a picture drawn without one is drawn
 * exactly as before.
 */
#ifndef RS_DRAW_LAYOUT_REPORT_H
#define RS_DRAW_LAYOUT_REPORT_H

#include <pango/pangocairo.h>

#include "core/error.h"
#include "draw/file.h"
#include "draw/view.h"

/* What a text is, for the rules a layout is checked against. */
typedef enum rs_text_role {
    RS_TEXT_BODY,   /* a panel's content: code, equations, numbers */
    RS_TEXT_TITLE,  /* a panel's title, a table's or an overlay's heading */
    RS_TEXT_LABEL,  /* a name placed on the figure or the picture (rs_text_label, the schematic) */
    RS_TEXT_HINT,   /* what a key or the wheel would show ("▼ 3 more lines", "? keys") */
    RS_TEXT_STATUS, /* the status bar */
    RS_TEXT_ROLES
} rs_text_role;

/* What a mark is. */
typedef enum rs_mark_kind {
    RS_MARK_DISC,    /* an object's outline, whatever its shape */
    RS_MARK_ARROW,   /* a vector: its line and its head */
    RS_MARK_LINE,    /* a line with no head: a ray's path, a label's leader, a box's edge */
    RS_MARK_POINT,   /* a dot or a cell marked: Po, Pa, X, the current pixel, a breakpoint */
    RS_MARK_GRID,    /* the virtual screen's cells, the picture's pixels */
    RS_MARK_CAPTION, /* a caption drawn on the figure (the thinned grid's) */
    RS_MARK_KINDS
} rs_mark_kind;

typedef struct rs_layout_report rs_layout_report;

/* A new, empty report of a picture of w × h device pixels; NULL out of memory. */
rs_layout_report *rs_layout_report_new(double w, double h);
void rs_layout_report_free(rs_layout_report *r);

/* Attaches r to cr (NULL detaches); r must outlive the drawing. */
void rs_layout_report_attach(cairo_t *cr, rs_layout_report *r);

/* The name of panel p (an RS_PANEL_*) as export --panel and the report say it. */
const char *rs_layout_panel_name(int panel);

/* From here on, what is drawn on cr belongs to the panel `name`, whose box
 * is r in cr's user units; the panel is listed once, at its last box. */
void rs_layout_report_panel(cairo_t *cr, const char *name, rs_rect r);

/* Sets the role of the texts shown next on cr; returns the role it
 * replaces, for the caller to put back (RS_TEXT_BODY with no report). */
rs_text_role rs_layout_report_role(cairo_t *cr, rs_text_role role);

/* Records layout l, about to be shown at cr's current point (rs_text_show
 * calls it). A text whose ink lies wholly outside the clip draws nothing
 * and is not recorded. */
void rs_layout_report_text(cairo_t *cr, PangoLayout *l);

/* The glyph height (px) of the smallest text recorded in r, 0 if none. */
double rs_layout_report_smallest(const rs_layout_report *r);

/* The index of the last text recorded on cr, −1 if none (or no report). */
int rs_layout_report_last_text(cairo_t *cr);

/* A mark is recorded in three steps: begun with its kind, given the
 * extents of each path it strokes or fills (called before that stroke or
 * fill, with fill 1 for a fill), and ended. End returns its index, or −1
 * when nothing of it lies inside the clip (or no report is attached). */
void rs_layout_report_begin(cairo_t *cr, rs_mark_kind kind);
void rs_layout_report_path(cairo_t *cr, int fill);
int rs_layout_report_end(cairo_t *cr);

/* Adds to mark `mark` (an index rs_layout_report_end returned) a part: the
 * user rectangle x0..x1 × y0..y1, one of the small boxes that together
 * hold its ink more closely than its box (a diagonal arrow as a staircase);
 * what lies outside the mark's box is cut off. */
void rs_layout_report_part(cairo_t *cr, int mark, double x0, double y0, double x1, double y1);

/* Says that mark `mark` is told by its parts (rs_layout_report_part), even
 * if it has none: one whose ink the figure treats as ground (a plane's
 * faint patch) and that lies wholly outside the clip has none. */
void rs_layout_report_parted(cairo_t *cr, int mark);

/* Says that text `text` names mark `mark` (either −1: nothing); a mark
 * keeps the first text that names it. */
void rs_layout_report_link(cairo_t *cr, int mark, int text);

/* The texts recorded so far, for a reader in the program (lesson --check
 * looks for a prediction's answer in them): how many, and text i's string
 * as the report writes it and the name of its panel ("" outside every one). */
int rs_layout_report_texts(const rs_layout_report *r);
const char *rs_layout_report_text_at(const rs_layout_report *r, int i);
const char *rs_layout_report_text_panel(const rs_layout_report *r, int i);

/* Writes r as JSON into f, opened with rs_file_open, and finishes it
 * (rs_file_finish): it takes its name at rs_file_commit, so that a report
 * can take its name together with its picture. */
rs_status rs_layout_report_save(const rs_layout_report *r, rs_file *f, rs_error *e);

/* Writes r as JSON to path, atomically (draw/file.h): RS_OK, or the
 * error of rs_file_open ("cannot write: <reason>", e->file = path). */
rs_status rs_layout_report_write(const rs_layout_report *r, const char *path, int force, rs_error *e);

/* The report of the window as rs_draw_window draws v at w × h logical
 * units and v->device_scale, drawn again onto an image like the window's
 * and written to path as rs_layout_report_write does. */
rs_status rs_layout_report_window(const char *path, double w, double h, const rs_view *v, rs_error *e);
/* The same for any drawing of a window w × h: draw(cr, w, h, ctx) drawn on
 * an image surface at device_scale (the presenter's, its narration and
 * answer band included). */
rs_status rs_layout_report_drawn(const char *path, double w, double h, double device_scale,
                                 void (*draw)(cairo_t *cr, double w, double h, void *ctx), void *ctx,
                                 rs_error *e);

#endif
