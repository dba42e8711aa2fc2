/*
** draw_index.c: a small draw call's vertices as distinct vertices and an
** index, remembered from one draw call to the next.
**
** A scene often draws the same small model many times, under a different
** modelview each time: ten thousand spheres from one array, a moon's sphere
** for every moon. The arrays are a triangle soup, so each distinct vertex
** comes several times, and the vertex cache (vertex_cache.c) finds it again by
** hashing and comparing its eight words, for every vertex of every draw.
** Here that work is done once per content: the draw call's vertices are
** reduced to the distinct ones (equal in every bit of position, normal and
** texture coordinate) and an index, and the next draw call with the same
** content, compared byte for byte, reuses them. The vertex stage is a
** function of a vertex's inputs alone, so the pixels are those of the
** hashed path: `make check-vertex-cache`, whose tiny cache leaves every draw
** call unindexed, renders the golden frames the same.
**
** Only draw calls of at most FF_DRAW_INDEX_MAX_VERTICES vertices, with at
** most FF_VERTEX_CACHE_SIZE distinct ones, are indexed: a distinct vertex's
** number is its slot in the vertex cache.
*/
#include "draw_index.h"

#include <stdlib.h>
#include <string.h>

/* A distinct vertex's number is an element of the index and a cache slot. */
_Static_assert(FF_VERTEX_CACHE_SIZE <= 65536, "the index holds slot numbers in 16 bits");

/* How many floats the content of a draw call of `count` vertices has. */
static size_t content_floats(size_t count, int has_nrm, int has_uv)
{
    return count * (3 + (has_nrm ? 3u : 0u) + (has_uv ? 2u : 0u));
}

static int same_content(const ff_indexed_draw *e, size_t count, const float *pos, const float *nrm,
                        const float *uv)
{
    if (e->count != count || e->has_nrm != (nrm != NULL) || e->has_uv != (uv != NULL)) return 0;
    const float *c = e->content;
    if (memcmp(c, pos, count * 3 * sizeof *pos) != 0) return 0;
    c += count * 3;
    if (nrm) {
        if (memcmp(c, nrm, count * 3 * sizeof *nrm) != 0) return 0;
        c += count * 3;
    }
    return !uv || memcmp(c, uv, count * 2 * sizeof *uv) == 0;
}

/* Vertex j's slot in build's table: a hash of its eight words (absent
** arrays give zeros), as the cache keys it. */
static unsigned vertex_hash(const float *pos, const float *nrm, const float *uv, size_t j)
{
    uint32_t w[8] = { 0 };
    for (int k = 0; k < 3; k++) w[k] = ff_float_bits(pos[3 * j + (size_t)k]);
    for (int k = 0; nrm && k < 3; k++) w[3 + k] = ff_float_bits(nrm[3 * j + (size_t)k]);
    for (int k = 0; uv && k < 2; k++) w[6 + k] = ff_float_bits(uv[2 * j + (size_t)k]);
    uint32_t h = 0;
    for (int k = 0; k < 8; k++) h = (h ^ w[k]) * 0x9E3779B1u;
    return h ^ h >> 16;
}

/* Whether vertex j equals distinct vertex d of e in every bit. */
static int same_vertex(const ff_indexed_draw *e, unsigned d, const float *pos, const float *nrm,
                       const float *uv, size_t j)
{
    return !memcmp(e->pos + 3 * d, pos + 3 * j, 3 * sizeof *pos) &&
           (!nrm || !memcmp(e->nrm + 3 * d, nrm + 3 * j, 3 * sizeof *nrm)) &&
           (!uv || !memcmp(e->uv + 2 * d, uv + 2 * j, 2 * sizeof *uv));
}

