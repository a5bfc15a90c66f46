/*
 * answer.c — app: a student's answer to a lesson's prediction (answer.h):
 * the choices or the number field, drawn as a band above the narration, and
 * the verdict against the prediction's answer key (lesson/predict.c).
 */
#include "app/answer.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "base/i18n.h"
#include "draw/layout.h"
#include "draw/layout_report.h"
#include "draw/text.h"

void rs_answer_reset(rs_answer *a)
{
    a->typed[0] = '\0';
    a->picked = -1;
    a->verdict = 0;
    a->nbox = 0;
}

void rs_answer_pick(rs_answer *a, const rs_lesson_ask *q, int i)
{
    if (!a->on || !q->open || i < 0 || i >= q->nchoices)
        return;
    a->picked = i;
    a->verdict = i == q->right ? 1 : -1;
}

void rs_answer_type(rs_answer *a, const char *text)
{
    for (const char *c = text; *c; c++) {
        size_t n = strlen(a->typed);
        const int ok = (*c >= '0' && *c <= '9') || ((*c == '.' || *c == ',') && !strpbrk(a->typed, ".,")) ||
                       (*c == '-' && n == 0);
        if (ok && n + 1 < sizeof a->typed) {
            a->typed[n] = *c;
            a->typed[n + 1] = '\0';
            a->verdict = 0;
        }
    }
}

void rs_answer_erase(rs_answer *a)
{
    size_t n = strlen(a->typed);
    if (n)
        a->typed[n - 1] = '\0';
    a->verdict = 0;
}

void rs_answer_submit(rs_answer *a, const rs_lesson_ask *q)
{
    if (!a->on || !q->open || !q->typed)
        return;
    const int r = rs_lesson_typed_right(q, a->typed);
    a->verdict = r < 0 ? -2 : r ? 1 : -1;
}

int rs_answer_hit(const rs_answer *a, double x, double y)
{
    for (int i = 0; i < a->nbox; i++) {
        const rs_rect *b = &a->box[i];
        if (x >= b->x && x < b->x + b->w && y >= b->y && y < b->y + b->h)
            return i;
    }
    return -1;
}

/* Draws text at (x, y) in a box of its size plus a margin; returns the box. */
static rs_rect button(cairo_t *cr, const rs_theme *t, double px, double x, double y, const char *markup,
                      int lit)
{
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, markup, 1);
    double w = 0, h = px;
    rs_text_extent(l, &w, &h);
    const rs_rect b = {x, y, w + px * 1.2, px * 1.7};
    rs_theme_rgb(cr, lit ? t->hl_bg : t->panel);
    cairo_rectangle(cr, b.x, b.y, b.w, b.h);
    cairo_fill_preserve(cr);
    rs_theme_rgb(cr, t->border);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    rs_text(cr, RS_FONT_SANS, px, x + px * 0.6, y + px * 0.3, 0, t->fg, markup);
    return b;
}

void rs_answer_draw(cairo_t *cr, double w, double h, const rs_view *v, rs_answer *a, const rs_lesson_ask *q)
{
    a->nbox = 0;
    if (!a->on || !q->open)
        return;
    const rs_theme *t = rs_theme_get(v->theme);
    const double px = fmax(13, h / 32) * (v->font_scale > 0 ? fmin(v->font_scale, 1.5) : 1);
    /* over the panels' foot, above the status bar, which stays readable */
    const rs_rect bar = rs_layout_view_panel(v, w, h - rs_narration_height(cr, w, h, v), RS_PANEL_STATUS);
    const double bh = px * 2.6, y0 = bar.y - bh;
    rs_layout_report_panel(cr, "answer", (rs_rect){0, y0, w, bh});
    rs_theme_rgba(cr, t->bg, 0.92);
    cairo_rectangle(cr, 0, y0, w, bh);
    cairo_fill(cr);
    char m[600], esc[400];
    const double y = y0 + (bh - px * 1.7) / 2;
    double x = px;
    x += rs_text(cr, RS_FONT_SANS, px, x, y + px * 0.3, 0, t->title, _("Your answer:")) + px * 0.6;
    if (q->nchoices > 0) {
        for (int i = 0; i < q->nchoices; i++) {
            rs_text_escape(q->choice[i], esc, sizeof esc);
            snprintf(m, sizeof m, "<b>%d</b>  %s", i + 1, esc);
            a->box[i] = button(cr, t, px, x, y, m, i == a->picked);
            x += a->box[i].w + px * 0.5;
        }
        a->nbox = q->nchoices;
    } else if (q->typed) {
        x += rs_text(cr, RS_FONT_SANS, px, x, y + px * 0.3, 0, t->muted, _("type a number, then Enter")) +
             px * 0.6;
        rs_text_escape(a->typed, esc, sizeof esc);
        snprintf(m, sizeof m, "%s▏", esc);
        x += button(cr, t, px, x, y, m, 0).w + px * 0.5;
    } else {
        x += rs_text(cr, RS_FONT_SANS, px, x, y + px * 0.3, 0, t->muted,
                     _("no choices to give: say it, then go on to the reveal")) + px * 0.6;
    }
    const char *said = a->verdict == 1    ? _("✔ right")
                       : a->verdict == -1 ? _("✘ not this one: try again, or go on to the reveal")
                       : a->verdict == -2 ? _("not a number: digits, and a point or a comma")
                                          : NULL;
    if (said) {
        rs_text_escape(said, esc, sizeof esc);
        rs_text(cr, RS_FONT_SANS, px, x + px * 0.4, y + px * 0.3, 0,
                a->verdict == 1 ? t->role[RS_ROLE_CURRENT].rgb : t->fg, esc);
    }
}
