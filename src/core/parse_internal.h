/*
 * parse_internal.h — core: private to the scene parser; what its files share.
 *
 * The scene text (docs/scene-format.md) is read a line at a time by
 * parse.c, which dispatches on a line's first word, reads the one-off
 * statements and the effects statement, gives the messages and warnings,
 * checks the text as a whole and reads a file. Light and the object kinds,
 * with their named attributes and the material attributes, are read by
 * parse_object.c; the numbers of a statement or an attribute by
 * parse_number.c.
 */
#ifndef RS_CORE_PARSE_INTERNAL_H
#define RS_CORE_PARSE_INTERNAL_H

#include <stddef.h>

#include "lexer.h"
#include "scene.h"

/* How the numbers after a statement or attribute name are read. */
typedef enum arg_type {
    ARG_REAL,   /* one number */
    ARG_VEC3,   /* three numbers X Y Z */
    ARG_COLOR,  /* three numbers R G B, each in [0, 1] */
    ARG_SCREEN  /* two whole numbers Tx Ty */
} arg_type;

/* The statements that may appear at most once (their table is in parse.c). */
enum { ST_OBSERVER, ST_TARGET, ST_ANGLE, ST_SCREEN, ST_UP, ST_BACKGROUND, ST_AMBIENT, ST_COUNT };

/* What the statements of one text share while it is read. */
typedef struct parser {
    rs_scene *s;
    rs_lexer lx;
    const char *file;
    rs_error *e;
    int first[ST_COUNT]; /* line of each one-off statement, 0 until seen */
    int ambient_col;     /* column of the ambient statement's word */
    int effects_line;    /* line of the effects statement, 0 until seen */
    size_t cap_objects, cap_lights;
} parser;

/* A material attribute with the effect it needs, the range it must lie in,
 * and why, for messages. */
typedef struct material_attr {
    const char *name;
    unsigned effect;   /* RS_FX_* bits, any of which uses it */
    const char *needs; /* the effect words, for the warning */
    real lo, hi;       /* allowed range, inclusive unless lo_open */
    int lo_open;
} material_attr;

/* The material attributes, in rs_material's order (parse_object.c). */
extern const material_attr rs_parse_materials[RS_MAT_COUNT];

/* ---- messages (parse.c) -------------------------------------------------------------- */

/* Fills the error with the file and position and returns RS_ERR_PARSE. */
rs_status rs_parse_fail(parser *p, int line, int col, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* "'abc'" for a word, "the end of the line" for none: what was found. */
void rs_parse_found(const rs_word *w, char *buf, size_t n);

/* The closest of names[0..n) to w, or NULL if none is close enough to be a typo of it. */
const char *rs_parse_suggest(const rs_word *w, const char *const *names, int n);

/* The scene's word for w if w is one written in Portuguese ("cor": "color"), else NULL. */
const char *rs_parse_english(const rs_word *w);

/* Writes names[0..n) as "a, b, c" for a message. */
void rs_parse_list_names(const char *const *names, int n, char *buf, size_t size);

/* ---- the numbers (parse_number.c) ---------------------------------------------------- */

/* Reads the numbers of one argument of type t, which follows the word
 * `after`, into dest. */
rs_status rs_parse_arg(parser *p, const rs_word *after, arg_type t, void *dest);

/* ---- the statements with named attributes (parse_object.c) --------------------------- */

/* The rest of a light statement, or of an object statement of kind k. */
rs_status rs_parse_light(parser *p, const rs_word *stmt);
rs_status rs_parse_object(parser *p, const rs_word *stmt, int k);

#endif
