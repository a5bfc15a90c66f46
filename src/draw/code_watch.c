/*
 * code_watch.c — draw: the code panel's watch lines under the listing: x and
 * y, the lecture's vectors V, VV0, DXTF and DYTF with their names, and the
 * next sub-step in words.
 */
#include <math.h>
#include <stdio.h>

#include "draw/code_internal.h"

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

int rs_code_watch(const rs_view *v, const rs_theme *t, code_item *it)
{
    const rs_stepper *st = v->st;
    const rs_code_vars cv = rs_code_state(st);
    int n = 0;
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
    return n + 1;
}
