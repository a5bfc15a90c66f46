/*
 * test_schematic.c — tests/draw: the schematic's projection (project.c,
 * panel_schematic.c).
 *
 * Hand-worked numbers, lecture scene: Po = (4, 3, 10), Pa = (0, 1, 0), so
 * VV = (−4, −2, −10). Made horizontal, VV is (−4, 0, −10), of length √116 =
 * 10.7703; Po is 2 above Pa. From the side (VV left to right, UP up) Pa lies
 * 10.7703·scale to the right of Po and 2·scale below it; from above, Pa lies
 * straight up the panel from Po, 10.7703·scale away.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <criterion/criterion.h>

#include "core/accel.h"
#include "core/snap_fill.h"
#include "draw/fixture.h"
#include "draw/layout.h"
#include "draw/project.h"

static fixture f;
static const rs_rect panel = {0, 0, 800, 600};

static void setup(void) { cr_assert(fixture_load(&f, rs_reading_fixed())); }
static void teardown(void) { fixture_free(&f); }

TestSuite(schematic, .init = setup, .fini = teardown);

/* The panel point of a scene point of the stepper's (the projection takes doubles). */
static dvec3 dv(vec3 q) { return d3((double)q.x, (double)q.y, (double)q.z); }
static void project(rs_proj *p, vec3 q, double *x, double *y) { rs_proj_point(p, dv(q), x, y); }

Test(schematic, side_view)
{
    rs_proj p;
    double ox, oy, ax, ay;
    rs_view_preset(&f.view, RS_PRESET_SIDE);
    cr_assert(rs_schematic_proj(&f.view, panel, &p));
    project(&p, f.st.cam.d.Po, &ox, &oy);
    project(&p, f.st.cam.d.Pa, &ax, &ay);
    cr_expect_float_eq(ax - ox, sqrt(116) * p.scale, 1e-6 * p.scale);
    cr_expect_float_eq(ay - oy, 2 * p.scale, 1e-6 * p.scale, "Pa is below Po: y grows down the panel");
}

Test(schematic, top_view)
{
    rs_proj p;
    double ox, oy, ax, ay;
    rs_view_preset(&f.view, RS_PRESET_TOP);
    cr_assert(rs_schematic_proj(&f.view, panel, &p));
    project(&p, f.st.cam.d.Po, &ox, &oy);
    project(&p, f.st.cam.d.Pa, &ax, &ay);
    cr_expect_float_eq(ax, ox, 1e-6 * p.scale);
    cr_expect_float_eq(oy - ay, sqrt(116) * p.scale, 1e-6 * p.scale);
}

Test(schematic, behind_view_puts_po_in_front_of_the_screen)
{
    rs_proj p;
    rs_view_preset(&f.view, RS_PRESET_BEHIND);
    cr_assert(rs_schematic_proj(&f.view, panel, &p));
    cr_expect_lt(rs_proj_depth(&p, dv(f.st.cam.d.Po)), rs_proj_depth(&p, dv(f.st.cam.d.Pa)),
                 "from behind the observer, Po is nearer the viewer than Pa");
    double ox, oy, ax, ay;
    project(&p, f.st.cam.d.Po, &ox, &oy);
    project(&p, f.st.cam.d.Pa, &ax, &ay);
    cr_expect_gt(oy, ay, "seen from above and behind, Po is lower on the panel than Pa");
}

/* The default view spreads the figure along the line of sight: it looks at
 * VV from between 40° and 70° (cos 0.77 to 0.34), so VV runs across the
 * panel at least sin 40° = 0.64 of its length and the virtual screen, at
 * right angles to VV, still shows its face; Po, then the screen's centre
 * Po + VV, then Pa's sphere lie apart along it, left to right. */
Test(schematic, default_view_is_three_quarter)
{
    rs_proj p;
    rs_view v;
    rs_view_init(&v);
    f.view.yaw = v.yaw, f.view.pitch = v.pitch;
    cr_assert(rs_schematic_proj(&f.view, panel, &p));
    const dvec3 VV = dv(f.st.cam.VV);
    const double c = fabs(p.dir[0] * VV.x + p.dir[1] * VV.y + p.dir[2] * VV.z) / d3_len(VV);
    cr_expect(c > 0.34 && c < 0.77, "cos of the angle between the view and VV: %g", c);
    double ox, oy, ax, ay;
    project(&p, f.st.cam.d.Po, &ox, &oy);
    project(&p, f.st.cam.d.Pa, &ax, &ay);
    cr_expect_gt(hypot(ax - ox, ay - oy), 0.64 * d3_len(VV) * p.scale, "VV runs across the panel");
    cr_expect_gt(ax, ox, "Po on the left, the screen and the objects to its right");
}

