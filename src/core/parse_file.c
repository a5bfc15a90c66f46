/*
 * parse_file.c — core: a scene file read whole and parsed, with a bound on
 * its size.
 */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input.h"
#include "scene.h"

/* Reads all of f into a new buffer (*text, *len), but no more than max + 1
 * bytes, so that a stream with no end (/dev/zero) or a huge file is refused
 * without first filling memory. Returns 0 with errno set on a read error or
 * when memory runs out. */
static int read_all(FILE *f, size_t max, char **text, size_t *len)
{
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    if (!buf)
        return 0;
    for (;;) {
        n += fread(buf + n, 1, cap - n, f);
        if (ferror(f)) {
            int err = errno ? errno : EIO;
            free(buf);
            errno = err;
            return 0;
        }
        if (feof(f) || n > max)
            break;
        if (n == cap) {
            char *q = cap > SIZE_MAX / 2 ? NULL : realloc(buf, cap * 2);
            if (!q) {
                free(buf);
                errno = ENOMEM;
                return 0;
            }
            buf = q;
            cap *= 2;
        }
    }
    *text = buf;
    *len = n;
    return 1;
}

rs_status rs_scene_load(rs_scene *s, const char *path, rs_error *e)
{
    memset(s, 0, sizeof *s);
    FILE *f;
    const rs_status opened = rs_input_open(&f, path, e);
    if (opened != RS_OK)
        return opened;
    char *text = NULL;
    size_t len = 0;
    errno = 0;
    if (!read_all(f, RS_SCENE_MAX_BYTES, &text, &len)) {
        int err = errno ? errno : EIO;
        fclose(f);
        return rs_error_set(e, err == ENOMEM ? RS_ERR_NOMEM : RS_ERR_IO, path, 0, 0,
                            "cannot read: %s", strerror(err));
    }
    fclose(f);
    if (len > RS_SCENE_MAX_BYTES) {
        free(text);
        return rs_error_set(e, RS_ERR_PARSE, path, 0, 0,
                            "the file is larger than %d MiB, too large for a scene",
                            RS_SCENE_MAX_BYTES >> 20);
    }
    rs_status st = rs_scene_parse(s, text, len, path, e);
    free(text);
    return st;
}
