/*
 * test_snap.c — the panels' snapshot: the lecture's camera, the objects'
 * outlines, the records of a pixel's tests and a hit's shading, as the
 * core computes them, handed over as doubles.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "core/snap_fill.h"

static rs_scene scene;
static rs_stepper st;
static rs_snap snap;

static void open_scene(const char *path)
{
    rs_error e;
    cr_assert_eq(rs_scene_load(&scene, path, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK, "%s", e.msg);
}

static void close_scene(void)
{
    rs_snap_free(&snap);
    rs_stepper_free(&st);
    rs_scene_free(&scene);
}

static void fill(void)
{
    rs_error e;
    cr_assert_eq(rs_snap_fill(&snap, &st, &e), RS_OK, "%s", e.msg);
    cr_assert_not_null(snap.scene);
}

#define NEAR(a, b, tol) cr_assert(fabs((a) - (b)) <= (tol), "%.17g against %.17g", (double)(a), (double)(b))

/* scenes/lecture.scene: Po (4, 3, 10), Pa (0, 1, 0), UP (0, 1, 0), α 60°, 320 × 240. */
Test(snap, holds_the_lectures_camera_worked_by_hand)
{
    open_scene("scenes/lecture.scene");
    fill();
    const rs_snap_camera *c = &snap.scene->cam;
    /* VV = Pa − Po = (−4, −2, −10) */
    NEAR(c->VV.x, -4, 0);
    NEAR(c->VV.y, -2, 0);
    NEAR(c->VV.z, -10, 0);
    /* DXTV = n(VV × UP) = n(10, 0, −4) = (10, 0, −4)/√116 */
    NEAR(c->DXTV.x, 10 / sqrt(116), 1e-15);
    NEAR(c->DXTV.y, 0, 1e-15);
    NEAR(c->DXTV.z, -4 / sqrt(116), 1e-15);
    /* DYTV: the printed n(DXTV × VV) = n(−8, 116, −20) points up the screen
     * (the upside-down slip); the fixed reading draws row 0 on top, so DYTV
     * points down: (8, −116, 20)/√13920 */
    NEAR(c->DYTV.x, 8 / sqrt(13920), 1e-15);
    NEAR(c->DYTV.y, -116 / sqrt(13920), 1e-15);
    NEAR(c->DYTV.z, 20 / sqrt(13920), 1e-15);
    /* W = 2|VV| tan(α/2) = 2√120/√3, RX = W/Tx */
    NEAR(c->W, 2 * sqrt(120) / sqrt(3), 1e-13); /* tan 30° = 1/√3 */
    NEAR(c->RX, c->W / 320, 1e-15);
    cr_assert_eq(c->Tx, 320);
    cr_assert_eq(c->Ty, 240);
    cr_assert_eq(snap.pos, 0);
    cr_assert_eq(snap.progress.x, -1);
    cr_assert_eq(snap.written_pixels, 0);
    close_scene();
}

Test(snap, records_each_objects_outline_as_its_kind_draws_it)
{
    open_scene("scenes/lecture.scene");
    fill();
    const rs_snap_scene *s = snap.scene;
    cr_assert_eq(s->nobjects, 4);
    cr_assert_str_eq(s->objects[0].name, "plane");
    cr_assert_str_eq(s->objects[1].name, "sphere");
    /* the orange sphere, centre (0, 1, 0), radius 1: its number above its
     * top, then one solid ball */
    const rs_snap_object *o = &s->objects[1];
    cr_assert_eq(o->nstrokes, 2);
    const rs_snap_stroke *a = &s->strokes[o->first], *b = a + 1;
    cr_assert_eq(a->pen, RS_PEN_ANCHOR);
    NEAR(a->a.y, 2, 0);
    cr_assert_eq(b->pen, RS_PEN_BALL);
    NEAR(b->a.y, 1, 0);
    NEAR(b->r, 1, 0);
    NEAR(o->color.r, 0.902, 1e-15);
    /* the plane through the origin with normal UP */
    const rs_snap_stroke *p = &s->strokes[s->objects[0].first];
    cr_assert_eq(p->pen, RS_PEN_PLANE);
    NEAR(p->b.y, 1, 0);
    cr_assert_eq(s->objects[0].bounded, 0);
    cr_assert_eq(o->bounded, 1);
    NEAR(o->lo.x, -1, 1e-9);
    NEAR(o->hi.y, 2, 1e-9);
    cr_assert_eq(snap.boxes_entered, -1, "four objects: no hierarchy");
    close_scene();
}

