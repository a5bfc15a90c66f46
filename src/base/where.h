/*
 * where.h — base: where the installed files are, found from the program's
 * own place.
 *
 * An installed program lives in PREFIX/bin and its files in
 * PREFIX/share/raystep and PREFIX/share/locale, so they are looked for
 * beside the program first: the same build then runs from /usr/local, from
 * /usr (the Debian package) or from an unpacked folder, whatever PREFIX it
 * was compiled with. The compiled-in RS_DATADIR is the last resort.
 */
#ifndef RS_BASE_WHERE_H
#define RS_BASE_WHERE_H

#include <stddef.h>

/* The folder of the running program, with a trailing '/', into buf (n
 * bytes); "" when it cannot be known. Returns buf. */
char *rs_exe_dir(char *buf, size_t n);

/* The installed file share/raystep/rel: beside the program if it can be
 * read there, else under RS_DATADIR. Written into buf (n bytes); returns buf. */
char *rs_share_path(const char *rel, char *buf, size_t n);

#endif
