/*
 * test_compare_window.c — the compare window (raystep compare) driven
 * through its real loop with SDL's dummy video driver: one cursor moves
 * both columns, G goes to the next pixel where they differ, a click in
 * either picture moves both.
 *
 * The scene is scenes/lecture-16x12.scene. The lock-step is checked against
 * its definition (app_compare.c, docs/compare.md), restated here from the
 * two cores' own positions: the same camera step, or the same pixel with
 * the same count of its sub-steps done — all of the right's when the left
 * has done all of its own or the right has fewer. The pairs compared read
 * the lecture as written against fixed (4 slips, another stepping: other
 * sub-step counts per pixel) and direct against incremental stepping.
 */
#include <criterion/criterion.h>
#include <SDL.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "app/commands.h"
#include "base/compare_diff.h"
#include "core/door.h"
#include "core/options.h"
#include "draw/layout.h"
#include "draw/view.h"

#define SCENE16 "scenes/lecture-16x12.scene"

static rs_app *app;

static int Tx = 16, Ty = 12; /* the scene's screen */

static void open_scene(const char *scene, rs_options left, rs_options right)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    char *argv[] = {(char *)scene, "--size", "1280x720", NULL};
    const rs_options sides[2] = {left, right};
    cr_assert_eq(rs_app_open_compare(&app, 3, argv, sides), 0);
    cr_assert_not_null(app);
    rs_app_iterate(app, 0); /* the first frame */
    const rs_core_state *s = rs_app_door(app)->state(rs_app_core(app));
    Tx = s->Tx, Ty = s->Ty;
}

static void open_compare(rs_options left, rs_options right) { open_scene(SCENE16, left, right); }

static rs_options fixed(void) { return (rs_options){rs_reading_fixed(), RS_FORMULA_STABLE, -1, ""}; }

static rs_options as_written(void) { return (rs_options){rs_reading_as_written(), RS_FORMULA_STABLE, -1, ""}; }

static rs_options incremental(void)
{
    rs_options o = fixed();
    o.reading.stepping = RS_STEPPING_INCREMENTAL;
    return o;
}

static void close_app(void)
{
    rs_app_close(app);
    app = NULL;
}

/* A --actions word applied as a key would be. */
static void word(const char *w)
{
    rs_input in;
    rs_error e;
    cr_assert_eq(rs_commands_parse_word(w, strlen(w), &in, &e), RS_OK, "%s: %s", w, e.msg);
    rs_app_input(app, &in);
}

/* The two columns stand where the lock-step says, after `what`. */
static void assert_lock_step(const char *what)
{
    const rs_door *dl, *dr;
    rs_core *l = rs_app_side_core(app, 0, &dl), *r = rs_app_side_core(app, 1, &dr);
    cr_assert_not_null(r);
    const rs_core_state *sl = dl->state(l), *sr = dr->state(r);
    cr_assert_eq(sl->camera, sr->camera, "%s: camera step %d against %d", what, sl->camera, sr->camera);
    cr_assert_eq(sl->progress.x, sr->progress.x, "%s: pixel x %d against %d", what, sl->progress.x,
                 sr->progress.x);
    cr_assert_eq(sl->progress.y, sr->progress.y, "%s: pixel y %d against %d", what, sl->progress.y,
                 sr->progress.y);
    cr_assert_eq(sl->settings->npixel, sr->settings->npixel, "%s: breakpoints", what);
    if (sl->camera < RS_CAM_STEPS || sl->progress.x < 0) {
        cr_assert_eq(sr->pos, 0, "%s: the right at %lld before the first pixel", what, sr->pos);
        return;
    }
    const int x = sl->progress.x, y = sl->progress.y;
    const long long wl = sl->pos - dl->pixel_begin(l, x, y), nl = dl->pixel_steps(l, x, y);
    const long long wr = sr->pos - dr->pixel_begin(r, x, y), nr = dr->pixel_steps(r, x, y);
    const long long want = wl >= nl || wl > nr ? nr : wl;
    cr_assert_eq(wr, want, "%s: pixel (%d, %d): left %lld of %lld sub-steps, right %lld of %lld (want %lld)",
                 what, x, y, wl, nl, wr, nr, want);
}

/* The words a random sequence is made of: every step, the camera's steps
 * (Home's data, F11 into them), breakpoints, a run, the reading toggles. */
