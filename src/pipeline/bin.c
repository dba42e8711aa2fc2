/*
** bin.c: set-up triangles wait here, sorted into screen tiles, until they
** are rasterised (at the latest before a clear, a read-back or a line).
** A clear marks every cell (8 x 8 pixels) of every tile stale; a flush
** clears a stale cell only when it draws in it, and the read-back makes the
** pixels of one never drawn in from the clear colour (bin.h, ff_bins).
**
** Every tile keeps pointers to the triangles that touch it, in the order
** they were drawn: to the queue's own records, or (ff__bins_queue_ref) to
** records the threaded vertex stage keeps in its chunk buffers until the
** next flush. A flush hands each non-empty tile to one thread, which
** rasterises its triangles in that order within the tile's rectangle: as
** tiles are disjoint and each is drawn in submission order, the pixels are
** the same whatever the number of threads (doc/pipeline.md §8).
** A tile's colour and depth (64 x 64 x 8 bytes) stay in cache meanwhile.
**
** A flush is drawn in the background, as llvmpipe does: the caller goes on
** transforming, setting up and binning the next triangles into the other
** of two sets of bins, and waits only when it needs that set again (at the
** next flush), the pixels (ff__bins_finish) or the buffers (a clear, lines).
** One flush is drawn at a time, in order, so the order of triangles in a
** tile is still the order they were drawn in.
**
** With the depth test on, a triangle that lies wholly behind what a tile
** already holds is skipped there (depth_bound.c): exact, and most of the
** cost of drawing hidden layers.
**
** The waiting triangles are bounded (FF_BIN_CAPACITY a set, a few
** megabytes): a full set is flushed, so memory does not grow with the scene.
*/
#include "bin.h"
#include "depth_bound.h"
#include "fragment.h"
#include "raster.h"
#include "workers.h"

#include <stdlib.h>
#include <string.h>

typedef struct ff_flush_job {
    const ff_bins *bins;
    const ff_bin_set *set;
    ff_fragment_target target;
    uint32_t *depth_max, *blocks_written;   /* ff_bins's, per tile */
    uint64_t *stale;                        /* likewise */
} flush_job;

static int set_init(ff_bin_set *s, size_t tiles)
{
    s->tris = malloc(FF_BIN_CAPACITY * sizeof *s->tris);
    s->tiles = calloc(tiles, sizeof *s->tiles);
    s->used = malloc(tiles * sizeof *s->used);
    return s->tris && s->tiles && s->used ? 0 : -1;
}

static void set_free(ff_bin_set *s, size_t tiles)
{
    if (s->tiles)
        for (size_t i = 0; i < tiles; i++) free(s->tiles[i].tri);
    free(s->tiles);
    free(s->used);
    free(s->tris);
}

int ff__bins_init(ff_bins *b, ff_framebuffer fb, int wide)
{
    memset(b, 0, sizeof *b);
    b->fb = fb;
    b->block = ff__fragment_kernel(wide);
    b->tiles_x = (fb.width + FF_TILE - 1) / FF_TILE;
    b->tiles_y = (fb.height + FF_TILE - 1) / FF_TILE;
    const size_t tiles = (size_t)b->tiles_x * (size_t)b->tiles_y;
    b->job = calloc(2, sizeof *b->job);
    b->stale = calloc(tiles, sizeof *b->stale);
    b->depth_max = malloc(tiles * sizeof *b->depth_max);
    b->blocks_written = calloc(tiles, sizeof *b->blocks_written);
    b->rows_in_flight = calloc((size_t)b->tiles_y, 1);
    if (set_init(&b->set[0], tiles) != 0 || set_init(&b->set[1], tiles) != 0 || !b->job ||
        !b->stale || !b->depth_max || !b->blocks_written || !b->rows_in_flight)
        return -1;
    for (size_t i = 0; i < tiles; i++) b->depth_max[i] = FF_DEPTH_FAR;
    return 0;
}

