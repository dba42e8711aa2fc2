/*
** bin.h: the bins: set-up triangles sorted into screen tiles, drawn a tile
** a thread in the background (bin.c). The bins are an object of their own:
** the framebuffer they draw into, the threads that draw it, and two sets of
** tiles' triangle lists, one filled while the other is drawn.
*/
#ifndef FF_PIPELINE_BIN_H
#define FF_PIPELINE_BIN_H

#include <pthread.h>
#include <stddef.h>
#include "raster.h"
#include "stages.h"

#define FF_BIN_CAPACITY 16384   /* triangles a set holds before it is flushed */

typedef struct ff_tile_list {
    const ff_tri **tri;         /* in submission order */
    uint32_t count, cap;
} ff_tile_list;

/* One flush's triangles, sorted into tiles. */
typedef struct ff_bin_set {
    ff_tri *tris;               /* the set's own records (ff__bins_next) */
    size_t own;                 /* of them in use */
    size_t count;               /* triangles queued, own and referenced */
    ff_tile_list *tiles;
    uint64_t *used;             /* the tiles its flush draws, (~count << 32) | tile */
    int used_count;
} ff_bin_set;

/* What the tiles view shows of a tile (ff__bins_record): who drew it last,
** and how many triangles it was given since the clear. */
typedef struct ff__tile_record {
    pthread_t thread;
    uint32_t triangles;
    int drawn;
} ff__tile_record;

struct ff_flush_job;
struct ff_workers;
typedef struct ff_bins {
    ff_framebuffer fb;
    struct ff_workers *workers; /* NULL: drawn on the caller, at once */
    ff_block_fn block;          /* the fragment kernel, chosen once (ff__fragment_kernel) */
    ff_bin_set set[2];
    int filling;                /* set[filling] takes new triangles */
    struct ff_flush_job *job;   /* per set: what drawing it works from (bin.c) */
    unsigned long started;      /* flushes started in the background so far */
    int tiles_x, tiles_y;
    /* A clear is not done at once: every cell (8 x 8 pixels, FF_CELL) of
    ** every tile is marked stale, holding the clear colour and depth 1 in
    ** effect but not in the buffers. A flush clears only the stale cells it
    ** draws in (each by the thread that has the tile, just before it draws
    ** there: ff__fragment_clear_cells); the read-back makes a stale cell's
    ** pixels from clear_rgba without reading the buffer. Most of a frame of
    ** the Solar System is never drawn in, nor most of the tiles it draws in. */
    uint64_t *stale;            /* per tile: bit FF_CELLS_X * cy + cx, cell (cx, cy) */
    int any_stale;
    uint32_t clear_rgba;
    /* Per tile: an upper bound of its stored depths, and the whole blocks
    ** depth-tested and written in it since the bound was made
    ** (depth_bound.c). Each is touched only by the thread that has the tile. */
    uint32_t *depth_max;
    uint32_t *blocks_written;
    unsigned char *rows_in_flight;  /* per tile row, for the read-back */
    ff__tile_record *record;    /* per tile, for the tiles view; NULL: not kept */
} ff_bins;

/* Bins for fb (which they do not own); wide chooses the fragment stage's
** two-quad kernel (ff__fragment_kernel). -1 when out of memory (ff__bins_free
** still safe). */
int ff__bins_init(ff_bins *b, ff_framebuffer fb, int wide);
void ff__bins_free(ff_bins *b);
/* The threads that draw the tiles from now on (NULL: none); what is queued
** is drawn first. */
void ff__bins_use_workers(ff_bins *b, struct ff_workers *workers);

/* Keeps (on) or stops keeping a record of who drew each tile, for the
** tiles view; -1 when out of memory. Cleared with the frame. */
int ff__bins_record(ff_bins *b, int on);

/* Queues a set-up triangle in two steps, so that set-up writes the record
** in place (a copy of a record just written costs store-forwarding stalls):
** the slot for the next triangle (flushing first when the queue is full),
** then queuing what was written there; a slot not queued is simply reused. */
ff_tri *ff__bins_next(ff_bins *b);
void ff__bins_queue(ff_bins *b);
/* Queues a triangle by reference, not copied: the caller keeps it
** unchanged until it is drawn: until the flush after the one that took it
** has started (b->started grows), or ff__workers_wait (the vertex stage's
** chunk buffers, batch.c). */
void ff__bins_queue_ref(ff_bins *b, const ff_tri *tri);
/* Rasterises everything queued (a stale cell cleared just before it is
** drawn in), tiles on the threads, in the background: returns once the
** flush before it is done and this one has started. */
void ff__bins_flush(ff_bins *b);
/* ff__bins_flush, and waits until everything queued is drawn: before the
** pixels are read, or anything a queued triangle refers to changes. */
void ff__bins_finish(ff_bins *b);
/* Per tile row, 1 if the flush last started (which may still be being
** drawn) draws in it, 0 if its pixels are final until the next flush
** starts; held in the bins until the next call. */
const unsigned char *ff__bins_rows_in_flight(ff_bins *b);
/* Clears every pixel to rgba and depth 1 after what is queued is drawn:
** lazily, by marking every cell of every tile stale. */
void ff__bins_clear(ff_bins *b, uint32_t rgba);
/* ff__bins_finish, and the buffers made to hold every pixel's colour and depth
** (stale cells cleared): before drawing into them directly (lines). */
void ff__bins_settle(ff_bins *b);

#endif