/* Fills e's distinct vertices and index from the arrays; distinct = 0 when
** there are more than FF_VERTEX_CACHE_SIZE of them. */
static void build(ff_indexed_draw *e, const float *pos, const float *nrm, const float *uv)
{
    /* Open addressing in a table twice the largest number of distinct
    ** vertices; an entry is a distinct vertex's number plus one. */
    enum { TABLE = 2 * FF_VERTEX_CACHE_SIZE < 16 ? 16 : 2 * FF_VERTEX_CACHE_SIZE };
    uint32_t table[TABLE] = { 0 };
    unsigned distinct = 0;
    for (size_t j = 0; j < e->count; j++) {
        unsigned at = vertex_hash(pos, nrm, uv, j) & (TABLE - 1);
        while (table[at] && !same_vertex(e, table[at] - 1u, pos, nrm, uv, j))
            at = (at + 1) & (TABLE - 1);
        if (!table[at]) {                   /* a new distinct vertex */
            if (distinct == FF_VERTEX_CACHE_SIZE) {
                e->distinct = 0;            /* too many: not indexed */
                return;
            }
            memcpy(e->pos + 3 * distinct, pos + 3 * j, 3 * sizeof *pos);
            if (nrm) memcpy(e->nrm + 3 * distinct, nrm + 3 * j, 3 * sizeof *nrm);
            if (uv) memcpy(e->uv + 2 * distinct, uv + 2 * j, 2 * sizeof *uv);
            table[at] = ++distinct;
        }
        e->index[j] = (ff_vertex_index)(table[at] - 1);
    }
    e->distinct = distinct;
}

const ff_indexed_draw *ff__draw_index_find(ff_draw_index *di, size_t count, const float *pos,
                                          const float *nrm, const float *uv, int hold)
{
    if (count == 0 || count > FF_DRAW_INDEX_MAX_VERTICES || !pos) return NULL;
    di->clock++;
    ff_indexed_draw *victim = NULL;
    for (int i = 0; i < FF_DRAW_INDEX_ENTRIES; i++) {
        ff_indexed_draw *e = &di->entry[i];
        if (e->content && same_content(e, count, pos, nrm, uv)) {
            e->used = di->clock;
            if (!e->distinct) return NULL;  /* known to have too many distinct vertices */
            e->held |= hold;
            return e;
        }
        if (!e->held && (!victim || e->used < victim->used)) victim = e;
    }
    /* Not seen (lately): made into the least recently used entry that no
    ** waiting draw call refers to. */
    if (!victim) return NULL;
    /* Room for the content and the index, each grown on its own: a draw
    ** call with more vertices may have fewer floats (fewer arrays). */
    const size_t n = content_floats(count, nrm != NULL, uv != NULL);
    if (n > victim->content_cap) {
        float *grown = realloc(victim->content, n * sizeof *grown);
        if (!grown) return NULL;            /* (the entry is still consistent) */
        victim->content = grown;
        victim->content_cap = n;
    }
    if (count > victim->index_cap) {
        ff_vertex_index *grown = realloc(victim->index, count * sizeof *grown);
        if (!grown) return NULL;
        victim->index = grown;
        victim->index_cap = count;
    }
    victim->count = count;
    victim->has_nrm = nrm != NULL;
    victim->has_uv = uv != NULL;
    float *c = victim->content;
    memcpy(c, pos, count * 3 * sizeof *pos);
    c += count * 3;
    if (nrm) {
        memcpy(c, nrm, count * 3 * sizeof *nrm);
        c += count * 3;
    }
    if (uv) memcpy(c, uv, count * 2 * sizeof *uv);
    build(victim, pos, nrm, uv);
    victim->used = di->clock;
    if (!victim->distinct) return NULL;
    victim->held |= hold;
    return victim;
}

void ff__draw_index_release(ff_draw_index *di)
{
    for (int i = 0; i < FF_DRAW_INDEX_ENTRIES; i++) di->entry[i].held = 0;
}

void ff__draw_index_free(ff_draw_index *di)
{
    for (int i = 0; i < FF_DRAW_INDEX_ENTRIES; i++) {
        free(di->entry[i].content);
        free(di->entry[i].index);
    }
    memset(di, 0, sizeof *di);
}
