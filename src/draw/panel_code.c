/*
 * panel_code.c — draw: the code panel, the lecture's scan loop with the line
 * the next sub-step executes highlighted and the loop's live variables.
 *
 * The listing is the code that is running (code_listing.c); this file turns
 * every line of it into markup coloured as the rest of the window colours
 * the lecture, adds the watch lines under it (x and y, the vectors V, VV0,
 * DXTF and DYTF, the next sub-step in words), wraps them at the window's
 * body size, and draws them a block at a time: framed under the
 * reading's title, the statement the last sub-step ran lit with the part it
 * is about boxed, the other lines numbered.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw/layout.h"
#include "draw/text.h"

/* One block of the panel: a line of markup in a font, wrapped at
 * the panel's width with a hanging indent, so that no text is ever cut. */
typedef struct code_item {
    char markup[1024];
    rs_font font;
    uint32_t rgb;
    int line;     /* listing line, −1 for the watch lines */
    double gap;   /* space above, times the line height */
    double h;     /* measured height */
} code_item;

/* The text size the panel's blocks are drawn at and where they go. */
typedef struct code_fit {
    double px; /* text size */
    double x0; /* left edge of the text, past the line numbers' gutter */
    double w;  /* width the text wraps at */
} code_fit;

#define NBSP "\xC2\xA0" /* U+00A0 NO-BREAK SPACE */

/* ---- a listing line as markup -------------------------------------------- */

/* The colour a lecture name is printed in, matching the schematic's arrows. */
static int name_role(const char *w, size_t len)
{
    static const struct { const char *name; rs_role role; } names[] = {
        {"DXTF", RS_ROLE_DXTF}, {"DYTF", RS_ROLE_DYTF}, {"VV0", RS_ROLE_CORNER},
        {"V", RS_ROLE_CURRENT}, {"S", RS_ROLE_CORNER}, {"R", RS_ROLE_CORNER},
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strlen(names[i].name) == len && strncmp(w, names[i].name, len) == 0)
            return (int)names[i].role;
    return -1;
}

/* Pango markup for one line of code: comments muted and italic, keywords bold,
 * the lecture's vectors in their schematic colours. The plain text (and so
 * every byte column) is the line itself. */
