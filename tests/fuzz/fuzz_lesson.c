/*
 * fuzz_lesson.c — tests/fuzz: the lesson loader and its sandbox.
 *
 * The input is a lesson's text. It is written to a scratch folder beside
 * one scene (a.scene, 4 × 3 pixels, the only file a lesson may read), then
 * opened and run to the end as `raystep lesson --check` does, with a slide
 * callback, then shown at its second step as the window would. Properties
 * checked: a failed run's message is printable UTF-8 and names the lesson;
 * each slide's narration is UTF-8.
 */
#include "fuzz.h"

#include <unistd.h>

#include "app/commands.h"
#include "base/i18n.h"
#include "core/real.h"
#include "lesson/lesson.h"

static char path[64];

static void setup(void)
{
    if (path[0])
        return;
    char dir[] = "/tmp/raystep-fuzz-lesson-XXXXXX";
    if (!mkdtemp(dir))
        abort();
    char scene[96];
    snprintf(scene, sizeof scene, "%s/a.scene", dir);
    FILE *f = fopen(scene, "w");
    if (!f || fputs("observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 4 3\n"
                    "sphere center 0 0 0 radius 1 color 1 0 0\n", f) == EOF || fclose(f) != 0)
        abort();
    snprintf(path, sizeof path, "%s/l.lua", dir);
    rs_i18n_init();
    rs_lesson_use_words(rs_commands_lesson_word); /* action()'s words, as the program's */
    rs_lesson_use_door(rs_door_of(RS_REAL_PREC));  /* the one core this target links */
}

static void on_slide(void *user, int index, const rs_view *v, const char *narration)
{
    (void)user, (void)v;
    FUZZ_CHECK(index >= 0, "slide %d", index);
    const size_t n = strlen(narration);
    FUZZ_CHECK(rs_utf8_check(narration, n) == n, "narration not UTF-8");
}

static void check_error(const rs_error *e)
{
    FUZZ_CHECK(e->msg[0] != '\0', "empty message");
    FUZZ_CHECK(fuzz_printable(e->msg), "message not printable: %s", e->msg);
    FUZZ_CHECK(strstr(e->msg, "l.lua") != NULL, "message names no file: %s", e->msg);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    setup();
    FILE *f = fopen(path, "wb");
    if (!f)
        abort();
    if (size && fwrite(data, 1, size, f) != size)
        abort();
    if (fclose(f) != 0)
        abort();
    rs_lesson *l;
    rs_error e;
    if (rs_lesson_open(&l, path, 0, &e) != RS_OK) {
        FUZZ_CHECK(fuzz_printable(e.msg), "open message not printable: %s", e.msg);
        return 0;
    }
    if (rs_lesson_run(l, on_slide, NULL, &e) != RS_OK)
        check_error(&e);
    rs_lesson_set_lang(l, 1);
    if (rs_lesson_goto(l, 1, &e) != RS_OK)
        check_error(&e);
    rs_lesson_close(l);
    return 0;
}
