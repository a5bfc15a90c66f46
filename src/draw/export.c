/*
 * export.c — draw: pages of the debugger as PNG, SVG or PDF files.
 *
 * One page is drawn by draw_page() onto whatever surface the format calls
 * for; the formats differ only in how a page's surface is made and
 * finished. Files of a sequence are kept under their temporary names in
 * x->files until rs_export_close renames them all, or until
 * RS_EXPORT_STAGED of them are, when that batch takes its names. A page
 * may also be a figure (its size and text worked out by export_figure.c)
 * or a lesson's slide (a title strip and a narration band of fixed
 * heights, slide_frame()).
 */
#include "draw/export.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "draw/diff_map.h"
#include "draw/export_figure.h"
#include "draw/export_state.h"
#include "draw/file.h"
#include "draw/gif.h"
#include "draw/layout.h"
#include "draw/layout_report.h"
#include "draw/text.h"

#define MAX_SIDE 16384.0 /* cairo's largest image surface side, in device pixels */

struct rs_export {
    rs_export_opts o;
    char *path;
    rs_file files[RS_EXPORT_STAGED]; /* finished files of a PNG or SVG sequence not yet named, in page order */
    int nfiles;
    int named;           /* files of earlier batches, already under their names */
    rs_file next;        /* the file the next PNG or SVG page goes to, once opened */
    int have_next;
    rs_file pdf;         /* the PDF file, open for the whole export */
    int have_pdf;
    cairo_surface_t *doc; /* the PDF surface, all pages */
    int pages;
    int figure;          /* 1: every page is a figure of its panel (rs_export_figure) */
    rs_figure_opts fig;
    rs_figure_fit fit;   /* the last page's, which a sequence's later pages keep */
    int hinted;          /* 1: text hinted as the window's (rs_export_as_window) */
    rs_file report;      /* the page's layout report (rs_export_report_to), once opened */
    int have_report;     /* 1 while it is open, before the page */
    int report_done;     /* 1 once the page's report is written, to be named with the page */
    int failed;          /* a page failed: nothing may take its name */
    int object;          /* the equations panel's one object (rs_export_object), −1: all */
    rs_file giff;        /* a GIF's file, open for the whole export */
    int have_gif;
    rs_gif *gif;         /* its encoder, once the file is open */
    int delay_cs;        /* a GIF frame's time, in hundredths of a second (rs_export_fps) */
    char last[4096];     /* name of the last page's file */
    const rs_view *pair; /* the next page's right half (rs_export_pair), or NULL */
    const rs_cmp *pair_diff;
    char pair_title[2][256];
    char *state;         /* the state the next pages carry (rs_export_state), or NULL */
    int pdf_state;       /* 1 once the PDF's keywords hold a state */
};

static const char *const format_names[RS_FORMAT_COUNT] = {"png", "svg", "pdf", "gif"};

int rs_format_parse(const char *name)
{
    for (int f = 0; name && f < RS_FORMAT_COUNT; f++)
        if (strcasecmp(name, format_names[f]) == 0)
            return f;
    return -1;
}

const char *rs_format_name(rs_format f) { return f >= 0 && f < RS_FORMAT_COUNT ? format_names[f] : "?"; }

/* The extension of path's last component ("png" of "a.b/c.png"), or NULL. */
static const char *extension(const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    const char *dot = strrchr(base, '.');
    return dot && dot != base ? dot + 1 : NULL;
}

int rs_format_of_path(const char *path)
{
    const char *ext = extension(path);
    return ext ? rs_format_parse(ext) : -1;
}

int rs_export_panel_parse(const char *name)
{
    static const char *const names[] = {"image", "schematic", "code", "equations"};
    static const int panels[] = {RS_PANEL_IMAGE, RS_PANEL_SCHEMATIC, RS_PANEL_CODE,
                                 RS_PANEL_EQUATIONS};
    if (name && strcmp(name, "all") == 0)
        return RS_EXPORT_ALL;
    for (int i = 0; name && i < 4; i++)
        if (strcmp(name, names[i]) == 0)
            return panels[i];
    return -2;
}

void rs_export_default_size(int panel, double *w, double *h)
{
    *w = panel == RS_EXPORT_ALL ? 1280 : 800;
    *h = panel == RS_EXPORT_ALL ? 720 : 600;
}

void rs_export_numbered(const char *path, int index, char *buf, size_t n)
{
    const char *ext = extension(path);
    const int stem = ext ? (int)(ext - 1 - path) : (int)strlen(path);
    snprintf(buf, n, "%.*s-%04d%s%s", stem, path, index + 1, ext ? "." : "", ext ? ext : "");
}

/* The number of a numbered name "STEM-NNNN.EXT" of base (its last path
 * component, stem_n bytes of stem then ext), as rs_export_numbered writes
 * it: four digits or more, no leading zero beyond four; −1 if name is not
 * one. */
static long numbered_index(const char *name, const char *base, size_t stem_n, const char *ext)
{
    if (strncmp(name, base, stem_n) != 0 || name[stem_n] != '-')
        return -1;
    const char *d = name + stem_n + 1, *p = d;
    long v = 0;
    while (*p >= '0' && *p <= '9' && v <= INT_MAX)
        v = v * 10 + (*p++ - '0');
    const size_t digits = (size_t)(p - d);
    if (digits < 4 || (digits > 4 && *d == '0') || v > INT_MAX)
        return -1;
    if (ext ? (*p != '.' || strcmp(p + 1, ext) != 0) : *p != '\0')
        return -1;
    return v;
}

