/*
 * test_equations_versus.c — the compare window's marks in the equations
 * panel (equations_versus.c): a number is matched with the other column's
 * number of the same name, object and order, and marked when the two hold
 * other values, with the bytes their printed texts share.
 *
 * The texts are built here as the panel builds them (rs_eq_num, four
 * digits), so the expected prefixes are read off the printed numbers:
 * −2.909 against −2.926 share "−2.9" (the minus is 3 bytes of UTF-8, so 6
 * bytes); 1.0000001 and 1.0000002 both print "1", and differ past it.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "draw/equations_internal.h"

static rs_eq_text mine, other;

static void number(rs_eq_text *t, int object, double v, const char *name)
{
    rs_eq_line *l = rs_eq_add_line(t, RS_EQ_BODY, object);
    rs_eq_plain(l, name);
    rs_eq_plain(l, " = ");
    rs_eq_num(t, l, v, 4, name);
}

static void clear(void)
{
    memset(&mine, 0, sizeof mine);
    memset(&other, 0, sizeof other);
}

Test(equations_versus, digits_after_the_first_disagreement, .init = clear)
{
    number(&mine, -1, -2.909, "V.x");
    number(&other, -1, -2.926, "V.x");
    rs_eq_versus(&mine, &other);
    cr_assert_eq(mine.values[0].differs, 1);
    cr_assert_eq(mine.values[0].agree, (int)strlen("\xE2\x88\x92" "2.9"), "agree %d", mine.values[0].agree);
}

Test(equations_versus, the_same_number_is_not_marked, .init = clear)
{
    number(&mine, 0, 0.25, "s");
    number(&other, 0, 0.25, "s");
    rs_eq_versus(&mine, &other);
    cr_assert_eq(mine.values[0].differs, 0);
}

Test(equations_versus, a_difference_past_the_digits_shown_is_marked_whole, .init = clear)
{
    number(&mine, 0, 1.0000001, "s");
    number(&other, 0, 1.0000002, "s");
    rs_eq_versus(&mine, &other);
    cr_assert_eq(mine.values[0].differs, 1);
    cr_assert_eq(mine.values[0].agree, mine.values[0].end - mine.values[0].start, "every printed byte agrees");
}

/* Matched by object, name and order, not by line: the other column lists
 * object 1 first, and has no object 2, whose number stays unmarked. */
Test(equations_versus, matched_by_object_name_and_order, .init = clear)
{
    number(&mine, 0, 1.5, "s");
    number(&mine, 1, 2.5, "s");
    number(&mine, 1, 7.0, "s"); /* object 1's second s */
    number(&mine, 2, 9.0, "s");
    number(&other, 1, 2.5, "s");
    number(&other, 1, 8.0, "s");
    number(&other, 0, 1.75, "s");
    rs_eq_versus(&mine, &other);
    cr_assert_eq(mine.values[0].differs, 1, "object 0's s: 1.5 against 1.75");
    cr_assert_eq(mine.values[0].agree, 2, "\"1.5\" and \"1.75\" share \"1.\"");
    cr_assert_eq(mine.values[1].differs, 0, "object 1's first s is 2.5 on both sides");
    cr_assert_eq(mine.values[2].differs, 1, "object 1's second s: 7 against 8");
    cr_assert_eq(mine.values[2].agree, 0);
    cr_assert_eq(mine.values[3].differs, 0, "object 2 has no counterpart");
}

Test(equations_versus, nan_against_nan_is_the_same, .init = clear)
{
    number(&mine, 0, NAN, "Δ");
    number(&other, 0, NAN, "Δ");
    rs_eq_versus(&mine, &other);
    cr_assert_eq(mine.values[0].differs, 0);
}