static const char *const words[] = {
    "F11", "F10", "Shift+F11", "Right", "Left", "Up", "Down", "Backspace", "Home", "End",
    "Shift+F10", ",", ".", "PgDn", "PgUp", "B", "Shift+B", "F5", "1", "2", "S", "Q",
};

static void random_sequences(unsigned seed, int runs)
{
    srand(seed);
    char what[2048];
    for (int run = 0; run < runs; run++) {
        what[0] = '\0';
        for (int i = 0; i < 40; i++) {
            char w[40];
            const int k = rand() % (int)(sizeof words / sizeof words[0] + 1);
            if (k == (int)(sizeof words / sizeof words[0]))
                snprintf(w, sizeof w, "run-to-pixel:%d:%d", rand() % Tx, rand() % Ty);
            else
                snprintf(w, sizeof w, "%s", words[k]);
            word(w);
            if (strlen(what) + strlen(w) + 2 < sizeof what)
                strcat(strcat(what, what[0] ? "," : ""), w);
            assert_lock_step(what);
        }
        word("Home");
    }
}

Test(compare_window, one_cursor_as_written_against_fixed, .init = NULL, .fini = close_app)
{
    open_compare(as_written(), fixed());
    assert_lock_step("the window opened");
    random_sequences(1, 6);
    random_sequences(26, 6);
}

Test(compare_window, one_cursor_direct_against_incremental, .fini = close_app)
{
    open_compare(fixed(), incremental());
    random_sequences(7, 6);
}

/* With effects, a pixel's sub-steps depend on what its rays hit, so the
 * lecture as written (upside down, among its slips) and fixed step most
 * pixels of scenes/shadows.scene differently: the rule's "fewer sub-steps"
 * cases are met on both sides. */
Test(compare_window, one_cursor_where_the_pixels_step_differently, .fini = close_app)
{
    open_scene("scenes/shadows.scene", as_written(), fixed());
    const rs_door *dl, *dr;
    rs_core *l = rs_app_side_core(app, 0, &dl), *r = rs_app_side_core(app, 1, &dr);
    int more = 0, fewer = 0;
    for (int y = 0; y < Ty; y++)
        for (int x = 0; x < Tx; x++) {
            more += dl->pixel_steps(l, x, y) > dr->pixel_steps(r, x, y);
            fewer += dl->pixel_steps(l, x, y) < dr->pixel_steps(r, x, y);
        }
    cr_assert(more > 0 && fewer > 0, "%d pixels with more sub-steps on the left, %d with fewer", more, fewer);
    random_sequences(3, 4);
}

/* G lands on the differing pixels in scan order, as the engine made from
 * two cores of the test's own reports them. */
Test(compare_window, next_difference_goes_where_the_engine_says, .fini = close_app)
{
    open_compare(fixed(), incremental());
    const rs_door *door = rs_door_of(rs_precision_default);
    cr_assert_not_null(door);
    const rs_core_source src = {.path = SCENE16};
    rs_error e;
    rs_core *a = door->open(&src, fixed().reading, RS_FORMULA_STABLE, NULL, &e);
    rs_core *b = door->open(&src, incremental().reading, RS_FORMULA_STABLE, NULL, &e);
    cr_assert(a && b);
    rs_cmp d = {0};
    cr_assert_eq(rs_cmp_make(&d, (rs_cmp_side){door, a}, (rs_cmp_side){door, b}, 1, &e), RS_OK);
    cr_assert_gt(d.differ, 1, "the two steppings differ at more than one pixel");
    int x = -1, y = 0;
    for (int k = 0; k < 3 && k < d.differ; k++) {
        cr_assert(rs_cmp_next(&d, x, y, RS_CMP_ANY, 0, &x, &y));
        word("G");
        const rs_door *dl;
        const rs_core_state *s = rs_app_door(app)->state(rs_app_core(app));
        (void)dl;
        cr_assert_eq(s->progress.x, x, "difference %d: at x %d, the engine says %d", k + 1, s->progress.x, x);
        cr_assert_eq(s->progress.y, y, "difference %d: at y %d, the engine says %d", k + 1, s->progress.y, y);
        assert_lock_step("G");
    }
    rs_cmp_free(&d);
    door->close(a);
    door->close(b);
}

