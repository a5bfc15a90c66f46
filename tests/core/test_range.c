/*
 * test_range.c — marks and ranges of the scan as stepper positions (range.c).
 *
 * The scene is the lecture's 16 × 12 one: four objects (the ground and three
 * spheres), so a pixel takes 4 + 3 = 7 sub-steps (build V, test 0…3,
 * choose, write) and pixel (x, y) is written at position (16·y + x + 1)·7.
 * The positions below are worked from that by hand.
 */
#include <criterion/criterion.h>
#include <stdlib.h>

#include "core/range.h"
#include "core/scene.h"

static rs_scene scene;
static rs_stepper st;

static void setup(void)
{
    rs_error e;
    cr_assert_eq(rs_scene_load(&scene, "scenes/lecture-16x12.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
}

static void teardown(void)
{
    rs_stepper_free(&st);
    rs_scene_free(&scene);
}

TestSuite(range, .init = setup, .fini = teardown);

static long long pos_of(const char *text)
{
    rs_mark m;
    rs_error e;
    long long p = -1;
    cr_assert_eq(rs_mark_parse(text, strlen(text), &m, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_mark_pos(&st, &m, &p, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(st.pos, p, "the stepper is left at the mark");
    return p;
}

Test(range, marks_are_positions)
{
    cr_expect_eq(pos_of("0,0"), 7);
    cr_expect_eq(pos_of("5,3"), (16 * 3 + 5 + 1) * 7);   /* 378 */
    cr_expect_eq(pos_of("0,0:1"), 1);                    /* V built */
    cr_expect_eq(pos_of("1,0:2"), 9);                    /* pixel (1, 0) starts at 7: V, object 0 */
    cr_expect_eq(pos_of("0,1:7"), 17 * 7);               /* all seven: written */
    cr_expect_eq(pos_of("15,11"), 16 * 12 * 7);          /* the frame's end */
    int x, y;
    pos_of("1,0:2");
    rs_stepper_current(&st, &x, &y);
    cr_expect(x == 1 && y == 0);
    cr_expect_eq(st.k, 1, "object 0 tested, object 1 next");
}

Test(range, bad_marks)
{
    rs_mark m;
    rs_error e;
    const char *bad[] = {"", "5", "5,", ",3", "5,3:", "5,3:0", "5,3:x", "-1,3", "5;3", "5,3,1",
                         "1234567890,1"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++)
        cr_expect_eq(rs_mark_parse(bad[i], strlen(bad[i]), &m, &e), RS_ERR_USAGE, "'%s'", bad[i]);
    long long p;
    cr_assert_eq(rs_mark_parse("16,0", 4, &m, &e), RS_OK);
    cr_expect_eq(rs_mark_pos(&st, &m, &p, &e), RS_ERR_USAGE);
    cr_expect_str_eq(e.msg, "pixel (16, 0) is off the screen (x in 0..15, y in 0..11)");
    cr_assert_eq(rs_mark_parse("5,3:8", 5, &m, &e), RS_OK);
    cr_expect_eq(rs_mark_pos(&st, &m, &p, &e), RS_ERR_USAGE);
    cr_expect_str_eq(e.msg, "pixel (5, 3) has 7 sub-steps, not 8");
    cr_assert_eq(rs_mark_parse("15,11:8", 7, &m, &e), RS_OK);
    cr_expect_eq(rs_mark_pos(&st, &m, &p, &e), RS_ERR_USAGE, "the last pixel too");
}

static long positions(const char *range, rs_every every, long long **p)
{
    rs_mark a, b;
    rs_error e;
    long long pa, pb;
    long n = 0;
    cr_assert_eq(rs_range_parse(range, &a, &b, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_mark_pos(&st, &a, &pa, &e), RS_OK);
    cr_assert_eq(rs_mark_pos(&st, &b, &pb, &e), RS_OK);
    cr_assert_eq(rs_range_positions(&st, pa, pb, every, p, &n, &e), RS_OK, "%s", e.msg);
    return n;
}

Test(range, ranges)
{
    long long *p;
    long n = positions("0,0..3,0", RS_EVERY_PIXEL, &p);
    cr_expect_eq(n, 4);
    for (long i = 0; i < n && i < 4; i++)
        cr_expect_eq(p[i], 7 * (i + 1));
    free(p);

    n = positions("1,0:1..1,0:7", RS_EVERY_SUB, &p); /* pixel (1, 0) sub-step by sub-step */
    cr_expect_eq(n, 7);
    for (long i = 0; i < n && i < 7; i++)
        cr_expect_eq(p[i], 8 + i);
    free(p);

    n = positions("0,0..15,1", RS_EVERY_ROW, &p); /* the first pixel, then each row's end */
    cr_expect_eq(n, 3);
    cr_expect(n == 3 && p[0] == 7 && p[1] == 112 && p[2] == 224);
    free(p);

    n = positions("5,3..5,3", RS_EVERY_PIXEL, &p);
    cr_expect(n == 1 && p[0] == 378);
    free(p);

    rs_mark a, b;
    rs_error e;
    cr_expect_eq(rs_range_parse("3,0-5,0", &a, &b, &e), RS_ERR_USAGE);
    cr_expect_eq(rs_range_positions(&st, 20, 10, RS_EVERY_SUB, &p, &n, &e), RS_ERR_USAGE);
    cr_expect_eq(rs_every_parse("row"), RS_EVERY_ROW);
    cr_expect_eq(rs_every_parse("frame"), -1);
}
