/*
 * test_error.c — errors keep their format and arguments apart, so that the
 * layer that shows one can translate it: positional arguments, '*' widths
 * and precisions, phrases given as %s.
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/error.h"

/* A fake catalogue of three messages. */
static const char *fake(const char *msgid)
{
    if (strcmp(msgid, "pixel (%d, %d) is off the %d×%d screen") == 0)
        return "o pixel (%d, %d) está fora da tela %d×%d";
    if (strcmp(msgid, "%s: missing attribute '%s'") == 0)
        return "falta o atributo '%2$s' em %1$s";
    if (strcmp(msgid, "expected a number after '%s', found %s") == 0)
        return "esperava-se um número depois de '%s', encontrado %s";
    if (strcmp(msgid, "the end of the line") == 0)
        return "o fim da linha";
    if (strcmp(msgid, "sphere") == 0)
        return "esfera";
    return msgid;
}

Test(error, english_as_printf_writes_it)
{
    rs_error e;
    cr_expect_eq(rs_error_set(&e, RS_ERR_USAGE, "a.scene", 3, 7, "pixel (%d, %d) is off the %d×%d screen",
                              40, -1, 16, 12),
                 RS_ERR_USAGE);
    cr_expect_str_eq(e.msg, "pixel (40, -1) is off the 16×12 screen");
    char b[256];
    rs_error_format(&e, b, sizeof b);
    cr_expect_str_eq(b, "a.scene:3:7: pixel (40, -1) is off the 16×12 screen");
    rs_error_format_tr(&e, fake, b, sizeof b);
    cr_expect_str_eq(b, "a.scene:3:7: o pixel (40, -1) está fora da tela 16×12");
}

Test(error, positions_and_single_words)
{
    rs_error e;
    rs_error_set(&e, RS_ERR_PARSE, NULL, 0, 0, "%s: missing attribute '%s'", "sphere", "radius");
    char b[256];
    rs_error_text(&e, fake, b, sizeof b);
    cr_expect_str_eq(b, "falta o atributo 'radius' em sphere",
                     "arguments by position; a single word (a statement) is never translated");
}

Test(error, phrases_given_as_arguments_translate)
{
    rs_error e;
    rs_error_set(&e, RS_ERR_PARSE, NULL, 0, 0, "expected a number after '%s', found %s", "radius",
                 "the end of the line");
    char b[256];
    rs_error_text(&e, fake, b, sizeof b);
    cr_expect_str_eq(b, "esperava-se um número depois de 'radius', encontrado o fim da linha");
}

Test(error, stars_and_lengths)
{
    rs_error e;
    rs_error_set(&e, RS_ERR_USAGE, NULL, 0, 0, "'%.*s' then %lld and %Lg and %5.2f", 3, "abcdef",
                 123456789012LL, (long double)0.25, 3.14159);
    cr_expect_str_eq(e.msg, "'abc' then 123456789012 and 0.25 and  3.14");
    cr_expect_eq(e.nargs, 4);
    cr_expect_str_eq(e.arg[0], "abc");
    cr_expect_str_eq(e.arg[3], " 3.14");
    char b[256];
    rs_error_text(&e, NULL, b, sizeof b);
    cr_expect_str_eq(b, e.msg, "no translator: the English");
}

Test(error, a_translation_that_does_not_fit_falls_back)
{
    rs_error e;
    rs_error_set(&e, RS_ERR_USAGE, NULL, 0, 0, "%s: missing attribute '%s'", "plane", "normal");
    char b[256];
    rs_error_text(&e, fake, b, sizeof b);
    cr_expect_str_eq(b, "falta o atributo 'normal' em plane");
    rs_error_set(&e, RS_ERR_USAGE, NULL, 0, 0, "pixel (%d, %d) is off the %d×%d screen", 1, 2, 3, 4);
    e.nargs = 2; /* as if the translation asked for more than was kept */
    rs_error_text(&e, fake, b, sizeof b);
    cr_expect_str_eq(b, "pixel (1, 2) is off the 3×4 screen");
}
