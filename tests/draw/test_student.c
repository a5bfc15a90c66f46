/*
 * test_student.c — a student's divergences found by pixel (draw/student.h):
 * the camera's apart, the pixels by scan order on a 10-pixel row, the next
 * one after any pixel, round to the first after the last, and its rank.
 */
#include <criterion/criterion.h>

#include "draw/student.h"

/* the camera, then pixels (3, 0), (9, 0), (0, 2) of a 10 × 4 screen */
static const rs_student_div divs[] = {
    {.x = -1, .y = -1, .name = "DXTV"},
    {.x = 3, .y = 0, .name = "V"},
    {.x = 9, .y = 0, .name = "V"},
    {.x = 0, .y = 2, .name = "V"},
};
static const rs_student_view with_cam = {"a.c", 4, divs, 10};
static const rs_student_view no_cam = {"a.c", 3, divs + 1, 10};

Test(student, camera_apart)
{
    cr_expect_eq(rs_student_camera(&with_cam), &divs[0]);
    cr_expect_null(rs_student_camera(&no_cam));
    cr_expect_eq(rs_student_pixels(&with_cam), 3);
    cr_expect_eq(rs_student_pixels(&no_cam), 3);
    cr_expect_eq(rs_student_pixels(NULL), 0);
}

Test(student, at_a_pixel)
{
    cr_expect_eq(rs_student_at(&with_cam, 3, 0), &divs[1]);
    cr_expect_eq(rs_student_at(&with_cam, 9, 0), &divs[2]);
    cr_expect_eq(rs_student_at(&with_cam, 0, 2), &divs[3]);
    cr_expect_eq(rs_student_at(&no_cam, 0, 2), &divs[3]);
    /* pixels that agree, and the camera's place, which is no pixel */
    cr_expect_null(rs_student_at(&with_cam, 4, 0));
    cr_expect_null(rs_student_at(&with_cam, 0, 1)); /* scan position 10, beside (9, 0)'s 9 */
    cr_expect_null(rs_student_at(&with_cam, -1, -1));
    cr_expect_null(rs_student_at(NULL, 3, 0));
}

Test(student, next_in_scan_order)
{
    int rank = 0;
    cr_expect_eq(rs_student_next(&with_cam, -1, 0, &rank), &divs[1]); /* before the first pixel */
    cr_expect_eq(rank, 1);
    cr_expect_eq(rs_student_next(&with_cam, 3, 0, &rank), &divs[2]); /* strictly after */
    cr_expect_eq(rank, 2);
    cr_expect_eq(rs_student_next(&with_cam, 5, 1, &rank), &divs[3]); /* across rows */
    cr_expect_eq(rank, 3);
    cr_expect_eq(rs_student_next(&with_cam, 0, 2, &rank), &divs[1]); /* round to the first */
    cr_expect_eq(rank, 1);
    cr_expect_eq(rs_student_next(&no_cam, 9, 0, &rank), &divs[3]);
    cr_expect_eq(rank, 3);
    const rs_student_view only_cam = {"a.c", 1, divs, 10};
    cr_expect_null(rs_student_next(&only_cam, -1, 0, NULL));
}
