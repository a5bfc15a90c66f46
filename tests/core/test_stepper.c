/*
 * test_stepper.c — the resumable scan loop: stepping a whole frame gives the
 * full-speed render's picture exactly, in every reading, and stepping back
 * (to any position, at any size) leaves exactly what a forward run leaves.
 */
#include <criterion/criterion.h>
#include <string.h>

#include "core/render.h"
#include "core/stepper.h"

/* An oblique view (DXTF has a z component) of three spheres on a plane. */
static rs_object objects[4];
static rs_scene scene;

static void make_scene(int Tx, int Ty, vec3 Po)
{
    memset(&scene, 0, sizeof scene);
    memset(objects, 0, sizeof objects);
    strcpy(scene.file, "test.scene");
    scene.camera = (rs_camera_data){Po, {0, 1, 0}, 60, Tx, Ty, {0, 1, 0}};
    scene.background = (rs_color){0.1, 0.1, 0.2};
    objects[0] = (rs_object){.kind = RS_PLANE, .color = {0.5, 0.5, 0.5}};
    objects[0].u.plane.point = v3(0, 0, 0);
    objects[0].u.plane.normal = v3(0, 1, 0);
    const vec3 c[3] = {{-1.5, 1, 0}, {0, 1, -1}, {1.5, 0.7, 0.5}};
    const real r[3] = {1, 1, 0.7};
    const rs_color col[3] = {{0.9, 0.62, 0}, {0.34, 0.71, 0.91}, {0, 0.62, 0.45}};
    for (int i = 0; i < 3; i++) {
        objects[i + 1] = (rs_object){.kind = RS_SPHERE, .color = col[i]};
        objects[i + 1].u.sphere.center = c[i];
        objects[i + 1].u.sphere.radius = r[i];
    }
    scene.objects = objects;
    scene.nobjects = 4;
}