int rs_export_remove_stale(const char *path, int count, int force, char *left, size_t n)
{
    const char *slash = strrchr(path, '/'), *ext = extension(path);
    const char *base = slash ? slash + 1 : path;
    const size_t stem_n = ext ? (size_t)(ext - 1 - base) : strlen(base);
    char dir[4096], name[sizeof dir + 256];
    snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - path + 1) : 1, slash ? path : ".");
    if (n)
        left[0] = '\0';
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    int removed = 0;
    long first_left = LONG_MAX;
    const struct dirent *de;
    while ((de = readdir(d)) != NULL) {
        const long k = numbered_index(de->d_name, base, stem_n, ext);
        if (k <= count)
            continue;
        snprintf(name, sizeof name, "%s%s", slash ? dir : "", de->d_name);
        struct stat sb;
        rs_error e;
        if (lstat(name, &sb) == 0 && S_ISREG(sb.st_mode) && rs_file_check(name, force, &e) == RS_OK &&
            unlink(name) == 0) {
            removed++;
        } else if (k < first_left) {
            first_left = k;
            snprintf(left, n, "%s", name);
        }
    }
    closedir(d);
    return removed;
}

/* ---- drawing a page ------------------------------------------------------------ */

/* The caption band: the text wrapped to the page's width along the page's
 * bottom, at most MAX_CAPTION of the page's height (the text gets smaller
 * until it fits, down to a legible minimum, and is clipped below that).
 * Draws it and returns its height (0 without a caption). */
#define MAX_CAPTION 0.4
#define MIN_CAPTION_EM 9.0
static double caption_band(cairo_t *cr, const rs_export_opts *o, const rs_view *v,
                           const char *caption)
{
    if (!caption || !*caption)
        return 0;
    const rs_theme *t = rs_theme_get(v->theme);
    double em = fmax(12, fmin(o->w / 48, o->h / 24)) * (v->font_scale > 0 ? v->font_scale : 1);
    PangoLayout *l = NULL;
    double pad, th;
    for (;;) {
        pad = em * 0.8;
        l = rs_text_layout(cr, RS_FONT_SANS, em, caption, 1);
        if (!l)
            return 0;
        pango_layout_set_width(l, (int)((o->w - 2 * pad) * PANGO_SCALE));
        pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
        rs_text_extent(l, NULL, &th);
        if (th + 2 * pad <= o->h * MAX_CAPTION || em <= MIN_CAPTION_EM)
            break;
        em = fmax(MIN_CAPTION_EM, em * 0.9);
    }
    const double band = fmin(th + 2 * pad, o->h * MAX_CAPTION);
    cairo_save(cr);
    cairo_rectangle(cr, 0, o->h - band, o->w, band);
    cairo_clip(cr);
    rs_theme_rgb(cr, t->border);
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, pad, o->h - band + 0.5);
    cairo_line_to(cr, o->w - pad, o->h - band + 0.5);
    cairo_stroke(cr);
    rs_theme_rgb(cr, t->fg);
    cairo_move_to(cr, pad, o->h - band + pad);
    rs_layout_report_panel(cr, "caption", (rs_rect){0, o->h - band, o->w, band});
    rs_text_show(cr, l);
    cairo_restore(cr);
    return band;
}

rs_rect rs_export_panel_rect(double w, double h)
{
    const double g = fmax(4, fmin(w, h) / 160); /* the window's gap between panels */
    const rs_rect r = {g, g, w - 2 * g, h - 2 * g};
    return r;
}

/* ---- a lesson's slides ----------------------------------------------------------- */

/* What a slide draws besides the window: the lesson's title along the top
 * and its narration from byte `from` in a band along the bottom, both of a
 * height fixed by the page's size alone, so that the panels keep one place
 * on every page; `to` is where the narration drawn ends (a longer one goes
 * on from there on the next page), `top` the title strip's height. */
typedef struct page_slide {
    const char *title;
    const char *text;  /* plain UTF-8 */
    size_t from, to;
    double top;
} page_slide;

/* How a page is drawn, when it is not a plain one. */
typedef struct page_how {
    const rs_figure_fit *fit; /* a figure's, or NULL */
    page_slide *slide;        /* a slide's, or NULL */
    int hinted;               /* 1: text hinted as the window's (rs_export_as_window) */
    int object;               /* the equations panel's one object (rs_export_object), −1: all */
    const rs_view *pair;      /* a comparison's right half (rs_export_pair, snapped), or NULL */
    const rs_figure_fit *fit_pair; /* a comparison of figures: the right's fit (fit the left's) */
    const rs_cmp *diff;       /* its differences */
    const char *titles[2];
} page_how;

#define SLIDE_BAND 0.2     /* the narration's band: a fifth of the page's height */
#define SLIDE_MIN_TYPE 0.6 /* its type gets smaller to fit, down to this much of its size */

/* The size of a slide's type: the caption's. */
static double slide_em(const rs_export_opts *o, const rs_view *v)
{
    return fmax(12, fmin(o->w / 48, o->h / 24)) * (v->font_scale > 0 ? v->font_scale : 1);
}

/* The narration of s from s->from in a layout of width w at px, or NULL. */
static PangoLayout *narration_layout(cairo_t *cr, const page_slide *s, double px, double w)
{
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, s->text + s->from, 0);
    if (l) {
        pango_layout_set_width(l, (int)(w * PANGO_SCALE));
        pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
    }
    return l;
}

