/*
 * test_door.c — the core's door (core/door.h): a core opened from a file or
 * from text, stepped by actions, its state kept current, its snapshot
 * filled, in the precision the core was built in.
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/door.h"
#include "core/real.h"

static const rs_door *door(void)
{
    const rs_door *d = rs_door_of(RS_REAL_PREC);
    cr_assert_not_null(d, "this precision's door enrolled itself");
    return d;
}

Test(door, the_precisions_own_door_is_enrolled)
{
    cr_assert_eq(door(), &rs_door_this);
    cr_assert_str_eq(door()->name, RS_REAL_NAME);
    cr_assert_eq((int)door()->precision, RS_REAL_PREC);
    cr_assert_null(rs_door_of(-1));
    cr_assert_null(rs_door_of(RS_PREC_COUNT));
}

/* scenes/lecture.scene: 320 × 240 pixels, 4 objects, 0 lights. */
Test(door, opens_a_scene_file_and_steps_it)
{
    const rs_door *d = door();
    rs_core_source src = {.path = "scenes/lecture.scene"};
    rs_error e;
    rs_core *c = d->open(&src, rs_reading_fixed(), RS_FORMULA_STABLE, NULL, &e);
    cr_assert_not_null(c, "%s", e.msg);
    const rs_core_state *s = d->state(c);
    cr_assert_eq(s->Tx, 320);
    cr_assert_eq(s->Ty, 240);
    cr_assert_str_eq(s->file, "scenes/lecture.scene");
    cr_assert_eq(s->pos, 0);
    cr_assert_eq(s->progress.x, -1);

    rs_action over = {.kind = RS_ACT_STEP_OVER};
    cr_assert_eq(d->apply(c, &over), RS_OK);
    cr_assert_eq(s->pos, d->pixel_end(c, 0, 0), "the state follows the action");
    cr_assert_eq(s->progress.x, 0);
    cr_assert(s->progress.written);
    cr_assert_eq(d->pixel_at(c, s->pos - 1), 0);

    rs_action to = {.kind = RS_ACT_RUN_TO_PIXEL, .x = 5, .y = 7};
    cr_assert_eq(d->apply(c, &to), RS_OK);
    cr_assert_eq(s->pos, d->pixel_end(c, 5, 7));
    cr_assert_eq(d->pixel_end(c, 5, 7) - d->pixel_begin(c, 5, 7), d->pixel_steps(c, 5, 7));

    d->seek(c, 0);
    cr_assert_eq(s->pos, 0);

    static rs_snap snap;
    cr_assert_eq(d->fill(&snap, c, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(snap.scene->cam.VV.x, -4, "VV = Pa − Po = (−4, −2, −10)");
    rs_snap_free(&snap);
    d->close(c);
}

Test(door, opens_scene_text_and_says_where_it_is_wrong)
{
    const rs_door *d = door();
    static const char bad[] = "observer 0 0 5\ntarget 0 0 0 0\n";
    rs_core_source src = {.text = bad, .len = sizeof bad - 1, .file = "lesson.lua"};
    rs_error e;
    cr_assert_null(d->open(&src, rs_reading_fixed(), RS_FORMULA_STABLE, NULL, &e));
    cr_assert_str_eq(e.file, "lesson.lua");
    cr_assert_eq(e.line, 2);
}
