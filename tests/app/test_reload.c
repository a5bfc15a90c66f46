/*
 * test_reload.c — live reload: the window's scene file edited while it is
 * open, through the real loop (SDL's dummy video driver, inotify on a
 * scratch folder).
 *
 * The scene is a 6 × 4 screen looking at one sphere, 4 sub-steps a pixel
 * (build V, test the sphere, choose, write). It is saved the way editors
 * save (a new file renamed over the old one) and the way a plain write
 * does; each save must be applied at the same pixel and sub-step, with the
 * breakpoints and the view kept; a bad save must leave the last good scene
 * and show file:line:col: message until a good save clears it. A named
 * pipe (FIFO) renamed over the scene must neither block the loop (a plain
 * fopen waits for a writer for ever) nor replace the scene.
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "app/app.h"
#include "app/commands.h"
#include "core/door.h"
#include "draw/view.h"

#define HEAD "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 6 4\n"

static char dir[64], path[96];

static void write_file(const char *p, const char *text)
{
    FILE *f = fopen(p, "w");
    cr_assert_not_null(f);
    cr_assert_eq(fputs(text, f) >= 0, 1);
    cr_assert_eq(fclose(f), 0);
}

/* Saves like an editor: the whole text into a new file, renamed over the old. */
static void rename_save(const char *text)
{
    char tmp[128];
    snprintf(tmp, sizeof tmp, "%s/.scene.scene.swp", dir);
    write_file(tmp, text);
    cr_assert_eq(rename(tmp, path), 0);
}

/* Runs the loop until cond holds, for at most two seconds. */
#define ITERATE_UNTIL(a, cond)                                                                     \
    do {                                                                                           \
        for (int i_ = 0; i_ < 200 && !(cond); i_++) {                                              \
            rs_app_iterate(a, 0);                                                                  \
            nanosleep(&(struct timespec){0, 10000000}, NULL);                                      \
        }                                                                                          \
        rs_app_iterate(a, 0);                                                                      \
    } while (0)

static const rs_core_state *state(rs_app *a) { return rs_app_door(a)->state(rs_app_core(a)); }

/* Pixel (3, 2) as the picture shows it: on the sphere, in its colour. */
static long shown_px(rs_app *a)
{
    static rs_snap s;
    rs_error e;
    cr_assert_eq(rs_app_door(a)->fill(&s, rs_app_core(a), &e), RS_OK);
    return s.written_pixels > 2 * 6 + 3 ? (long)s.px[2 * 6 + 3] : -1;
}
static int green(rs_app *a) { return shown_px(a) == 0x00FF00; }
static int blue(rs_app *a) { return shown_px(a) == 0x0000FF; }
static const char *note(rs_app *a) { return rs_app_view(a)->note ? rs_app_view(a)->note : ""; }

