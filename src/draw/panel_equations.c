/*
 * panel_equations.c — draw: the equations panel, the current pixel's maths.
 *
 * Layer: draw (cairo + pango). Depends on layout.h, text.h, theme.h.
 *
 * For the pixel the loop is on: the ray V⃗ and the lecture's parametric line
 * X = Xp + s·Xv with numbers, then for each object tested so far its implicit
 * equation, the equation with the line substituted, its coefficients,
 * discriminant and roots, and which root was taken or why none; last, which
 * object gives the pixel its colour, or that the ray hit nothing. The text is
 * built first (rs_equations_build) so it can be checked without drawing;
 * each number shown rounded remembers where it sits and its exact value, so
 * the pointer over it shows all 17 digits.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw/layout.h"
#include "draw/text.h"

#define ARROW "\xE2\x83\x97" /* U+20D7 COMBINING RIGHT ARROW ABOVE */

/* ---- building the text ---------------------------------------------------------- */

/* Markup that adds no plain text. */
static void tag(rs_eq_line *l, const char *markup) { rs_text_cat(l->markup, sizeof l->markup, "%s", markup); }

/* Plain text, escaped; counts towards the byte columns of values. */
static void text(rs_eq_line *l, const char *s)
{
    char esc[512];
    rs_text_escape(s, esc, sizeof esc);
    size_t before = strlen(l->markup);
    rs_text_cat(l->markup, sizeof l->markup, "%s", esc);
    if (strlen(l->markup) > before)
        l->plain += (int)strlen(s);
}

static rs_eq_line *line(rs_eq_text *t, rs_eq_kind kind, int object)
{
    if (t->n >= RS_EQ_MAX_LINES)
        return NULL;
    rs_eq_line *l = &t->lines[t->n++];
    memset(l, 0, sizeof *l);
    l->kind = kind;
    l->object = object;
    return l;
}

/* A number rounded to `digits`, remembered with its place and its exact
 * value for the tooltip; round-off noise, a value below RS_TEXT_NOISE times
 * `scale` (the largest of the numbers it is read with), is shown as 0. */
static void num_in(rs_eq_text *t, rs_eq_line *l, double v, double scale, int digits,
                   const char *name)
{
    char s[64];
    rs_text_num(rs_text_denoise(v, scale), digits, s, sizeof s);
    rs_lang_localize_number(t->lang, s, sizeof s);
    int start = l->plain;
    text(l, s);
    if (t->nvalues < RS_EQ_MAX_VALUES) {
        rs_eq_value *val = &t->values[t->nvalues++];
        val->line = (int)(l - t->lines);
        val->start = start;
        val->end = l->plain;
        val->v = v;
        val->name = name;
    }
}

static void num(rs_eq_text *t, rs_eq_line *l, double v, int digits, const char *name)
{
    num_in(t, l, v, fabs(v), digits, name);
}

static double vmax(vec3 v) { return fmax(fabs((double)v.x), fmax(fabs((double)v.y), fabs((double)v.z))); }

/* A vector inline: "(x, y, z)". */
static void vec(rs_eq_text *t, rs_eq_line *l, vec3 v, int digits, const char *name)
{
    const double m = vmax(v);
    text(l, "(");
    num_in(t, l, (double)v.x, m, digits, name);
    text(l, rs_lang_list_sep(t->lang));
    num_in(t, l, (double)v.y, m, digits, name);
    text(l, rs_lang_list_sep(t->lang));
    num_in(t, l, (double)v.z, m, digits, name);
    text(l, ")");
}

/* A vector in the columns of RS_EQ_TABS_VECTOR, after its "name =". */
static void vec_cols(rs_eq_text *t, rs_eq_line *l, vec3 v, int digits, const char *name)
{
    const double m = vmax(v);
    l->tabs = RS_EQ_TABS_VECTOR;
    /* the separator's first character: "," or ";" where the comma is the decimal one */
    const char sep[3] = {rs_lang_list_sep(t->lang)[0], '\t', '\0'};
    text(l, "\t(\t");
    num_in(t, l, (double)v.x, m, digits, name);
    text(l, sep);
    num_in(t, l, (double)v.y, m, digits, name);
    text(l, sep);
    num_in(t, l, (double)v.z, m, digits, name);
    text(l, ")");
}

/* A term's name typeset: vectors of one letter get an arrow, a suffix after
 * '_' or trailing digits become a subscript ("s_near" → s with "near" below,
 * "s1" → s₁). */
static void name(rs_eq_line *l, const char *nm, int dim)
{
    const char *us = strchr(nm, '_');
    size_t base = us ? (size_t)(us - nm) : strlen(nm);
    if (!us)
        while (base > 1 && nm[base - 1] >= '0' && nm[base - 1] <= '9')
            base--;
    char b[64];
    snprintf(b, sizeof b, "%.*s", (int)base, nm);
    tag(l, "<i>");
    text(l, b);
    if (dim == 3 && g_utf8_strlen(b, -1) == 1)
        text(l, ARROW);
    tag(l, "</i>");
    const char *sub = us ? us + 1 : nm + base;
    if (*sub) {
        tag(l, "<sub>");
        text(l, sub);
        tag(l, "</sub>");
    }
}

