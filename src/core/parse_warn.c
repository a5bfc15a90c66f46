/*
 * parse_warn.c — core: the warnings of a scene text: what it says that its
 * effects do not use (ambient without a shading effect, a material
 * attribute whose effect is off). The scene is read all the same.
 */
#include <stdarg.h>
#include <stdio.h>

#include "parse_internal.h"

/* One warning more in s: kept while there is room, counted always. */
static void warn(rs_scene *s, int line, int col, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

static void warn(rs_scene *s, int line, int col, const char *fmt, ...)
{
    if (s->nwarnings < RS_SCENE_WARNINGS) {
        va_list ap;
        va_start(ap, fmt);
        rs_error_setv(&s->warnings[s->nwarnings].e, RS_OK, s->file, line, col, fmt, ap);
        va_end(ap);
    }
    s->nwarnings++;
}

void rs_parse_check_unused(parser *p)
{
    rs_scene *s = p->s;
    const unsigned on = s->effects.on;
    if (p->first[ST_AMBIENT] && !rs_effects_lit(&s->effects))
        warn(s, p->first[ST_AMBIENT], p->ambient_col,
             "'ambient' has no effect without 'effects lambert' or 'effects phong'");
    for (int k = 0; k < s->nobjects; k++) {
        const rs_object *o = &s->objects[k];
        /* in the order they stand on the line */
        for (int after = 0;;) {
            int i = -1;
            for (int m = 0; m < RS_MAT_COUNT; m++)
                if (o->mat_col[m] > after && (i < 0 || o->mat_col[m] < o->mat_col[i]))
                    i = m;
            if (i < 0)
                break;
            after = o->mat_col[i];
            const material_attr *mat = &rs_parse_materials[i];
            if (!(on & mat->effect))
                warn(s, o->line, o->mat_col[i], "%s: '%s' has no effect without 'effects %s'",
                     rs_kinds[o->kind]->name, mat->name, mat->needs);
        }
    }
}

void rs_scene_warning_format(const rs_scene *s, int i, char *buf, size_t n)
{
    const rs_error *w = &s->warnings[i].e;
    snprintf(buf, n, "%s:%d:%d: warning: %s", s->file, w->line, w->col, w->msg);
}