static void line_markup(const char *line, const rs_theme *t, char *out, size_t n)
{
    char hex[8], esc[256];
    out[0] = '\0';
    for (const char *p = line; *p;) {
        if (p[0] == '/' && p[1] == '*') {
            const char *e = strstr(p + 2, "*/");
            size_t len = e ? (size_t)(e + 2 - p) : strlen(p);
            char part[256];
            snprintf(part, sizeof part, "%.*s", (int)len, p);
            rs_text_escape(part, esc, sizeof esc);
            rs_theme_hex(t->muted, hex);
            rs_text_cat(out, n, "<span foreground='%s' style='italic'>%s</span>", hex, esc);
            p += len;
        } else if ((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') || *p == '_') {
            const char *e = p;
            while ((*e >= 'A' && *e <= 'Z') || (*e >= 'a' && *e <= 'z') || (*e >= '0' && *e <= '9') || *e == '_')
                e++;
            size_t len = (size_t)(e - p);
            int role = name_role(p, len);
            int kw = (len == 3 && !strncmp(p, "for", 3)) || (len == 2 && !strncmp(p, "if", 2));
            if (role >= 0) {
                rs_theme_hex(t->role[role].rgb, hex);
                rs_text_cat(out, n, "<span foreground='%s' weight='bold'>%.*s</span>", hex, (int)len, p);
            } else if (kw) {
                rs_text_cat(out, n, "<b>%.*s</b>", (int)len, p);
            } else {
                rs_text_cat(out, n, "%.*s", (int)len, p);
            }
            p = e;
        } else {
            char one[2] = {*p, 0};
            rs_text_escape(one, esc, sizeof esc);
            rs_text_cat(out, n, "%s", esc);
            p++;
        }
    }
}

/* Like line_markup, with the byte columns skip0..skip1 of the line (a call
 * the branch taken passes over) struck through and muted; skip1 < 0: none. */
static void mark_markup(const char *line, int skip0, int skip1, const rs_theme *t, char *out, size_t n)
{
    const int len = (int)strlen(line);
    if (skip1 < 0 || skip0 < 0 || skip1 > len || skip0 >= skip1) {
        line_markup(line, t, out, n);
        return;
    }
    char part[256], m[1024], hex[8], esc[256];
    snprintf(part, sizeof part, "%.*s", skip0, line);
    line_markup(part, t, out, n);
    snprintf(part, sizeof part, "%.*s", skip1 - skip0, line + skip0);
    rs_text_escape(part, esc, sizeof esc);
    rs_theme_hex(t->muted, hex);
    rs_text_cat(out, n, "<span foreground='%s' strikethrough='true'>%s</span>", hex, esc);
    line_markup(line + skip1, t, m, sizeof m);
    rs_text_cat(out, n, "%s", m);
}

/* ---- the watch lines ----------------------------------------------------- */

/* What the next sub-step does, in words, for the line under the listing. */
static void next_words(const rs_snap *s, const rs_view *v, char *buf, size_t n)
{
    const char *what = "";
    char tmp[96];
    if (s->pos >= s->total) {
        snprintf(buf, n, "%s", RS_TR(v, "frame done"));
        return;
    }
    if (s->pos == 0 && s->camera < RS_CAM_STEPS) {
        snprintf(tmp, sizeof tmp, RS_TR(v, "build %s"), rs_cam_step_name(s->camera + 1));
        what = tmp;
    } else switch (s->phase) {
    case RS_PHASE_BUILD_V: what = RS_TR(v, "build V"); break;
    case RS_PHASE_TEST: {
        /* with effects, the ray being followed may be a secondary one */
        const rs_snap_ray *f = rs_snap_ray_now(s);
        const int k = f ? f->k : s->k;
        if (f && f->kind != RS_RAY_PRIMARY)
            snprintf(tmp, sizeof tmp, RS_TR(v, "%s ray: intersec with object %d (%s)"),
                     RS_TR(v, rs_ray_kind_name(f->kind)), k,
                     RS_TR(v, s->scene->objects[k].name));
        else
            snprintf(tmp, sizeof tmp, RS_TR(v, "intersec(V) with object %d (%s)"), k,
                     RS_TR(v, s->scene->objects[k].name));
        what = tmp;
        break;
    }
    case RS_PHASE_CHOOSE: what = RS_TR(v, "choose the nearest hit"); break;
    case RS_PHASE_WRITE:
        /* the lecture calls putpixel only when intersec(V) is true */
        what = s->fx || s->winner >= 0 ? "putpixel(x,y,cor)"
                                       : RS_TR(v, "no hit: putpixel is not called");
        break;
    case RS_PHASE_LIGHT:
        snprintf(tmp, sizeof tmp, RS_TR(v, "light %d: N·L and its shadow ray"),
                 s->nrays > 0 ? s->rays[s->nrays - 1].light : 0);
        what = tmp;
        break;
    case RS_PHASE_REFLECT: what = RS_TR(v, "reflected ray R = V − 2(V·N)N"); break;
    case RS_PHASE_REFRACT: what = RS_TR(v, "refracted ray (Snell)"); break;
    case RS_PHASE_SHADE: what = RS_TR(v, "shade: sum the terms"); break;
    }
    char esc[160];
    rs_text_escape(what, esc, sizeof esc);
    snprintf(buf, n, "%s %s", RS_TR(v, "next:"), esc);
}

/* The watch lines' vectors with their components right-aligned in columns
 * as wide as the widest of them (a monospaced font: columns are characters),
 * so V, VV0, DXTF and DYTF read down as well as across. */
static void watch_vectors(const dvec3 *val, int nv, rs_lang lang, char out[][160])
{
    char c[4][3][32];
    long wide = 0;
    for (int i = 0; i < nv; i++) {
        const double m = fmax(fabs(val[i].x), fmax(fabs(val[i].y), fabs(val[i].z)));
        const double comp[3] = {val[i].x, val[i].y, val[i].z};
        for (int k = 0; k < 3; k++) {
            rs_text_num(rs_text_denoise(comp[k], m), 4, c[i][k], sizeof c[i][k]);
            rs_lang_localize_number(lang, c[i][k], sizeof c[i][k]);
            wide = fmax(wide, g_utf8_strlen(c[i][k], -1));
        }
    }
    /* No-break spaces inside the parentheses: a tuple that does not fit
     * after its name wraps whole onto the next line, never between two of
     * its components (the separator's space is one, too). */
    const char *sep = rs_lang_list_sep(lang);
    for (int i = 0; i < nv; i++) {
        out[i][0] = '\0';
        for (int k = 0; k < 3; k++) {
            rs_text_cat(out[i], 160, "%s", k ? "" : "(");
            if (k)
                rs_text_cat(out[i], 160, "%.1s" NBSP, sep);
            for (long pad = wide - g_utf8_strlen(c[i][k], -1); pad > 0; pad--)
                rs_text_cat(out[i], 160, NBSP);
            rs_text_cat(out[i], 160, "%s", c[i][k]);
        }
        rs_text_cat(out[i], 160, ")");
    }
}

/* Fills it with the watch lines of snapshot s (with a scene) in theme t;
 * returns how many (6). */
static int watch_lines(const rs_view *v, const rs_snap *s, const rs_theme *t, code_item *it)
{
    const rs_code_vars cv = rs_code_state(s);
    int n = 0;
    code_item *x = &it[n++];
    x->font = RS_FONT_MONO, x->rgb = t->fg, x->line = -1, x->gap = 0.5;
    if (cv.set)
        snprintf(x->markup, sizeof x->markup, "x    = <b>%d</b>   y = <b>%d</b>", cv.x, cv.y);
    else
        snprintf(x->markup, sizeof x->markup, "x    = —   y = —");
    const struct { const char *name; dvec3 val; rs_role role; } watch[] = {
        {"V   ", cv.V, RS_ROLE_CURRENT},
        {"VV0 ", s->scene->cam.VV0, RS_ROLE_CORNER},
        {"DXTF", s->scene->cam.DXTF, RS_ROLE_DXTF},
        {"DYTF", s->scene->cam.DYTF, RS_ROLE_DYTF},
    };
    dvec3 vals[4];
    char cols[4][160];
    for (int i = 0; i < 4; i++)
        vals[i] = watch[i].val;
    watch_vectors(vals, 4, v->lang, cols);
    for (int i = 0; i < 4; i++, n++) {
        char hex[8];
        rs_theme_hex(t->role[watch[i].role].rgb, hex);
        it[n].font = RS_FONT_MONO, it[n].rgb = t->fg, it[n].line = -1, it[n].gap = 0;
        static const int built_at[4] = {RS_CAM_STEPS + 1, RS_CAM_VV0, RS_CAM_DXTF, RS_CAM_DYTF};
        if (rs_conceals(&v->conceal, watch[i].name))
            snprintf(it[n].markup, sizeof it[n].markup, "<span foreground='%s' weight='bold'>%s</span> = ?",
                     hex, watch[i].name);
        else if ((i == 0 && !cv.set) || (i > 0 && s->camera < built_at[i])) /* not built yet */
            snprintf(it[n].markup, sizeof it[n].markup, "<span foreground='%s' weight='bold'>%s</span> = —",
                     hex, watch[i].name);
        else
            snprintf(it[n].markup, sizeof it[n].markup,
                     "<span foreground='%s' weight='bold'>%s</span> = %s", hex, watch[i].name, cols[i]);
    }
    next_words(s, v, it[n].markup, sizeof it[n].markup);
    it[n].font = RS_FONT_SANS, it[n].rgb = t->muted, it[n].line = -1, it[n].gap = 0;
    return n + 1;
}

/* ---- the blocks laid out ------------------------------------------------- */

/* markup m with a tuple's column padding taken out (no-break spaces after
 * its "(" and all but one after each separator) into out (n bytes); with
 * `loose`, that one space is a plain one too: where the tuple may break
 * when it cannot wrap whole. */
static void compact(const char *m, int loose, char *out, size_t n)
{
    size_t at = 0;
    for (const char *p = m; *p && at + 2 < n;) {
        const int open = *p == '(', sep = *p == ',' || *p == ';';
        out[at++] = *p++;
        if (!open && !sep)
            continue;
        int pads = 0;
        for (; strncmp(p, NBSP, 2) == 0; p += 2)
            pads++;
        if (sep && pads > 0) {
            if (loose)
                out[at++] = ' ';
            else if (at + 3 < n)
                out[at++] = NBSP[0], out[at++] = NBSP[1];
        }
    }
    out[at] = '\0';
}

/* 1 if layout l, wrapped at words, is wider than w: a word longer than the line. */
static int too_wide(PangoLayout *l, double w)
{
    PangoRectangle ink, logical;
    pango_layout_get_extents(l, &ink, &logical);
    return (double)logical.width / PANGO_SCALE > w + 0.5;
}

/* The layout of item it at text size px, wrapped at
 * width w: at spaces (a tuple's are no-break ones, so it wraps whole); where
 * a tuple is longer than the line, without its columns' padding, then
 * between its components; only then inside a word. */
static PangoLayout *item_layout(cairo_t *cr, const code_item *it, double px, double w)
{
    w = fmax(w, px * 4);
    rs_text_set how = rs_text_defaults;
    how.width = (int)(w * PANGO_SCALE);
    how.indent = -(int)(px * 0.602 * 4 * PANGO_SCALE); /* continuations: 4 characters in */
    const char *m = it->markup;
    PangoLayout *l = rs_text_layout_set(cr, it->font, px, m, 1, &how);
    char c[sizeof it->markup];
    for (int loose = 0; loose < 2 && l && too_wide(l, w); loose++) {
        compact(it->markup, loose, c, sizeof c);
        l = rs_text_layout_set(cr, it->font, px, m = c, 1, &how);
    }
    if (l && too_wide(l, w)) {
        how.wrap = PANGO_WRAP_WORD_CHAR;
        l = rs_text_layout_set(cr, it->font, px, m, 1, &how);
    }
    return l;
}

/* Height of all items at px in width w, each item's height in it->h. */
static double measure_items(cairo_t *cr, code_item *it, int n, double px, double w)
{
    double sum = 0, lw;
    for (int i = 0; i < n; i++) {
        rs_text_extent(item_layout(cr, &it[i], px, w), &lw, &it[i].h);
        it[i].h = fmax(it[i].h, px * 1.3);
        sum += it[i].h + it[i].gap * px * 1.3;
    }
    return sum;
}

/* Where the n items it (the listing first) go in content rectangle in of
 * panel r, with each item's height measured into it->h. */
static code_fit fit_items(cairo_t *cr, rs_rect r, rs_rect in, const rs_view *v, code_item *it, int n)
{
    /* Size: the window's body text, as in the equations beside it (so no
     * text of the window is smaller than another's body); lines wrap at the
     * panel's width, and the watch lines that do not fit under the listing
     * are not shown. The gutter holds two digits and, left of them, the
     * bar that marks the lit lines. */
    const double gutter_ch = 3.5, ch = 0.602; /* DejaVu Sans Mono advance, in em */
    const double px = rs_text_body(r, v);
    const double x0 = in.x + px * gutter_ch * ch, w = in.x + in.w - px * 0.3 - x0;
    measure_items(cr, it, n, px, w);
    const code_fit f = {px, x0, w};
    return f;
}

/* ---- the panel ----------------------------------------------------------- */

/* The panel's title: which reading the listing is. */
static const char *reading_title(const rs_code *c, rs_reading r, const rs_view *v)
{
    if (c->verbatim)
        return RS_TR(v, "Scan loop — as printed in the notes");
    if (r.errata == 0)
        return RS_TR(v, "Scan loop — fixed");
    return RS_TR(v, "Scan loop — some readings of the text");
}

/* Boxes the part of listing line `it` that the sub-step is about (byte
 * columns col0..col1), on each visual line it spans once wrapped. */
static void box_part(cairo_t *cr, PangoLayout *l, double x0, double y, rs_rect in, double px, int col0,
                     int col1, const rs_theme *t)
{
    PangoRectangle a, b;
    pango_layout_index_to_pos(l, col0, &a);
    pango_layout_index_to_pos(l, col1 - 1, &b);
    rs_theme_stroke_style(cr, t, RS_ROLE_CURRENT, px / 10);
    const double lh = (double)a.height / PANGO_SCALE;
    double ax = x0 + (double)a.x / PANGO_SCALE, ay = y + (double)a.y / PANGO_SCALE;
    double bx = x0 + (double)(b.x + b.width) / PANGO_SCALE, by = y + (double)b.y / PANGO_SCALE;
    const double left = in.x + 1, right = in.x + in.w - 1.5;
    if (a.y == b.y) {
        cairo_rectangle(cr, fmax(left, ax - px * 0.15), ay + lh * 0.04, fmin(right, bx + px * 0.15) - fmax(left, ax - px * 0.15), lh * 0.92);
    } else { /* split by the wrap: the end of one visual line, the start of the next */
        cairo_rectangle(cr, fmax(left, ax - px * 0.15), ay + lh * 0.04, right - fmax(left, ax - px * 0.15), lh * 0.92);
        cairo_rectangle(cr, x0 + px * 0.602 * 4 - px * 0.15, by + lh * 0.04, fmin(right, bx + px * 0.15) - (x0 + px * 0.602 * 4 - px * 0.15), lh * 0.92);
    }
    cairo_stroke(cr);
}

void rs_draw_code(cairo_t *cr, rs_rect r, const rs_view *v)
{
    const rs_theme *t = rs_theme_get(v->theme);
    const rs_snap *s = rs_view_snap(v);
    const rs_snap_scene *sc = s->scene;
    rs_code c;
    rs_code_listing(sc ? sc->cam.reading : rs_reading_fixed(), v->lang, &c);
    if (sc)
        rs_code_listing_effects(sc->effects, sc->antialias, &c);
    rs_rect in = rs_panel_frame(cr, r, v, reading_title(&c, sc ? sc->cam.reading : rs_reading_fixed(), v));
    cairo_save(cr);
    cairo_rectangle(cr, in.x, in.y, in.w, in.h);
    cairo_clip(cr);

    /* What the panel shows: the listing, then the loop's variables as C
     * holds them once the lit statement has run, and the camera's vectors
     * the loop adds, like a debugger's watch window. */
    static code_item it[RS_CODE_MAX_LINES + 8];
    const rs_code_mark m = rs_code_done(s, &c);
    /* The camera's lines come first, unnumbered: the loop's lines keep the
     * numbers the notes give them. Once the scan is under way they fold
     * into one line, which leaves the loop and its variables the room. */
    int ncam = 0;
    while (ncam < c.n && c.role[ncam] == RS_CODE_CAMERA)
        ncam++;
    const int folded = sc && s->pos > 0;
    int n = 0;
    if (folded && ncam > 0) {
        code_item *x = &it[n++];
        x->font = RS_FONT_SANS, x->rgb = t->muted, x->line = -1, x->gap = 0;
        snprintf(x->markup, sizeof x->markup, "%s", RS_TR(v, "VV, DXTV, DYTV, RX, RY, DXTF, DYTF, VV1, VV0: the camera, built (Home: its steps)"));
    }
    for (int i = folded ? ncam : 0; i < c.n; i++, n++) {
        if (i == m.line)
            mark_markup(c.line[i], m.skip0, m.skip1, t, it[n].markup, sizeof it[n].markup);
        else
            line_markup(c.line[i], t, it[n].markup, sizeof it[n].markup);
        it[n].font = RS_FONT_MONO, it[n].rgb = t->fg, it[n].line = i, it[n].gap = i == ncam && ncam > 0 && !folded ? 0.4 : 0;
    }
    const int watch0 = n; /* the first watch line */
    if (sc)
        n += watch_lines(v, s, t, it + n);
    const code_fit f = fit_items(cr, r, in, v, it, n);
    const double px = f.px, x0 = f.x0, w = f.w;
    const double lh = px * 1.3;

    double y = in.y + px * 0.3;
    char num[16];
    for (int i = 0; i < n; i++) {
        const int line = it[i].line;
        y += it[i].gap * lh;
        if (y + it[i].h > in.y + in.h + 0.5)
            break; /* at the body's size the panel is full: what follows is not shown cut */
        if (i == watch0) { /* the rule between the listing and the watch lines */
            rs_theme_rgb(cr, t->border);
            cairo_set_line_width(cr, 1.0 / (v->device_scale > 0 ? v->device_scale : 1));
            cairo_move_to(cr, in.x + px * 0.3, y - lh * 0.25);
            cairo_line_to(cr, in.x + in.w - px * 0.3, y - lh * 0.25);
            cairo_stroke(cr);
        }
        const int cur = line >= 0 && m.line >= 0 && line >= m.line && line < m.line + m.nlines;
        if (cur) {
            /* the band, and a bar in the gutter that says so without colour */
            rs_theme_rgb(cr, t->hl_bg);
            cairo_rectangle(cr, in.x, y, in.w, it[i].h);
            cairo_fill(cr);
            rs_theme_rgb(cr, t->role[RS_ROLE_CURRENT].rgb);
            cairo_rectangle(cr, in.x + px * 0.08, y, px * 0.22, it[i].h);
            cairo_fill(cr);
            PangoLayout *l = item_layout(cr, &it[i], px, w);
            if (l && m.nlines == 1 && m.col1 >= 0)
                box_part(cr, l, x0, y + (lh - px * 1.17) / 2, in, px, m.col0, m.col1, t);
        }
        if (line >= ncam) {
            /* on the band in the text's own colour: the muted one is too faint there */
            snprintf(num, sizeof num, "%d", line + 1 - ncam);
            rs_text(cr, RS_FONT_MONO, px, x0 - px * 0.5, y + (lh - px * 1.17) / 2, 1, cur ? t->fg : t->muted,
                    num);
        }
        PangoLayout *l = item_layout(cr, &it[i], px, w);
        if (l) {
            rs_theme_rgb(cr, it[i].rgb);
            cairo_move_to(cr, x0, y + (line >= 0 ? (lh - px * 1.17) / 2 : 0));
            rs_text_show(cr, l);
        }
        y += it[i].h;
    }
    cairo_restore(cr);
}
