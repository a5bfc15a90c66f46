/*
 * app.h — entry point of the interactive debugger window.
 * The loop's state stays opaque, so front/ needs no SDL or cairo headers to
 * call it.
 */
#ifndef RS_APP_H
#define RS_APP_H

/*
 * Run the debugger window. argv holds the arguments after the command word:
 * [SCENE] [reading options] (default scene scenes/lecture.scene).
 * Returns the process exit status: 0 on a normal close, 1 without a
 * display, 2 on a scene or usage error.
 */
int rs_app_main(int argc, char **argv);

/* raystep check --debug: the student's divergences (draw/student.h), shown
 * by the windows opened from now on; s must outlive them. NULL: none. */
struct rs_student_view;
void rs_app_set_student(const struct rs_student_view *s);

/* raystep compare's window (compare_window.h is its entry): rs_app_open
 * for two columns, sides[0] the left, sides[1] the right (core/options.h;
 * precision −1: the program's default), both driven by one cursor; argv
 * holds the scene and the window's options as rs_app_main takes them, and
 * any reading option in it is the left's before sides[0]. */
typedef struct rs_app rs_app;
struct rs_options;
int rs_app_open_compare(rs_app **out, int argc, char **argv, const struct rs_options *sides);
/* Column side's core (0 the left, as rs_app_core; 1 the right) and its door;
 * NULL for side 1 in a window that compares nothing. */
struct rs_core;
struct rs_door;
struct rs_core *rs_app_side_core(rs_app *a, int side, const struct rs_door **door);
/* raystep open: the state (base/state.h) the next window opens to, its
 * view, breakpoints and step; s must outlive the opening. NULL: none. */
struct rs_state;
void rs_app_set_state(const struct rs_state *s);

/* ---- the loop, one iteration at a time (for tests and other hosts) ------- */

struct rs_action;
struct rs_core;
struct rs_door;
struct rs_view;

/* Parses argv as rs_app_main does, loads the scene and opens the window.
 * Returns 0 and sets *out, or the exit status rs_app_main would return
 * (the reason already printed to stderr) with *out = NULL. */
int rs_app_open(rs_app **out, int argc, char **argv);
void rs_app_close(rs_app *a);

/* Handles the events that are waiting (waiting up to wait_ms for the first
 * when there is nothing to do), advances a running debugger by the time
 * since the last iteration and redraws if anything changed. Returns 0 once
 * the user has asked to quit. */
int rs_app_iterate(rs_app *a, int wait_ms);

/* Applies one command of the table (app/commands.h), to the debugger or to
 * the window, as a key would. Returns an rs_status; a failed command's
 * message shows in the status bar. */
struct rs_input;
int rs_app_input(rs_app *a, const struct rs_input *in);

/* rs_app_input of a debugger action. */
int rs_app_apply(rs_app *a, const struct rs_action *act);

/* The core shown and its door (core/door.h): a reload or Shift+P puts
 * another there, so a host asks again after either. */
const struct rs_door *rs_app_door(const rs_app *a);
struct rs_core *rs_app_core(rs_app *a);
struct rs_view *rs_app_view(rs_app *a);
int rs_app_frames(const rs_app *a); /* frames drawn since the window opened */
int rs_app_rendering(const rs_app *a); /* 1 while a full-speed render runs on its thread */

/* Colour 0xRRGGBB of the last frame drawn at window point (x, y) in logical
 * units, or -1 outside the window. */
long rs_app_frame_pixel(const rs_app *a, double x, double y);

#endif