/* An equation string of the core with an arrow over its one-letter vectors:
 * capital letters standing alone that the record does not list as scalars. */
static void equation(rs_eq_line *l, const char *eq, const rs_trace_object *tr)
{
    for (const char *p = eq ? eq : ""; *p;) {
        int alone = *p >= 'A' && *p <= 'Z' && (p == eq || !((p[-1] >= 'A' && p[-1] <= 'Z') || (p[-1] >= 'a' && p[-1] <= 'z'))) &&
                    !((p[1] >= 'A' && p[1] <= 'Z') || (p[1] >= 'a' && p[1] <= 'z') || (p[1] >= '0' && p[1] <= '9'));
        char one[2] = {*p, 0};
        text(l, one);
        if (alone) {
            const rs_term *m = rs_trace_find(tr, one);
            if (!m || m->dim == 3)
                text(l, ARROW);
        }
        p++;
    }
}

/* The substituted template with each {term} as a rounded, remembered number;
 * "+ {b}" with b < 0 is written "− |b|", as one would on the board. */
/* The largest scalar of a record: what its coefficients are read against. */
static double scalar_scale(const rs_trace_object *tr)
{
    double m = 0;
    for (int i = 0; i < tr->nterms; i++)
        if (tr->terms[i].dim == 1)
            m = fmax(m, fabs((double)tr->terms[i].v[0]));
    return m;
}

static void substituted(rs_eq_text *t, rs_eq_line *l, const rs_trace_object *tr, int digits)
{
    const double scale = scalar_scale(tr);
    const char *p = tr->substituted ? tr->substituted : "";
    while (*p) {
        const char *close = *p == '{' ? strchr(p, '}') : NULL;
        if (!close) {
            /* Hold back "+ " to see whether a negative field follows. */
            if (p[0] == '+' && p[1] == ' ' && p[2] == '{') {
                const char *c2 = strchr(p + 2, '}');
                char nm[32];
                size_t len = c2 ? (size_t)(c2 - p - 3) : 0;
                const rs_term *m = NULL;
                if (c2 && len < sizeof nm) {
                    memcpy(nm, p + 3, len);
                    nm[len] = '\0';
                    m = rs_trace_find(tr, nm);
                }
                if (m && m->dim == 1 && rs_text_denoise((double)m->v[0], scale) < 0) {
                    text(l, "− ");
                    num_in(t, l, -(double)m->v[0], scale, digits, m->name);
                    p = c2 + 1;
                    continue;
                }
            }
            char one[2] = {*p, 0};
            text(l, one);
            p++;
            continue;
        }
        char nm[32];
        size_t len = (size_t)(close - p - 1);
        const rs_term *m = NULL;
        if (len < sizeof nm) {
            memcpy(nm, p + 1, len);
            nm[len] = '\0';
            m = rs_trace_find(tr, nm);
        }
        if (m && m->dim == 3)
            vec(t, l, v3(m->v[0], m->v[1], m->v[2]), digits, m->name);
        else if (m)
            num_in(t, l, (double)m->v[0], scale, digits, m->name);
        else
            text(l, "?");
        p = close + 1;
    }
}

static int is_input(const char *nm) { return !strcmp(nm, "P") || !strcmp(nm, "V"); }

/* The record's terms other than P and V (shown once for the pixel): vectors
 * one to a line in columns, scalars three to a line. */
static void terms(rs_eq_text *t, const rs_trace_object *tr, int k, int digits)
{
    rs_eq_line *row = NULL;
    int on_row = 0;
    const double scale = scalar_scale(tr);
    for (int i = 0; i < tr->nterms; i++) {
        const rs_term *m = &tr->terms[i];
        if (is_input(m->name))
            continue;
        if (m->dim == 3) {
            rs_eq_line *l = line(t, RS_EQ_BODY, k);
            if (!l)
                return;
            name(l, m->name, 3);
            text(l, " =");
            vec_cols(t, l, v3(m->v[0], m->v[1], m->v[2]), digits, m->name);
            row = NULL;
            continue;
        }
        if (!row || on_row == 3) {
            if (!(row = line(t, RS_EQ_BODY, k)))
                return;
            row->tabs = RS_EQ_TABS_SCALAR;
            on_row = 0;
        } else {
            text(row, "\t");
        }
        name(row, m->name, 1);
        text(row, " = ");
        num_in(t, row, (double)m->v[0], scale, digits, m->name);
        on_row++;
    }
}

/* One tested object: heading, equation, numbers, roots, outcome. compact:
 * heading and outcome only, and for a missed object both on one line. The
 * record is that of the ray at stack depth `depth` (0: the primary ray). */