Test(schematic, figure_fits_the_panel)
{
    rs_proj p;
    cr_assert(rs_schematic_proj(&f.view, panel, &p));
    const rs_camera *c = &f.st.cam;
    vec3 o = v3_add(c->d.Po, c->VV0);
    vec3 q[4] = {o, v3_add(o, v3_scale(c->DXTF, 16)), v3_add(o, v3_scale(c->DYTF, 12)),
                 v3_add(o, v3_add(v3_scale(c->DXTF, 16), v3_scale(c->DYTF, 12)))};
    for (int i = 0; i < 4; i++) {
        double x, y;
        project(&p, q[i], &x, &y);
        cr_expect(x > 0 && x < panel.w && y > 0 && y < panel.h, "screen corner %d at (%g, %g)", i, x, y);
    }
    double x, y;
    project(&p, c->d.Po, &x, &y);
    cr_expect(x > 0 && x < panel.w && y > 0 && y < panel.h);
}

Test(schematic, zoom_scales_about_the_centre)
{
    rs_proj p1, p2;
    cr_assert(rs_schematic_proj(&f.view, panel, &p1));
    f.view.distance = 2;
    cr_assert(rs_schematic_proj(&f.view, panel, &p2));
    cr_expect_float_eq(p2.scale, 2 * p1.scale, 1e-9 * p1.scale);
}

Test(schematic, po_is_drawn_where_projected)
{
    rs_proj p;
    double ox, oy;
    rs_view_preset(&f.view, RS_PRESET_SIDE);
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 3, 4));
    cr_assert(rs_schematic_proj(&f.view, panel, &p));
    project(&p, f.st.cam.d.Po, &ox, &oy);
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 800, 600);
    cairo_t *cr = cairo_create(sf);
    rs_draw_schematic(cr, panel, &f.view);
    cr_expect_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS);
    cairo_destroy(cr);
    cr_expect(surface_has_near(sf, ox, oy, 1, rs_theme_get(RS_THEME_DARK)->fg), "Po's dot at (%g, %g)", ox, oy);
    cairo_surface_destroy(sf);
}

/* Seen edge-on, the virtual screen's map to the panel cannot be inverted;
 * drawing must not put cairo into an error state. */
Test(schematic, edge_on_screen_draws_cleanly)
{
    f.view.yaw = -RS_DRAW_PI / 2;
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 8, 6));
    for (double pitch = -1.5; pitch <= 1.5; pitch += 0.25) {
        f.view.pitch = pitch;
        cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 400, 300);
        cairo_t *cr = cairo_create(sf);
        rs_draw_schematic(cr, (rs_rect){0, 0, 400, 300}, &f.view);
        cr_expect_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS, "pitch %g: %s", pitch,
                     cairo_status_to_string(cairo_status(cr)));
        cairo_destroy(cr);
        cairo_surface_destroy(sf);
    }
}

/* The labels of the schematic at `pixel` of the 320 × 240 lecture scene,
 * for every preset view and three panel sizes: every box inside the panel's
 * content, no two overlapping, Po and V always among them. Returns the
 * labels of the last drawing in *out. */
static int labels_fit(int px, int py, rs_label_box *out)
{
    rs_scene scene;
    rs_stepper st;
    rs_error e;
    cr_assert_eq(rs_scene_load(&scene, "scenes/lecture.scene", &e), RS_OK);
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    rs_stepper_seek(&st, rs_stepper_pixel_end(&st, px, py));
    static const rs_rect panels[] = {{0, 0, 340, 360}, {0, 0, 426, 333}, {0, 0, 1900, 1000}};
    int n = 0;
    for (int preset = 0; preset < RS_PRESET_COUNT; preset++)
        for (size_t k = 0; k < sizeof panels / sizeof panels[0]; k++) {
            rs_view v;
            rs_view_init(&v);
            v.core = &st;
            v.fill = rs_snap_fill_from;
            rs_view_preset(&v, preset);
            const rs_rect r = panels[k];
            cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)r.w, (int)r.h);
            cairo_t *cr = cairo_create(sf);
            n = rs_schematic_labels(cr, r, &v, out, RS_SCHEMATIC_MAX_LABELS);
            cairo_destroy(cr);
            cairo_surface_destroy(sf);
            const rs_rect in = rs_panel_content(r, &v);
            int po = 0, vv = 0;
            for (int i = 0; i < n; i++) {
                const rs_label_box *b = &out[i];
                cr_expect(b->x >= in.x && b->y >= in.y && b->x + b->w <= in.x + in.w && b->y + b->h <= in.y + in.h,
                          "preset %d, %gx%g: label %s at (%.1f, %.1f) %.1fx%.1f leaves the panel", preset, r.w,
                          r.h, b->text, b->x, b->y, b->w, b->h);
                for (int j = 0; j < i; j++)
                    cr_expect(!(b->x < out[j].x + out[j].w && out[j].x < b->x + b->w && b->y < out[j].y + out[j].h &&
                                out[j].y < b->y + b->h),
                              "preset %d, %gx%g: labels %s and %s overlap", preset, r.w, r.h, b->text, out[j].text);
                po |= strcmp(b->text, "<b>Po</b>") == 0;
                vv |= strcmp(b->text, "<b>V</b>") == 0;
            }
            cr_expect(po && vv, "preset %d, %gx%g: Po and V are labelled", preset, r.w, r.h);
            cr_expect_gt(n, 8, "most labels find room");
        }
    rs_stepper_free(&st);
    rs_scene_free(&scene);
    return n;
}

