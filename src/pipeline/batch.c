/*
** batch.c: draw calls on the threads (batch.h).
**
** Work is cut into chunks of at most CHUNK triangles of one draw call; each
** chunk is set up into its own buffer (a sink), and the buffers are queued
** in chunk order, so the bins see exactly the order one thread would have
** given them. Small draw calls wait first, with everything they need (GL
** reads a draw call's arrays during the call, so they are copied), until
** enough work has gathered to be worth the threads.
*/
#include "batch.h"
#include "workers.h"

#include <stdlib.h>
#include <string.h>

enum { CHUNK = 1024, BATCH_TRIANGLES = 16384 };
_Static_assert(FF_BATCH_SMALL_DRAW == 2 * CHUNK, "a small draw call is under two chunks");

typedef struct chunk {
    const ff_vertex_state *vs;
    ff_vertex_input in;
    size_t first, last;
} chunk;

/* ---- processing now, on the caller ------------------------------------------ */

/* Triangles [first, last) straight into the bins, on the calling thread. */
static void run_direct(ff_batch *b, const ff_vertex_state *vs, size_t first, size_t last,
                       ff_vertex_input in)
{
    ff_tri_sink direct = { b->bins, NULL, 0, 0, 0 };
    ff_vertex_cache *cache = ff__vertex_caches_take(&b->caches);
    ff__vertex_cache_run(cache, vs, first, last, in, &direct);
    ff__vertex_caches_give(&b->caches, cache);
}

/* ---- chunks on the threads ------------------------------------------------------ */

typedef struct chunk_job {
    const chunk *chunks;
    ff_tri_sink *sinks;
    ff_vertex_caches *caches;
} chunk_job;

static void run_chunk(void *arg, int item)
{
    const chunk_job *job = arg;
    const chunk *c = &job->chunks[item];
    job->sinks[item].count = 0;
    ff_vertex_cache *cache = ff__vertex_caches_take(job->caches);
    ff__vertex_cache_run(cache, c->vs, c->first, c->last, c->in, &job->sinks[item]);
    ff__vertex_caches_give(job->caches, cache);
}

/* Chunks run on the pool a group at a time. A group is as many chunks as
** hold about GROUP_TRIANGLES triangles (their set-up records wait in the
** chunks' buffers, a few megabytes): few enough to bound the memory, many
** enough that waking the threads (tens of microseconds here) is paid
** rarely; many small draw calls come as many small chunks. */
enum { GROUP_TRIANGLES = 16384, GROUP_CHUNKS_MAX = 256 };

static void free_sinks(ff_batch *b)
{
    for (int s = 0; s < 2; s++) {
        if (!b->sinks[s]) continue;
        for (size_t i = 0; i < GROUP_CHUNKS_MAX; i++) free(b->sinks[s][i].tris);
        free(b->sinks[s]);
        b->sinks[s] = NULL;
    }
}

/* Which of the two sets of chunk buffers comes next, once nothing queued
** refers to it: b->sinks[that], or NULL if it cannot be made. The last
** flush that took its triangles may still be being drawn, unless another
** flush has started since (a flush starts only once the one before it is
** done). Made when first used. */
static int next_sinks(ff_batch *b)
{
    const int s = b->sinks_next;
    b->sinks_next = !s;
    if (b->bins->started == b->sinks_flush[s]) ff__workers_wait(b->bins->workers);
    if (!b->sinks[s] && (b->sinks[s] = aligned_alloc(64, GROUP_CHUNKS_MAX * sizeof(ff_tri_sink))))
        memset(b->sinks[s], 0, GROUP_CHUNKS_MAX * sizeof(ff_tri_sink));
    return s;
}

