/*
 * code_internal.h — draw: private to the code panel; what its files share.
 *
 * The listing (code_listing.c) and the stepper's place in it (code_mark.c)
 * are public, in layout.h. To draw them the panel (panel_code.c) turns every
 * listing line into markup (code_markup.c), adds the watch lines
 * (code_watch.c), finds the text size at which they all fit (code_layout.c)
 * and draws them a block at a time.
 */
#ifndef RS_DRAW_CODE_INTERNAL_H
#define RS_DRAW_CODE_INTERNAL_H

#include "draw/layout.h"
#include "draw/text.h"

/* One block of the panel: a line of markup in a font at a size, wrapped at
 * the panel's width with a hanging indent, so that no text is ever cut. */
typedef struct code_item {
    char markup[1024];
    rs_font font;
    double size;  /* times the panel's text size */
    uint32_t rgb;
    int line;     /* listing line, −1 for the watch lines */
    double gap;   /* space above, times the line height */
    double h;     /* measured height */
} code_item;

/* ---- a listing line as markup (code_markup.c) ------------------------------- */

/* Line as markup for theme t into out (n bytes), its plain text unchanged. */
void rs_code_markup(const char *line, const rs_theme *t, char *out, size_t n);

/* ---- the watch lines (code_watch.c) ------------------------------------------ */

/* Fills it with the watch lines of v's stepper (not NULL) in theme t;
 * returns how many (7). */
int rs_code_watch(const rs_view *v, const rs_theme *t, code_item *it);

/* ---- the layout of the blocks (code_layout.c) ------------------------------- */

/* The layout of item it at text size px, wrapped at width w. */
PangoLayout *rs_code_item_layout(cairo_t *cr, const code_item *it, double px, double w);

/* The text size the panel's blocks are drawn at and where they go. */
typedef struct code_fit {
    double px; /* text size */
    double x0; /* left edge of the text, past the line numbers' gutter */
    double w;  /* width the text wraps at */
} code_fit;

/* The text size at which the n items it (the listing c first) fit content
 * rectangle in of panel r, with each item's height measured into it->h. */
code_fit rs_code_fit(cairo_t *cr, rs_rect r, rs_rect in, const rs_view *v, const rs_theme *t, const rs_code *c,
                     code_item *it, int n);

#endif
