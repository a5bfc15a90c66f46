/*
 * state.c — base: a window's step as text and back (state.h): the fields,
 * their writer and their one parser for the file form and the line form.
 *
 * Every field is written in every state, so that the text says the whole
 * picture and a later default cannot change what an old state shows; a
 * field left out of a state someone wrote by hand takes the window's
 * default. A field given twice, a key of no field, a value out of its
 * range or not of its kind is refused with the field's name and position.
 */
#define _XOPEN_SOURCE 700 /* realpath is XSI, beyond the POSIX base the build asks for */
#include "base/state.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/i18n.h"
#include "core/precision.h"
#include "core/step.h"

#define PI 3.14159265358979323846

/* The fields, in the order they are written. */
enum field {
    F_VERSION, F_SCENE, F_HASH, F_TEXT, F_ERRATA, F_STEPPING, F_FORMULA, F_PRECISION, F_STEP,
    F_CAMERA, F_STOP, F_MARK, F_BREAKS, F_HITS, F_BREAK_ON, F_SPEED, F_ANIMATE, F_SIZE, F_THEME,
    F_LANG, F_FONT, F_ZOOM, F_PAN, F_ORBIT, F_PRESET, F_MAXIMIZED, F_EQ_SCROLL, F_EQ_EXPAND,
    F_BOXES, F_ERROR_VIEW, F_EQ_COMPARE, F_HELP, F_COUNT
};
static const char *const keys[F_COUNT] = {
    "raystep", "scene", "scene-hash", "scene-text", "errata", "stepping", "formula", "precision",
    "step", "camera", "stop", "mark", "breaks", "break-hits", "break-on", "speed", "animate", "size",
    "theme", "lang", "font-scale", "zoom", "pan", "orbit", "preset", "maximized", "eq-scroll",
    "eq-expand", "boxes", "error-view", "eq-compare", "help",
};

/* The names of a few enumerations, in their order (core/action.h's rs_stop,
 * draw/view.h's themes, presets and panels, base/i18n.h's languages). */
static const char *const stops[] = {"none", "paused", "frame-end", "pixel", "hit", "edge", "neg-root", "nan", NULL};
static const char *const steppings[] = {"direct", "incremental", "kahan", NULL};
static const char *const formulas[] = {"stable", "naive", NULL};
static const char *const precisions[] = {"float", "double", "long", "quad", NULL};
static const char *const themes[] = {"dark", "light", NULL};
static const char *const langs[] = {"en", "pt", NULL};
static const char *const presets[] = {"behind", "side", "top", NULL};
static const char *const panels[] = {"image", "schematic", "code", "equations", NULL};
static const char *const break_ons[] = {"edge", "neg-root", "nan", NULL};

void rs_state_init(rs_state *s)
{
    memset(s, 0, sizeof *s);
    s->stepping = RS_STEPPING_DIRECT;
    s->formula = RS_FORMULA_STABLE;
    s->precision = RS_PREC_DOUBLE;
    s->camera = RS_CAM_STEPS;
    s->mark = -1;
    s->settings.speed = RS_DBG_SPEED_DEFAULT;
    s->width = 1280;
    s->height = 720;
    s->font_scale = 1;
    s->zoom = 1;
    s->pan_x = s->pan_y = -1;
    s->yaw = -0.9; /* draw/layout.c's rs_view_preset(RS_PRESET_BEHIND), which tests/app/test_state.c holds it to */
    s->pitch = 0.6;
    s->distance = 1;
    s->maximized = -1;
}

uint64_t rs_state_hash(const void *p, size_t n)
{
    const unsigned char *b = p;
    uint64_t h = 14695981039346656037ull; /* FNV-1a's offset basis and prime */
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 1099511628211ull;
    return h;
}

/* ---- writing ------------------------------------------------------------------- */

/* A growing text: what does not fit in buf is counted, not written. */
typedef struct out {
    char *buf;
    size_t n, at;
} sbuf;

static void put(sbuf *o, const char *s, size_t len)
{
    for (size_t i = 0; i < len; i++, o->at++)
        if (o->at + 1 < o->n)
            o->buf[o->at] = s[i];
}