static void object(rs_eq_text *t, const rs_stepper *st, int depth, int k, int winner, int digits,
                   int compact, rs_lang lang)
{
    const rs_trace_object *tr = rs_stepper_record(st, depth, k);
    const rs_view lv = {.lang = lang};
    const rs_view *v = &lv;
    char b[160];
    rs_eq_line *l = line(t, RS_EQ_HEAD, k);
    if (!l)
        return;
    l->winner = winner;
    snprintf(b, sizeof b, "%s %s %d  ", winner ? "★" : tr->hit ? "●" : "○", RS_TR(v, "object"), k);
    text(l, b);
    tag(l, "<b>");
    text(l, rs_tr_in(lang, tr->kind ? tr->kind : rs_kind_name(st->scene->objects[k].kind)));
    tag(l, "</b>");
    if (tr->hit) {
        text(l, RS_TR(v, "   hit at s = "));
        num(t, l, (double)tr->s, digits, "s");
    } else {
        text(l, RS_TR(v, "   missed"));
    }
    if (winner)
        text(l, RS_TR(v, "   ★ nearest"));
    if (!compact) {
        if ((l = line(t, RS_EQ_BODY, k)))
            equation(l, rs_tr_in(lang, tr->equation), tr);
        terms(t, tr, k, digits);
        if (tr->substituted && (l = line(t, RS_EQ_BODY, k)))
            substituted(t, l, tr, digits);
        if (tr->nroots > 0 && (l = line(t, RS_EQ_BODY, k))) {
            l->tabs = RS_EQ_TABS_SCALAR;
            for (int i = 0; i < tr->nroots; i++) {
                char nm[16];
                snprintf(nm, sizeof nm, "s%d", i + 1);
                if (i > 0)
                    text(l, "\t");
                if (i == tr->chosen)
                    tag(l, "<b>");
                name(l, nm, 1);
                text(l, " = ");
                num(t, l, (double)tr->roots[i], digits, "s");
                if (i == tr->chosen) {
                    tag(l, "</b>");
                    text(l, " ✔");
                }
            }
        }
    }
    if (compact && !tr->hit) {
        l->missed = 1;
        if (tr->why && *tr->why) {
            text(l, "  → ");
            text(l, rs_tr_in(lang, tr->why));
        }
        return;
    }
    if (tr->why && *tr->why && (l = line(t, RS_EQ_NOTE, k))) {
        l->winner = winner;
        l->missed = !tr->hit;
        text(l, "→ ");
        text(l, rs_tr_in(lang, tr->why));
    }
    if (!compact && tr->hit) {
        if ((l = line(t, RS_EQ_BODY, k))) {
            name(l, "X", 3);
            text(l, " =");
            vec_cols(t, l, tr->point, digits, "X");
        }
        if ((l = line(t, RS_EQ_BODY, k))) {
            name(l, "N", 3);
            text(l, " =");
            vec_cols(t, l, tr->normal, digits, "N");
        }
    }
}

/* ---- effects: the secondary ray being followed, the shading terms ---------------- */

/* A colour vector "(r, g, b)" in linear light. */
static void rgb(rs_eq_text *t, rs_eq_line *l, rs_color c, int digits, const char *nm)
{
    vec(t, l, v3(c.r, c.g, c.b), digits, nm);
}

/* The secondary ray f (at stack depth d): where it starts and goes, and its
 * tests so far, as the primary ray's are shown. */
static void secondary_ray(rs_eq_text *out, const rs_stepper *st, const rs_ray_frame *f, int d,
                          int digits, int compact, const rs_view *v)
{
    char b[160];
    rs_eq_line *l;
    if ((l = line(out, RS_EQ_HEAD, -1))) {
        tag(l, "<b>");
        if (f->kind == RS_RAY_SHADOW)
            snprintf(b, sizeof b, RS_TR(v, "Shadow ray towards light %d, depth %d"), f[-1].light, d);
        else if (f->kind == RS_RAY_REFLECTION)
            snprintf(b, sizeof b, RS_TR(v, "Reflected ray, depth %d"), d);
        else
            snprintf(b, sizeof b, RS_TR(v, "Refracted ray, depth %d"), d);
        text(l, b);
        tag(l, "</b>");
        snprintf(b, sizeof b, RS_TR(v, "    from object %d: P + s·V⃗"), f[-1].best);
        text(l, b);
    }
    if ((l = line(out, RS_EQ_BODY, -1))) {
        text(l, "P =");
        vec_cols(out, l, f->P, digits, "P");
    }
    if ((l = line(out, RS_EQ_BODY, -1))) {
        text(l, "V" ARROW " =");
        vec_cols(out, l, f->V, digits, "V");
    }
    if (f->kind == RS_RAY_SHADOW && (l = line(out, RS_EQ_NOTE, -1))) {
        text(l, RS_TR(v, "a blocker counts if 0 < s < "));
        num(out, l, (double)f->smax, digits, "s");
        text(l, RS_TR(v, ", the distance to the light"));
    }
    for (int k = 0; k < f->k && k < st->scene->nobjects; k++)
        object(out, st, d, k, 0, digits, compact || k != f->k - 1, v->lang);
}