/* The pixel of the bug report: UP, DXTF, VV, the tags and the hit's N, V and
 * X all crowd the green sphere. */
Test(schematic, labels_never_overlap_and_stay_inside)
{
    rs_label_box b[RS_SCHEMATIC_MAX_LABELS];
    labels_fit(159, 120, b);
    labels_fit(0, 0, b);
    labels_fit(319, 239, b);
}

/* The labels of scene's schematic at the end of pixel (x, y), in preset
 * view `preset` zoomed by `zoom`, on a panel of w × h: into b; returns how
 * many. */
static int labels_at(const char *path, int x, int y, int w, int h, int preset, double zoom, rs_label_box *b)
{
    rs_scene scene;
    rs_stepper st;
    rs_error e;
    cr_assert_eq(rs_scene_load(&scene, path, &e), RS_OK);
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    rs_stepper_seek(&st, rs_stepper_pixel_end(&st, x, y));
    rs_view v;
    rs_view_init(&v);
    v.core = &st;
    v.fill = rs_snap_fill_from;
    rs_view_preset(&v, preset);
    v.distance = zoom;
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t *cr = cairo_create(sf);
    const int n = rs_schematic_labels(cr, (rs_rect){0, 0, w, h}, &v, b, RS_SCHEMATIC_MAX_LABELS);
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
    rs_stepper_free(&st);
    rs_scene_free(&scene);
    return n;
}

/* The benchmark scene's 640×480 screen is drawn with a thinned grid and
 * says so in a caption under the figure; pixel (320, 300), at 800×600,
 * crowds the labels, and none may reach the strip of the caption and the
 * legend: the bottom three lines of labels (0.85 em, 1.25 apart) and a
 * gap of 0.3 em, with em = 0.8 of the panel's (rs_text_em: 600 / 19,
 * 800 / 30 → 26.67, so 21.33), 74.4 units above the content's foot. */
Test(schematic, labels_keep_off_the_strip_under_the_figure)
{
    rs_label_box b[RS_SCHEMATIC_MAX_LABELS];
    const int n = labels_at("scenes/bench-spheres.scene", 320, 300, 800, 600, RS_PRESET_BEHIND, 1, b);
    cr_assert_gt(n, 8);
    rs_view v;
    rs_view_init(&v);
    const rs_rect in = rs_panel_content((rs_rect){0, 0, 800, 600}, &v);
    const double em = 800.0 / 30 * 0.8, strip = em * 0.85 * 1.25 * 3 + em * 0.3;
    cr_assert_float_eq(strip, 74.4, 1e-9);
    for (int i = 0; i < n; i++)
        cr_expect_leq(b[i].y + b[i].h, in.y + in.h - strip + 1e-9, "label %s reaches the strip", b[i].text);
}

/* A ground hit far to the left lies outside the side view zoomed in twice:
 * the ray is marked where it leaves the panel, and the label says so. */
Test(schematic, a_hit_out_of_view_is_marked)
{
    rs_label_box b[RS_SCHEMATIC_MAX_LABELS];
    const int m = labels_at("scenes/lecture.scene", 5, 125, 640, 480, RS_PRESET_SIDE, 2, b);
    int off = 0;
    for (int i = 0; i < m; i++)
        off |= strstr(b[i].text, "off view") != NULL;
    cr_expect(off, "the hit is marked off view");
}

/* One label per thing, the lecture's symbol: at pixel (8, 6) of the 16 × 12
 * scene, in both languages, Po, Pa, VV, VV0, VV1, UP, V, X and N once each
 * and no legend among the labels (the legend under the figure gives the
 * lecture's words once). */
