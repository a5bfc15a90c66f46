/*
 * test_povray.c — raystep's Lambert shading against POV-Ray 3.7: the scene
 * scenes/lambert.scene and tests/ref/pov/lambert.pov (the same scene, the
 * same gamma convention: linear light, sRGB values in and out) agree within
 * 2/255 per channel on at least 99% of the pixels, both against the checked-in
 * POV-Ray picture and against a fresh POV-Ray render (povray is in the
 * Makefile's DEB_TEST). tests/ref/pov/README.md gives the command.
 */
#include <cairo.h>
#include <criterion/criterion.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "core/render.h"

/* Pixels of the raystep render whose channels differ from the PNG at path by
 * more than 2; the test fails if the PNG cannot be read or differs in size. */
static int off_from(const rs_image *im, const char *path)
{
    cairo_surface_t *png = cairo_image_surface_create_from_png(path);
    cr_assert_eq(cairo_surface_status(png), CAIRO_STATUS_SUCCESS, "cannot read %s", path);
    cr_assert(cairo_image_surface_get_width(png) == im->w && cairo_image_surface_get_height(png) == im->h,
              "%s is not %d×%d", path, im->w, im->h);
    const unsigned char *data = cairo_image_surface_get_data(png);
    const int stride = cairo_image_surface_get_stride(png);
    int off = 0;
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++) {
            const uint32_t a = im->px[y * im->w + x], b = *(const uint32_t *)(data + y * stride + 4 * x);
            for (int sh = 0; sh < 24; sh += 8)
                if (abs((int)(a >> sh & 255) - (int)(b >> sh & 255)) > 2) {
                    off++;
                    break;
                }
        }
    cairo_surface_destroy(png);
    return off;
}

static rs_image render_lambert(void)
{
    rs_scene s;
    rs_error e;
    rs_camera c;
    rs_image im;
    cr_assert_eq(rs_scene_load(&s, "scenes/lambert.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(s.effects.on, (unsigned)(RS_FX_LAMBERT | RS_FX_SHADOWS));
    cr_assert_eq(rs_scene_camera(&s, rs_reading_fixed(), &c, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_image_init(&im, c.d.Tx, c.d.Ty, &e), RS_OK);
    cr_assert_eq(rs_render(&s, &c, RS_FORMULA_STABLE, &im, NULL), RS_OK);
    rs_scene_free(&s);
    return im;
}

Test(povray, lambert_matches_the_checked_in_reference)
{
    rs_image im = render_lambert();
    const int off = off_from(&im, "tests/ref/pov/lambert.png");
    cr_expect(off * 100 <= im.w * im.h, "%d of %d pixels differ by more than 2/255", off, im.w * im.h);
    rs_image_free(&im);
}

Test(povray, lambert_matches_a_fresh_povray_render, .timeout = 120)
{
    char dir[] = "/tmp/raystep-pov-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    char cmd[512], out[128];
    snprintf(out, sizeof out, "%s/lambert.png", dir);
    snprintf(cmd, sizeof cmd,
             "HOME=%s povray +Itests/ref/pov/lambert.pov +O%s +W160 +H120 -A +FN8 Display=off "
             "File_Gamma=sRGB -GA >%s/log 2>&1",
             dir, out, dir);
    cr_assert_eq(system(cmd), 0, "povray failed (see %s/log)", dir);
    rs_image im = render_lambert();
    const int off = off_from(&im, out);
    cr_expect(off * 100 <= im.w * im.h, "%d of %d pixels differ by more than 2/255", off, im.w * im.h);
    rs_image_free(&im);
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    cr_expect_eq(system(cmd), 0);
}
