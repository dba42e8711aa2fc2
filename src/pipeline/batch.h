/*
** batch.h: draw calls on the threads (batch.c). A small draw call waits
** with its state until enough work has gathered to be worth waking the
** threads; a large one, and the waiting ones when it comes, is cut into
** chunks whose vertex stage runs on every thread, each chunk set up into a
** buffer of its own, and the buffers queued into the bins in order: the
** bins see exactly the triangles, in exactly the order, one thread would
** have given them.
*/
#ifndef FF_PIPELINE_BATCH_H
#define FF_PIPELINE_BATCH_H

#include "bin.h"
#include "draw_index.h"
#include "vertex_cache.h"

struct ff_waiting_draws;
typedef struct ff_batch {
    ff_bins *bins;              /* where triangles go; bins->workers run the chunks */
    ff_draw_index *draw_index;  /* its entries held by waiting draw calls */
    ff_vertex_caches caches;    /* one per thread that may run a chunk */
    struct ff_waiting_draws *waiting;   /* small draw calls not yet processed */
    /* The chunks' set-up buffers, kept between groups: two, used in turn,
    ** as the bins may still refer to the last group's while it is drawn;
    ** sinks_flush[i] is the value of bins->started after the last group
    ** queued from sinks[i]. */
    ff_tri_sink *sinks[2];
    unsigned long sinks_flush[2];
    int sinks_next;
} ff_batch;

/* A batch that queues into bins; -1 when out of memory. */
int ff__batch_init(ff_batch *b, ff_bins *bins, ff_draw_index *draw_index);
void ff__batch_free(ff_batch *b);
/* Before the bins' threads change to `threads` (besides the caller): what
** waits is processed, and there is a vertex cache for each thread; -1 (and
** nothing changed) when out of memory. */
int ff__batch_use_threads(ff_batch *b, int threads);

/* One draw call of `triangles` triangles: processed now when there are no
** threads; with threads, kept waiting when it is small, else processed in
** chunks after what waits. `indexed` is its entry in the draw index (held
** by a waiting one), or NULL: then pos, nrm and uv are its arrays (copied
** if it waits). */
void ff__batch_draw(ff_batch *b, const ff_vertex_state *vs, size_t triangles,
                   const ff_indexed_draw *indexed, const float *pos, const float *nrm,
                   const float *uv);
/* Processes the draw calls waiting, on every thread, and queues their
** triangles in order: before anything that must see them in the bins (a
** flush, a clear, a read-back, lines). */
void ff__batch_flush(ff_batch *b);

/* Draws smaller than this (in triangles) may wait, and may be indexed. */
#define FF_BATCH_SMALL_DRAW 2048

#endif
