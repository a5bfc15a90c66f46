/*
 * test_compare_diff.c — two readings compared pixel by pixel
 * (base/compare_diff.h): the kinds of every pixel against each pixel's
 * own trace in both readings, the scan for the next differing pixel with
 * and without wrap, and the first quantity that differs at a pixel.
 */
#include <criterion/criterion.h>
#include <string.h>

#include "base/compare_diff.h"
#include "core/trace_report.h"

#define SCENE "scenes/lecture-16x12.scene"

/* The one precision's door this test program links. */
static const rs_door *door(void)
{
    for (int p = 0; p < RS_PREC_COUNT; p++)
        if (rs_door_of(p))
            return rs_door_of(p);
    cr_assert_fail("no door enrolled itself");
    return NULL;
}

static rs_cmp_side side(rs_reading r, rs_formula f)
{
    const rs_core_source src = {.path = SCENE};
    rs_error e;
    rs_cmp_side s = {door(), door()->open(&src, r, f, NULL, &e)};
    cr_assert_not_null(s.core, "%s", e.msg);
    return s;
}

static rs_reading incremental(unsigned errata)
{
    rs_reading r = {errata, RS_STEPPING_INCREMENTAL};
    return r;
}

/* Every pixel's kinds, worked out from the two readings' traces of it (the
 * stepper's own numbers, not the full-speed walk the diff is made from):
 * the colour written, the winner, and its hit point compared bit for bit,
 * both sides being of one precision. */
