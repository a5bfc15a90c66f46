/*
 * test_reference.c — pictures against checked-in reference PNGs: the lecture
 * scene in the fixed reading and as written, and a scene with every object kind.
 *
 * Tolerance: every channel within 2 of the reference, except that at most
 * 0.5% of the pixels may differ more. Colours are the lecture's flat `cor`, so
 * a pixel is either right or shows another object; the allowance covers
 * silhouette pixels whose ray grazes an edge, where another libm or compiler
 * may round to the other object.
 *
 * Regenerate (after a deliberate change, and look at the pictures):
 *   build/raystep render scenes/shapes.scene -o tests/ref/shapes.png
 *   build/raystep render scenes/lecture.scene -o tests/ref/lecture.png
 *   build/raystep render scenes/lecture.scene --as-written -o tests/ref/lecture-as-written.png
 *   for s in lambert phong shadows reflection refraction antialias effects; do
 *     build/raystep render scenes/$s.scene -o tests/ref/effects/$s.png; done
 *
 * The effects' pictures are shaded, so a pixel may also move by a rounding of
 * the shading sums: the same tolerance holds them (2/255, 0.5% of pixels).
 */
#include <cairo.h>
#include <criterion/criterion.h>
#include <stdlib.h>
#include <stdio.h>

#include "core/render.h"

static void compare(const char *scene, rs_reading r, const char *ref)
{
    rs_scene s;
    rs_error e;
    rs_camera c;
    rs_image im;
    cr_assert_eq(rs_scene_load(&s, scene, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_scene_camera(&s, r, &c, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_image_init(&im, c.d.Tx, c.d.Ty, &e), RS_OK);
    rs_render(&s, &c, RS_FORMULA_STABLE, &im, NULL);

    cairo_surface_t *png = cairo_image_surface_create_from_png(ref);
    cr_assert_eq(cairo_surface_status(png), CAIRO_STATUS_SUCCESS, "cannot read %s", ref);
    cr_assert_eq(cairo_image_surface_get_width(png), im.w);
    cr_assert_eq(cairo_image_surface_get_height(png), im.h);
    const unsigned char *data = cairo_image_surface_get_data(png);
    const int stride = cairo_image_surface_get_stride(png);
    int off = 0;
    for (int y = 0; y < im.h; y++)
        for (int x = 0; x < im.w; x++) {
            uint32_t a = im.px[y * im.w + x] & 0xffffff;
            uint32_t b = *(const uint32_t *)(data + y * stride + 4 * x) & 0xffffff;
            for (int sh = 0; sh < 24; sh += 8)
                if (abs((int)((a >> sh) & 255) - (int)((b >> sh) & 255)) > 2) {
                    off++;
                    break;
                }
        }
    cr_expect(off <= im.w * im.h / 200, "%s: %d of %d pixels differ", ref, off, im.w * im.h);
    cairo_surface_destroy(png);
    rs_image_free(&im);
    rs_scene_free(&s);
}

Test(reference, lecture_scene_fixed)
{
    compare("scenes/lecture.scene", rs_reading_fixed(), "tests/ref/lecture.png");
}

Test(reference, lecture_scene_as_written)
{
    compare("scenes/lecture.scene", rs_reading_as_written(), "tests/ref/lecture-as-written.png");
}

/* One object of every kind: sphere, plane, disk, triangle, box, cylinder, cone, torus. */
Test(reference, every_object_kind)
{
    compare("scenes/shapes.scene", rs_reading_fixed(), "tests/ref/shapes.png");
}

/* One picture per effect, and one with them all (docs/effects.md). */
Test(reference, each_effect)
{
    static const char *const names[] = {"lambert",    "phong",     "shadows", "reflection",
                                        "refraction", "antialias", "effects"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        char scene[64], ref[64];
        snprintf(scene, sizeof scene, "scenes/%s.scene", names[i]);
        snprintf(ref, sizeof ref, "tests/ref/effects/%s.png", names[i]);
        compare(scene, rs_reading_fixed(), ref);
    }
}