static void run_chunks(ff_batch *b, const chunk *chunks, size_t n)
{
    const size_t group = GROUP_CHUNKS_MAX;
    for (size_t c = 0, m; c < n; c += m) {
        size_t triangles = 0;
        for (m = 0; c + m < n && m < group && triangles < GROUP_TRIANGLES; m++)
            triangles += chunks[c + m].last - chunks[c + m].first;
        /* The buffers are kept for the next group and draw call: allocating
        ** and first touching them again each time cost page faults. */
        const int set = next_sinks(b);
        ff_tri_sink *sinks = b->sinks[set];
        if (sinks) {
            chunk_job job = { chunks + c, sinks, &b->caches };
            ff__workers_run(b->bins->workers, run_chunk, &job, (int)m);
        }
        for (size_t i = 0; i < m; i++) {
            if (!sinks || sinks[i].failed) {
                /* Out of memory for a chunk's buffer: do it here, directly. */
                const chunk *k = &chunks[c + i];
                run_direct(b, k->vs, k->first, k->last, k->in);
                if (sinks) sinks[i].failed = 0;
                continue;
            }
            for (size_t k = 0; k < sinks[i].count; k++) ff__bins_queue_ref(b->bins, &sinks[i].tris[k]);
        }
        /* Drawn in the background while the next group is made. */
        ff__bins_flush(b->bins);
        b->sinks_flush[set] = b->bins->started;
    }
    /* But not without bound: a group holds about GROUP_TRIANGLES set-up
    ** triangles; buffers grown far past that (chunks of different sizes
    ** over time) are given back, once drawn. */
    size_t held = 0;
    for (int s = 0; s < 2; s++)
        if (b->sinks[s])
            for (size_t i = 0; i < group; i++) held += b->sinks[s][i].cap;
    if (held > 8 * GROUP_TRIANGLES) {
        ff__bins_finish(b->bins);
        free_sinks(b);
    }
}

/* A draw call of `triangles` triangles in chunks on the threads; directly
** when there is no memory for the list of chunks. */
static void run_in_chunks(ff_batch *b, const ff_vertex_state *vs, size_t triangles,
                          ff_vertex_input in)
{
    const size_t n = (triangles + CHUNK - 1) / CHUNK;
    chunk *chunks = malloc((n ? n : 1) * sizeof *chunks);
    if (!chunks) {
        run_direct(b, vs, 0, triangles, in);
        return;
    }
    for (size_t i = 0; i < n; i++)
        chunks[i] = (chunk){ vs, in, i * CHUNK,
                             (i + 1) * CHUNK < triangles ? (i + 1) * CHUNK : triangles };
    run_chunks(b, chunks, n);
    free(chunks);
}

/* ---- small draw calls, waiting ------------------------------------------------ */

typedef struct pending_draw {
    ff_vertex_state vs;
    size_t triangles;
    /* An indexed draw call refers to its entry in the draw index, held
    ** until the batch is run; any other's arrays are copied. */
    const ff_indexed_draw *indexed;
    size_t pos, nrm, uv;        /* offsets of the copies in the arena; NONE: absent */
} pending_draw;

#define NONE ((size_t)-1)
/* arena_copy's answer when memory runs out. */
#define NO_MEMORY ((size_t)-2)

struct ff_waiting_draws {
    pending_draw *draws;
    size_t count, cap, triangles;
    /* The copied arrays, one after another in one buffer that is kept from
    ** batch to batch (a malloc and a free per array cost more than the
    ** copy). Offsets, not pointers: the buffer moves when it grows. */
    float *arena;
    size_t used, room;
};

void ff__batch_flush(ff_batch *b)
{
    struct ff_waiting_draws *w = b->waiting;
    if (!w || w->count == 0) return;
    /* Taken out of the batch first, so that it is empty while they run. */
    pending_draw *draws = w->draws;
    const size_t count = w->count, cap = w->cap, room = w->room;
    float *arena = w->arena;
    w->draws = NULL;
    w->arena = NULL;
    w->count = w->cap = w->triangles = w->used = w->room = 0;
    size_t n = 0;
    for (size_t i = 0; i < count; i++) n += (draws[i].triangles + CHUNK - 1) / CHUNK;
    chunk *chunks = malloc((n ? n : 1) * sizeof *chunks);
    for (size_t i = 0, k = 0; i < count; i++) {
        const pending_draw *d = &draws[i];
        const ff_vertex_input in =
            d->indexed ? ff__vertex_input_indexed(d->indexed)
                       : (ff_vertex_input){ d->pos == NONE ? NULL : arena + d->pos,
                                            d->nrm == NONE ? NULL : arena + d->nrm,
                                            d->uv == NONE ? NULL : arena + d->uv, NULL, 0 };
        if (!chunks) {
            run_direct(b, &d->vs, 0, d->triangles, in);
            continue;
        }
        for (size_t f = 0; f < d->triangles; f += CHUNK)
            chunks[k++] = (chunk){ &d->vs, in, f,
                                   f + CHUNK < d->triangles ? f + CHUNK : d->triangles };
    }
    if (chunks) run_chunks(b, chunks, n);
    free(chunks);
    ff__draw_index_release(b->draw_index);
    /* The buffers go back to the batch for the next draw calls. */
    w->draws = draws;
    w->cap = cap;
    w->arena = arena;
    w->room = room;
}