/* A click on a pixel of the right column's picture runs both columns there. */
Test(compare_window, a_click_in_the_right_picture_moves_both, .fini = close_app)
{
    open_compare(as_written(), fixed());
    rs_view v = *rs_app_view(app);
    v.window_em = rs_compare_em(1280, 720);
    const rs_rect col = rs_compare_column(&v, 1280, 720, 1);
    const rs_rect panel = rs_layout_view_panel(&v, col.w, col.h, RS_PANEL_IMAGE);
    rs_rect pic;
    double cell;
    cr_assert(rs_image_place(&v, panel, &pic, &cell));
    const double mx = col.x + pic.x + (11 + 0.5) * cell, my = col.y + pic.y + (7 + 0.5) * cell;
    SDL_Event ev;
    const Uint32 types[3] = {SDL_MOUSEMOTION, SDL_MOUSEBUTTONDOWN, SDL_MOUSEBUTTONUP};
    for (int i = 0; i < 3; i++) {
        memset(&ev, 0, sizeof ev);
        ev.type = types[i];
        if (i == 0)
            ev.motion.x = (int)mx, ev.motion.y = (int)my;
        else
            ev.button.button = SDL_BUTTON_LEFT, ev.button.x = (int)mx, ev.button.y = (int)my;
        cr_assert_eq(SDL_PushEvent(&ev), 1);
    }
    rs_app_iterate(app, 0);
    const rs_core_state *s = rs_app_door(app)->state(rs_app_core(app));
    cr_assert_eq(s->progress.x, 11);
    cr_assert_eq(s->progress.y, 7);
    assert_lock_step("a click on (11, 7)");
}

/* The keys that would make the columns alike, or show one column only, are
 * refused with the reason, and move nothing. */
Test(compare_window, one_column_keys_are_refused, .fini = close_app)
{
    open_compare(as_written(), fixed());
    word("F10");
    rs_input in;
    rs_error e;
    cr_assert_eq(rs_commands_parse_word("W", 1, &in, &e), RS_OK);
    cr_assert_eq(rs_app_input(app, &in), RS_ERR_USAGE);
    const rs_core_state *s = rs_app_door(app)->state(rs_app_core(app));
    cr_assert_eq(s->reading.errata, rs_reading_as_written().errata);
    assert_lock_step("W refused");
}

/* Two precisions, each column through its own door: float against quad on
 * scenes/far.scene, whose coordinates of about 10⁶ float rounds to tenths,
 * keep one cursor, and G lands on the first pixel the engine, made from
 * the test's own float and quad cores, says differs (docs/accuracy.md: the
 * two pick other objects there). */
Test(compare_window, float_against_quad, .fini = close_app)
{
    const rs_door *f = rs_door_of(RS_PREC_FLOAT), *q = rs_door_of(RS_PREC_QUAD);
    cr_assert(f && q, "this test links every precision's core");
    rs_options left = fixed(), right = fixed();
    left.precision = RS_PREC_FLOAT;
    right.precision = RS_PREC_QUAD;
    open_scene("scenes/far.scene", left, right);
    const rs_door *dl, *dr;
    rs_app_side_core(app, 0, &dl);
    rs_app_side_core(app, 1, &dr);
    cr_assert_eq(dl, f);
    cr_assert_eq(dr, q);
    const rs_core_source src = {.path = "scenes/far.scene"};
    rs_error e;
    rs_core *a = f->open(&src, fixed().reading, RS_FORMULA_STABLE, NULL, &e);
    rs_core *b = q->open(&src, fixed().reading, RS_FORMULA_STABLE, NULL, &e);
    cr_assert(a && b);
    rs_cmp d = {0};
    cr_assert_eq(rs_cmp_make(&d, (rs_cmp_side){f, a}, (rs_cmp_side){q, b}, 1, &e), RS_OK);
    cr_assert_gt(rs_cmp_count(&d, RS_CMP_OBJECT), 0, "float picks another object somewhere");
    word("G");
    const rs_core_state *s = dl->state(rs_app_core(app));
    cr_assert_eq(s->progress.x, d.first_x);
    cr_assert_eq(s->progress.y, d.first_y);
    assert_lock_step("G in float against quad");
    random_sequences(11, 1); /* quad's software arithmetic steps slowly: one run */
    rs_cmp_free(&d);
    f->close(a);
    q->close(b);
}
