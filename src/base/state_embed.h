/*
 * state_embed.h — base: a state carried inside an exported figure, and
 * found there again (docs/share.md).
 *
 * A PNG carries it in a tEXt chunk with keyword "raystep-state", put just
 * after the IHDR chunk; an SVG in a <metadata id="raystep-state"> element,
 * the root's first child; a PDF in its document information's /Keywords
 * (cairo 1.16 writes no key of its own), which then begin "raystep=". In each the state is its line form (base/state.h), which
 * is plain ASCII with no '<', '&', '(', ')' or '\', so that no format
 * needs to escape it.
 */
#ifndef RS_BASE_STATE_EMBED_H
#define RS_BASE_STATE_EMBED_H

#include <stddef.h>
#include <stdint.h>

#define RS_STATE_PNG_KEY "raystep-state"
#define RS_STATE_SVG_ID "raystep-state"

/* The CRC-32 of PNG (ISO 3309, polynomial 0xEDB88320) of n bytes. */
uint32_t rs_state_crc32(const unsigned char *p, size_t n);

/* A copy of the PNG png (n bytes) with a tEXt chunk holding state put after
 * its IHDR, in a malloc'd buffer of *out_n bytes; NULL if png is not a PNG
 * that begins with IHDR, or memory is short. */
unsigned char *rs_state_png_insert(const unsigned char *png, size_t n, const char *state, size_t *out_n);

/* A copy of the SVG svg (n bytes) with the metadata element holding state
 * put just after the root <svg ...> tag, malloc'd, *out_n bytes; NULL if
 * there is no root tag, or memory is short. */
unsigned char *rs_state_svg_insert(const unsigned char *svg, size_t n, const char *state, size_t *out_n);

/* The state a PNG, SVG or PDF (data, n bytes) carries, told apart by its
 * first bytes: copied into out (NUL-terminated, at most outn − 1 bytes).
 * Returns its length, 0 if the file carries none (or is none of the
 * three), −1 if it does not fit. A PNG's chunks are walked by their
 * lengths and nothing past the end of data is read. */
long rs_state_find(const unsigned char *data, size_t n, char *out, size_t outn);

#endif
