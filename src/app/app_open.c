/*
 * app_open.c — app: the debugger window's life: opening it (the command
 * line, the scene and its warnings, the debugger, SDL and the window at a
 * size that fits the screen, the --actions list), running it as the command
 * line asks (the benchmark, one screenshot, or the loop) and closing it;
 * and the loop's accessors for tests and other hosts.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app_internal.h"
#include "core/options.h"
#include "draw/file.h"
#include "base/i18n.h"

#define DEFAULT_W 1280
#define DEFAULT_H 720

static const char NO_DISPLAY[] =
    N_("raystep: no display; try: xvfb-run -a build/raystep SCENE, or the CLI: "
       "raystep render SCENE -o out.png / raystep trace SCENE --pixel X,Y\n");

/* 1 if SDL can be expected to find a display: a driver was named, or an X11
 * or Wayland session is there. Elsewhere (macOS, Windows) SDL decides. */
static int display_expected(void)
{
#if defined(__unix__) && !defined(__APPLE__)
    return getenv("SDL_VIDEODRIVER") || getenv("DISPLAY") || getenv("WAYLAND_DISPLAY");
#else
    return 1;
#endif
}

/* The window's title: "raystep — lecture.scene". */
static void title_of(const char *path, char *buf, size_t n)
{
    const char *base = strrchr(path, '/');
    snprintf(buf, n, "raystep \u2014 %s", base ? base + 1 : path);
}

/* rs_app_open, or with sides the compare window's (rs_app_open_compare). */
static int open_window(rs_app **out, int argc, char **argv, const rs_options *sides)
{
    *out = NULL;
    rs_app *a = calloc(1, sizeof *a);
    if (!a) {
        rs_app_say("%s", _("raystep: out of memory\n"));
        return 1;
    }
    a->watch.fd = -1;
    rs_accuracy_view_init(&a->acc);
    rs_cost_view_init(&a->cost);
    int status = rs_app_parse_opts(&a->o, argc, argv);
    if (status) {
        free(a);
        return status;
    }
    if (sides && a->o.layout_json) {
        rs_app_say("%s", _("raystep: compare: --layout-json describes the one-column window\n"));
        free(a);
        return 2;
    }
    if (sides) { /* the left column is the window's own core */
        a->o.sides = sides;
        a->o.reading = sides[0].reading;
        a->o.formula = sides[0].formula;
        if (sides[0].precision >= 0)
            a->o.precision = sides[0].precision;
    }
    rs_error e;
    char line[1024];
    rs_file_input(a->o.scene); /* by name: what a reload puts there is protected too */
    a->door = rs_door_of(a->o.precision);
    if (!a->door) {
        rs_app_say("raystep: %s\n", _("this program holds one precision only"));
        free(a);
        return 2;
    }
    const rs_core_source src = {.path = a->o.scene};
    if (!(a->core = a->door->open(&src, a->o.reading, a->o.formula, NULL, &e))) {
        rs_error_format_tr(&e, rs_tr, line, sizeof line);
        rs_app_say("%s\n", line);
        free(a);
        return e.status == RS_ERR_NOMEM ? 1 : 2; /* memory, as render says it; else the scene or its camera */
    }
    const rs_core_state *s = rs_app_state(a);
    for (int i = 0; i < s->nwarnings && i < RS_CORE_WARNINGS; i++) {
        rs_error w;
        a->door->warning(a->core, i, &w);
        rs_error_text(&w, rs_tr, line, sizeof line);
        rs_app_say("%s:%d:%d: %s %s\n", s->file, w.line, w.col, _("warning:"), line);
    }
    /* a desktop tool, not a game: keep the compositor and the screensaver */
    SDL_SetHint(SDL_HINT_VIDEO_X11_NET_WM_BYPASS_COMPOSITOR, "0");
    SDL_SetHint(SDL_HINT_VIDEO_ALLOW_SCREENSAVER, "1");
    if (!display_expected() || SDL_Init(SDL_INIT_VIDEO) != 0) {
        if (display_expected())
            rs_app_say(_("raystep: SDL: %s\n"), SDL_GetError());
        rs_app_say("%s", _(NO_DISPLAY));
        rs_app_close(a);
        return 1;
    }
    int w = a->o.width ? a->o.width : DEFAULT_W, h = a->o.height ? a->o.height : DEFAULT_H;
    SDL_Rect usable;
    if (!a->o.width && SDL_GetDisplayUsableBounds(0, &usable) == 0 && usable.w > 0 &&
        (usable.w < w || usable.h < h)) {
        w = usable.w * 9 / 10;
        h = usable.h * 9 / 10;
    }
    char title[300];
    title_of(a->o.scene, title, sizeof title);
    if (rs_window_open(&a->win, title, w, h, &e) != RS_OK) {
        rs_app_report(&e);
        rs_app_say("%s", _(NO_DISPLAY));
        rs_app_close(a);
        return 1;
    }
    rs_view_init(&a->view);
    a->ptr.panel = -1;
    a->mark = -1;
    rs_app_use_core(a);
    a->view.student = rs_app_student(); /* raystep check --debug, else NULL */
    a->view.help = rs_commands_help(&a->view.nhelp);
    const int from_state = rs_app_open_state(a); /* raystep open: its view and step */
    if (a->o.theme >= 0)
        a->view.theme = (rs_theme_id)a->o.theme;
    /* --lang, else the environment (or the program's --lang, rs_lang_set) */
    if (a->o.lang >= 0 || !from_state)
        a->view.lang = a->o.lang >= 0 ? a->o.lang : rs_lang_current();
    rs_lang_set(a->view.lang);
    a->dirty = 1;
    /* a compare window has two cores of the scene: no live reload */
    if (!a->o.screenshot && !a->o.bench && !sides)
        rs_watch_open(&a->watch, a->o.scene); /* without it, no live reload, but a window */
    if ((sides && (status = rs_app_compare_open(a)) != 0) ||
        (status = rs_app_apply_list(a, a->o.actions)) != 0) {
        rs_app_close(a);
        return status;
    }
    *out = a;
    return 0;
}

