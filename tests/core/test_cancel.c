/*
 * test_cancel.c — a host's rs_cancel (core/cancel.h) stops the core's long
 * work between slices and leaves a valid state: a run to the end of the
 * lecture's frame stops at the slice it was told to, and goes on from there
 * to the same picture as a run never stopped; the counting pass of a scene
 * with effects and an accuracy render stop and say so.
 */
#include <criterion/criterion.h>
#include <stdlib.h>
#include <string.h>

#include "core/accuracy.h"
#include "core/debugger.h"

/* Answers "stop" from the `at`-th question on (never if at is 0). */
typedef struct asker {
    int asked, at;
} asker;

static int ask(void *user)
{
    asker *a = user;
    return ++a->asked >= a->at && a->at > 0;
}

/* The lecture's scene (320 × 240, four objects: 7 sub-steps a pixel, no
 * effects) run to its end: the third question, before sub-step 3·4096 − 1,
 * stops the run, and the move's last sub-step leaves it at 3·4096. */
Test(cancel, a_run_to_the_end_stops_at_the_slice_asked)
{
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_load(&s, "scenes/lecture.scene", &e), RS_OK, "%s", e.msg);
    asker a = {0, 3};
    rs_cancel c = {ask, &a};
    rs_debugger d, whole;
    cr_assert_eq(rs_debugger_init_cancel(&d, &s, rs_reading_fixed(), RS_FORMULA_STABLE, &c, &e), RS_OK);
    cr_assert_eq(rs_debugger_init(&whole, &s, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    const rs_action end = {.kind = RS_ACT_RUN_TO_END, .x = -1, .y = -1, .index = -1};
    cr_assert_eq(rs_debugger_apply(&d, &end), RS_OK);
    cr_expect_eq(d.st.pos, 3 * RS_CANCEL_SLICE);
    cr_expect_eq(d.st.total, 7LL * 320 * 240);
    /* on from there, unstopped: the same frame as one run */
    a.at = 0;
    cr_assert_eq(rs_debugger_apply(&d, &end), RS_OK);
    cr_assert_eq(rs_debugger_apply(&whole, &end), RS_OK);
    cr_expect_eq(d.st.pos, d.st.total);
    cr_expect(memcmp(d.st.image.px, whole.st.image.px, sizeof *d.st.image.px * 320 * 240) == 0);
    rs_debugger_free(&d);
    rs_debugger_free(&whole);
    rs_scene_free(&s);
}

/* A scene with effects counts its sub-steps when the debugger is built:
 * 160 × 120 pixels of phong shading with shadows, far more than one slice. */
Test(cancel, the_counting_pass_of_effects_stops)
{
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_load(&s, "scenes/shadows.scene", &e), RS_OK, "%s", e.msg);
    asker a = {0, 1};
    rs_cancel c = {ask, &a};
    rs_debugger d;
    cr_expect_eq(rs_debugger_init_cancel(&d, &s, rs_reading_fixed(), RS_FORMULA_STABLE, &c, &e),
                 RS_ERR_STOPPED);
    cr_expect_eq(a.asked, 1);
    a = (asker){0, 0};
    cr_assert_eq(rs_debugger_init_cancel(&d, &s, rs_reading_fixed(), RS_FORMULA_STABLE, &c, &e), RS_OK);
    cr_expect_gt(a.asked, 1, "the pass asks as it goes");
    rs_debugger_free(&d);
    rs_scene_free(&s);
}

/* accuracy{}'s renders ask at every row: stopped at the first, with a word. */
Test(cancel, an_accuracy_render_stops)
{
    const size_t n = 320 * 240;
    rs_sample *sm = malloc(n * sizeof *sm);
    char err[300] = "";
    asker a = {0, 1};
    rs_cancel c = {ask, &a};
    cr_expect_eq(rs_accuracy_samples_cancel("scenes/lecture.scene", 0, RS_STEPPING_DIRECT,
                                            RS_FORMULA_STABLE, sm, n, &c, err, sizeof err), 1);
    cr_expect(strstr(err, "stopped"), "%s", err);
    a = (asker){0, 0};
    cr_expect_eq(rs_accuracy_samples_cancel("scenes/lecture.scene", 0, RS_STEPPING_DIRECT,
                                            RS_FORMULA_STABLE, sm, n, &c, err, sizeof err), 0, "%s", err);
    cr_expect_eq(a.asked, 240, "once a row");
    rs_sample_error r;
    a = (asker){0, 100};
    cr_expect_eq(rs_accuracy_compare_cancel("scenes/lecture.scene", sm, n, &r, &c, err, sizeof err), 1);
    cr_expect_eq(a.asked, 100);
    free(sm);
}
