/*
 * text.c — draw: pango text on any cairo_t, with its recent layouts kept per cairo_t.
 */
#include "draw/text.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw/layout_report.h"
#include "draw/theme.h"

/* Layouts kept per cairo_t: one per recent text, font, size and setting.
 * Shaping a text (harfbuzz, pango) was a quarter of a redraw, and most texts
 * of a frame (the code, the titles, the labels, a text measured and then
 * drawn) are the ones the frame before showed; a kept layout is not shaped
 * again. The setting (width, indent, wrap, tabs) is part of what is kept:
 * a layout set to the defaults and then wrapped again, as each frame did,
 * was laid out twice a frame. */
#define LAYOUTS 512

typedef struct slot {
    PangoLayout *layout;     /* NULL: empty */
    char *text;              /* what it holds, in this font and size */
    int font, markup;
    double px;
    rs_text_set how;         /* and set so */
    double matrix[4];        /* the cairo_t's matrix, but its offset, when laid out */
    cairo_font_options_t *o; /* and its font options, the surface's merged with its own */
} slot;

/* What is kept per cairo_t: the layouts, one font description per face, and
 * two font options to read a cairo_t's into. */
typedef struct text_cache {
    slot s[LAYOUTS];
    PangoFontDescription *fd[2];
    cairo_font_options_t *seen, *own;
} text_cache;

static const cairo_user_data_key_t cache_key;

static void slot_free(slot *s)
{
    if (s->layout)
        g_object_unref(s->layout);
    if (s->o)
        cairo_font_options_destroy(s->o);
    g_free(s->text);
    memset(s, 0, sizeof *s);
}

static void cache_free(void *p)
{
    text_cache *c = p;
    for (int i = 0; i < LAYOUTS; i++)
        slot_free(&c->s[i]);
    for (int i = 0; i < 2; i++)
        if (c->fd[i])
            pango_font_description_free(c->fd[i]);
    cairo_font_options_destroy(c->seen);
    cairo_font_options_destroy(c->own);
    g_free(c);
}

/* A cache with its font descriptions, or NULL if memory ran out. */
static text_cache *cache_new(void)
{
    text_cache *c = g_new0(text_cache, 1);
    c->fd[RS_FONT_SANS] = pango_font_description_from_string("DejaVu Sans");
    c->fd[RS_FONT_MONO] = pango_font_description_from_string("DejaVu Sans Mono");
    c->seen = cairo_font_options_create();
    c->own = cairo_font_options_create();
    return c;
}

/* The cache of cr, made on first use. */
static text_cache *cache_of(cairo_t *cr)
{
    text_cache *c = cairo_get_user_data(cr, &cache_key);
    if (!c) {
        c = cache_new();
        if (cairo_set_user_data(cr, &cache_key, c, cache_free) != CAIRO_STATUS_SUCCESS) {
            cache_free(c);
            return NULL;
        }
    }
    return c;
}

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 0x100000001b3ull;
    return h;
}

/* FNV-1a of the text, the face, the size, whether it is markup and how it
 * is set. */
static unsigned slot_of(rs_font f, double px, const char *text, int markup, const rs_text_set *how)
{
    uint64_t h = fnv(0xcbf29ce484222325ull, text, strlen(text));
    h = fnv(h, &px, sizeof px);
    h = (h ^ (unsigned)(f * 2 + !!markup)) * 0x100000001b3ull;
    const int k[5] = {how->width, how->indent, (int)how->wrap, (int)how->ellipsize, how->ntabs};
    h = fnv(h, k, sizeof k);
    h = fnv(h, how->tab_at, sizeof how->tab_at[0] * (size_t)how->ntabs);
    return (unsigned)(h % LAYOUTS);
}

static int same_set(const rs_text_set *a, const rs_text_set *b)
{
    if (a->width != b->width || a->indent != b->indent || a->wrap != b->wrap || a->ellipsize != b->ellipsize ||
        a->ntabs != b->ntabs)
        return 0;
    for (int i = 0; i < a->ntabs; i++)
        if (a->tab_at[i] != b->tab_at[i] || a->tab_align[i] != b->tab_align[i])
            return 0;
    return 1;
}

