/*
 * text.h — draw: text with pango, sized for a projector.
 *
 * All panel text goes through here: DejaVu Sans for labels, DejaVu Sans Mono
 * for code and numbers, pango markup for <sub>scripts</sub>, <b>old</b> and
 * colour, and U+20D7 (combining arrow above) for vectors. One PangoLayout is
 * kept per cairo_t (as cairo user data) and reused by every call, so a frame
 * does not create and destroy a layout per label.
 */
#ifndef RS_DRAW_TEXT_H
#define RS_DRAW_TEXT_H

#include <stddef.h>

#include <pango/pangocairo.h>

#include "draw/view.h"

typedef enum rs_font {
    RS_FONT_SANS, /* DejaVu Sans: labels, titles, prose */
    RS_FONT_MONO  /* DejaVu Sans Mono: code and aligned numbers */
} rs_font;

/* The panel's text size in logical units: grows with the panel (so a larger
 * window or projector keeps the same proportions), times v->font_scale. */
double rs_text_em(rs_rect r, const rs_view *v);

/* The window's text sizes, alike in every panel so that titles and text
 * scale together: v->window_em (or, for a panel drawn alone, panel r's em)
 * times v->font_scale; the body text is 0.82 of it, a title 0.95. No text of
 * the code, equations, picture and status is set smaller than the body. */
double rs_text_window_em(rs_rect r, const rs_view *v);
double rs_text_body(rs_rect r, const rs_view *v);

/* The em of a window of w × h units, before the font scale: what
 * rs_draw_window sets as v->window_em. */
double rs_text_em_of_window(double w, double h);

/* A subscript in markup. Pango's <sub> sizes its text by a font scale
 * that pango 1.50 takes in device units, so that under cairo_scale (a PNG
 * at --scale 4, a figure at 300 dpi) a subscript digit came out four times
 * too large; a relative size and a baseline shift are the same at every
 * scale and on every surface. 70 % is the size <sub> gives DejaVu Sans at
 * scale 1 (the same ink and line), so the window looks as before. */
#define RS_SUB "<span size=\"70%\" baseline_shift=\"subscript\">"
#define RS_SUB_END "</span>"

/* Lays the text drawn on cr out from unhinted metrics and outlines, as a
 * PDF or SVG does: an image surface would otherwise round each glyph's
 * advance to its pixels, so that a label's width, and from it where it
 * goes and where a line breaks, would differ between the PNG, the SVG and
 * the PDF of the same step, and between a PNG's scales. Every page of an
 * export is drawn so (the window keeps the hinting that suits a screen). */
void rs_text_unhinted(cairo_t *cr);

/* How a layout is set beyond its text, face and size, in pango's units
 * (PANGO_SCALE to a logical unit), as pango_layout_set_width, _indent,
 * _wrap, _ellipsize and _tabs take them. */
#define RS_TEXT_TABS 4
typedef struct rs_text_set {
    int width;                             /* -1: one line, not wrapped */
    int indent;                            /* of the first line; negative: the others hang */
    PangoWrapMode wrap;
    PangoEllipsizeMode ellipsize;
    int ntabs;                             /* tab stops, up to RS_TEXT_TABS; 0: pango's default */
    PangoTabAlign tab_align[RS_TEXT_TABS];
    int tab_at[RS_TEXT_TABS];
} rs_text_set;

/* Pango's defaults: one line, word wrap, no ellipsis, no indent or tabs. */
extern const rs_text_set rs_text_defaults;

/* A layout of markup (or plain text if markup is 0) in font f at px logical
 * units, set as `how` says (NULL: rs_text_defaults), kept by cr for the next
 * time the same text is asked for set the same way, so that it is neither
 * shaped nor laid out again; owned by cr, valid until the next call on the
 * same cr. Returns NULL only if pango cannot make a layout. */
PangoLayout *rs_text_layout_set(cairo_t *cr, rs_font f, double px, const char *text, int markup,
                                const rs_text_set *how);

/* rs_text_layout_set with the defaults, which a caller may then change with
 * pango's setters (it is laid out again then, each frame). */
PangoLayout *rs_text_layout(cairo_t *cr, rs_font f, double px, const char *text, int markup);