/* How far the hit of ray f has got: lights in progress (0), the mirror ray
 * (1), the refracted ray (2), summed (3). */
static int stage_of(const rs_stepper *st, const rs_ray_frame *f)
{
    const rs_ray_frame *top = rs_stepper_ray(st);
    if (top != f) {
        const rs_ray_frame *child = f + 1;
        return child->kind == RS_RAY_SHADOW ? 0 : child->kind == RS_RAY_REFLECTION ? 1 : 2;
    }
    switch (st->phase) {
    case RS_PHASE_LIGHT: return 0;
    case RS_PHASE_REFLECT: return 1;
    case RS_PHASE_REFRACT: return 2;
    default: return 3;
    }
}

/* The shading of ray f's hit: each light's N·L (and half vector), whether its
 * shadow ray got through, the mirror direction, Snell's law or total
 * internal reflection, and the sum that is the ray's colour. */
static void shading(rs_eq_text *out, const rs_stepper *st, const rs_ray_frame *f, int digits,
                    const rs_view *v)
{
    const rs_scene *s = st->scene;
    const rs_effects *fx = &s->effects;
    const rs_material *m = f->hit.mat;
    const int stage = stage_of(st, f);
    char b[200];
    rs_eq_line *l;
    if ((l = line(out, RS_EQ_HEAD, f->best))) {
        tag(l, "<b>");
        snprintf(b, sizeof b, RS_TR(v, "Shading at X, object %d"), f->best);
        text(l, b);
        tag(l, "</b>");
        text(l, RS_TR(v, "    (linear light)"));
    }
    if ((l = line(out, RS_EQ_BODY, f->best))) {
        name(l, "N", 3);
        text(l, " =");
        vec_cols(out, l, f->sf.N, digits, "N");
    }
    if (rs_effects_lit(fx)) {
        if ((l = line(out, RS_EQ_BODY, f->best))) {
            text(l, RS_TR(v, "ambient·cor = "));
            num(out, l, (double)fx->ambient, digits, "ambient");
            text(l, " · ");
            rgb(out, l, st->fxc.albedo[f->best], digits, "cor");
        }
        const int done = stage > 0 ? s->nlights : f->light;
        for (int j = 0; j < s->nlights && j <= done && j < 64; j++) {
            rs_light_geom g;
            const int faces = rs_light_at(&g, &f->sf, &s->lights[j]);
            if (!(l = line(out, RS_EQ_BODY, f->best)))
                return;
            snprintf(b, sizeof b, RS_TR(v, "light %d: N·L = "), j);
            text(l, b);
            num(out, l, (double)g.NL, digits, "N·L");
            if (fx->on & RS_FX_PHONG) {
                text(l, ",  N·H = ");
                num(out, l, (double)g.NH, digits, "N·H");
            }
            if (j == done && stage == 0) {
                text(l, RS_TR(v, "   …"));
                break;
            }
            if (!faces)
                text(l, RS_TR(v, "   faces away: no light"));
            else if (!(f->lit >> j & 1))
                text(l, RS_TR(v, "   ✕ in shadow"));
            else {
                const rs_color term = fx->on & RS_FX_PHONG
                                          ? rs_phong_term(&g, m, st->fxc.albedo[f->best], st->fxc.light[j])
                                          : rs_lambert_term(&g, m, st->fxc.albedo[f->best], st->fxc.light[j]);
                text(l, fx->on & RS_FX_SHADOWS ? RS_TR(v, "   ✔ lit: + ") : "   + ");
                rgb(out, l, term, digits, "term");
            }
        }
    }
    if (stage >= 1 && (fx->on & RS_FX_REFLECTION) && m->reflect > 0 && f->dr < fx->reflection_depth &&
        (l = line(out, RS_EQ_BODY, f->best))) {
        const vec3 R = rs_reflect(f->sf.D, f->sf.N);
        text(l, "R" ARROW " = V" ARROW " − 2(V" ARROW "·N" ARROW ")N" ARROW ",  V" ARROW "·N" ARROW " = ");
        num(out, l, (double)v3_dot(f->sf.D, f->sf.N), digits, "V·N");
        text(l, ",  R" ARROW " = ");
        vec(out, l, R, digits, "R");
    }
    if (stage >= 2 && (fx->on & RS_FX_REFRACTION) && m->transmit > 0 && f->dt < fx->refraction_depth &&
        (l = line(out, RS_EQ_BODY, f->best))) {
        vec3 T;
        rs_media mi;
        real n1, n2;
        int tir;
        rs_transmit(&f->sf, m->ior, &f->media, &T, &mi, &n1, &n2, &tir);
        const real c1 = -v3_dot(f->sf.D, f->sf.N), s1 = r_sqrt(r_fabs(1 - c1 * c1));
        text(l, "n₁ sin θ₁ = n₂ sin θ₂:  ");
        num(out, l, (double)n1, digits, "n1");
        text(l, " · ");
        num(out, l, (double)s1, digits, "sin θ1");
        text(l, " = ");
        num(out, l, (double)n2, digits, "n2");
        text(l, " · sin θ₂");
        if ((l = line(out, tir ? RS_EQ_NOTE : RS_EQ_BODY, f->best))) {
            if (tir) {
                text(l, RS_TR(v, "total internal reflection: sin θ₂ = "));
                num(out, l, (double)(n1 / n2 * s1), digits, "sin θ2");
                text(l, RS_TR(v, " > 1, T⃗ is the mirror direction"));
            } else {
                text(l, "sin θ₂ = ");
                num(out, l, (double)(n1 / n2 * s1), digits, "sin θ2");
                text(l, ",  T" ARROW " = ");
                vec(out, l, T, digits, "T");
            }
        }
    }
    if (stage == 3 && (l = line(out, RS_EQ_WINNER, f->best))) {
        l->winner = 1;
        text(l, RS_TR(v, "colour = ambient + lights"));
        if ((fx->on & RS_FX_REFLECTION) && m->reflect > 0)
            text(l, " + reflect·R");
        if ((fx->on & RS_FX_REFRACTION) && m->transmit > 0)
            text(l, " + transmit·T");
        text(l, " = ");
        rgb(out, l, f->c, digits, "colour");
    }
}

