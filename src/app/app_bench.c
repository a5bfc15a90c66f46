/*
 * app_bench.c — app: the window's benchmark (--bench N, what `make bench`
 * runs): N steps with their redraw at each size, drawn whole and drawn as
 * the window does (only what changed), their time split into the step, the
 * drawing and the upload, and the ratio of the two ways' CPU time.
 */
#include <stdio.h>
#include <time.h>

#include "app/app_internal.h"

/* This thread's CPU time in ms: unlike the wall clock, it does not grow
 * when other programs share the machine. */
static double cpu_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

/* Times steps with a redraw each at w × h: into, over, back by a pixel, in
 * turn, from the middle of the frame, where the picture, the schematic and
 * the equations all have the most to show. whole: every frame drawn and
 * uploaded whole, as before the window drew only what changed; else as the
 * window draws. Each step is split into the debugger's work, drawing, and
 * uploading and presenting. Returns the mean CPU time per step. */
static double bench_size(rs_app *a, int w, int h, int whole)
{
    static const rs_action_kind cycle[3] = {RS_ACT_STEP_INTO, RS_ACT_STEP_OVER, RS_ACT_BACK_PIXEL};
    SDL_SetWindowSize(a->win.win, w, h);
    rs_action mid = {.kind = RS_ACT_RUN_TO_PIXEL, .x = rs_app_state(a)->Tx / 2,
                     .y = rs_app_state(a)->Ty / 2};
    rs_app_apply(a, &mid);
    rs_error e;
    rs_app_draw(a, NULL, &e); /* the first frame allocates the surface and loads the fonts */
    double sum = 0, max = 0, part[3] = {0, 0, 0}, cpu = 0;
    for (int i = 0; i < a->o.bench; i++) {
        const double c0 = cpu_ms();
        const Uint64 t0 = SDL_GetPerformanceCounter();
        rs_action act = {.kind = cycle[i % 3]};
        rs_app_apply(a, &act);
        const double t_step = rs_app_ms_since(t0);
        cairo_t *cr = rs_window_begin(&a->win);
        int lw, lh;
        rs_window_size(&a->win, &lw, &lh, &a->view.device_scale);
        rs_app_update_note(a);
        if (whole)
            rs_redraw_reset(&a->redraw);
        rs_rect changed[RS_REDRAW_RECTS];
        const int n = rs_draw_window_changes(cr, lw, lh, &a->view, &a->redraw, changed, RS_REDRAW_RECTS);
        cairo_surface_flush(a->win.surface);
        const double t_draw = rs_app_ms_since(t0);
        rs_window_end_rects(&a->win, cr, changed, n, NULL, &e);
        const double ms = rs_app_ms_since(t0);
        cpu += cpu_ms() - c0;
        part[0] += t_step;
        part[1] += t_draw - t_step;
        part[2] += ms - t_draw;
        sum += ms;
        max = ms > max ? ms : max;
    }
    const double n = a->o.bench;
    printf("window %dx%d (%dx%d pixels), %s: %d steps, mean %.2f ms, max %.2f ms"
           " (step %.2f, draw %.2f, upload and present %.2f); CPU time %.2f ms per step\n",
           w, h, a->win.px_w, a->win.px_h, whole ? "whole redraw" : "redraw of what changed", a->o.bench,
           sum / n, max, part[0] / n, part[1] / n, part[2] / n, cpu / n);
    return cpu / n;
}

/* Both ways at one size, in one run, and their ratio. */
static void bench_both(rs_app *a, int w, int h)
{
    const double whole = bench_size(a, w, h, 1), changed = bench_size(a, w, h, 0);
    printf("window %dx%d: drawing only what changed takes %.2f of the whole redraw's CPU time"
           " (%.2f against %.2f ms per step)\n", w, h, whole > 0 ? changed / whole : 0, changed, whole);
}

/* The scene, the video driver and the renderer, then both ways at each
 * size: the one --size gives, else 1024 × 768 and 1920 × 1080. */
void rs_app_bench(rs_app *a)
{
    SDL_RendererInfo info;
    if (!a->win.ren)
        info.name = "none (the window's own surface)";
    else if (SDL_GetRendererInfo(a->win.ren, &info) != 0)
        info.name = "?";
    printf("scene %s, %d×%d pixels, %d objects; video driver %s, renderer %s\n", a->o.scene,
           rs_app_state(a)->Tx, rs_app_state(a)->Ty, rs_app_state(a)->nobjects,
           SDL_GetCurrentVideoDriver(), info.name);
    if (a->o.width) {
        bench_both(a, a->o.width, a->o.height);
    } else {
        bench_both(a, 1024, 768);
        bench_both(a, 1920, 1080);
    }
}
