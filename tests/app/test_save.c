/*
 * test_save.c — the window's export keys (save.c): Ctrl+S writes the frame
 * shown, Ctrl+M marks a step, Ctrl+Shift+S writes the steps from the mark to
 * here, into --export-dir; the status bar says what was written or why not.
 */
#include <criterion/criterion.h>
#include <SDL.h>
#include <cairo.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/app.h"
#include "app/commands.h"
#include "core/door.h"
#include "draw/layout.h"
#include "draw/view.h"

#define W 1280
#define H 720

static rs_app *app;
static char dir[32];

static void open_in(const char *export_dir)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    char *argv[] = {"scenes/lecture-16x12.scene", "--size", "1280x720", "--export-dir",
                    (char *)export_dir, NULL};
    cr_assert_eq(rs_app_open(&app, 5, argv), 0);
    rs_app_iterate(app, 0);
}

static void setup(void)
{
    snprintf(dir, sizeof dir, "/tmp/rs-save-XXXXXX");
    cr_assert_not_null(mkdtemp(dir));
    open_in(dir);
}

static void teardown(void)
{
    rs_app_close(app);
    char cmd[64];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    cr_expect_eq(system(cmd), 0);
}

TestSuite(save, .init = setup, .fini = teardown, .timeout = 30);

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

static int entries(const char *path)
{
    DIR *d = opendir(path);
    cr_assert_not_null(d);
    int n = 0;
    struct dirent *de;
    while ((de = readdir(d)))
        n += strcmp(de->d_name, ".") != 0 && strcmp(de->d_name, "..") != 0; /* temporaries count */
    closedir(d);
    return n;
}

static const char *note(void) { return rs_app_view(app)->note ? rs_app_view(app)->note : ""; }

/* The exported frame is the window's drawing above the status bar (which
 * says, on screen only, what was exported): every channel within 8, the
 * rounding a gradient or an antialiased edge gets when the window draws
 * only what changed under a clip (tests/draw/test_redraw.c). */
Test(save, ctrl_s_writes_the_frame_shown)
{
    for (int i = 0; i < 3; i++)
        key(SDLK_F10, 0);
    key(SDLK_F11, 0);
    key(SDLK_F11, 0);
    rs_app_iterate(app, 0); /* pixel (3, 0) after two sub-steps */
    key(SDLK_s, KMOD_LCTRL);
    rs_app_iterate(app, 0);
    char want[128];
    snprintf(want, sizeof want, "exported %s/lecture-16x12-x3-y0-s2.png", dir);
    cr_expect(strstr(note(), want), "status bar: %s", note());
    snprintf(want, sizeof want, "%s/lecture-16x12-x3-y0-s2.png", dir);
    cairo_surface_t *s = cairo_image_surface_create_from_png(want);
    cr_assert_eq(cairo_surface_status(s), CAIRO_STATUS_SUCCESS, "%s", want);
    cr_expect_eq(cairo_image_surface_get_width(s), W);
    cr_expect_eq(cairo_image_surface_get_height(s), H);
    const rs_rect bar = rs_layout_panel(W, H, RS_PANEL_STATUS);
    const unsigned char *d = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    long bad = 0;
    for (int y = 0; y < (int)bar.y; y += 2)
        for (int x = 0; x < W; x += 2) {
            uint32_t v;
            memcpy(&v, d + (size_t)y * stride + 4 * x, 4);
            const long w = rs_app_frame_pixel(app, x, y);
            for (int c = 0; c < 24; c += 8)
                if (abs((int)((v >> c) & 0xff) - (int)((w >> c) & 0xff)) > 8) {
                    bad++;
                    break;
                }
        }
    cr_expect_eq(bad, 0, "%ld pixels differ from the window by more than 8", bad);
    cairo_surface_destroy(s);
}