int ff__bins_record(ff_bins *b, int on)
{
    ff__bins_finish(b);
    free(b->record);
    b->record = on ? calloc((size_t)b->tiles_x * (size_t)b->tiles_y, sizeof *b->record) : NULL;
    return on && !b->record ? -1 : 0;
}

void ff__bins_free(ff_bins *b)
{
    free(b->record);
    const size_t tiles = (size_t)b->tiles_x * (size_t)b->tiles_y;
    set_free(&b->set[0], tiles);
    set_free(&b->set[1], tiles);
    free(b->job);
    free(b->stale);
    free(b->depth_max);
    free(b->blocks_written);
    free(b->rows_in_flight);
    memset(b, 0, sizeof *b);
}

static int compare_u64(const void *a, const void *b)
{
    const uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

static ff_fragment_target target_of(const ff_bins *b)
{
    return (ff_fragment_target){ b->fb.width, b->fb.height, b->fb.color, b->fb.depth, 0, 0, 0,
                                 b->clear_rgba, 0 };
}

static flush_job job_of(const ff_bins *b, const ff_bin_set *set)
{
    return (flush_job){ b, set, target_of(b), b->depth_max, b->blocks_written, b->stale };
}

/* A tile's number in the list of a set's flush (its count is the key). */
static int used_tile(const ff_bin_set *s, int item)
{
    return (int)(s->used[item] & 0xFFFFFFFFu);
}

/* The rectangle of tile t, cut at the framebuffer's edges. */
static ff_rect tile_rect(const ff_bins *b, int t)
{
    const int tx = t % b->tiles_x, ty = t / b->tiles_x;
    ff_rect r = { tx * FF_TILE, ty * FF_TILE, (tx + 1) * FF_TILE, (ty + 1) * FF_TILE };
    if (r.x1 > b->fb.width) r.x1 = b->fb.width;
    if (r.y1 > b->fb.height) r.y1 = b->fb.height;
    return r;
}

/* The target a thread draws tile t (rectangle r) through: the flush's, with
** the tile's own stale cells and origin (stored back when it is done). */
static ff_fragment_target tile_target(const flush_job *job, int t, const ff_rect *r)
{
    ff_fragment_target target = job->target;
    target.stale = job->stale[t];
    target.tile_x0 = r->x0;
    target.tile_y0 = r->y0;
    return target;
}

/* The cells of tile t inside the framebuffer: all 64 but at its right and
** bottom edges. */
static uint64_t cells_in(const ff_bins *b, int t)
{
    const ff_rect r = tile_rect(b, t);
    const int across = (r.x1 - r.x0 + FF_CELL - 1) / FF_CELL, down = (r.y1 - r.y0 + FF_CELL - 1) / FF_CELL;
    const uint64_t row = (1u << across) - 1;
    uint64_t cells = 0;
    for (int cy = 0; cy < down; cy++) cells |= row << (FF_CELLS_X * cy);
    return cells;
}

/* The stale cells of the tiles of tile row `item` cleared (ff__bins_settle);
** one tile row per item, on all threads. */
static void clear_tile_row(void *arg, int item)
{
    const flush_job *job = arg;
    const int tiles_x = job->bins->tiles_x;
    for (int tile = item * tiles_x; tile < (item + 1) * tiles_x; tile++) {
        if (!job->stale[tile]) continue;
        const ff_rect r = tile_rect(job->bins, tile);
        ff_fragment_target target = tile_target(job, tile, &r);
        ff__fragment_clear_cells(&target, ~(uint64_t)0);
        job->stale[tile] = 0;
    }
}

/* Whole blocks written since a tile's bound was made, past which making it
** again from the buffer (4096 values read) may pay: half a tile's worth. */
#define REBOUND_BLOCKS ((FF_TILE / 8) * (FF_TILE / 8) / 2)

/* Whether the depth-tested triangle tri draws nothing in the tile, whose
** rectangle is r and whose bound and count are *depth_max and t->blocks_written
** (depth_bound.c). The bound is made again first if enough was written since. */
static int hidden_in_tile(const ff_tri *tri, const ff_rect *r, uint32_t *depth_max,
                          ff_fragment_target *t)
{
    if (*depth_max >= FF_DEPTH_FAR && t->blocks_written < REBOUND_BLOCKS) return 0;
    const int x0 = tri->x0 > r->x0 ? tri->x0 : r->x0, y0 = tri->y0 > r->y0 ? tri->y0 : r->y0;
    const int x1 = tri->x1 < r->x1 ? tri->x1 : r->x1, y1 = tri->y1 < r->y1 ? tri->y1 : r->y1;
    if (x0 >= x1 || y0 >= y1) return 1;             /* not in the tile at all */
    const uint32_t nearest = ff__depth_lower_bound(&tri->z, x0, y0, x1, y1);
    if (nearest >= *depth_max) return 1;
    /* A stale cell holds depth 1 in effect: the bound cannot come down. */
    if (t->blocks_written < REBOUND_BLOCKS || t->stale) return 0;
    *depth_max = ff__depth_max(t->depth, t->width, r);
    t->blocks_written = 0;
    return nearest >= *depth_max;
}

/* The triangles of entry `item` of the flush's tile list, in order. */
static void raster_tile(const flush_job *job, int item)
{
    const int tile = used_tile(job->set, item);
    const ff_rect rect = tile_rect(job->bins, tile);
    const ff_tile_list *list = &job->set->tiles[tile];
    /* This tile's own copy of the target: it counts the blocks written and
    ** clears the stale cells drawn in. */
    ff_fragment_target target = tile_target(job, tile, &rect);
    target.blocks_written = job->blocks_written[tile];
    for (uint32_t i = 0; i < list->count; i++) {
        const ff_tri *tri = list->tri[i];
        if (tri->depth_test && hidden_in_tile(tri, &rect, &job->depth_max[tile], &target))
            continue;
        ff__raster_triangle(tri, &rect, job->bins->block, &target);
    }
    job->blocks_written[tile] = target.blocks_written;
    job->stale[tile] = target.stale;
    if (job->bins->record) {    /* the tiles view: who drew it (this thread alone touches it) */
        ff__tile_record *r = &job->bins->record[tile];
        r->thread = pthread_self();
        r->triangles += list->count;
        r->drawn = 1;
    }
}

/* Tiles a thread takes at a time: neighbours in the list (in a row when
** their counts are equal), so that one processor's caches, and its
** prefetches past a tile's right edge, serve the next tile too. */
#define TILES_PER_ITEM 4

static void raster_tiles(void *arg, int item)
{
    const flush_job *job = arg;
    const int used = job->set->used_count;
    const int end = (item + 1) * TILES_PER_ITEM < used ? (item + 1) * TILES_PER_ITEM : used;
    for (int i = item * TILES_PER_ITEM; i < end; i++) raster_tile(job, i);
}

void ff__bins_flush(ff_bins *b)
{
    ff_bin_set *s = &b->set[b->filling];
    if (s->count == 0) return;
    int used = 0;
    for (int i = 0; i < b->tiles_x * b->tiles_y; i++)
        if (s->tiles[i].count) s->used[used++] = (uint64_t)~s->tiles[i].count << 32 | (uint32_t)i;
    /* The busiest tiles first: a thread that finishes early takes the next
    ** one, so the big ones must not come last (a few tiles often hold most of
    ** the work). The order of tiles never changes a pixel. */
    if (b->workers) qsort(s->used, (size_t)used, sizeof *s->used, compare_u64);
    s->used_count = used;
    flush_job *job = &b->job[b->filling];
    *job = job_of(b, s);
    /* Waits for the other set's flush, then draws this one behind the caller. */
    ff__workers_start(b->workers, raster_tiles, job, (used + TILES_PER_ITEM - 1) / TILES_PER_ITEM);
    b->started++;
    /* The other set, drawn, is emptied to take what comes next. */
    b->filling = !b->filling;
    ff_bin_set *next = &b->set[b->filling];
    for (int i = 0; i < next->used_count; i++) next->tiles[used_tile(next, i)].count = 0;
    next->used_count = 0;
    next->count = next->own = 0;
}

void ff__bins_finish(ff_bins *b)
{
    ff__bins_flush(b);
    ff__workers_wait(b->workers);
}

void ff__bins_use_workers(ff_bins *b, struct ff_workers *workers)
{
    ff__bins_finish(b);
    b->workers = workers;
}

const unsigned char *ff__bins_rows_in_flight(ff_bins *b)
{
    /* The set last started is the one not filling; its list of tiles stays
    ** until the flush after next empties it. */
    const ff_bin_set *s = &b->set[!b->filling];
    memset(b->rows_in_flight, 0, (size_t)b->tiles_y);
    for (int i = 0; i < s->used_count; i++) b->rows_in_flight[used_tile(s, i) / b->tiles_x] = 1;
    return b->rows_in_flight;
}

void ff__bins_clear(ff_bins *b, uint32_t rgba)
{
    ff__bins_finish(b);          /* what was drawn before the clear */
    for (int t = 0; t < b->tiles_x * b->tiles_y; t++) {
        b->stale[t] = cells_in(b, t);
        b->depth_max[t] = FF_DEPTH_FAR;
        b->blocks_written[t] = 0;
    }
    b->any_stale = 1;
    b->clear_rgba = rgba;
    if (b->record) memset(b->record, 0, (size_t)b->tiles_x * (size_t)b->tiles_y * sizeof *b->record);
}

void ff__bins_settle(ff_bins *b)
{
    ff__bins_finish(b);
    if (!b->any_stale) return;
    flush_job job = job_of(b, NULL);
    ff__workers_run(b->workers, clear_tile_row, &job, b->tiles_y);
    b->any_stale = 0;
}

static int push_tri(ff_tile_list *list, const ff_tri *tri)
{
    if (list->count == list->cap) {
        const uint32_t cap = list->cap ? 2 * list->cap : 64;
        const ff_tri **grown = realloc(list->tri, cap * sizeof *grown);
        if (!grown) return -1;
        list->tri = grown;
        list->cap = cap;
    }
    list->tri[list->count++] = tri;
    return 0;
}

ff_tri *ff__bins_next(ff_bins *b)
{
    if (b->set[b->filling].count == FF_BIN_CAPACITY) ff__bins_flush(b);
    ff_bin_set *s = &b->set[b->filling];
    return &s->tris[s->own];
}

/* Adds tri to the lists of the tiles it touches. */
static void queue(ff_bins *b, const ff_tri *tri)
{
    ff_bin_set *s = &b->set[b->filling];
    s->count++;
    const int tx0 = tri->x0 / FF_TILE, tx1 = (tri->x1 - 1) / FF_TILE;
    const int ty0 = tri->y0 / FF_TILE, ty1 = (tri->y1 - 1) / FF_TILE;
    for (int ty = ty0; ty <= ty1; ty++)
        for (int tx = tx0; tx <= tx1; tx++)
            if (push_tri(&s->tiles[ty * b->tiles_x + tx], tri) != 0) {
                /* Out of memory for a list: draw what waits, this one
                ** included, now, in order; nothing is lost. */
                const ff_tri copy = *tri;   /* its slot may be reused by the flush */
                s->count--;
                for (int y = ty0; y <= ty1; y++)
                    for (int x = tx0; x <= tx1; x++) {
                        ff_tile_list *l = &s->tiles[y * b->tiles_x + x];
                        if (l->count && l->tri[l->count - 1] == tri) l->count--;
                    }
                ff__bins_settle(b);
                ff_fragment_target target = target_of(b);
                ff_rect all = { 0, 0, b->fb.width, b->fb.height };
                ff__raster_triangle(&copy, &all, b->block, &target);
                return;
            }
}

void ff__bins_queue(ff_bins *b)
{
    ff_bin_set *s = &b->set[b->filling];
    queue(b, &s->tris[s->own++]);
}

void ff__bins_queue_ref(ff_bins *b, const ff_tri *tri)
{
    if (b->set[b->filling].count == FF_BIN_CAPACITY) ff__bins_flush(b);
    queue(b, tri);
}
