/*
 * watch.h — app: noticing that the window's scene file was saved.
 *
 * The watch is on the file's folder, not the file: an editor that saves by
 * writing a new file and renaming it over the old one replaces the file the
 * window opened, and a watch on that file would see only its deletion. A
 * save is a file of that name closed after writing, or renamed or moved
 * into place.
 */
#ifndef RS_WATCH_H
#define RS_WATCH_H

typedef struct rs_watch {
    int fd;         /* inotify descriptor, -1 if none */
    int wd;         /* watch on the folder */
    char name[256]; /* the file's name within its folder */
} rs_watch;

/* Starts watching the file at path. Returns 0, or -1 (w->fd = -1) if the
 * system cannot watch it; the window then works without reloading. */
int rs_watch_open(rs_watch *w, const char *path);

/* 1 if the file was saved since the last call, without waiting. */
int rs_watch_saved(rs_watch *w);

void rs_watch_close(rs_watch *w);

#endif
