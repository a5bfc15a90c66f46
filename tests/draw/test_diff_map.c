/*
 * test_diff_map.c — the difference map (draw/diff_map.h): each pixel that
 * differs marked in the colour of the most telling thing that differs
 * there (hit against miss, then another object, then the colour, then the
 * hit point), one mark a pixel, none where nothing differs; written whole
 * or not at all.
 */
#include <cairo.h>
#include <criterion/criterion.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "draw/diff_map.h"

/* Pixels of the PNG at path of colour rgb right of the legend's swatches
 * (which start at the page's left margin, one em in), so that only the
 * picture's marks are counted. */
static long count_rgb(const char *path, uint32_t rgb)
{
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    cr_assert_eq(cairo_surface_status(s), CAIRO_STATUS_SUCCESS, "%s is a PNG", path);
    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char *d = cairo_image_surface_get_data(s);
    long n = 0;
    for (int y = 0; y < h; y++)
        for (int x = 48; x < w; x++)
            n += (*(const uint32_t *)(const void *)(d + (size_t)y * (size_t)stride + 4 * (size_t)x) &
                  0xffffffu) == rgb;
    cairo_surface_destroy(s);
    return n;
}

Test(diff_map, one_mark_a_differing_pixel_in_its_kinds_colour)
{
    /* 4 × 3: (1, 0) the colour alone; (3, 1) another object, its colour too;
     * (0, 2) hit against miss, another object too; (2, 2) the point alone */
    unsigned char kind[12] = {0};
    kind[1] = RS_CMP_COLOUR;
    kind[1 * 4 + 3] = RS_CMP_OBJECT | RS_CMP_COLOUR;
    kind[2 * 4 + 0] = RS_CMP_HIT | RS_CMP_OBJECT;
    kind[2 * 4 + 2] = RS_CMP_POINT;
    uint32_t px[12];
    for (int i = 0; i < 12; i++)
        px[i] = 0x000000; /* black: faded, a grey no mark has */
    const rs_cmp d = {4, 3, kind, {2, 2, 1, 1}, 4, 1, 0, px};
    const rs_diff_map m = {&d, px, {"double, none, direct, stable", "float, none, direct, stable"}};
    char path[] = "/tmp/rs-diff-map-XXXXXX";
    const int fd = mkstemp(path);
    cr_assert(fd >= 0);
    close(fd);
    rs_error e;
    cr_assert_eq(rs_diff_map_write(&m, path, 0, &e), RS_OK, "%s", e.msg);
    const long orange = count_rgb(path, RS_DIFF_COLOUR_RGB), vermillion = count_rgb(path, RS_DIFF_OBJECT_RGB);
    const long blue = count_rgb(path, RS_DIFF_HIT_RGB), purple = count_rgb(path, RS_DIFF_POINT_RGB);
    cr_expect_gt(orange, 0);
    cr_expect_eq(vermillion, orange, "one cell each: %ld against %ld", vermillion, orange);
    cr_expect_eq(blue, orange, "%ld against %ld", blue, orange);
    cr_expect_eq(purple, orange, "%ld against %ld", purple, orange);
    unlink(path);
}

Test(diff_map, an_unwritable_map_leaves_nothing)
{
    unsigned char kind[1] = {RS_CMP_COLOUR};
    uint32_t px[1] = {0};
    const rs_cmp d = {1, 1, kind, {1, 0, 0, 0}, 1, 0, 0, px};
    const rs_diff_map m = {&d, px, {"a", "b"}};
    rs_error e;
    cr_expect_neq(rs_diff_map_write(&m, "/nonexistent-folder/map.png", 0, &e), RS_OK);
    struct stat st;
    cr_expect_neq(stat("/nonexistent-folder/map.png", &st), 0);
}
