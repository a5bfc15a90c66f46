/*
 * test_text.c — tests/draw: number formatting and markup escaping (text.c).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "draw/text.h"

static char buf[128];

static const char *fmt(double v, int digits)
{
    rs_text_num(v, digits, buf, sizeof buf);
    return buf;
}

Test(text, numbers_read_as_on_the_board)
{
    cr_expect_str_eq(fmt(0.76080338, 4), "0.7608");
    cr_expect_str_eq(fmt(-3.9432054, 4), "−3.943", "a real minus sign, U+2212");
    cr_expect_str_eq(fmt(-13949.2, 4), "−13949.2", "a number past 10^digits keeps its integer digits");
    cr_expect_str_eq(fmt(-1.39492e15, 4), "−1.395×10¹⁵", "from 10¹⁵ on, a power of ten");
    cr_expect_str_eq(fmt(2.5e-5, 4), "2.5×10⁻⁵");
    cr_expect_str_eq(fmt(1e100, 4), "1×10¹⁰⁰");
    cr_expect_str_eq(fmt(-0.0, 4), "0", "no negative zero");
    cr_expect_str_eq(fmt(119, 4), "119");
    cr_expect_str_eq(fmt(NAN, 4), "NaN");
    cr_expect_str_eq(fmt(-INFINITY, 4), "−∞");
    cr_expect_str_eq(fmt(0.1, 17), "0.10000000000000001", "17 digits show the double exactly");
}

Test(text, escape_for_markup)
{
    rs_text_escape("for (y=0; y<TY; y++) a && b > c", buf, sizeof buf);
    cr_expect_str_eq(buf, "for (y=0; y&lt;TY; y++) a &amp;&amp; b &gt; c");
    char small[8];
    rs_text_escape("½·½·½", small, sizeof small); /* 2 + 2 + 2 bytes fit, then no half character */
    cr_expect_str_eq(small, "½·½");
    rs_text_escape("a<b", small, 4);
    cr_expect_str_eq(small, "a", "an entity that does not fit is left out whole");
}

Test(text, cat_appends)
{
    char b[16] = "x = ";
    rs_text_cat(b, sizeof b, "%d", 14);
    cr_expect_str_eq(b, "x = 14");
    rs_text_cat(b, sizeof b, "%s", "0123456789abcdef");
    cr_expect_eq(b[15], '\0', "truncated, still terminated");
}

Test(text, em_grows_with_the_panel_and_the_scale)
{
    rs_view v;
    rs_view_init(&v);
    double small = rs_text_em((rs_rect){0, 0, 400, 300}, &v);
    double big = rs_text_em((rs_rect){0, 0, 800, 600}, &v);
    cr_expect_float_eq(big, 2 * small, 1e-9);
    rs_view_font_step(&v, 1);
    cr_expect_float_eq(rs_text_em((rs_rect){0, 0, 400, 300}, &v), small * RS_FONT_SCALE_STEP, 1e-9);
    cr_expect_geq(rs_text_em((rs_rect){0, 0, 10, 10}, NULL), 10, "never unreadably small");
}

Test(text, a_far_scene_keeps_the_digits_that_tell_its_points_apart)
{
    /* scenes/far.scene: the observer Po and the target Pa, 20, 14 and 40
     * units apart at a million units out; four digits would round all six to 1×10⁶ */
    cr_expect_str_eq(fmt(1000020, 4), "1000020");
    cr_expect_str_eq(fmt(1000015, 4), "1000015");
    cr_expect_str_eq(fmt(1000001, 4), "1000001");
    cr_expect_str_eq(fmt(999997.5, 4), "999997.5", "the integer digits and the first decimal");
    cr_expect_str_eq(fmt(1000000.4523017268, 4), "1000000.5");
    cr_expect_str_eq(fmt(9999.4, 4), "9999", "under 10^digits, the digits asked for");
}

static char dig[128];

static const char *digits(rs_lang lang, const char *raw)
{
    rs_text_digits(lang, raw, dig, sizeof dig);
    return dig;
}

Test(text, printed_digits_read_as_the_panels_write_numbers)
{
    cr_expect_str_eq(digits(RS_LANG_EN, "-18.78302"), "−18.78302", "a real minus, U+2212");
    cr_expect_str_eq(digits(RS_LANG_PT, "-18.78302"), "−18,78302", "and the decimal comma");
    cr_expect_str_eq(digits(RS_LANG_PT, "1.5e-06"), "1,5×10⁻⁶", "one notation for powers of ten");
    cr_expect_str_eq(digits(RS_LANG_EN, "-2.5E+12"), "−2.5×10¹²");
    cr_expect_str_eq(digits(RS_LANG_EN, "119"), "119");
    char b[32];
    rs_text_pow10(-14, b, sizeof b);
    cr_expect_str_eq(b, "10⁻¹⁴");
    rs_text_pow10(0, b, sizeof b);
    cr_expect_str_eq(b, "1");
}

/* The number of lines of text at 12 px wrapped at w pixels, its first line
 * into first (n bytes). */
static int lines_at(const char *text, int w, char *first, size_t n)
{
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 10, 10);
    cairo_t *cr = cairo_create(s);
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, 12, text, 0);
    pango_layout_set_width(l, w * PANGO_SCALE);
    pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
    const int count = pango_layout_get_line_count(l);
    PangoLayoutLine *line = pango_layout_get_line_readonly(l, 0);
    snprintf(first, n, "%.*s", line->length, pango_layout_get_text(l));
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    return count;
}

/* The lecture's names of more than one word are joined by no-break spaces
 * (U+00A0) and hyphens (U+2011), in English and in Portuguese, whatever their
 * case; words that only end like one ("do vetor") are left as they are. */
Test(text, the_lectures_names_are_kept_whole)
{
    char *k = rs_text_keep_terms(RS_LANG_EN, "VV0, the initial vector, and the displacement vectors.");
    cr_expect_str_eq(k, "VV0, the\u00A0initial\u00A0vector, and the displacement\u00A0vectors.");
    free(k);
    k = rs_text_keep_terms(RS_LANG_PT, "O VV0 é o Vetor Inicial; DXTF e DYTF, os vetores-deslocamento da TELA VIRTUAL.");
    cr_expect_str_eq(k, "O VV0 é o\u00A0Vetor\u00A0Inicial; DXTF e DYTF, os vetores\u2011deslocamento da TELA\u00A0VIRTUAL.");
    free(k);
    k = rs_text_keep_terms(RS_LANG_PT, "nada a juntar: vetor, inicial, virtualmente");
    cr_expect_str_eq(k, "nada a juntar: vetor, inicial, virtualmente");
    free(k);
    /* wrapped where the plain text would end a line inside the name, the
     * kept one moves the whole name to the next line */
    const char *plain = "DXTF e DYTF, os vetores-deslocamento";
    char first[128];
    int w = 1;
    while (lines_at(plain, w, first, sizeof first) > 1 && !strstr(first, "vetores-"))
        w++; /* the narrowest width at which the first line ends "vetores-" */
    cr_assert(strstr(first, "vetores-") && !strstr(first, "deslocamento"), "first line: %s", first);
    k = rs_text_keep_terms(RS_LANG_PT, plain);
    lines_at(k, w, first, sizeof first);
    cr_expect(!strstr(first, "vetores"), "the name starts the next line: %s", first);
    free(k);
}