static void putf(sbuf *o, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void putf(sbuf *o, const char *fmt, ...)
{
    char b[512];
    va_list ap;
    va_start(ap, fmt);
    const int w = vsnprintf(b, sizeof b, fmt, ap);
    va_end(ap);
    put(o, b, w > 0 ? (size_t)w : 0);
}

/* 1 if byte c stands for itself in a value. */
static int plain(unsigned char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           (c && strchr("-_.,/:+~", c));
}

static void put_encoded(sbuf *o, const char *s, size_t len)
{
    for (size_t i = 0; i < len; i++) {
        const unsigned char c = (unsigned char)s[i];
        if (plain(c))
            put(o, s + i, 1);
        else
            putf(o, "%%%02X", c);
    }
}

/* The doubles are written with 17 significant digits: read back, each is
 * the same double, so the picture drawn from it is the same. */
static void put_value(sbuf *o, const rs_state *s, int f)
{
    const rs_dbg_settings *b = &s->settings;
    switch (f) {
    case F_VERSION: putf(o, "%d", RS_STATE_VERSION); break;
    case F_SCENE: put_encoded(o, s->scene, strlen(s->scene)); break;
    case F_HASH: putf(o, "%016llx", (unsigned long long)s->hash); break;
    case F_TEXT: put_encoded(o, s->text, s->text_len); break;
    case F_ERRATA: {
        char list[128];
        rs_errata_format(s->errata, list, sizeof list);
        put(o, list, strlen(list));
        break;
    }
    case F_STEPPING: putf(o, "%s", steppings[s->stepping]); break;
    case F_FORMULA: putf(o, "%s", formulas[s->formula]); break;
    case F_PRECISION: putf(o, "%s", precisions[s->precision]); break;
    case F_STEP: putf(o, "%lld", s->step); break;
    case F_CAMERA: putf(o, "%d", s->camera); break;
    case F_STOP: putf(o, "%s", stops[s->stop]); break;
    case F_MARK: putf(o, "%lld", s->mark); break;
    case F_BREAKS:
        for (int i = 0; i < b->npixel; i++)
            putf(o, "%s%d:%d", i ? "," : "", b->pixel[i].x, b->pixel[i].y);
        if (!b->npixel)
            putf(o, "none");
        break;
    case F_HITS: {
        int any = 0;
        for (int k = 0; k < RS_DBG_HIT_BREAKS; k++)
            if (b->hit_mask >> k & 1u)
                putf(o, "%s%d", any++ ? "," : "", k);
        if (!any)
            putf(o, "none");
        break;
    }
    case F_BREAK_ON: {
        const int on[3] = {b->on_edge, b->on_neg_root, b->on_nan};
        int any = 0;
        for (int k = 0; k < 3; k++)
            if (on[k])
                putf(o, "%s%s", any++ ? "," : "", break_ons[k]);
        if (!any)
            putf(o, "none");
        break;
    }
    case F_SPEED: putf(o, "%.17g", b->speed); break;
    case F_ANIMATE: putf(o, "%d", b->animate); break;
    case F_SIZE: putf(o, "%dx%d", s->width, s->height); break;
    case F_THEME: putf(o, "%s", themes[s->theme]); break;
    case F_LANG: putf(o, "%s", langs[s->lang]); break;
    case F_FONT: putf(o, "%.17g", s->font_scale); break;
    case F_ZOOM: putf(o, "%.17g", s->zoom); break;
    case F_PAN: putf(o, "%.17g,%.17g", s->pan_x, s->pan_y); break;
    case F_ORBIT: putf(o, "%.17g,%.17g,%.17g", s->yaw, s->pitch, s->distance); break;
    case F_PRESET: putf(o, "%s", presets[s->preset]); break;
    case F_MAXIMIZED: putf(o, "%s", s->maximized < 0 ? "none" : panels[s->maximized]); break;
    case F_EQ_SCROLL: putf(o, "%.17g", s->eq_scroll); break;
    case F_EQ_EXPAND: putf(o, "%d", s->eq_expand); break;
    case F_BOXES: putf(o, "%d", s->show_boxes); break;
    case F_ERROR_VIEW: putf(o, "%d", s->error_view); break;
    case F_EQ_COMPARE: putf(o, "%d", s->eq_compare); break;
    default: putf(o, "%d", s->show_help); break; /* F_HELP */
    }
}

size_t rs_state_write(const rs_state *s, rs_state_form form, char *buf, size_t n)
{
    sbuf o = {buf, n, 0};
    if (form == RS_STATE_FILE)
        putf(&o, "# raystep state (docs/share.md): raystep open FILE\n");
    for (int f = 0; f < F_COUNT; f++) {
        if (f == F_TEXT && (form == RS_STATE_LINE || !s->has_text))
            continue;
        if (f > 0)
            put(&o, form == RS_STATE_FILE ? "\n" : ";", 1);
        putf(&o, "%s=", keys[f]);
        put_value(&o, s, f);
    }
    if (form == RS_STATE_FILE)
        put(&o, "\n", 1);
    if (n)
        buf[o.at < n ? o.at : n - 1] = '\0';
    return o.at;
}

/* ---- reading ------------------------------------------------------------------- */

/* One field's value, decoded, and where it began. */
typedef struct field_at {
    const char *name;  /* the state's name in messages */
    int line, col;     /* of the value's first byte */
    const char *key;
    char v[3 * RS_STATE_TEXT_MAX + 64];
    size_t len;
} field_at;

static rs_status bad(rs_error *e, const field_at *f, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static rs_status bad(rs_error *e, const field_at *f, const char *fmt, ...)
{
    char why[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, sizeof why, _(fmt), ap); /* in the current language: the message's fmt is a phrase already said */
    va_end(ap);
    return rs_error_set(e, RS_ERR_PARSE, f->name, f->line, f->col, "field '%s': %s", f->key, why);
}

/* The value quoted in a message: at most 40 bytes, each outside printable
 * ASCII as %XX (a hostile state's bytes never reach a terminal). */
static const char *quoted(const field_at *f, char *b, size_t n)
{
    sbuf o = {b, n, 0};
    put_encoded(&o, f->v, f->len > 40 ? 40 : f->len);
    if (f->len > 40)
        put(&o, "...", 3);
    b[o.at < n ? o.at : n - 1] = '\0';
    return b;
}

/* An item of a list as a message quotes it: encoded as quoted() does. */
static const char *quoted_item(const char *item, char *b, size_t n)
{
    const size_t len = strlen(item);
    sbuf o = {b, n, 0};
    put_encoded(&o, item, len > 40 ? 40 : len);
    if (len > 40)
        put(&o, "...", 3);
    b[o.at < n ? o.at : n - 1] = '\0';
    return b;
}

static int whole(const field_at *f, long long lo, long long hi, long long *v)
{
    char *end;
    errno = 0;
    const long long x = strtoll(f->v, &end, 10);
    if (!f->len || end != f->v + f->len || errno == ERANGE || x < lo || x > hi || f->v[0] == ' ' ||
        f->v[0] == '+')
        return 0;
    *v = x;
    return 1;
}

static rs_status read_int(const field_at *f, long long lo, long long hi, int *v, rs_error *e)
{
    long long x;
    char q[200];
    if (!whole(f, lo, hi, &x))
        return bad(e, f, N_("'%s' is not a whole number from %lld to %lld"), quoted(f, q, sizeof q), lo, hi);
    *v = (int)x;
    return RS_OK;
}

/* The doubles of a comma list: exactly n of them, finite, each in lo..hi. */
static rs_status read_reals(const field_at *f, int n, double lo, double hi, double *v, rs_error *e)
{
    char q[200];
    const char *p = f->v;
    for (int i = 0; i < n; i++) {
        char *end;
        const double x = strtod(p, &end);
        const int last = i == n - 1;
        if (end == p || *p == ' ' || !isfinite(x) || x < lo || x > hi ||
            (last ? end != f->v + f->len : *end != ','))
            return n == 1 ? bad(e, f, N_("'%s' is not a number from %g to %g"), quoted(f, q, sizeof q), lo, hi)
                          : bad(e, f, N_("'%s' is not %d numbers from %g to %g, separated by commas"),
                                quoted(f, q, sizeof q), n, lo, hi);
        v[i] = x;
        p = end + 1;
    }
    return RS_OK;
}

/* The index of the value among names. */
static rs_status read_name(const field_at *f, const char *const *names, int *v, rs_error *e)
{
    char q[200], list[200] = "";
    for (int i = 0; names[i]; i++) {
        if (strcmp(f->v, names[i]) == 0 && strlen(names[i]) == f->len) {
            *v = i;
            return RS_OK;
        }
        snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "", names[i]);
    }
    return bad(e, f, N_("'%s' is none of %s"), quoted(f, q, sizeof q), list);
}

/* Splits a comma list in place: calls each on every item, stops at an error. */
static rs_status each_item(field_at *f, rs_status (*each)(field_at *f, const char *item, void *ctx, rs_error *e),
                           void *ctx, rs_error *e)
{
    if (strcmp(f->v, "none") == 0)
        return RS_OK;
    char copy[sizeof f->v];
    memcpy(copy, f->v, f->len + 1);
    for (char *p = copy;;) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        const rs_status st = each(f, p, ctx, e);
        if (st != RS_OK || !comma)
            return st;
        p = comma + 1;
    }
}