/* Draws a slide's title strip and narration band (page_slide) and returns
 * the band's height; sets s->top and s->to. The narration's type gets
 * smaller until it fits the band, down to SLIDE_MIN_TYPE of its size;
 * what still does not fit is left, whole lines of it, for the next page. */
static double slide_frame(cairo_t *cr, const rs_export_opts *o, const rs_view *v, page_slide *s)
{
    const rs_theme *t = rs_theme_get(v->theme);
    const double em = slide_em(o, v), pad = em * 0.6;
    const double band = round(o->h * SLIDE_BAND);
    s->top = round(em * 1.25 + pad * 2);
    /* the title: the lesson's (a slide tool numbers the pages itself) */
    cairo_save(cr);
    cairo_rectangle(cr, 0, 0, o->w, s->top);
    cairo_clip(cr);
    rs_layout_report_panel(cr, "title", (rs_rect){0, 0, o->w, s->top});
    const rs_text_role was = rs_layout_report_role(cr, RS_TEXT_TITLE);
    char m[600];
    rs_text_escape(s->title ? s->title : "", m + 3, sizeof m - 8);
    memcpy(m, "<b>", 3);
    strcat(m, "</b>");
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, em, m, 1);
    if (l) {
        pango_layout_set_width(l, (int)(fmax(em, o->w - 2 * pad) * PANGO_SCALE));
        pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
        rs_theme_rgb(cr, t->title);
        cairo_move_to(cr, pad, pad);
        rs_text_show(cr, l);
    }
    rs_layout_report_role(cr, was);
    cairo_restore(cr);
    /* the narration */
    s->to = s->from;
    cairo_save(cr);
    cairo_rectangle(cr, 0, o->h - band, o->w, band);
    cairo_clip(cr);
    rs_layout_report_panel(cr, "caption", (rs_rect){0, o->h - band, o->w, band});
    rs_theme_rgb(cr, t->border);
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, pad, o->h - band + 0.5);
    cairo_line_to(cr, o->w - pad, o->h - band + 0.5);
    cairo_stroke(cr);
    const double room = band - 2 * pad, w = o->w - 2 * pad;
    double px = em, th = 0;
    for (;;) {
        l = narration_layout(cr, s, px, w);
        rs_text_extent(l, NULL, &th);
        if (!l || th <= room || px <= em * SLIDE_MIN_TYPE)
            break;
        px = fmax(em * SLIDE_MIN_TYPE, px * 0.92);
    }
    s->to = strlen(s->text);
    if (l && th > room) { /* the lines that fit (one at least); the rest on the next page */
        PangoLayoutIter *it = pango_layout_get_iter(l);
        int n = 0;
        do {
            PangoRectangle r;
            pango_layout_iter_get_line_extents(it, NULL, &r);
            if (n > 0 && (double)(r.y + r.height) / PANGO_SCALE > room) {
                s->to = s->from + (size_t)pango_layout_iter_get_index(it);
                break;
            }
            n++;
        } while (pango_layout_iter_next_line(it));
        pango_layout_iter_free(it);
        char part[RS_EXPORT_SLIDE_TEXT];
        snprintf(part, sizeof part, "%.*s", (int)(s->to - s->from), s->text + s->from);
        l = rs_text_layout(cr, RS_FONT_SANS, px, part, 0);
        if (l) {
            pango_layout_set_width(l, (int)(w * PANGO_SCALE));
            pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
        }
    }
    if (l) {
        rs_theme_rgb(cr, t->fg);
        cairo_move_to(cr, pad, o->h - band + pad);
        rs_text_show(cr, l);
    }
    cairo_restore(cr);
    return band;
}

/* Draws a figure's page (o->w × o->h is fit's size): the background, or
 * none, and the panel without its card, moved so that the part of it the
 * fit crops to lies on the page. The layout report names the page the
 * panel's box, since the page is all the figure shows of it. */
static void draw_figure(cairo_t *cr, const rs_export_opts *o, rs_view *v, const rs_figure_fit *fit)
{
    if (!fit->transparent) {
        rs_theme_rgb(cr, rs_theme_get(v->theme)->panel);
        cairo_paint(cr);
    }
    rs_export_figure_view(v, fit->g, fit->em);
    cairo_save(cr);
    cairo_translate(cr, -fit->x, -fit->y);
    rs_layout_report_panel(cr, rs_layout_panel_name(o->panel), (rs_rect){fit->x, fit->y, fit->w, fit->h});
    rs_export_figure_draw(cr, o->panel, fit->panel, v);
    cairo_restore(cr);
}

/* Draws one page at the origin, o->w × o->h logical units: the background,
 * the panel (or the window) and the caption. The view is copied so that
 * what belongs to a live window (pointer, key help, the quit question, the
 * frame time, the "? keys" hint) stays out. */
static rs_view page_view(const rs_view *v0, double device_scale)
{
    rs_view v = *v0;
    v.device_scale = device_scale;
    v.hover = 0;
    v.show_help = 0;
    v.confirm_quit = 0;
    v.page = 1;
    v.frame_ms = -1;
    rs_view_clamp(&v); /* a view from a lesson or the options is drawn within its ranges */
    return v;
}

