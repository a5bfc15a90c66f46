/*
 * test_why.c — the core's reasons for a root read in Portuguese: every reason
 * the objects give on every pixel of the example scenes has a translation.
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/stepper.h"
#include "draw/why.h"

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
            if (rs_why_text(why, RS_LANG_PT) == why) {
                cr_expect_fail("%s: no Portuguese for \"%s\"", file, why);
                missing++;
            }
            cr_expect_eq(rs_why_text(why, RS_LANG_EN), why, "English is the original");
        }
    }
    cr_expect_gt(seen, 0, "%s gave no reasons at all", file);
    rs_stepper_free(&st);
    rs_scene_free(&s);
    return missing;
}

Test(why, every_reason_on_the_example_scenes_is_translated)
{
    const char *scenes[] = {"scenes/lecture.scene", "scenes/shapes.scene", "scenes/axis.scene"};
    for (int i = 0; i < 3; i++) {
        untranslated_in(scenes[i], RS_FORMULA_STABLE);
        untranslated_in(scenes[i], RS_FORMULA_NAIVE);
    }
}

Test(why, known_reasons)
{
    cr_expect_str_eq(rs_why_text("Δ < 0: the line misses the sphere", RS_LANG_PT),
                     "Δ < 0: a reta não atinge a esfera");
    cr_expect_str_eq(rs_why_text("a reason the table lacks", RS_LANG_PT), "a reason the table lacks");
    cr_expect_null(rs_why_text(NULL, RS_LANG_PT));
}