static rs_status one_break(field_at *f, const char *item, void *ctx, rs_error *e)
{
    rs_dbg_settings *b = ctx;
    char q[200];
    int x, y, used = -1;
    if (sscanf(item, "%d:%d%n", &x, &y, &used) != 2 || used != (int)strlen(item) || x < 0 || y < 0 ||
        x > 100000 || y > 100000)
        return bad(e, f, N_("'%s' is not a pixel X:Y"), quoted_item(item, q, sizeof q));
    if (b->npixel >= RS_DBG_PIXEL_BREAKS)
        return bad(e, f, N_("more than %d pixel breakpoints"), RS_DBG_PIXEL_BREAKS);
    b->pixel[b->npixel].x = x;
    b->pixel[b->npixel++].y = y;
    return RS_OK;
}

static rs_status one_hit(field_at *f, const char *item, void *ctx, rs_error *e)
{
    rs_dbg_settings *b = ctx;
    char q[200];
    int k, used = -1;
    if (sscanf(item, "%d%n", &k, &used) != 1 || used != (int)strlen(item) || k < 0 || k >= RS_DBG_HIT_BREAKS ||
        item[0] == ' ' || item[0] == '+')
        return bad(e, f, N_("'%s' is not an object from 0 to %d"), quoted_item(item, q, sizeof q),
                   RS_DBG_HIT_BREAKS - 1);
    b->hit_mask |= 1ull << k;
    return RS_OK;
}