/* The window, or the one panel, on w × h units at the origin. */
static void draw_body(cairo_t *cr, const rs_export_opts *o, double w, double h, const rs_view *v,
                      const page_how *how)
{
    if (o->panel == RS_EXPORT_ALL) {
        rs_draw_window(cr, w, h, v);
        return;
    }
    const rs_rect r = rs_export_panel_rect(w, h);
    rs_layout_report_panel(cr, rs_layout_panel_name(o->panel), r);
    switch (o->panel) {
    case RS_PANEL_IMAGE: rs_draw_image(cr, r, v); break;
    case RS_PANEL_SCHEMATIC: rs_draw_schematic(cr, r, v); break;
    case RS_PANEL_CODE: rs_draw_code(cr, r, v); break;
    default: rs_draw_equations_page(cr, r, v, how->object); break;
    }
}

/* A comparison's page (rs_export_pair): each half a window or panel under
 * its side's title, the differing pixels marked on both pictures. Only
 * what the eye can see differ is marked (colour, object, hit or miss): a
 * hit point that moves alone is in the map of `raystep compare -o`. */
static void draw_pair(cairo_t *cr, const rs_export_opts *o, const rs_view *left, double h,
                      const page_how *how)
{
    const double half = o->w / 2, em = 0.8 * rs_text_em((rs_rect){0, 0, half, h}, left);
    const double band = 2.2 * em;
    const unsigned marked = RS_CMP_COLOUR | RS_CMP_OBJECT | RS_CMP_HIT;
    /* a long list of settings sets both titles smaller, down to 60 %, so
     * that each keeps to its half; past that its end is ellipsised */
    const double room = half - 1.6 * em;
    double tpx = em;
    for (int i = 0; i < 2; i++) {
        char title[600], esc[512];
        double tw;
        rs_text_escape(how->titles[i], esc, sizeof esc);
        snprintf(title, sizeof title, "<b>%s</b>", esc);
        rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, em, title, 1), &tw, NULL);
        if (tw > room)
            tpx = fmin(tpx, fmax(0.6 * em, em * room / tw));
    }
    for (int i = 0; i < 2; i++) {
        const rs_view v = page_view(i ? how->pair : left, left->device_scale);
        const rs_theme *t = rs_theme_get(v.theme);
        char title[600], esc[512];
        rs_text_escape(how->titles[i], esc, sizeof esc);
        snprintf(title, sizeof title, "<b>%s</b>", esc);
        cairo_save(cr);
        cairo_translate(cr, i * half, 0);
        PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, tpx, title, 1);
        if (l) {
            pango_layout_set_width(l, (int)(room * PANGO_SCALE));
            pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
            rs_theme_rgb(cr, t->fg);
            cairo_move_to(cr, 0.8 * em, 0.6 * em + (em - tpx) * 0.6);
            rs_text_show(cr, l);
        }
        cairo_translate(cr, 0, band);
        draw_body(cr, o, half, h - band, &v, how);
        rs_rect r = {0, 0, 0, 0}, pic;
        double cell;
        if (o->panel == RS_EXPORT_ALL)
            r = rs_layout_view_panel(&v, half, h - band, RS_PANEL_IMAGE);
        else if (o->panel == RS_PANEL_IMAGE)
            r = rs_export_panel_rect(half, h - band);
        if (r.w > 0 && rs_image_place(&v, r, &pic, &cell)) {
            cairo_rectangle(cr, pic.x, pic.y, pic.w, pic.h);
            cairo_clip(cr);
            /* the kinds never share a pixel, so each fill takes the alpha
             * itself (a group, painted with it, leaks in cairo 1.16's SVG) */
            rs_diff_map_marks(cr, how->diff, marked, pic.x, pic.y, cell, 0.6);
            /* outlined too, so that a mark shows on a pixel of its own colour */
            rs_diff_map_outline(cr, how->diff, marked, pic.x, pic.y, cell, t->fg,
                                fmax(cell * 0.12, 0.5 / (v.device_scale > 0 ? v.device_scale : 1)));
        }
        cairo_restore(cr);
    }
}

/* The band a comparison of figures gives each title: its text the
 * figure's smallest, on two lines at most. */
#define FIGURE_TITLE_BAND 3.0 /* the band's height, in the title's text sizes */
static double figure_title_band(const rs_figure_opts *g)
{
    return FIGURE_TITLE_BAND * (g->text > 0 ? g->text : RS_FIGURE_TEXT_PT);
}

/* A comparison of figures (rs_export_pair with rs_export_figure): the two
 * figures side by side, each the width of its own fit, each under its
 * side's title. The differing pixels are not marked: a figure shows the
 * panel as the slide will, and the map (`raystep compare -o`) marks them. */
