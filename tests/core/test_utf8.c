/*
 * test_utf8.c — core/utf8.c: which bytes are UTF-8, and how the others and
 * control characters are shown (RFC 3629's table of well-formed sequences).
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/utf8.h"

static size_t len_of(const char *s) { return rs_utf8_char(s, strlen(s)); }

Test(utf8, characters_of_each_length_and_the_malformed_ones)
{
    cr_expect_eq(len_of("a"), 1);
    cr_expect_eq(len_of("\xC3\xA9"), 2);          /* é */
    cr_expect_eq(len_of("\xE2\x83\x97"), 3);      /* combining arrow above */
    cr_expect_eq(len_of("\xF0\x9F\x99\x82"), 4);  /* U+1F642 */
    cr_expect_eq(len_of("\x80"), 0);              /* a continuation alone */
    cr_expect_eq(len_of("\xC0\xAF"), 0);          /* overlong '/' */
    cr_expect_eq(len_of("\xE0\x80\xAF"), 0);      /* overlong, three bytes */
    cr_expect_eq(len_of("\xED\xA0\x80"), 0);      /* surrogate U+D800 */
    cr_expect_eq(len_of("\xF4\x90\x80\x80"), 0);  /* U+110000 */
    cr_expect_eq(len_of("\xF5\x80\x80\x80"), 0);
    cr_expect_eq(len_of("\xFF"), 0);
    cr_expect_eq(rs_utf8_char("\xE2\x83\x97", 2), 0, "cut by the end");
    cr_expect_eq(rs_utf8_check("ab\xC3\xA9\xFF", 5), 4);
    cr_expect_eq(rs_utf8_check("ab\xC3\xA9", 4), 4);
}

Test(utf8, escapes_invalid_bytes_and_controls_only)
{
    char out[64];
    const char in[] = "c\xF4r \xC3\xA9\t\x1B[0m\x7F\xC2\x85!";
    cr_expect_eq(rs_utf8_escape(in, sizeof in - 1, out, sizeof out), sizeof in - 1);
    cr_expect_str_eq(out, "c\\xF4r \xC3\xA9\\x09\\x1B[0m\\x7F\\xC2\\x85!");
    /* a NUL inside is a byte like the others */
    cr_expect_eq(rs_utf8_escape("a\0b", 3, out, sizeof out), 3);
    cr_expect_str_eq(out, "a\\x00b");
}

Test(utf8, a_small_buffer_never_cuts_a_character_or_an_escape)
{
    char out[6];
    cr_expect_eq(rs_utf8_escape("ab\xFF", 3, out, sizeof out), 2);
    cr_expect_str_eq(out, "ab", "\\xFF needs 4 bytes, 3 are left");
    cr_expect_eq(rs_utf8_escape("abcd\xC3\xA9", 6, out, sizeof out), 4);
    cr_expect_str_eq(out, "abcd");
    cr_expect_eq(rs_utf8_escape("x", 1, out, 0), 0);
}
