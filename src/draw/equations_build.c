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
void rs_eq_build(const rs_stepper *st, rs_lang lang, int digits, int compact, rs_eq_text *out)
{
    memset(out, 0, sizeof *out);
    out->lang = lang;
    const rs_view lv = {.lang = lang};
    const rs_view *v = &lv;
    rs_eq_line *l;
    rs_progress p = rs_progress_of(st);
    if (!st || p.x < 0) {
        if ((l = rs_eq_add_line(out, RS_EQ_NOTE, -1)))
            rs_eq_plain(l, RS_TR(v, "Step (F11) to build the first ray V."));
        return;
    }
    char b[160];
    if (st->fx && st->phase != RS_PHASE_BUILD_V && st->nrays > 1 && rs_eq_effects(out, st, digits, compact, v))
        return;
    if ((l = rs_eq_add_line(out, RS_EQ_HEAD, -1))) {
        snprintf(b, sizeof b, "Pixel (x, y) = (%d, %d)", p.x, p.y);
        rs_eq_tag(l, "<b>");
        rs_eq_plain(l, b);
        rs_eq_tag(l, "</b>");
        rs_eq_plain(l, RS_TR(v, "    the line P + s·V⃗, P = Po"));
    }
    /* V of this pixel: the stepper's V until the loop moves on to the next pixel. */
    vec3 V = st->V, P = st->cam.d.Po;
    if ((l = rs_eq_add_line(out, RS_EQ_BODY, -1))) {
        rs_eq_plain(l, "V" ARROW " =");
        rs_eq_vec_cols(out, l, V, digits, "V");
    }
    if ((l = rs_eq_add_line(out, RS_EQ_BODY, -1))) {
        rs_eq_plain(l, "Po =");
        rs_eq_vec_cols(out, l, P, digits, "Po");
    }
    static const char *const axis[3] = {"X", "Y", "Z"};
    const double pv[3] = {(double)P.x, (double)P.y, (double)P.z};
    const double vv[3] = {(double)V.x, (double)V.y, (double)V.z};
    static const char *const vname[3] = {"Xv", "Yv", "Zv"};
    for (int i = 0; i < 3; i++) {
        if (!(l = rs_eq_add_line(out, RS_EQ_BODY, -1)))
            break;
        l->tabs = RS_EQ_TABS_LINE;
        snprintf(b, sizeof b, "%s = %s", axis[i], axis[i]);
        rs_eq_plain(l, b);
        rs_eq_tag(l, "<sub>");
        rs_eq_plain(l, "p");
        rs_eq_tag(l, "</sub>");
        rs_eq_plain(l, " + s·");
        rs_eq_plain(l, axis[i]);
        rs_eq_tag(l, "<sub>");
        rs_eq_plain(l, "v");
        rs_eq_tag(l, "</sub>");
        rs_eq_plain(l, " =\t");
        rs_eq_num(out, l, pv[i], digits, axis[i]);
        rs_eq_plain(l, vv[i] < 0 ? "\t+ s·(" : "\t+ s·");
        rs_eq_num(out, l, vv[i], digits, vname[i]);
        if (vv[i] < 0)
            rs_eq_plain(l, ")");
    }
    const int n = st->scene->nobjects;
    int focus = p.chosen ? st->winner : p.tested - 1;
    for (int k = 0; k < p.tested && k < n; k++)
        rs_eq_object(out, st, 0, k, p.chosen && k == st->winner, digits,
                     k != focus && (compact >= 2 || (compact == 1 && !st->trace[k].hit)), lang);
    if (p.tested < n && (l = rs_eq_add_line(out, RS_EQ_NOTE, -1))) {
        if (p.tested == n - 1)
            snprintf(b, sizeof b, RS_TR(v, "object %d: not tested yet"), p.tested);
        else
            snprintf(b, sizeof b, RS_TR(v, "objects %d to %d: not tested yet"),
                     p.tested, n - 1);
        rs_eq_plain(l, b);
    }
    if (!p.chosen)
        return;
    if (st->winner >= 0) {
        const rs_trace_object *w = &st->trace[st->winner];
        if ((l = rs_eq_add_line(out, RS_EQ_WINNER, st->winner))) {
            l->winner = 1;
            snprintf(b, sizeof b, RS_TR(v, "★ object %d (%s) is nearest, at s = "),
                     st->winner, RS_TR(v, rs_kind_name(st->scene->objects[st->winner].kind)));
            rs_eq_plain(l, b);
            rs_eq_num(out, l, (double)w->s, digits, "s");
            snprintf(b, sizeof b, ":  cor = #%06X", (unsigned)(st->color & 0xffffff));
            rs_eq_plain(l, b);
        }
    } else if ((l = rs_eq_add_line(out, RS_EQ_MISS, -1))) {
        snprintf(b, sizeof b, RS_TR(v, "✘ no object hit: background, cor = #%06X"),
                 (unsigned)(st->color & 0xffffff));
        rs_eq_plain(l, b);
    }
    if (st->fx)
        rs_eq_effects(out, st, digits, compact, v);
}

void rs_equations_build(const rs_stepper *st, rs_lang lang, int digits, rs_eq_text *out)
{
    rs_eq_build(st, lang, digits, 0, out);
}
