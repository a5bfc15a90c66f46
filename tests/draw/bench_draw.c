/*
 * bench_draw.c — times a full redraw of the debugger window (draw layer).
 *
 * `make bench` builds and runs it: build/tests/draw/bench_draw [scene ...]
 * For each scene (default: scenes/lecture.scene and scenes/lecture-16x12.scene)
 * and each window size (1024×768, 1920×1080) it draws the window, halfway
 * through the frame, into an image surface 50 times and prints the mean and
 * the worst time of one redraw, with the first (cold) draw reported apart,
 * then the time of each panel alone. Times are the thread's CPU time, so that
 * other work on the machine does not blur them.
 */
#include <stdio.h>
#include <time.h>

#include "core/scene.h"
#include "core/snap_fill.h"
#include "core/stepper.h"
#include "draw/view.h"

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

/* Times rs_draw_window on a w × h surface; returns 0, or 1 if the scene
 * cannot be loaded. */
static int bench(const char *path, int w, int h)
{
    rs_scene s;
    rs_error e;
    rs_stepper st;
    if (rs_scene_load(&s, path, &e) != RS_OK ||
        rs_stepper_init(&st, &s, rs_reading_fixed(), RS_FORMULA_STABLE, &e) != RS_OK) {
        fprintf(stderr, "bench_draw: %s: %s\n", path, e.msg);
        return 1;
    }
    rs_stepper_seek(&st, st.total / 2 + 2);
    rs_view v;
    rs_view_init(&v);
    v.core = &st;
    v.fill = rs_snap_fill_from;
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t *cr = cairo_create(sf);
    const int n = 50;
    double t0 = now_ms();
    rs_draw_window(cr, w, h, &v);
    double cold = now_ms() - t0, sum = 0, worst = 0;
    for (int i = 0; i < n; i++) {
        double a = now_ms();
        rs_draw_window(cr, w, h, &v);
        double d = now_ms() - a;
        sum += d;
        worst = d > worst ? d : worst;
    }
    printf("%-30s %4d×%-4d  first %6.2f ms   mean %6.2f ms   worst %6.2f ms\n", path, w, h, cold,
           sum / n, worst);
    /* Where the time goes: each panel alone, in its place in the window. */
    static void (*const panel[])(cairo_t *, rs_rect, const rs_view *) = {rs_draw_image, rs_draw_schematic,
                                                                          rs_draw_code, rs_draw_equations};
    static const char *const name[] = {"image", "schematic", "code", "equations"};
    printf("   ");
    for (int p = 0; p < 4; p++) {
        rs_rect r = rs_layout_panel(w, h, p);
        double a = now_ms();
        for (int i = 0; i < n; i++)
            panel[p](cr, r, &v);
        printf("  %s %.2f ms", name[p], (now_ms() - a) / n);
    }
    printf("\n");
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
    rs_stepper_free(&st);
    rs_scene_free(&s);
    return 0;
}

int main(int argc, char **argv)
{
    static const char *const def[] = {"scenes/lecture.scene", "scenes/lecture-16x12.scene"};
    const char *const *scenes = argc > 1 ? (const char *const *)argv + 1 : def;
    int ns = argc > 1 ? argc - 1 : 2, bad = 0;
    for (int i = 0; i < ns; i++) {
        bad |= bench(scenes[i], 1024, 768);
        bad |= bench(scenes[i], 1920, 1080);
    }
    return bad;
}
