/*
** vertex_cache.c: the per-vertex stages of a run of triangles, each
** distinct vertex once (vertex_cache.h).
**
** A .3d model is a triangle soup: a vertex that six triangles of a grid
** share comes six times, three of them within a few triangles of each
** other. The vertex stage is a function of the vertex's inputs alone, so a
** small cache of recent vertices, keyed by the bits of position, normal and
** texture coordinate, gives back the very result it computed before, with
** its clipping outcode: not a pixel changes, and a tessellated surface is
** transformed, lit and tested against the view volume about a third as
** often. (llvmpipe has no such reuse for glDrawArrays.)
**
** A vertex is also lit only when a triangle that uses it is drawn: the
** clip position comes first, and colour and texture coordinates are added
** once set-up has found that the triangle is not culled, not outside the
** view and covers a pixel centre. On a finely tessellated model most
** triangles are one of those, and lighting is the vertex stage's dearest
** part. The colour is the same whenever it is computed.
**
** A small draw call already reduced to distinct vertices (draw_index.c)
** needs no hashing: its index gives each vertex's slot.
*/
#include "vertex_cache.h"
#include "clip.h"

#include <stdlib.h>
#include <string.h>

/* Where the next set-up triangle is written (NULL when memory runs out),
** and then, if set-up drew it, queuing it. Written in place, not copied
** (see ff__bins_next). */
static ff_tri *sink_next(ff_tri_sink *sink)
{
    if (sink->bins) return ff__bins_next(sink->bins);
    if (sink->count == sink->cap) {
        const size_t cap = sink->cap ? 2 * sink->cap : 256;
        ff_tri *grown = realloc(sink->tris, cap * sizeof *grown);
        if (!grown) {
            sink->failed = 1;
            return NULL;
        }
        sink->tris = grown;
        sink->cap = cap;
    }
    return &sink->tris[sink->count];
}

static void sink_queue(ff_tri_sink *sink)
{
    if (sink->bins) ff__bins_queue(sink->bins);
    else sink->count++;
}

static void setup_and_emit(const ff_vertex_state *vs, const ff_clipvert *a, const ff_clipvert *b,
                           const ff_clipvert *c, ff_tri_sink *sink)
{
    ff_tri *tri = sink_next(sink);
    if (tri && ff__setup_triangle(&vs->raster, a, b, c, tri)) sink_queue(sink);
}

/* A .3d model is a triangle soup: a vertex that six triangles of a grid
** share comes six times, three of them within a few triangles of each
** other. The vertex stage is a function of the vertex's inputs alone, so a
** small cache of recent vertices, keyed by the bits of position, normal and
** texture coordinate, gives back the very result it computed before, with
** its clipping outcode: not a pixel changes, and a tessellated surface is
** transformed, lit and tested against the view volume about a third as
** often. (llvmpipe has no such reuse for glDrawArrays.)
**
** A vertex is also lit only when a triangle that uses it is drawn: the
** clip position comes first, and colour and texture coordinates are added
** once set-up has found that the triangle is not culled, not outside the
** view and covers a pixel centre. On a finely tessellated model most
** triangles are one of those, and lighting is the vertex stage's dearest
** part. The colour is the same whenever it is computed. */
/* Marks empty the cache slots the draw call can use: an indexed one's
** distinct vertices, or the slots the hashed path keys into. */
static void cache_reset(ff_vertex_cache *cache, const ff_vertex_input *in)
{
    memset(cache->valid, 0, in->index ? in->distinct : FF_VERTEX_HASH_SLOTS);
}

ff_vertex_input ff__vertex_input_indexed(const ff_indexed_draw *d)
{
    return (ff_vertex_input){ d->pos, d->has_nrm ? d->nrm : NULL, d->has_uv ? d->uv : NULL, d->index,
                              d->distinct };
}

static inline size_t input_element(const ff_vertex_input *in, size_t j)
{
    return in->index ? in->index[j] : j;
}

/* The position half of the vertex stage for the vertex at pos: its clip
** position into out, its window position into win if it is inside the view;
** returns its outcode. */
static unsigned vertex_position(const ff_vertex_state *vs, const float *pos, ff_clipvert *out,
                                ff_window_vertex *win)
{
    ff__vertex_position(vs, pos, out->clip);
    const unsigned code = ff__clip_outcode(out->clip);
    if (code == 0) ff__setup_vertex(&vs->raster, out, win);
    return code;
}

/* Fills cache slot s from the vertex at pos: clip position, outcode, window
** position; colour and texture coordinates still to come (shade3). */
static void fill_slot(ff_vertex_cache *cache, const ff_vertex_state *vs, const float *pos, unsigned s)
{
    cache->code[s] = (unsigned char)vertex_position(vs, pos, &cache->out[s], &cache->win[s]);
    cache->valid[s] = 1;
    cache->shaded[s] = 0;
}