Test(reload, a_save_applies_at_once_and_a_bad_one_keeps_the_last_good_scene)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    snprintf(dir, sizeof dir, "/tmp/raystep-reload-XXXXXX");
    cr_assert_not_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/scene.scene", dir);
    write_file(path, HEAD "sphere center 0 0 0 radius 1 color 1 0 0\n");

    rs_app *a;
    char *argv[] = {path, "--size", "640x480", NULL};
    cr_assert_eq(rs_app_open(&a, 3, argv), 0);
    rs_app_iterate(a, 0);
    const rs_core_state *d = state(a);
    /* pixel (3, 2) written and one sub-step of (4, 2); a breakpoint; a zoom */
    rs_action to = {.kind = RS_ACT_RUN_TO_PIXEL, .x = 3, .y = 2};
    rs_action into = {.kind = RS_ACT_STEP_INTO};
    rs_action brk = {.kind = RS_ACT_BREAK_PIXEL, .x = 5, .y = 3};
    rs_input zoom = {.id = RS_CMD_IMAGE_ZOOM, .factor = 2, .mx = 100, .my = 100};
    cr_assert_eq(rs_app_apply(a, &to), RS_OK);
    cr_assert_eq(rs_app_apply(a, &into), RS_OK);
    cr_assert_eq(rs_app_apply(a, &brk), RS_OK);
    cr_assert_eq(rs_app_input(a, &zoom), RS_OK);
    const long long pos = d->pos;
    cr_assert_eq(pos, (2 * 6 + 3 + 1) * 4 + 1);
    const double z = rs_app_view(a)->zoom;
    cr_assert_gt(z, 1);

    /* an editor's save: a new file renamed over the scene */
    rename_save(HEAD "sphere center 0 0 0 radius 1 color 0 1 0\n");
    ITERATE_UNTIL(a, green(a));
    d = state(a);
    cr_assert(green(a), "the renamed file was not reloaded");
    cr_expect_eq(d->pos, pos, "position %lld, was %lld", d->pos, pos);
    cr_expect_eq(d->settings->npixel, 1);
    cr_expect_eq(d->settings->pixel[0].x, 5);
    cr_expect_eq(d->settings->pixel[0].y, 3);
    cr_expect_eq(rs_app_view(a)->zoom, z);
    cr_expect_eq(rs_app_view(a)->core, rs_app_core(a), "the view shows the new core");
    /* (3, 2) is on the sphere: written again in the new colour */
    cr_expect_eq(shown_px(a), 0x00FF00);

    /* a bad save in place: the error shows, the last good scene stays */
    write_file(path, HEAD "spehre center 0 0 0 radius 1 color 0 0 1\n");
    ITERATE_UNTIL(a, strstr(note(a), "unknown statement"));
    char want[256];
    snprintf(want, sizeof want, "%s:5:1: unknown statement 'spehre' (did you mean 'sphere'?)", path);
    cr_expect(strstr(note(a), want) != NULL, "status bar: %s", note(a));
    cr_expect(green(a), "the last good scene is kept");
    cr_expect_eq(state(a)->pos, pos);
    /* stepping goes on in the last good scene meanwhile */
    cr_assert_eq(rs_app_apply(a, &into), RS_OK);
    cr_expect_eq(state(a)->pos, pos + 1);

    /* a camera error is a bad save too */
    rename_save("observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 6 4\nup 0 0 1\n"
                "sphere center 0 0 0 radius 1\n");
    ITERATE_UNTIL(a, strstr(note(a), "parallel to UP"));
    snprintf(want, sizeof want, "%s:5: VV = Pa - Po", path);
    cr_expect(strstr(note(a), want) != NULL, "status bar: %s", note(a));
    cr_expect(green(a));

    /* fixing the file clears the error */
    rename_save(HEAD "sphere center 0 0 0 radius 1 color 0 0 1\n");
    ITERATE_UNTIL(a, blue(a));
    cr_assert(blue(a), "the fixed file was not reloaded");
    cr_expect(strstr(note(a), "unknown statement") == NULL && strstr(note(a), "UP") == NULL,
              "the error is cleared: %s", note(a));
    cr_expect_eq(state(a)->pos, pos + 1);
    cr_expect_eq(state(a)->settings->npixel, 1);

    /* a save of another file in the folder is not a reload */
    const rs_core *before = rs_app_core(a);
    char other[128];
    snprintf(other, sizeof other, "%s/other.scene", dir);
    write_file(other, HEAD);
    for (int i = 0; i < 10; i++)
        rs_app_iterate(a, 0);
    cr_expect_eq(rs_app_core(a), before, "another file's save reloaded");

    rs_app_close(a);
    unlink(other);
    unlink(path);
    rmdir(dir);
}

/* `mkfifo f; mv f scene.scene` beside the open window: the reload reads no
 * byte of it and returns at once (the test's timeout fails it otherwise),
 * the last good scene stays with the reason in the status bar, and the
 * window still takes a later good save. */
Test(reload, a_fifo_renamed_over_the_scene_neither_blocks_nor_replaces_it, .timeout = 30)
{
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    snprintf(dir, sizeof dir, "/tmp/raystep-reload-XXXXXX");
    cr_assert_not_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/scene.scene", dir);
    write_file(path, HEAD "sphere center 0 0 0 radius 1 color 0 1 0\n");
    rs_app *a;
    char *argv[] = {path, "--size", "640x480", NULL};
    cr_assert_eq(rs_app_open(&a, 3, argv), 0);
    rs_app_iterate(a, 0);
    rs_action to = {.kind = RS_ACT_RUN_TO_PIXEL, .x = 3, .y = 2};
    cr_assert_eq(rs_app_apply(a, &to), RS_OK);
    const long long pos = state(a)->pos;

    char fifo[128];
    snprintf(fifo, sizeof fifo, "%s/f.fifo", dir);
    cr_assert_eq(mkfifo(fifo, 0600), 0);
    cr_assert_eq(rename(fifo, path), 0);
    ITERATE_UNTIL(a, strstr(note(a), "not a regular file"));
    char want[256];
    snprintf(want, sizeof want, "%s: cannot read: a named pipe (FIFO), not a regular file", path);
    cr_expect(strstr(note(a), want) != NULL, "status bar: %s", note(a));
    cr_expect(green(a), "the last good scene is kept");
    cr_expect_eq(state(a)->pos, pos);
    rs_action into = {.kind = RS_ACT_STEP_INTO};
    cr_assert_eq(rs_app_apply(a, &into), RS_OK);
    cr_expect_eq(state(a)->pos, pos + 1, "stepping goes on");
    rs_action brk = {.kind = RS_ACT_BREAK_PIXEL, .x = 1, .y = 1};
    cr_assert_eq(rs_app_apply(a, &brk), RS_OK);
    rs_app_iterate(a, 0);
    cr_expect(strstr(note(a), want) != NULL, "the saved scene's error is said before the breakpoint's: %s",
              note(a));

    rename_save(HEAD "sphere center 0 0 0 radius 1 color 0 0 1\n");
    ITERATE_UNTIL(a, blue(a));
    cr_expect(blue(a), "a good save after the FIFO was not reloaded");
    cr_expect(strstr(note(a), "not a regular file") == NULL, "the error is cleared: %s", note(a));
    rs_app_close(a);
    unlink(path);
    rmdir(dir);
}