/* The tab stops of how as pango's, NULL for none; the caller frees them. */
static PangoTabArray *tabs_of(const rs_text_set *how)
{
    if (how->ntabs <= 0)
        return NULL;
    PangoTabArray *arr = pango_tab_array_new(how->ntabs, FALSE);
    for (int i = 0; i < how->ntabs; i++)
        pango_tab_array_set_tab(arr, i, how->tab_align[i], how->tab_at[i]);
    return arr;
}

/* 1 if l's tab stops are those of how. */
static int tabs_are(PangoLayout *l, const rs_text_set *how)
{
    PangoTabArray *has = pango_layout_get_tabs(l);
    int same = has ? pango_tab_array_get_size(has) == how->ntabs : how->ntabs == 0;
    for (int i = 0; has && same && i < how->ntabs; i++) {
        PangoTabAlign a;
        int at;
        pango_tab_array_get_tab(has, i, &a, &at);
        same = a == how->tab_align[i] && at == how->tab_at[i];
    }
    if (has)
        pango_tab_array_free(has);
    return same;
}

/* Sets l as how says. Each setter is a no-op when its value is unchanged,
 * and the tabs are compared first, so a kept layout stays laid out; a
 * caller that changed it since (pango's own setters) has it put back. */
static void set_layout(PangoLayout *l, const rs_text_set *how)
{
    pango_layout_set_width(l, how->width);
    pango_layout_set_indent(l, how->indent);
    pango_layout_set_wrap(l, how->wrap);
    pango_layout_set_ellipsize(l, how->ellipsize);
    if (!tabs_are(l, how)) {
        PangoTabArray *arr = tabs_of(how);
        pango_layout_set_tabs(l, arr);
        if (arr)
            pango_tab_array_free(arr);
    }
}

/* Reads into c->seen and m what a layout made for cr depends on, as
 * pango_cairo_update_context reads it: the font options of cr's surface
 * merged with cr's own, and the linear part of cr's matrix. */
static void seen_by(text_cache *c, cairo_t *cr, double m[4])
{
    cairo_surface_get_font_options(cairo_get_target(cr), c->seen);
    cairo_get_font_options(cr, c->own);
    cairo_font_options_merge(c->seen, c->own);
    cairo_matrix_t cm;
    cairo_get_matrix(cr, &cm);
    m[0] = cm.xx, m[1] = cm.yx, m[2] = cm.xy, m[3] = cm.yy;
}

/* The layout of text in its slot of cache c, made on ctx (or for cr, when
 * it is not NULL) if the slot holds another.
 *
 * pango_cairo_update_layout lays a layout out again whenever it is called
 * (it sets the context's matrix, and setting one marks the context
 * changed, even to the same matrix), so a kept layout was shaped again
 * at every use. It is called here only when what the layout depends on
 * has changed: cr's font options or the linear part of its matrix (panels
 * translate between calls; an export scales). */
static PangoLayout *kept(text_cache *c, cairo_t *cr, PangoContext *ctx, rs_font f, double px, const char *text,
                         int markup, const rs_text_set *how)
{
    slot *s = &c->s[slot_of(f, px, text, markup, how)];
    const int same = s->layout && s->font == (int)f && s->markup == !!markup && s->px == px &&
                     same_set(&s->how, how) && strcmp(s->text, text) == 0;
    double m[4] = {0, 0, 0, 0};
    if (cr)
        seen_by(c, cr, m);
    if (!same) {
        slot_free(s);
        s->layout = cr ? pango_cairo_create_layout(cr) : pango_layout_new(ctx);
        if (!s->layout)
            return NULL;
        s->text = g_strdup(text);
        s->font = (int)f;
        s->markup = !!markup;
        s->px = px;
        s->how = *how;
        s->o = cairo_font_options_copy(c->seen);
        memcpy(s->matrix, m, sizeof m);
        PangoFontDescription *fd = c->fd[f == RS_FONT_MONO];
        pango_font_description_set_absolute_size(fd, px * PANGO_SCALE);
        pango_layout_set_font_description(s->layout, fd);
        if (markup)
            pango_layout_set_markup(s->layout, text, -1);
        else
            pango_layout_set_text(s->layout, text, -1);
    } else if (cr && (memcmp(s->matrix, m, sizeof m) != 0 || !cairo_font_options_equal(s->o, c->seen))) {
        pango_cairo_update_layout(cr, s->layout);
        cairo_font_options_destroy(s->o);
        s->o = cairo_font_options_copy(c->seen);
        memcpy(s->matrix, m, sizeof m);
    }
    set_layout(s->layout, how);
    return s->layout;
}