static rs_image render(rs_reading r)
{
    rs_camera c;
    rs_image im;
    rs_error e;
    cr_assert_eq(rs_scene_camera(&scene, r, &c, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_image_init(&im, c.d.Tx, c.d.Ty, &e), RS_OK);
    const rs_render_opts o = {3, NULL, NULL, 1}; /* every thread: rows finish out of order */
    cr_assert_eq(rs_render_with(&scene, &c, RS_FORMULA_STABLE, &im, NULL, &o), RS_OK);
    return im;
}

static int count_diff(const rs_image *a, const rs_image *b)
{
    int n = 0;
    for (int i = 0; i < a->w * a->h; i++)
        n += a->px[i] != b->px[i];
    return n;
}

static void check_reading(rs_reading r)
{
    rs_stepper st;
    rs_error e;
    cr_assert_eq(rs_stepper_init(&st, &scene, r, RS_FORMULA_STABLE, &e), RS_OK, "%s", e.msg);
    long long steps = 0;
    unsigned ev;
    while ((ev = rs_stepper_step(&st)) != 0) {
        steps++;
        cr_assert(ev & RS_EV_STEP);
        if (ev & RS_EV_FRAME)
            cr_expect_eq(st.pos, st.total, "the frame event comes with the last sub-step");
    }
    cr_expect_eq(steps, st.total, "one sub-step each: %lld of %lld", steps, st.total);
    cr_expect_eq(st.pos, st.total);
    cr_expect_eq(st.counts.primary, (unsigned long long)(st.cam.d.Tx * st.cam.d.Ty));
    rs_image full = render(r);
    char name[64];
    rs_errata_format(r.errata, name, sizeof name);
    cr_expect_eq(count_diff(&full, &st.image), 0, "stepper and render differ for %s, %s", name,
                 r.stepping == RS_STEPPING_DIRECT ? "direct" : "incremental");
    rs_image_free(&full);
    rs_stepper_free(&st);
}

Test(stepper, whole_frame_equals_render_in_every_reading)
{
    make_scene(40, 30, v3(4, 3, 10));
    for (unsigned bits = 0; bits <= RS_SLIP_ALL; bits++) {
        check_reading((rs_reading){bits, RS_STEPPING_DIRECT});
        check_reading((rs_reading){bits, RS_STEPPING_INCREMENTAL});
    }
}

/* Snapshot of what a host can see at a position. */
static void expect_same_state(const rs_stepper *a, const rs_stepper *b)
{
    cr_assert_eq(a->pos, b->pos);
    cr_expect(a->x == b->x && a->y == b->y && a->phase == b->phase && a->k == b->k,
              "loop position differs at %lld", a->pos);
    cr_expect(a->V.x == b->V.x && a->V.y == b->V.y && a->V.z == b->V.z, "V differs at %lld",
              a->pos);
    cr_expect_eq(a->winner, b->winner);
    cr_expect(a->color == b->color && a->chosen == b->chosen && a->written == b->written &&
                  a->best == b->best,
              "pixel state differs at %lld", a->pos);
    if (a->best >= 0)
        cr_expect(a->best_hit.s == b->best_hit.s, "best hit differs at %lld", a->pos);
    cr_expect_eq(a->counts.primary, b->counts.primary);
    for (int k = 0; k < a->k; k++) {
        cr_expect_eq(a->trace[k].hit, b->trace[k].hit, "object %d record at %lld", k, a->pos);
        cr_expect_eq(a->trace[k].nroots, b->trace[k].nroots);
        cr_expect(a->trace[k].s == b->trace[k].s);
    }
    long long written = rs_stepper_pixels_written(a);
    cr_expect_eq(memcmp(a->image.px, b->image.px, (size_t)written * sizeof *a->image.px), 0,
                 "written pixels differ at %lld", a->pos);
}

Test(stepper, seeking_back_matches_a_forward_run)
{
    make_scene(16, 12, v3(4, 3, 10));
    rs_reading readings[2] = {rs_reading_fixed(), rs_reading_as_written()};
    for (int i = 0; i < 2; i++) {
        rs_stepper back, fwd;
        rs_error e;
        cr_assert_eq(rs_stepper_init(&back, &scene, readings[i], RS_FORMULA_STABLE, &e), RS_OK);
        cr_assert_eq(rs_stepper_init(&fwd, &scene, readings[i], RS_FORMULA_STABLE, &e), RS_OK);
        rs_stepper_seek(&back, back.total);
        /* Descending positions, across pixel and row boundaries and to 0. */
        unsigned seed = 12345;
        for (long long p = back.total; p >= 0; p -= 1 + (seed = seed * 1103515245u + 12345u) % 97) {
            rs_stepper_seek(&back, p);
            rs_stepper_seek(&fwd, 0);
            rs_stepper_run(&fwd, p, 0);
            expect_same_state(&back, &fwd);
        }
        rs_stepper_seek(&back, 0);
        cr_expect_eq(back.pos, 0);
        rs_stepper_free(&back);
        rs_stepper_free(&fwd);
    }
}

Test(stepper, jumping_with_the_rendered_frame_matches_a_forward_run)
{
    make_scene(16, 12, v3(4, 3, 10));
    for (unsigned bits = 0; bits <= RS_SLIP_ALL; bits++)
        for (int k = 0; k < 3; k++) {
            static const rs_stepping steppings[3] = {RS_STEPPING_DIRECT, RS_STEPPING_INCREMENTAL,
                                                     RS_STEPPING_KAHAN};
            const rs_reading r = {bits, steppings[k]};
            rs_image frame = render(r);
            rs_stepper jump, fwd;
            rs_error e;
            cr_assert_eq(rs_stepper_init(&jump, &scene, r, RS_FORMULA_STABLE, &e), RS_OK);
            cr_assert_eq(rs_stepper_init(&fwd, &scene, r, RS_FORMULA_STABLE, &e), RS_OK);
            unsigned seed = 321;
            for (long long p = 0; p <= jump.total; p += 1 + (seed = seed * 1103515245u + 12345u) % 61) {
                rs_stepper_seek_with(&jump, p, &frame);
                rs_stepper_run(&fwd, p - fwd.pos, 0);
                expect_same_state(&jump, &fwd);
            }
            /* backwards it is a plain seek */
            rs_stepper_seek_with(&jump, 5, &frame);
            rs_stepper_seek(&fwd, 5);
            expect_same_state(&jump, &fwd);
            rs_stepper_free(&jump);
            rs_stepper_free(&fwd);
            rs_image_free(&frame);
        }
}

Test(stepper, step_sizes_and_positions)
{
    make_scene(16, 12, v3(4, 3, 10));
    rs_stepper st;
    rs_error e;
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    const long long pp = 4 + 3; /* build V, four tests, choose, write */
    cr_assert_eq(rs_stepper_pixel_steps(&st, 7, 5), pp);
    cr_assert_eq(st.total, pp * 16 * 12);
    int x, y;
    rs_stepper_current(&st, &x, &y);
    cr_expect(x == -1 && y == -1, "no current pixel before the first step");

    rs_stepper_seek(&st, rs_stepper_target(&st, RS_SIZE_PIXEL, +1));
    cr_expect_eq(st.pos, pp);
    rs_stepper_current(&st, &x, &y);
    cr_expect(x == 0 && y == 0);
    cr_expect(rs_stepper_written(&st, 0, 0) && !rs_stepper_written(&st, 1, 0));
    cr_expect_eq(st.k, 4, "all objects of the finished pixel stay on record");

    rs_stepper_seek(&st, rs_stepper_target(&st, RS_SIZE_SUB, +1)); /* into pixel (1,0): build V */
    rs_stepper_current(&st, &x, &y);
    cr_expect(x == 1 && y == 0 && st.phase == RS_PHASE_TEST && st.k == 0);
    rs_stepper_seek(&st, rs_stepper_target(&st, RS_SIZE_PIXEL, +1)); /* step out */
    cr_expect_eq(st.pos, 2 * pp);
    rs_stepper_seek(&st, rs_stepper_target(&st, RS_SIZE_ROW, +1));
    cr_expect_eq(st.pos, 16 * pp);
    rs_stepper_current(&st, &x, &y);
    cr_expect(x == 15 && y == 0, "a row step ends on the row's last pixel");
    rs_stepper_seek(&st, rs_stepper_target(&st, RS_SIZE_PIXEL, -1));
    rs_stepper_current(&st, &x, &y);
    cr_expect(x == 14 && y == 0, "back one pixel");
    rs_stepper_seek(&st, rs_stepper_target(&st, RS_SIZE_FRAME, +1));
    cr_expect_eq(st.pos, st.total);
    cr_expect(rs_stepper_written(&st, 15, 11));
    cr_expect_eq(rs_stepper_step(&st), 0u, "nothing past the frame");
    rs_stepper_seek(&st, rs_stepper_target(&st, RS_SIZE_ROW, -1));
    rs_stepper_current(&st, &x, &y);
    cr_expect(x == 15 && y == 10, "back one row from the end");
    rs_stepper_seek(&st, rs_stepper_pixel_end(&st, 5, 7));
    rs_stepper_current(&st, &x, &y);
    cr_expect(x == 5 && y == 7, "run to a clicked pixel");
    rs_stepper_seek(&st, rs_stepper_target(&st, RS_SIZE_FRAME, -1));
    cr_expect_eq(st.pos, 0);
    rs_stepper_free(&st);
}

/* A flat pixel is the lecture's loop body and nothing else: build V, test
 * each object in turn, choose, write, all on the primary ray, with a hit
 * event exactly where the object's record says it was hit. */
Test(stepper, a_flat_pixel_is_build_v_each_test_choose_write)
{
    make_scene(16, 12, v3(4, 3, 10));
    rs_stepper st;
    rs_error e;
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    /* (8, 6) is below the centre, where the view meets the front spheres */
    rs_stepper_seek(&st, rs_stepper_pixel_begin(&st, 8, 6));
    const long long begin = st.pos;
    const rs_phase want[7] = {RS_PHASE_BUILD_V, RS_PHASE_TEST,   RS_PHASE_TEST, RS_PHASE_TEST,
                              RS_PHASE_TEST,    RS_PHASE_CHOOSE, RS_PHASE_WRITE};
    int hits = 0;
    for (int i = 0; i < 7; i++) {
        const unsigned ev = rs_stepper_step(&st);
        const int k = want[i] == RS_PHASE_TEST ? i - 1 : -1;
        cr_expect(st.last.phase == want[i] && st.last.k == k && st.last.ray == RS_RAY_PRIMARY &&
                      st.last.depth == 0 && st.last.light == -1,
                  "sub-step %d: phase %d, k %d", i, st.last.phase, st.last.k);
        cr_expect(rs_stepper_ray(&st) == NULL, "a flat scene shows no ray stack");
        if (k >= 0) {
            cr_expect_eq(!!(ev & RS_EV_HIT), st.trace[k].hit, "hit event of object %d", k);
            hits += st.trace[k].hit;
        } else
            cr_expect_eq(ev & RS_EV_HIT, 0u);
        cr_expect_eq(!!(ev & RS_EV_PIXEL), want[i] == RS_PHASE_WRITE);
    }
    cr_expect(hits >= 2, "the pixel's ray meets the plane and a sphere (%d hits)", hits);
    cr_expect_eq(st.pos, begin + 7);
    cr_expect(st.winner >= 0 && st.image.px[6 * 16 + 8] == st.color);
    rs_stepper_free(&st);
}

Test(stepper, events_for_breakpoints)
{
    make_scene(16, 12, v3(4, 3, 10));
    rs_stepper st;
    rs_error e;
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    unsigned ev = rs_stepper_run(&st, st.total, RS_EV_ROW);
    cr_expect(ev & RS_EV_PIXEL);
    cr_expect_eq(st.pos, 16 * rs_stepper_pixel_steps(&st, 0, 0), "stops after the first row");
    ev = rs_stepper_run(&st, st.total, RS_EV_FRAME);
    cr_expect(ev & RS_EV_HIT, "the scene is hit somewhere");
    cr_expect_eq(st.pos, st.total);
    rs_stepper_free(&st);
}

/* The upside-down slip alone draws the fixed picture flipped top to bottom:
 * its rays are the fixed rays of the mirrored row, rounded differently, so a
 * silhouette pixel may change; at most one in a thousand may. */
Test(stepper, upside_down_is_the_fixed_picture_flipped)
{
    make_scene(64, 48, v3(4, 3, 10));
    rs_image f = render(rs_reading_fixed());
    rs_image u = render((rs_reading){RS_SLIP_UPSIDE_DOWN, RS_STEPPING_DIRECT});
    int diff = 0;
    for (int y = 0; y < 48; y++)
        for (int x = 0; x < 64; x++)
            diff += f.px[y * 64 + x] != u.px[(47 - y) * 64 + x];
    cr_expect(diff <= 64 * 48 / 1000, "%d pixels differ from the flipped picture", diff);
    cr_expect(count_diff(&f, &u) > 64 * 48 / 10, "and the picture really is flipped");
    rs_image_free(&f);
    rs_image_free(&u);
}

/* The row reset drifts only when DXTF has a y or z component. */
Test(stepper, row_reset_changes_only_an_oblique_picture)
{
    rs_reading slip = {RS_SLIP_ROW_RESET, RS_STEPPING_INCREMENTAL};
    rs_reading fix = {0, RS_STEPPING_INCREMENTAL};
    make_scene(48, 36, v3(0, 2, 10)); /* on the z axis: DXTF = (RX, 0, 0) */
    rs_image a = render(fix), b = render(slip);
    cr_expect_eq(count_diff(&a, &b), 0, "on-axis picture changed");
    rs_image_free(&a);
    rs_image_free(&b);
    make_scene(48, 36, v3(4, 3, 10));
    a = render(fix);
    b = render(slip);
    /* Row 0 is scanned before any reset; after it, each row's V keeps 48·DXTF.z
     * more in z and the spheres slide out of the picture. */
    cr_expect_eq(memcmp(a.px, b.px, 48 * sizeof *a.px), 0, "row 0 changed");
    int d = count_diff(&a, &b);
    cr_expect(d > 2 * 48, "oblique picture did not drift (%d pixels differ)", d);
    rs_image_free(&a);
    rs_image_free(&b);
}