/* With effects: the ray the stepper follows now, if not the primary one, and
 * the shading of the hit it is working on. Returns 1 if it replaced the
 * primary ray's display. */
static int effects_part(rs_eq_text *out, const rs_stepper *st, int digits, int compact,
                        const rs_view *v)
{
    const rs_ray_frame *top = rs_stepper_ray(st);
    if (!top || !st->linear)
        return 0;
    const int d = st->nrays - 1;
    const int testing = st->phase == RS_PHASE_TEST || st->phase == RS_PHASE_CHOOSE;
    if (d > 0 && (testing || top->kind == RS_RAY_SHADOW)) {
        secondary_ray(out, st, top, d, digits, compact, v);
        if (top->kind == RS_RAY_SHADOW)
            shading(out, st, top - 1, digits, v);
        return 1;
    }
    if (d > 0) {
        secondary_ray(out, st, top, d, digits, 1, v);
        shading(out, st, top, digits, v);
        return 1;
    }
    /* at a pixel boundary the finished pixel's shading stays on show */
    if (!testing && top->best >= 0 && (st->phase != RS_PHASE_BUILD_V || st->written))
        shading(out, st, top, digits, v);
    return 0;
}

static void build(const rs_stepper *st, rs_lang lang, int digits, int compact, rs_eq_text *out)
{
    memset(out, 0, sizeof *out);
    out->lang = lang;
    const rs_view lv = {.lang = lang};
    const rs_view *v = &lv;
    rs_eq_line *l;
    rs_progress p = rs_progress_of(st);
    if (!st || p.x < 0) {
        if ((l = line(out, RS_EQ_NOTE, -1)))
            text(l, RS_TR(v, "Step (F11) to build the first ray V."));
        return;
    }
    char b[160];
    if (st->fx && st->phase != RS_PHASE_BUILD_V && st->nrays > 1 && effects_part(out, st, digits, compact, v))
        return;
    if ((l = line(out, RS_EQ_HEAD, -1))) {
        snprintf(b, sizeof b, "Pixel (x, y) = (%d, %d)", p.x, p.y);
        tag(l, "<b>");
        text(l, b);
        tag(l, "</b>");
        text(l, RS_TR(v, "    the line P + s·V⃗, P = Po"));
    }
    /* V of this pixel: the stepper's V until the loop moves on to the next pixel. */
    vec3 V = st->V, P = st->cam.d.Po;
    if ((l = line(out, RS_EQ_BODY, -1))) {
        text(l, "V" ARROW " =");
        vec_cols(out, l, V, digits, "V");
    }
    if ((l = line(out, RS_EQ_BODY, -1))) {
        text(l, "Po =");
        vec_cols(out, l, P, digits, "Po");
    }
    static const char *const axis[3] = {"X", "Y", "Z"};
    const double pv[3] = {(double)P.x, (double)P.y, (double)P.z};
    const double vv[3] = {(double)V.x, (double)V.y, (double)V.z};
    static const char *const vname[3] = {"Xv", "Yv", "Zv"};
    for (int i = 0; i < 3; i++) {
        if (!(l = line(out, RS_EQ_BODY, -1)))
            break;
        l->tabs = RS_EQ_TABS_LINE;
        snprintf(b, sizeof b, "%s = %s", axis[i], axis[i]);
        text(l, b);
        tag(l, "<sub>");
        text(l, "p");
        tag(l, "</sub>");
        text(l, " + s·");
        text(l, axis[i]);
        tag(l, "<sub>");
        text(l, "v");
        tag(l, "</sub>");
        text(l, " =\t");
        num(out, l, pv[i], digits, axis[i]);
        text(l, vv[i] < 0 ? "\t+ s·(" : "\t+ s·");
        num(out, l, vv[i], digits, vname[i]);
        if (vv[i] < 0)
            text(l, ")");
    }
    const int n = st->scene->nobjects;
    int focus = p.chosen ? st->winner : p.tested - 1;
    for (int k = 0; k < p.tested && k < n; k++)
        object(out, st, 0, k, p.chosen && k == st->winner, digits,
               k != focus && (compact >= 2 || (compact == 1 && !st->trace[k].hit)), lang);
    if (p.tested < n && (l = line(out, RS_EQ_NOTE, -1))) {
        if (p.tested == n - 1)
            snprintf(b, sizeof b, RS_TR(v, "object %d: not tested yet"), p.tested);
        else
            snprintf(b, sizeof b, RS_TR(v, "objects %d to %d: not tested yet"),
                     p.tested, n - 1);
        text(l, b);
    }
    if (!p.chosen)
        return;
    if (st->winner >= 0) {
        const rs_trace_object *w = &st->trace[st->winner];
        if ((l = line(out, RS_EQ_WINNER, st->winner))) {
            l->winner = 1;
            snprintf(b, sizeof b, RS_TR(v, "★ object %d (%s) is nearest, at s = "),
                     st->winner, RS_TR(v, rs_kind_name(st->scene->objects[st->winner].kind)));
            text(l, b);
            num(out, l, (double)w->s, digits, "s");
            snprintf(b, sizeof b, ":  cor = #%06X", (unsigned)(st->color & 0xffffff));
            text(l, b);
        }
    } else if ((l = line(out, RS_EQ_MISS, -1))) {
        snprintf(b, sizeof b, RS_TR(v, "✘ no object hit: background, cor = #%06X"),
                 (unsigned)(st->color & 0xffffff));
        text(l, b);
    }
    if (st->fx)
        effects_part(out, st, digits, compact, v);
}

