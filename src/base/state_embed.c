/*
 * state_embed.c — base: a state inside a PNG, SVG or PDF file, put there
 * and found again (state_embed.h). cairo's PNG writer takes no text
 * chunks and its SVG writer no metadata, so the state goes into the bytes
 * they wrote, before those are written to the file whole.
 */
#include "base/state_embed.h"

#include <stdlib.h>
#include <string.h>

static const unsigned char PNG_SIG[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

uint32_t rs_state_crc32(const unsigned char *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; i++) {
        c ^= p[i];
        for (int k = 0; k < 8; k++)
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}

static uint32_t be32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

static void put_be32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24), p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8), p[3] = (unsigned char)v;
}

unsigned char *rs_state_png_insert(const unsigned char *png, size_t n, const char *state, size_t *out_n)
{
    /* signature, then IHDR: length 13, type, data, CRC */
    const size_t ihdr_end = 8 + 4 + 4 + 13 + 4;
    if (n < ihdr_end || memcmp(png, PNG_SIG, 8) != 0 || be32(png + 8) != 13 || memcmp(png + 12, "IHDR", 4) != 0)
        return NULL;
    const size_t key = sizeof RS_STATE_PNG_KEY, text = strlen(state); /* the key with its NUL separator */
    const size_t data = key + text, chunk = 4 + 4 + data + 4;
    if (data > 0x7FFFFFFFu)
        return NULL;
    unsigned char *o = malloc(n + chunk);
    if (!o)
        return NULL;
    memcpy(o, png, ihdr_end);
    unsigned char *c = o + ihdr_end;
    put_be32(c, (uint32_t)data);
    memcpy(c + 4, "tEXt", 4);
    memcpy(c + 8, RS_STATE_PNG_KEY, key);
    memcpy(c + 8 + key, state, text);
    put_be32(c + 8 + data, rs_state_crc32(c + 4, 4 + data)); /* over the type and the data */
    memcpy(c + chunk, png + ihdr_end, n - ihdr_end);
    *out_n = n + chunk;
    return o;
}

/* The first occurrence of the NUL-terminated s in n bytes at p, or NULL. */
static const unsigned char *find(const unsigned char *p, size_t n, const char *s)
{
    const size_t k = strlen(s);
    for (size_t i = 0; k <= n && i <= n - k; i++)
        if (p[i] == (unsigned char)s[0] && memcmp(p + i, s, k) == 0)
            return p + i;
    return NULL;
}

unsigned char *rs_state_svg_insert(const unsigned char *svg, size_t n, const char *state, size_t *out_n)
{
    const unsigned char *root = find(svg, n, "<svg");
    const unsigned char *end = root ? memchr(root, '>', n - (size_t)(root - svg)) : NULL;
    if (!end)
        return NULL;
    const size_t at = (size_t)(end - svg) + 1;
    static const char open[] = "\n<metadata id=\"" RS_STATE_SVG_ID "\">", close[] = "</metadata>";
    const size_t add = strlen(open) + strlen(state) + strlen(close);
    unsigned char *o = malloc(n + add);
    if (!o)
        return NULL;
    memcpy(o, svg, at);
    unsigned char *p = o + at;
    memcpy(p, open, strlen(open)), p += strlen(open);
    memcpy(p, state, strlen(state)), p += strlen(state);
    memcpy(p, close, strlen(close)), p += strlen(close);
    memcpy(p, svg + at, n - at);
    *out_n = n + add;
    return o;
}

/* Copies len bytes from p into out, if they fit with their NUL. */
static long give(const unsigned char *p, size_t len, char *out, size_t outn)
{
    if (len + 1 > outn)
        return -1;
    memcpy(out, p, len);
    out[len] = '\0';
    return (long)len;
}

/* The bytes from p up to the first byte of stop (or the end), n at most. */
static size_t until(const unsigned char *p, size_t n, const char *stop)
{
    size_t i = 0;
    while (i < n && !strchr(stop, p[i]))
        i++;
    return i;
}

long rs_state_find(const unsigned char *d, size_t n, char *out, size_t outn)
{
    if (n >= 8 && memcmp(d, PNG_SIG, 8) == 0) {
        const size_t key = sizeof RS_STATE_PNG_KEY;
        for (size_t at = 8; n - at >= 12;) {
            const size_t len = be32(d + at);
            if (len > n - at - 12)
                return 0; /* a chunk that runs past the file: nothing more to trust */
            if (memcmp(d + at + 4, "tEXt", 4) == 0 && len >= key && memcmp(d + at + 8, RS_STATE_PNG_KEY, key) == 0)
                return give(d + at + 8 + key, len - key, out, outn);
            if (memcmp(d + at + 4, "IEND", 4) == 0)
                return 0;
            at += 12 + len;
        }
        return 0;
    }
    const unsigned char *p;
    if (n >= 5 && memcmp(d, "%PDF-", 5) == 0) {
        if (!(p = find(d, n, "/Keywords (raystep=")))
            return 0;
        p += strlen("/Keywords (");
        return give(p, until(p, n - (size_t)(p - d), ")\\\n"), out, outn);
    }
    if ((p = find(d, n < 4096 ? n : 4096, "<svg"))) {
        static const char open[] = "<metadata id=\"" RS_STATE_SVG_ID "\">";
        if (!(p = find(d, n, open)))
            return 0;
        p += strlen(open);
        return give(p, until(p, n - (size_t)(p - d), "<\n"), out, outn);
    }
    return 0;
}
