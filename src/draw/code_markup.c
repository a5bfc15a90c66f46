/*
 * code_markup.c — draw: one line of the code panel's listing as pango
 * markup, coloured the way the rest of the window colours the lecture.
 */
#include <stdio.h>
#include <string.h>

#include "draw/code_internal.h"

/* The colour a lecture name is printed in, matching the schematic's arrows. */
static int name_role(const char *w, size_t len)
{
    static const struct { const char *name; rs_role role; } names[] = {
        {"DXTF", RS_ROLE_DXTF}, {"DYTF", RS_ROLE_DYTF}, {"VV0", RS_ROLE_CORNER},
        {"V", RS_ROLE_CURRENT}, {"S", RS_ROLE_CORNER}, {"R", RS_ROLE_CORNER},
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strlen(names[i].name) == len && strncmp(w, names[i].name, len) == 0)
            return (int)names[i].role;
    return -1;
}

/* Pango markup for one line of code: comments muted and italic, keywords bold,
 * the lecture's vectors in their schematic colours. The plain text (and so
 * every byte column) is the line itself. */
void rs_code_markup(const char *line, const rs_theme *t, char *out, size_t n)
{
    char hex[8], esc[256];
    out[0] = '\0';
    for (const char *p = line; *p;) {
        if (p[0] == '/' && p[1] == '*') {
            const char *e = strstr(p + 2, "*/");
            size_t len = e ? (size_t)(e + 2 - p) : strlen(p);
            char part[256];
            snprintf(part, sizeof part, "%.*s", (int)len, p);
            rs_text_escape(part, esc, sizeof esc);
            rs_theme_hex(t->muted, hex);
            rs_text_cat(out, n, "<span foreground='%s' style='italic'>%s</span>", hex, esc);
            p += len;
        } else if ((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') || *p == '_') {
            const char *e = p;
            while ((*e >= 'A' && *e <= 'Z') || (*e >= 'a' && *e <= 'z') || (*e >= '0' && *e <= '9') || *e == '_')
                e++;
            size_t len = (size_t)(e - p);
            int role = name_role(p, len);
            int kw = (len == 3 && !strncmp(p, "for", 3)) || (len == 2 && !strncmp(p, "if", 2));
            if (role >= 0) {
                rs_theme_hex(t->role[role].rgb, hex);
                rs_text_cat(out, n, "<span foreground='%s' weight='bold'>%.*s</span>", hex, (int)len, p);
            } else if (kw) {
                rs_text_cat(out, n, "<b>%.*s</b>", (int)len, p);
            } else {
                rs_text_cat(out, n, "%.*s", (int)len, p);
            }
            p = e;
        } else {
            char one[2] = {*p, 0};
            rs_text_escape(one, esc, sizeof esc);
            rs_text_cat(out, n, "%s", esc);
            p++;
        }
    }
}