/* Copies n floats to the arena; returns their offset, NONE for no array,
** or NO_MEMORY. */
static size_t arena_copy(struct ff_waiting_draws *w, const float *src, size_t n)
{
    if (!src) return NONE;
    if (w->room - w->used < n) {
        size_t room = w->room ? 2 * w->room : 65536;
        while (room - w->used < n) room *= 2;
        float *grown = realloc(w->arena, room * sizeof *grown);
        if (!grown) return NO_MEMORY;
        w->arena = grown;
        w->room = room;
    }
    memcpy(w->arena + w->used, src, n * sizeof *src);
    w->used += n;
    return w->used - n;
}

/* Adds a small draw call to those waiting; returns -1 (nothing added) when
** memory runs out, and the caller processes it at once. */
static int defer(ff_batch *b, const ff_vertex_state *vs, size_t triangles,
                 const ff_indexed_draw *indexed, const float *pos, const float *nrm,
                 const float *uv)
{
    if (!b->waiting && !(b->waiting = calloc(1, sizeof *b->waiting))) return -1;
    struct ff_waiting_draws *w = b->waiting;
    if (w->count == w->cap) {
        const size_t cap = w->cap ? 2 * w->cap : 64;
        pending_draw *grown = realloc(w->draws, cap * sizeof *grown);
        if (!grown) return -1;
        w->draws = grown;
        w->cap = cap;
    }
    const size_t used = w->used;
    pending_draw d = { *vs, triangles, indexed, NONE, NONE, NONE };
    if (!indexed) {
        d.pos = arena_copy(w, pos, 9 * triangles);
        d.nrm = arena_copy(w, nrm, 9 * triangles);
        d.uv = arena_copy(w, uv, 6 * triangles);
    }
    if (d.pos == NO_MEMORY || d.nrm == NO_MEMORY || d.uv == NO_MEMORY) {
        w->used = used;
        return -1;
    }
    w->draws[w->count++] = d;
    w->triangles += triangles;
    if (w->triangles >= BATCH_TRIANGLES) ff__batch_flush(b);
    return 0;
}

/* ---- the batch ------------------------------------------------------------------- */

void ff__batch_draw(ff_batch *b, const ff_vertex_state *vs, size_t triangles,
                   const ff_indexed_draw *indexed, const float *pos, const float *nrm,
                   const float *uv)
{
    const ff_vertex_input in =
        indexed ? ff__vertex_input_indexed(indexed) : (ff_vertex_input){ pos, nrm, uv, NULL, 0 };
    if (!b->bins->workers) {
        run_direct(b, vs, 0, triangles, in);
        return;
    }
    if (triangles < FF_BATCH_SMALL_DRAW && defer(b, vs, triangles, indexed, pos, nrm, uv) == 0)
        return;
    /* A large draw call: what waits first, then this one in chunks. */
    ff__batch_flush(b);
    run_in_chunks(b, vs, triangles, in);
}

int ff__batch_init(ff_batch *b, ff_bins *bins, ff_draw_index *draw_index)
{
    memset(b, 0, sizeof *b);
    b->bins = bins;
    b->draw_index = draw_index;
    return ff__vertex_caches_init(&b->caches, 1);
}

int ff__batch_use_threads(ff_batch *b, int threads)
{
    ff__batch_flush(b);
    ff__bins_finish(b->bins);    /* no chunk runs, and no buffer is referred to */
    ff_vertex_caches caches;
    if (ff__vertex_caches_init(&caches, threads + 1) != 0) return -1;
    ff__vertex_caches_free(&b->caches);
    b->caches = caches;
    return 0;
}

void ff__batch_free(ff_batch *b)
{
    free_sinks(b);
    ff__vertex_caches_free(&b->caches);
    if (b->waiting) {
        free(b->waiting->draws);
        free(b->waiting->arena);
        free(b->waiting);
    }
    memset(b, 0, sizeof *b);
}
