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

/* Layouts kept per cairo_t: one per recent text, font and size. Shaping a
 * text (harfbuzz, pango) was a quarter of a redraw, and most texts of a
 * frame (the code, the titles, the labels, a text measured and then drawn)
 * are the ones the frame before showed; a kept layout is not shaped again. */
#define LAYOUTS 512

typedef struct slot {
    PangoLayout *layout; /* NULL: empty */
    char *text;          /* what it holds, in this font and size */
    int font, markup;
    double px;
} slot;

/* What is kept per cairo_t: the layouts and one font description per face. */
typedef struct text_cache {
    slot s[LAYOUTS];
    PangoFontDescription *fd[2];
} text_cache;

static const cairo_user_data_key_t cache_key;

static void slot_free(slot *s)
{
    if (s->layout)
        g_object_unref(s->layout);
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
    g_free(c);
}

/* The cache of cr, made on first use. */
static text_cache *cache_of(cairo_t *cr)
{
    text_cache *c = cairo_get_user_data(cr, &cache_key);
    if (!c) {
        c = g_new0(text_cache, 1);
        c->fd[RS_FONT_SANS] = pango_font_description_from_string("DejaVu Sans");
        c->fd[RS_FONT_MONO] = pango_font_description_from_string("DejaVu Sans Mono");
        if (cairo_set_user_data(cr, &cache_key, c, cache_free) != CAIRO_STATUS_SUCCESS) {
            cache_free(c);
            return NULL;
        }
    }
    return c;
}

/* FNV-1a of the text, the face, the size and whether it is markup. */
static unsigned slot_of(rs_font f, double px, const char *text, int markup)
{
    uint64_t h = 0xcbf29ce484222325ull;
    for (const unsigned char *p = (const unsigned char *)text; *p; p++)
        h = (h ^ *p) * 0x100000001b3ull;
    const unsigned char *b = (const unsigned char *)&px;
    for (size_t i = 0; i < sizeof px; i++)
        h = (h ^ b[i]) * 0x100000001b3ull;
    h = (h ^ (unsigned)(f * 2 + !!markup)) * 0x100000001b3ull;
    return (unsigned)(h % LAYOUTS);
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

PangoLayout *rs_text_layout(cairo_t *cr, rs_font f, double px, const char *text, int markup)
{
    text_cache *c = cache_of(cr);
    if (!c)
        return NULL;
    slot *s = &c->s[slot_of(f, px, text, markup)];
    const int same = s->layout && s->font == (int)f && s->markup == !!markup && s->px == px &&
                     strcmp(s->text, text) == 0;
    if (!same) {
        slot_free(s);
        s->layout = pango_cairo_create_layout(cr);
        if (!s->layout)
            return NULL;
        s->text = g_strdup(text);
        s->font = (int)f;
        s->markup = !!markup;
        s->px = px;
        PangoFontDescription *fd = c->fd[f == RS_FONT_MONO];
        pango_font_description_set_absolute_size(fd, px * PANGO_SCALE);
        pango_layout_set_font_description(s->layout, fd);
        if (markup)
            pango_layout_set_markup(s->layout, text, -1);
        else
            pango_layout_set_text(s->layout, text, -1);
    } else {
        /* panels translate and scale between calls; pango lays out again
         * only if that changed what it sees (the scale, the font options) */
        pango_cairo_update_layout(cr, s->layout);
    }
    /* What a caller may have set on it last time, back to the defaults
     * (each a no-op when unchanged, so a kept layout stays laid out). */
    pango_layout_set_width(s->layout, -1);
    pango_layout_set_indent(s->layout, 0);
    pango_layout_set_wrap(s->layout, PANGO_WRAP_WORD);
    pango_layout_set_ellipsize(s->layout, PANGO_ELLIPSIZE_NONE);
    pango_layout_set_tabs(s->layout, NULL);
    return s->layout;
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

