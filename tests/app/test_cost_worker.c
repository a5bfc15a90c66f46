/*
 * test_cost_worker.c — the window's cost map (Shift+K) of a long frame,
 * counted off the window's thread: the key returns with the count under
 * way and the panel saying so, the window keeps answering meanwhile, and
 * the map that arrives holds, pixel by pixel, the counts `render --cost-map`
 * writes (the door's shot_cost, the same scene read afresh); a reading
 * toggled while it counts is counted again, in the new reading.
 *
 * The scene: 400 × 300 (120 000 samples, more than RS_WORKER_INLINE), lit
 * with shadows, the lecture's objects: a count of some tens of ms.
 */
#include <criterion/criterion.h>
#include <SDL.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "app/worker.h"
#include "core/door.h"
#include "draw/view.h"

static rs_app *app;
static char path[64];

static void open_app(void)
{
    snprintf(path, sizeof path, "/tmp/rs-cost-XXXXXX");
    const int fd = mkstemp(path);
    cr_assert(fd >= 0);
    FILE *f = fdopen(fd, "w");
    fprintf(f, "observer 4 3 10\ntarget 0 1 0\nangle 60\nscreen 400 300\nup 0 1 0\n"
               "effects lambert shadows\nlight position 5 8 6 color 1 1 1\n"
               "plane point 0 0 0 normal 0 1 0 color 0.55 0.55 0.55\n"
               "sphere center 0 1 0 radius 1 color 0.902 0.624 0\n"
               "sphere center -2.5 0.75 -1.5 radius 0.75 color 0.337 0.706 0.914\n"
               "sphere center 2 0.5 1.5 radius 0.5 color 0 0.62 0.451\n");
    fclose(f);
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    char *argv[] = {path, "--size", "1280x720", NULL};
    cr_assert_eq(rs_app_open(&app, 3, argv), 0);
    rs_app_iterate(app, 0);
}

static void close_app(void)
{
    rs_app_close(app);
    app = NULL;
    unlink(path);
}

TestSuite(cost_worker, .init = open_app, .fini = close_app, .timeout = 120);

static void key(SDL_Keycode sym, Uint16 mod)
{
    SDL_Event ev;
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_KEYDOWN;
    ev.key.state = SDL_PRESSED;
    ev.key.keysym.sym = sym;
    ev.key.keysym.mod = mod;
    cr_assert_eq(SDL_PushEvent(&ev), 1);
}

static const rs_core_state *state(void) { return rs_app_door(app)->state(rs_app_core(app)); }

/* Iterates until the map is in (a generous bound: the count takes tens of
 * ms alone, seconds on a loaded machine). */
static const rs_cost_map *wait_for_map(void)
{
    const rs_view *v = rs_app_view(app);
    for (int i = 0; i < 60000 && !v->cost_map; i++)
        rs_app_iterate(app, 1);
    cr_assert_not_null(v->cost_map, "the map arrived");
    cr_assert(!v->cost_counting);
    return v->cost_map;
}

/* What `render --cost-map` counts of the scene file in reading r. */
static void rendered_counts(rs_reading r, rs_cost_map *m)
{
    const rs_door *d = rs_app_door(app);
    const rs_core_source src = {.path = path};
    rs_error e;
    rs_shot *s = d->shot_open(&src, &e);
    cr_assert_not_null(s, "%s", e.msg);
    cr_assert_eq(d->shot_camera(s, r, 0, 0, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(d->shot_cost(s, RS_FORMULA_STABLE, m, &e), RS_OK, "%s", e.msg);
    d->shot_close(s);
}

static void same_map(const rs_cost_map *got, const rs_cost_map *want)
{
    cr_assert_eq(got->Tx, 400);
    cr_assert_eq(got->Ty, 300);
    const size_t n = (size_t)400 * 300;
    cr_assert_eq(memcmp(got->tests, want->tests, n * sizeof *got->tests), 0, "tests per pixel");
    cr_assert_eq(memcmp(got->rays, want->rays, n * sizeof *got->rays), 0, "rays per pixel");
    cr_assert_eq(got->tests_total, want->tests_total);
    cr_assert_eq(got->lecture_tests, want->lecture_tests);
    cr_assert_eq(got->rays_total.shadow, want->rays_total.shadow);
    cr_assert_gt(got->rays_total.shadow, 0ULL, "the frame casts shadow rays");
}

Test(cost_worker, shift_k_returns_at_once_and_the_map_arrives)
{
    rs_view *v = rs_app_view(app);
    cr_assert_eq(rs_worker_long(rs_app_door(app), rs_app_core(app)), 1, "a long frame");
    key(SDLK_k, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    /* the frame just drawn started the count and did not wait for it */
    cr_assert(v->cost_view);
    cr_assert(v->cost_counting, "counting off the window's thread");
    cr_assert_null(v->cost_map);
    cr_assert(v->cost_percent >= 0 && v->cost_percent <= 100);
    /* the window answers a step meanwhile */
    const long long pos = state()->pos;
    key(SDLK_RIGHT, 0);
    rs_app_iterate(app, 0);
    cr_assert_gt(state()->pos, pos, "a step while the map is counted");
    const rs_cost_map *m = wait_for_map();
    rs_cost_map want;
    rendered_counts(state()->reading, &want);
    same_map(m, &want);
    rs_cost_map_free(&want);
    /* kept: the key again and again shows the same counts, counted once */
    key(SDLK_k, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_assert(!v->cost_view && !v->cost_counting && !v->cost_map);
    key(SDLK_k, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_assert_not_null(v->cost_map, "the map kept is shown at once");
}

Test(cost_worker, a_reading_toggled_while_counting_is_counted_again)
{
    rs_view *v = rs_app_view(app);
    key(SDLK_k, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_assert(v->cost_counting);
    key(SDLK_w, 0); /* the lecture as printed: its slips change the rays */
    rs_app_iterate(app, 0);
    const rs_reading r = state()->reading;
    const rs_reading fixed = rs_reading_fixed();
    cr_assert_neq(r.errata, fixed.errata, "W changed the reading");
    const rs_cost_map *m = wait_for_map();
    rs_cost_map want, old;
    rendered_counts(r, &want);
    rendered_counts(fixed, &old);
    const size_t n = (size_t)400 * 300;
    cr_assert_neq(memcmp(want.tests, old.tests, n * sizeof *want.tests), 0,
                  "the two readings cost differently, pixel by pixel");
    same_map(m, &want);
    rs_cost_map_free(&want);
    rs_cost_map_free(&old);
}

Test(cost_worker, leaving_the_view_or_closing_stops_the_count)
{
    rs_view *v = rs_app_view(app);
    key(SDLK_k, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_assert(v->cost_counting);
    key(SDLK_k, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_assert(!v->cost_view && !v->cost_counting);
    key(SDLK_k, KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_assert(v->cost_counting, "counted again from the start");
    /* close_app closes the window while it counts: the count is stopped and
     * joined before the scene is freed (ASan and TSan builds check it) */
}