Test(snap, gives_a_pixels_records_as_the_stepper_holds_them)
{
    open_scene("scenes/lecture.scene");
    rs_stepper_seek(&st, rs_stepper_pixel_end(&st, 160, 120));
    fill();
    cr_assert_eq(snap.progress.x, 160);
    cr_assert_eq(snap.progress.y, 120);
    cr_assert_eq(snap.written_pixels, 120 * 320 + 161);
    cr_assert(rs_snap_written(&snap, 160, 120));
    cr_assert_not(rs_snap_written(&snap, 161, 120));
    /* the centre ray aims at Pa, the orange sphere's centre, at a distance
     * √120 from Po: it meets the sphere one radius short of it */
    cr_assert_eq(snap.winner, 1);
    const rs_snap_record *r = rs_snap_record_at(&snap, 0, 1);
    cr_assert(r->hit);
    const double len = d3_len(snap.V);
    NEAR(r->s * len, sqrt(120) - 1, 2e-3);
    const rs_trace_object *t = rs_stepper_record(&st, 0, 1);
    cr_assert_eq(r->nterms, t->nterms);
    for (int i = 0; i < t->nterms; i++) {
        cr_assert_str_eq(r->terms[i].name, t->terms[i].name);
        for (int c = 0; c < 3; c++)
            cr_assert_eq(r->terms[i].v[c], (double)t->terms[i].v[c]);
    }
    cr_assert_eq(rs_snap_term_find(r, "a"), &r->terms[0] + (rs_trace_find(t, "a") - &t->terms[0]));
    cr_assert_null(rs_snap_term_find(r, "no such term"));
    cr_assert_eq(snap.px[120 * 320 + 160], st.image.px[120 * 320 + 160]);
    close_scene();
}

/* scenes/shadows.scene: a lit hit's N·L against N and L worked from the
 * snapshot's own hit point and light. */
Test(snap, gives_a_hits_shading_as_the_effects_compute_it)
{
    open_scene("scenes/shadows.scene");
    cr_assert(st.fx);
    const int cx = st.cam.d.Tx / 2, cy = st.cam.d.Ty / 2;
    rs_stepper_seek(&st, rs_stepper_pixel_end(&st, cx, cy));
    fill();
    cr_assert_geq(snap.nrays, 1);
    const rs_snap_ray *f = &snap.rays[0];
    cr_assert_geq(f->best, 0, "the centre pixel hits an object");
    cr_assert_eq(f->nlit, snap.scene->nlights);
    /* the colour shaded is the object's own cor, decoded from sRGB:
     * ((c + 0.055)/1.055)^2.4 above 0.04045 */
    cr_assert_eq(f->best, 1, "the centre ray meets the orange sphere at Pa");
    NEAR(f->albedo.r, pow((0.902 + 0.055) / 1.055, 2.4), 1e-6);
    NEAR(f->albedo.g, pow((0.624 + 0.055) / 1.055, 2.4), 1e-6);
    NEAR(f->albedo.b, 0, 1e-12);
    for (int j = 0; j < f->nlit; j++) {
        const dvec3 L = d3_norm(d3_sub(snap.scene->lights[j].position, f->X));
        NEAR(f->lit_at[j].NL, d3_dot(f->N, L), 1e-12);
        cr_assert_eq(f->lit_at[j].faces, f->lit_at[j].NL > 0);
    }
    /* the mirror ray R = D − 2(D·N)N */
    const dvec3 R = d3_sub(f->D, d3_scale(f->N, 2 * d3_dot(f->D, f->N)));
    NEAR(f->R.x, R.x, 1e-15);
    NEAR(f->R.y, R.y, 1e-15);
    NEAR(f->R.z, R.z, 1e-15);
    NEAR(f->VN, d3_dot(f->D, f->N), 1e-15);
    close_scene();
}

Test(snap, of_nothing_is_empty)
{
    memset(&snap, 0, sizeof snap);
    cr_assert_eq(rs_snap_fill(&snap, NULL, NULL), RS_OK);
    cr_assert_null(snap.scene);
    rs_snap_free(&snap);
}