static rs_status one_on(field_at *f, const char *item, void *ctx, rs_error *e)
{
    rs_dbg_settings *b = ctx;
    char q[200];
    int *on[3] = {&b->on_edge, &b->on_neg_root, &b->on_nan};
    for (int k = 0; k < 3; k++)
        if (strcmp(item, break_ons[k]) == 0) {
            *on[k] = 1;
            return RS_OK;
        }
    return bad(e, f, N_("'%s' is none of edge, neg-root, nan"), quoted_item(item, q, sizeof q));
}

static rs_status read_value(rs_state *s, field_at *f, int k, rs_error *e)
{
    rs_dbg_settings *b = &s->settings;
    char q[200];
    long long x;
    double d[3];
    rs_status st = RS_OK;
    switch (k) {
    case F_VERSION:
        if (!whole(f, 1, INT_MAX, &x))
            return bad(e, f, N_("'%s' is not a version number"), quoted(f, q, sizeof q));
        if (x != RS_STATE_VERSION)
            return bad(e, f, N_("version %lld is not one this raystep reads (it reads version %d)"), x,
                       RS_STATE_VERSION);
        return RS_OK;
    case F_SCENE:
        if (!f->len || f->len >= sizeof s->scene || strlen(f->v) != f->len)
            return bad(e, f, N_("a path of 1 to %d bytes, with no NUL"), RS_STATE_PATH_MAX - 1);
        for (size_t i = 0; i < f->len; i++)
            if ((unsigned char)f->v[i] < 0x20 || f->v[i] == 0x7F)
                return bad(e, f, N_("the path holds a control character at byte %zu"), i + 1);
        memcpy(s->scene, f->v, f->len + 1);
        s->scene_line = f->line, s->scene_col = f->col;
        return RS_OK;
    case F_HASH: {
        char *end;
        errno = 0;
        const unsigned long long h = strtoull(f->v, &end, 16);
        if (f->len != 16 || end != f->v + 16 || errno)
            return bad(e, f, N_("'%s' is not 16 hexadecimal digits"), quoted(f, q, sizeof q));
        s->hash = h;
        return RS_OK;
    }
    case F_TEXT:
        if (f->len > RS_STATE_TEXT_MAX)
            return bad(e, f, N_("a scene's text of more than %d bytes"), RS_STATE_TEXT_MAX);
        memcpy(s->text, f->v, f->len);
        s->text[f->len] = '\0';
        s->text_len = f->len;
        s->has_text = 1;
        return RS_OK;
    case F_ERRATA: {
        rs_error why;
        unsigned bits = 0;
        if (strcmp(f->v, "none") != 0 && rs_errata_parse(f->v, &bits, &why) != RS_OK)
            return bad(e, f, N_("'%s' is not a list of slips (row-reset, upside-down, square-screen, corner-rays)"),
                       quoted(f, q, sizeof q));
        s->errata = bits;
        return RS_OK;
    }
    case F_STEPPING: return read_name(f, steppings, &s->stepping, e);
    case F_FORMULA: return read_name(f, formulas, &s->formula, e);
    case F_PRECISION: return read_name(f, precisions, &s->precision, e);
    case F_STEP:
        if (!whole(f, 0, LLONG_MAX / 2, &s->step))
            return bad(e, f, N_("'%s' is not a position (a whole number of sub-steps, 0 or more)"),
                       quoted(f, q, sizeof q));
        return RS_OK;
    case F_CAMERA: return read_int(f, 0, RS_CAM_STEPS, &s->camera, e);
    case F_STOP: return read_name(f, stops, &s->stop, e);
    case F_MARK:
        if (!whole(f, -1, LLONG_MAX / 2, &s->mark))
            return bad(e, f, N_("'%s' is not a position or -1"), quoted(f, q, sizeof q));
        return RS_OK;
    case F_BREAKS: b->npixel = 0; return each_item(f, one_break, b, e);
    case F_HITS: b->hit_mask = 0; return each_item(f, one_hit, b, e);
    case F_BREAK_ON: b->on_edge = b->on_neg_root = b->on_nan = 0; return each_item(f, one_on, b, e);
    case F_SPEED:
        st = read_reals(f, 1, RS_DBG_SPEED_MIN, RS_DBG_SPEED_MAX, &b->speed, e);
        return st;
    case F_ANIMATE: return read_int(f, 0, 1, &b->animate, e);
    case F_SIZE: {
        int w, h, used = -1;
        if (sscanf(f->v, "%5dx%5d%n", &w, &h, &used) != 2 || used != (int)f->len || w < 64 || h < 64 ||
            w > 8192 || h > 8192)
            return bad(e, f, N_("'%s' is not WIDTHxHEIGHT, each 64 to 8192"), quoted(f, q, sizeof q));
        s->width = w;
        s->height = h;
        return RS_OK;
    }
    case F_THEME: return read_name(f, themes, &s->theme, e);
    case F_LANG: return read_name(f, langs, &s->lang, e);
    case F_FONT: return read_reals(f, 1, 0.5, 3, &s->font_scale, e);
    case F_ZOOM: return read_reals(f, 1, 1, 64, &s->zoom, e);
    case F_PAN:
        if ((st = read_reals(f, 2, -1, 1e6, d, e)) == RS_OK)
            s->pan_x = d[0], s->pan_y = d[1];
        return st;
    case F_ORBIT:
        if ((st = read_reals(f, 3, -16, 16, d, e)) == RS_OK &&
            (fabs(d[0]) > 2 * PI || fabs(d[1]) > PI / 2 || d[2] < 0.25))
            st = bad(e, f, N_("a yaw from %g to %g, a pitch from %g to %g and a distance from 0.25 to 16"), -2 * PI,
                     2 * PI, -PI / 2, PI / 2);
        if (st == RS_OK)
            s->yaw = d[0], s->pitch = d[1], s->distance = d[2];
        return st;
    case F_PRESET: return read_name(f, presets, &s->preset, e);
    case F_MAXIMIZED:
        if (strcmp(f->v, "none") == 0) {
            s->maximized = -1;
            return RS_OK;
        }
        return read_name(f, panels, &s->maximized, e);
    case F_EQ_SCROLL: return read_reals(f, 1, -1e4, 1e4, &s->eq_scroll, e);
    case F_EQ_EXPAND: return read_int(f, 0, 1, &s->eq_expand, e);
    case F_BOXES: return read_int(f, 0, 1, &s->show_boxes, e);
    case F_ERROR_VIEW: return read_int(f, 0, 1, &s->error_view, e);
    case F_EQ_COMPARE: return read_int(f, 0, 1, &s->eq_compare, e);
    default: return read_int(f, 0, 1, &s->show_help, e); /* F_HELP */
    }
}

