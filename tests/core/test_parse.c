/*
 * test_parse.c — tests for the scene parser (core/parse*.c) and core/lexer.c: the scene format.
 *
 * Columns are 1-based byte columns, counted by hand in the comment or the
 * string above each expectation.
 */
#include <criterion/criterion.h>
#include <errno.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/scene.h"
#include "prec.h"

/* The four required statements, lines 1 to 4. */
#define CAMERA "observer 0 1 10\ntarget 0 1 0\nangle 60\nscreen 32 24\n"

static rs_status parse(rs_scene *s, const char *text, rs_error *e)
{
    return rs_scene_parse(s, text, strlen(text), "t.scene", e);
}

/* Expected values are the literals' text read as the parser reads it, so
 * they are exact in every precision (0.1 in long double is not (real)0.1). */
#define expect_vec(v, X, Y, Z)                                                                  \
    do {                                                                                        \
        cr_expect_eq((v).x, R(#X), "%s.x = %Lg", #v, (long double)(v).x);                       \
        cr_expect_eq((v).y, R(#Y), "%s.y = %Lg", #v, (long double)(v).y);                       \
        cr_expect_eq((v).z, R(#Z), "%s.z = %Lg", #v, (long double)(v).z);                       \
    } while (0)
#define expect_color(c, Rc, Gc, Bc)                                                             \
    do {                                                                                        \
        cr_expect_eq((c).r, R(#Rc));                                                            \
        cr_expect_eq((c).g, R(#Gc));                                                            \
        cr_expect_eq((c).b, R(#Bc));                                                            \
    } while (0)

/* A scene that failed must hold nothing to free. */
/* Two cameras, or two objects, hold the same values (not memcmp: see
 * same_reals in prec.h). */
static int same_camera(const rs_camera_data *a, const rs_camera_data *b)
{
    return same_reals(&a->Po, &b->Po, sizeof a->Po) && same_reals(&a->Pa, &b->Pa, sizeof a->Pa) &&
           a->alpha == b->alpha && a->Tx == b->Tx && a->Ty == b->Ty &&
           same_reals(&a->UP, &b->UP, sizeof a->UP);
}

static int same_object(const rs_object *a, const rs_object *b)
{
    return a->kind == b->kind && same_reals(&a->color, &b->color, sizeof a->color) &&
           same_reals(&a->mat, &b->mat, sizeof a->mat) && a->line == b->line &&
           memcmp(a->mat_col, b->mat_col, sizeof a->mat_col) == 0 && a->checker == b->checker &&
           same_reals(&a->color2, &b->color2, sizeof a->color2) && a->square == b->square &&
           same_reals(&a->u, &b->u, sizeof a->u);
}

static void expect_empty(const rs_scene *s)
{
    cr_expect_null(s->objects);
    cr_expect_null(s->lights);
    cr_expect_eq(s->nobjects, 0);
    cr_expect_eq(s->nlights, 0);
}

/* Parses text, which must fail at line:col with exactly msg. */
static void expect_error(const char *text, int line, int col, const char *msg)
{
    rs_scene s;
    rs_error e;
    memset(&e, 0, sizeof e);
    cr_assert_eq(parse(&s, text, &e), RS_ERR_PARSE, "accepted: %s", text);
    cr_expect_str_eq(e.file, "t.scene");
    cr_expect_eq(e.line, line, "line %d, want %d for: %s (%s)", e.line, line, text, e.msg);
    cr_expect_eq(e.col, col, "col %d, want %d for: %s (%s)", e.col, col, text, e.msg);
    if (msg)
        cr_expect_str_eq(e.msg, msg);
    cr_expect_null(strchr(e.msg, '\n'), "message is not one line: %s", e.msg);
    expect_empty(&s);
}

/* The default scene, value for value, as the file writes it. */
Test(parse, lecture_scene_exact_values)
{
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_load(&s, "scenes/lecture.scene", &e), RS_OK, "%s", e.msg);
    cr_expect_str_eq(s.file, "scenes/lecture.scene");
    expect_vec(s.camera.Po, 4, 3, 10);
    expect_vec(s.camera.Pa, 0, 1, 0);
    cr_expect_eq(s.camera.alpha, 60);
    cr_expect_eq(s.camera.Tx, 320);
    cr_expect_eq(s.camera.Ty, 240);
    expect_vec(s.camera.UP, 0, 1, 0);
    expect_color(s.background, 0.10, 0.10, 0.14);
    cr_expect_eq(s.lines.observer, 10);
    cr_expect_eq(s.lines.target, 11);
    cr_expect_eq(s.lines.angle, 12);
    cr_expect_eq(s.lines.screen, 13);
    cr_expect_eq(s.lines.up, 14);

    cr_assert_eq(s.nobjects, 4);
    const rs_object *o = s.objects;
    cr_expect_eq(o[0].kind, RS_PLANE);
    cr_expect_eq(o[0].line, 19);
    expect_vec(o[0].u.plane.point, 0, 0, 0);
    expect_vec(o[0].u.plane.normal, 0, 1, 0);
    expect_color(o[0].color, 0.55, 0.55, 0.55);

    /* Okabe-Ito: #E69F00, #56B4E9, #009E73 with each byte divided by 255. */
    cr_expect_eq(o[1].kind, RS_SPHERE);
    cr_expect_eq(o[1].line, 22);
    expect_vec(o[1].u.sphere.center, 0, 1, 0);
    cr_expect_eq(o[1].u.sphere.radius, 1);
    expect_color(o[1].color, 0.902, 0.624, 0.000);
    expect_vec(o[2].u.sphere.center, -2.5, 0.75, -1.5);
    cr_expect_eq(o[2].u.sphere.radius, 0.75);
    expect_color(o[2].color, 0.337, 0.706, 0.914);
    expect_vec(o[3].u.sphere.center, 2, 0.5, 1.5);
    cr_expect_eq(o[3].u.sphere.radius, 0.5);
    expect_color(o[3].color, 0.000, 0.620, 0.451);

    cr_assert_eq(s.nlights, 1);
    expect_vec(s.lights[0].position, 5, 8, 6);
    expect_color(s.lights[0].color, 1, 1, 1);
    cr_expect_eq(s.lights[0].line, 26);
    rs_scene_free(&s);
    expect_empty(&s);
}

/* The stepping scene is the default one with only the screen changed. */
Test(parse, lecture_16x12_is_the_lecture_scene_on_a_small_screen)
{
    rs_scene a, b;
    rs_error e;
    cr_assert_eq(rs_scene_load(&a, "scenes/lecture.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_scene_load(&b, "scenes/lecture-16x12.scene", &e), RS_OK, "%s", e.msg);
    cr_expect_eq(b.camera.Tx, 16);
    cr_expect_eq(b.camera.Ty, 12);
    b.camera.Tx = a.camera.Tx;
    b.camera.Ty = a.camera.Ty;
    cr_expect(same_camera(&a.camera, &b.camera));
    cr_expect(same_reals(&a.background, &b.background, sizeof a.background));
    cr_assert_eq(a.nobjects, b.nobjects);
    for (int i = 0; i < a.nobjects; i++) {
        b.objects[i].line = a.objects[i].line; /* the header comment differs by a line */
        cr_expect(same_object(&a.objects[i], &b.objects[i]), "object %d", i);
    }
    rs_scene_free(&a);
    rs_scene_free(&b);
}

/* Why the example scenes exist: with Po off every axis DXTF has a z
 * component (so the row-reset slip shows); with Po on the z axis, looking
 * along −z with UP = y, DXTV = VV × UP / |VV × UP| = (1, 0, 0) exactly. */
Test(parse, example_scenes_show_the_row_reset_slip_or_not)
{
    rs_scene s;
    rs_error e;
    rs_camera c;
    cr_assert_eq(rs_scene_load(&s, "scenes/lecture.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_scene_camera(&s, rs_reading_fixed(), &c, &e), RS_OK, "%s", e.msg);
    cr_expect_neq(c.DXTF.z, 0);
    rs_scene_free(&s);

    cr_assert_eq(rs_scene_load(&s, "scenes/axis.scene", &e), RS_OK, "%s", e.msg);
    cr_expect_eq(s.camera.Po.x, 0);
    cr_expect_eq(s.camera.Po.y, s.camera.Pa.y);
    cr_assert_eq(rs_scene_camera(&s, rs_reading_fixed(), &c, &e), RS_OK, "%s", e.msg);
    cr_expect_gt(c.DXTF.x, 0);
    cr_expect_eq(c.DXTF.y, 0);
    cr_expect_eq(c.DXTF.z, 0);
    rs_scene_free(&s);

    cr_assert_eq(rs_scene_load(&s, "scenes/square.scene", &e), RS_OK, "%s", e.msg);
    cr_expect_eq(s.camera.Tx, s.camera.Ty);
    rs_scene_free(&s);
}

/* shapes.scene holds the ground and one object of every kind, in table order. */
Test(parse, shapes_scene_has_every_kind)
{
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_load(&s, "scenes/shapes.scene", &e), RS_OK, "%s", e.msg);
    const rs_kind want[] = {RS_PLANE, RS_SPHERE, RS_BOX, RS_CYLINDER, RS_CONE,
                            RS_TRIANGLE, RS_DISK, RS_TORUS};
    cr_assert_eq(s.nobjects, 8);
    for (int i = 0; i < 8; i++)
        cr_expect_eq(s.objects[i].kind, want[i], "object %d", i);
    cr_expect_eq(s.objects[7].u.torus.major, R("1.2"));
    cr_expect_eq(s.objects[7].u.torus.minor, R("0.4"));
    rs_scene_free(&s);
}

/* Attributes in any order give the same object; colour defaults to white. */
Test(parse, attributes_in_any_order)
{
    rs_scene a, b;
    rs_error e;
    cr_assert_eq(parse(&a, CAMERA "sphere center 1 2 3 radius 0.5 color 0 0.5 1\n", &e), RS_OK,
                 "%s", e.msg);
    cr_assert_eq(parse(&b, CAMERA "sphere color 0 0.5 1 radius 0.5 center 1 2 3\n", &e), RS_OK,
                 "%s", e.msg);
    cr_assert_eq(a.nobjects, 1);
    cr_assert_eq(b.nobjects, 1);
    expect_vec(b.objects[0].u.sphere.center, 1, 2, 3);
    cr_expect_eq(b.objects[0].u.sphere.radius, 0.5);
    expect_color(b.objects[0].color, 0, 0.5, 1);
    cr_expect(same_object(&a.objects[0], &b.objects[0]));
    rs_scene_free(&a);
    rs_scene_free(&b);

    cr_assert_eq(parse(&a, CAMERA "plane normal 0 2 0 point 0 -1 0\n"
                              "light color 0.5 0.5 0.5 position 1 2 3\nlight position 0 9 0\n",
                       &e), RS_OK, "%s", e.msg);
    cr_assert_eq(a.nobjects, 1);
    expect_color(a.objects[0].color, 1, 1, 1);
    expect_vec(a.objects[0].u.plane.point, 0, -1, 0);
    expect_vec(a.objects[0].u.plane.normal, 0, 1, 0); /* made unit by plane's check */
    cr_assert_eq(a.nlights, 2);
    expect_vec(a.lights[0].position, 1, 2, 3);
    expect_color(a.lights[0].color, 0.5, 0.5, 0.5);
    expect_color(a.lights[1].color, 1, 1, 1);
    rs_scene_free(&a);
}

/* Defaults: UP = (0,1,0), black background, up's line 0 when absent; the
 * camera statements may come in any order and anywhere in the file. */
Test(parse, defaults_and_statement_order)
{
    rs_scene s;
    rs_error e;
    cr_assert_eq(parse(&s, "screen 4 3\nsphere center 0 0 0 radius 1\nangle 45\n"
                           "target 1 2 3\nobserver -1 -2 -3\n", &e), RS_OK, "%s", e.msg);
    expect_vec(s.camera.UP, 0, 1, 0);
    expect_color(s.background, 0, 0, 0);
    expect_vec(s.camera.Po, -1, -2, -3);
    expect_vec(s.camera.Pa, 1, 2, 3);
    cr_expect_eq(s.lines.screen, 1);
    cr_expect_eq(s.lines.angle, 3);
    cr_expect_eq(s.lines.target, 4);
    cr_expect_eq(s.lines.observer, 5);
    cr_expect_eq(s.lines.up, 0);
    cr_expect_eq(s.nlights, 0);
    cr_expect_null(s.lights);
    rs_scene_free(&s);
}

/* Comments, blank lines, tabs, CRLF line ends, a `#` glued to a word, and
 * a last line with no newline. */
Test(parse, comments_and_blank_lines)
{
    rs_scene s;
    rs_error e;
    const char *text = "# a scene\n"
                       "\n"
                       "   \t  \n"
                       "   # indented comment\n"
                       "observer 0 1 10   # Po\n"
                       "target\t0 1 0\r\n"
                       "angle 60#no space before the comment\n"
                       "\tscreen   32\t24\n"
                       "\n"
                       "up 0 0 1 # a tilted UP\n"
                       "sphere center 0 0 0 radius 2";
    cr_assert_eq(parse(&s, text, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(s.camera.alpha, 60);
    cr_expect_eq(s.camera.Tx, 32);
    cr_expect_eq(s.camera.Ty, 24);
    expect_vec(s.camera.UP, 0, 0, 1);
    cr_expect_eq(s.lines.observer, 5);
    cr_expect_eq(s.lines.target, 6);
    cr_expect_eq(s.lines.angle, 7);
    cr_expect_eq(s.lines.screen, 8);
    cr_expect_eq(s.lines.up, 10);
    cr_assert_eq(s.nobjects, 1);
    cr_expect_eq(s.objects[0].line, 11);
    cr_expect_eq(s.objects[0].u.sphere.radius, 2);
    rs_scene_free(&s);
}

/* Number syntax: signs, a point on either side, exponents. */
Test(parse, number_syntax)
{
    rs_scene s;
    rs_error e;
    cr_assert_eq(parse(&s, CAMERA "sphere center +1.5 -.25 3. radius 2.5e-1\n"
                                  "sphere center 1E2 -0 0e-99999 radius 1e+1\n", &e), RS_OK, "%s",
                 e.msg);
    expect_vec(s.objects[0].u.sphere.center, 1.5, -0.25, 3);
    cr_expect_eq(s.objects[0].u.sphere.radius, 0.25);
    expect_vec(s.objects[1].u.sphere.center, 100, 0, 0); /* 0e-99999 is 0, not an underflow */
    cr_expect_eq(s.objects[1].u.sphere.radius, 10);
    rs_scene_free(&s);
}

/* Each error at the line and column of the word at fault, with its message.
 * CAMERA fills lines 1-4, so the statement under test is on line 5. */
Test(parse, errors_with_line_and_column)
{
    expect_error(CAMERA "sphre center 0 0 0 radius 1\n", 5, 1,
                 "unknown statement 'sphre' (did you mean 'sphere'?)");
    expect_error(CAMERA "  Sphere center 0 0 0 radius 1\n", 5, 3,
                 "unknown statement 'Sphere' (did you mean 'sphere'?)");
    expect_error(CAMERA "ligth position 0 0 0\n", 5, 1,
                 "unknown statement 'ligth' (did you mean 'light'?)");
    expect_error(CAMERA "sphere center 0 0 0\n", 5, 1, "sphere: missing attribute 'radius'");
    expect_error(CAMERA "light color 1 1 1\n", 5, 1, "light: missing attribute 'position'");
    /*                   123456789012345678901234567 */
    expect_error(CAMERA "sphere center 0 0 0 radius abc\n", 5, 28,
                 "expected a number after 'radius', found 'abc'");
    expect_error(CAMERA "sphere center 0 0 0 radius\n", 5, 27,
                 "expected a number after 'radius', found the end of the line");
    expect_error(CAMERA "sphere center 0 0\n", 5, 18,
                 "expected 3 numbers after 'center' (X Y Z), found the end of the line");
    expect_error(CAMERA "sphere center 0 0 # z forgotten\n", 5, 18,
                 "expected 3 numbers after 'center' (X Y Z), found the end of the line");
    expect_error(CAMERA "sphere center 0 0 radius 1\n", 5, 19,
                 "expected 3 numbers after 'center' (X Y Z), found 'radius'");
    expect_error(CAMERA "sphere center 0x10 0 0 radius 1\n", 5, 15,
                 "expected 3 numbers after 'center' (X Y Z), found '0x10'");
    expect_error(CAMERA "sphere center 0 0 0 center 1 1 1 radius 1\n", 5, 21,
                 "sphere: attribute 'center' given twice");
    expect_error(CAMERA "sphere center 0 0 0 raduis 1\n", 5, 21,
                 "sphere: unknown attribute 'raduis' (did you mean 'radius'?)");
    expect_error(CAMERA "sphere center 0 0 0 size 1\n", 5, 21,
                 "sphere: unknown attribute 'size' (the attributes are center, radius, color, diffuse, specular, shininess, reflect, transmit, ior, checker, square)");
    /* One-letter names: "d" is as near to "a" as anything, so no suggestion. */
    expect_error(CAMERA "triangle a 0 0 0 b 1 0 0 d 0 1 0\n", 5, 26,
                 "triangle: unknown attribute 'd' (the attributes are a, b, c, color, diffuse, specular, shininess, reflect, transmit, ior, checker, square)");
    expect_error(CAMERA "sphere center 0 0 0 radius 1 2\n", 5, 30,
                 "sphere: expected an attribute name (center, radius, color, diffuse, specular, shininess, reflect, transmit, ior, checker, square), found the number '2'");
    expect_error("observer 0 1 10 foo\n", 1, 17, "unexpected 'foo' after the statement");
    expect_error("angle 60 70\n", 1, 10, "unexpected '70' after the statement");
    expect_error("frobnicate 1 2 3\n", 1, 1, NULL);
    expect_error("0 0 1\n", 1, 1,
                 "expected a statement name, found the number '0' (a statement fits on one line)");
    /*            1234567890123 */
    expect_error("screen 320.5 240\n", 1, 8, "screen: Tx must be a whole number");
    expect_error("screen 320 2.4e2\n", 1, 12, "screen: Ty must be a whole number");
    expect_error("screen 320\n", 1, 11,
                 "expected 2 whole numbers after 'screen' (Tx Ty), found the end of the line");
    expect_error("screen wide 240\n", 1, 8,
                 "expected 2 whole numbers after 'screen' (Tx Ty), found 'wide'");
    expect_error("screen 99999999999 240\n", 1, 8,
                 "screen: Tx = 99999999999 is out of range (a screen has 1..16384 pixels a side)");
    expect_error("angle\n", 1, 6, "expected a number after 'angle', found the end of the line");
    /* A tab is one byte, so one column. */
    expect_error("sphere\tcenter 0 0 0\tradius x\n", 1, 28,
                 "expected a number after 'radius', found 'x'");
}

/* The kind's own check is reported at the attribute it names. */
Test(parse, kind_validation_points_at_the_attribute)
{
    /*                   123456789012345678901 */
    expect_error(CAMERA "sphere center 0 0 0 radius -1\n", 5, 21, NULL);
    expect_error(CAMERA "sphere radius 0 center 0 0 0\n", 5, 8, NULL);
    expect_error(CAMERA "plane point 0 0 0 normal 0 0 0\n", 5, 19, NULL);
    expect_error(CAMERA "plane normal 0 0 0 point 0 0 0 color 1 1 1\n", 5, 7, NULL);
}

/* Colours are 0..1; a 0..255 value gets the division that would fix it. */
Test(parse, colour_out_of_range)
{
    /*                   1234567890123456789012345678901234567
     *                   light position 0 0 0 color 1 1 1.5   */
    expect_error(CAMERA "sphere center 0 0 0 radius 1 color 230 0 0\n", 5, 36,
                 "'color' value 230 is outside 0..1 (for 0..255 values, divide by 255: "
                 "230/255 = 0.902)");
    expect_error(CAMERA "light position 0 0 0 color 1 1 1.5\n", 5, 32,
                 "'color' value 1.5 is outside 0..1 (each of R G B is 0..1)");
    expect_error(CAMERA "light position 0 0 0 color 0 2 0\n", 5, 30,
                 "'color' value 2 is outside 0..1 (for 0..255 values, divide by 255: "
                 "2/255 = 0.008)");
    expect_error("background 0.5 -0.1 0\n", 1, 16,
                 "'background' value -0.1 is outside 0..1 (each of R G B is 0..1)");
    expect_error("background 0 0 1000\n", 1, 16,
                 "'background' value 1000 is outside 0..1 (each of R G B is 0..1)");
}

/* NaN and infinity are refused where they are written, in any spelling;
 * so is a decimal too large for `real`. */
Test(parse, nan_and_inf_rejected)
{
    expect_error("angle nan\n", 1, 7, "non-finite number 'nan'");
    expect_error("angle NaN\n", 1, 7, "non-finite number 'NaN'");
    expect_error("observer 0 -inf 0\n", 1, 12, "non-finite number '-inf'");
    expect_error("target +Infinity 0 0\n", 1, 8, "non-finite number '+Infinity'");
    expect_error("screen INF 3\n", 1, 8, "non-finite number 'INF'");
    expect_error(CAMERA "sphere center 0 0 0 radius 1 color nan 0 0\n", 5, 36,
                 "non-finite number 'nan'");
    /* the message names this precision's limit: test_hard.c checks it in each */
    expect_error(CAMERA "sphere center 0 0 0 radius 1e99999\n", 5, 28, NULL);
    expect_error("angle nanx\n", 1, 7, "expected a number after 'angle', found 'nanx'");
}

/* Each required statement is named with its meaning and an example. */
Test(parse, missing_statements)
{
    expect_error("", 0, 0,
                 "missing 'observer' statement (Po, the observer position), e.g. observer 0 1 10");
    expect_error("# only a comment\n\n", 0, 0, NULL);
    expect_error("observer 0 1 10\nangle 60\nscreen 32 24\n", 0, 0,
                 "missing 'target' statement (Pa, the target position), e.g. target 0 1 0");
    expect_error("observer 0 1 10\ntarget 0 0 0\nscreen 32 24\n", 0, 0,
                 "missing 'angle' statement (alpha, the horizontal viewing angle in degrees), "
                 "e.g. angle 60");
    expect_error("observer 0 1 10\ntarget 0 0 0\nangle 60\n", 0, 0,
                 "missing 'screen' statement (Tx \u00d7 Ty, the physical screen in pixels), "
                 "e.g. screen 320 240");

    rs_scene s;
    rs_error e;
    char buf[600];
    cr_assert_eq(parse(&s, "target 0 0 0\n", &e), RS_ERR_PARSE);
    rs_error_format(&e, buf, sizeof buf);
    cr_expect_str_eq(buf, "t.scene: missing 'observer' statement (Po, the observer position), "
                          "e.g. observer 0 1 10");
}

/* A repeated one-off statement names the line of the first. */
Test(parse, duplicate_camera_statements)
{
    expect_error(CAMERA "observer 1 2 3\n", 5, 1,
                 "duplicate 'observer' statement (the first is on line 1)");
    expect_error(CAMERA "\n  target 1 2 3\n", 6, 3,
                 "duplicate 'target' statement (the first is on line 2)");
    expect_error(CAMERA "angle 30\n", 5, 1, "duplicate 'angle' statement (the first is on line 3)");
    expect_error(CAMERA "screen 8 8\n", 5, 1,
                 "duplicate 'screen' statement (the first is on line 4)");
    expect_error("up 0 1 0\n" CAMERA "up 0 0 1\n", 6, 1,
                 "duplicate 'up' statement (the first is on line 1)");
    expect_error(CAMERA "background 0 0 0\nbackground 1 1 1\n", 6, 1,
                 "duplicate 'background' statement (the first is on line 5)");
}

/* rs_error_format gives the file:line:col: prefix that editors jump to. */
Test(parse, formatted_message)
{
    rs_scene s;
    rs_error e;
    char buf[600];
    cr_assert_eq(parse(&s, CAMERA "sphere center 0 0 0 radius abc\n", &e), RS_ERR_PARSE);
    rs_error_format(&e, buf, sizeof buf);
    cr_expect_str_eq(buf, "t.scene:5:28: expected a number after 'radius', found 'abc'");
}

/* Geometry the camera cannot use still parses: the camera check explains it
 * later, at the statement's line. */
Test(parse, camera_geometry_is_not_judged_here)
{
    rs_scene s;
    rs_error e;
    cr_assert_eq(parse(&s, "observer 0 1 0\ntarget 0 1 0\nangle 200\nscreen 0 -3\nup 0 0 0\n",
                       &e), RS_OK, "%s", e.msg);
    cr_expect_eq(s.camera.alpha, 200);
    cr_expect_eq(s.camera.Tx, 0);
    cr_expect_eq(s.camera.Ty, -3);
    cr_expect_eq(s.lines.up, 5);
    rs_scene_free(&s);

    cr_assert_eq(parse(&s, "observer 0 1 10\ntarget 0 1 0\nangle 60\nscreen 0 240\n", &e),
                 RS_OK, "%s", e.msg);
    cr_expect_neq(rs_scene_camera(&s, rs_reading_fixed(), &(rs_camera){0}, &e), RS_OK);
    cr_expect_eq(e.line, 4, "camera error on line %d: %s", e.line, e.msg);
    rs_scene_free(&s);
}

/* The parser reads len bytes and no more: a prefix of a longer string parses
 * as if the rest were not there, and a buffer with no NUL after it is safe
 * (an AddressSanitizer build would catch a read past its end). */
Test(parse, reads_only_len_bytes)
{
    const char *full = CAMERA "sphere center 0 0 0 radius 12345\nsphere bogus\n";
    const char *cut = strstr(full, "2345");
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_parse(&s, full, (size_t)(cut - full), "t.scene", &e), RS_OK, "%s",
                 e.msg);
    cr_assert_eq(s.nobjects, 1);
    cr_expect_eq(s.objects[0].u.sphere.radius, 1);
    rs_scene_free(&s);

    /* A buffer of exactly n bytes, cut inside "angle 60": the angle is 6. */
    const char *src = "observer 0 1 10\ntarget 0 1 0\nscreen 4 4\nangle 60\n";
    size_t n = strlen(src) - 2;
    char *exact = malloc(n);
    memcpy(exact, src, n);
    cr_assert_eq(rs_scene_parse(&s, exact, n, "t.scene", &e), RS_OK, "%s", e.msg);
    cr_expect_eq(s.camera.alpha, 6);
    cr_expect_eq(s.camera.Tx, 4);
    cr_expect_eq(s.nobjects, 0);
    rs_scene_free(&s);
    free(exact);

    /* An error in the part that is cut off is never seen. */
    size_t upto = strlen(full) - strlen("sphere bogus\n");
    cr_expect_eq(rs_scene_parse(&s, full, upto, "t.scene", &e), RS_OK);
    rs_scene_free(&s);
    cr_expect_eq(rs_scene_parse(&s, full, strlen(full), "t.scene", &e), RS_ERR_PARSE);
    cr_expect_eq(e.line, 6);
    cr_expect_eq(e.col, 8);

    /* Zero bytes, even from a NULL pointer, are an empty scene. */
    cr_expect_eq(rs_scene_parse(&s, NULL, 0, "t.scene", &e), RS_ERR_PARSE);
    cr_expect_eq(e.line, 0);
}

/* A NUL or control byte is part of a word: it matches nothing, and shows as
 * "\x00" so the message stays printable. A long word is cut with "...". */
Test(parse, odd_bytes_in_words)
{
    const char text[] = "sph\0re center 0 0 0 radius 1\n";
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_parse(&s, text, sizeof text - 1, "t.scene", &e), RS_ERR_PARSE);
    cr_expect_str_eq(e.msg, "unknown statement 'sph\\x00re' (did you mean 'sphere'?)");

    char line[200];
    memset(line, 'q', 100);
    strcpy(line + 100, " 1 2\n");
    cr_assert_eq(parse(&s, line, &e), RS_ERR_PARSE);
    cr_expect_eq(strncmp(e.msg, "unknown statement 'qqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqq...' "
                                "(the statements are observer, target, angle, screen, up, "
                                "background, ambient, light, effects, sphere, plane",
                         strlen("unknown statement 'qqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqq...' "
                                "(the statements are observer, target, angle, screen, up, "
                                "background, ambient, light, effects, sphere, plane")),
                 0, "%s", e.msg);

    char num[200] = "angle ";
    memset(num + 6, '1', 70);
    strcpy(num + 76, "\n");
    cr_assert_eq(parse(&s, num, &e), RS_ERR_PARSE);
    cr_expect_eq(e.col, 7);
    cr_expect_str_eq(e.msg, "number '1111111111111111111111111111111111111111...' has more than "
                            "63 characters");
}

/* No fixed limit: 1000 spheres and 300 lights, each where it was written. */
Test(parse, arrays_grow_without_limit)
{
    size_t cap = 1 << 17, n = 0;
    char *text = malloc(cap);
    n += (size_t)snprintf(text + n, cap - n, "%s", CAMERA);
    for (int i = 0; i < 1000; i++)
        n += (size_t)snprintf(text + n, cap - n, "sphere center %d 0 0 radius 0.5\n", i);
    for (int i = 0; i < 300; i++)
        n += (size_t)snprintf(text + n, cap - n, "light position 0 %d 0\n", i);
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_parse(&s, text, n, "t.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(s.nobjects, 1000);
    cr_assert_eq(s.nlights, 300);
    for (int i = 0; i < 1000; i++) {
        cr_expect_eq(s.objects[i].u.sphere.center.x, i);
        cr_expect_eq(s.objects[i].line, 5 + i);
    }
    cr_expect_eq(s.lights[299].position.y, 299);
    cr_expect_eq(s.lights[299].line, 1304);
    rs_scene_free(&s);
    expect_empty(&s);

    /* A failure after many objects frees them all (a leak would show under SAN=1). */
    n += (size_t)snprintf(text + n, cap - n, "sphere center 0 0 0\n");
    cr_assert_eq(rs_scene_parse(&s, text, n, "t.scene", &e), RS_ERR_PARSE);
    cr_expect_eq(e.line, 1305);
    expect_empty(&s);
    free(text);
}

/* A file that cannot be read is RS_ERR_IO naming the file and the reason. */
Test(parse, load_errors)
{
    rs_scene s;
    rs_error e;
    char buf[600], want[600];
    cr_assert_eq(rs_scene_load(&s, "scenes/no-such-file.scene", &e), RS_ERR_IO);
    cr_expect_str_eq(e.file, "scenes/no-such-file.scene");
    rs_error_format(&e, buf, sizeof buf);
    snprintf(want, sizeof want, "scenes/no-such-file.scene: cannot read: %s", strerror(ENOENT));
    cr_expect_str_eq(buf, want);
    expect_empty(&s);

    /* only regular files are read: a directory is named as one */
    cr_assert_eq(rs_scene_load(&s, "scenes", &e), RS_ERR_IO);
    cr_expect_str_eq(e.msg, "cannot read: a directory, not a regular file");
    expect_empty(&s);
}

/* A named pipe with no writer: fopen would wait for one for ever (the
 * timeout fails the test then); it is refused at once, and so is a device
 * that never ends. */
Test(parse, load_refuses_a_fifo_and_a_device_at_once, .timeout = 20)
{
    char dir[] = "/tmp/raystep-fifo-XXXXXX", path[64];
    cr_assert_not_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/pipe.scene", dir);
    cr_assert_eq(mkfifo(path, 0600), 0);
    rs_scene s;
    rs_error e;
    cr_expect_eq(rs_scene_load(&s, path, &e), RS_ERR_IO);
    cr_expect_str_eq(e.file, path);
    cr_expect_str_eq(e.msg, "cannot read: a named pipe (FIFO), not a regular file");
    expect_empty(&s);
    cr_expect_eq(rs_scene_load(&s, "/dev/zero", &e), RS_ERR_IO);
    cr_expect_str_eq(e.msg, "cannot read: a device, not a regular file");
    unlink(path);
    rmdir(dir);
}

/* A parse error from a file carries the file's name. */
Test(parse, load_parse_error_names_the_file)
{
    char path[] = "/tmp/raystep-test-XXXXXX";
    int fd = mkstemp(path);
    cr_assert_geq(fd, 0);
    FILE *f = fdopen(fd, "w");
    fputs(CAMERA "sphere center 0 0 0 radius -2\n", f);
    fclose(f);
    rs_scene s;
    rs_error e;
    cr_expect_eq(rs_scene_load(&s, path, &e), RS_ERR_PARSE);
    cr_expect_str_eq(e.file, path);
    cr_expect_eq(e.line, 5);
    cr_expect_eq(e.col, 21);
    remove(path);
}

/* Numbers mean the same whatever the C locale's decimal point is. Runs where
 * a comma-decimal locale is installed; skipped elsewhere. */
Test(parse, numbers_ignore_the_locale)
{
    const char *names[] = {"pt_BR.UTF-8", "pt_BR.utf8", "de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8"};
    const char *got = NULL;
    for (size_t i = 0; i < sizeof names / sizeof names[0] && !got; i++)
        got = setlocale(LC_NUMERIC, names[i]);
    if (!got || strcmp(localeconv()->decimal_point, ",") != 0)
        cr_skip_test("no locale with a decimal comma is installed");
    rs_scene s;
    rs_error e;
    cr_assert_eq(parse(&s, "observer 0.5 1 10\ntarget 0 1 0\nangle 60.25\nscreen 32 24\n", &e),
                 RS_OK, "%s", e.msg);
    cr_expect_eq(s.camera.alpha, 60.25);
    cr_expect_eq(s.camera.Po.x, 0.5);
    rs_scene_free(&s);
    expect_error("angle 60,25\n", 1, 7, "expected a number after 'angle', found '60,25'");
}
