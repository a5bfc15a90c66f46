/*
 * window.c — tests: the window's render worker under ThreadSanitizer, for
 * `make test TSAN=1` (Criterion cannot start there, so this is a program of
 * its own that prints TAP lines).
 *
 * It drives the real window loop as tests/app/test_worker.c does, through
 * the paths on which the window and the worker share something: a long
 * frame (1920×1080, 300 spheres) started with End while the schematic is
 * dragged, then stopped by a key (the cancel flag, the join); a short frame
 * (400×300) rendered to its end and installed (the progress counter, the
 * done flag, the image handed over), compared with the render on the
 * calling thread; a slip toggled (a new stepper built on the worker and
 * adopted); F5 to the frame's end; and the cost map (Shift+K) counted on
 * its own thread while the window steps and toggles a slip, and closed
 * while it counts.
 */
#include <SDL.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "core/door.h"
#include "core/render.h"
#include "core/scene.h"
#include "draw/layout.h"
#include "draw/view.h"

static int n, failed;

static void ok(int cond, const char *what)
{
    n++;
    printf("%s %d - %s\n", cond ? "ok" : "not ok", n, what);
    failed += !cond;
}

/* Writes the scene (Tx × Ty, some extra spheres) and opens the window on it. */
static rs_app *open_on(char *path, int Tx, int Ty, int spheres)
{
    strcpy(path, "/tmp/rs-tsan-XXXXXX");
    const int fd = mkstemp(path);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f)
        return NULL;
    fprintf(f, "observer 4 3 10\ntarget 0 1 0\nangle 60\nscreen %d %d\nup 0 1 0\n"
               "plane point 0 0 0 normal 0 1 0 color 0.55 0.55 0.55\n"
               "sphere center 0 1 0 radius 1 color 0.902 0.624 0\n"
               "sphere center -2.5 0.75 -1.5 radius 0.75 color 0.337 0.706 0.914\n",
            Tx, Ty);
    for (int i = 0; i < spheres; i++)
        fprintf(f, "sphere center %d %d %d radius 0.2 color 0.5 0.5 0.5\n", i % 20 - 10,
                i / 20 % 5, -3 - i / 100);
    fclose(f);
    char *argv[] = {path, "--size", "1280x720", NULL};
    rs_app *a;
    if (rs_app_open(&a, 3, argv) != 0)
        return NULL;
    rs_app_iterate(a, 0);
    return a;
}

static void push(SDL_Event *ev)
{
    if (SDL_PushEvent(ev) != 1)
        fprintf(stderr, "SDL_PushEvent: %s\n", SDL_GetError());
}

static void key(SDL_Keycode sym)
{
    SDL_Event ev = {0};
    ev.type = SDL_KEYDOWN;
    ev.key.state = SDL_PRESSED;
    ev.key.keysym.sym = sym;
    push(&ev);
}

static void shift_key(SDL_Keycode sym)
{
    SDL_Event ev = {0};
    ev.type = SDL_KEYDOWN;
    ev.key.state = SDL_PRESSED;
    ev.key.keysym.sym = sym;
    ev.key.keysym.mod = KMOD_LSHIFT;
    push(&ev);
}

/* A left-button drag across the schematic: it orbits while a render runs. */
static void drag_schematic(void)
{
    const rs_rect s = rs_layout_panel(1280, 720, RS_PANEL_SCHEMATIC);
    const int x = (int)(s.x + s.w / 2), y = (int)(s.y + s.h / 2);
    SDL_Event ev = {0};
    ev.type = SDL_MOUSEBUTTONDOWN;
    ev.button.button = SDL_BUTTON_LEFT;
    ev.button.state = SDL_PRESSED;
    ev.button.x = x;
    ev.button.y = y;
    push(&ev);
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_MOUSEMOTION;
    ev.motion.x = x + 60;
    ev.motion.y = y;
    ev.motion.xrel = 60;
    ev.motion.state = SDL_BUTTON(SDL_BUTTON_LEFT);
    push(&ev);
    memset(&ev, 0, sizeof ev);
    ev.type = SDL_MOUSEBUTTONUP;
    ev.button.button = SDL_BUTTON_LEFT;
    ev.button.x = x + 60;
    ev.button.y = y;
    push(&ev);
}

/* Iterates until the render under way is installed; 0 if it never is. */
static int wait_render(rs_app *a)
{
    for (int i = 0; i < 60000 && rs_app_rendering(a); i++)
        rs_app_iterate(a, 5);
    return !rs_app_rendering(a);
}

static const rs_core_state *state(rs_app *a) { return rs_app_door(a)->state(rs_app_core(a)); }