static int hex(int c)
{
    return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
}

rs_status rs_state_parse(rs_state *s, const char *text, size_t len, const char *name, rs_error *e)
{
    field_at f;
    rs_state_init(s);
    int seen[F_COUNT] = {0};
    f.name = name ? name : "state";
    int line = 1, nfields = 0, cam_line = 0, cam_col = 0;
    size_t at = 0, line_start = 0;
    if (len > RS_STATE_MAX)
        return rs_error_set(e, RS_ERR_PARSE, f.name, 0, 0, "a state of %zu bytes (at most %d)", len, RS_STATE_MAX);
    while (at < len) {
        const char c = text[at];
        if (c == '\n' || c == ';' || c == '\r') {
            if (c == '\n')
                line++, line_start = at + 1;
            at++;
            continue;
        }
        const int col = (int)(at - line_start) + 1;
        if (c == '#' && at == line_start) { /* a comment line of the file form */
            while (at < len && text[at] != '\n')
                at++;
            continue;
        }
        /* key */
        size_t k0 = at;
        while (at < len && text[at] != '=' && text[at] != ';' && text[at] != '\n' && text[at] != '\r')
            at++;
        char key[32];
        const size_t klen = at - k0;
        f.line = line, f.col = col, f.key = "?";
        if (at >= len || text[at] != '=') {
            sbuf o = {key, sizeof key, 0};
            put_encoded(&o, text + k0, klen > 20 ? 20 : klen);
            key[o.at < sizeof key ? o.at : sizeof key - 1] = '\0';
            return rs_error_set(e, RS_ERR_PARSE, f.name, line, col, "'%s' is not a field KEY=VALUE", key);
        }
        int k = -1;
        for (int i = 0; i < F_COUNT && k < 0; i++)
            if (strlen(keys[i]) == klen && memcmp(keys[i], text + k0, klen) == 0)
                k = i;
        if (k < 0) {
            sbuf o = {key, sizeof key, 0};
            put_encoded(&o, text + k0, klen > 20 ? 20 : klen);
            key[o.at < sizeof key ? o.at : sizeof key - 1] = '\0';
            return rs_error_set(e, RS_ERR_PARSE, f.name, line, col, "unknown field '%s'", key);
        }
        f.key = keys[k];
        if (nfields == 0 && k != F_VERSION)
            return rs_error_set(e, RS_ERR_PARSE, f.name, line, col,
                                "a state begins with raystep=%d, not with field '%s'", RS_STATE_VERSION, f.key);
        if (seen[k]++)
            return rs_error_set(e, RS_ERR_PARSE, f.name, line, col, "field '%s' is given twice", f.key);
        nfields++;
        at++; /* '=' */
        f.col = (int)(at - line_start) + 1;
        f.len = 0;
        while (at < len && text[at] != ';' && text[at] != '\n' && text[at] != '\r') {
            unsigned char b = (unsigned char)text[at];
            const int vcol = (int)(at - line_start) + 1;
            if (b == '%') {
                const int hi = at + 2 < len ? hex(text[at + 1]) : -1, lo = hi >= 0 ? hex(text[at + 2]) : -1;
                if (lo < 0) {
                    f.col = vcol;
                    return bad(e, &f, N_("'%%' is not followed by two hexadecimal digits"));
                }
                b = (unsigned char)(hi * 16 + lo);
                at += 3;
            } else if (!plain(b)) {
                f.col = vcol;
                return bad(e, &f, N_("byte 0x%02X must be written %%%02X"), b, b);
            } else {
                at++;
            }
            if (f.len + 1 >= sizeof f.v) {
                f.col = vcol;
                return bad(e, &f, N_("a value longer than %zu bytes"), sizeof f.v - 1);
            }
            f.v[f.len++] = (char)b;
        }
        f.v[f.len] = '\0';
        const rs_status st = read_value(s, &f, k, e);
        if (st != RS_OK)
            return st;
        if (k == F_CAMERA)
            cam_line = f.line, cam_col = f.col;
    }
    static const int needed[] = {F_VERSION, F_SCENE, F_HASH, F_STEP};
    for (size_t i = 0; i < sizeof needed / sizeof needed[0]; i++)
        if (!seen[needed[i]])
            return rs_error_set(e, RS_ERR_PARSE, f.name, line, 0, "field '%s' is missing", keys[needed[i]]);
    if (s->camera < RS_CAM_STEPS && s->step != 0)
        return rs_error_set(e, RS_ERR_PARSE, f.name, cam_line, cam_col,
                            "field 'camera': the camera's construction (camera=%d) is stepped only at step=0",
                            s->camera);
    return RS_OK;
}