/* Makes the cache slot of vertex j hold its clip position, outcode and (if
** inside the view) window position, computing them on a miss; returns the
** slot. The results are used where they lie, not copied out: copies of
** freshly written records cost store-forwarding stalls. */
static unsigned vertex_position_cached(ff_vertex_cache *cache, const ff_vertex_state *vs,
                                       const ff_vertex_input *in, size_t j)
{
    const float *pos = in->pos + 3 * j;
    /* The key's eight words are kept in variables, not built in memory and
    ** read back wider (another such stall). */
    const float *nrm = in->nrm ? in->nrm + 3 * j : NULL, *uv = in->uv ? in->uv + 2 * j : NULL;
    const uint32_t k0 = ff_float_bits(pos[0]), k1 = ff_float_bits(pos[1]);
    const uint32_t k2 = ff_float_bits(pos[2]);
    const uint32_t k3 = nrm ? ff_float_bits(nrm[0]) : 0, k4 = nrm ? ff_float_bits(nrm[1]) : 0;
    const uint32_t k5 = nrm ? ff_float_bits(nrm[2]) : 0;
    const uint32_t k6 = uv ? ff_float_bits(uv[0]) : 0, k7 = uv ? ff_float_bits(uv[1]) : 0;
    /* The normal is compared but not hashed: vertices that differ in it
    ** alone are rare (a hard edge's corner), and hashing it costs on every
    ** vertex of a large draw call (-1.6 % instructions on dense). */
    const uint32_t h = k0 * 0x9E3779B1u ^ k1 * 0x85EBCA77u ^ k2 * 0xC2B2AE3Du ^ k6 ^ k7;
    const unsigned s = (h ^ h >> 15 ^ h >> 23) & (FF_VERTEX_HASH_SLOTS - 1);
    uint32_t *key = cache->key[s];
    if (cache->valid[s] && ((key[0] ^ k0) | (key[1] ^ k1) | (key[2] ^ k2) | (key[3] ^ k3) |
                            (key[4] ^ k4) | (key[5] ^ k5) | (key[6] ^ k6) | (key[7] ^ k7)) == 0)
        return s;
    key[0] = k0, key[1] = k1, key[2] = k2, key[3] = k3;
    key[4] = k4, key[5] = k5, key[6] = k6, key[7] = k7;
    fill_slot(cache, vs, pos, s);
    return s;
}

/* Triangle t's three vertices: where their records are (in the cache, or
** in `own` when two of them share a slot), and their outcodes. */
typedef struct tri_vertices {
    ff_clipvert *cv[3];
    const ff_window_vertex *win[3];     /* when the triangle is wholly inside */
    unsigned code[3], slot[3];
    ff_clipvert own[3];
    ff_window_vertex own_win[3];
} tri_vertices;

/* Vertex k of the triangle is the record in cache slot s. */
static inline void tri_vertex_at(ff_vertex_cache *cache, unsigned s, tri_vertices *tv, int k)
{
    tv->slot[k] = s;
    tv->cv[k] = &cache->out[s];
    tv->win[k] = &cache->win[s];
    tv->code[k] = cache->code[s];
}

/* Indexed: each distinct vertex has its own slot, so vertices that share
** one are equal, and nothing needs making again. */
static inline void positions3_indexed(ff_vertex_cache *cache, const ff_vertex_state *vs,
                                      const ff_vertex_input *in, size_t t, tri_vertices *tv)
{
    for (int k = 0; k < 3; k++) {
        const unsigned s = in->index[3 * t + (size_t)k];
        if (!cache->valid[s]) fill_slot(cache, vs, in->pos + 3 * (size_t)s, s);
        tri_vertex_at(cache, s, tv, k);
    }
}

static void positions3_hashed(ff_vertex_cache *cache, const ff_vertex_state *vs,
                              const ff_vertex_input *in, size_t t, tri_vertices *tv)
{
    for (int k = 0; k < 3; k++)
        tri_vertex_at(cache, vertex_position_cached(cache, vs, in, 3 * t + (size_t)k), tv, k);
    /* A vertex whose slot a later one of this triangle took is made again
    ** in the triangle's own storage (the same values: the stage is a pure
    ** function of its inputs). Rare: two of three vertices in one slot. */
    for (int k = 0; k < 2; k++)
        if (tv->slot[k] == tv->slot[k + 1] || (k == 0 && tv->slot[0] == tv->slot[2])) {
            tv->code[k] = vertex_position(vs, in->pos + 3 * (3 * t + (size_t)k), &tv->own[k],
                                          &tv->own_win[k]);
            tv->cv[k] = &tv->own[k];
            tv->win[k] = &tv->own_win[k];
        }
}