static void draw_figure_pair(cairo_t *cr, const rs_export_opts *o, const rs_view *left, const page_how *how)
{
    const rs_figure_fit *fit[2] = {how->fit, how->fit_pair};
    const double band = figure_title_band(fit[0]->g), pt = band / FIGURE_TITLE_BAND;
    double x = 0;
    for (int i = 0; i < 2; i++) {
        rs_view v = i ? page_view(how->pair, left->device_scale) : *left;
        const rs_theme *t = rs_theme_get(v.theme);
        rs_export_opts fo = *o;
        fo.w = fit[i]->w;
        fo.h = fit[i]->h;
        cairo_save(cr);
        cairo_translate(cr, x, 0);
        cairo_rectangle(cr, 0, 0, fit[i]->w, o->h);
        cairo_clip(cr);
        cairo_save(cr);
        cairo_translate(cr, 0, band);
        draw_figure(cr, &fo, &v, fit[i]); /* its background fills the half, the band too */
        cairo_restore(cr);
        char title[600], esc[512];
        rs_text_escape(how->titles[i], esc, sizeof esc);
        snprintf(title, sizeof title, "<b>%s</b>", esc);
        PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, pt, title, 1);
        if (l) { /* wrapped to the figure's width, the rest of a third line ellipsised */
            pango_layout_set_width(l, (int)(fmax(fit[i]->w - 0.8 * pt, pt) * PANGO_SCALE));
            pango_layout_set_height(l, -2);
            pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
            rs_theme_rgb(cr, t->fg);
            cairo_move_to(cr, 0.4 * pt, 0.3 * pt);
            rs_text_show(cr, l);
        }
        cairo_restore(cr);
        x += fit[i]->w;
    }
}

static void draw_page(cairo_t *cr, const rs_export_opts *o, const rs_view *v0, double device_scale,
                      const char *caption, rs_layout_report *rep, const page_how *how)
{
    const rs_figure_fit *fit = how ? how->fit : NULL;
    rs_layout_report_attach(cr, rep);
    if (!(how && how->hinted))
        rs_text_unhinted(cr); /* one layout in every format and at every scale */
    rs_view v = page_view(v0, device_scale);
    const rs_theme *t = rs_theme_get(v.theme);
    if (fit) {
        if (how->pair)
            draw_figure_pair(cr, o, &v, how);
        else
            draw_figure(cr, o, &v, fit);
        rs_layout_report_attach(cr, NULL);
        return;
    }
    rs_theme_rgb(cr, t->bg);
    cairo_paint(cr);
    const double band = how && how->slide ? slide_frame(cr, o, &v, how->slide) : caption_band(cr, o, &v, caption);
    const double top = how && how->slide ? how->slide->top : 0;
    const double h = o->h - band - top;
    cairo_translate(cr, 0, top);
    if (how && how->pair)
        draw_pair(cr, o, &v, h, how);
    else
        draw_body(cr, o, o->w, h, &v, how);
    rs_layout_report_attach(cr, NULL);
}

/* ---- formats --------------------------------------------------------------------- */

/* One page drawn on an image surface of the page's size times the scale
 * (a PNG, a GIF's frame); *cs gets the drawing's status (NULL: too large). */
static cairo_surface_t *image_page(const rs_export_opts *o, const rs_view *v, const char *caption,
                                   rs_layout_report *rep, const page_how *how, cairo_status_t *cs)
{
    const rs_figure_fit *fit = how ? how->fit : NULL;
    const int pw = (int)ceil(o->w * o->scale), ph = (int)ceil(o->h * o->scale);
    if (pw > MAX_SIDE || ph > MAX_SIDE) { /* a figure's size is known only now */
        *cs = CAIRO_STATUS_INVALID_SIZE;
        return NULL;
    }
    cairo_surface_t *s =
        cairo_image_surface_create(fit && fit->transparent ? CAIRO_FORMAT_ARGB32 : CAIRO_FORMAT_RGB24, pw, ph);
    cairo_t *cr = cairo_create(s);
    cairo_scale(cr, o->scale, o->scale);
    draw_page(cr, o, v, o->scale, caption, rep, how);
    *cs = cairo_status(cr);
    cairo_destroy(cr);
    return s;
}

/* One PNG page into f. */
static cairo_status_t png_page(rs_file *f, const rs_export_opts *o, const rs_view *v, const char *caption,
                               rs_layout_report *rep, const page_how *how, const char *state)
{
    cairo_status_t cs;
    cairo_surface_t *s = image_page(o, v, caption, rep, how, &cs);
    rs_state_sink k;
    rs_state_sink_init(&k, f, state);
    if (cs == CAIRO_STATUS_SUCCESS)
        cs = rs_state_sink_end(&k, cairo_surface_write_to_png_stream(s, rs_state_sink_write, &k), 0);
    if (s)
        cairo_surface_destroy(s);
    return cs;
}

/* One GIF frame: the page on an image surface, appended to the animation. */
static rs_status gif_page(rs_export *x, const rs_view *v, const char *caption, rs_layout_report *rep,
                          const page_how *how, rs_error *e)
{
    if (!x->gif && !(x->gif = rs_gif_open((int)ceil(x->o.w * x->o.scale), (int)ceil(x->o.h * x->o.scale),
                                          x->delay_cs, rs_file_write, &x->giff)))
        return rs_error_set(e, RS_ERR_NOMEM, x->path, 0, 0, "cannot write: out of memory");
    cairo_status_t cs;
    cairo_surface_t *s = image_page(&x->o, v, caption, rep, how, &cs);
    if (cs == CAIRO_STATUS_SUCCESS)
        cs = rs_gif_frame(x->gif, s);
    if (s)
        cairo_surface_destroy(s);
    if (cs == CAIRO_STATUS_SUCCESS && !x->giff.failed)
        return RS_OK;
    return rs_error_set(e, cs == CAIRO_STATUS_NO_MEMORY ? RS_ERR_NOMEM : RS_ERR_IO, x->path, 0, 0,
                        "cannot write: %s", x->giff.err ? strerror(x->giff.err) : cairo_status_to_string(cs));
}

/* One SVG page into f, in px so that its natural size is the PNG's at scale 1
 * (a figure's in pt). */
