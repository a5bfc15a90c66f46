/*
 * panel_code.c — draw: the code panel, the lecture's scan loop with the line
 * the next sub-step executes highlighted and the loop's live variables.
 *
 * Layer: draw (cairo + pango). Depends on layout.h, text.h, theme.h.
 *
 * The as-written reading shows the loop exactly as the notes print it
 * (component-wise additions, "V.x = VV0.x ;", the extra closing brace); any
 * other reading shows the loop its switches amount to, so the listing is
 * always the code that is running.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw/layout.h"
#include "draw/text.h"

/* One line of a listing and what it does. A line with a comment is a
 * message: in Portuguese it reads as the lecture printed it. */
typedef struct src_line {
    const char *text;
    rs_code_role role;
} src_line;

#define L(text, role) {text, role}

static const src_line head_start[] = {L("V = VV0;", RS_CODE_START)};
static const src_line head_centre[] = {
    L("S = VV0 + ½·DXTF + ½·DYTF;", RS_CODE_START),
    L("V = S;", RS_CODE_START),
};
static const src_line loop_y[] = {
    L("for (y=0; y<TY; y++)", RS_CODE_OTHER),
    L("{", RS_CODE_OTHER),
};
static const src_line loop_x[] = {
    L("  for (x=0; x<TX; x++)", RS_CODE_OTHER),
    L("  {", RS_CODE_OTHER),
};
static const src_line test[] = {L("    if (intersec(V)) putpixel(x,y,cor);", RS_CODE_TEST)};
static const src_line step_printed[] = {
    L(N_("    V.x = V.x + DXTF.x; /* move V one */"), RS_CODE_STEP),
    L(N_("    V.y = V.y + DXTF.y; /* point to the */"), RS_CODE_STEP),
    L(N_("    V.z = V.z + DXTF.z; /* right */"), RS_CODE_STEP),
};
static const src_line close_x[] = {L("  }", RS_CODE_OTHER)};
static const src_line reset_printed[] = {
    L(N_("  V.x = VV0.x ; /* bring V back */"), RS_CODE_ROW),
};
static const src_line reset_centre[] = {
    L(N_("  V.x = S.x ;   /* bring V back */"), RS_CODE_ROW),
};
static const src_line row_printed[] = {
    L(N_("                /* to the start of */"), RS_CODE_ROW),
    L(N_("                /* the line */"), RS_CODE_ROW),
    L(N_("  V.x = V.x + DYTF.x; /* move V one */"), RS_CODE_ROW),
    L(N_("  V.y = V.y + DYTF.y; /* point */"), RS_CODE_ROW),
    L(N_("  V.z = V.z + DYTF.z; /* down */"), RS_CODE_ROW),
};
static const src_line row_save[] = {
    L(N_("  R = V;           /* start of the row */"), RS_CODE_OTHER),
};
static const src_line step_vector[] = {
    L(N_("    V = V + DXTF;  /* one pixel right */"), RS_CODE_STEP),
};
static const src_line row_vector[] = {
    L(N_("  V = R + DYTF;    /* next row, from its start */"), RS_CODE_ROW),
};
static const src_line direct_centre[] = {
    L("    V = VV0 + (x+½)·DXTF + (y+½)·DYTF;", RS_CODE_DIRECT),
};
static const src_line direct_corner[] = {
    L("    V = VV0 + x·DXTF + y·DYTF;", RS_CODE_DIRECT),
};
static const src_line direct_drift[] = {
    L(N_("    /* + the printed row reset's drift */"), RS_CODE_DIRECT),
};
static const src_line close_y[] = {L("}", RS_CODE_OTHER)};

static void add(rs_code *c, rs_lang lang, const src_line *s, int n)
{
    for (int i = 0; i < n && c->n < RS_CODE_MAX_LINES; i++, c->n++) {
        c->line[c->n] = rs_tr_in(lang, s[i].text);
        c->role[c->n] = s[i].role;
    }
}

#define ADD(c, lang, arr) add(c, lang, arr, (int)(sizeof arr / sizeof arr[0]))