void rs_equations_build(const rs_stepper *st, rs_lang lang, int digits, rs_eq_text *out)
{
    build(st, lang, digits, 0, out);
}

/* ---- drawing ----------------------------------------------------------------------- */

/* Tab stops of a line kind, in units of the text size. */
static void set_tabs(PangoLayout *lay, rs_eq_tabs kind, double px)
{
    static const struct { int n; PangoTabAlign a[4]; double at[4]; } tabs[] = {
        [RS_EQ_TABS_NONE] = {0, {PANGO_TAB_LEFT}, {0}},
        [RS_EQ_TABS_VECTOR] = {4, {PANGO_TAB_LEFT, PANGO_TAB_RIGHT, PANGO_TAB_RIGHT, PANGO_TAB_RIGHT}, {3.0, 8.6, 14.2, 19.8}},
        [RS_EQ_TABS_SCALAR] = {2, {PANGO_TAB_LEFT, PANGO_TAB_LEFT}, {8.0, 16.0}},
        [RS_EQ_TABS_LINE] = {2, {PANGO_TAB_RIGHT, PANGO_TAB_LEFT}, {9.6, 9.8}},
    };
    if (kind == RS_EQ_TABS_NONE) {
        pango_layout_set_tabs(lay, NULL);
        return;
    }
    PangoTabArray *arr = pango_tab_array_new(tabs[kind].n, FALSE);
    for (int i = 0; i < tabs[kind].n; i++)
        pango_tab_array_set_tab(arr, i, tabs[kind].a[i], (int)(tabs[kind].at[i] * px * PANGO_SCALE));
    pango_layout_set_tabs(lay, arr);
    pango_tab_array_free(arr);
}

/* How a line is set: its colour and its indent under its heading. */
static uint32_t line_colour(const rs_eq_line *l, const rs_theme *t)
{
    return l->kind == RS_EQ_NOTE ? (l->missed ? t->role[RS_ROLE_MISS].rgb : t->muted)
         : l->kind == RS_EQ_WINNER ? t->role[RS_ROLE_WINNER].rgb
         : l->kind == RS_EQ_MISS ? t->role[RS_ROLE_MISS].rgb
         : l->kind == RS_EQ_HEAD && l->missed ? t->role[RS_ROLE_MISS].rgb
         : l->kind == RS_EQ_HEAD && l->object >= 0 ? t->title : t->fg;
}

static double line_indent(const rs_eq_line *l, double px)
{
    const int body = l->kind != RS_EQ_HEAD && l->kind != RS_EQ_WINNER && l->kind != RS_EQ_MISS;
    return body && (l->object >= 0 || l->tabs == RS_EQ_TABS_LINE) ? px * 1.3 : 0;
}

/* The layout of line l wrapped at width w (units), at text size px. */
static PangoLayout *line_layout(cairo_t *cr, const rs_eq_line *l, double px, double w)
{
    PangoLayout *lay = rs_text_layout(cr, RS_FONT_SANS, px, l->markup, 1);
    if (!lay)
        return NULL;
    set_tabs(lay, l->tabs, px);
    pango_layout_set_width(lay, (int)(fmax(w, px * 4) * PANGO_SCALE));
    pango_layout_set_wrap(lay, PANGO_WRAP_WORD_CHAR);
    pango_layout_set_indent(lay, -(int)(px * 1.5 * PANGO_SCALE)); /* continuations hang under the start */
    return lay;
}

