/*
 * test_door_compare.c — the door's function for compare (core/door.h,
 * door_compare.c): a core's whole frame, its colours those of the
 * full-speed render of the same reading and formula, its objects and hit
 * points those of the stepper's trace of each pixel; the core not moved.
 */
#include <criterion/criterion.h>
#include <stdlib.h>
#include <string.h>

#include "core/door.h"
#include "core/real.h"
#include "core/trace_report.h"

static const rs_door *door(void)
{
    const rs_door *d = rs_door_of(RS_REAL_PREC);
    cr_assert_not_null(d, "this precision's door enrolled itself");
    return d;
}

/* A red sphere of radius 1 at the target, 5 away, in a 7 × 5 screen: the
 * middle hits it, the corners miss (test_door_render.c works it out). */
static const char ball[] = "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 7 5\n"
                           "sphere center 0 0 0 radius 1 color 1 0 0\n";

Test(door_compare, the_frame_is_the_renders_and_the_traces)
{
    const rs_door *d = door();
    const rs_core_source src = {.text = ball, .len = strlen(ball), .file = "t.scene"};
    rs_error e;
    const rs_reading r = rs_reading_as_written(); /* incremental, the corner rays */
    rs_core *c = d->open(&src, r, RS_FORMULA_NAIVE, NULL, &e);
    cr_assert_not_null(c, "%s", e.msg);
    const long long pos = d->state(c)->pos;
    uint32_t px[35];
    rs_sample smp[35];
    cr_assert_eq(d->frame_pixels(c, 2, px, smp, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(d->state(c)->pos, pos, "the core does not move");

    rs_shot *s = d->shot_open(&src, &e);
    cr_assert_not_null(s, "%s", e.msg);
    cr_assert_eq(d->shot_camera(s, r, 0, 0, &e), RS_OK);
    cr_assert_eq(d->shot_frame(s, &e), RS_OK);
    cr_assert_eq(d->shot_render(s, RS_FORMULA_NAIVE, 1, NULL), RS_OK);
    const uint32_t *want = d->shot_info(s)->px;
    int hits = 0;
    for (int y = 0; y < 5; y++)
        for (int x = 0; x < 7; x++) {
            const int i = y * 7 + x;
            cr_expect_eq(px[i], want[i], "pixel (%d, %d)'s colour", x, y);
            rs_trace_report t;
            cr_assert_eq(d->trace_pixel(c, x, y, 6, &t, &e), RS_OK);
            cr_expect_eq(smp[i].object, t.winner, "pixel (%d, %d)'s object", x, y);
            if (t.winner >= 0) {
                const rs_tvec X = t.objects[t.winner].point;
                cr_expect(smp[i].X[0][0] == X.x.hi && smp[i].X[0][1] == X.x.lo &&
                              smp[i].X[1][0] == X.y.hi && smp[i].X[1][1] == X.y.lo &&
                              smp[i].X[2][0] == X.z.hi && smp[i].X[2][1] == X.z.lo,
                          "pixel (%d, %d)'s hit point, to the last bit", x, y);
                hits++;
            }
            d->trace_free(&t);
        }
    cr_expect(hits > 0 && hits < 35, "%d of 35 pixels hit the ball: some, not all", hits);
    cr_expect_eq(smp[0].object, -1, "a corner misses");
    d->shot_close(s);
    d->close(c);
}
