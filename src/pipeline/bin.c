/*
** bin.c: set-up triangles wait here, sorted into screen tiles, until they
** are rasterised (at the latest before a clear, a read-back or a line).
** A clear marks every tile stale; a flush clears a stale tile only when it
** draws in it, and the read-back makes the pixels of one never drawn in
** from the clear colour (internal.h, ff_bins).
**
** Every tile keeps pointers to the triangles that touch it, in the order
** they were drawn: to the queue's own records, or (ff_bins_queue_ref) to
** records the threaded vertex stage keeps in its chunk buffers until the
** next flush. A flush hands each non-empty tile to one thread, which
** rasterises its triangles in that order within the tile's rectangle: as
** tiles are disjoint and each is drawn in submission order, the pixels are
** the same whatever the number of threads (fixed-function.md section 8).
** A tile's colour and depth (64 x 64 x 8 bytes) stay in cache meanwhile.
**
** With the depth test on, a triangle that lies wholly behind what a tile
** already holds is skipped there (depth_bound.c): exact, and most of the
** cost of drawing hidden layers.
**
** The waiting triangles are bounded (FF_BIN_CAPACITY, a few megabytes): a
** full queue is flushed, so memory does not grow with the scene.
*/
#include "internal.h"
#include "workers.h"

#include <stdlib.h>
#include <string.h>

int ff_bins_init(ff_bins *b, int width, int height)
{
    memset(b, 0, sizeof *b);
    b->tiles_x = (width + FF_TILE - 1) / FF_TILE;
    b->tiles_y = (height + FF_TILE - 1) / FF_TILE;
    b->tris = malloc(FF_BIN_CAPACITY * sizeof *b->tris);
    b->tiles = calloc((size_t)b->tiles_x * (size_t)b->tiles_y, sizeof *b->tiles);
    b->used = malloc((size_t)b->tiles_x * (size_t)b->tiles_y * sizeof *b->used);
    b->stale = calloc((size_t)b->tiles_x * (size_t)b->tiles_y, 1);
    b->depth_max = malloc((size_t)b->tiles_x * (size_t)b->tiles_y * sizeof *b->depth_max);
    b->blocks_written = calloc((size_t)b->tiles_x * (size_t)b->tiles_y, sizeof *b->blocks_written);
    if (!b->tris || !b->tiles || !b->used || !b->stale || !b->depth_max || !b->blocks_written)
        return -1;
    for (int i = 0; i < b->tiles_x * b->tiles_y; i++) b->depth_max[i] = 0xFFFFFFu;
    return 0;
}

void ff_bins_free(ff_bins *b)
{
    if (b->tiles)
        for (int i = 0; i < b->tiles_x * b->tiles_y; i++) free(b->tiles[i].tri);
    free(b->tiles);
    free(b->used);
    free(b->stale);
    free(b->depth_max);
    free(b->blocks_written);
    free(b->tris);
    memset(b, 0, sizeof *b);
}