static cairo_status_t svg_page(rs_file *f, const rs_export_opts *o, const rs_view *v, const char *caption,
                               rs_layout_report *rep, const page_how *how, const char *state)
{
    const rs_figure_fit *fit = how ? how->fit : NULL;
    rs_state_sink k;
    rs_state_sink_init(&k, f, state);
    cairo_surface_t *s = cairo_svg_surface_create_for_stream(rs_state_sink_write, &k, o->w, o->h);
    /* a figure is sized in points, so that it says the size it is shown at */
    cairo_svg_surface_set_document_unit(s, fit ? CAIRO_SVG_UNIT_PT : CAIRO_SVG_UNIT_PX);
    cairo_t *cr = cairo_create(s);
    draw_page(cr, o, v, 1, caption, rep, how);
    cairo_status_t cs = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    if (cs == CAIRO_STATUS_SUCCESS)
        cs = cairo_surface_status(s);
    cairo_surface_destroy(s);
    return rs_state_sink_end(&k, cs, 1);
}

/* The file of the next PNG or SVG page, opened if it is not yet. */
static rs_status next_file(rs_export *x, rs_error *e)
{
    if (x->have_next)
        return RS_OK;
    if (x->o.sequence)
        rs_export_numbered(x->path, x->pages, x->last, sizeof x->last);
    else
        snprintf(x->last, sizeof x->last, "%s", x->path);
    rs_status st = rs_file_open(&x->next, x->last, x->o.force, e);
    x->have_next = st == RS_OK;
    return st;
}

/* The date a PDF says it was made, from SOURCE_DATE_EPOCH (seconds since
 * 1970, as reproducible builds set it) as ISO 8601, so that the same
 * export gives the same bytes (cairo otherwise stamps the time of the
 * run). 1 with the date in out, 0 if it is unset, −1 if it is not a whole
 * number of seconds (reproducible-builds.org asks that to be an error). */
static int source_date(char *out, size_t n)
{
    const char *s = getenv("SOURCE_DATE_EPOCH");
    if (!s || !*s)
        return 0;
    char *end;
    errno = 0;
    const long long t = strtoll(s, &end, 10);
    const time_t tt = (time_t)t;
    struct tm tm;
    return !*end && errno == 0 && t >= 0 && (long long)tt == t && gmtime_r(&tt, &tm) &&
                   strftime(out, n, "%Y-%m-%dT%H:%M:%SZ", &tm) > 0
               ? 1
               : -1;
}

/* A GIF's one file, for the whole export, as a PDF's (its encoder starts
 * with the first frame, once the frame rate is known). */
static rs_status gif_open(rs_export *x, rs_error *e)
{
    snprintf(x->last, sizeof x->last, "%s", x->path);
    rs_status st = rs_file_open(&x->giff, x->path, x->o.force, e);
    x->have_gif = st == RS_OK;
    return st;
}

rs_status rs_export_open(rs_export **out, const rs_export_opts *o, const char *path, rs_error *e)
{
    *out = NULL;
    if (!(o->w >= 1 && o->h >= 1 && o->scale > 0) ||
        ((o->format == RS_FORMAT_PNG || o->format == RS_FORMAT_GIF) &&
         (o->w * o->scale > MAX_SIDE || o->h * o->scale > MAX_SIDE)))
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0,
                            "a page of %g × %g at scale %g cannot be made (at most %g pixels a side)",
                            o->w, o->h, o->scale, MAX_SIDE);
    char made[32];
    const int dated = o->format == RS_FORMAT_PDF ? source_date(made, sizeof made) : 0;
    if (dated < 0)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0,
                            "SOURCE_DATE_EPOCH: '%s' is not a whole number of seconds since 1970",
                            getenv("SOURCE_DATE_EPOCH"));
    rs_export *x = calloc(1, sizeof *x);
    if (x)
        x->path = malloc(strlen(path) + 1);
    if (!x || !x->path) {
        free(x);
        return rs_error_set(e, RS_ERR_NOMEM, path, 0, 0, "cannot write: out of memory");
    }
    strcpy(x->path, path);
    x->o = *o;
    x->o.title = NULL;
    x->object = -1;
    x->delay_cs = 50;
    rs_status st;
    if (o->format == RS_FORMAT_PDF) {
        snprintf(x->last, sizeof x->last, "%s", path);
        st = rs_file_open(&x->pdf, path, o->force, e);
        x->have_pdf = st == RS_OK;
        if (st == RS_OK) {
            x->doc = cairo_pdf_surface_create_for_stream(rs_file_write, &x->pdf, o->w, o->h);
            cairo_pdf_surface_set_metadata(x->doc, CAIRO_PDF_METADATA_CREATOR, "raystep " RS_VERSION);
            if (o->title)
                cairo_pdf_surface_set_metadata(x->doc, CAIRO_PDF_METADATA_TITLE, o->title);
            if (dated) {
                cairo_pdf_surface_set_metadata(x->doc, CAIRO_PDF_METADATA_CREATE_DATE, made);
                cairo_pdf_surface_set_metadata(x->doc, CAIRO_PDF_METADATA_MOD_DATE, made);
            }
        }
    } else if (o->format == RS_FORMAT_GIF) {
        st = gif_open(x, e);
    } else {
        st = next_file(x, e);
    }
    if (st != RS_OK) {
        free(x->path);
        free(x);
        return st;
    }
    *out = x;
    return RS_OK;
}

