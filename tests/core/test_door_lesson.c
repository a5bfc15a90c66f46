/*
 * test_door_lesson.c — what the core's door offers lessons (core/door.h,
 * "for lessons"): the named values a lesson reads, the effects it sets, the
 * precision's epsilon, in the precision the core was built in.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/door.h"
#include "core/real.h"

/* 8 × 6 pixels looking from (4, 3, 10) at a sphere around (0, 1, 0)
 * of radius 3, lit from (5, 8, 6): VV = Pa − Po = (−4, −2, −10). */
static const char scene[] = "observer 4 3 10\ntarget 0 1 0\nangle 60\nscreen 8 6\nup 0 1 0\n"
                            "sphere center 0 1 0 radius 3\nlight position 5 8 6 color 1 1 1\n";

static const rs_door *door(void)
{
    const rs_door *d = rs_door_of(RS_REAL_PREC);
    cr_assert_not_null(d);
    return d;
}

static rs_core *open_core(void)
{
    const rs_core_source src = {.text = scene, .len = sizeof scene - 1, .file = "lit"};
    rs_error e;
    rs_core *c = door()->open(&src, rs_reading_fixed(), RS_FORMULA_STABLE, NULL, &e);
    cr_assert_not_null(c, "%s", e.msg);
    return c;
}

/* The messages as written: what rs_tr_in gives for English. */
static const char *english(int lang, const char *msgid)
{
    (void)lang;
    return msgid;
}

/* A translation that shows it was asked, and in which language. */
static int asked_lang;
static const char *marked(int lang, const char *msgid)
{
    asked_lang = lang;
    return strstr(msgid, "'%s'") ? "[%s]" : msgid;
}

static rs_quantity get(rs_core *c, const char *name)
{
    rs_quantity q;
    char why[200];
    cr_assert(door()->quantity(c, name, &q, english, 0, why, sizeof why), "%s: %s", name, why);
    return q;
}

static void refused(rs_core *c, const char *name, const char *want)
{
    rs_quantity q;
    char why[200];
    cr_assert_not(door()->quantity(c, name, &q, english, 0, why, sizeof why), "%s has a value", name);
    cr_expect_str_eq(why, want, "%s", name);
}

Test(door_lesson, the_cameras_values_by_their_names)
{
    rs_core *c = open_core();
    rs_quantity q = get(c, "VV");
    cr_expect_eq(q.dim, 3);
    cr_expect_eq(q.v[0], -4);
    cr_expect_eq(q.v[1], -2);
    cr_expect_eq(q.v[2], -10);
    q = get(c, "VV.z");
    cr_expect_eq(q.dim, 1);
    cr_expect_eq(q.v[0], -10);
    /* DXTV = VV × UP normalised: (10, 0, −4)/√116 */
    q = get(c, "DXTV.x");
    cr_expect_float_eq(q.v[0], 10 / sqrt(116), 1e-6);
    cr_expect_eq(get(c, "Tx").v[0], 8);
    cr_expect_eq(get(c, "Ty").v[0], 6);
    cr_expect_eq(get(c, "pos").v[0], 0);
    door()->close(c);
}

/* Why a name has no value is written through the host's translation, in
 * the language the host asks for. */
Test(door_lesson, why_a_name_has_no_value_in_the_hosts_language)
{
    rs_core *c = open_core();
    refused(c, "nope", "no value is called 'nope' (see docs/lessons.md)");
    refused(c, "VV.w", "'VV' has no component 'w'");
    refused(c, "s", "the pixel's nearest hit is not chosen yet (step further)");
    refused(c, "hit.N", "hit and light values need effects that shade (effects lambert or phong)");
    refused(c, "object[3].hit", "there is no object 3 (the scene has 1)");
    rs_quantity q;
    char why[200];
    cr_assert_not(door()->quantity(c, "nope", &q, marked, 7, why, sizeof why));
    cr_expect_str_eq(why, "[nope]");
    cr_expect_eq(asked_lang, 7);
    door()->close(c);
}

/* effects{}: the scene shades, the frame starts again from its first
 * sub-step in the reading and formula given. */
Test(door_lesson, effects_rebuild_the_debugger)
{
    const rs_door *d = door();
    rs_core *c = open_core();
    const rs_core_state *s = d->state(c);
    const long long flat = s->total;
    rs_action to = {.kind = RS_ACT_RUN_TO_PIXEL, .x = 4, .y = 3};
    cr_assert_eq(d->apply(c, &to), RS_OK);
    cr_assert_gt(s->pos, 0);
    static const char words[] = "effects lambert";
    const double ambient = 0.25;
    rs_error e;
    cr_assert_eq(d->effects(c, words, sizeof words - 1, &ambient, rs_reading_fixed(), RS_FORMULA_NAIVE, NULL, &e),
                 RS_OK, "%s", e.msg);
    cr_expect_eq(s->pos, 0, "the frame starts again");
    cr_expect_eq(s->formula, RS_FORMULA_NAIVE);
    cr_expect_gt(s->total, flat, "shading adds sub-steps to a pixel that hits");
    cr_assert_eq(d->apply(c, &to), RS_OK);
    /* the ray of pixel (4, 3) hits the sphere: its normal has length 1 */
    const rs_quantity N = get(c, "hit.N");
    cr_expect_float_eq(sqrt(N.v[0] * N.v[0] + N.v[1] * N.v[1] + N.v[2] * N.v[2]), 1, 1e-5);
    get(c, "light[0].N·L");
    door()->close(c);
}

/* Words that are not effects are refused and leave the core as it was. */
Test(door_lesson, bad_effects_change_nothing)
{
    const rs_door *d = door();
    rs_core *c = open_core();
    const rs_core_state *s = d->state(c);
    rs_action to = {.kind = RS_ACT_RUN_TO_PIXEL, .x = 4, .y = 3};
    cr_assert_eq(d->apply(c, &to), RS_OK);
    const long long pos = s->pos, total = s->total;
    static const char words[] = "effects fong";
    rs_error e;
    cr_assert_eq(d->effects(c, words, sizeof words - 1, NULL, rs_reading_fixed(), RS_FORMULA_STABLE, NULL, &e),
                 RS_ERR_PARSE);
    cr_expect(strstr(e.msg, "unknown effect 'fong'"), "%s", e.msg);
    cr_expect_str_eq(e.file, "effects");
    cr_expect_eq(s->pos, pos);
    cr_expect_eq(s->total, total);
    refused(c, "light[0].N·L", "hit and light values need effects that shade (effects lambert or phong)");
    door()->close(c);
}

/* The epsilon a tolerance is bounded with is this precision's: 1 + ε is
 * the next number after 1. */
Test(door_lesson, the_precisions_epsilon)
{
    const real one = 1, eps = (real)door()->eps;
    cr_expect(one + eps != one);
    cr_expect(one + eps / 2 == one);
}