void rs_code_listing(rs_reading r, rs_lang lang, rs_code *c)
{
    memset(c, 0, sizeof *c);
    const int corner = (r.errata & RS_SLIP_CORNER_RAYS) != 0;
    if (r.stepping == RS_STEPPING_DIRECT) {
        /* V from its pixel's indices: no state carried from pixel to pixel. */
        ADD(c, lang, loop_y);
        ADD(c, lang, loop_x);
        if (corner)
            ADD(c, lang, direct_corner);
        else
            ADD(c, lang, direct_centre);
        if (r.errata & RS_SLIP_ROW_RESET)
            ADD(c, lang, direct_drift);
        ADD(c, lang, test);
        ADD(c, lang, close_x);
        ADD(c, lang, close_y);
        return;
    }
    if (corner)
        ADD(c, lang, head_start);
    else
        ADD(c, lang, head_centre);
    ADD(c, lang, loop_y);
    if (r.errata & RS_SLIP_ROW_RESET) {
        /* The printed loop, component by component. */
        ADD(c, lang, loop_x);
        ADD(c, lang, test);
        ADD(c, lang, step_printed);
        ADD(c, lang, close_x);
        if (corner)
            ADD(c, lang, reset_printed);
        else
            ADD(c, lang, reset_centre);
        ADD(c, lang, row_printed);
        ADD(c, lang, close_y);
        c->verbatim = r.errata == RS_SLIP_ALL;
        if (c->verbatim)
            ADD(c, lang, close_y); /* the notes' extra brace, kept as printed */
        return;
    }
    ADD(c, lang, row_save);
    ADD(c, lang, loop_x);
    ADD(c, lang, test);
    ADD(c, lang, step_vector);
    ADD(c, lang, close_x);
    ADD(c, lang, row_vector);
    ADD(c, lang, close_y);
}

/* The loop that replaces putpixel(x,y,cor) when the scene asks for effects. */
static const src_line fx_call[] = {
    L("    cor = trace(Po, V, 0);", RS_CODE_TEST),
    L("    putpixel(x,y,cor);", RS_CODE_WRITE),
};
static const src_line fx_head[] = {
    L("trace(P, V, d):", RS_CODE_OTHER),
    L("  X = nearest hit of P + s·V;", RS_CODE_HIT),
};
static const src_line fx_flat[] = {L("  c = cor;", RS_CODE_HIT)};
static const src_line fx_lit[] = {L("  c = ambient·cor;", RS_CODE_HIT)};
static const src_line fx_lights[] = {L("  for (j = 0; j < lights; j++)", RS_CODE_LIGHT)};
static const src_line fx_shadow_test[] = {L("    if (N·L > 0 && !blocked(X, L))", RS_CODE_LIGHT)};
static const src_line fx_facing[] = {L("    if (N·L > 0)", RS_CODE_LIGHT)};
static const src_line fx_lambert[] = {L("      c += diffuse·(N·L)·cor·light;", RS_CODE_LIGHT)};
static const src_line fx_phong[] = {
    L("      c += diffuse·(N·L)·cor·light", RS_CODE_LIGHT),
    L("         + specular·(N·H)^n·light;", RS_CODE_LIGHT),
};
static const src_line fx_reflect[] = {
    L("  if (reflect > 0 && d < DEPTH)", RS_CODE_REFLECT),
    L("    c += reflect·trace(X, V − 2(V·N)N, d+1);", RS_CODE_REFLECT),
};
static const src_line fx_refract[] = {
    L("  if (transmit > 0 && d < DEPTH)", RS_CODE_REFRACT),
    L("    c += transmit·trace(X, T(Snell), d+1);", RS_CODE_REFRACT),
};
static const src_line fx_return[] = {L("  return c;", RS_CODE_SHADE)};

void rs_code_listing_effects(const rs_effects *fx, rs_code *c)
{
    if (rs_effects_flat(fx))
        return;
    /* the call where putpixel was */
    int at = 0;
    while (at < c->n && c->role[at] != RS_CODE_TEST)
        at++;
    if (at == c->n || c->n + 1 >= RS_CODE_MAX_LINES)
        return;
    for (int i = c->n; i > at + 1; i--) {
        c->line[i] = c->line[i - 1];
        c->role[i] = c->role[i - 1];
    }
    c->n++;
    for (int i = 0; i < 2; i++) {
        c->line[at + i] = fx_call[i].text;
        c->role[at + i] = fx_call[i].role;
    }
    /* the trace function, after the loops */
    ADD(c, RS_LANG_EN, fx_head);
    if (rs_effects_lit(fx)) {
        ADD(c, RS_LANG_EN, fx_lit);
        ADD(c, RS_LANG_EN, fx_lights);
        if (fx->on & RS_FX_SHADOWS)
            ADD(c, RS_LANG_EN, fx_shadow_test);
        else
            ADD(c, RS_LANG_EN, fx_facing);
        if (fx->on & RS_FX_PHONG)
            ADD(c, RS_LANG_EN, fx_phong);
        else
            ADD(c, RS_LANG_EN, fx_lambert);
    } else {
        ADD(c, RS_LANG_EN, fx_flat);
    }
    if (fx->on & RS_FX_REFLECTION)
        ADD(c, RS_LANG_EN, fx_reflect);
    if (fx->on & RS_FX_REFRACTION)
        ADD(c, RS_LANG_EN, fx_refract);
    ADD(c, RS_LANG_EN, fx_return);
}

