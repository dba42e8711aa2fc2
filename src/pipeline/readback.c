/*
** readback.c: the framebuffer as RGB bytes (ff_read_rgb), made on the
** threads while the last flush is still being drawn.
*/
#include "batch.h"
#include "bin.h"
#include "context.h"
#include "workers.h"

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <string.h>

/* ff_read_rgb converts bands of rows on the threads: the frame is large
** (8 MB at 1920x1080) and the work is only memory traffic. A band is a row
** of tiles. */
enum { READ_BAND_ROWS = FF_TILE };

typedef struct read_job {
    const ff_framebuffer *fb;
    const ff_bins *bins;
    uint8_t *rgb;
    /* Per band: 1 if the last flush draws in it, and which of those the job
    ** converts (`after`: only those, else only the others). */
    const unsigned char *in_flight;
    int after;
} read_job;

/* Pixels [x0, x1) of a row of RGBA8 (R in the low byte) as RGB bytes. On a
** little-endian machine four pixels at a time, as three 4-byte stores
** (bytes R0 G0 B0 R1 | G1 B1 R2 G2 | B2 R3 G3 B3) in place of twelve. */
static inline void pack_rgb4(const uint32_t p[4], uint32_t words[3])
{
    words[0] = (p[0] & 0xFFFFFFu) | p[1] << 24;
    words[1] = (p[1] >> 8 & 0xFFFFu) | p[2] << 16;
    words[2] = (p[2] >> 16 & 0xFFu) | p[3] << 8;
}

static void rgba_to_rgb(const uint32_t *row, uint8_t *out, size_t x0, size_t x1)
{
    size_t x = x0;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    for (; x + 4 <= x1; x += 4) {
        uint32_t words[3];
        pack_rgb4(row + x, words);
        memcpy(out + 3 * x, words, sizeof words);
    }
#endif
    for (; x < x1; x++) {
        const uint32_t p = row[x];
        out[3 * x] = (uint8_t)p;
        out[3 * x + 1] = (uint8_t)(p >> 8);
        out[3 * x + 2] = (uint8_t)(p >> 16);
    }
}

#if defined(__SSE2__) && defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
#include <emmintrin.h>
#define STREAM_TILES 1
/* A whole tile row (64 pixels, 192 bytes at a 16-byte boundary) written
** with streaming stores: the frame is larger than the caches, and a store
** that bypasses them does not read the line first. From the buffer, or
** (row NULL) the clear colour's three 16-byte words repeated. */
static void stream_tile_row(const uint32_t *row, const __m128i clear[3], uint8_t *out)
{
    __m128i *dst = (__m128i *)(void *)out;
    if (!row) {
        for (int g = 0; g < FF_TILE / 16; g++)
            for (int k = 0; k < 3; k++) _mm_stream_si128(dst + 3 * g + k, clear[k]);
        return;
    }
    for (int g = 0; g < FF_TILE / 16; g++) {
        uint32_t w[12];
        for (int q = 0; q < 4; q++) pack_rgb4(row + 16 * g + 4 * q, w + 3 * q);
        for (int k = 0; k < 3; k++)
            _mm_stream_si128(dst + 3 * g + k, _mm_set_epi32((int)w[4 * k + 3], (int)w[4 * k + 2],
                                                            (int)w[4 * k + 1], (int)w[4 * k]));
    }
}
#endif