Test(schematic, one_label_per_thing)
{
    rs_label_box b[RS_SCHEMATIC_MAX_LABELS];
    static const char *const want[] = {"<b>Po</b>", "<b>Pa</b>", "<b>VV</b>", "<b>VV0</b>", "<b>VV1</b>",
                                       "<b>UP</b>", "<b>V</b>", "<b>X</b>", "<b>N" "\xE2\x83\x97" "</b>"};
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 8, 6));
    for (int lang = 0; lang < 2; lang++) {
        f.view.lang = lang ? RS_LANG_PT : RS_LANG_EN;
        cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1600, 1000);
        cairo_t *cr = cairo_create(sf);
        const int n = rs_schematic_labels(cr, (rs_rect){0, 0, 1600, 1000}, &f.view, b, RS_SCHEMATIC_MAX_LABELS);
        cairo_destroy(cr);
        cairo_surface_destroy(sf);
        for (size_t k = 0; k < sizeof want / sizeof want[0]; k++) {
            int found = 0;
            for (int i = 0; i < n; i++)
                found += strcmp(b[i].text, want[k]) == 0;
            cr_expect_eq(found, 1, "%s is labelled %d times", want[k], found);
        }
        for (int i = 0; i < n; i++)
            cr_expect(!strchr(b[i].text, '('), "a legend among the labels: %s", b[i].text);
    }
}

/* DXTF and DYTF are drawn magnified by one factor, from the scene alone: a
 * sixth of the virtual screen's larger side. In the 16 × 12 scene both are
 * 0.7906 long (|DXTF| = |(0.734, 0, −0.2936)|, the pixels square), so the
 * screen is 16 × 0.7906 = 12.65 wide and the factor the first of 1, 2, 5
 * with k × 0.7906 ≥ 12.65 / 6 = 2.108: 2 gives 1.58, 5 gives 3.95. The
 * same ×5 for both, at three panel sizes. */
Test(schematic, one_magnification_for_dxtf_and_dytf_whatever_the_size)
{
    rs_label_box b[RS_SCHEMATIC_MAX_LABELS];
    static const rs_rect panels[] = {{0, 0, 340, 360}, {0, 0, 640, 480}, {0, 0, 1900, 1000}};
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 8, 6));
    for (size_t k = 0; k < sizeof panels / sizeof panels[0]; k++) {
        const rs_rect r = panels[k];
        cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)r.w, (int)r.h);
        cairo_t *cr = cairo_create(sf);
        const int n = rs_schematic_labels(cr, r, &f.view, b, RS_SCHEMATIC_MAX_LABELS);
        cairo_destroy(cr);
        cairo_surface_destroy(sf);
        int dx = 0, dy = 0, other = 0;
        for (int i = 0; i < n; i++) {
            dx += strcmp(b[i].text, "<b>DXTF</b> ×5") == 0;
            dy += strcmp(b[i].text, "<b>DYTF</b> ×5") == 0;
            other += strncmp(b[i].text, "<b>D", 4) == 0 && strstr(b[i].text, "×") && !strstr(b[i].text, "×5");
        }
        cr_expect(dx == 1 && dy == 1 && other == 0, "%gx%g: DXTF ×5 %d, DYTF ×5 %d, another factor %d", r.w, r.h,
                  dx, dy, other);
    }
}

/* 512 spheres in a row along x (centres 0 … 511, radius 0.6), the observer
 * above sphere 100: pixel (8, 6)'s ray meets it and enters 7 boxes of the
 * hierarchy, the last the leaf of spheres 96 … 103 (x from 95.4 to 103.6).
 * With show_boxes the schematic strokes that leaf in the winner's colour,
 * two base lines wide, around its outline seen from above. */