/* The first run of lines with role `role`. */
static rs_code_mark find_role(const rs_code *c, rs_code_role role)
{
    rs_code_mark m = {-1, 0, 0, -1};
    for (int i = 0; i < c->n; i++)
        if (c->role[i] == role) {
            if (m.line < 0)
                m.line = i;
            m.nlines++;
        } else if (m.line >= 0) {
            break;
        }
    return m;
}

/* Narrows a single-line mark to the columns of `part` within its line. */
static rs_code_mark narrow(rs_code_mark m, const rs_code *c, const char *part)
{
    if (m.line < 0)
        return m;
    const char *at = strstr(c->line[m.line], part);
    if (at) {
        m.col0 = (int)(at - c->line[m.line]);
        m.col1 = m.col0 + (int)strlen(part);
    }
    return m;
}

/*
 * The stepper's next sub-step, as a place in the listing. Building V is the
 * start of the loop for pixel (0,0), the end-of-row code for the first pixel
 * of any other row and the DXTF addition otherwise (with incremental
 * stepping), or the direct formula; testing and choosing are the intersec(V)
 * call; writing is putpixel.
 */
static rs_code_mark mark_at(const rs_stepper *st, const rs_code *c, rs_phase phase, int x, int y)
{
    switch (phase) {
    case RS_PHASE_BUILD_V:
        if (st->cam.reading.stepping == RS_STEPPING_DIRECT)
            return find_role(c, RS_CODE_DIRECT);
        if (x == 0 && y == 0)
            return find_role(c, RS_CODE_START);
        return find_role(c, x == 0 ? RS_CODE_ROW : RS_CODE_STEP);
    case RS_PHASE_TEST:
    case RS_PHASE_CHOOSE:
        if (st->fx) {
            /* the primary ray's tests are the call; a secondary ray's, the hit in trace,
             * and a shadow ray's, the blocked() test */
            const rs_ray_frame *f = rs_stepper_ray(st);
            if (!f || f->kind == RS_RAY_PRIMARY)
                return narrow(find_role(c, RS_CODE_TEST), c, "trace(Po, V, 0)");
            if (f->kind == RS_RAY_SHADOW)
                return narrow(find_role(c, RS_CODE_LIGHT), c, "blocked(X, L)");
            return find_role(c, RS_CODE_HIT);
        }
        return narrow(find_role(c, RS_CODE_TEST), c, "if (intersec(V))");
    case RS_PHASE_WRITE:
        if (st->fx)
            return find_role(c, RS_CODE_WRITE);
        return narrow(find_role(c, RS_CODE_TEST), c, "putpixel(x,y,cor);");
    case RS_PHASE_LIGHT: return find_role(c, RS_CODE_LIGHT);
    case RS_PHASE_REFLECT: return find_role(c, RS_CODE_REFLECT);
    case RS_PHASE_REFRACT: return find_role(c, RS_CODE_REFRACT);
    case RS_PHASE_SHADE: return find_role(c, RS_CODE_SHADE);
    }
    rs_code_mark none = {-1, 0, 0, -1};
    return none;
}

rs_code_mark rs_code_current(const rs_stepper *st, const rs_code *c)
{
    rs_code_mark none = {-1, 0, 0, -1};
    if (!st || st->pos >= st->total || st->y >= st->cam.d.Ty)
        return none;
    return mark_at(st, c, st->phase, st->x, st->y);
}