static void read_band(void *arg, int item)
{
    const read_job *job = arg;
    if (job->in_flight[item] != job->after) return;
    const ff_framebuffer *fb = job->fb;
    const ff_bins *b = job->bins;
    const size_t w = (size_t)fb->width;
    const int y0 = item * READ_BAND_ROWS;
    const int y1 = y0 + READ_BAND_ROWS < fb->height ? y0 + READ_BAND_ROWS : fb->height;
    /* A cell never drawn in since the last clear is the clear colour
    ** (bin.c): its pixels are copied from a row of it, the buffer not read. */
    uint8_t clear[3 * FF_TILE];
    uint32_t clear_row[FF_TILE];
    for (int x = 0; x < FF_TILE; x++) {
        clear[3 * x] = (uint8_t)b->clear_rgba;
        clear[3 * x + 1] = (uint8_t)(b->clear_rgba >> 8);
        clear[3 * x + 2] = (uint8_t)(b->clear_rgba >> 16);
        clear_row[x] = b->clear_rgba;
    }
#ifdef STREAM_TILES
    __m128i clear16[3];
    memcpy(clear16, clear, sizeof clear16);
#endif
    for (int y = y0; y < y1; y++) {
        const uint64_t *stale = b->stale + (size_t)(y / FF_TILE) * (size_t)b->tiles_x;
        const int cell_row = FF_CELLS_X * ((y % FF_TILE) / FF_CELL);
        const uint32_t *row = fb->color + (size_t)y * w;
        uint8_t *out = job->rgb + 3 * (size_t)y * w;
        for (int tx = 0; tx < b->tiles_x; tx++) {
            const size_t x0 = (size_t)tx * FF_TILE, x1 = x0 + FF_TILE < w ? x0 + FF_TILE : w;
            const size_t n = x1 - x0;       /* FF_TILE but at the right edge */
            const unsigned cells = (unsigned)(stale[tx] >> cell_row) & ((1u << FF_CELLS_X) - 1);
            const unsigned all = (1u << (n + FF_CELL - 1) / FF_CELL) - 1;
            /* This row's pixels of the tile: the buffer's, or (src NULL) the
            ** clear colour's, or a mix of the two made here. */
            const uint32_t *src = row + x0;
            uint32_t mixed[FF_TILE];
            if (cells == all) {
                src = NULL;
            } else if (cells) {
                /* Whole cells a fixed size at a time (inlined copies), then
                ** the part of one at the framebuffer's right edge. */
                size_t x = 0;
                for (; x + FF_CELL <= n; x += FF_CELL)
                    memcpy(mixed + x, cells >> (x / FF_CELL) & 1 ? clear_row : src + x,
                           FF_CELL * sizeof *mixed);
                if (x < n)
                    memcpy(mixed + x, cells >> (x / FF_CELL) & 1 ? clear_row : src + x,
                           (n - x) * sizeof *mixed);
                src = mixed;
            }
#ifdef STREAM_TILES
            if (x1 - x0 == FF_TILE && ((uintptr_t)(out + 3 * x0) & 15) == 0) {
                stream_tile_row(src, clear16, out + 3 * x0);
                continue;
            }
#endif
            if (!src) memcpy(out + 3 * x0, clear, 3 * n);
            else rgba_to_rgb(src, out + 3 * x0, 0, n);
        }
    }
#ifdef STREAM_TILES
    _mm_sfence();       /* the streaming stores seen before the job is done */
#endif
}

/* The tiles view: each tile in the colour of the thread that drew it (the
** calling thread first, then the pool's in the order first met), brighter
** the more triangles it was given; tile borders dark grey; a tile no
** triangle reached black. */
static void tiles_view(ff_context *ctx, uint8_t *rgb)
{
    static const uint8_t colour[6][3] = { { 230, 60, 50 }, { 60, 200, 80 }, { 60, 110, 240 },
                                          { 240, 210, 50 }, { 200, 80, 220 }, { 60, 220, 220 } };
    const ff_bins *b = &ctx->bins;
    const int tiles = b->tiles_x * b->tiles_y;
    pthread_t seen[6];
    int count = 1;
    seen[0] = ctx->views.caller;
    uint32_t most = 1;
    for (int t = 0; t < tiles; t++) most = b->record[t].triangles > most ? b->record[t].triangles : most;
    for (int t = 0; t < tiles; t++) {
        const ff__tile_record *r = &b->record[t];
        int who = 0;
        if (r->drawn) {
            while (who < count && !pthread_equal(seen[who], r->thread)) who++;
            if (who == count && count < 6) seen[count++] = r->thread;
            if (who >= 6) who = 5;
        }
        /* Brightness from a third to full with the share of triangles. */
        const float k = r->drawn ? 0.35f + 0.65f * (float)r->triangles / (float)most : 0.0f;
        const int x0 = (t % b->tiles_x) * FF_TILE, y0 = (t / b->tiles_x) * FF_TILE;
        for (int y = y0; y < y0 + FF_TILE && y < ctx->fb.height; y++)
            for (int x = x0; x < x0 + FF_TILE && x < ctx->fb.width; x++) {
                uint8_t *p = rgb + 3 * ((size_t)y * (size_t)ctx->fb.width + (size_t)x);
                const int border = x == x0 || y == y0;
                for (int c = 0; c < 3; c++)
                    p[c] = border ? 70 : (uint8_t)rintf((float)colour[who][c] * k);
            }
    }
    ctx->views.lo = 0;
    ctx->views.hi = (float)count;
}

/* The last flush is started, and while it is drawn the bands it does not
** draw in are read: the pool's threads take the flush's tiles first, then
** bands beside the caller. At the end of a frame that flush is often small
** (the Solar System's last one is the teapot, one tile), and the rest of
** the frame is read in its shadow. Then the flush is waited for, and its
** bands are read. */
void ff_read_rgb(ff_context *ctx, uint8_t *rgb)
{
    ff__batch_flush(&ctx->batch);
    ff__bins_flush(&ctx->bins);
    const int bands = (ctx->fb.height + READ_BAND_ROWS - 1) / READ_BAND_ROWS;
    read_job job = { &ctx->fb, &ctx->bins, rgb, ff__bins_rows_in_flight(&ctx->bins), 0 };
    ff__workers_run(ctx->workers, read_band, &job, bands);
    ff__workers_wait(ctx->workers);
    job.after = 1;
    ff__workers_run(ctx->workers, read_band, &job, bands);
    if (ctx->views.view == FF_VIEW_TILES) tiles_view(ctx, rgb);
    else if (ctx->views.view != FF_VIEW_NONE) ff__views_finish(&ctx->views, rgb);
}
