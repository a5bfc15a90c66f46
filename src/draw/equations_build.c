/*
 * equations_build.c — draw: the text of the equations panel for the pixel
 * the loop is on: the ray V⃗ and the lecture's parametric line X = Xp + s·Xv
 * with numbers, each object tested so far, the objects not tested yet, and
 * last which object gives the pixel its colour, or that the ray hit nothing.
 *
 * The text is built before it is drawn (rs_equations_build) so it can be
 * checked without drawing; with effects, the ray being followed and the
 * shading replace or follow the primary ray's lines (equations_effects.c).
 */
#include <stdio.h>
#include <string.h>

#include "draw/equations_internal.h"

/* The pixel's lines, objects shown as `compact` says (equations_internal.h);
 * once the stepper follows a secondary ray, its lines stand instead. */
void rs_eq_build(const rs_snap *s, rs_lang lang, int digits, int compact, const rs_conceal *conceal,
                 rs_eq_text *out)
{
    memset(out, 0, sizeof *out);
    out->lang = lang;
    out->conceal = conceal;
    const rs_view lv = {.lang = lang};
    const rs_view *v = &lv;
    rs_eq_line *l;
    rs_progress p = rs_progress_of(s);
    if (s && s->scene && s->pos == 0) { /* before the scan: the camera, as it is built */
        rs_eq_camera(out, s, digits, v);
        return;
    }
    if (!s || !s->scene || p.x < 0) {
        if ((l = rs_eq_add_line(out, RS_EQ_NOTE, -1)))
            rs_eq_plain(l, RS_TR(v, "No ray yet: the first step builds V, the ray of pixel (0, 0)."));
        return;
    }
    char b[160];
    if (s->fx && s->phase != RS_PHASE_BUILD_V && s->nrays > 1 && rs_eq_effects(out, s, digits, compact, v))
        return;
    if ((l = rs_eq_add_line(out, RS_EQ_HEAD, -1))) {
        snprintf(b, sizeof b, "Pixel (x, y) = (%d, %d)", p.x, p.y);
        rs_eq_tag(l, "<b>");
        rs_eq_plain(l, b);
        rs_eq_tag(l, "</b>");
        rs_eq_plain(l, RS_TR(v, "    the line P + s·V⃗, P = Po"));
    }
    /* V of this pixel: the stepper's V until the loop moves on to the next pixel. */
    dvec3 V = s->V, P = s->scene->cam.Po;
    if ((l = rs_eq_add_line(out, RS_EQ_BODY, -1))) {
        rs_eq_plain(l, "V" ARROW " =");
        rs_eq_vec_cols(out, l, V, digits, "V");
    }
    if ((l = rs_eq_add_line(out, RS_EQ_BODY, -1))) {
        rs_eq_plain(l, "Po =");
        rs_eq_vec_cols(out, l, P, digits, "Po");
    }
    static const char *const axis[3] = {"X", "Y", "Z"};
    const double pv[3] = {P.x, P.y, P.z};
    const double vv[3] = {V.x, V.y, V.z};
    static const char *const vname[3] = {"Xv", "Yv", "Zv"};
    for (int i = 0; i < 3; i++) {
        if (!(l = rs_eq_add_line(out, RS_EQ_BODY, -1)))
            break;
        l->tabs = RS_EQ_TABS_LINE;
        snprintf(b, sizeof b, "%s = %s", axis[i], axis[i]);
        rs_eq_plain(l, b);
        rs_eq_tag(l, RS_SUB);
        rs_eq_plain(l, "p");
        rs_eq_tag(l, RS_SUB_END);
        rs_eq_plain(l, " + s·");
        rs_eq_plain(l, axis[i]);
        rs_eq_tag(l, RS_SUB);
        rs_eq_plain(l, "v");
        rs_eq_tag(l, RS_SUB_END);
        rs_eq_plain(l, " =\t");
        rs_eq_num(out, l, pv[i], digits, axis[i]);
        rs_eq_plain(l, vv[i] < 0 ? "\t+ s·(" : "\t+ s·");
        rs_eq_num(out, l, vv[i], digits, vname[i]);
        if (vv[i] < 0)
            rs_eq_plain(l, ")");
    }
    const int n = s->scene->nobjects;
    int focus = p.chosen ? s->winner : p.tested - 1;
    for (int k = 0; k < p.tested && k < n; k++)
        rs_eq_object(out, s, 0, k, p.chosen && k == s->winner, digits,
                     k != focus && (compact >= 2 || (compact == 1 && !rs_snap_record_at(s, 0, k)->hit)), lang);
    if (p.tested < n && (l = rs_eq_add_line(out, RS_EQ_NOTE, -1))) {
        if (p.tested == n - 1)
            snprintf(b, sizeof b, RS_TR(v, "object %d: not tested yet"), p.tested);
        else
            snprintf(b, sizeof b, RS_TR(v, "objects %d to %d: not tested yet"),
                     p.tested, n - 1);
        rs_eq_plain(l, b);
    }
    if (!p.chosen && s->best >= 0 && (l = rs_eq_add_line(out, RS_EQ_NOTE, -1))) {
        /* the figure marks it X? until the tests are over */
        snprintf(b, sizeof b, RS_TR(v, "X? in the figure: the nearest hit so far, object %d; X once the nearest is chosen"),
                 s->best);
        rs_eq_plain(l, b);
    }
    if (!p.chosen)
        return;
    if (s->winner >= 0) {
        const rs_snap_record *w = rs_snap_record_at(s, 0, s->winner);
        if ((l = rs_eq_add_line(out, RS_EQ_WINNER, s->winner))) {
            l->winner = 1;
            snprintf(b, sizeof b, RS_TR(v, "★ object %d (%s) is nearest, at s = "),
                     s->winner, RS_TR(v, s->scene->objects[s->winner].name));
            rs_eq_plain(l, b);
            rs_eq_num(out, l, w->s, digits, "s");
            /* under effects cor is known once the shading is over: before,
             * the snapshot's colour is not this pixel's */
            if (!s->fx || s->written || s->phase == RS_PHASE_WRITE) {
                snprintf(b, sizeof b, ":  cor = #%06X", (unsigned)(s->color & 0xffffff));
                rs_eq_plain(l, b);
            }
        }
    } else if ((l = rs_eq_add_line(out, RS_EQ_MISS, -1))) {
        snprintf(b, sizeof b, RS_TR(v, "✘ no object hit: background, cor = #%06X"),
                 (unsigned)(s->color & 0xffffff));
        rs_eq_plain(l, b);
    }
    if (s->fx)
        rs_eq_effects(out, s, digits, compact, v);
}

void rs_equations_build(const rs_snap *s, rs_lang lang, int digits, rs_eq_text *out)
{
    rs_eq_build(s, lang, digits, 0, NULL, out);
}