/* 1 if the frame shown is the render of the window's scene file on this thread. */
static int is_direct_render(rs_app *a, const char *path)
{
    const rs_core_state *d = state(a);
    rs_scene sc;
    rs_camera c;
    rs_image im;
    rs_snap s = {0};
    rs_error e;
    if (rs_scene_load(&sc, path, NULL) != RS_OK)
        return 0;
    if (rs_scene_camera(&sc, d->reading, &c, NULL) != RS_OK ||
        rs_image_init(&im, c.d.Tx, c.d.Ty, NULL) != RS_OK) {
        rs_scene_free(&sc);
        return 0;
    }
    int same = rs_render(&sc, &c, d->formula, &im, NULL) == RS_OK &&
               rs_app_door(a)->fill(&s, rs_app_core(a), &e) == RS_OK && s.w == im.w && s.h == im.h &&
               memcmp(im.px, s.px, (size_t)im.w * (size_t)im.h * sizeof *im.px) == 0;
    rs_snap_free(&s);
    rs_image_free(&im);
    rs_scene_free(&sc);
    return same;
}

int main(void)
{
    char path[64];
    setenv("SDL_VIDEODRIVER", "dummy", 1);

    rs_app *a = open_on(path, 1920, 1080, 300);
    ok(a != NULL, "the window opens on a 1920×1080 scene");
    if (a) {
        key(SDLK_END);
        rs_app_iterate(a, 0);
        ok(rs_app_rendering(a), "End starts the long frame's render on its own thread");
        drag_schematic();
        for (int i = 0; i < 5; i++)
            rs_app_iterate(a, 5);
        key(SDLK_t);
        rs_app_iterate(a, 0);
        ok(!rs_app_rendering(a) && state(a)->pos == 0,
           "a key stops it, while the schematic orbits, and nothing moved");
        rs_app_close(a);
    }
    unlink(path);

    a = open_on(path, 400, 300, 0);
    ok(a != NULL, "the window opens on a 400×300 scene");
    if (a) {
        const rs_core_state *d = state(a);
        key(SDLK_END);
        rs_app_iterate(a, 0);
        ok(wait_render(a) && d->pos == d->total && is_direct_render(a, path),
           "End: the worker's frame is installed, the render on one thread");
        rs_action to = {.kind = RS_ACT_RUN_TO_PIXEL, .x = 10, .y = 20};
        rs_app_apply(a, &to);
        const long long pos = d->pos;
        key(SDLK_1);
        rs_app_iterate(a, 0);
        ok(wait_render(a) && d->reading.errata == RS_SLIP_ROW_RESET && d->pos == pos,
           "a slip toggled: the stepper built on the worker is adopted at the same step");
        key(SDLK_F5);
        rs_app_iterate(a, 0);
        ok(wait_render(a) && d->pos == d->total && is_direct_render(a, path),
           "F5 runs to the end from the new reading's frame");
        rs_app_close(a);
    }
    unlink(path);

    /* The cost map (Shift+K) of a long frame, counted on a thread of its own
     * (on every core) while the window steps and a slip is toggled (the
     * render worker builds the new stepper meanwhile, the count is stopped
     * and started again), then the window closed in the middle of a count. */
    a = open_on(path, 400, 300, 0);
    ok(a != NULL, "the window opens on a 400×300 scene again");
    if (a) {
        const rs_view *v = rs_app_view(a);
        shift_key(SDLK_k);
        rs_app_iterate(a, 0);
        ok(v->cost_counting && !v->cost_map, "Shift+K: the cost map is counted on its own thread");
        key(SDLK_RIGHT);
        rs_app_iterate(a, 0);
        key(SDLK_1);
        rs_app_iterate(a, 0);
        for (int i = 0; i < 60000 && !(v->cost_map && !rs_app_rendering(a)); i++)
            rs_app_iterate(a, 5);
        rs_cost_map m = {0};
        rs_error e;
        const int counted = rs_app_door(a)->cost(rs_app_core(a), &m, &e) == RS_OK;
        ok(counted && v->cost_map && v->cost_map->tests_total == m.tests_total &&
               memcmp(v->cost_map->tests, m.tests, (size_t)400 * 300 * sizeof *m.tests) == 0 &&
               state(a)->reading.errata == RS_SLIP_ROW_RESET,
           "the map arrives, the new reading's, as the core counts it on this thread");
        rs_cost_map_free(&m);
        shift_key(SDLK_k);
        rs_app_iterate(a, 0);
        shift_key(SDLK_k);
        rs_app_iterate(a, 0);
        ok(v->cost_map && !v->cost_counting, "Shift+K twice: the map kept, shown at once");
        key(SDLK_2);
        rs_app_iterate(a, 0);
        /* the frame that installs the new reading's render starts its count */
        ok(wait_render(a) && v->cost_counting, "another slip: counted again, in its reading");
        rs_app_close(a); /* stops the count and joins it before the scene is freed */
    }
    unlink(path);
    printf("%d passed, %d failed\n", n - failed, failed);
    return failed != 0;
}
