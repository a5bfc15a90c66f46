/*
 * error.h — core: errors as values.
 *
 * Layer: core (C11). A function that can fail returns RS_OK or an rs_status
 * and fills an rs_error with a message and, where the error is about a file,
 * the file name, line and column. Only front/ prints and exits.
 */
#ifndef RS_ERROR_H
#define RS_ERROR_H

#include <stddef.h>

typedef enum rs_status {
    RS_OK = 0,
    RS_ERR_PARSE,  /* malformed scene text */
    RS_ERR_CAMERA, /* camera data with no virtual screen (VV ∥ UP, α out of range...) */
    RS_ERR_IO,     /* a file that cannot be read or written */
    RS_ERR_USAGE,  /* a bad option value */
    RS_ERR_NOMEM
} rs_status;

/* What went wrong and where. line/col are 1-based; 0 means "not known". */
typedef struct rs_error {
    char file[256]; /* file the error is about, "" if none */
    int line;       /* 1-based line, 0 if none */
    int col;        /* 1-based column, 0 if none */
    char msg[512];  /* one line, no trailing newline, no "file:line:" prefix */
} rs_error;

/* Fills e (which may be NULL) and returns st, so callers can `return rs_error_set(...)`. */
rs_status rs_error_set(rs_error *e, rs_status st, const char *file, int line, int col,
                       const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;

/* Writes "file:line:col: msg" (omitting the parts that are unknown) into buf. */
void rs_error_format(const rs_error *e, char *buf, size_t n);

#endif
