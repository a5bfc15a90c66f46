/*
 * test_text.c — tests/draw: number formatting and markup escaping (text.c).
 */
#include <math.h>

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
