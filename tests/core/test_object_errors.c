/*
 * test_object_errors.c — bad object data in a scene gives file:line:col
 * errors that point at the attribute at fault.
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/scene.h"

#define CAMERA "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 8 6\n"

static void expect_error(const char *text, int line, int col, const char *needle)
{
    rs_scene s;
    rs_error e;
    char msg[900];
    cr_assert_eq(rs_scene_parse(&s, text, strlen(text), "bad.scene", &e), RS_ERR_PARSE,
                 "accepted: %s", text);
    rs_error_format(&e, msg, sizeof msg);
    cr_expect_eq(e.line, line, "%s", msg);
    cr_expect_eq(e.col, col, "%s", msg);
    cr_expect(strncmp(msg, "bad.scene:", 10) == 0, "%s", msg);
    cr_expect(strstr(msg, needle) != NULL, "'%s' lacks '%s'", msg, needle);
}

Test(object_errors, each_kind_points_at_its_attribute)
{
    /*                     col: 1234567890123456789012345678 */
    expect_error(CAMERA "sphere center 0 0 0 radius -1\n", 5, 21, "radius");
    expect_error(CAMERA "plane point 0 0 0 normal 0 0 0\n", 5, 19, "normal");
    expect_error(CAMERA "disk center 0 0 0 normal 0 1 0 radius 0\n", 5, 32, "radius");
    expect_error(CAMERA "triangle a 0 0 0 b 1 1 1 c 2 2 2\n", 5, 26, "collinear");
    expect_error(CAMERA "box min 0 0 0 max 1 0 1\n", 5, 15, "min.y (0) must be less than max.y");
    expect_error(CAMERA "torus center 0 0 0 axis 0 1 0 major 1 minor 2\n", 5, 39, "minor");
    expect_error(CAMERA "cylinder base 0 0 0 axis 0 0 0 radius 1 height 1\n", 5, 21, "axis");
}
