/*
 * test_lesson.c — the lesson runner: steps and going to a step (forwards
 * and back give the same state), narration in the chosen language, slides
 * and their callback, predictions and their answer key, expectations and
 * the form of their message, the lessons' index.
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "app/commands.h"
#include "core/real.h"
#include "draw/theme.h"
#include "lesson/lesson.h"

#define STEPS "tests/lesson/fixtures/steps.lua"

/* This test's precision: the only core it links (the program's entry gives
 * the lessons the door of the command's --precision). */
static const rs_door *door(void) { return rs_door_of(RS_REAL_PREC); }

static rs_lesson *open_lesson(const char *path, rs_lang lang)
{
    rs_lesson *l;
    rs_error e;
    rs_lesson_use_door(door());
    cr_assert_eq(rs_lesson_open(&l, path, lang, &e), RS_OK, "%s", e.msg);
    return l;
}

Test(lesson, a_complete_run_counts_steps_and_slides)
{
    rs_lesson *l = open_lesson(STEPS, RS_LANG_EN);
    rs_error e;
    cr_assert_eq(rs_lesson_run(l, NULL, NULL, &e), RS_OK, "%s", e.msg);
    /* camera | V built + the question | the answer | run to (8, 5) */
    cr_expect_eq(rs_lesson_steps(l), 4);
    cr_expect_eq(rs_lesson_slides(l), 2);
    cr_expect_str_eq(rs_lesson_title(l), "Steps");
    rs_lesson_close(l);
}

