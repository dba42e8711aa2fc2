/*
** vertex_cache.h: the per-vertex stages of a run of triangles (vertex,
** clipping, set-up), each distinct vertex transformed and lit once, the
** set-up triangles handed to a sink (vertex_cache.c).
*/
#ifndef FF_PIPELINE_VERTEX_CACHE_H
#define FF_PIPELINE_VERTEX_CACHE_H

#include <stdatomic.h>
#include <stddef.h>
#include "bin.h"
#include "draw_index.h"
#include "setup.h"
#include "stages.h"
#include "vertex.h"

/* Where set-up triangles go: straight into the bins, or into a chunk's own
** buffer when the vertex stage runs on several threads (batch.c). */
typedef struct ff_tri_sink {
    /* Each chunk's sink is written by the thread doing the chunk, for every
    ** triangle: on a cache line of its own, or the threads would keep
    ** taking the line from each other (false sharing). */
    _Alignas(64) ff_bins *bins;         /* non-NULL: queue into these bins */
    ff_tri *tris;               /* else: append here */
    size_t count, cap;
    int failed;                 /* out of memory in a chunk buffer */
} ff_tri_sink;

/* The inputs of one draw call: vertex j is element j of the arrays, or,
** for an indexed draw call, element index[j] of its distinct vertices. */
typedef struct ff_vertex_input {
    const float *pos, *nrm, *uv;
    const ff_vertex_index *index;
    unsigned distinct;          /* indexed: how many distinct vertices (slots) */
} ff_vertex_input;

/* An indexed draw call's inputs: its distinct vertices. */
ff_vertex_input ff__vertex_input_indexed(const ff_indexed_draw *d);

/* Recent vertices' results, keyed by their inputs' bits (about 115 KB):
** vertex_cache.c says why. */
typedef struct ff_vertex_cache {
    uint32_t key[FF_VERTEX_CACHE_SIZE][8];
    ff_clipvert out[FF_VERTEX_CACHE_SIZE];
    ff_window_vertex win[FF_VERTEX_CACHE_SIZE]; /* set if code is 0 (inside the view) */
    unsigned char code[FF_VERTEX_CACHE_SIZE];   /* ff__clip_outcode of out */
    unsigned char valid[FF_VERTEX_CACHE_SIZE];  /* out->clip and code are set */
    unsigned char shaded[FF_VERTEX_CACHE_SIZE]; /* so are out->color and out->tex */
} ff_vertex_cache;

/* Triangles [first, last) of a draw call through the vertex stage, clipping
** and set-up (polygons filled), into sink. The cache is emptied first, so
** which cache a run is given changes nothing. */
void ff__vertex_cache_run(ff_vertex_cache *cache, const ff_vertex_state *vs, size_t first,
                         size_t last, ff_vertex_input in, ff_tri_sink *sink);

/* For drawing edges (polygon mode line): the transformed and lit vertices
** of triangle t, through the cache (emptied by ff__vertex_cache_begin). */
void ff__vertex_cache_begin(ff_vertex_cache *cache, const ff_vertex_input *in);
void ff__vertex_cache_triangle(ff_vertex_cache *cache, const ff_vertex_state *vs,
                              const ff_vertex_input *in, size_t t, ff_clipvert out[3]);

/* Caches for the threads of a pool: one for each thread that may run a
** chunk at once (the pool's and the caller), on the heap, not the stack
** (a pool thread's stack may be as small as 128 KB). A run takes any free
** one and gives it back. */
typedef struct ff_vertex_caches {
    ff_vertex_cache *cache;
    atomic_int *taken;
    int count;
} ff_vertex_caches;

int ff__vertex_caches_init(ff_vertex_caches *c, int count);
void ff__vertex_caches_free(ff_vertex_caches *c);
ff_vertex_cache *ff__vertex_caches_take(ff_vertex_caches *c);
void ff__vertex_caches_give(ff_vertex_caches *c, ff_vertex_cache *cache);

#endif
