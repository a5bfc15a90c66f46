/*
 * test_door_trace.c — the door's part for trace and check (core/door.h,
 * door_trace.c, door_check.c): a core opened in two steps, one pixel's
 * report in the precision's own numbers, a student's records compared with
 * the reference, in the precision the core was built in.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "core/check_rec.h"
#include "core/door.h"
#include "core/num.h"
#include "core/real.h"
#include "core/trace_report.h"

static const rs_door *door(void)
{
    const rs_door *d = rs_door_of(RS_REAL_PREC);
    cr_assert_not_null(d, "this precision's door enrolled itself");
    return d;
}

/* A report's number as a long double: exact but for quad's last bits. */
static long double ld(rs_tnum t) { return t.hi + t.lo; }

/* What the precision's rounding allows in a few operations on numbers of
 * the order of 10. */
static long double tol(void) { return RS_REAL_PREC == RS_PREC_FLOAT ? 1e-4L : 1e-11L; }

static rs_core *built(const char *path)
{
    rs_core_source src = {.path = path};
    rs_error e;
    rs_core *c = door()->load(&src, &e);
    cr_assert_not_null(c, "%s", e.msg);
    cr_assert_eq(door()->build(c, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK, "%s", e.msg);
    return c;
}

/* 'ambient' without 'effects' is a warning; VV = Pa − Po = (0, 0, −5) is
 * parallel to UP = (0, 0, 1): the camera cannot be built. */
Test(door_trace, load_keeps_the_warnings_before_builds_camera_error)
{
    const rs_door *d = door();
    static const char text[] = "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 8 6\nup 0 0 1\n"
                               "ambient 0.2\nsphere center 0 0 0 radius 1\n";
    rs_core_source src = {.text = text, .len = sizeof text - 1, .file = "t.scene"};
    rs_error e;
    rs_core *c = d->load(&src, &e);
    cr_assert_not_null(c, "%s", e.msg);
    const rs_core_state *s = d->state(c);
    cr_assert_eq(s->nwarnings, 1);
    cr_assert_eq(s->Tx, 8, "the screen is the scene's before any debugger");
    cr_assert_eq(s->Ty, 6);
    cr_assert_eq(s->nobjects, 1);
    rs_error w;
    d->warning(c, 0, &w);
    cr_assert_eq(w.line, 6);
    cr_assert_eq(d->build(c, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_ERR_CAMERA);
    cr_assert_eq(e.line, 5, "the 'up' that is parallel to VV");
    d->close(c);
}

/* scenes/lecture-16x12.scene, pixel (8, 6), the screen's centre: with
 * Tx = 16 and Ty = 12, V = VV0 + 8.5·DXTF + 6.5·DYTF = VV + ½DXTF + ½DYTF.
 * VV = Pa − Po = (−4, −2, −10), VV × UP = (10, 0, −4), W = 2·|VV|·tan 30°
 * = 2·√120/√3 = 2·√40, RX = W/16, RY = W·12/16/12 = RX, DYTV = VV × DXTV
 * normalised. The plane y = 0 is met at s = −Po.y/V.y = −3/V.y. */
Test(door_trace, reports_a_pixel_in_the_precisions_numbers)
{
    const rs_door *d = door();
    rs_core *c = built("scenes/lecture-16x12.scene");
    rs_trace_report t;
    rs_error e;
    cr_assert_eq(d->trace_pixel(c, 8, 6, 6, &t, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(t.digits, RS_REAL_DIG);
    cr_assert_eq(t.Tx, 16);
    cr_assert_eq(ld(t.VV.x), -4);
    cr_assert_eq(ld(t.VV.z), -10);
    const long double n = sqrtl(116), RX = 2 * sqrtl(40) / 16;
    const long double X[3] = {10 / n, 0, -4 / n};
    /* VV × DXTV, |VV × DXTV| = |VV|·1: VV ⊥ DXTV */
    const long double VV[3] = {-4, -2, -10}, lv = sqrtl(120);
    const long double Y[3] = {(VV[1] * X[2] - VV[2] * X[1]) / lv, (VV[2] * X[0] - VV[0] * X[2]) / lv,
                              (VV[0] * X[1] - VV[1] * X[0]) / lv};
    const rs_tnum V[3] = {t.V.x, t.V.y, t.V.z};
    for (int i = 0; i < 3; i++) {
        const long double want = VV[i] + RX / 2 * X[i] + RX / 2 * Y[i];
        cr_assert(fabsl(ld(V[i]) - want) <= tol(), "V[%d] = %Lg, want %Lg", i, ld(V[i]), want);
    }
    cr_assert_eq(t.nobjects, 4);
    const rs_trace_rec *plane = &t.objects[0];
    cr_assert_eq(plane->hit, 1);
    cr_assert(fabsl(ld(plane->s) + 3 / ld(t.V.y)) <= tol());
    cr_assert_eq(t.rays.primary, 1, "one pixel of a flat scene: one ray");
    cr_assert_eq(t.nsec, 0);
    cr_assert(strchr(plane->substituted, '{') == NULL, "the terms are written in");
    cr_assert_eq(d->state(c)->pos, d->pixel_end(c, 8, 6), "the core stands at the pixel's end");
    d->trace_free(&t);
    d->close(c);
}

/* num_format writes the core's own number: every digit (RS_NUM_FULL) as
 * rs_num_format writes the real, and a negative zero as "-0". */
Test(door_trace, num_format_writes_every_digit_and_the_sign_of_zero)
{
    const rs_door *d = door();
    const real third = (real)1 / 3;
    const rs_tnum t = {(long double)third, (long double)(third - (real)(long double)third)};
    char got[RS_NUM_BUF], want[RS_NUM_BUF];
    d->num_format(&t, 0, got, sizeof got);
    rs_num_format(third, RS_NUM_FULL, want, sizeof want);
    cr_assert_str_eq(got, want);
    cr_assert_eq(strlen(got), (size_t)RS_REAL_DIG + 2, "0. and RS_REAL_DIG digits: %s", got);
    const rs_tnum z = {-0.0L, 0};
    cr_assert_str_eq(d->num_format(&z, 6, got, sizeof got), "-0");
}

/* The student interface's scene: lecture-16x12's Po, its plane and three
 * spheres; scenes/shapes.scene's first box (line 17) refused. */
Test(door_trace, check_scene_gives_the_students_scene_or_the_object_it_lacks)
{
    const rs_door *d = door();
    rs_core_source src = {.path = "scenes/lecture-16x12.scene"};
    rs_error e;
    rs_core *c = d->load(&src, &e);
    cr_assert_not_null(c, "%s", e.msg);
    static rs_chk_scene sc;
    int kinds[RS_CHK_OBJECTS];
    rs_chk_misfit m;
    cr_assert_eq(d->check_scene(c, &sc, kinds, &m, &e), RS_CHK_SCENE_OK);
    cr_assert_eq(sc.Po[0], 4);
    cr_assert_eq(sc.Po[2], 10);
    cr_assert_eq(sc.Tx, 16);
    cr_assert_eq(sc.nobjects, 4);
    cr_assert_eq(kinds[0], 1, "the plane");
    cr_assert_eq(kinds[1], 0, "the orange sphere");
    cr_assert_eq(sc.o[1].r, 1);
    d->close(c);

    src.path = "scenes/shapes.scene";
    c = d->load(&src, &e);
    cr_assert_not_null(c, "%s", e.msg);
    cr_assert_eq(d->check_scene(c, &sc, kinds, &m, &e), RS_CHK_SCENE_KIND);
    cr_assert_eq(m.line, 17);
    cr_assert_str_eq(m.kind, "box");
    d->close(c);
}

/* VV = (−4, −2, −10) agrees on every reading (no slip changes VV); a VV
 * off by 0.5 in x diverges on every one, at VV. */
Test(door_trace, check_compares_a_students_records_with_the_reference)
{
    const rs_door *d = door();
    rs_core_source src = {.path = "scenes/lecture-16x12.scene"};
    rs_error e;
    rs_core *c = d->load(&src, &e);
    cr_assert_not_null(c, "%s", e.msg);
    const rs_chk_rec good = {.q = RS_Q_VV, .x = -1, .y = -1, .obj = -1, .v = {-4, -2, -10}};
    const rs_chk_rec bad = {.q = RS_Q_VV, .x = -1, .y = -1, .obj = -1, .v = {-3.5, -2, -10}};
    rs_chk_result r;
    struct rs_chk_cmp *cmp = d->check_new(c, 1);
    cr_assert_not_null(cmp);
    cr_assert_eq(d->check_take(cmp, &good), 0);
    d->check_result(cmp, &r);
    cr_assert_eq(r.agrees, 1);
    cr_assert_eq(r.compared, 1);
    d->check_free(cmp);

    cmp = d->check_new(c, 1);
    cr_assert_eq(d->check_take(cmp, &bad), 1, "every reading diverged");
    d->check_result(cmp, &r);
    cr_assert_eq(r.agrees, 0);
    cr_assert_eq(r.div.q, RS_Q_VV);
    cr_assert_eq(r.div.exp[0], -4);
    cr_assert_eq(r.div.got[0], -3.5);
    d->check_free(cmp);
    d->close(c);
}
