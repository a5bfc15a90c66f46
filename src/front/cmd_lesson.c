/*
 * cmd_lesson.c — front: `raystep lesson`, a lesson in the window or checked
 * headless.
 *
 *     raystep lesson [FILE]              the presenter window (FILE: the
 *                                        first lesson of lessons/index)
 *     raystep lesson --check FILE...     every step run headless; a failed
 *                                        expectation or answer key, or a
 *                                        prediction whose answer the window
 *                                        shows before its reveal, is
 *                                        "FILE:LINE: message", exit status 2
 *
 * Both take the reading options (core/options.h) anywhere: the lesson starts
 * in that reading, and its own reading{} goes on from there.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "app/presenter.h"
#include "commands.h"
#include "core/precision.h"
#include "base/i18n.h"
#include "lesson/lesson.h"

/* Runs each lesson to its end; prints one line per lesson. */
static int check(int argc, char **argv)
{
    if (argc == 0) {
        rs_report("lesson --check: no lesson given (usage: raystep lesson --check FILE...)");
        return RS_EXIT_INPUT;
    }
    int bad = 0;
    for (int i = 0; i < argc; i++) {
        rs_lesson *l;
        rs_error e;
        if (rs_lesson_open(&l, argv[i], rs_lang_current(), &e) != RS_OK) {
            rs_report_error(&e);
            bad = 1;
            continue;
        }
        rs_lesson_check_screen(l, 1);
        if (rs_lesson_run(l, NULL, NULL, &e) != RS_OK) {
            fprintf(stderr, "%s\n", e.msg);
            bad = 1;
        } else {
            printf(_("%s: %d steps, %d slides: every expectation holds\n"), argv[i],
                   rs_lesson_steps(l), rs_lesson_slides(l));
        }
        rs_lesson_close(l);
    }
    if (fflush(stdout) != 0 || ferror(stdout)) { /* a full disk or a closed pipe is said */
        rs_report("cannot write to standard output: %s", strerror(errno));
        return RS_EXIT_IO;
    }
    return bad ? RS_EXIT_INPUT : RS_EXIT_OK;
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