/* ---- the scene's path -------------------------------------------------------------- */

rs_status rs_state_scene_path(const rs_state *s, const char *name, const char *dir, char *out, size_t n,
                              rs_error *e)
{
    const char *p = s->scene, *at = name ? name : "state";
    const int line = s->scene_line, col = s->scene_col;
    const size_t len = strlen(p);
    if (len < 7 || strcmp(p + len - 6, ".scene") != 0)
        return rs_error_set(e, RS_ERR_PARSE, at, line, col, "field 'scene': '%.200s' does not end in .scene", p);
    if (p[0] != '/') {
        for (const char *q = p; *q;) {
            const size_t part = strcspn(q, "/");
            if (part == 2 && q[0] == '.' && q[1] == '.')
                return rs_error_set(e, RS_ERR_PARSE, at, line, col,
                                    "field 'scene': '%.200s' climbs out of the state's folder ('..')", p);
            q += part + (q[part] == '/');
        }
    }
    const int w = snprintf(out, n, "%s%s", p[0] == '/' || !dir ? "" : dir, p);
    if (w < 0 || (size_t)w >= n)
        return rs_error_set(e, RS_ERR_PARSE, at, line, col, "field 'scene': the path is too long");
    return RS_OK;
}

void rs_state_dir_of(const char *path, char *out, size_t n)
{
    const char *slash = strrchr(path, '/');
    const size_t len = slash ? (size_t)(slash - path) + 1 : 0;
    snprintf(out, n, "%.*s", (int)len, path);
}

int rs_state_name_scene(rs_state *s, const char *path, const char *dir)
{
    char real[4096], base[4096];
    snprintf(s->scene, sizeof s->scene, "%s", path);
    if (!realpath(path, real) || !realpath(dir && *dir ? dir : ".", base))
        return -1;
    const size_t b = strlen(base);
    if (strcmp(base, "/") != 0 && strncmp(real, base, b) == 0 && real[b] == '/')
        snprintf(s->scene, sizeof s->scene, "%.1023s", real + b + 1);
    else
        snprintf(s->scene, sizeof s->scene, "%.1023s", real);
    return 0;
}
