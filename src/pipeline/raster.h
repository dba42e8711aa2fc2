/*
** raster.h: rasterisation: which pixels of a tile a set-up triangle
** covers, handed on in 8x8 blocks of 2x2 quads (raster.c; doc/pipeline.md §4).
*/
#ifndef FF_PIPELINE_RASTER_H
#define FF_PIPELINE_RASTER_H

#include "stages.h"

/* Coverage is handed on a block of 8x8 pixels at a time: (bx, by) is the
** block's top-left pixel (both even), and bit 4 q + k of `covered` is pixel
** k of quad q, with q = 4 * row + column of the 2x2 quad in the block and k
** in the order top-left, top-right, bottom-left, bottom-right. Called only
** for blocks with at least one covered pixel. One call per block lets the
** fragment stage work out what is the same for all its quads once. */
typedef void (*ff_block_fn)(void *user, const ff_tri *tri, int bx, int by, uint64_t covered);

#define FF_QUAD_MASK(covered, q) ((unsigned)((covered) >> (4 * (q))) & 0xFu)

/* One row of four quads in that layout (16 bits) from its two rows of eight
** pixels, upper and lower (bit i: column i): pixels 2c and 2c + 1 of the
** upper row are quad c's top-left and top-right, of the lower its bottom. */
static inline unsigned ff_quad_row(unsigned upper, unsigned lower)
{
    if (((upper | lower) & 0xFFu) == 0) return 0;              /* the usual cases first */
    if ((upper & lower & 0xFFu) == 0xFFu) return 0xFFFFu;
    unsigned row = 0;
    for (int c = 0; c < 4; c++)
        row |= ((upper >> (2 * c) & 3u) | (lower >> (2 * c) & 3u) << 2) << (4 * c);
    return row;
}

void ff__raster_triangle(const ff_tri *tri, const ff_rect *rect, ff_block_fn fn, void *user);

#endif
