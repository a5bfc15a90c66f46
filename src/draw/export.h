/*
 * export.h — draw: pictures of the debugger for slides and handouts, as PNG,
 * SVG or PDF, one frame or a numbered sequence, written atomically.
 *
 * A page is drawn by the same panel functions as the window, onto a cairo
 * image surface (PNG), an SVG surface or a PDF surface, so SVG and PDF are
 * true vector output and the PDF keeps its text as text. A sequence of up to
 * RS_EXPORT_STAGED files is all or nothing: every file is written under a
 * temporary name first and the whole set takes its names only once the last
 * page is complete (rs_export_close). A longer one takes its names
 * RS_EXPORT_STAGED files at a time as it goes, so that it never holds more
 * temporaries than that; what it leaves when it fails or is interrupted is
 * the files of the batches already named, each whole.
 */
#ifndef RS_DRAW_EXPORT_H
#define RS_DRAW_EXPORT_H

#include "core/error.h"
#include "draw/view.h"

/* File formats. */
typedef enum rs_format {
    RS_FORMAT_PNG,
    RS_FORMAT_SVG,
    RS_FORMAT_PDF,
    RS_FORMAT_GIF, /* a range as one animated GIF (gif.h); not for the window's Ctrl+S */
    RS_FORMAT_COUNT
} rs_format;

#define RS_EXPORT_ALL (-1) /* panel: the whole window, four panels and the status bar */
#define RS_EXPORT_STAGED 64 /* files of a sequence held under temporary names at most */

int rs_format_parse(const char *name);   /* "png", "svg", "pdf", "gif" (any case): RS_FORMAT_*, −1 if unknown */
int rs_format_of_path(const char *path); /* from the name's extension, −1 if none is known */
const char *rs_format_name(rs_format f); /* "png", "svg", "pdf", "gif" */
int rs_export_panel_parse(const char *name); /* image|schematic|code|equations: RS_PANEL_*, all: RS_EXPORT_ALL; −2 if unknown */

/* What to write and how large. */
typedef struct rs_export_opts {
    rs_format format;
    int panel;         /* RS_PANEL_IMAGE … RS_PANEL_EQUATIONS, or RS_EXPORT_ALL */
    double w, h;       /* page size in logical units: pixels at scale 1 (PNG), px (SVG), pt (PDF) */
    double scale;      /* PNG and GIF only: device pixels per logical unit (2: twice as sharp); > 0 */
    int sequence;      /* 0: one page, written to the path as given; 1: numbered files
                        * (STEM-0001.EXT, STEM-0002.EXT…) or, for PDF and GIF, pages
                        * (frames) of one file */
    const char *title; /* the PDF's title (document information), or NULL */
    int force;         /* 1: a read-only file may be replaced (file.h); an input never is */
} rs_export_opts;

/* A figure for a slide (rs_export_figure): the one panel without its card,
 * frame or title, cropped to what it draws, in points at the size it is
 * shown at; the page's w × h gives only its shape. */
typedef struct rs_figure_opts {
    double width;       /* the width the figure is shown at, points (> 0) */
    double text;        /* its smallest text, points (RS_FIGURE_TEXT_PT if 0) */
    int transparent;    /* 1: no background; 0: the theme's panel colour (white in the light theme) */
    unsigned hide;      /* RS_HIDE_* bits (view.h) the figure leaves out, besides the view's own */
    unsigned show;      /* RS_HIDE_* bits it draws even where the view (a lesson's) hides them */
    double line_width;  /* its line widths times this (0: 1) */
} rs_figure_opts;

#define RS_FIGURE_TEXT_PT 10.0 /* a figure's smallest text, points: a slide's body text */
#define RS_FIGURE_DPI 300.0    /* a figure's PNG: pixels per inch unless a scale is given */
#define RS_FIGURE_WIDTH_PT (9 / 2.54 * 72) /* a figure's width unless one is given: 9 cm */

/* A length for --width: a number and its unit, "9cm", "90mm", "3.5in",
 * "400pt" (a bare number is points). Returns 1 and *pt, the length in
 * points (72 a inch), if it is one from 1 cm to 1 m; 0 otherwise. */
int rs_export_length_parse(const char *s, double *pt);

/* A list for --hide and --show: names from captions, numbers, grid, ground,
 * names, separated by commas. Returns 1 and the RS_HIDE_* bits in *bits,
 * or 0 (and the first unknown name in bad, up to n bytes). */
int rs_export_hide_parse(const char *s, unsigned *bits, char *bad, size_t n);

/* The default page size for a panel: 1280 × 720 for the whole window, 800 × 600 for one panel. */
void rs_export_default_size(int panel, double *w, double *h);

/* Where a single panel goes on a page of w × h units (without a caption):
 * inset by the window's gap between panels. */
rs_rect rs_export_panel_rect(double w, double h);

/* The name of page `index` (0-based) of a sequence written to path: the
 * extension kept, "-0001" (index + 1, at least four digits) before it:
 * "out/frame.png" → "out/frame-0001.png". */
void rs_export_numbered(const char *path, int index, char *buf, size_t n);