/* Gives the kept files their names, all or none: if a rename fails, the
 * names this batch already gave are taken back. Only a folder changed
 * under the export, or an input put at one of the names meanwhile, can
 * make one fail. The files are committed or discarded either way. */
static rs_status name_batch(rs_export *x, rs_error *e)
{
    rs_status st = RS_OK;
    int done = 0;
    while (done < x->nfiles && st == RS_OK)
        st = rs_file_commit(&x->files[done++], e);
    if (st != RS_OK) {
        for (int i = 0; i < done - 1; i++) {
            char name[4096];
            rs_export_numbered(x->path, x->named + i, name, sizeof name);
            unlink(x->o.sequence ? name : x->path);
        }
        for (int i = done; i < x->nfiles; i++)
            rs_file_discard(&x->files[i]);
    } else {
        x->named += x->nfiles;
    }
    x->nfiles = 0;
    return st;
}

/* Keeps a finished file of a sequence until rs_export_close, or, once
 * RS_EXPORT_STAGED are kept, gives that batch its names. */
static rs_status keep(rs_export *x, rs_error *e)
{
    x->files[x->nfiles++] = x->next;
    return x->nfiles == RS_EXPORT_STAGED ? name_batch(x, e) : RS_OK;
}

/* Draws the next page, as rs_export_page says; how: a slide's (or NULL). */
static rs_status page(rs_export *x, const rs_view *view, const char *caption, page_slide *slide, rs_error *e)
{
    const rs_view snapped = rs_view_snapped(view), *v = &snapped;
    rs_figure_fit fit_, *fit = NULL, fit_right;
    rs_export_opts po = x->o; /* the page's: a figure's size is its own */
    rs_view right;
    if (x->pair)
        right = rs_view_snapped(x->pair);
    if (x->figure) {
        fit = &fit_;
        rs_export_opts shape = x->o; /* a comparison's page holds two figures: each half its shape */
        if (x->pair)
            shape.w /= 2;
        if (!(x->o.sequence && x->pages > 0)) /* a sequence keeps its first page's */
            rs_export_figure_fit(&shape, &x->fig, v, &x->fit);
        *fit = x->fit;
        po.w = fit->w;
        po.h = fit->h;
        if (x->pair) {
            rs_export_figure_fit(&shape, &x->fig, &right, &fit_right);
            po.w = fit->w + fit_right.w;
            po.h = fmax(fit->h, fit_right.h) + figure_title_band(&x->fig);
        }
        caption = NULL;
    }
    const page_how how_ = {fit,
                           slide,
                           x->hinted,
                           x->object,
                           x->pair ? &right : NULL,
                           x->pair && fit ? &fit_right : NULL,
                           x->pair_diff,
                           {x->pair_title[0], x->pair_title[1]}},
                   *how = &how_;
    if (x->failed)
        return rs_error_set(e, RS_ERR_IO, x->last, 0, 0, "cannot write: an earlier page failed");
    if (x->pages > 0 && !x->o.sequence)
        return rs_error_set(e, RS_ERR_USAGE, x->path, 0, 0, "cannot write: one page only");
    rs_status st = RS_OK;
    rs_layout_report *rep = NULL;
    if (x->have_report) { /* of the picture in its own pixels: a PNG's are the page's times the scale */
        const int png = x->o.format == RS_FORMAT_PNG || x->o.format == RS_FORMAT_GIF;
        if (!(rep = rs_layout_report_new(png ? ceil(po.w * po.scale) : po.w,
                                         png ? ceil(po.h * po.scale) : po.h))) {
            x->failed = 1;
            return rs_error_set(e, RS_ERR_NOMEM, x->report.path, 0, 0, "cannot write: out of memory");
        }
    }
    if (x->o.format == RS_FORMAT_PDF) {
        if (fit)
            cairo_pdf_surface_set_size(x->doc, po.w, po.h);
        cairo_t *cr = cairo_create(x->doc);
        draw_page(cr, &po, v, 1, caption, rep, how);
        cairo_show_page(cr);
        cairo_status_t cs = cairo_status(cr);
        cairo_destroy(cr);
        if (cs == CAIRO_STATUS_SUCCESS)
            cs = cairo_surface_status(x->doc);
        if (cs != CAIRO_STATUS_SUCCESS || x->pdf.failed)
            st = rs_error_set(e, cs == CAIRO_STATUS_NO_MEMORY ? RS_ERR_NOMEM : RS_ERR_IO, x->path, 0,
                              0, "cannot write: %s",
                              x->pdf.err ? strerror(x->pdf.err) : cairo_status_to_string(cs));
    } else if (x->o.format == RS_FORMAT_GIF) {
        st = gif_page(x, v, caption, rep, how, e);
    } else {
        st = next_file(x, e);
        if (st == RS_OK) {
            cairo_status_t cs = x->o.format == RS_FORMAT_PNG ? png_page(&x->next, &po, v, caption, rep, how, x->state)
                                                             : svg_page(&x->next, &po, v, caption, rep, how, x->state);
            x->have_next = 0;
            st = rs_file_finish(&x->next, cs, e);
            if (st == RS_OK)
                st = keep(x, e);
        }
    }
    if (st == RS_OK && rep) {
        st = rs_layout_report_save(rep, &x->report, e);
        x->have_report = 0; /* finished, under its temporary name, or removed by the failure */
        x->report_done = st == RS_OK;
    }
    rs_layout_report_free(rep);
    if (st != RS_OK)
        x->failed = 1;
    else
        x->pages++;
    return st;
}

