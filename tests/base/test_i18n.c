/*
 * test_i18n.c — the UI's languages: choosing one, the core's reasons in
 * Portuguese (every reason the objects give on the example scenes), numbers
 * with the decimal comma, errors shown in the current language.
 */
#include <criterion/criterion.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "core/stepper.h"
#include "base/i18n.h"

static int untranslated_in(const char *file, rs_formula f)
{
    rs_scene s;
    rs_stepper st;
    rs_error e;
    cr_assert_eq(rs_scene_load(&s, file, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_stepper_init(&st, &s, rs_reading_fixed(), f, &e), RS_OK, "%s", e.msg);
    int missing = 0, seen = 0;
    unsigned ev;
    while ((ev = rs_stepper_step(&st)) != 0) {
        if (st.phase != RS_PHASE_CHOOSE || st.k != s.nobjects)
            continue; /* every object of this pixel has just been tested */
        for (int k = 0; k < s.nobjects; k++) {
            const char *why = st.trace[k].why;
            if (!why || !*why)
                continue;
            seen++;
            if (strcmp(rs_tr_in(RS_LANG_PT, why), why) == 0) {
                cr_expect_fail("%s: no Portuguese for \"%s\"", file, why);
                missing++;
            }
            cr_expect_eq(rs_tr_in(RS_LANG_EN, why), why, "English is the original");
        }
    }
    cr_expect_gt(seen, 0, "%s gave no reasons at all", file);
    rs_stepper_free(&st);
    rs_scene_free(&s);
    return missing;
}

Test(i18n, every_reason_on_the_example_scenes_is_translated)
{
    const char *scenes[] = {"scenes/lecture.scene", "scenes/shapes.scene", "scenes/axis.scene"};
    for (int i = 0; i < 3; i++) {
        untranslated_in(scenes[i], RS_FORMULA_STABLE);
        untranslated_in(scenes[i], RS_FORMULA_NAIVE);
    }
}

Test(i18n, known_messages)
{
    cr_expect_str_eq(rs_tr_in(RS_LANG_PT, "Δ < 0: the line misses the sphere"),
                     "Δ < 0: a reta não atinge a esfera");
    cr_expect_str_eq(rs_tr_in(RS_LANG_PT, "plane"), "plano");
    cr_expect_str_eq(rs_tr_in(RS_LANG_PT, "a message the catalogue lacks"),
                     "a message the catalogue lacks");
    cr_expect_null(rs_tr_in(RS_LANG_PT, NULL));
    cr_expect_str_eq(rs_tr_in(RS_LANG_PT, ""), "", "not the catalogue's header");
    /* Switching back and forth: the lookups follow at once. */
    cr_expect_str_eq(rs_tr_in(RS_LANG_EN, "plane"), "plane");
    cr_expect_str_eq(rs_tr_in(RS_LANG_PT, "sphere"), "esfera");
    rs_lang_set(RS_LANG_PT);
    cr_expect_str_eq(_("paused"), "pausado");
    rs_lang_set(RS_LANG_EN);
    cr_expect_str_eq(_("paused"), "paused");
}

Test(i18n, language_names)
{
    cr_expect_geq(rs_lang_count(), 2);
    cr_expect_str_eq(rs_lang_code(RS_LANG_PT), "pt_BR");
    cr_expect_eq(rs_lang_parse("pt_BR.UTF-8"), RS_LANG_PT);
    cr_expect_eq(rs_lang_parse("pt"), RS_LANG_PT);
    cr_expect_eq(rs_lang_parse("pt_PT"), RS_LANG_PT, "the language's first country");
    cr_expect_eq(rs_lang_parse("en"), RS_LANG_EN);
    cr_expect_eq(rs_lang_parse("en_GB.UTF-8"), RS_LANG_EN);
    cr_expect_eq(rs_lang_parse("xx"), -1);
    cr_expect_eq(rs_lang_parse("english"), -1);
    cr_expect_eq(rs_lang_parse(NULL), -1);
}

Test(i18n, language_from_the_environment)
{
    unsetenv("LANGUAGE");
    unsetenv("LC_ALL");
    unsetenv("LC_MESSAGES");
    setenv("LANG", "pt_BR.UTF-8", 1); /* not generated on a fresh Debian: still Portuguese */
    cr_expect_eq(rs_lang_from_env(), RS_LANG_PT);
    setenv("LC_MESSAGES", "en_US.UTF-8", 1);
    cr_expect_eq(rs_lang_from_env(), RS_LANG_EN, "LC_MESSAGES before LANG");
    setenv("LANGUAGE", "xx:pt_BR:en", 1);
    cr_expect_eq(rs_lang_from_env(), RS_LANG_PT, "the first LANGUAGE entry with a catalogue");
    unsetenv("LANGUAGE");
    unsetenv("LC_MESSAGES");
    setenv("LANG", "C", 1);
    cr_expect_eq(rs_lang_from_env(), RS_LANG_EN);
}

Test(i18n, decimal_comma_in_portuguese)
{
    char b[32] = "-2.486";
    rs_lang_localize_number(RS_LANG_PT, b, sizeof b);
    cr_expect_str_eq(b, "-2,486");
    char c[32] = "10.47";
    rs_lang_localize_number(RS_LANG_EN, c, sizeof c);
    cr_expect_str_eq(c, "10.47");
    cr_expect_str_eq(rs_lang_list_sep(RS_LANG_PT), "; ");
    cr_expect_str_eq(rs_lang_list_sep(RS_LANG_EN), ", ");
    cr_expect_str_eq(rs_lang_decimal(RS_LANG_PT), ",");
}

Test(i18n, a_core_error_in_portuguese)
{
    rs_scene s;
    rs_error e;
    cr_assert_neq(rs_scene_load(&s, "tests/does-not-exist.scene", &e), RS_OK);
    char en[1024], pt[1024];
    rs_error_format(&e, en, sizeof en);
    rs_lang_set(RS_LANG_PT);
    rs_error_format_tr(&e, rs_tr, pt, sizeof pt);
    rs_lang_set(RS_LANG_EN);
    cr_expect(strstr(en, "tests/does-not-exist.scene: cannot read: "), "%s", en);
    cr_expect(strstr(pt, "tests/does-not-exist.scene: não foi possível ler: "), "%s", pt);
}