/* The space line i takes: its wrapped height and the gap above it. */
typedef struct eq_box {
    double gap, h;
} eq_box;

/* Lays out the lines of eq at size px in width w, into box[]; returns the
 * height of lines 0..n−1 with their gaps. */
static double measure(cairo_t *cr, const rs_eq_text *eq, int n, double px, double w, eq_box *box)
{
    double sum = 0;
    for (int i = 0; i < n; i++) {
        const rs_eq_line *l = &eq->lines[i];
        double lw, h;
        rs_text_extent(line_layout(cr, l, px, w - line_indent(l, px)), &lw, &h);
        box[i].gap = l->kind == RS_EQ_HEAD && i > 0 ? px * 0.42 : 0;
        box[i].h = fmax(h, px * 1.42);
        sum += box[i].gap + box[i].h;
    }
    return sum;
}

/* The first line shown when lines 0..n−1 (heights box) do not all fit in
 * height room: the user's scroll, counted in lines from the place where the
 * line being worked on (`focus`) ends at the bottom, within the lines. *more
 * gets the room one "more" line takes at each end. */
static int first_shown(const eq_box *box, int n, int focus, double room, double more, double scroll)
{
    /* the lowest first line that still shows line `focus` whole */
    int auto_first = 0;
    double h = 0;
    for (int i = focus; i >= 0; i--) {
        h += box[i].h + (i < focus ? box[i + 1].gap : 0);
        if (h > room - 2 * more) {
            auto_first = i + 1;
            break;
        }
    }
    /* the last first line worth scrolling to: the end of the lines shows */
    int max_first = 0;
    h = 0;
    for (int i = n - 1; i >= 0; i--) {
        h += box[i].h + (i < n - 1 ? box[i + 1].gap : 0);
        if (h > room - more) {
            max_first = i + 1;
            break;
        }
    }
    int first = auto_first + (int)lround(scroll);
    if (first > max_first)
        first = max_first;
    return first < 0 ? 0 : first;
}

/* One line of the panel at (x, y), wrapped in width w: its band if it is
 * the winner's heading, its text, and the value under the pointer. */
static void show_line(cairo_t *cr, const rs_eq_text *eq, int i, rs_rect in, double y, double h,
                      double px, const rs_view *v, const rs_eq_value **tip)
{
    const rs_theme *t = rs_theme_get(v->theme);
    const rs_eq_line *l = &eq->lines[i];
    if (l->winner && l->kind == RS_EQ_HEAD) {
        rs_theme_rgb(cr, t->hl_bg);
        cairo_rectangle(cr, in.x, y, in.w, h);
        cairo_fill(cr);
        rs_theme_rgb(cr, t->role[RS_ROLE_WINNER].rgb);
        cairo_rectangle(cr, in.x, y, px * 0.25, h);
        cairo_fill(cr);
    }
    const double lx = in.x + px * 0.4 + line_indent(l, px);
    PangoLayout *lay = line_layout(cr, l, px, in.x + in.w - px * 0.3 - lx);
    if (!lay)
        return;
    rs_theme_rgb(cr, line_colour(l, t));
    cairo_move_to(cr, lx, y);
    rs_text_show(cr, lay);
    if (v->hover && !*tip && v->mouse_y >= y && v->mouse_y < y + h && v->mouse_x >= lx) {
        int index, trailing;
        if (pango_layout_xy_to_index(lay, (int)((v->mouse_x - lx) * PANGO_SCALE),
                                     (int)((v->mouse_y - y) * PANGO_SCALE), &index, &trailing))
            for (int j = 0; j < eq->nvalues && !*tip; j++)
                if (eq->values[j].line == i && index >= eq->values[j].start && index < eq->values[j].end)
                    *tip = &eq->values[j];
    }
}

/* A muted "more lines" note, in one line's height. */
static void more_note(cairo_t *cr, rs_rect in, double y, double px, const rs_view *v, int up, int count)
{
    char b[160], esc[200];
    snprintf(b, sizeof b, up ? RS_TR(v, "▲ %d more lines (wheel, Ctrl+PgUp)")
                             : RS_TR(v, "▼ %d more lines (wheel, Ctrl+PgDn)"),
             count);
    rs_text_escape(b, esc, sizeof esc);
    PangoLayout *lay = rs_text_layout(cr, RS_FONT_SANS, px * 0.85, esc, 1);
    if (!lay)
        return;
    pango_layout_set_width(lay, (int)(fmax(in.w - px * 0.8, px * 4) * PANGO_SCALE));
    pango_layout_set_ellipsize(lay, PANGO_ELLIPSIZE_NONE);
    rs_theme_rgb(cr, rs_theme_get(v->theme)->muted);
    cairo_move_to(cr, in.x + px * 0.4, y);
    rs_text_show(cr, lay);
}

