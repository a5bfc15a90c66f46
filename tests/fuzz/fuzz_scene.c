/*
 * fuzz_scene.c — tests/fuzz: the scene parser, and what a parsed scene feeds.
 *
 * The input is a scene text, not NUL-terminated (copied into a buffer of
 * exactly its size, so a read past its end is caught). A scene that parses
 * has its camera built for the fixed reading and the lecture as written; a
 * small one is rendered and stepped through, since the parser's checks are
 * what keep the intersection maths from NaN, division by zero or overflow.
 * Properties checked: an error has a message that is printable UTF-8, a
 * position that lies in the text, and leaves nothing allocated.
 */
#include "fuzz.h"

#include "core/image.h"
#include "core/render.h"
#include "core/scene.h"
#include "core/stepper.h"

/* Pixels × rays a pixel at most, so that one input stays fast. */
#define WORK_MAX 4096

static void check_error(const rs_error *e, const char *text, size_t size)
{
    char line[2048];
    rs_error_format(e, line, sizeof line);
    FUZZ_CHECK(e->msg[0] != '\0', "empty message");
    FUZZ_CHECK(fuzz_printable(line), "message not printable: %s", line);
    FUZZ_CHECK(e->line >= 0 && e->col >= 0, "position %d:%d", e->line, e->col);
    size_t lines = 1;
    for (size_t i = 0; i < size; i++)
        lines += text[i] == '\n';
    FUZZ_CHECK((size_t)e->line <= lines, "line %d of %zu", e->line, lines);
}

static void run_scene(const rs_scene *s, rs_reading r)
{
    rs_camera cam;
    rs_error e;
    if (rs_scene_camera(s, r, &cam, &e) != RS_OK) {
        char line[2048];
        rs_error_format(&e, line, sizeof line);
        FUZZ_CHECK(fuzz_printable(line), "camera message not printable: %s", line);
        return;
    }
    const long long rays = (long long)s->effects.antialias * s->effects.antialias;
    if ((long long)cam.d.Tx * cam.d.Ty * rays * (s->nobjects + s->nlights + 1) > WORK_MAX)
        return;
    rs_image im;
    if (rs_image_init(&im, cam.d.Tx, cam.d.Ty, &e) == RS_OK) {
        rs_render(s, &cam, RS_FORMULA_STABLE, &im, NULL);
        rs_image_free(&im);
    }
    rs_stepper st;
    if (rs_stepper_init(&st, s, r, RS_FORMULA_NAIVE, &e) == RS_OK) {
        rs_stepper_run(&st, 500, 0);
        rs_stepper_seek(&st, 3);
        rs_stepper_free(&st);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size ? size : 1);
    if (!text)
        return 0;
    if (size)
        memcpy(text, data, size);
    rs_scene s;
    rs_error e;
    if (rs_scene_parse(&s, text, size, "fuzz.scene", &e) != RS_OK) {
        check_error(&e, text, size);
        FUZZ_CHECK(s.objects == NULL && s.lights == NULL, "arrays kept after an error");
        free(text);
        return 0;
    }
    for (int i = 0; i < s.nwarnings && i < RS_SCENE_WARNINGS; i++) {
        char line[2048];
        rs_scene_warning_format(&s, i, line, sizeof line);
        FUZZ_CHECK(fuzz_printable(line), "warning not printable: %s", line);
    }
    run_scene(&s, rs_reading_fixed());
    run_scene(&s, rs_reading_as_written());
    rs_scene_free(&s);
    free(text);
    return 0;
}