static inline void positions3(ff_vertex_cache *cache, const ff_vertex_state *vs, const ff_vertex_input *in,
                              size_t t, tri_vertices *tv)
{
    if (in->index) positions3_indexed(cache, vs, in, t, tv);
    else positions3_hashed(cache, vs, in, t, tv);
}

/* Colour and texture coordinates for the three vertices, computed unless
** the cache has them. */
static void shade3(ff_vertex_cache *cache, const ff_vertex_state *vs, const ff_vertex_input *in,
                   size_t t, tri_vertices *tv)
{
    for (int k = 0; k < 3; k++) {
        const unsigned s = tv->slot[k];
        const int cached = tv->cv[k] == &cache->out[s];     /* not the triangle's own copy */
        if (cached && cache->shaded[s]) continue;
        const size_t j = input_element(in, 3 * t + (size_t)k);
        ff__vertex_shade(vs, in->pos + 3 * j, in->nrm ? in->nrm + 3 * j : NULL,
                        in->uv ? in->uv + 2 * j : NULL, tv->cv[k]);
        if (cached) cache->shaded[s] = 1;
    }
}

/* Triangles [first, last) of a draw call through the vertex stage, clipping
** and set-up (polygons filled). */
void ff__vertex_cache_run(ff_vertex_cache *cache, const ff_vertex_state *vs, size_t first,
                         size_t last, ff_vertex_input in, ff_tri_sink *sink)
{
        cache_reset(cache, &in);
    for (size_t t = first; t < last; t++) {
        tri_vertices tv;
        positions3(cache, vs, &in, t, &tv);
        const unsigned *code = tv.code;
        const unsigned outside_any = code[0] | code[1] | code[2];
        /* What ff__clip_triangle_coded decides from the outcodes alone. */
        if ((outside_any & FF_CLIP_NAN) || (code[0] & code[1] & code[2])) continue;
        if (!outside_any) {
            /* Wholly inside: set-up's first half decides before lighting. */
            ff_tri *tri = sink_next(sink);
            ff_setup_geometry g;
            if (!tri || !ff__setup_coverage(&vs->raster, tv.win[0], tv.win[1], tv.win[2], tri, &g))
                continue;
            shade3(cache, vs, &in, t, &tv);
            ff__setup_attributes(&g, tv.cv[0], tv.cv[1], tv.cv[2], tri);
            sink_queue(sink);
            continue;
        }
        shade3(cache, vs, &in, t, &tv);
        const ff_clipvert *v[3] = { tv.cv[0], tv.cv[1], tv.cv[2] };
        ff_clipvert poly[FF_CLIP_MAX_VERTS];
        const int n = ff__clip_triangle_coded(v, code, poly);
        /* The clipped polygon as the fan (p[k-1], p[k], p[0]), Mesa's order with
        ** the last-vertex provoking convention (doc/pipeline.md §3 "Output"). */
        for (int k = 2; k < n; k++) setup_and_emit(vs, &poly[k - 1], &poly[k], &poly[0], sink);
    }
}

void ff__vertex_cache_begin(ff_vertex_cache *cache, const ff_vertex_input *in)
{
    cache_reset(cache, in);
}

void ff__vertex_cache_triangle(ff_vertex_cache *cache, const ff_vertex_state *vs,
                              const ff_vertex_input *in, size_t t, ff_clipvert out[3])
{
    tri_vertices tv;
    positions3(cache, vs, in, t, &tv);
    shade3(cache, vs, in, t, &tv);
    for (int k = 0; k < 3; k++) out[k] = *tv.cv[k];
}

/* ---- one cache for each thread ---------------------------------------------- */

int ff__vertex_caches_init(ff_vertex_caches *c, int count)
{
    c->cache = malloc((size_t)count * sizeof *c->cache);
    c->taken = malloc((size_t)count * sizeof *c->taken);
    c->count = c->cache && c->taken ? count : 0;
    if (!c->count) {
        ff__vertex_caches_free(c);
        return -1;
    }
    for (int i = 0; i < count; i++) atomic_init(&c->taken[i], 0);
    return 0;
}

void ff__vertex_caches_free(ff_vertex_caches *c)
{
    free(c->cache);
    free(c->taken);
    c->cache = NULL;
    c->taken = NULL;
    c->count = 0;
}

/* No more threads run chunks at once than there are caches, so a free one
** is always found; which one a run gets changes no result. */
ff_vertex_cache *ff__vertex_caches_take(ff_vertex_caches *c)
{
    for (;;)
        for (int i = 0; i < c->count; i++)
            if (!atomic_load_explicit(&c->taken[i], memory_order_relaxed) &&
                !atomic_exchange_explicit(&c->taken[i], 1, memory_order_acquire))
                return &c->cache[i];
}

void ff__vertex_caches_give(ff_vertex_caches *c, ff_vertex_cache *cache)
{
    atomic_store_explicit(&c->taken[cache - c->cache], 0, memory_order_release);
}
