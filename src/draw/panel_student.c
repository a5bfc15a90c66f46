/*
 * panel_student.c — draw: a student's value beside the lecture's, at the
 * top of the equations panel (`raystep check --debug`).
 *
 * One line for a camera quantity that diverged (it holds at every pixel),
 * one for the first quantity of the current pixel that did, in vermillion,
 * the colour the window gives what is wrong (panel_compare.c, the image
 * panel's markers).
 */
#include <stdio.h>
#include <string.h>

#include "base/i18n.h"
#include "draw/layout.h"
#include "draw/student.h"
#include "draw/text.h"
#include "draw/theme.h"

/* One number as the panel's other numbers are written in v's language. */
static void number(const rs_view *v, double x, char *buf, size_t n)
{
    char raw[40];
    snprintf(raw, sizeof raw, "%.6g", x);
    rs_text_digits(v->lang, raw, buf, n);
}

/* The numbers of a divergence's side, "(x, y, z)", "2.5" or a count. */
static void numbers(const rs_view *v, const rs_student_div *d, int got, char *buf, size_t n)
{
    const double *x = got ? d->got : d->exp;
    const int count = got ? d->got_n : d->exp_n;
    const char *sep = rs_lang_list_sep(v->lang);
    char a[40], b[40], c[40];
    number(v, x[0], a, sizeof a);
    number(v, x[1], b, sizeof b);
    number(v, x[2], c, sizeof c);
    if (d->dim == 0)
        snprintf(buf, n, "%d", count);
    else if (d->dim == 1)
        snprintf(buf, n, "%s", a);
    else if (d->dim == 2) /* the roots: how many, then each */
        snprintf(buf, n, "%d: %s%s%s", count, a, sep, b);
    else
        snprintf(buf, n, "(%s%s%s%s%s)", a, sep, b, sep, c);
}

/* The lines to show for the current pixel: the camera's divergence and the
 * pixel's, either NULL. Returns how many. */
static int lines(const rs_view *v, const rs_student_div **cam, const rs_student_div **px)
{
    *cam = *px = NULL;
    if (!v->student)
        return 0;
    *cam = rs_student_camera(v->student);
    const rs_progress p = rs_progress_of(rs_view_snap(v));
    *px = p.x >= 0 ? rs_student_at(v->student, p.x, p.y) : NULL;
    return 1 + 2 * (*cam != NULL) + 2 * (*px != NULL); /* the title, two lines each */
}

double rs_student_height(rs_rect panel, const rs_view *v)
{
    const rs_student_div *cam, *px;
    const int n = lines(v, &cam, &px);
    return n ? rs_text_em(panel, v) * 0.82 * 1.35 * (n + 0.6) : 0;
}

void rs_draw_student(cairo_t *cr, rs_rect panel, rs_rect in, const rs_view *v)
{
    const rs_student_div *cam, *px;
    if (!lines(v, &cam, &px))
        return;
    const rs_theme *t = rs_theme_get(v->theme);
    const double em = rs_text_em(panel, v) * 0.82, lh = em * 1.35;
    char m[512], esc[1024], got[128], exp[128];
    double y = in.y + em * 0.2;
    const int k = rs_student_pixels(v->student);
    /* the file's name only: its folder is in the terminal's report */
    const char *who = strrchr(v->student->who, '/') ? strrchr(v->student->who, '/') + 1 : v->student->who;
    snprintf(m, sizeof m, RS_NTR(v, "Your numbers (%s): %d pixel differs", "Your numbers (%s): %d pixels differ", k),
             who, k);
    rs_text_escape(m, esc, sizeof esc);
    rs_text(cr, RS_FONT_SANS, em, in.x + em * 0.4, y, 0, t->title, esc);
    const rs_student_div *shown[2] = {cam, px};
    for (int i = 0; i < 2; i++) {
        if (!shown[i])
            continue;
        y += lh;
        numbers(v, shown[i], 1, got, sizeof got);
        numbers(v, shown[i], 0, exp, sizeof exp);
        /* two lines, so that three numbers each fit a narrow panel */
        snprintf(m, sizeof m, RS_TR(v, "your value: %s = %s"), shown[i]->name, got);
        rs_text_escape(m, esc, sizeof esc);
        rs_text(cr, RS_FONT_SANS, em * 0.95, in.x + em * 0.6, y, 0, RS_OI_VERMILLION, esc);
        y += lh;
        snprintf(m, sizeof m, RS_TR(v, "(expected %s)"), exp);
        rs_text_escape(m, esc, sizeof esc);
        rs_text(cr, RS_FONT_SANS, em * 0.95, in.x + em * 1.6, y, 0, RS_OI_VERMILLION, esc);
    }
    const double h = rs_student_height(panel, v);
    rs_theme_rgb(cr, t->border);
    cairo_set_line_width(cr, 1 / (v->device_scale > 0 ? v->device_scale : 1));
    cairo_move_to(cr, in.x, in.y + h - em * 0.3);
    cairo_line_to(cr, in.x + in.w, in.y + h - em * 0.3);
    cairo_stroke(cr);
}