int rs_app_open(rs_app **out, int argc, char **argv) { return open_window(out, argc, argv, NULL); }

int rs_app_open_compare(rs_app **out, int argc, char **argv, const rs_options *sides)
{
    return open_window(out, argc, argv, sides);
}

void rs_app_use_core(rs_app *a)
{
    const rs_core_state *s = rs_app_state(a);
    a->view.core = a->core;
    a->view.fill = a->door->fill;
    a->view.break_xy = &s->settings->pixel[0].x;
    a->view.nbreak = &s->settings->npixel;
}

/* Stops a render under way and frees what the app holds. */
void rs_app_close(rs_app *a)
{
    if (!a)
        return;
    if (a->win.win)
        rs_window_close(&a->win);
    if (SDL_WasInit(SDL_INIT_VIDEO))
        SDL_Quit();
    rs_worker_cancel(&a->job);
    rs_watch_close(&a->watch);
    rs_accuracy_view_free(&a->acc);
    rs_cost_view_free(&a->cost);
    rs_app_compare_close(a);
    a->door->close(a->core);
    free(a);
}

/* Runs the window as the command line asked: the benchmark, one
 * screenshot, or the interactive loop until it is closed. */
int rs_app_run(rs_app *a)
{
    rs_error e;
    int status = 0;
    /* a run the actions started goes on, as if time passed, to where it stops */
    if (a->o.screenshot && rs_app_state(a)->running)
        a->door->tick(a->core, 1e9);
    if (a->o.save_state && rs_app_save_state(a, a->o.save_state) != 0)
        return 1;
    if (a->o.bench) {
        rs_app_bench(a);
    } else if (a->o.screenshot) {
        if (rs_app_draw(a, a->o.screenshot, &e) != RS_OK) {
            rs_app_report(&e);
            status = 1;
        }
    } else {
        while (rs_app_iterate(a, -1))
            ;
    }
    return status;
}

int rs_app_main(int argc, char **argv)
{
    rs_app *a;
    int status = rs_app_open(&a, argc, argv);
    if (status)
        return status;
    status = rs_app_run(a);
    rs_app_close(a);
    return status;
}

const struct rs_door *rs_app_door(const rs_app *a) { return a->door; }
struct rs_core *rs_app_core(rs_app *a) { return a->core; }
struct rs_view *rs_app_view(rs_app *a) { return &a->view; }
int rs_app_frames(const rs_app *a) { return a->frames; }
int rs_app_rendering(const rs_app *a) { return a->job.active; }

long rs_app_frame_pixel(const rs_app *a, double x, double y)
{
    if (!a->win.surface)
        return -1;
    int lw, lh;
    double scale;
    rs_window_size(&a->win, &lw, &lh, &scale);
    const int px = (int)floor(x * scale), py = (int)floor(y * scale);
    if (px < 0 || py < 0 || px >= a->win.px_w || py >= a->win.px_h)
        return -1;
    cairo_surface_flush(a->win.surface);
    const unsigned char *row = cairo_image_surface_get_data(a->win.surface) +
                               (size_t)py * (size_t)cairo_image_surface_get_stride(a->win.surface);
    uint32_t v;
    memcpy(&v, row + (size_t)px * 4, 4);
    return (long)(v & 0xFFFFFFu);
}