Test(lesson, going_to_a_step_forwards_and_back)
{
    rs_lesson *l = open_lesson(STEPS, RS_LANG_EN);
    rs_error e;
    cr_assert_eq(rs_lesson_goto(l, 1, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(rs_lesson_step(l), 1);
    const rs_door *d = rs_lesson_door(l);
    cr_assert_eq(d, door());
    const rs_core *c = rs_lesson_core(l);
    cr_assert_not_null(c);
    cr_expect_eq(d->state(c)->pos, 2, "step_into(2): V built, object 0 tested");
    cr_expect_str_eq(rs_lesson_narration(l),
                     "V is built and the ground tested.\nPredict: Is the ground hit?");
    cr_assert_eq(rs_lesson_goto(l, 3, &e), RS_OK, "%s", e.msg);
    c = rs_lesson_core(l);
    cr_expect_eq(d->state(c)->pos, d->pixel_end(c, 8, 5));
    cr_assert_eq(rs_lesson_goto(l, 0, &e), RS_OK, "%s", e.msg);
    c = rs_lesson_core(l);
    cr_expect_eq(d->state(c)->pos, 0, "back at the first step: nothing stepped");
    cr_expect_str_eq(rs_lesson_narration(l), "The camera first.");
    const rs_view *v = rs_lesson_view(l);
    cr_expect_eq(v->preset, RS_PRESET_SIDE);
    cr_expect_eq(v->highlight, (1u << RS_ROLE_VV) | (1u << RS_ROLE_DXTF));
    cr_expect_eq(v->core, c, "the view shows the lesson's core");
    cr_expect_eq(v->fill, d->fill, "through its door");
    cr_assert_eq(rs_lesson_goto(l, 99, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(rs_lesson_step(l), 3, "past the end: the last step");
    rs_lesson_close(l);
}

/* view{hide = ..., show = ..., help = ...} sets what the figure leaves
 * out, step by step: hide adds to it, show takes from it, help = false
 * adds the captions and help = true takes them back. */
Test(lesson, view_hides_and_shows_the_figures_parts)
{
    rs_lesson *l = open_lesson("tests/lesson/fixtures/hide.lua", RS_LANG_EN);
    rs_error e;
    cr_assert_eq(rs_lesson_goto(l, 0, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(rs_lesson_view(l)->hide, RS_HIDE_GRID | RS_HIDE_NUMBERS);
    cr_assert_eq(rs_lesson_goto(l, 1, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(rs_lesson_view(l)->hide, RS_HIDE_GRID | RS_HIDE_CAPTIONS);
    cr_assert_eq(rs_lesson_goto(l, 2, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(rs_lesson_view(l)->hide, RS_HIDE_GRID | RS_HIDE_NAMES | RS_HIDE_GROUND);
    rs_lesson_close(l);
    l = open_lesson("tests/lesson/fixtures/hide-bad.lua", RS_LANG_EN);
    cr_expect_neq(rs_lesson_run(l, NULL, NULL, &e), RS_OK);
    cr_expect_str_eq(e.msg, "tests/lesson/fixtures/hide-bad.lua:4: view: hide: cannot tell 'sky' (captions, "
                            "numbers, grid, ground, names)");
    rs_lesson_close(l);
}

/* A door as this test's precision's, but named otherwise and counting the
 * cores it opens. */
static int opened;

static rs_core *counting_open(const rs_core_source *src, rs_reading r, rs_formula f,
                              const rs_cancel *cancel, rs_error *e)
{
    opened++;
    return door()->open(src, r, f, cancel, e);
}

/* A lesson computes in the precision whose door the program gives it:
 * precision() is the door's name, and scene() opens its core through it. */
Test(lesson, a_lesson_computes_through_the_door_it_is_given)
{
    rs_door other = *door();
    other.name = "float";
    other.open = counting_open;
    rs_lesson *l;
    rs_error e;
    rs_lesson_use_door(&other);
    cr_assert_eq(rs_lesson_open(&l, "tests/lesson/fixtures/precision.lua", RS_LANG_EN, &e), RS_OK);
    cr_expect_eq(rs_lesson_run(l, NULL, NULL, &e), RS_OK, "precision() is the door's: %s", e.msg);
    rs_lesson_close(l);
    other.name = "quad";
    cr_assert_eq(rs_lesson_open(&l, "tests/lesson/fixtures/precision.lua", RS_LANG_EN, &e), RS_OK);
    cr_expect_eq(rs_lesson_run(l, NULL, NULL, &e), RS_ERR_PARSE);
    /* error(..., 0) gives no place: the runner's is line 1 */
    cr_expect_str_eq(e.msg, "tests/lesson/fixtures/precision.lua:1: runs in quad");
    rs_lesson_close(l);
    opened = 0;
    cr_assert_eq(rs_lesson_open(&l, STEPS, RS_LANG_EN, &e), RS_OK);
    cr_assert_eq(rs_lesson_run(l, NULL, NULL, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(opened, 1, "steps.lua calls scene() once");
    cr_expect_eq(rs_lesson_door(l), &other);
    rs_lesson_close(l);
    rs_lesson_use_door(NULL);
    cr_expect_eq(rs_lesson_open(&l, STEPS, RS_LANG_EN, &e), RS_ERR_USAGE, "no precision given");
    cr_expect_str_eq(e.msg, "no precision to run a lesson in (no door given)");
    cr_expect_str_eq(e.file, STEPS);
    rs_lesson_use_door(door());
}

Test(lesson, the_answer_is_revealed_on_the_next_step)
{
    rs_lesson *l = open_lesson(STEPS, RS_LANG_PT);
    rs_error e;
    cr_assert_eq(rs_lesson_goto(l, 2, &e), RS_OK, "%s", e.msg);
    /* the answer's step keeps its question above the answer, "não: s < 0"
     * after "Resposta: " with one colon, then a dash */
    cr_expect_str_eq(rs_lesson_narration(l), "Preveja: O chão é atingido?\nResposta: não — s < 0");
    cr_assert_eq(rs_lesson_goto(l, 1, &e), RS_OK, "%s", e.msg);
    cr_expect_str_eq(rs_lesson_narration(l),
                     "V montado e o chão testado.\nPreveja: O chão é atingido?");
    cr_expect_str_eq(rs_lesson_title(l), "Passos");
    rs_lesson_close(l);
    l = open_lesson(STEPS, RS_LANG_EN);
    cr_assert_eq(rs_lesson_goto(l, 2, &e), RS_OK, "%s", e.msg);
    cr_expect_str_eq(rs_lesson_narration(l), "Predict: Is the ground hit?\nAnswer: no — s < 0");
    rs_lesson_close(l);
}

typedef struct seen {
    int n;
    int index[8];
    long long pos[8];
    char narration[8][200];
} seen;

static void on_slide(void *user, int index, const rs_view *v, const char *narration)
{
    seen *s = user;
    cr_assert_lt(s->n, 8);
    cr_assert_not_null(v->core);
    cr_expect_eq(v->fill, door()->fill);
    s->index[s->n] = index;
    s->pos[s->n] = door()->state(v->core)->pos;
    snprintf(s->narration[s->n], sizeof s->narration[0], "%s", narration);
    s->n++;
}

Test(lesson, each_slide_calls_the_host_once_at_its_end)
{
    rs_lesson *l = open_lesson(STEPS, RS_LANG_EN);
    rs_error e;
    seen s = {0};
    cr_assert_eq(rs_lesson_run(l, on_slide, &s, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(s.n, 2);
    cr_expect_eq(s.index[0], 0);
    cr_expect_eq(s.index[1], 1);
    cr_expect_eq(s.pos[0], 0);
    cr_expect_eq(s.pos[1], 2);
    cr_expect_str_eq(s.narration[0], "The camera first.");
    cr_expect_str_eq(s.narration[1], "V is built and the ground tested.\nPredict: Is the ground hit?");
    rs_lesson_close(l);
}

/* A host that takes 0.6 s to draw each page. */
static void slow_slide(void *user, int index, const rs_view *v, const char *narration)
{
    (void)index, (void)v, (void)narration;
    ++*(int *)user;
    const struct timespec pause = {0, 600000000L};
    nanosleep(&pause, NULL);
}

/* Two pages of 0.6 s each, 1.2 s in all, past the lesson's 1 s: the time
 * is the host's, the lesson's own work a few milliseconds. */
Test(lesson, the_slides_drawing_is_not_the_lessons_time)
{
    rs_lesson *l = open_lesson(STEPS, RS_LANG_EN);
    rs_error e;
    int pages = 0;
    cr_expect_eq(rs_lesson_run(l, slow_slide, &pages, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(pages, 2);
    rs_lesson_close(l);
}

Test(lesson, show_boxes_draws_the_boxes_a_ray_enters)
{
    rs_lesson *l = open_lesson("tests/lesson/fixtures/boxes.lua", RS_LANG_EN);
    rs_error e;
    cr_assert_eq(rs_lesson_run(l, NULL, NULL, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_lesson_goto(l, 0, &e), RS_OK, "%s", e.msg);
    cr_expect(rs_lesson_view(l)->show_boxes, "show_boxes(true) turns them on");
    cr_assert_eq(rs_lesson_goto(l, 1, &e), RS_OK, "%s", e.msg);
    cr_expect(!rs_lesson_view(l)->show_boxes, "show_boxes(false) turns them off");
    rs_lesson_close(l);
}

/* show_tree() shows why this colour on its slide, and show_tree(false)
 * the equations again on the next. */
Test(lesson, show_tree_shows_why_this_colour)
{
    rs_lesson *l = open_lesson("tests/lesson/fixtures/tree.lua", RS_LANG_EN);
    rs_error e;
    cr_assert_eq(rs_lesson_run(l, NULL, NULL, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_lesson_goto(l, 0, &e), RS_OK, "%s", e.msg);
    cr_expect(rs_lesson_view(l)->show_tree, "show_tree() shows the tree");
    cr_assert_eq(rs_lesson_goto(l, 1, &e), RS_OK, "%s", e.msg);
    cr_expect(!rs_lesson_view(l)->show_tree, "show_tree(false) hides it");
    rs_lesson_close(l);
}

/* tree() gives the current pixel's rays and their shares, as trace --json
 * does: tree-share.lua works them out from the pixel's N·L (a lit floor,
 * then its shadow ray blocked), every assertion failing the run. */
Test(lesson, tree_reads_the_shares_of_the_pixels_rays)
{
    rs_lesson *l = open_lesson("tests/lesson/fixtures/tree-share.lua", RS_LANG_EN);
    rs_error e;
    cr_expect_eq(rs_lesson_run(l, NULL, NULL, &e), RS_OK, "%s", e.msg);
    rs_lesson_close(l);
}

/* camera("NAME") goes to the camera's step by the lecture's name, camera()
 * names the step shown, and a vector not built yet cannot be expected
 * (camera.lua's own assertions, every one of which fails the run). */
Test(lesson, the_camera_is_stepped_by_its_names)
{
    rs_lesson *l = open_lesson("tests/lesson/fixtures/camera.lua", RS_LANG_EN);
    rs_error e;
    cr_expect_eq(rs_lesson_run(l, NULL, NULL, &e), RS_OK, "%s", e.msg);
    rs_lesson_close(l);
}

/* cost() counts the frame's tests and the lecture's (cost.lua's own
 * assertions, every one of which fails the run). */
Test(lesson, cost_counts_the_frames_tests_beside_the_lectures)
{
    rs_lesson *l = open_lesson("tests/lesson/fixtures/cost.lua", RS_LANG_EN);
    rs_error e;
    cr_expect_eq(rs_lesson_run(l, NULL, NULL, &e), RS_OK, "%s", e.msg);
    rs_lesson_close(l);
}

Test(lesson, a_failed_expectation_names_file_and_line)
{
    rs_lesson *l = open_lesson("tests/lesson/fixtures/fails.lua", RS_LANG_EN);
    rs_error e;
    cr_assert_eq(rs_lesson_run(l, NULL, NULL, &e), RS_ERR_PARSE);
    /* DXTV.x is 10/√116 = 0.928477 for VV = (−4, −2, −10), UP = (0, 1, 0) */
    cr_expect_str_eq(e.msg, "tests/lesson/fixtures/fails.lua:4: expected DXTV.x = 0.9487 ± 1e-4, got 0.9285");
    cr_expect_str_eq(e.file, "tests/lesson/fixtures/fails.lua");
    cr_expect_eq(e.line, 4);
    cr_expect_eq(rs_lesson_goto(l, 0, &e), RS_ERR_PARSE, "a lesson that fails has no step count");
    rs_lesson_close(l);
}

Test(lesson, a_missing_file)
{
    rs_lesson *l;
    rs_error e;
    rs_lesson_use_door(door());
    cr_expect_eq(rs_lesson_open(&l, "tests/lesson/fixtures/none.lua", RS_LANG_EN, &e), RS_ERR_IO);
    cr_expect(strstr(e.msg, "cannot read"), "%s", e.msg);
}

Test(lesson, the_index_lists_paths_beside_it)
{
    char paths[16][512];
    rs_error e;
    int n = rs_lesson_index("lessons/index", paths, 16, &e);
    cr_assert_geq(n, 8, "%s", e.msg);
    cr_expect_str_eq(paths[0], "lessons/01-virtual-screen.lua");
    cr_expect_eq(rs_lesson_index("tests/lesson/none", paths, 16, &e), -1);
}

Test(lesson, effects_and_the_light_seen_from_a_hit)
{
    rs_lesson *l = open_lesson("tests/lesson/fixtures/light.lua", RS_LANG_EN);
    rs_error e;
    cr_expect_eq(rs_lesson_run(l, NULL, NULL, &e), RS_OK, "%s", e.msg);
    rs_lesson_close(l);
}

/* Runs a lesson made of the lecture-like ball scene and then `tail`; returns
 * its error message (empty if it ran). */
static void run_tail(const char *tail, rs_lang lang, char *msg, size_t n)
{
    char path[] = "/tmp/raystep-lesson-XXXXXX";
    int fd = mkstemp(path);
    cr_assert_geq(fd, 0);
    FILE *f = fdopen(fd, "w");
    fprintf(f, "scene_text [[\nobserver 0 0 5\ntarget 0 0 0\nangle 40\nscreen 21 21\n"
               "sphere center 0 0 0 radius 1\n]]\n%s\n", tail);
    fclose(f);
    rs_lesson *l = open_lesson(path, lang);
    rs_error e;
    msg[0] = '\0';
    if (rs_lesson_run(l, NULL, NULL, &e) != RS_OK)
        snprintf(msg, n, "%s", strchr(e.msg, ':') ? strchr(e.msg, ':') + 1 : e.msg);
    rs_lesson_close(l);
    remove(path);
}

/* reading{} reaches the stepping it names from any other: S cycles direct,
 * incremental, kahan, so kahan to incremental is two presses, not one. */
Test(lesson, reading_reaches_the_stepping_it_names)
{
    static const char *const names[3] = {"direct", "incremental", "kahan"};
    for (int from = 0; from < 3; from++)
        for (int to = 0; to < 3; to++) {
            char path[] = "/tmp/raystep-lesson-XXXXXX";
            int fd = mkstemp(path);
            cr_assert_geq(fd, 0);
            FILE *f = fdopen(fd, "w");
            fprintf(f, "scene_text [[\nobserver 0 0 5\ntarget 0 0 0\nangle 40\nscreen 21 21\n"
                       "sphere center 0 0 0 radius 1\n]]\nreading { stepping = \"%s\" }\n"
                       "reading { stepping = \"%s\" }\n", names[from], names[to]);
            fclose(f);
            rs_lesson *l = open_lesson(path, RS_LANG_EN);
            rs_error e;
            cr_assert_eq(rs_lesson_run(l, NULL, NULL, &e), RS_OK, "%s", e.msg);
            const rs_reading r = rs_lesson_door(l)->state(rs_lesson_core(l))->reading;
            cr_expect_eq((int)r.stepping, to, "%s then %s: got %d", names[from], names[to], (int)r.stepping);
            rs_lesson_close(l);
            remove(path);
        }
}

Test(lesson, bad_effects_are_refused_with_the_line)
{
    static const char *const cases[][2] = {
        {"effects \"fong\"", "8: effects: unknown effect 'fong' (did you mean 'phong'?)"},
        {"effects \"shadows\"",
         "8: effects: 'shadows' needs 'lambert' or 'phong' (a flat colour has no light to block)"},
        {"effects { \"lambert\", ambient = 2 }", "8: effects: ambient is a number in 0..1"},
        {"effects \"reflection\"", "8: effects: expected DEPTH after 'reflection', found the end of the line"},
        {"effects \"lambert\"\nrun_to_pixel(10, 10)\nexpect(\"light[0].N·L\", 1)",
         "10: there is no light 0 (the scene has 0)"},
        /* a flat scene has its hit too: the unit ball's (0, 0, 1), seen from (0, 0, 5) */
        {"run_to_pixel(10, 10)\nexpect(\"hit.N\", {0, 0, 1})", ""},
        {"accuracy { precision = \"float\" }",
         "8: accuracy: measures a scene file: call scene(\"...\") first"},
        {"accuracy { precision = \"half\" }", "8: accuracy: precision is one of float, double, long, quad"},
    };
    char msg[600];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        run_tail(cases[i][0], RS_LANG_EN, msg, sizeof msg);
        cr_expect_str_eq(msg, cases[i][1], "%s", cases[i][0]);
    }
}

/* A whole number is checked against its range before it is narrowed to an
 * int, and quoted in full: 2^32 + 3 is not pixel 3, 2^31 not −2^31. Values
 * that are not whole numbers are Lua's to refuse. The lesson's scene has
 * 21 × 21 pixels and one object; its tail starts on line 8. */
Test(lesson, whole_numbers_are_checked_before_they_are_narrowed)
{
    static const char *const cases[][2] = {
        {"run_to_pixel(2^32 + 3, 1)", "8: pixel (4294967299, 1) is off the 21×21 screen"},
        {"run_to_pixel(2^31, -1)", "8: pixel (2147483648, -1) is off the 21×21 screen"},
        {"run_to_pixel(-1, 0)", "8: pixel (-1, 0) is off the 21×21 screen"},
        {"break_at(2^32 + 3, 1)", "8: pixel (4294967299, 1) is off the 21×21 screen"},
        {"break_at(1, -2^63)", "8: pixel (1, -9223372036854775808) is off the 21×21 screen"},
        {"break_hit(2^32)", "8: no object 4294967296 (the scene has 1)"},
        {"break_hit(-1)", "8: no object -1 (the scene has 1)"},
        {"step_into(2^40)", "8: a count from 0 to 1000000, not 1099511627776"},
        {"next_row(-1)", "8: a count from 0 to 1000000, not -1"},
        {"run_to_pixel(1e300, 1)", "8: bad argument #1 to 'run_to_pixel' (number has no integer representation)"},
        {"break_at(0, 0/0)", "8: bad argument #2 to 'break_at' (number has no integer representation)"},
        {"action(\"run-to-pixel:4294967299:1\")", "8: action: action 'run-to-pixel': bad argument '4294967299'"},
        {"action(\"orbit:nan:0\")", "8: action: action 'orbit': bad argument 'nan'"},
        {"run_to_end()\nexpect(\"pixel[4294967299,1]\", \"#000000\")",
         "9: write pixel[X,Y] with a pixel of the 21×21 screen"},
    };
    char msg[600];
    rs_lesson_use_words(rs_commands_lesson_word); /* the window's words, as the program gives them */
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        run_tail(cases[i][0], RS_LANG_EN, msg, sizeof msg);
        cr_expect_str_eq(msg, cases[i][1], "%s", cases[i][0]);
    }
}

/* action() takes the debugger's words from the core and the window's from
 * the command table the program hands over: without it, the window's words
 * are unknown, and a debugger's word still works. */
Test(lesson, action_takes_the_words_of_the_table_it_is_given)
{
    char msg[600];
    run_tail("action(\"orbit:0:0\")", RS_LANG_EN, msg, sizeof msg);
    cr_expect_str_eq(msg, "8: action: unknown action 'orbit'");
    rs_lesson_use_words(rs_commands_lesson_word);
    run_tail("action(\"orbit:0:0\")\naction(\"fullscreen\")", RS_LANG_EN, msg, sizeof msg);
    cr_expect_str_eq(msg, "9: action: 'fullscreen' has no meaning in a lesson");
}

/* A scene_text error says the lesson's place once, then the place in the
 * text; an expected NaN reads "nan" (printf writes "-nan" for 0/0). */
Test(lesson, scene_text_places_and_nan_read_once)
{
    char msg[600];
    run_tail("scene_text(\"observer 0 0 1\\nbogus\")", RS_LANG_EN, msg, sizeof msg);
    cr_expect_str_eq(msg, "8: scene_text:2:1: unknown statement 'bogus' (did you mean 'torus'?)");
    run_tail("expect(\"Tx\", 0/0)", RS_LANG_EN, msg, sizeof msg);
    cr_expect_str_eq(msg, "8: expected Tx = nan ± 1e-9, got 21.000000000");
}

/* The runner's own messages follow the lesson's language, numbers with its
 * decimal comma; the lecture's names and the author's words stay as written. */
Test(lesson, the_runners_messages_in_portuguese)
{
    rs_lesson *l = open_lesson("tests/lesson/fixtures/fails.lua", RS_LANG_PT);
    rs_error e;
    cr_assert_eq(rs_lesson_run(l, NULL, NULL, &e), RS_ERR_PARSE);
    cr_expect_str_eq(e.msg, "tests/lesson/fixtures/fails.lua:4: esperado DXTV.x = 0,9487 ± 1e-4, obtido 0,9285");
    rs_lesson_close(l);
    static const char *const cases[][2] = {
        {"expect(\"VV\", 3)", "8: esperado VV é um vetor, não um número"},
        {"expect(\"Tx\", 22)", "8: esperado Tx = 22, obtido 21"},
        {"explode()", "8: nome desconhecido 'explode' (a API das lições está em docs/lessons.md)"},
        {"effects \"fong\"", "8: effects: efeito desconhecido 'fong' (você quis dizer 'phong'?)"},
        {"expect(\"light[0].N·L\", 1)", "8: não há luz 0 (a cena tem 0)"},
        {"predict { en = \"?\", answer = 0.5, actual = \"W\", tolerance = 1e-3 }",
         "8: o gabarito diz W = 0,5 ± 1e-3, obtido 3,640"},
        /* an answer computed has no name to repeat: the key, then what came */
        {"predict { en = \"?\", answer = -1, actual = function() return 1 end, conceal = {} }",
         "8: o gabarito diz −1; obtido 1"},
    };
    char msg[600];
    /* why a value is missing is the core's text, put in the lesson's
     * language whatever the current one is */
    run_tail("expect(\"light[0].N·L\", 1)", RS_LANG_PT, msg, sizeof msg);
    cr_expect_str_eq(msg, "8: não há luz 0 (a cena tem 0)");
    rs_lang_set(RS_LANG_PT); /* as the hosts do: the core's errors are read in the current language */
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        run_tail(cases[i][0], RS_LANG_PT, msg, sizeof msg);
        cr_expect_str_eq(msg, cases[i][1], "%s", cases[i][0]);
    }
    rs_lang_set(RS_LANG_EN);
}

/* conceal.lua's question (step 0) hides N·L and offers three choices, the
 * second (0.6 = L.z for L = (0, 4, 3)/5) the answer key's; its reveal
 * (step 1) hides nothing and asks nothing. */
Test(lesson, a_question_hides_what_it_conceals_and_offers_its_choices)
{
    rs_lesson *l = open_lesson("tests/lesson/fixtures/conceal.lua", RS_LANG_PT);
    rs_error e;
    cr_assert_eq(rs_lesson_goto(l, 0, &e), RS_OK, "%s", e.msg);
    const rs_lesson_ask *q = rs_lesson_question(l);
    cr_assert(q->open);
    cr_expect_eq(q->nchoices, 3);
    cr_expect_str_eq(q->choice[1], "0,6");
    cr_expect_eq(q->right, 1);
    const rs_view *v = rs_lesson_view(l);
    cr_expect(rs_conceals(&v->conceal, "N·L"));
    cr_expect(rs_conceals(&v->conceal, "term"));
    cr_expect(!rs_conceals(&v->conceal, "N"), "N is the question's own data");
    cr_assert_eq(rs_lesson_goto(l, 1, &e), RS_OK, "%s", e.msg);
    cr_expect(!rs_lesson_question(l)->open);
    cr_expect(!rs_conceals(&rs_lesson_view(l)->conceal, "N·L"));
    rs_lesson_close(l);
}

/* A number typed is right within the prediction's tolerance or half a unit
 * of its own last digit, in either decimal separator. */
Test(lesson, a_typed_number_is_right_to_the_digits_typed)
{
    const rs_lesson_ask q = {.open = 1, .typed = 1, .answer = 10.954451, .tolerance = 1e-4};
    cr_expect_eq(rs_lesson_typed_right(&q, "10.95"), 1);
    cr_expect_eq(rs_lesson_typed_right(&q, "10,95"), 1);
    cr_expect_eq(rs_lesson_typed_right(&q, "11"), 1, "11 is 10.954 to no decimal");
    cr_expect_eq(rs_lesson_typed_right(&q, "10.9"), 0, "10.954 is 11.0 to one decimal");
    cr_expect_eq(rs_lesson_typed_right(&q, "10.9545"), 1);
    cr_expect_eq(rs_lesson_typed_right(&q, "10.9540"), 0, "off by 4.5e-4, over 1e-4 and half of 1e-4");
    cr_expect_eq(rs_lesson_typed_right(&q, "-"), -1);
    cr_expect_eq(rs_lesson_typed_right(&q, ""), -1);
}

/* A prediction names what it conceals with the names it knows: a panel or
 * a status field it has not is refused, at the predict's line. */
Test(lesson, a_conceal_names_a_panel_or_a_field_it_has)
{
    static const char *const cases[][2] = {
        {"panel:picture", "no panel 'picture'"},
        {"status.errata", "no status field 'errata'"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char path[] = "/tmp/rs-conceal-XXXXXX";
        int fd = mkstemp(path);
        cr_assert(fd >= 0);
        FILE *f = fdopen(fd, "w");
        fprintf(f, "scene_text \"observer 0 0 5\\ntarget 0 0 0\\nangle 40\\nscreen 4 4\\n\"\n"
                   "predict { en = \"?\", answer = 1, actual = \"Tx\", conceal = { \"%s\" } }\n",
                cases[i][0]);
        fclose(f);
        rs_lesson *l = open_lesson(path, RS_LANG_EN);
        rs_error e;
        cr_expect_eq(rs_lesson_run(l, NULL, NULL, &e), RS_ERR_PARSE);
        cr_expect(strstr(e.msg, ":2: predict: conceal: ") && strstr(e.msg, cases[i][1]), "%s", e.msg);
        rs_lesson_close(l);
        remove(path);
    }
}
/* The window's status counts the steps of a lesson that runs to its end;
 * one that an error stops in its second step has no count to give, and
 * says where it stops instead of "step 2 of 1". */
Test(lesson, the_status_never_counts_past_the_steps_there_are)
{
    char b[200];
    rs_error e;
    rs_lesson *l = open_lesson(STEPS, RS_LANG_EN);
    cr_assert_eq(rs_lesson_goto(l, 1, &e), RS_OK, "%s", e.msg);
    rs_lesson_status(l, b, sizeof b);
    cr_expect_str_eq(b, "Steps · step 2 of 4");
    rs_lesson_close(l);
    l = open_lesson("tests/lesson/fixtures/stops.lua", RS_LANG_EN);
    cr_expect_eq(rs_lesson_goto(l, 1, &e), RS_ERR_PARSE);
    cr_expect_str_eq(e.msg, "tests/lesson/fixtures/stops.lua:6: here");
    rs_lesson_status(l, b, sizeof b);
    cr_expect_str_eq(b, "Stops · step 2, where the lesson stops");
    rs_lesson_close(l);
}