rs_code_mark rs_code_done(const rs_stepper *st, const rs_code *c)
{
    rs_code_mark m = {-1, 0, 0, -1};
    if (!st || st->pos <= 0)
        return m;
    if (st->pos >= st->total) {
        m.line = c->n - 1; /* the loops' closing brace: both loops have ended */
        m.nlines = 1;
        return m;
    }
    const rs_progress p = rs_progress_of(st);
    if (st->fx)
        return mark_at(st, c, st->last.phase, p.x, p.y); /* what the last sub-step ran */
    const rs_phase ph = p.written ? RS_PHASE_WRITE : p.chosen ? RS_PHASE_CHOOSE
                        : p.tested > 0 ? RS_PHASE_TEST : RS_PHASE_BUILD_V;
    return mark_at(st, c, ph, p.x, p.y);
}

rs_code_vars rs_code_state(const rs_stepper *st)
{
    rs_code_vars s = {0, 0, 0, {0, 0, 0}};
    if (!st || st->pos <= 0)
        return s; /* nothing has run: x, y and V hold no value yet */
    s.set = 1;
    s.V = st->V;
    if (st->pos >= st->total) {
        /* after the loops, as C leaves them: x = TX from the last row, y = TY */
        s.x = st->cam.d.Tx;
        s.y = st->cam.d.Ty;
        return s;
    }
    const rs_progress p = rs_progress_of(st);
    s.x = p.x;
    s.y = p.y;
    return s;
}

int rs_code_current_line(const rs_stepper *st, rs_lang lang)
{
    if (!st)
        return -1;
    rs_code c;
    rs_code_listing(st->cam.reading, lang, &c);
    rs_code_listing_effects(&st->scene->effects, &c);
    return rs_code_current(st, &c).line;
}

/* ---- drawing ---------------------------------------------------------------- */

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
static void code_markup(const char *line, const rs_theme *t, char *out, size_t n)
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

/* Width of the widest line at text size px, measured: the listing mixes
 * bold and regular, and ½ or · may come from a fallback font. */
static double widest(cairo_t *cr, const rs_code *c, const rs_theme *t, double px)
{
    char buf[1024];
    double w = 0, lw;
    for (int i = 0; i < c->n; i++) {
        code_markup(c->line[i], t, buf, sizeof buf);
        rs_text_extent(rs_text_layout(cr, RS_FONT_MONO, px, buf, 1), &lw, NULL);
        w = fmax(w, lw);
    }
    return w;
}

static const char *reading_title(const rs_code *c, rs_reading r, const rs_view *v)
{
    if (c->verbatim)
        return RS_TR(v, "Scan loop — as printed in the notes");
    if (r.errata == 0)
        return RS_TR(v, "Scan loop — fixed");
    return RS_TR(v, "Scan loop — some readings of the text");
}

