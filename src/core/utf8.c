/*
 * utf8.c — core: UTF-8 checks and escapes (see utf8.h).
 *
 * The rules are those of RFC 3629, section 4: the shortest form only, no
 * surrogates (U+D800–U+DFFF), nothing above U+10FFFF.
 */
#include "utf8.h"

size_t rs_utf8_char(const char *p, size_t n)
{
    if (n == 0)
        return 0;
    const unsigned char c = (unsigned char)p[0];
    if (c < 0x80)
        return 1;
    size_t len;
    unsigned lo = 0x80, hi = 0xBF; /* range of the second byte */
    if (c >= 0xC2 && c <= 0xDF)
        len = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
        len = 3;
        if (c == 0xE0)
            lo = 0xA0; /* overlong below U+0800 */
        else if (c == 0xED)
            hi = 0x9F; /* surrogates */
    } else if (c >= 0xF0 && c <= 0xF4) {
        len = 4;
        if (c == 0xF0)
            lo = 0x90; /* overlong below U+10000 */
        else if (c == 0xF4)
            hi = 0x8F; /* above U+10FFFF */
    } else
        return 0;
    if (n < len)
        return 0;
    const unsigned char c1 = (unsigned char)p[1];
    if (c1 < lo || c1 > hi)
        return 0;
    for (size_t i = 2; i < len; i++)
        if (((unsigned char)p[i] & 0xC0) != 0x80)
            return 0;
    return len;
}

size_t rs_utf8_check(const char *p, size_t n)
{
    size_t i = 0;
    while (i < n) {
        size_t k = rs_utf8_char(p + i, n - i);
        if (k == 0)
            return i;
        i += k;
    }
    return n;
}

/* 1 if the character at p (of k bytes) is a C0 or C1 control or DEL. */
static int is_control(const unsigned char *p, size_t k)
{
    if (k == 1)
        return p[0] < 0x20 || p[0] == 0x7F;
    return k == 2 && p[0] == 0xC2 && p[1] < 0xA0;
}

size_t rs_utf8_escape(const char *p, size_t n, char *out, size_t cap)
{
    static const char hex[] = "0123456789ABCDEF";
    if (cap == 0)
        return 0;
    size_t i = 0, o = 0;
    while (i < n) {
        size_t k = rs_utf8_char(p + i, n - i);
        if (k && !is_control((const unsigned char *)p + i, k)) {
            if (o + k >= cap)
                break;
            for (size_t j = 0; j < k; j++)
                out[o++] = p[i + j];
            i += k;
            continue;
        }
        /* one escaped byte at a time: an invalid byte, or each byte of a control */
        size_t m = k ? k : 1;
        if (o + 4 * m >= cap)
            break;
        for (size_t j = 0; j < m; j++) {
            const unsigned char b = (unsigned char)p[i + j];
            out[o++] = '\\';
            out[o++] = 'x';
            out[o++] = hex[b >> 4];
            out[o++] = hex[b & 15];
        }
        i += m;
    }
    out[o] = '\0';
    return i;
}