double rs_text_em(rs_rect r, const rs_view *v)
{
    if (v && v->figure_em > 0) /* a figure's text is as large as the slide it goes on asks */
        return v->figure_em * (v->font_scale > 0 ? v->font_scale : 1.0);
    double em = fmin(r.h / 19.0, r.w / 30.0);
    em = fmax(10.0, fmin(44.0, em));
    return em * (v && v->font_scale > 0 ? v->font_scale : 1.0);
}

double rs_text_em_of_window(double w, double h)
{
    /* the em the equations panel of a three-column window had on its own */
    return fmax(10.0, fmin(44.0, fmin(h / 48.0, w / 85.0)));
}

double rs_text_window_em(rs_rect r, const rs_view *v)
{
    if (v && v->window_em > 0 && !(v->figure_em > 0))
        return v->window_em * (v->font_scale > 0 ? v->font_scale : 1.0);
    return rs_text_em(r, v);
}

double rs_text_body(rs_rect r, const rs_view *v) { return rs_text_window_em(r, v) * 0.82; }

void rs_text_unhinted(cairo_t *cr)
{
    cairo_font_options_t *o = cairo_font_options_create();
    cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_NONE);
    cairo_set_font_options(cr, o); /* pango merges these over the surface's own */
    cairo_font_options_destroy(o);
}

const rs_text_set rs_text_defaults = {.width = -1, .wrap = PANGO_WRAP_WORD, .ellipsize = PANGO_ELLIPSIZE_NONE};

PangoLayout *rs_text_layout_set(cairo_t *cr, rs_font f, double px, const char *text, int markup,
                                const rs_text_set *how)
{
    text_cache *c = cache_of(cr);
    return c ? kept(c, cr, NULL, f, px, text, markup, how ? how : &rs_text_defaults) : NULL;
}

PangoLayout *rs_text_layout(cairo_t *cr, rs_font f, double px, const char *text, int markup)
{
    return rs_text_layout_set(cr, f, px, text, markup, &rs_text_defaults);
}

/* The unhinted layouts: a context of their own, metrics not rounded to any
 * device's pixels, and their cache, kept for the process (drawing is
 * single-threaded). */
static PangoContext *unhinted_ctx;
static text_cache *unhinted_cache;

PangoLayout *rs_text_layout_unhinted(rs_font f, double px, const char *text, int markup, const rs_text_set *how)
{
    if (!unhinted_ctx) {
        unhinted_ctx = pango_font_map_create_context(pango_cairo_font_map_get_default());
        cairo_font_options_t *o = cairo_font_options_create();
        cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_OFF);
        cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_NONE);
        pango_cairo_context_set_font_options(unhinted_ctx, o);
        cairo_font_options_destroy(o);
        unhinted_cache = cache_new();
    }
    if (!unhinted_ctx)
        return NULL;
    return kept(unhinted_cache, NULL, unhinted_ctx, f, px, text, markup, how ? how : &rs_text_defaults);
}

void rs_text_extent(PangoLayout *l, double *w, double *h)
{
    int iw = 0, ih = 0;
    if (l)
        pango_layout_get_size(l, &iw, &ih);
    if (w)
        *w = (double)iw / PANGO_SCALE;
    if (h)
        *h = (double)ih / PANGO_SCALE;
}

static const cairo_user_data_key_t audit_key;

void rs_text_audit_attach(cairo_t *cr, rs_text_audit *a)
{
    cairo_set_user_data(cr, &audit_key, a, NULL);
}

