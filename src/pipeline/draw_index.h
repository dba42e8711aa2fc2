/*
** draw_index.h: a small draw call reduced to its distinct vertices and an
** index, remembered from one draw call to the next (draw_index.c).
*/
#ifndef FF_PIPELINE_DRAW_INDEX_H
#define FF_PIPELINE_DRAW_INDEX_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

/* The vertex cache's slots (vertex_cache.c): a power of two. An indexed
** draw call gives each of its distinct vertices a slot of its own, so it
** may have this many; the hashed path keys vertices into the first
** FF_VERTEX_HASH_SLOTS only, which keeps the slots it touches (31 KB) in
** the first-level cache. make test also builds the renderer with 2
** (-DFF_VERTEX_CACHE_SIZE=2), where vertices of one triangle keep meeting
** in a slot and no draw call is indexed, and checks the golden frames
** again. */
#ifndef FF_VERTEX_CACHE_SIZE
#define FF_VERTEX_CACHE_SIZE 1024
#endif
#define FF_VERTEX_HASH_SLOTS (FF_VERTEX_CACHE_SIZE < 256 ? FF_VERTEX_CACHE_SIZE : 256)

/* A distinct vertex's number in an indexed draw call: its cache slot. */
typedef uint16_t ff_vertex_index;

/* A float's bits: what the vertex cache and the draw index key a vertex by
** (so that -0 and +0, or two NaNs, are different vertices). */
static inline uint32_t ff_float_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

#define FF_DRAW_INDEX_MAX_VERTICES 6144
#define FF_DRAW_INDEX_ENTRIES 8

/* One draw call's content, made once and kept for the next draw calls with
** the same content. */
typedef struct ff_indexed_draw {
    /* What it was made from, compared in full on every use. */
    size_t count;                       /* vertices */
    int has_nrm, has_uv;
    float *content;                     /* positions, then normals, then texture coordinates */
    size_t content_cap;
    /* What it was made into: distinct = 0 when there are too many. */
    unsigned distinct;
    float pos[3 * FF_VERTEX_CACHE_SIZE], nrm[3 * FF_VERTEX_CACHE_SIZE];
    float uv[2 * FF_VERTEX_CACHE_SIZE];
    ff_vertex_index *index;             /* each vertex's distinct one */
    size_t index_cap;
    int held;                           /* a waiting draw call refers to it */
    uint64_t used;                      /* when last found, for replacing the oldest */
} ff_indexed_draw;

typedef struct ff_draw_index {
    ff_indexed_draw entry[FF_DRAW_INDEX_ENTRIES];
    uint64_t clock;
} ff_draw_index;

/* The indexed form of the draw call (count vertices; nrm and uv may be NULL),
** made now if its content has not been seen lately; NULL when it is not
** indexed (too many vertices or distinct ones, out of memory, or every entry
** held). With hold, the entry is kept unchanged until ff__draw_index_release. */
const ff_indexed_draw *ff__draw_index_find(ff_draw_index *di, size_t count, const float *pos,
                                          const float *nrm, const float *uv, int hold);
void ff__draw_index_release(ff_draw_index *di);
void ff__draw_index_free(ff_draw_index *di);

#endif
