/*
** stages.h: the records that pass from one stage of the pipeline to the
** next (not a public header). Each stage has a small header of its own;
** this one holds only what two or more of them hand each other.
**
** The flow, one way only:
**
**   draw.c         ff_draw_triangles: a draw call, its state snapshotted (state.c)
**     batch.c        small draw calls gathered; chunks of triangles on the threads
**     draw_index.c   a small draw call as distinct vertices and an index
**     vertex_cache.c the per-vertex stages of one chunk, each vertex once:
**       vertex.c, light.c   object space -> ff_clipvert (clip space, colour, s t)
**       clip.c              ff_clipvert[3] -> a polygon of at most 9
**       setup.c             window space, snapped -> ff_tri (self-contained)
**   bin.c          ff_tri -> the 64x64 tiles it touches; at a flush, each tile
**                  on one thread (workers.c), in the background:
**     depth_bound.c  a triangle wholly behind what the tile holds is skipped
**     raster.c       ff_tri x tile -> 8x8 blocks of 2x2 quads (coverage masks)
**     fragment.c     quads -> depth test, texels (texture.c), pixels
**                    (fragment_avx2.c, texture_avx2.c: the AVX2 twins, doc/simd.md)
**   readback.c     pixels -> RGB bytes
**
** The rule: a file calls only files below it in this list (line.c, for
** wireframe, draws into the framebuffer directly, below the draw path), and
** no two files call each other. state.c holds the context's GL state and
** is read only at a draw call, through one snapshot (ff_vertex_state), so
** a draw call can be processed later, on any thread, with nothing that
** refers back to the context. tests/structure.sh (make test) reads the
** objects' symbols and the includes and fails on any circle.
*/
#ifndef FF_PIPELINE_STAGES_H
#define FF_PIPELINE_STAGES_H

#include <stdint.h>
#include "ff.h"
#include "exactmath.h"

/* ---- numbers every stage agrees on ------------------------------------------ */

/* Depth is stored in 24 bits: window depth z in [0,1] as round(z (2^24 - 1))
** (doc/pipeline.md §5). FF_DEPTH_FAR is the value of z = 1, the
** cleared depth. */
#define FF_DEPTH_BITS 24
#define FF_DEPTH_FAR 0xFFFFFFu
#define FF_DEPTH_SCALE 16777215.0f      /* 2^24 - 1, as a float */

/* The framebuffer is drawn in screen tiles of FF_TILE x FF_TILE pixels,
** each by one thread (bin.c), and a tile is cleared lazily in cells of
** FF_CELL x FF_CELL pixels, one bit each of a uint64_t (bin.c, fragment.c,
** readback.c). */
#define FF_TILE 64
#define FF_CELL 8
#define FF_CELLS_X (FF_TILE / FF_CELL)
_Static_assert(FF_CELLS_X * FF_CELLS_X == 64, "a tile's cells are the bits of a uint64_t");

/* The colour and depth buffers the stages draw into: RGBA8 (R in the low
** byte) and 24-bit depth, rows top to bottom. */
typedef struct ff_framebuffer {
    int width, height;
    uint32_t *color, *depth;
} ff_framebuffer;

/* 255 c rounded half to even, after clamping to [0,1] (NaN gives 0):
** doc/pipeline.md §7. */
static inline uint32_t ff_unorm8(float c)
{
    c = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
    return (uint32_t)ff_rint_small(c * 255.0f);
}

/* ---- vertex stage -> clipping -> set-up ---------------------------------------- */

/* A vertex after transformation and lighting: what clipping interpolates. */
typedef struct ff_clipvert {
    float clip[4];              /* clip-space position */
    float color[4];             /* RGBA in [0,1] */
    float tex[2];               /* s, t */
} ff_clipvert;

/* A texture as one draw call samples it: the image and the sampler state
** it had when the draw call was made (GL's texture parameters), so a
** later ff_tex_wrap or ff_tex_filter changes nothing already drawn. */
struct ff_texture;
typedef struct ff_sampler {
    const struct ff_texture *image;     /* NULL: untextured */
    ff_wrap wrap_s, wrap_t;
    ff_filter min_filter, mag_filter;
} ff_sampler;

/* What set-up takes from the context, captured with the draw call. */
typedef struct ff_raster_state {
    int width, height;
    int cull_face, depth_test;
    ff_sampler sampler;
    ff_tex_env tex_env;
} ff_raster_state;

/* ---- set-up -> bins -> rasteriser -> fragments --------------------------------- */

/* An attribute plane: value(fx, fy) = v0 + dx * fx + dy * fy at the centre of
** framebuffer pixel (fx, fy) (rows from the top), as llvmpipe's planes. */
typedef struct ff_plane {
    float v0, dx, dy;
} ff_plane;

enum { FF_ATTR_Q, FF_ATTR_R, FF_ATTR_G, FF_ATTR_B, FF_ATTR_A, FF_ATTR_S, FF_ATTR_T,
       FF_ATTR_COUNT };

/* A set-up triangle: a self-contained record that a rasteriser for any
** rectangle of the framebuffer (a tile) can consume on its own. Coordinates
** are in framebuffer pixels with rows counted from the top (fy), the layout
** of the colour and depth buffers; the flip from GL's bottom-up rows is done
** once, here in set-up. */
typedef struct ff_tri {
    int x0, y0, x1, y1;         /* pixel bounding box, [x0, x1) x [y0, y1) */
    /* Edge k: E_k(fx, fy) = ex[k] * fx + ey[k] * fy + e0[k]; a pixel is
    ** covered iff E_k >= 0 for all three (the fill rule's ties are folded
    ** into e0). Exact in int64. */
    int64_t ex[3], ey[3], e0[3];
    /* Perspective-correct attributes: planes of q = 1/w and of a * q. */
    ff_plane attr[FF_ATTR_COUNT];
    ff_plane z;                 /* screen-linear window depth */
    ff_sampler sampler;         /* sampler.image NULL: untextured */
    ff_tex_env tex_env;
    int depth_test;
} ff_tri;

/* The framebuffer rectangle a rasteriser may touch, [x0,x1) x [y0,y1) in
** framebuffer pixels (rows from the top). x0 and y0 are even. */
typedef struct ff_rect {
    int x0, y0, x1, y1;
} ff_rect;

#endif
