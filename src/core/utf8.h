/*
 * utf8.h — core: checking UTF-8 and showing any bytes as printable text.
 *
 * A scene, a lesson or a file name may hold any bytes. Whatever reaches a
 * terminal, the window or a JSON string goes through rs_utf8_escape first, so
 * a binary file's bytes are shown as "\xNN" and never echoed raw: a byte that
 * is not part of a valid UTF-8 character, and every control character, is
 * written as a backslash, 'x' and two hexadecimal digits.
 */
#ifndef RS_UTF8_H
#define RS_UTF8_H

#include <stddef.h>

/* Length (1 to 4) of the valid UTF-8 character that starts p[0..n), or 0 if
 * p does not start one: a stray continuation byte, an overlong form, a
 * surrogate, a code point above U+10FFFF or a character cut by the end. */
size_t rs_utf8_char(const char *p, size_t n);

/* Offset of the first byte of p[0..n) that is not part of valid UTF-8, or n
 * if the whole text is valid. */
size_t rs_utf8_check(const char *p, size_t n);

/* Writes p[0..n) into out[0..cap) with each invalid byte and each control
 * character (U+0000–U+001F, U+007F–U+009F) as "\xNN" (every byte of a
 * control character), always NUL-terminated, never cutting a character or
 * an escape in two. Returns the bytes of p consumed (less than n if out was
 * too small). */
size_t rs_utf8_escape(const char *p, size_t n, char *out, size_t cap);

#endif