static int compare_u64(const void *a, const void *b)
{
    const uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

typedef struct flush_job {
    const ff_context *ctx;
    ff_fragment_target target;
    uint32_t *depth_max, *blocks_written;   /* ff_bins's, per tile */
    unsigned char *stale;                   /* likewise */
    int used;                               /* tiles in the flush's list */
} flush_job;

static ff_fragment_target target_of(const ff_context *ctx)
{
    return (ff_fragment_target){ ctx->width, ctx->height, ctx->color, ctx->depth, 0, ctx->wide };
}

static flush_job job_of(ff_context *ctx)
{
    return (flush_job){ ctx, target_of(ctx), ctx->bins.depth_max, ctx->bins.blocks_written,
                        ctx->bins.stale, 0 };
}

/* A tile's number in the scratch list of a flush (its count is the key). */
static int used_tile(const ff_bins *b, int item)
{
    return (int)(b->used[item] & 0xFFFFFFFFu);
}

/* The rectangle of tile t, cut at the framebuffer's edges. */
static ff_rect tile_rect(const ff_context *ctx, int t)
{
    const int tx = t % ctx->bins.tiles_x, ty = t / ctx->bins.tiles_x;
    ff_rect r = { tx * FF_TILE, ty * FF_TILE, (tx + 1) * FF_TILE, (ty + 1) * FF_TILE };
    if (r.x1 > ctx->width) r.x1 = ctx->width;
    if (r.y1 > ctx->height) r.y1 = ctx->height;
    return r;
}

/* A stale tile cleared, by the thread about to draw in it: its pixels are
** then in that processor's cache for the triangles that follow, not
** written to memory and read back (-10 % on fill at 2 threads against
** clearing all the tiles drawn in first, in long runs of rows). */
static void clear_tile(const flush_job *job, int tile, const ff_rect *r)
{
    const size_t w = (size_t)job->target.width;
    const uint32_t rgba = job->ctx->bins.clear_rgba;
    for (int y = r->y0; y < r->y1; y++) {
        uint32_t *color = job->target.color + (size_t)y * w, *depth = job->target.depth + (size_t)y * w;
        for (int x = r->x0; x < r->x1; x++) color[x] = rgba;
        for (int x = r->x0; x < r->x1; x++) depth[x] = 0xFFFFFFu;    /* depth 1.0 */
    }
    job->depth_max[tile] = 0xFFFFFFu;
    job->blocks_written[tile] = 0;
    job->stale[tile] = 0;
}

/* The stale tiles of tile row `item` cleared (ff_bins_settle); one tile row
** per item, on all threads. */
static void clear_tile_row(void *arg, int item)
{
    const flush_job *job = arg;
    const int tiles_x = job->ctx->bins.tiles_x;
    for (int t = item * tiles_x; t < (item + 1) * tiles_x; t++) {
        if (!job->stale[t]) continue;
        const ff_rect r = tile_rect(job->ctx, t);
        clear_tile(job, t, &r);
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
    if (*depth_max >= 0xFFFFFFu && t->blocks_written < REBOUND_BLOCKS) return 0;
    const int x0 = tri->x0 > r->x0 ? tri->x0 : r->x0, y0 = tri->y0 > r->y0 ? tri->y0 : r->y0;
    const int x1 = tri->x1 < r->x1 ? tri->x1 : r->x1, y1 = tri->y1 < r->y1 ? tri->y1 : r->y1;
    if (x0 >= x1 || y0 >= y1) return 1;             /* not in the tile at all */
    const uint32_t nearest = ff_depth_lower_bound(&tri->z, x0, y0, x1, y1);
    if (nearest >= *depth_max) return 1;
    if (t->blocks_written < REBOUND_BLOCKS) return 0;
    *depth_max = ff_depth_max(t->depth, t->width, r);
    t->blocks_written = 0;
    return nearest >= *depth_max;
}

/* The triangles of entry `item` of the flush's tile list, in order. */
static void raster_tile(const flush_job *job, int item)
{
    const ff_bins *b = &job->ctx->bins;
    const int tile = used_tile(b, item);
    const ff_rect rect = tile_rect(job->ctx, tile);
    const ff_tile_list *list = &b->tiles[tile];
    if (job->stale[tile]) clear_tile(job, tile, &rect);
    /* This tile's own copy of the target: it counts the blocks written. */
    ff_fragment_target target = job->target;
    target.blocks_written = job->blocks_written[tile];
    for (uint32_t i = 0; i < list->count; i++) {
        const ff_tri *tri = list->tri[i];
        if (tri->depth_test && hidden_in_tile(tri, &rect, &job->depth_max[tile], &target))
            continue;
        ff_raster_triangle(tri, &rect, ff_fragment_block, &target);
    }
    job->blocks_written[tile] = target.blocks_written;
}

/* Tiles a thread takes at a time: neighbours in the list (in a row when
** their counts are equal), so that one processor's caches, and its
** prefetches past a tile's right edge, serve the next tile too. */
#define TILES_PER_ITEM 4

static void raster_tiles(void *arg, int item)
{
    const flush_job *job = arg;
    const int end = (item + 1) * TILES_PER_ITEM < job->used ? (item + 1) * TILES_PER_ITEM : job->used;
    for (int i = item * TILES_PER_ITEM; i < end; i++) raster_tile(job, i);
}

void ff_bins_flush(ff_context *ctx)
{
    ff_draws_flush(ctx);        /* draw calls still waiting come first */
    ff_bins *b = &ctx->bins;
    if (b->count == 0) return;
    int used = 0;
    for (int i = 0; i < b->tiles_x * b->tiles_y; i++)
        if (b->tiles[i].count) b->used[used++] = (uint64_t)~b->tiles[i].count << 32 | (uint32_t)i;
    /* The busiest tiles first: a thread that finishes early takes the next
    ** one, so the big ones must not come last (a few tiles often hold most of
    ** the work). The order of tiles never changes a pixel. */
    if (ctx->workers) qsort(b->used, (size_t)used, sizeof *b->used, compare_u64);
    flush_job job = job_of(ctx);
    job.used = used;
    ff_workers_run(ctx->workers, raster_tiles, &job, (used + TILES_PER_ITEM - 1) / TILES_PER_ITEM);
    for (int i = 0; i < used; i++) b->tiles[used_tile(b, i)].count = 0;
    b->count = b->own = 0;
}

void ff_bins_clear(ff_context *ctx, uint32_t rgba)
{
    ff_bins_flush(ctx);         /* what was drawn before the clear */
    ff_bins *b = &ctx->bins;
    memset(b->stale, 1, (size_t)b->tiles_x * (size_t)b->tiles_y);
    b->any_stale = 1;
    b->clear_rgba = rgba;
}

void ff_bins_settle(ff_context *ctx)
{
    ff_bins_flush(ctx);
    ff_bins *b = &ctx->bins;
    if (!b->any_stale) return;
    flush_job job = job_of(ctx);
    ff_workers_run(ctx->workers, clear_tile_row, &job, b->tiles_y);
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

ff_tri *ff_bins_next(ff_context *ctx)
{
    ff_bins *b = &ctx->bins;
    if (b->count == FF_BIN_CAPACITY) ff_bins_flush(ctx);
    return &b->tris[b->own];
}

/* Adds tri to the lists of the tiles it touches. */
static void queue(ff_context *ctx, const ff_tri *tri)
{
    ff_bins *b = &ctx->bins;
    b->count++;
    const int tx0 = tri->x0 / FF_TILE, tx1 = (tri->x1 - 1) / FF_TILE;
    const int ty0 = tri->y0 / FF_TILE, ty1 = (tri->y1 - 1) / FF_TILE;
    for (int ty = ty0; ty <= ty1; ty++)
        for (int tx = tx0; tx <= tx1; tx++)
            if (push_tri(&b->tiles[ty * b->tiles_x + tx], tri) != 0) {
                /* Out of memory for a list: draw what waits, this one
                ** included, now, in order; nothing is lost. */
                const ff_tri copy = *tri;   /* its slot may be reused by the flush */
                b->count--;
                for (int y = ty0; y <= ty1; y++)
                    for (int x = tx0; x <= tx1; x++) {
                        ff_tile_list *l = &b->tiles[y * b->tiles_x + x];
                        if (l->count && l->tri[l->count - 1] == tri) l->count--;
                    }
                ff_bins_settle(ctx);
                ff_fragment_target target = target_of(ctx);
                ff_rect all = { 0, 0, ctx->width, ctx->height };
                ff_raster_triangle(&copy, &all, ff_fragment_block, &target);
                return;
            }
}

void ff_bins_queue(ff_context *ctx)
{
    ff_bins *b = &ctx->bins;
    queue(ctx, &b->tris[b->own++]);
}

void ff_bins_queue_ref(ff_context *ctx, const ff_tri *tri)
{
    if (ctx->bins.count == FF_BIN_CAPACITY) ff_bins_flush(ctx);
    queue(ctx, tri);
}