Test(compare_diff, kinds_are_those_of_the_pixels_traces)
{
    rs_cmp_side a = side(rs_reading_as_written(), RS_FORMULA_STABLE);
    rs_cmp_side b = side(rs_reading_fixed(), RS_FORMULA_STABLE);
    rs_cmp d;
    rs_error e;
    cr_assert_eq(rs_cmp_make(&d, a, b, 2, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(d.Tx, 16);
    cr_assert_eq(d.Ty, 12);
    long long count[RS_CMP_KINDS] = {0}, differ = 0;
    int first = -1;
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 16; x++) {
            rs_trace_report ta, tb;
            cr_assert_eq(a.door->trace_pixel(a.core, x, y, 6, &ta, &e), RS_OK);
            cr_assert_eq(b.door->trace_pixel(b.core, x, y, 6, &tb, &e), RS_OK);
            unsigned k = 0;
            if (ta.color != tb.color)
                k |= RS_CMP_COLOUR;
            if (ta.winner != tb.winner)
                k |= RS_CMP_OBJECT;
            if ((ta.winner >= 0) != (tb.winner >= 0))
                k |= RS_CMP_HIT;
            else if (ta.winner >= 0) {
                const rs_tvec p = ta.objects[ta.winner].point, q = tb.objects[tb.winner].point;
                if (p.x.hi != q.x.hi || p.y.hi != q.y.hi || p.z.hi != q.z.hi || p.x.lo != q.x.lo ||
                    p.y.lo != q.y.lo || p.z.lo != q.z.lo)
                    k |= RS_CMP_POINT;
            }
            a.door->trace_free(&ta);
            b.door->trace_free(&tb);
            cr_expect_eq(rs_cmp_at(&d, x, y), k, "pixel (%d, %d): %u, its traces say %u", x, y,
                         rs_cmp_at(&d, x, y), k);
            for (int i = 0; i < RS_CMP_KINDS; i++)
                count[i] += (k >> i) & 1u;
            differ += k != 0;
            if (k && first < 0)
                first = y * 16 + x;
        }
    for (int i = 0; i < RS_CMP_KINDS; i++)
        cr_expect_eq(d.count[i], count[i], "kind %d", i);
    cr_expect_eq(d.differ, differ);
    cr_assert_gt(count[0], 0, "the lecture as written changes the picture");
    cr_expect_eq(d.first_y * 16 + d.first_x, first);
    cr_expect_eq(rs_cmp_count(&d, RS_CMP_HIT | RS_CMP_POINT), count[2] + count[3],
                 "hit against miss and a moved point never hold together");
    rs_cmp_free(&d);
    a.door->close(a.core);
    b.door->close(b.core);
}

/* A 4 × 3 frame with differences at (1, 0) colour, (3, 1) object and
 * (0, 2) hit: the scan goes row by row, x first. */
static rs_cmp small(unsigned char kind[12])
{
    memset(kind, 0, 12);
    kind[1] = RS_CMP_COLOUR;
    kind[1 * 4 + 3] = RS_CMP_OBJECT | RS_CMP_COLOUR;
    kind[2 * 4 + 0] = RS_CMP_HIT | RS_CMP_OBJECT;
    rs_cmp d = {4, 3, kind, {0}, 3, 1, 0, NULL};
    return d;
}

Test(compare_diff, next_in_scan_order)
{
    unsigned char kind[12];
    const rs_cmp d = small(kind);
    int x, y;
    cr_assert(rs_cmp_next(&d, -1, 0, RS_CMP_ANY, 0, &x, &y));
    cr_expect(x == 1 && y == 0, "the first: (%d, %d)", x, y);
    cr_assert(rs_cmp_next(&d, 1, 0, RS_CMP_ANY, 0, &x, &y));
    cr_expect(x == 3 && y == 1, "after (1, 0): (%d, %d)", x, y);
    cr_assert(rs_cmp_next(&d, 3, 1, RS_CMP_ANY, 0, &x, &y));
    cr_expect(x == 0 && y == 2, "after (3, 1), on the next row: (%d, %d)", x, y);
    cr_expect(!rs_cmp_next(&d, 0, 2, RS_CMP_ANY, 0, &x, &y), "none after the last without wrap");
    cr_assert(rs_cmp_next(&d, 0, 2, RS_CMP_ANY, 1, &x, &y));
    cr_expect(x == 1 && y == 0, "with wrap, from the start again: (%d, %d)", x, y);
    cr_assert(rs_cmp_next(&d, 2, 2, RS_CMP_OBJECT, 1, &x, &y));
    cr_expect(x == 3 && y == 1, "objects only, wrapping past the end: (%d, %d)", x, y);
    cr_assert(rs_cmp_next(&d, 3, 1, RS_CMP_OBJECT, 1, &x, &y));
    cr_expect(x == 0 && y == 2);
    cr_assert(rs_cmp_next(&d, 0, 2, RS_CMP_HIT, 1, &x, &y));
    cr_expect(x == 0 && y == 2, "with wrap, the pixel itself when it is the only one");
    cr_expect(!rs_cmp_next(&d, -1, 0, RS_CMP_POINT, 1, &x, &y), "no point differs");
    cr_expect_eq(rs_cmp_count(&d, RS_CMP_COLOUR), 2);
    cr_expect_eq(rs_cmp_count(&d, RS_CMP_OBJECT | RS_CMP_HIT), 2);
    cr_expect_eq(rs_cmp_at(&d, 3, 1), RS_CMP_OBJECT | RS_CMP_COLOUR);
    cr_expect_eq(rs_cmp_at(&d, 4, 1), 0, "off the screen");
}

/* The row-reset slip ("V.x = VV0.x") acts where a row ends: both readings
 * step incrementally, so row 0's rays are the same and nothing differs
 * there; the camera is the same, so at the next row's first pixel the
 * first quantity that differs is a component of V. */
Test(compare_diff, first_quantity_of_the_row_reset)
{
    rs_cmp_side a = side(incremental(RS_SLIP_ROW_RESET), RS_FORMULA_STABLE);
    rs_cmp_side b = side(incremental(0), RS_FORMULA_STABLE);
    rs_cmp_quantity q;
    rs_error e;
    for (int x = 0; x < 16; x++) {
        cr_assert_eq(rs_cmp_first_quantity(a, b, x, 0, &q, &e), RS_OK, "%s", e.msg);
        cr_expect_str_empty(q.name, "pixel (%d, 0): %s differs", x, q.name);
    }
    cr_assert_eq(rs_cmp_first_quantity(a, b, 0, 1, &q, &e), RS_OK, "%s", e.msg);
    cr_expect(strncmp(q.name, "V.", 2) == 0, "the first to differ at (0, 1): %s", q.name);
    cr_expect_str_neq(q.left, q.right);
    cr_expect_eq(rs_cmp_first_quantity(a, b, 16, 0, &q, &e), RS_ERR_USAGE, "off the screen");
    a.door->close(a.core);
    b.door->close(b.core);
}

/* The upside-down slip builds DYTV = VV × DXTV where the fix builds
 * DXTV × VV: the data, VV and DXTV agree, and DYTV.x is the first of the
 * camera's quantities to differ, its sign turned. A pixel's own first
 * difference is then its ray, V = VV0 + x·DXTF + y·DYTF, which both
 * readings' traces give: not the camera again. */
Test(compare_diff, the_cameras_first_quantity_and_the_pixels)
{
    rs_reading r = rs_reading_fixed();
    r.errata = RS_SLIP_UPSIDE_DOWN;
    rs_cmp_side a = side(r, RS_FORMULA_STABLE);
    rs_cmp_side b = side(rs_reading_fixed(), RS_FORMULA_STABLE);
    rs_cmp_quantity q;
    rs_error e;
    cr_assert_eq(rs_cmp_camera_quantity(a, b, &q, &e), RS_OK, "%s", e.msg);
    cr_expect_str_eq(q.name, "DYTV.x");
    cr_expect(q.left[0] == '-' ? strcmp(q.left + 1, q.right) == 0 : strcmp(q.left, q.right + 1) == 0,
              "%s against %s", q.left, q.right);
    cr_assert_eq(rs_cmp_first_quantity(a, b, 7, 5, &q, &e), RS_OK, "%s", e.msg);
    rs_trace_report ta, tb;
    cr_assert_eq(a.door->trace_pixel(a.core, 7, 5, 6, &ta, &e), RS_OK);
    cr_assert_eq(b.door->trace_pixel(b.core, 7, 5, 6, &tb, &e), RS_OK);
    const char *want = ta.V.x.hi != tb.V.x.hi ? "V.x" : ta.V.y.hi != tb.V.y.hi ? "V.y" : "V.z";
    cr_expect_str_eq(q.name, want);
    a.door->trace_free(&ta);
    b.door->trace_free(&tb);
    rs_cmp_side c = side(rs_reading_fixed(), RS_FORMULA_NAIVE);
    cr_assert_eq(rs_cmp_camera_quantity(b, c, &q, &e), RS_OK, "%s", e.msg);
    cr_expect_str_empty(q.name, "one camera for both formulas: %s", q.name);
    a.door->close(a.core);
    b.door->close(b.core);
    c.door->close(c.core);
}

/* A value one formula has and the other lacks is a difference, said with
 * the side that lacks it empty. */
Test(compare_diff, a_term_one_formula_lacks)
{
    rs_cmp_side a = side(rs_reading_fixed(), RS_FORMULA_NAIVE);
    rs_cmp_side b = side(rs_reading_fixed(), RS_FORMULA_STABLE);
    rs_cmp_quantity q;
    rs_error e;
    cr_assert_eq(rs_cmp_first_quantity(a, b, 7, 5, &q, &e), RS_OK, "%s", e.msg);
    cr_expect(strncmp(q.name, "object[", 7) == 0, "%s", q.name);
    cr_expect(q.left[0] == '\0' || q.right[0] == '\0' || strcmp(q.left, q.right) != 0);
    rs_cmp_side c = side(rs_reading_fixed(), RS_FORMULA_NAIVE);
    cr_assert_eq(rs_cmp_first_quantity(a, c, 7, 5, &q, &e), RS_OK, "%s", e.msg);
    cr_expect_str_empty(q.name, "a reading against itself: %s", q.name);
    a.door->close(a.core);
    b.door->close(b.core);
    c.door->close(c.core);
}

/* Every difference at a pixel, in the lecture's order: under the
 * upside-down slip DYTV's components first (DYTV.x, then .y and .z where
 * they are not 0), the names each once, the first the one
 * rs_cmp_first_quantity gives. */
typedef struct seen {
    int n;
    char names[256][RS_CMP_NAME];
} seen;

static int collect(void *ctx, const rs_cmp_quantity *q)
{
    seen *s = ctx;
    if (s->n < 256)
        strcpy(s->names[s->n++], q->name);
    return 1;
}

Test(compare_diff, each_quantity_in_the_lectures_order)
{
    rs_reading r = rs_reading_fixed();
    r.errata = RS_SLIP_UPSIDE_DOWN;
    rs_cmp_side a = side(r, RS_FORMULA_STABLE);
    rs_cmp_side b = side(rs_reading_fixed(), RS_FORMULA_STABLE);
    static seen s;
    rs_error e;
    cr_assert_eq(rs_cmp_each_quantity(a, b, 7, 5, collect, &s, &e), RS_OK, "%s", e.msg);
    cr_assert_gt(s.n, 3, "the camera, the ray and the objects' numbers differ: %d", s.n);
    cr_expect_str_eq(s.names[0], "DYTV.x");
    for (int i = 0; i < s.n; i++)
        for (int j = i + 1; j < s.n; j++)
            cr_expect_str_neq(s.names[i], s.names[j], "%s twice", s.names[i]);
    int v = -1, dytf = -1;
    for (int i = 0; i < s.n; i++) {
        if (v < 0 && strncmp(s.names[i], "V.", 2) == 0)
            v = i;
        if (dytf < 0 && strncmp(s.names[i], "DYTF.", 5) == 0)
            dytf = i;
    }
    cr_expect(dytf > 0 && v > dytf, "DYTF (%d) before the ray V (%d)", dytf, v);
    a.door->close(a.core);
    b.door->close(b.core);
}
