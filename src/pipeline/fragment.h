/*
** fragment.h: the fragment stage: the covered pixels of a block shaded
** (colour, texels), depth-tested and written (fragment.c; doc/pipeline.md §5, §6, §7).
*/
#ifndef FF_PIPELINE_FRAGMENT_H
#define FF_PIPELINE_FRAGMENT_H

#include "raster.h"
#include "stages.h"

/* Where, and how, one thread draws one tile. */
typedef struct ff_fragment_target {
    int width, height;
    uint32_t *color, *depth;
    /* The tile drawn: its stale cells (bin.c; 0 when none can be), a copy
    ** kept here while the tile is drawn and stored back after (the masks
    ** of neighbouring tiles, drawn by other threads, share a cache line),
    ** and its top-left pixel. */
    uint64_t stale;
    int tile_x0, tile_y0;
    uint32_t clear_rgba;
    /* Whole 8x8 blocks depth-tested at once with some pixel written:
    ** counted for the tile's depth bound (depth_bound.c). */
    uint32_t blocks_written;
} ff_fragment_target;

/* The ff_block_fn (raster.h) that shades and writes pixels into an
** ff_fragment_target, a quad at a time: the portable and SSE2 kernel. */
void ff__fragment_block(void *target, const ff_tri *tri, int bx, int by, uint64_t covered);

/* The kernel to draw with, chosen once when the context is made: with
** wide (the processor has AVX2, and FF_SIMD=sse2 is not set), the one that
** shades the quads of a textured block two at a time (texture.h,
** ff__texture_sample_quads2); else ff__fragment_block. Both give the same
** bytes (doc/simd.md lists each twin and the test that proves it). */
ff_block_fn ff__fragment_kernel(int wide);

/* Clears those of `cells` (bits as in the target's stale) of t's tile that
** are stale, to the clear colour and FF_DEPTH_FAR, and marks them clean:
** by the thread drawing the tile, just before it draws there. */
void ff__fragment_clear_cells(ff_fragment_target *t, uint64_t cells);

#endif