/*
 * The panel: the lines in a scrolling area, and the outcome (which object
 * gives the colour, or that the ray hit nothing) pinned in its box at the
 * bottom, so the result never scrolls away. Missed objects other than the
 * one just tested take one line each unless v->eq_expand; if the lines still
 * do not fit, objects hit but not the nearest shrink to their heading too,
 * then the area scrolls by whole lines (v->eq_scroll), following the object
 * being worked on. Lines wrap at the panel's width: none is ever cut.
 */
void rs_draw_equations(cairo_t *cr, rs_rect r, const rs_view *v)
{
    const rs_theme *t = rs_theme_get(v->theme);
    rs_rect in = rs_panel_frame(cr, r, v, RS_TR(v, "The ray and the objects"));
    const double cmp_h = rs_compare_height(r, v); /* C: two precisions side by side, on top */
    rs_draw_compare(cr, r, in, v);
    in.y += cmp_h;
    in.h -= cmp_h;
    static rs_eq_text eq; /* large; drawing is single-threaded per process */
    eq_box box[RS_EQ_MAX_LINES];
    const double px = rs_text_em(r, v) * 0.82, lh = px * 1.42;
    const double w = in.w - px * 0.7;
    /* the outcome is the last line, when there is one */
    int level = v->eq_expand ? 0 : 1, n, pinned;
    double need, pin_h = 0;
    for (;; level++) {
        build(v->st, v->lang, 4, level, &eq);
        pinned = eq.n > 0 && (eq.lines[eq.n - 1].kind == RS_EQ_WINNER || eq.lines[eq.n - 1].kind == RS_EQ_MISS);
        n = eq.n - pinned;
        need = measure(cr, &eq, n, px, w, box);
        if (pinned) {
            double lw, h;
            rs_text_extent(line_layout(cr, &eq.lines[eq.n - 1], px, w), &lw, &h);
            pin_h = fmax(h, lh) + px * 0.6;
        }
        if (need + pin_h + px * 0.6 <= in.h || level >= 2 || v->eq_expand)
            break;
    }
    const double room = in.h - px * 0.2 - (pinned ? pin_h + px * 0.4 : 0);
    /* the object being worked on: the winner once chosen, else the last tested */
    const rs_progress pr = rs_progress_of(v->st);
    const int fo = pr.chosen && v->st ? v->st->winner : pr.tested - 1;
    int focus = n - 1;
    for (int i = 0, seen = 0; i < n && fo >= 0; i++)
        if (eq.lines[i].object == fo)
            focus = i, seen = 1;
        else if (seen)
            break;
    const int first = need <= room ? 0 : first_shown(box, n, focus, room, lh, v->eq_scroll);

    cairo_save(cr);
    cairo_rectangle(cr, in.x, in.y, in.w, in.h);
    cairo_clip(cr);
    const rs_eq_value *tip = NULL;
    double y = in.y + px * 0.2;
    const double bottom = in.y + px * 0.2 + room;
    if (first > 0) {
        more_note(cr, in, y, px, v, 1, first);
        y += lh;
    }
    int i = first;
    for (; i < n; i++) {
        const double gap = i > first ? box[i].gap : 0;
        /* keep a line for the "more" note unless this is the last line */
        const double reserve = i < n - 1 ? lh : 0;
        if (y + gap + box[i].h > bottom - reserve + 0.01 && !(i == n - 1 && y + gap + box[i].h <= bottom + 0.01))
            break;
        y += gap;
        show_line(cr, &eq, i, in, y, box[i].h, px, v, &tip);
        y += box[i].h;
    }
    if (i < n)
        more_note(cr, in, y, px, v, 0, n - i);
    if (pinned) {
        /* the outcome, boxed in its colour and line style, at the bottom */
        const rs_eq_line *l = &eq.lines[eq.n - 1];
        const double by = in.y + in.h - pin_h - px * 0.1;
        rs_theme_rgb(cr, t->panel);
        cairo_rectangle(cr, in.x, by - px * 0.2, in.w, pin_h + px * 0.3);
        cairo_fill(cr);
        rs_theme_stroke_style(cr, t, l->kind == RS_EQ_WINNER ? RS_ROLE_WINNER : RS_ROLE_MISS, 1);
        cairo_rectangle(cr, in.x + px * 0.15, by, in.w - px * 0.3, pin_h);
        cairo_stroke(cr);
        show_line(cr, &eq, eq.n - 1, (rs_rect){in.x, by + px * 0.3, in.w, pin_h}, by + px * 0.3,
                  pin_h - px * 0.6, px, v, &tip);
    }
    cairo_restore(cr);
    if (tip) {
        char m[128], esc[200], full[40];
        snprintf(full, sizeof full, "%.17g", tip->v);
        rs_lang_localize_number(v->lang, full, sizeof full);
        snprintf(m, sizeof m, "%s = %s", tip->name ? tip->name : "", full);
        rs_text_escape(m, esc, sizeof esc);
        rs_draw_tooltip(cr, r, v->mouse_x, v->mouse_y, px, v, esc);
    }
}
