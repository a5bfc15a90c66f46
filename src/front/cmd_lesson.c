/*
 * cmd_lesson.c — front: `raystep lesson`, a lesson in the window or checked
 * headless.
 *
 *     raystep lesson [FILE]              the presenter window (FILE: the
 *                                        first lesson of lessons/index)
 *     raystep lesson --check [--tap] [--junit FILE] FILE...
 *                                        every step run headless, FILE a
 *                                        lesson or a course's index; every
 *                                        failed expectation or answer key,
 *                                        and every prediction whose answer
 *                                        the window shows before its reveal, is
 *                                        "FILE:LINE: message", exit status 2
 *
 * Both take the reading options (core/options.h) anywhere: the lesson starts
 * in that reading, and its own reading{} goes on from there.
 */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "app/presenter.h"
#include "commands.h"
#include "core/precision.h"
#include "base/i18n.h"
#include "lesson/lesson.h"
#include "lesson_report.h"

/* Checks one lesson to its end, every expectation and prediction into r;
 * in English when the report is for a machine (TAP, JUnit). */
static void check_lesson(rs_lesson_report *r, const char *path, rs_lang lang)
{
    rs_lesson *l;
    rs_error e;
    rs_lesson_report_begin(r, path);
    if (rs_lesson_open(&l, path, lang, &e) != RS_OK) {
        rs_lesson_report_end(r, 0, 0, &e);
        return;
    }
    rs_lesson_on_check(l, rs_lesson_report_check, r);
    rs_lesson_check_screen(l, 1); /* and each prediction's answer kept off the screen */
    if (rs_lesson_run(l, NULL, NULL, &e) != RS_OK)
        rs_lesson_report_end(r, 0, 0, &e);
    else
        rs_lesson_report_end(r, rs_lesson_steps(l), rs_lesson_slides(l), NULL);
    rs_lesson_close(l);
}

/* 1 if path names a course's index (lessons/index) rather than a lesson. */
static int is_index(const char *path)
{
    const char *slash = strrchr(path, '/');
    return strcmp(slash ? slash + 1 : path, "index") == 0;
}

/* What path is, if not a lesson: a scene or a folder given by mistake is
 * said so, where Lua would call it a syntax error. 0 for a lesson. */
static int not_a_lesson(rs_lesson_report *r, const char *path)
{
    struct stat st;
    rs_error e;
    const size_t n = strlen(path);
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        rs_error_set(&e, RS_ERR_USAGE, path, 0, 0,
                     "a folder, not a lesson: give its lessons (FOLDER/*.lua) or its index (FOLDER/index)");
    else if (n >= 6 && strcmp(path + n - 6, ".scene") == 0)
        rs_error_set(&e, RS_ERR_USAGE, path, 0, 0,
                     "a scene, not a lesson: a lesson shows it with scene(\"...\"), and `raystep FILE.scene` opens it");
    else
        return 0;
    rs_lesson_report_begin(r, path);
    rs_lesson_report_end(r, 0, 0, &e);
    return 1;
}

/* Checks every lesson given, and every lesson an index given lists, each to
 * its end, reporting every expectation (lesson_report.h). --tap and
 * --junit FILE choose the report; the options may stand anywhere. */
static int check(int argc, char **argv)
{
    int tap = 0, n = 0;
    const char *junit = NULL;
    for (int i = 0; i < argc; i++) {
        if (strcmp(argv[i], "--tap") == 0) {
            tap = 1;
        } else if (strcmp(argv[i], "--junit") == 0 || strncmp(argv[i], "--junit=", 8) == 0) {
            junit = argv[i][7] == '=' ? argv[i] + 8 : i + 1 < argc ? argv[++i] : NULL;
            if (!junit || !junit[0]) {
                rs_report("lesson --check: --junit needs the file to write (--junit FILE)");
                return RS_EXIT_INPUT;
            }
        } else if (argv[i][0] == '-' && argv[i][1] == '-') {
            rs_report("lesson --check: unknown option '%s' (the options are --tap and --junit FILE)", argv[i]);
            return RS_EXIT_INPUT;
        } else {
            argv[n++] = argv[i];
        }
    }
    if (n == 0) {
        rs_report("lesson --check: no lesson given (usage: raystep lesson --check [--tap] [--junit FILE] FILE...)");
        return RS_EXIT_INPUT;
    }
    rs_lesson_report *r = rs_lesson_report_new(tap, junit);
    if (!r) {
        rs_report("out of memory");
        return RS_EXIT_IO;
    }
    /* a machine's report reads the same whatever --lang: the messages' own words */
    const rs_lang lang = tap || junit ? RS_LANG_EN : rs_lang_current();
    for (int i = 0; i < n; i++) {
        if (not_a_lesson(r, argv[i]))
            continue;
        if (!is_index(argv[i])) {
            check_lesson(r, argv[i], lang);
            continue;
        }
        enum { MOST = 256 };
        static char listed[MOST][512];
        rs_error e;
        const int k = rs_lesson_index(argv[i], listed, MOST, &e);
        if (k < 0) {
            rs_lesson_report_begin(r, argv[i]);
            rs_lesson_report_end(r, 0, 0, &e);
        }
        for (int j = 0; j < k; j++)
            if (!not_a_lesson(r, listed[j]))
                check_lesson(r, listed[j], lang);
    }
    return rs_lesson_report_finish(r);
}

/* Takes the reading options out of the lesson's own arguments, wherever
 * they are, and makes them what every lesson starts with (a lesson's
 * reading{} still changes them), in the core of the precision they name.
 * Returns 0 after reporting a bad one. */
static int take_reading(int *argc, char **argv)
{
    rs_options o = rs_options_default();
    int n = 0;
    for (int i = 0; i < *argc;) {
        rs_error e;
        rs_option_arg t = rs_options_read_arg(&o, *argc, argv, &i, &e);
        if (t == RS_OPTION_BAD) {
            rs_report_error(&e);
            return 0;
        }
        if (t == RS_OPTION_OTHER)
            argv[n++] = argv[i++];
    }
    *argc = n;
    const rs_door *door = rs_door_for(&o);
    if (!door)
        return 0;
    rs_lesson_use_door(door);
    rs_lesson_use_options(&o);
    return 1;
}

int rs_cmd_lesson(int argc, char **argv)
{
    if (!take_reading(&argc, argv))
        return RS_EXIT_INPUT;
    if (argc > 0 && strcmp(argv[0], "--check") == 0)
        return check(argc - 1, argv + 1);
    return rs_presenter_main(argc, argv);
}
