/*
 * trace.c — core: building and expanding derivation records.
 *
 * Called only when a host asked for a record, so nothing here is on the
 * full-speed path.
 */
#include "trace.h"
#include "num.h"

#include <stdio.h>
#include <string.h>

/* Every field but the terms and roots past the counts, which nothing reads:
 * clearing the whole record (over a kilobyte, every object at every step)
 * was about a sixth of a flat scene's stepping. */
void rs_trace_begin(rs_trace_object *t, int index, const char *kind, const char *method,
                    const char *equation, const char *substituted)
{
    t->object = index;
    t->kind = kind;
    t->method = method;
    t->equation = equation;
    t->substituted = substituted;
    t->derive = NULL;
    t->nterms = t->nroots = 0;
    t->chosen = -1;
    t->why = "";
    t->hit = 0;
    t->s = 0;
    t->point = t->normal = (vec3){0, 0, 0};
    t->negative_root = t->nan = 0;
}

/* Terms past RS_TRACE_TERMS are dropped: a record is a view of the maths, and
 * a truncated view is better than a write past the array. */
static rs_term *add_term(rs_trace_object *t, const char *name, int dim)
{
    if (t->nterms >= RS_TRACE_TERMS)
        return NULL;
    rs_term *m = &t->terms[t->nterms++];
    m->name = name;
    m->dim = dim;
    return m;
}

void rs_trace_scalar(rs_trace_object *t, const char *name, real v)
{
    rs_term *m = add_term(t, name, 1);
    if (m) {
        m->v[0] = v;
        m->v[1] = m->v[2] = 0;
    }
    if (isnan(v))
        t->nan = 1;
}

void rs_trace_vector(rs_trace_object *t, const char *name, vec3 v)
{
    rs_term *m = add_term(t, name, 3);
    if (m) {
        m->v[0] = v.x;
        m->v[1] = v.y;
        m->v[2] = v.z;
    }
    if (isnan(v.x) || isnan(v.y) || isnan(v.z))
        t->nan = 1;
}

void rs_trace_root(rs_trace_object *t, real s)
{
    if (t->nroots >= RS_TRACE_ROOTS)
        return;
    int i = t->nroots++;
    while (i > 0 && t->roots[i - 1] > s) {
        t->roots[i] = t->roots[i - 1];
        i--;
    }
    t->roots[i] = s;
    if (s < 0)
        t->negative_root = 1;
    if (isnan(s))
        t->nan = 1;
}

const rs_term *rs_trace_find(const rs_trace_object *t, const char *name)
{
    for (int i = 0; i < t->nterms; i++)
        if (strcmp(t->terms[i].name, name) == 0)
            return &t->terms[i];
    return NULL;
}

/* Appends the text t at *at, keeping the buffer NUL-terminated. */
static void put(char *buf, size_t n, size_t *at, const char *t)
{
    int w = *at + 1 < n ? snprintf(buf + *at, n - *at, "%s", t) : 0;
    if (w > 0)
        *at += (size_t)w < n - *at ? (size_t)w : n - *at - 1;
}

/* 1 if the text before `end` (start..end) closes with an operator that a
 * negative number after it would be misread with: "·", "/", "√", "−"
 * (and a space after it). */
static int binds(const char *start, const char *end)
{
    if (end > start && end[-1] == ' ')
        end--;
    const size_t n = (size_t)(end - start);
    return (n >= 1 && end[-1] == '/') || (n >= 2 && memcmp(end - 2, "\xC2\xB7", 2) == 0) ||
           (n >= 3 && (memcmp(end - 3, "\xE2\x88\x92", 3) == 0 || memcmp(end - 3, "\xE2\x88\x9A", 3) == 0));
}

/* 1 if s opens with a superscript power: ², ³ or ⁴. */
static int power(const char *s)
{
    /* strncmp, not memcmp: s may be the text's last byte */
    return strncmp(s, "\xC2\xB2", 2) == 0 || strncmp(s, "\xC2\xB3", 2) == 0 ||
           strncmp(s, "\xE2\x81\xB4", 3) == 0;
}

/* The term a field's name ("f" or "P.x") names, and in *comp the component
 * (0..2), or −1 for the whole term. */
static const rs_term *field_term(const rs_trace_object *t, const char *name, int *comp)
{
    *comp = -1;
    const rs_term *m = rs_trace_find(t, name);
    const size_t len = strlen(name);
    if (!m && len > 2 && name[len - 2] == '.' && name[len - 1] >= 'x' && name[len - 1] <= 'z') {
        char base[32];
        memcpy(base, name, len - 2);
        base[len - 2] = '\0';
        m = rs_trace_find(t, base);
        if (!m || m->dim != 3)
            return NULL;
        *comp = name[len - 1] - 'x';
    }
    return m;
}

int rs_trace_expand(const rs_trace_object *t, const char *tmpl, int digits, char *buf, size_t n)
{
    size_t at = 0;
    int missing = 0;
    if (n == 0)
        return 0;
    buf[0] = '\0';
    for (const char *p = tmpl ? tmpl : ""; *p && at + 1 < n;) {
        const char *close = *p == '{' ? strchr(p, '}') : NULL;
        if (close) {
            char name[32];
            size_t len = (size_t)(close - p - 1);
            const rs_term *m = NULL;
            int comp = -1;
            if (len < sizeof name) {
                memcpy(name, p + 1, len);
                name[len] = '\0';
                m = field_term(t, name, &comp);
            }
            char num[3 * RS_NUM_BUF];
            if (m && m->dim == 3 && comp < 0) {
                put(buf, n, &at, rs_num_format_vec(v3(m->v[0], m->v[1], m->v[2]), digits, num,
                                                   sizeof num));
            } else if (m) {
                rs_num_format(m->v[comp < 0 ? 0 : comp], digits, num, sizeof num);
                const int paren = num[0] == '-' && (binds(buf, buf + at) || power(close + 1));
                if (paren)
                    put(buf, n, &at, "(");
                put(buf, n, &at, num);
                if (paren)
                    put(buf, n, &at, ")");
            } else {
                put(buf, n, &at, "?");
                missing++;
            }
            p = close + 1;
        } else {
            buf[at++] = *p++;
            buf[at] = '\0';
        }
    }
    return missing;
}