/* The same, laid out from unhinted metrics in a context of its own (no
 * cr): a measure that is the same on every surface and at every scale.
 * Kept for the life of the process; valid until the next call. */
PangoLayout *rs_text_layout_unhinted(rs_font f, double px, const char *text, int markup, const rs_text_set *how);

/* Logical size of a layout in cairo units. */
void rs_text_extent(PangoLayout *l, double *w, double *h);

/* Draws markup in font f at px with its top at y and its left edge at
 * x − ax·width (ax 0 left, 0.5 centred, 1 right aligned) in colour rgb.
 * Returns the width drawn. */
double rs_text(cairo_t *cr, rs_font f, double px, double x, double y, double ax, uint32_t rgb,
               const char *markup);

/* Like rs_text, on a rounded box of colour box (alpha box_alpha) so that the
 * label stays legible over lines; the box is centred at (x, y). A layout
 * report records it as a label. */
void rs_text_label(cairo_t *cr, rs_font f, double px, double x, double y, uint32_t rgb,
                   uint32_t box, double box_alpha, const char *markup);

/* Shows layout l at the current point, as pango_cairo_show_layout does; every
 * panel shows its text through here, so that an audit and a layout report
 * (layout_report.h) attached to cr can see it. */
void rs_text_show(cairo_t *cr, PangoLayout *l);

/* A check that no text is cut: attached to a cairo_t, it measures every text
 * shown through rs_text_show against the clip in force (the text's box) and
 * counts the texts whose ink leaves it by more than half a unit. */
typedef struct rs_text_audit {
    int shown;         /* texts shown */
    int clipped;       /* of which cut by their box */
    char first[200];   /* the first text cut, as plain text */
    double box[4];     /* its box: x, y, w, h */
    double ink[4];     /* and its ink */
} rs_text_audit;

/* Attaches audit a to cr (NULL detaches); a must outlive the drawing. */
void rs_text_audit_attach(cairo_t *cr, rs_text_audit *a);

/* Escapes &, <, > and quotes of text for pango markup into buf (n bytes,
 * always NUL-terminated; truncated text is cut at a character boundary). */
void rs_text_escape(const char *text, char *buf, size_t n);

/* A copy of text (plain or markup) with the lecture's names of more than one
 * word in English and in lang ("the initial vector", "Vetor Inicial",
 * "vetores-deslocamento", "tela virtual") joined by no-break spaces and
 * hyphens, so that a wrapped line never ends inside one (text_terms.c).
 * The caller frees it; NULL if text is NULL or memory ran out. */
char *rs_text_keep_terms(rs_lang lang, const char *text);

/* Appends printf-formatted text to buf (n bytes) at its current end. */
void rs_text_cat(char *buf, size_t n, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Round-off noise: a value this small relative to the numbers it is read
 * with (2.2e-12 of the largest) is what cancellation leaves of a zero. */
#define RS_TEXT_NOISE 2.2e-12

/* v, or 0 if |v| ≤ RS_TEXT_NOISE·scale: −4.441e-16 beside 5.152 and 3.587
 * reads as the 0 it is; the exact value stays in the tooltip. */
double rs_text_denoise(double v, double scale);

/* Formats v with `digits` significant digits for the panels: no "-0", "∞"
 * and "NaN" spelled out, a proper minus sign (U+2212), powers of ten as
 * "×10⁻⁶"; a number of 10^digits or more up to 10¹⁵ keeps all its integer
 * digits and its first decimal (1000020, not 1×10⁶). */
void rs_text_num(double v, int digits, char *buf, size_t n);

/* 10 to the power k with superscript digits, "10⁻¹²" ("1" for k = 0): the
 * one notation for powers of ten in what the panels and charts show. */
void rs_text_pow10(int k, char *buf, size_t n);

/* Digits printed by C (printf's "%.17g", the core's numbers: "-1.5e-06")
 * as the panels write numbers in language lang: a real minus (U+2212), the
 * language's decimal separator, a power of ten as "×10⁻⁶"; into buf (n
 * bytes). */
void rs_text_digits(rs_lang lang, const char *raw, char *buf, size_t n);

#endif
