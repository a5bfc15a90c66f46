/*
 * test_eq_columns.c — tests/draw: the equations panel's columns of numbers
 * (equations_lines.c) never touch.
 *
 * A vector's components are right-aligned at tab stops 5.6 em apart; a
 * component as wide as its column ("−0.05362", 8 characters) leaves its
 * separator ("," of the one before) close against it. Set in columns, the
 * gap from the last character before a tab to the first after it is at
 * least a quarter of the text size (DejaVu Sans's space is 0.32 em); where
 * it would be less, the line gives up its columns for single spaces.
 */
#include <math.h>
#include <string.h>

#include <criterion/criterion.h>

#include "draw/equations_internal.h"

/* The smallest gap, in pixels, between the character before a tab and the
 * one after it in layout lay; HUGE_VAL if it has no tab left. */
static double smallest_gap(PangoLayout *lay)
{
    const char *text = pango_layout_get_text(lay);
    double gap = HUGE_VAL;
    for (const char *t = strchr(text, '\t'); t; t = strchr(t + 1, '\t')) {
        if (t == text || !t[1] || t[1] == '\t' || t[-1] == '\t')
            continue;
        PangoRectangle before, after;
        pango_layout_index_to_pos(lay, (int)(g_utf8_prev_char(t) - text), &before);
        pango_layout_index_to_pos(lay, (int)(t + 1 - text), &after);
        gap = fmin(gap, (double)(after.x - (before.x + before.width)) / PANGO_SCALE);
    }
    return gap;
}

Test(eq_columns, a_vectors_components_keep_a_gap_at_every_size)
{
    static rs_eq_text t;
    for (int lang = 0; lang < 2; lang++) {
        t.lang = lang ? RS_LANG_PT : RS_LANG_EN;
        t.n = t.nvalues = 0;
        rs_eq_line *l = rs_eq_add_line(&t, RS_EQ_BODY, 1);
        cr_assert_not_null(l);
        rs_eq_name(l, "l", 3);
        rs_eq_plain(l, " =");
        const dvec3 v = {0.4032, -0.3824, -0.05362}; /* the sphere's l⃗ at pixel (8, 6) */
        rs_eq_vec_cols(&t, l, v, 4, "l");
        cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 10, 10);
        cairo_t *cr = cairo_create(s);
        int kept = 0;
        for (double px = 8; px <= 24; px += 0.125) {
            PangoLayout *lay = rs_eq_line_layout(cr, l, px, 60 * px);
            cr_assert_not_null(lay);
            const double gap = smallest_gap(lay);
            kept += gap < HUGE_VAL;
            cr_expect_geq(gap, 0.25 * px, "%s at %g px: a gap of %.2f px", lang ? "pt" : "en", px, gap);
        }
        cr_expect_gt(kept, 0, "some sizes keep the columns");
        cairo_destroy(cr);
        cairo_surface_destroy(s);
    }
}