Test(save, a_marked_range_is_numbered_files)
{
    key(SDLK_F10, 0);
    key(SDLK_m, KMOD_LCTRL); /* after pixel (0, 0) */
    for (int i = 0; i < 3; i++)
        key(SDLK_F10, 0);
    rs_app_iterate(app, 0);
    cr_expect(strstr(note(), "mark: (0, 0)"), "status bar: %s", note());
    key(SDLK_s, KMOD_LCTRL | KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    char want[160];
    snprintf(want, sizeof want, "exported 4 files: %s/lecture-16x12-x0-y0-to-x3-y0-0001.png", dir);
    cr_expect(strstr(note(), want), "status bar: %s", note());
    cr_expect_eq(entries(dir), 4);
    for (int i = 1; i <= 4; i++) {
        snprintf(want, sizeof want, "%s/lecture-16x12-x0-y0-to-x3-y0-%04d.png", dir, i);
        cr_expect_eq(access(want, R_OK), 0, "%s", want);
    }
    cr_expect_eq(rs_app_door(app)->state(rs_app_core(app))->pos, 4 * 7, "exporting does not move the debugger");
}

/* Inside one pixel, the range is its sub-steps. */
Test(save, a_range_inside_a_pixel_is_its_sub_steps)
{
    key(SDLK_F11, 0);
    key(SDLK_m, KMOD_LCTRL);
    for (int i = 0; i < 4; i++)
        key(SDLK_F11, 0);
    key(SDLK_s, KMOD_LCTRL | KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_expect_eq(entries(dir), 5, "sub-steps 1 to 5 of pixel (0, 0)");
}

Test(save, no_mark_no_range)
{
    key(SDLK_s, KMOD_LCTRL | KMOD_LSHIFT);
    rs_app_iterate(app, 0);
    cr_expect(strstr(note(), "no mark"), "status bar: %s", note());
    cr_expect_eq(entries(dir), 0);
}

/* As root permissions do not stop a write: the folder is under a regular file. */
Test(save, an_unwritable_folder_is_reported)
{
    rs_app_close(app);
    char file[64], bad[80];
    snprintf(file, sizeof file, "%s/regular", dir);
    FILE *f = fopen(file, "w");
    cr_assert_not_null(f);
    fclose(f);
    snprintf(bad, sizeof bad, "%s/sub", file);
    open_in(bad);
    key(SDLK_s, KMOD_LCTRL);
    rs_app_iterate(app, 0);
    cr_expect(strstr(note(), "cannot write: Not a directory"), "status bar: %s", note());
    cr_expect_eq(entries(dir), 1, "nothing but the regular file");
}

/* Ctrl+S over a file already there: a 0600 one keeps its mode, a read-only
 * one is left as it was (the window has no --force) and the status bar
 * says why. At position 0 the frame's name is STEM-start.png. */
Test(save, a_file_already_there_keeps_its_mode_or_is_refused_if_read_only)
{
    char path[96];
    snprintf(path, sizeof path, "%s/lecture-16x12-start.png", dir);
    FILE *f = fopen(path, "w");
    cr_assert_not_null(f);
    fputs("old", f);
    fclose(f);
    cr_assert_eq(chmod(path, 0600), 0);
    key(SDLK_s, KMOD_LCTRL);
    rs_app_iterate(app, 0);
    struct stat sb;
    cr_assert_eq(stat(path, &sb), 0);
    cr_expect_eq(sb.st_mode & 0777, 0600, "mode %o", (unsigned)(sb.st_mode & 0777));
    cr_expect_gt(sb.st_size, 3, "the picture replaced the old file");

    cr_assert_eq(chmod(path, 0444), 0);
    const off_t size = sb.st_size;
    key(SDLK_s, KMOD_LCTRL);
    rs_app_iterate(app, 0);
    cr_expect(strstr(note(), "cannot write: the file is read-only"), "status bar: %s", note());
    cr_assert_eq(stat(path, &sb), 0);
    cr_expect_eq(sb.st_mode & 0777, 0444);
    cr_expect_eq(sb.st_size, size, "the read-only file is unchanged");
    cr_expect_eq(entries(dir), 1, "no temporary is left");
}

/* The key help names the three keys, in both languages. */
Test(save, the_key_help_lists_the_export_keys)
{
    static const char *const keys[] = {"Ctrl+S", "Ctrl+M", "Ctrl+Shift+S"};
    int n;
    const rs_key_help *help = rs_commands_help(&n);
    for (int k = 0; k < 3; k++) {
        int found = 0;
        for (int i = 0; i < n; i++)
            found |= help[i].keys && strcmp(help[i].keys, keys[k]) == 0 && help[i].what;
        cr_expect(found, "%s is in the key help", keys[k]);
    }
}
