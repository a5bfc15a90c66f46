/*
 * compare_window.h — app: the window of `raystep compare`, two readings
 * of one scene side by side under one cursor (docs/compare.md).
 */
#ifndef RS_APP_COMPARE_WINDOW_H
#define RS_APP_COMPARE_WINDOW_H

#include "core/options.h"

/* Opens the comparison window on scene, the left column read with `left`,
 * the right with `right` (each precision −1: the program's default), and
 * argv the window's own options (--size, --actions, --screenshot...), as
 * the debugger window takes them. Returns the process exit status, as
 * rs_app_main does: 0 on a normal close, 1 without a display (or in a
 * build without the comparison window, said on standard error), 2 on a
 * scene or usage error. */
int rs_compare_window(const char *scene, const rs_options *left, const rs_options *right,
                      int argc, char **argv);

/* 1 if arg is one of the window's options that takes its value in the next
 * word ("--size 1280x720"; "--size=1280x720" is one word), so that a
 * command handing the window its words keeps the value with it. */
int rs_compare_window_takes_value(const char *arg);

#endif
