/*
 * where.c — base: the program's own folder, and the installed files beside it
 * (where.h).
 */
#include "base/where.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#ifndef RS_DATADIR
#define RS_DATADIR "/usr/local/share/raystep"
#endif

char *rs_exe_dir(char *buf, size_t n)
{
    buf[0] = '\0';
#if defined(__linux__)
    ssize_t len = readlink("/proc/self/exe", buf, n - 1);
    if (len <= 0)
        len = 0;
    buf[len] = '\0';
    char *slash = strrchr(buf, '/');
    if (slash)
        slash[1] = '\0';
    else
        buf[0] = '\0';
#else
    (void)n;
#endif
    return buf;
}

char *rs_share_path(const char *rel, char *buf, size_t n)
{
    char dir[1024];
    if (rs_exe_dir(dir, sizeof dir)[0] &&
        snprintf(buf, n, "%s../share/raystep/%s", dir, rel) < (int)n && access(buf, R_OK) == 0)
        return buf;
    snprintf(buf, n, "%s/%s", RS_DATADIR, rel);
    return buf;
}
