/*
 * test_tree_click.c — why this colour in the window (Y): the key shows the
 * ray tree in the equations' place, and a click on a ray's row steps the
 * debugger to the sub-step that casts that ray (its LIGHT, REFLECT or the
 * primary ray's BUILD_V), driven through the window's real loop with SDL's
 * dummy driver. The scene, tests/front/tree/why.scene at pixel (14, 16):
 * a primary ray, two shadow rays, a mirror ray and a second one from the
 * ball with its two shadow rays, the first blocked by the ball.
 */
#include <criterion/criterion.h>
#include <SDL.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "core/door.h"
#include "draw/layout.h"
#include "draw/text.h"
#include "draw/view.h"

#define W 1280
#define H 720

static rs_app *app;

static void open_app(void)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    char *argv[] = {"tests/front/tree/why.scene", "--size", "1280x720", NULL};
    cr_assert_eq(rs_app_open(&app, 3, argv), 0);
    rs_app_iterate(app, 0);
}

static void close_app(void)
{
    rs_app_close(app);
    app = NULL;
}

TestSuite(tree_click, .init = open_app, .fini = close_app, .timeout = 60);

static void push(Uint32 type, int x, int y)
{
    SDL_Event ev;
    memset(&ev, 0, sizeof ev);
    ev.type = type;
    if (type == SDL_MOUSEMOTION) {
        ev.motion.x = x;
        ev.motion.y = y;
    } else {
        ev.button.button = SDL_BUTTON_LEFT;
        ev.button.state = type == SDL_MOUSEBUTTONDOWN ? SDL_PRESSED : SDL_RELEASED;
        ev.button.x = x;
        ev.button.y = y;
    }
    cr_assert_eq(SDL_PushEvent(&ev), 1);
}

static void key(SDL_Keycode sym)
{
    SDL_Event ev;
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_KEYDOWN;
    ev.key.state = SDL_PRESSED;
    ev.key.keysym.sym = sym;
    cr_assert_eq(SDL_PushEvent(&ev), 1);
    rs_app_iterate(app, 0);
}

/* A click in the middle of the row of ray `node`; returns the core's position after it. */
static long long click_ray(int node)
{
    const rs_view *v = rs_app_view(app);
    const rs_rect r = rs_layout_view_panel(v, W, H, RS_PANEL_EQUATIONS);
    rs_tree_row rows[RS_TREE_NODES];
    int more, row = -1;
    const int n = rs_tree_rows(r, v, rows, RS_TREE_NODES, &more);
    for (int i = 0; i < n && row < 0; i++)
        if (rows[i].node == node && rows[i].term < 0)
            row = i;
    cr_assert_geq(row, 0, "ray %d has a row", node);
    const rs_rect in = rs_panel_content(r, v);
    const double px = rs_text_body(r, v), lh = px * 1.38;
    const int x = (int)(in.x + in.w / 2), y = (int)(in.y + px * 0.3 + (row + 0.5) * lh);
    push(SDL_MOUSEMOTION, x, y);
    push(SDL_MOUSEBUTTONDOWN, x, y);
    push(SDL_MOUSEBUTTONUP, x, y);
    rs_app_iterate(app, 0);
    return rs_app_door(app)->state(rs_app_core(app))->pos;
}

/* The sub-step that led to the core's position, as the panels see it. */
static rs_substep last(void)
{
    rs_snap s = {0};
    rs_error e;
    cr_assert_eq(rs_app_door(app)->fill(&s, rs_app_core(app), &e), RS_OK);
    const rs_substep l = s.last;
    rs_snap_free(&s);
    return l;
}

Test(tree_click, a_click_steps_to_the_rays_sub_step)
{
    const rs_door *d = rs_app_door(app);
    rs_core *c = rs_app_core(app);
    const rs_action run = {.kind = RS_ACT_RUN_TO_PIXEL, .x = 14, .y = 16, .index = -1};
    cr_assert_eq(rs_app_apply(app, &run), RS_OK);
    rs_app_iterate(app, 0);
    cr_assert(!rs_app_view(app)->show_tree);
    key(SDLK_y);
    cr_assert(rs_app_view(app)->show_tree, "Y shows the tree");
    const long long begin = d->pixel_begin(c, 14, 16);
    /* the pixel's sub-steps: BUILD_V, 3 tests, CHOOSE; LIGHT 0 with its
     * shadow ray's 3 tests; LIGHT 1, 3 tests; REFLECT: the mirror ray's 3
     * tests, CHOOSE, and (no light faces that hit) REFLECT: ... */
    const long long at3 = 1 + 3 + 1 + 1 + 3 + 1 + 3; /* the first REFLECT */
    long long pos = click_ray(3);
    cr_assert_eq(pos, begin + at3 + 1, "the mirror ray: just after its REFLECT (%lld)", pos - begin);
    cr_expect_eq(last().phase, RS_PHASE_REFLECT);
    pos = click_ray(1);
    cr_expect_eq(pos, begin + 1 + 3 + 1 + 1, "light 0's shadow ray: just after LIGHT 0");
    cr_expect_eq(last().phase, RS_PHASE_LIGHT);
    cr_expect_eq(last().light, 0);
    pos = click_ray(0);
    cr_expect_eq(pos, begin + 1, "the primary ray: just after BUILD_V");
    cr_expect_eq(last().phase, RS_PHASE_BUILD_V);
    key(SDLK_y);
    cr_expect(!rs_app_view(app)->show_tree, "Y again: the equations");
}
