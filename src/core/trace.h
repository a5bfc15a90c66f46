/*
 * trace.h — core: derivation records, the numbers behind one ray's hit.
 *
 * Intersection routines take an rs_trace_object pointer that may be NULL:
 * with one, they record their equation, its coefficients, the discriminant or
 * root-finding steps, every root and the choice; without one they record
 * nothing, so the full-speed render pays nothing for the debugger. Records
 * hold numbers, never formatted text: the `substituted` equation is a
 * template whose {name} fields name terms, so each front end (JSON, the
 * equations panel, a slide) rounds and typesets them its own way.
 */
#ifndef RS_TRACE_H
#define RS_TRACE_H

#include <stddef.h>

#include "step.h"

#include "vec3.h"


/* One named number (dim 1) or vector (dim 3) of a derivation. */
typedef struct rs_term {
    const char *name; /* lecture notation, UTF-8: "a", "Δ", "s1", "P", "C" */
    int dim;          /* 1 for a scalar (v[0]), 3 for a vector */
    real v[3];
} rs_term;

/* What the line P + s·V did with one object. */
typedef struct rs_trace_object {
    int object;              /* index of the object in the scene */
    const char *kind;        /* statement name: "sphere", "plane", ... */
    const char *method;      /* how it was solved: "stable quadratic", "naive quadratic", ... */
    const char *equation;    /* the implicit equation, e.g. "|P + s·V − C|² = r²" */
    const char *substituted; /* template with {term} fields: "{a}·s² + {b}·s + {c} = 0" */
    const rs_derive_line *derive; /* how each coefficient is formed, or NULL (step.h) */
    int nterms;
    rs_term terms[RS_TRACE_TERMS]; /* inputs, coefficients, discriminant, steps, in order */
    int nroots;
    real roots[RS_TRACE_ROOTS]; /* every real root, ascending */
    int chosen;                 /* index into roots of the root taken, -1 if none */
    const char *why;            /* why that root, or why none ("Δ < 0: the line misses") */
    int hit;                    /* 1 if the object is hit in front of the observer */
    real s;                     /* parameter of the hit */
    vec3 point;                 /* P + s·V */
    vec3 normal;                /* unit outward normal at the hit */
    int negative_root;          /* 1 if some root has s < 0: part of the object is behind */
    int nan;                    /* 1 if a NaN appeared in the computation */
} rs_trace_object;

/* Starts a record for object `index`: no terms, no roots, no hit, chosen = -1;
 * what lies past nterms and nroots is not cleared, and no reader looks there. */
void rs_trace_begin(rs_trace_object *t, int index, const char *kind, const char *method,
                    const char *equation, const char *substituted);
void rs_trace_scalar(rs_trace_object *t, const char *name, real v); /* appends a term */
void rs_trace_vector(rs_trace_object *t, const char *name, vec3 v);   /* appends a term */
void rs_trace_root(rs_trace_object *t, real s);                       /* inserts in order */
const rs_term *rs_trace_find(const rs_trace_object *t, const char *name); /* NULL if absent */

/* Expands tmpl (usually t->substituted), writing each {name} field as the
 * term's value with `digits` significant digits ("(x, y, z)" for vectors),
 * {name.x} as one component; a negative number after "·", "−" or "√", or
 * before a power, is put in parentheses, as on the board: "4·1·(-24)".
 * Writes at most n bytes, always NUL-terminated. Returns the number of
 * fields that name no term (written "?"). */
int rs_trace_expand(const rs_trace_object *t, const char *tmpl, int digits, char *buf, size_t n);


#endif