/* Records l, about to be shown at the current point, in cr's audit. */
static void audit(cairo_t *cr, PangoLayout *l, rs_text_audit *a)
{
    PangoRectangle ink;
    pango_layout_get_extents(l, &ink, NULL);
    if (ink.width <= 0 || ink.height <= 0)
        return; /* spaces only: nothing to cut */
    double x, y, x1, y1, x2, y2;
    cairo_get_current_point(cr, &x, &y);
    cairo_clip_extents(cr, &x1, &y1, &x2, &y2);
    const double ix = x + (double)ink.x / PANGO_SCALE, iy = y + (double)ink.y / PANGO_SCALE;
    const double iw = (double)ink.width / PANGO_SCALE, ih = (double)ink.height / PANGO_SCALE;
    const double tol = 0.5;
    a->shown++;
    if (ix >= x1 - tol && iy >= y1 - tol && ix + iw <= x2 + tol && iy + ih <= y2 + tol)
        return;
    if (a->clipped++ == 0) {
        snprintf(a->first, sizeof a->first, "%s", pango_layout_get_text(l));
        const double box[4] = {x1, y1, x2 - x1, y2 - y1}, in[4] = {ix, iy, iw, ih};
        memcpy(a->box, box, sizeof box);
        memcpy(a->ink, in, sizeof in);
    }
}

void rs_text_show(cairo_t *cr, PangoLayout *l)
{
    rs_text_audit *a = cairo_get_user_data(cr, &audit_key);
    if (a)
        audit(cr, l, a);
    rs_layout_report_text(cr, l);
    pango_cairo_show_layout(cr, l);
}

double rs_text(cairo_t *cr, rs_font f, double px, double x, double y, double ax, uint32_t rgb,
               const char *markup)
{
    PangoLayout *l = rs_text_layout(cr, f, px, markup, 1);
    if (!l)
        return 0;
    double w, h;
    rs_text_extent(l, &w, &h);
    rs_theme_rgb(cr, rgb);
    cairo_move_to(cr, x - ax * w, y);
    rs_text_show(cr, l);
    return w;
}

void rs_text_label(cairo_t *cr, rs_font f, double px, double x, double y, uint32_t rgb,
                   uint32_t box, double box_alpha, const char *markup)
{
    PangoLayout *l = rs_text_layout(cr, f, px, markup, 1);
    if (!l)
        return;
    double w, h, pad = px * 0.2;
    rs_text_extent(l, &w, &h);
    double bx = x - w / 2 - pad, by = y - h / 2, bw = w + 2 * pad, bh = h, rad = px * 0.25;
    cairo_new_sub_path(cr);
    cairo_arc(cr, bx + bw - rad, by + rad, rad, -RS_DRAW_PI / 2, 0);
    cairo_arc(cr, bx + bw - rad, by + bh - rad, rad, 0, RS_DRAW_PI / 2);
    cairo_arc(cr, bx + rad, by + bh - rad, rad, RS_DRAW_PI / 2, RS_DRAW_PI);
    cairo_arc(cr, bx + rad, by + rad, rad, RS_DRAW_PI, 1.5 * RS_DRAW_PI);
    cairo_close_path(cr);
    rs_theme_rgba(cr, box, box_alpha);
    cairo_fill(cr);
    rs_theme_rgb(cr, rgb);
    cairo_move_to(cr, x - w / 2, y - h / 2);
    const rs_text_role was = rs_layout_report_role(cr, RS_TEXT_LABEL);
    rs_text_show(cr, l);
    rs_layout_report_role(cr, was);
}

void rs_text_escape(const char *text, char *buf, size_t n)
{
    size_t at = 0;
    if (n == 0)
        return;
    for (const char *p = text ? text : ""; *p; p++) {
        const char *rep = *p == '&' ? "&amp;" : *p == '<' ? "&lt;" : *p == '>' ? "&gt;"
                        : *p == '"' ? "&quot;" : NULL;
        size_t len = rep ? strlen(rep) : 1;
        /* Never split a UTF-8 sequence: stop at the lead byte that does not fit. */
        if (at + len >= n)
            break;
        if (!rep && ((unsigned char)*p & 0xC0) == 0xC0) {
            size_t seq = 1;
            while (((unsigned char)p[seq] & 0xC0) == 0x80)
                seq++;
            if (at + seq >= n)
                break;
            memcpy(buf + at, p, seq);
            at += seq;
            p += seq - 1;
            continue;
        }
        memcpy(buf + at, rep ? rep : p, len);
        at += len;
    }
    buf[at] = '\0';
}

