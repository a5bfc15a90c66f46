/*
 * error.h — core: errors as values.
 *
 * A function that can fail returns RS_OK or an rs_status and fills an
 * rs_error with a message and, where the error is about a file, the file
 * name, line and column. Nothing below front/ exits, and the core never
 * prints: the hosts that talk to a person (front/, and app/ for the window's
 * own options and actions) show the message.
 *
 * Messages are written in English; the error also keeps the message's format
 * (a string literal, extracted for translation because rs_error_set is a
 * gettext keyword) and each argument formatted on its own, so that the layer
 * that shows the error can put it in any language (rs_error_text) without
 * the core knowing of catalogues.
 */
#ifndef RS_ERROR_H
#define RS_ERROR_H

#include <stdarg.h>
#include <stddef.h>

typedef enum rs_status {
    RS_OK = 0,
    RS_ERR_PARSE,  /* malformed scene text */
    RS_ERR_CAMERA, /* camera data with no virtual screen (VV ∥ UP, α out of range...) */
    RS_ERR_IO,     /* a file that cannot be read or written */
    RS_ERR_USAGE,  /* a bad option value */
    RS_ERR_NOMEM,
    RS_ERR_STOPPED /* the host's rs_cancel (cancel.h) asked to stop before the end */
} rs_status;

#define RS_ERROR_ARGS 8 /* arguments a message keeps for translation */

/* What went wrong and where. line/col are 1-based; 0 means "not known". */
typedef struct rs_error {
    char file[256]; /* file the error is about, "" if none */
    int line;       /* 1-based line, 0 if none */
    int col;        /* 1-based column, 0 if none */
    char msg[512];  /* one line in English, no trailing newline, no "file:line:" prefix */
    const char *fmt;                /* the message's format (its msgid), NULL if not kept */
    int nargs;                      /* arguments below */
    char arg[RS_ERROR_ARGS][160];   /* each argument of fmt, formatted alone */
    unsigned char arg_is_text[RS_ERROR_ARGS]; /* 1 for %s: a phrase (with a space) is translated too */
    rs_status status; /* the status rs_error_set returned with it: a host whose call gave back
                         no status (a door's open) tells running out of memory from bad input */
} rs_error;

/* Fills e (which may be NULL) and returns st, so callers can `return rs_error_set(...)`.
 * fmt must be a string literal (it is kept, and it is the message id). */
rs_status rs_error_set(rs_error *e, rs_status st, const char *file, int line, int col,
                       const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;

/* rs_error_set with a va_list, for functions that wrap it (same rules). */
rs_status rs_error_setv(rs_error *e, rs_status st, const char *file, int line, int col,
                        const char *fmt, va_list ap);

/* A translation: the message msgid in some language, or msgid itself. */
typedef const char *(*rs_translate_fn)(const char *msgid);

/* The message of e translated by tr (NULL: English) into buf: tr(e->fmt)
 * with e's arguments; an argument given as %s that is a phrase (it has a
 * space) is passed through tr too, a single word (a statement's name, the
 * user's word) never is. */
void rs_error_text(const rs_error *e, rs_translate_fn tr, char *buf, size_t n);

/* Writes "file:line:col: msg" (omitting the parts that are unknown) into buf,
 * the message translated by tr (NULL: English). */
void rs_error_format_tr(const rs_error *e, rs_translate_fn tr, char *buf, size_t n);

/* rs_error_format_tr in English. */
void rs_error_format(const rs_error *e, char *buf, size_t n);

#endif
