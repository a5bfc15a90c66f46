/*
 * image.h — core: the physical screen, Tx × Ty pixels, row 0 at the top.
 *
 * Pixels are packed 0x00RRGGBB in native byte order, which is cairo's
 * CAIRO_FORMAT_RGB24 layout, so draw/ can wrap the buffer without converting
 * it.
 */
#ifndef RS_IMAGE_H
#define RS_IMAGE_H

#include <stdint.h>

#include "error.h"
#include "object.h"

typedef struct rs_image {
    int w, h;
    uint32_t *px; /* w*h pixels, row-major from the top row */
} rs_image;

rs_status rs_image_init(rs_image *im, int w, int h, rs_error *e); /* all black */
void rs_image_free(rs_image *im);
uint32_t rs_color_pack(rs_color c); /* clamps each channel to [0,1], rounds to 8 bits */

#endif
