/*
 * quantity.h — core, precision-neutral: a traced value as a lesson reads
 * and expects it (VV, DXTF, V.x, s, object[1].Δ, light[0].N·L, color...),
 * computed by the core in its own precision (door->quantity, door.h) and
 * handed back as doubles or text.
 */
#ifndef RS_QUANTITY_H
#define RS_QUANTITY_H

typedef struct rs_quantity {
    int dim;          /* 1 a number, 3 a vector, 0 a string (text) */
    double v[3];
    char text[64];
} rs_quantity;

/* The message msgid in language lang (base/i18n.h's rs_tr_in): the core
 * writes why a value is missing in the host's language through it. */
typedef const char *(*rs_tr_in_fn)(int lang, const char *msgid);

#endif