/* What an earlier, longer sequence to the same path left beyond `count`
 * files: removes every file of path's folder named as rs_export_numbered
 * names page count or later (STEM-NNNN.EXT, the same stem and extension,
 * no other name) that is a regular file and may be replaced (rs_file_check:
 * never an input, a read-only one only with force), so that the files of
 * this pattern are the sequence just written and nothing older. Returns how
 * many were removed; the lowest-numbered one it did not remove is named in
 * left (else left is ""). */
int rs_export_remove_stale(const char *path, int count, int force, char *left, size_t n);

typedef struct rs_export rs_export;

/* Starts an export to path. Returns RS_OK and *out, or the error
 * (RS_ERR_IO "cannot write: <reason>" with e->file = path; RS_ERR_USAGE for a
 * size or scale cairo cannot make) and *out = NULL. A PDF file (or the one
 * file of a single page) is opened here, so an unwritable path fails before
 * any drawing. */
rs_status rs_export_open(rs_export **out, const rs_export_opts *o, const char *path, rs_error *e);

/* Makes every page of x a figure (rs_figure_opts) of its one panel, from
 * the next page on; RS_ERR_USAGE for the whole window. */
rs_status rs_export_figure(rs_export *x, const rs_figure_opts *f, rs_error *e);

/* Draws v as the next page: the panel, or the whole window, and, when
 * caption is not NULL, that text (pango markup) in a band along the bottom
 * of the page, wrapped to its width. A second page of a non-sequence is an
 * RS_ERR_USAGE. On any error the whole export is abandoned (nothing will be
 * left behind) and the caller still calls rs_export_close or _discard. */
rs_status rs_export_page(rs_export *x, const rs_view *v, const char *caption, rs_error *e);

/* Makes the pages a comparison (raystep export --left … --right …): the
 * view given to rs_export_page on the left half of the page, `right` on
 * the right half (each with a snapshot of its own in ->snap: a view's
 * filled from its core is one a thread, rs_view_snap), each under
 * its title (plain text), with diff's pixels whose colour, object or hit
 * differs marked on both pictures. right and diff are read when the page
 * is drawn. RS_ERR_USAGE for a figure or a sequence. */
struct rs_cmp;
rs_status rs_export_pair(rs_export *x, const rs_view *right, const char *left_title,
                         const char *right_title, const struct rs_cmp *diff, rs_error *e);

/* Makes the equations panel of every page show object k's lines alone
 * (with the pixel's own and the outcome); k is 0-based as the panels
 * number the objects, −1 (the default) every object. */
void rs_export_object(rs_export *x, int k);

/* A GIF's frame rate, frames a second (0.5 to 50; the default 2), kept to
 * the hundredths of a second a GIF's delays are counted in. Before the
 * first page; nothing for the other formats. */
void rs_export_fps(rs_export *x, double fps);

/* Draws v as the next page of a slide deck: the title along the top, the
 * window under it and, in a band along the bottom, `text` (plain UTF-8,
 * up to RS_EXPORT_SLIDE_TEXT bytes) from byte *from on. The title strip
 * and the band have heights fixed by the page's size alone, so that the
 * panels are in one place on every page; the text's type gets smaller to
 * fit the band (down to 0.6 of its size), and what still does not fit is
 * left, in whole lines, for the next page: *from is set past what was
 * drawn (to the text's end when all of it was), and the caller draws the
 * same step again while *from is short of it. Errors as rs_export_page. */
#define RS_EXPORT_SLIDE_TEXT 8192
rs_status rs_export_slide(rs_export *x, const rs_view *v, const char *title, const char *text,
                          size_t *from, rs_error *e);

/* Lays the pages' text out as the window does, hinted to the pixels, so
 * that a PNG of the window's size is the window's picture (Ctrl+S); every
 * other export is laid out unhinted, alike in every format and at every
 * scale (text.h, rs_text_unhinted). */
void rs_export_as_window(rs_export *x);

/* Sets the PDF's title (document information) before rs_export_close;
 * nothing for the other formats. */
void rs_export_title(rs_export *x, const char *title);

/* Asks for a layout report of the page (draw/layout_report.h) in file
 * path, written with the page and named with it at rs_export_close; the
 * file is opened here, so an unwritable path fails before any drawing.
 * One page only: a sequence is an RS_ERR_USAGE. Errors as rs_export_open. */
rs_status rs_export_report_to(rs_export *x, const char *path, rs_error *e);

/* The state (base/state.h's line form) the pages drawn from now on carry:
 * a PNG in a text chunk, an SVG in a metadata element, a PDF (the first
 * state given) in its keywords (base/state_embed.h). NULL: none. */
void rs_export_state(rs_export *x, const char *state);

int rs_export_count(const rs_export *x);          /* pages drawn so far */
int rs_export_named(const rs_export *x);          /* files of a sequence that have taken their names */
const char *rs_export_path(const rs_export *x);   /* the file of the last page drawn, as it will be named */

/* Finishes the export: every file takes its name, or, if any page failed or
 * a rename fails, none of the last batch does (its files already renamed
 * are removed again) and the first error is returned. Frees x. */
rs_status rs_export_close(rs_export *x, rs_error *e);

/* Abandons an export: removes every temporary file, frees x (the files of
 * batches already named, rs_export_named, stay). */
void rs_export_discard(rs_export *x);

#endif