/* What the next sub-step does, in words, for the line under the listing. */
static void next_words(const rs_stepper *st, const rs_view *v, char *buf, size_t n)
{
    const char *what = "";
    char tmp[96];
    if (st->pos >= st->total) {
        snprintf(buf, n, "%s", RS_TR(v, "frame done"));
        return;
    }
    switch (st->phase) {
    case RS_PHASE_BUILD_V: what = RS_TR(v, "build V"); break;
    case RS_PHASE_TEST: {
        /* with effects, the ray being followed may be a secondary one */
        const rs_ray_frame *f = rs_stepper_ray(st);
        const int k = f ? f->k : st->k;
        if (f && f->kind != RS_RAY_PRIMARY)
            snprintf(tmp, sizeof tmp, RS_TR(v, "%s ray: intersec with object %d (%s)"),
                     RS_TR(v, rs_ray_kind_name(f->kind)), k,
                     RS_TR(v, rs_kind_name(st->scene->objects[k].kind)));
        else
            snprintf(tmp, sizeof tmp, RS_TR(v, "intersec(V) with object %d (%s)"), k,
                     RS_TR(v, rs_kind_name(st->scene->objects[k].kind)));
        what = tmp;
        break;
    }
    case RS_PHASE_CHOOSE: what = RS_TR(v, "choose the nearest hit"); break;
    case RS_PHASE_WRITE: what = "putpixel(x,y,cor)"; break;
    case RS_PHASE_LIGHT:
        snprintf(tmp, sizeof tmp, RS_TR(v, "light %d: N·L and its shadow ray"),
                 st->nrays > 0 ? st->rays[st->nrays - 1].light : 0);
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
static void watch_vectors(const vec3 *val, int nv, rs_lang lang, char out[][160])
{
    char c[4][3][32];
    long wide = 0;
    for (int i = 0; i < nv; i++) {
        const double m = fmax(fabs((double)val[i].x), fmax(fabs((double)val[i].y), fabs((double)val[i].z)));
        const double comp[3] = {(double)val[i].x, (double)val[i].y, (double)val[i].z};
        for (int k = 0; k < 3; k++) {
            rs_text_num(rs_text_denoise(comp[k], m), 4, c[i][k], sizeof c[i][k]);
            rs_lang_localize_number(lang, c[i][k], sizeof c[i][k]);
            wide = fmax(wide, g_utf8_strlen(c[i][k], -1));
        }
    }
    for (int i = 0; i < nv; i++) {
        out[i][0] = '\0';
        for (int k = 0; k < 3; k++) {
            rs_text_cat(out[i], 160, "%s%*s%s", k ? rs_lang_list_sep(lang) : "(", (int)(wide - g_utf8_strlen(c[i][k], -1)), "",
                        c[i][k]);
        }
        rs_text_cat(out[i], 160, ")");
    }
}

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

/* The layout of item it at text size px, wrapped at width w. */
static PangoLayout *item_layout(cairo_t *cr, const code_item *it, double px, double w)
{
    PangoLayout *l = rs_text_layout(cr, it->font, px * it->size, it->markup, 1);
    if (!l)
        return NULL;
    pango_layout_set_width(l, (int)(fmax(w, px * 4) * PANGO_SCALE));
    pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
    pango_layout_set_indent(l, -(int)(px * 0.602 * 4 * PANGO_SCALE)); /* continuations: 4 characters in */
    return l;
}

/* Height of all items at px in width w, each item's height in it->h. */
static double measure_items(cairo_t *cr, code_item *it, int n, double px, double w)
{
    double sum = 0, lw;
    for (int i = 0; i < n; i++) {
        rs_text_extent(item_layout(cr, &it[i], px, w), &lw, &it[i].h);
        it[i].h = fmax(it[i].h, px * 1.3 * (it[i].size < 1 ? 1 : it[i].size));
        sum += it[i].h + it[i].gap * px * 1.3;
    }
    return sum;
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
    const rs_stepper *st = v->st;
    rs_code c;
    rs_code_listing(st ? st->cam.reading : rs_reading_fixed(), v->lang, &c);
    if (st)
        rs_code_listing_effects(&st->scene->effects, &c);
    rs_rect in = rs_panel_frame(cr, r, v, reading_title(&c, st ? st->cam.reading : rs_reading_fixed(), v));
    cairo_save(cr);
    cairo_rectangle(cr, in.x, in.y, in.w, in.h);
    cairo_clip(cr);

    /* What the panel shows: the listing, then the loop's variables as C
     * holds them once the lit statement has run, and the camera's vectors
     * the loop adds, like a debugger's watch window. */
    static code_item it[RS_CODE_MAX_LINES + 8];
    int n = 0;
    for (int i = 0; i < c.n; i++, n++) {
        code_markup(c.line[i], t, it[n].markup, sizeof it[n].markup);
        it[n].font = RS_FONT_MONO, it[n].size = 1, it[n].rgb = t->fg, it[n].line = i, it[n].gap = 0;
    }
    const rs_code_vars cv = rs_code_state(st);
    if (st) {
        code_item *x = &it[n++];
        x->font = RS_FONT_MONO, x->size = 1, x->rgb = t->fg, x->line = -1, x->gap = 0.5;
        if (cv.set)
            snprintf(x->markup, sizeof x->markup, "x    = <b>%d</b>   y = <b>%d</b>", cv.x, cv.y);
        else
            snprintf(x->markup, sizeof x->markup, "x    = —   y = —");
        /* The lecture's names for its vectors, as legends: Vetor de Visão,
         * ALVO − OBS; Vetor Inicial; vetores-deslocamento. */
        x = &it[n++];
        x->font = RS_FONT_SANS, x->size = 0.9, x->rgb = t->muted, x->line = -1, x->gap = 0;
        snprintf(x->markup, sizeof x->markup, "%s", RS_TR(v, "VV = ALVO − OBS = Pa − Po: the view vector"));
        const struct { const char *name; vec3 val; rs_role role; } watch[] = {
            {"V   ", cv.V, RS_ROLE_CURRENT},
            {"VV0 ", st->cam.VV0, RS_ROLE_CORNER},
            {"DXTF", st->cam.DXTF, RS_ROLE_DXTF},
            {"DYTF", st->cam.DYTF, RS_ROLE_DYTF},
        };
        vec3 vals[4];
        char cols[4][160];
        for (int i = 0; i < 4; i++)
            vals[i] = watch[i].val;
        watch_vectors(vals, 4, v->lang, cols);
        for (int i = 0; i < 4; i++, n++) {
            char hex[8];
            rs_theme_hex(t->role[watch[i].role].rgb, hex);
            it[n].font = RS_FONT_MONO, it[n].size = 1, it[n].rgb = t->fg, it[n].line = -1, it[n].gap = 0;
            if (i == 0 && !cv.set)
                snprintf(it[n].markup, sizeof it[n].markup, "<span foreground='%s' weight='bold'>%s</span> = —",
                         hex, watch[i].name);
            else
                snprintf(it[n].markup, sizeof it[n].markup,
                         "<span foreground='%s' weight='bold'>%s</span> = %s", hex, watch[i].name, cols[i]);
            /* the lecture's names for them: Vetor Inicial, vetores-deslocamento */
            if (i >= 1) {
                char mu[8];
                rs_theme_hex(t->muted, mu);
                rs_text_cat(it[n].markup, sizeof it[n].markup, "  <span foreground='%s'>%s</span>", mu,
                            i == 1 ? RS_TR(v, "the initial vector") : RS_TR(v, "displacement vectors"));
            }
        }
        next_words(st, v, it[n].markup, sizeof it[n].markup);
        it[n].font = RS_FONT_SANS, it[n].size = 0.9, it[n].rgb = t->muted, it[n].line = -1, it[n].gap = 0;
        n++;
    }

    /* Size: the panel's em, shrunk so that the widest line fits unwrapped,
     * times the user's font scale; lines wrap past that, and only if the
     * wrapped panel is still too tall does the text shrink to fit. */
    const double gutter_ch = 2.8, ch = 0.602; /* DejaVu Sans Mono advance, in em */
    const double ref = 20; /* text size at which the listing is measured */
    double fit = fmin(in.h / ((c.n + 7) * 1.3), ref * in.w / (widest(cr, &c, t, ref) + ref * (gutter_ch + 3.0) * ch));
    double px = fmin(rs_text_em(r, NULL) * 1.3, fit) * (v->font_scale > 0 ? v->font_scale : 1);
    double x0 = 0, w = 0;
    for (int tries = 0; tries < 30; tries++, px *= 0.94) {
        x0 = in.x + px * gutter_ch * ch;
        w = in.x + in.w - px * 0.3 - x0;
        if (measure_items(cr, it, n, px, w) + px * 0.5 <= in.h)
            break;
    }
    const double lh = px * 1.3;

    rs_code_mark m = rs_code_done(st, &c);
    double y = in.y + px * 0.3;
    char num[16];
    for (int i = 0; i < n; i++) {
        const int line = it[i].line;
        y += it[i].gap * lh;
        if (i == c.n) { /* the rule between the listing and the watch lines */
            rs_theme_rgb(cr, t->border);
            cairo_set_line_width(cr, 1.0 / (v->device_scale > 0 ? v->device_scale : 1));
            cairo_move_to(cr, in.x + px * 0.3, y - lh * 0.25);
            cairo_line_to(cr, in.x + in.w - px * 0.3, y - lh * 0.25);
            cairo_stroke(cr);
        }
        const int cur = line >= 0 && m.line >= 0 && line >= m.line && line < m.line + m.nlines;
        if (cur) {
            rs_theme_rgb(cr, t->hl_bg);
            cairo_rectangle(cr, in.x, y, in.w, it[i].h);
            cairo_fill(cr);
            PangoLayout *l = item_layout(cr, &it[i], px, w);
            if (l && m.nlines == 1 && m.col1 >= 0)
                box_part(cr, l, x0, y + (lh - px * 1.17) / 2, in, px, m.col0, m.col1, t);
            if (line == m.line)
                rs_text(cr, RS_FONT_SANS, px * 0.9, in.x + px * 0.25, y + px * 0.1, 0,
                        t->role[RS_ROLE_CURRENT].rgb, "▶");
        } else if (line >= 0) {
            snprintf(num, sizeof num, "%d", line + 1);
            rs_text(cr, RS_FONT_MONO, px * 0.7, x0 - px * 0.5, y + px * 0.25, 1, t->muted, num);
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
