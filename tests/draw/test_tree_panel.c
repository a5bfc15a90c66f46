/*
 * test_tree_panel.c — the ray-tree panel (draw/panel_tree.c): drawn for a
 * pixel of tests/front/tree/why.scene whose tree has a blocked shadow ray
 * and two mirror bounces, against its reference picture; a click on a ray's
 * row names that ray; with the tree shown (Y) the equations' place draws it
 * and the figure draws the tree's rays over the rest.
 *
 * Reference: tests/draw/ref/tree-why-14x16.png, 900 × 820, light theme,
 * every channel within 24 in all but 0.2 % of the pixels, mean difference
 * under 1 (compare.h). To regenerate after an intended change, from the top
 * of the tree:
 *
 *     make build/tests/draw/test_tree_panel
 *     RS_REGEN_REF=1 build/tests/draw/test_tree_panel --filter 'tree_panel/reference'
 *
 * and look at the picture before committing it.
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/stepper.h"
#include "draw/compare.h"
#include "draw/layout.h"
#include "draw/snap_of.h"
#include "draw/text.h"

#define W 900
#define H 820

static rs_scene scene;
static rs_stepper st;
static rs_view view;

/* why.scene at pixel (14, 16), written. */
static void setup(void)
{
    FILE *fp = fopen("tests/front/tree/why.scene", "rb");
    cr_assert(fp, "run from the top of the tree");
    static char text[4096];
    const size_t n = fread(text, 1, sizeof text - 1, fp);
    fclose(fp);
    text[n] = '\0';
    rs_error e;
    cr_assert_eq(rs_scene_parse(&scene, text, n, "why.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
    rs_stepper_seek(&st, rs_stepper_pixel_end(&st, 14, 16));
    rs_view_init(&view);
    view.theme = RS_THEME_LIGHT;
    view.snap = snap_of(&st);
}

static void teardown(void)
{
    rs_stepper_free(&st);
    rs_scene_free(&scene);
}

TestSuite(tree_panel, .init = setup, .fini = teardown, .timeout = 60);

static cairo_surface_t *draw(void (*fn)(cairo_t *, rs_rect, const rs_view *), rs_rect r, int w, int h)
{
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t *cr = cairo_create(sf);
    fn(cr, r, &view);
    cr_expect_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS);
    cairo_destroy(cr);
    return sf;
}

Test(tree_panel, reference)
{
    const rs_tree *t = view.snap->tree;
    cr_assert(t && t->x == 14 && t->y == 16);
    cr_assert_eq(t->nnodes, 7, "primary, 2 shadow, a mirror ray, a second one and its 2 shadow rays");
    cairo_surface_t *got = draw(rs_draw_tree, (rs_rect){0, 0, W, H}, W, H);
    cmp_expect_reference(got, "tests/draw/ref/tree-why-14x16.png", "build/test-tree-got.png");
    cairo_surface_destroy(got);
}

/* Every row shown is found again under its middle; the blank below the
 * rows and the margin beside them are no ray. */
Test(tree_panel, a_click_finds_the_ray_of_its_row)
{
    const rs_rect r = {0, 0, W, H};
    rs_tree_row rows[RS_TREE_NODES];
    int more;
    const int n = rs_tree_rows(r, &view, rows, RS_TREE_NODES, &more);
    cr_assert_eq(more, 0, "900 × 820 holds every row");
    cr_assert_eq(n, 7 + 7, "the 7 rays and their 7 terms not shown as 0.0 %%");
    const rs_rect in = rs_panel_content(r, &view);
    const double px = rs_text_body(r, &view), lh = px * 1.38;
    for (int i = 0; i < n; i++) {
        const double y = in.y + px * 0.3 + (i + 0.5) * lh;
        cr_expect_eq(rs_tree_pick(r, &view, in.x + in.w / 2, y), rows[i].node, "row %d", i);
    }
    cr_expect_eq(rs_tree_pick(r, &view, in.x + in.w / 2, in.y + px * 0.3 + (n + 0.5) * lh), -1);
    cr_expect_eq(rs_tree_pick(r, &view, in.x - 5, in.y + px * 0.3 + 0.5 * lh), -1);
}

/* Y: the equations' place draws the tree, and the figure changes: the
 * tree's rays over the rest, dimmed. */
Test(tree_panel, shown_in_the_window)
{
    const rs_rect r = {0, 0, W, H};
    cairo_surface_t *tree = draw(rs_draw_tree, r, W, H);
    cairo_surface_t *eq = draw(rs_draw_equations, r, W, H);
    cmp_result d = cmp_surfaces(tree, eq, 4);
    cr_expect_gt(d.bad, W * H / 50, "the equations are not the tree");
    cairo_surface_t *fig0 = draw(rs_draw_schematic, r, W, H);
    view.show_tree = 1;
    cairo_surface_t *eq_tree = draw(rs_draw_equations, r, W, H);
    d = cmp_surfaces(tree, eq_tree, 0);
    cr_expect_eq(d.bad, 0, "with Y the equations' place is the tree");
    cairo_surface_t *fig1 = draw(rs_draw_schematic, r, W, H);
    d = cmp_surfaces(fig0, fig1, 8);
    cr_expect_gt(d.bad, W * H / 20, "the figure is dimmed under the tree's rays");
    cairo_surface_destroy(tree);
    cairo_surface_destroy(eq);
    cairo_surface_destroy(eq_tree);
    cairo_surface_destroy(fig0);
    cairo_surface_destroy(fig1);
}
