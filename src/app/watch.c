/*
 * watch.c — app: the scene file's folder watched with inotify (see watch.h).
 *
 * Uses Linux's inotify(7); on other systems rs_watch_open says it cannot
 * watch.
 */
#include "app/watch.h"

#include <stdio.h>
#include <string.h>

#if defined(__linux__)
#include <errno.h>
#include <fcntl.h>
#include <sys/inotify.h>
#include <unistd.h>

int rs_watch_open(rs_watch *w, const char *path)
{
    memset(w, 0, sizeof *w);
    w->fd = w->wd = -1;
    const char *slash = strrchr(path, '/');
    char dir[4096];
    if (slash)
        snprintf(dir, sizeof dir, "%.*s", slash == path ? 1 : (int)(slash - path), path);
    else
        snprintf(dir, sizeof dir, ".");
    snprintf(w->name, sizeof w->name, "%s", slash ? slash + 1 : path);
    w->fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (w->fd < 0)
        return -1;
    w->wd = inotify_add_watch(w->fd, dir, IN_CLOSE_WRITE | IN_MOVED_TO);
    if (w->wd < 0) {
        rs_watch_close(w);
        return -1;
    }
    return 0;
}

int rs_watch_saved(rs_watch *w)
{
    if (w->fd < 0)
        return 0;
    /* aligned as struct inotify_event, as inotify(7) shows */
    char buf[4096] __attribute__((aligned(__alignof__(struct inotify_event))));
    int saved = 0;
    for (;;) {
        ssize_t n = read(w->fd, buf, sizeof buf);
        if (n <= 0)
            break; /* EAGAIN: nothing more waiting */
        for (char *p = buf; p < buf + n;) {
            const struct inotify_event *ev = (const struct inotify_event *)p;
            if (ev->len && strcmp(ev->name, w->name) == 0)
                saved = 1;
            p += sizeof *ev + ev->len;
        }
    }
    return saved;
}

void rs_watch_close(rs_watch *w)
{
    if (w->fd >= 0)
        close(w->fd);
    w->fd = w->wd = -1;
}

#else

int rs_watch_open(rs_watch *w, const char *path)
{
    (void)path;
    memset(w, 0, sizeof *w);
    w->fd = w->wd = -1;
    return -1;
}

int rs_watch_saved(rs_watch *w) { (void)w; return 0; }
void rs_watch_close(rs_watch *w) { (void)w; }

#endif
