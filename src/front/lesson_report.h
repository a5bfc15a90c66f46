/*
 * lesson_report.h — front: what `raystep lesson --check` prints of the
 * lessons it checks: every failure and a line per lesson that holds (the
 * plain report), or a TAP 13 line per expectation and prediction (--tap),
 * and a JUnit file (--junit FILE); both end with "N passed, N failed".
 */
#ifndef RS_FRONT_LESSON_REPORT_H
#define RS_FRONT_LESSON_REPORT_H

#include "core/error.h"

typedef struct rs_lesson_report rs_lesson_report;

/* A report, TAP on standard output if tap, plain otherwise, and a JUnit
 * file written at the end if junit is not NULL. NULL if out of memory. */
rs_lesson_report *rs_lesson_report_new(int tap, const char *junit);

/* The lesson at path begins; the expectations and predictions that follow
 * are its. */
void rs_lesson_report_begin(rs_lesson_report *r, const char *path);

/* One expectation or prediction (an rs_lesson_check_fn, r as user). */
void rs_lesson_report_check(void *r, const char *file, int line, int ok, const char *what);

/* The lesson ends: after steps and slides, or with the error e (NULL: none)
 * that stopped it, or that kept it from running (it cannot be read, it is
 * not a lesson). */
void rs_lesson_report_end(rs_lesson_report *r, int steps, int slides, const rs_error *e);

/* Ends the report ("N passed, N failed", the TAP plan, the JUnit file) and
 * frees r. Returns the exit status: RS_EXIT_OK if everything held,
 * RS_EXIT_INPUT if something failed, RS_EXIT_IO if the report could not be
 * written (said on stderr). */
int rs_lesson_report_finish(rs_lesson_report *r);

#endif
