/*
 * threads.c — front: how many threads a full-speed render uses (`--threads N`,
 * default all cores), for render and bench alike.
 */
#include <stdlib.h>
#include <unistd.h>

#include "commands.h"

int rs_cores(void)
{
    const long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n >= 1 && n <= RS_THREADS_MAX ? (int)n : n > RS_THREADS_MAX ? RS_THREADS_MAX : 1;
}

int rs_threads_parse(const char *text, int *n)
{
    char *end;
    const long v = strtol(text, &end, 10);
    if (end == text || *end != '\0' || v < 1 || v > RS_THREADS_MAX)
        return 0;
    *n = (int)v;
    return 1;
}
