/*
 * test_door_render.c — the door's functions for render, bench and export
 * (core/door.h): a shot read from text, its camera on the scene's screen or
 * another, its frame rendered at full speed and equal to the debugger's, its
 * warnings; the positions of an export's marks and ranges, with the core's
 * state following them.
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/door.h"
#include "core/real.h"

static const rs_door *door(void)
{
    const rs_door *d = rs_door_of(RS_REAL_PREC);
    cr_assert_not_null(d, "this precision's door enrolled itself");
    return d;
}

/* A red sphere of radius 1 at the target, 5 away: it subtends asin(1/5) ≈
 * 11.5° about the axis of a 60° view, so the middle pixel of 5 × 5 (within
 * 6° of the axis) hits it and the corners (over 20° off it) miss. */
static const char ball[] = "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 5 5\n"
                           "sphere center 0 0 0 radius 1 color 1 0 0\n";

static rs_shot *open_text(const rs_door *d, const char *text, rs_error *e)
{
    const rs_core_source src = {.text = text, .len = strlen(text), .file = "t.scene"};
    return d->shot_open(&src, e);
}

Test(door_render, a_shot_renders_the_frame_the_debugger_steps)
{
    const rs_door *d = door();
    rs_error e;
    rs_shot *s = open_text(d, ball, &e);
    cr_assert_not_null(s, "%s", e.msg);
    const rs_shot_info *in = d->shot_info(s);
    cr_assert_str_eq(in->file, "t.scene");
    cr_assert_eq(in->nobjects, 1);
    cr_assert_eq(in->nwarnings, 0);
    cr_assert_eq(in->Tx, 0, "no camera yet");
    cr_assert_null(in->px, "no frame yet");
    cr_assert_eq(in->lecture_spheres, 1, "a flat scene of one sphere: each ray asks it");

    cr_assert_eq(d->shot_camera(s, rs_reading_fixed(), 0, 0, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(in->Tx, 5);
    cr_assert_eq(in->Ty, 5);
    cr_assert_eq(d->shot_frame(s, &e), RS_OK, "%s", e.msg);
    cr_assert_not_null(in->px);
    rs_ray_counts rays = {0, 0, 0, 0};
    cr_assert_eq(d->shot_render(s, RS_FORMULA_STABLE, 2, &rays), RS_OK);
    cr_assert_eq(rays.primary, 25, "one primary ray a pixel");
    cr_assert_eq(rays.shadow, 0, "no lights, no shadow rays");
    cr_assert_eq(in->px[2 * 5 + 2], 0xFF0000u, "the middle pixel: the sphere's flat red");
    cr_assert_eq(in->px[0], 0u, "a corner: the black background");

    /* The debugger's frame, sub-step by sub-step, is the same picture. */
    const rs_core_source src = {.text = ball, .len = sizeof ball - 1, .file = "t.scene"};
    rs_core *c = d->open(&src, rs_reading_fixed(), RS_FORMULA_STABLE, NULL, &e);
    cr_assert_not_null(c, "%s", e.msg);
    d->seek(c, d->state(c)->total);
    static rs_snap snap;
    cr_assert_eq(d->fill(&snap, c, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(snap.w, 5);
    cr_assert_eq(memcmp(snap.px, in->px, 25 * sizeof *in->px), 0);
    rs_snap_free(&snap);
    d->close(c);
    d->shot_close(s);
}

Test(door_render, a_shot_takes_another_screen_and_says_a_bad_camera)
{
    const rs_door *d = door();
    rs_error e;
    rs_shot *s = open_text(d, ball, &e);
    cr_assert_not_null(s, "%s", e.msg);
    cr_assert_eq(d->shot_camera(s, rs_reading_fixed(), 8, 6, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(d->shot_info(s)->Tx, 8);
    cr_assert_eq(d->shot_info(s)->Ty, 6);
    cr_assert_eq(d->shot_frame(s, &e), RS_OK);
    rs_ray_counts rays = {0, 0, 0, 0};
    cr_assert_eq(d->shot_render(s, RS_FORMULA_STABLE, 1, &rays), RS_OK);
    cr_assert_eq(rays.primary, 48, "8 × 6 pixels");
    d->shot_close(s);

    static const char flat[] = "observer 0 0 5\ntarget 0 0 5\nangle 60\nscreen 4 3\n"
                               "sphere center 0 0 0 radius 1\n";
    s = open_text(d, flat, &e);
    cr_assert_not_null(s, "%s", e.msg);
    cr_assert_neq(d->shot_camera(s, rs_reading_fixed(), 0, 0, &e), RS_OK, "VV = Pa − Po = 0");
    cr_assert_eq(e.line, 2, "the target's line");
    d->shot_close(s);

    static const char bad[] = "observer 0 0 5\nspehre radius 1\n";
    cr_assert_null(open_text(d, bad, &e));
    cr_assert_str_eq(e.file, "t.scene");
    cr_assert_eq(e.line, 2);
}

/* ambient without a shading effect (line 5) and `specular` without phong on
 * each of ten spheres: eleven warnings, the first eight kept. */
Test(door_render, a_shot_gives_its_warnings_and_how_many_were_not_kept)
{
    char text[2048];
    int n = snprintf(text, sizeof text, "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 4 3\nambient 0.2\n");
    for (int i = 1; i <= 10; i++)
        n += snprintf(text + n, sizeof text - (size_t)n,
                      "sphere center 0 0 -%d radius 0.5 color 1 0 0 specular 0.5\n", i);
    const rs_door *d = door();
    rs_error e, w;
    rs_shot *s = open_text(d, text, &e);
    cr_assert_not_null(s, "%s", e.msg);
    const rs_shot_info *in = d->shot_info(s);
    cr_assert_eq(in->nwarnings, 11);
    cr_assert_eq(in->nkept, 8);
    d->shot_warning(s, 0, &w);
    cr_assert_eq(w.line, 5);
    cr_assert_eq(w.col, 1);
    d->shot_warning(s, 7, &w);
    cr_assert_eq(w.line, 12, "the seventh sphere's line");
    d->shot_close(s);

    static const char lit[] = "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 4 3\n"
                              "light position 2 4 3\neffects phong\n"
                              "sphere center 0 0 0 radius 1\n";
    s = open_text(d, lit, &e);
    cr_assert_not_null(s, "%s", e.msg);
    cr_assert_eq(d->shot_info(s)->lecture_spheres, 0, "a lit scene is not the lecture's loop");
    d->shot_close(s);
}

Test(door_render, marks_and_ranges_move_the_core_and_its_state)
{
    const rs_door *d = door();
    const rs_core_source src = {.text = ball, .len = sizeof ball - 1, .file = "t.scene"};
    rs_error e;
    rs_core *c = d->open(&src, rs_reading_fixed(), RS_FORMULA_STABLE, NULL, &e);
    cr_assert_not_null(c, "%s", e.msg);
    const rs_core_state *st = d->state(c);
    long long pos;

    rs_mark m = {1, 0, -1};
    cr_assert_eq(d->mark_pos(c, &m, &pos, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(pos, d->pixel_end(c, 1, 0), "X,Y: once the pixel is written");
    cr_assert_eq(st->pos, pos, "the state follows");

    m = (rs_mark){2, 1, 2};
    cr_assert_eq(d->mark_pos(c, &m, &pos, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(pos, d->pixel_begin(c, 2, 1) + 2, "X,Y:2: after its first two sub-steps");
    cr_assert_eq(st->pos, pos);

    m = (rs_mark){5, 0, -1};
    cr_assert_eq(d->mark_pos(c, &m, &pos, &e), RS_ERR_USAGE, "x = Tx is off the screen");
    m = (rs_mark){0, 0, 1000};
    cr_assert_eq(d->mark_pos(c, &m, &pos, &e), RS_ERR_USAGE, "no pixel has 1000 sub-steps here");

    long long *p = NULL;
    long n = 0;
    cr_assert_eq(d->range_positions(c, d->pixel_end(c, 0, 0), d->pixel_end(c, 3, 0), RS_EVERY_PIXEL,
                                    &p, &n, &e),
                 RS_OK, "%s", e.msg);
    cr_assert_eq(n, 4, "pixels 0 to 3 of row 0");
    for (long k = 0; k < n; k++)
        cr_expect_eq(p[k], d->pixel_end(c, (int)k, 0));
    cr_assert_eq(st->pos, p[n - 1], "left at the range's last frame");
    free(p);
    cr_assert_eq(d->range_positions(c, 10, 5, RS_EVERY_SUB, &p, &n, &e), RS_ERR_USAGE);
    d->close(c);
}
