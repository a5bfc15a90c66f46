/*
 * presenter.h — app: a lesson played in the window, for a class.
 *
 * Keys (a presenter remote's included): PgDn, Space, Right: next step;
 * PgUp, Left, Backspace: previous step; Home / End: first / last step;
 * I: the lessons of lessons/index (Up, Down, Enter or 1-9 to choose one);
 * L: language; T: theme; F: fullscreen; Ctrl+= Ctrl+- Ctrl+0: text size;
 * Esc: close the list, leave fullscreen, then quit.
 */
#ifndef RS_APP_PRESENTER_H
#define RS_APP_PRESENTER_H

/* Plays a lesson. argv holds the arguments after `lesson`: [FILE]
 * [--index FILE] [--size WxH] [--theme dark|light] [--actions LIST]
 * [--screenshot FILE.png]. LIST names keys ("PgDn", "Left", "I") or the
 * presenter's actions ("next", "back", "first", "last", "index",
 * "choose:N", "language", "theme"). Returns the exit status: 0, 1 without a
 * display or on a write error, 2 on a bad command line or lesson. */
int rs_presenter_main(int argc, char **argv);

#endif