void rs_text_cat(char *buf, size_t n, const char *fmt, ...)
{
    size_t at = strlen(buf);
    if (at + 1 >= n)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf + at, n - at, fmt, ap);
    va_end(ap);
}

/* Superscript digits and minus for exponents: "×10⁻⁵". */
static const char *const sup[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};

double rs_text_denoise(double v, double scale)
{
    return v != 0 && isfinite(v) && fabs(v) <= RS_TEXT_NOISE * fabs(scale) ? 0.0 : v;
}

void rs_text_pow10(int k, char *buf, size_t n)
{
    if (n == 0)
        return;
    buf[0] = '\0';
    if (k == 0) {
        rs_text_cat(buf, n, "1");
        return;
    }
    char d[16];
    snprintf(d, sizeof d, "%d", k < 0 ? -k : k);
    rs_text_cat(buf, n, "10%s", k < 0 ? "⁻" : "");
    for (const char *p = d; *p; p++)
        rs_text_cat(buf, n, "%s", sup[*p - '0']);
}

/* The significant digits v is shown with when `digits` are asked for: a
 * number of up to 15 integer digits keeps them all and its first decimal
 * (1000020 rather than 1×10⁶: a scene a million units out is about the
 * digits past the sixth), since a double holds them; smaller ones keep
 * `digits`. */
static int shown_digits(double v, int digits)
{
    const double a = fabs(v);
    if (a < 1e15 && a >= pow(10, digits)) {
        const int whole = (int)floor(log10(a)) + 1;
        return whole + 1 > digits ? whole + 1 : digits;
    }
    return digits;
}

void rs_text_num(double v, int digits, char *buf, size_t n)
{
    if (n == 0)
        return;
    if (isnan(v)) {
        snprintf(buf, n, "NaN");
        return;
    }
    if (isinf(v)) {
        snprintf(buf, n, "%s∞", v < 0 ? "−" : "");
        return;
    }
    char raw[64];
    snprintf(raw, sizeof raw, "%.*g", shown_digits(v, digits), v);
    if (strcmp(raw, "-0") == 0)
        snprintf(raw, sizeof raw, "0");
    buf[0] = '\0';
    const char *p = raw;
    if (*p == '-') {
        rs_text_cat(buf, n, "−");
        p++;
    }
    const char *e = strchr(p, 'e');
    if (!e) {
        rs_text_cat(buf, n, "%s", p);
        return;
    }
    rs_text_cat(buf, n, "%.*s×10", (int)(e - p), p);
    e++;
    if (*e == '-')
        rs_text_cat(buf, n, "⁻");
    if (*e == '-' || *e == '+')
        e++;
    while (*e == '0' && e[1])
        e++;
    for (; *e >= '0' && *e <= '9'; e++)
        rs_text_cat(buf, n, "%s", sup[*e - '0']);
}

void rs_text_digits(rs_lang lang, const char *raw, char *buf, size_t n)
{
    if (n == 0)
        return;
    buf[0] = '\0';
    const char *p = raw ? raw : "";
    if (*p == '-' || *p == '+') {
        rs_text_cat(buf, n, "%s", *p == '-' ? "−" : "");
        p++;
    }
    const char *e = strpbrk(p, "eE");
    /* the mantissa in the language's decimal separator */
    char m[128];
    snprintf(m, sizeof m, "%.*s", e ? (int)(e - p) : (int)strlen(p), p);
    rs_lang_localize_number(lang, m, sizeof m);
    rs_text_cat(buf, n, "%s", m);
    if (!e || !((e[1] >= '0' && e[1] <= '9') || e[1] == '-' || e[1] == '+'))
        return;
    char *end;
    const long k = strtol(e + 1, &end, 10);
    char pw[64];
    rs_text_pow10((int)k, pw, sizeof pw);
    rs_text_cat(buf, n, "×%s", k == 0 ? "10⁰" : pw);
}