rs_status rs_export_pair(rs_export *x, const rs_view *right, const char *left_title,
                         const char *right_title, const rs_cmp *diff, rs_error *e)
{
    if (x->o.sequence)
        return rs_error_set(e, RS_ERR_USAGE, x->path, 0, 0,
                            "cannot write: a comparison is one page of whole panels");
    x->pair = right;
    x->pair_diff = diff;
    snprintf(x->pair_title[0], sizeof x->pair_title[0], "%s", left_title);
    snprintf(x->pair_title[1], sizeof x->pair_title[1], "%s", right_title);
    return RS_OK;
}

rs_status rs_export_page(rs_export *x, const rs_view *view, const char *caption, rs_error *e)
{
    return page(x, view, caption, NULL, e);
}

rs_status rs_export_slide(rs_export *x, const rs_view *v, const char *title, const char *text,
                          size_t *from, rs_error *e)
{
    page_slide sl = {title, text ? text : "", *from, 0, 0};
    const rs_status st = page(x, v, NULL, &sl, e);
    *from = st == RS_OK && sl.to > sl.from ? sl.to : strlen(sl.text);
    return st;
}

rs_status rs_export_report_to(rs_export *x, const char *path, rs_error *e)
{
    if (x->o.sequence)
        return rs_error_set(e, RS_ERR_USAGE, path, 0, 0,
                            "a layout report describes one picture, not a sequence");
    if (x->have_report || x->report_done || x->pages > 0)
        return rs_error_set(e, RS_ERR_USAGE, path, 0, 0, "a layout report is asked for once, before the page");
    const rs_status st = rs_file_open(&x->report, path, x->o.force, e);
    x->have_report = st == RS_OK;
    return st;
}

void rs_export_object(rs_export *x, int k) { x->object = k >= 0 ? k : -1; }

void rs_export_fps(rs_export *x, double fps)
{
    if (fps >= 0.5 && fps <= 50 && !x->gif)
        x->delay_cs = (int)lround(100 / fps);
}

rs_status rs_export_figure(rs_export *x, const rs_figure_opts *f, rs_error *e)
{
    if (x->o.panel == RS_EXPORT_ALL)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "a figure is one panel, not the whole window");
    x->figure = 1;
    x->fig = *f;
    return RS_OK;
}

void rs_export_as_window(rs_export *x) { x->hinted = 1; }

void rs_export_title(rs_export *x, const char *title)
{
    if (x->doc && title && *title)
        cairo_pdf_surface_set_metadata(x->doc, CAIRO_PDF_METADATA_TITLE, title);
}

void rs_export_state(rs_export *x, const char *state)
{
    free(x->state);
    x->state = state && *state ? strdup(state) : NULL;
    /* a PDF's one document information: the first page's state */
    if (x->doc && x->state && !x->pdf_state) {
        cairo_pdf_surface_set_metadata(x->doc, CAIRO_PDF_METADATA_KEYWORDS, x->state);
        x->pdf_state = 1;
    }
}

int rs_export_count(const rs_export *x) { return x->pages; }
int rs_export_named(const rs_export *x) { return x->named; }
const char *rs_export_path(const rs_export *x) { return x->last; }

void rs_export_discard(rs_export *x)
{
    if (!x)
        return;
    if (x->doc)
        cairo_surface_destroy(x->doc); /* finishes into the temporary, which goes next */
    if (x->have_pdf)
        rs_file_discard(&x->pdf);
    rs_gif_discard(x->gif);
    if (x->have_gif)
        rs_file_discard(&x->giff);
    if (x->have_next)
        rs_file_discard(&x->next);
    for (int i = 0; i < x->nfiles; i++)
        rs_file_discard(&x->files[i]);
    if (x->have_report || x->report_done)
        rs_file_discard(&x->report);
    free(x->state);
    free(x->path);
    free(x);
}

rs_status rs_export_close(rs_export *x, rs_error *e)
{
    if (x->failed) {
        rs_export_discard(x);
        return rs_error_set(e, RS_ERR_IO, NULL, 0, 0, "export abandoned: an earlier page failed");
    }
    rs_status st = RS_OK;
    if (x->have_pdf) {
        cairo_surface_finish(x->doc);
        cairo_status_t cs = cairo_surface_status(x->doc);
        cairo_surface_destroy(x->doc);
        x->doc = NULL;
        st = rs_file_finish(&x->pdf, cs, e);
        if (st == RS_OK)
            st = rs_file_commit(&x->pdf, e);
        x->have_pdf = 0; /* committed, or already discarded by the failure */
    } else if (x->have_gif) {
        const cairo_status_t cs = x->gif ? rs_gif_close(x->gif) : CAIRO_STATUS_WRITE_ERROR; /* no frame */
        x->gif = NULL;
        st = rs_file_finish(&x->giff, cs, e);
        if (st == RS_OK)
            st = rs_file_commit(&x->giff, e);
        x->have_gif = 0; /* committed, or already discarded by the failure */
    } else {
        st = name_batch(x, e);
    }
    /* the report takes its name once its picture has */
    if (st == RS_OK && x->report_done) {
        x->report_done = 0;
        st = rs_file_commit(&x->report, e);
    }
    rs_export_discard(x);
    return st;
}
