/*
 * image.c — core: the physical screen's pixel buffer.
 */
#include "image.h"

#include <stdlib.h>

rs_status rs_image_init(rs_image *im, int w, int h, rs_error *e)
{
    im->w = w;
    im->h = h;
    im->px = calloc((size_t)w * (size_t)h, sizeof *im->px);
    if (!im->px)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for a %d×%d image", w, h);
    return RS_OK;
}

void rs_image_free(rs_image *im)
{
    free(im->px);
    im->px = NULL;
    im->w = im->h = 0;
}

static uint32_t channel(real v)
{
    if (!(v > 0)) /* also catches NaN */
        return 0;
    if (v >= 1)
        return 255;
    return (uint32_t)(v * 255 + (real)0.5);
}

uint32_t rs_color_pack(rs_color c)
{
    return channel(c.r) << 16 | channel(c.g) << 8 | channel(c.b);
}