Test(schematic, show_boxes_strokes_the_leaf_the_ray_enters)
{
    char text[512 * 64 + 128];
    size_t at = (size_t)snprintf(text, sizeof text,
                                 "observer 100 0 10\ntarget 100 0 0\nangle 60\nscreen 16 12\n");
    for (int i = 0; i < 512; i++)
        at += (size_t)snprintf(text + at, sizeof text - at,
                               "sphere center %d 0 0 radius 0.6 color 0.5 0.5 0.5\n", i);
    rs_scene s;
    rs_stepper st;
    rs_error e;
    cr_assert_eq(rs_scene_parse(&s, text, at, "row.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_stepper_init(&st, &s, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    rs_stepper_seek(&st, rs_stepper_pixel_end(&st, 8, 6));
    cr_assert_eq(st.winner, 100);
    int idx[16];
    const rs_accel *A = s.accel;
    cr_assert_not_null(A);
    cr_assert_eq(rs_accel_boxes_visited(A, &s, st.cam.d.Po, st.V, st.formula, idx, 16), 7);
    const rs_bvh_node *leaf = &A->nodes[idx[6]];
    cr_assert_eq(leaf->count, 8);
    cr_expect(leaf->lo[0] < 95.41 && leaf->lo[0] > 95.39 && leaf->hi[0] > 103.59 && leaf->hi[0] < 103.61,
              "leaf x from %g to %g", (double)leaf->lo[0], (double)leaf->hi[0]);

    rs_view v;
    rs_view_init(&v);
    v.core = &st;
    v.fill = rs_snap_fill_from;
    rs_view_preset(&v, RS_PRESET_TOP);
    const uint32_t winner = rs_theme_get(RS_THEME_DARK)->role[RS_ROLE_WINNER].rgb;
    long count[2];
    rs_proj p;
    cr_assert(rs_schematic_proj(&v, panel, &p));
    double x0, y0, x1, y1;
    project(&p, v3(leaf->lo[0], 0, leaf->lo[2]), &x0, &y0);
    project(&p, v3(leaf->hi[0], 0, leaf->hi[2]), &x1, &y1);
    const rs_rect around = {fmin(x0, x1) - 4, fmin(y0, y1) - 4, fabs(x1 - x0) + 8, fabs(y1 - y0) + 8};
    for (int on = 0; on < 2; on++) {
        v.show_boxes = on;
        cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 800, 600);
        cairo_t *cr = cairo_create(sf);
        rs_draw_schematic(cr, panel, &v);
        cr_expect_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS);
        cairo_destroy(cr);
        count[on] = surface_count(sf, around, winner);
        cairo_surface_destroy(sf);
    }
    const double perimeter = 2 * (fabs(x1 - x0) + fabs(y1 - y0));
    cr_expect_gt(count[1] - count[0], perimeter, "the leaf's outline: %ld more pixels of the "
                 "winner's colour around it (perimeter %.0f)", count[1] - count[0], perimeter);
    rs_stepper_free(&st);
    rs_scene_free(&s);
}

/* The hit the figure draws (rs_snap's hit): the nearest so far while the
 * objects are tested, the winner once chosen. Pixel (8, 6), V = (−3.60618,
 * −2.38864, −10.0798) from Po = (4, 3, 10): the plane y = 0 is met at
 * s = 3/2.38864 = 1.2560; the orange sphere (centre (0, 1, 0), radius 1)
 * from |(4, 2, 10) + s·V|² = 1, i.e. 120.312·s² − 240.00·s + 119 = 0, at
 * s = (240.00 − √331.5)/240.624 = 0.9218, where the normal is X − C. */
Test(schematic, the_hit_drawn_is_the_nearest_so_far_then_the_winner)
{
    static rs_snap s;
    static const struct { int substep, tested, chosen, hit; double hit_s; } want[] = {
        {1, 0, 0, -1, 0},     /* V built: nothing tested */
        {2, 1, 0, 0, 1.2560}, /* the plane: the nearest so far */
        {3, 2, 0, 1, 0.9218}, /* the orange sphere, nearer */
    };
    const long long before = rs_stepper_pixel_end(&f.st, 7, 6);
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        rs_stepper_seek(&f.st, before + want[i].substep);
        cr_assert_eq(rs_snap_fill(&s, &f.st, NULL), RS_OK);
        cr_assert_eq(s.progress.tested, want[i].tested);
        cr_assert_eq(s.progress.chosen, want[i].chosen);
        cr_expect_eq(s.hit, want[i].hit, "sub-step %d: hit %d", want[i].substep, s.hit);
        if (want[i].hit >= 0)
            cr_expect_float_eq(s.hit_s, want[i].hit_s, 1e-4, "sub-step %d: s = %g", want[i].substep, s.hit_s);
    }
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 8, 6));
    cr_assert_eq(rs_snap_fill(&s, &f.st, NULL), RS_OK);
    cr_assert(s.progress.chosen);
    cr_expect_eq(s.hit, 1);
    cr_expect_float_eq(s.hit_s, 0.9218, 1e-4);
    const dvec3 X = d3_at(s.scene->cam.Po, s.V, s.hit_s), N = d3_sub(X, d3(0, 1, 0));
    cr_expect_float_eq(s.hit_normal.x, N.x, 1e-9);
    cr_expect_float_eq(s.hit_normal.y, N.y, 1e-9);
    cr_expect_float_eq(s.hit_normal.z, N.z, 1e-9);
    rs_snap_free(&s);
}
