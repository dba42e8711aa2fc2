/*
** context.c: the render context: state, matrix stacks, and the draw calls
** that run the pipeline's stages in order (see internal.h for the flow).
*/
#include "internal.h"
#include "workers.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a; d[1] = b; d[2] = c; d[3] = e;
}

/* GL's initial state (FF §2 "Defaults"). */
static void default_state(ff_context *ctx)
{
    for (int i = 0; i < 2; i++) {
        ctx->stack[i].depth = 0;
        ff_mat4_identity(&ctx->stack[i].m[0]);
    }
    ctx->matrix_mode = FF_MODELVIEW;
    ctx->lighting = ctx->cull_face = ctx->depth_test = ctx->texture_2d = ctx->normalize = 0;
    for (int i = 0; i < FF_MAX_LIGHTS; i++) {
        ff_light_state *l = &ctx->light[i];
        memset(l, 0, sizeof *l);
        set4(l->ambient, 0, 0, 0, 1);
        if (i == 0) {
            set4(l->diffuse, 1, 1, 1, 1);
            set4(l->specular, 1, 1, 1, 1);
        } else {
            set4(l->diffuse, 0, 0, 0, 1);
            set4(l->specular, 0, 0, 0, 1);
        }
        set4(l->position, 0, 0, 1, 0);
        l->spot_direction[2] = -1;
        l->spot_cutoff = 180;
        l->attenuation[0] = 1;
    }
    set4(ctx->light_model_ambient, 0.2f, 0.2f, 0.2f, 1);
    ff_material_state *m = &ctx->material;
    set4(m->ambient, 0.2f, 0.2f, 0.2f, 1);
    set4(m->diffuse, 0.8f, 0.8f, 0.8f, 1);
    set4(m->specular, 0, 0, 0, 1);
    set4(m->emission, 0, 0, 0, 1);
    m->shininess = 0;
    set4(ctx->current_color, 1, 1, 1, 1);
    set4(ctx->clear_color, 0, 0, 0, 0);
    ctx->polygon_mode = FF_FILL;
    ctx->tex_env = FF_MODULATE;
    ctx->bound_texture = 0;
}

int ff_context_create(ff_context **out, int width, int height, ff_error *err)
{
    *out = NULL;
    if (width < 1 || height < 1 || width > FF_MAX_SIZE || height > FF_MAX_SIZE ||
        (long long)width * height > FF_MAX_PIXELS)
        return ff_fail(err, "framebuffer size %dx%d is outside the limits (1 to %d a side, %d "
                       "pixels in all)", width, height, FF_MAX_SIZE, FF_MAX_PIXELS);
    ff_context *ctx = calloc(1, sizeof *ctx);
    size_t n = (size_t)width * (size_t)height;
    if (ctx) {
        ctx->color = malloc(n * sizeof *ctx->color);
        ctx->depth = malloc(n * sizeof *ctx->depth);
    }
    if (!ctx || !ctx->color || !ctx->depth || ff_bins_init(&ctx->bins, width, height) != 0) {
        ff_context_destroy(ctx);
        return ff_fail(err, "out of memory for a %dx%d framebuffer", width, height);
    }
    ctx->width = width;
    ctx->height = height;
    ctx->threads = 0;
#if FF_WIDE
    /* Two quads at a time where the processor has AVX2 (the same bytes
    ** either way); FF_SIMD=sse2 asks for one at a time, for testing. */
    const char *simd = getenv("FF_SIMD");
    ctx->wide = __builtin_cpu_supports("avx2") && !(simd && !strcmp(simd, "sse2"));
#endif
    default_state(ctx);
    ff_clear(ctx);
    *out = ctx;
    return 0;
}

void ff_context_destroy(ff_context *ctx)
{
    if (!ctx) return;
    ff_workers_destroy(ctx->workers);   /* after the flush being drawn, if any */
    ff_draws_free(ctx);
    ff_bins_free(&ctx->bins);
    for (unsigned i = 0; i < ctx->texture_count; i++) {
        ff_texture_release(ctx->textures[i]);
        free(ctx->textures[i]);
    }
    free(ctx->textures);
    free(ctx->color);
    free(ctx->depth);
    free(ctx);
}

int ff_context_width(const ff_context *ctx) { return ctx->width; }

void ff_set_threads(ff_context *ctx, int threads)
{
    if (threads < 0) threads = 0;
    if (threads == ctx->threads) return;
    ff_bins_finish(ctx);
    ff_workers_destroy(ctx->workers);
    ctx->workers = ff_workers_create(threads, 0);
    ctx->threads = ctx->workers ? threads : 0;
}
int ff_context_height(const ff_context *ctx) { return ctx->height; }

void ff_clear_color(ff_context *ctx, float r, float g, float b, float a)
{
    set4(ctx->clear_color, r, g, b, a);
}

void ff_clear(ff_context *ctx)
{
    const float *c = ctx->clear_color;
    const uint32_t rgba = ff_unorm8(c[0]) | ff_unorm8(c[1]) << 8 | ff_unorm8(c[2]) << 16 |
                          ff_unorm8(c[3]) << 24;
    ff_bins_clear(ctx, rgba);   /* done on the threads at the next flush */
}

/* ff_read_rgb converts bands of rows on the threads: the frame is large
** (8 MB at 1920x1080) and the work is only memory traffic. A band is a row
** of tiles. */
enum { READ_BAND_ROWS = FF_TILE };

typedef struct read_job {
    const ff_context *ctx;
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
    const ff_context *ctx = job->ctx;
    const ff_bins *b = &ctx->bins;
    const size_t w = (size_t)ctx->width;
    const int y0 = item * READ_BAND_ROWS;
    const int y1 = y0 + READ_BAND_ROWS < ctx->height ? y0 + READ_BAND_ROWS : ctx->height;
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
        const uint32_t *row = ctx->color + (size_t)y * w;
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

/* The last flush is started, and while it is drawn the bands it does not
** draw in are read: the pool's threads take the flush's tiles first, then
** bands beside the caller. At the end of a frame that flush is often small
** (the Solar System's last one is the teapot, one tile), and the rest of
** the frame is read in its shadow. Then the flush is waited for, and its
** bands are read. */
void ff_read_rgb(ff_context *ctx, uint8_t *rgb)
{
    ff_bins_flush(ctx);
    const int bands = (ctx->height + READ_BAND_ROWS - 1) / READ_BAND_ROWS;
    read_job job = { ctx, rgb, ff_bins_rows_in_flight(ctx), 0 };
    ff_workers_run(ctx->workers, read_band, &job, bands);
    ff_workers_wait(ctx->workers);
    job.after = 1;
    ff_workers_run(ctx->workers, read_band, &job, bands);
}

/* ---- matrices -------------------------------------------------------------- */

static ff_mat4 *current(ff_context *ctx)
{
    ff_matrix_stack *s = &ctx->stack[ctx->matrix_mode];
    return &s->m[s->depth];
}

const ff_mat4 *ff_get_matrix(const ff_context *ctx, ff_matrix_mode mode)
{
    const ff_matrix_stack *s = &ctx->stack[mode == FF_PROJECTION];
    return &s->m[s->depth];
}

void ff_matrix_mode_set(ff_context *ctx, ff_matrix_mode mode)
{
    if (mode == FF_MODELVIEW || mode == FF_PROJECTION) ctx->matrix_mode = mode;
}

void ff_load_identity(ff_context *ctx) { ff_mat4_identity(current(ctx)); }

int ff_push_matrix(ff_context *ctx, ff_error *err)
{
    ff_matrix_stack *s = &ctx->stack[ctx->matrix_mode];
    if (s->depth + 1 >= FF_MATRIX_STACK_DEPTH)
        return ff_fail(err, "matrix stack overflow (depth %d)", FF_MATRIX_STACK_DEPTH);
    s->m[s->depth + 1] = s->m[s->depth];
    s->depth++;
    return 0;
}

int ff_pop_matrix(ff_context *ctx, ff_error *err)
{
    ff_matrix_stack *s = &ctx->stack[ctx->matrix_mode];
    if (s->depth == 0)
        return ff_fail(err, "matrix stack underflow");
    s->depth--;
    return 0;
}

void ff_mult_matrix(ff_context *ctx, const float m[16])
{
    ff_mat4 b;
    memcpy(b.m, m, sizeof b.m);
    ff_mat4_mul(current(ctx), current(ctx), &b);
}

void ff_translate(ff_context *ctx, float x, float y, float z)
{
    ff_mat4_translate(current(ctx), x, y, z);
}

void ff_rotate(ff_context *ctx, float degrees, float x, float y, float z)
{
    ff_mat4_rotate(current(ctx), degrees, x, y, z);
}

void ff_scale(ff_context *ctx, float x, float y, float z) { ff_mat4_scale(current(ctx), x, y, z); }

void ff_perspective(ff_context *ctx, double fovy, double aspect, double znear, double zfar)
{
    ff_mat4_perspective(current(ctx), fovy, aspect, znear, zfar);
}

void ff_look_at(ff_context *ctx, double ex, double ey, double ez, double cx, double cy,
                double cz, double ux, double uy, double uz)
{
    ff_mat4_look_at(current(ctx), ex, ey, ez, cx, cy, cz, ux, uy, uz);
}

/* ---- state ------------------------------------------------------------------ */

void ff_enable(ff_context *ctx, ff_cap cap, int on)
{
    on = on != 0;
    switch (cap) {
    case FF_LIGHTING: ctx->lighting = on; break;
    case FF_CULL_FACE: ctx->cull_face = on; break;
    case FF_DEPTH_TEST: ctx->depth_test = on; break;
    case FF_TEXTURE_2D: ctx->texture_2d = on; break;
    case FF_NORMALIZE: ctx->normalize = on; break;
    default:
        if (cap >= FF_LIGHT0 && cap < FF_LIGHT0 + FF_MAX_LIGHTS)
            ctx->light[cap - FF_LIGHT0].enabled = on;
    }
}

void ff_light(ff_context *ctx, int i, ff_param pname, const float *v)
{
    if (i < 0 || i >= FF_MAX_LIGHTS) return;
    ff_light_state *l = &ctx->light[i];
    const ff_mat4 *mv = ff_get_matrix(ctx, FF_MODELVIEW);
    switch (pname) {
    case FF_AMBIENT: memcpy(l->ambient, v, 4 * sizeof *v); break;
    case FF_DIFFUSE: memcpy(l->diffuse, v, 4 * sizeof *v); break;
    case FF_SPECULAR: memcpy(l->specular, v, 4 * sizeof *v); break;
    case FF_POSITION: ff_mat4_apply(mv, v, l->position); break;      /* FF §1 "Lights" */
    case FF_SPOT_DIRECTION: {
        /* The plain upper 3x3 of the modelview, not its inverse transpose. */
        const float *m = mv->m;
        for (int r = 0; r < 3; r++)
            l->spot_direction[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2];
        break;
    }
    case FF_SPOT_EXPONENT: if (v[0] >= 0 && v[0] <= 128) l->spot_exponent = v[0]; break;
    case FF_SPOT_CUTOFF:
        if ((v[0] >= 0 && v[0] <= 90) || v[0] == 180) l->spot_cutoff = v[0];
        break;
    case FF_CONSTANT_ATTENUATION: if (v[0] >= 0) l->attenuation[0] = v[0]; break;
    case FF_LINEAR_ATTENUATION: if (v[0] >= 0) l->attenuation[1] = v[0]; break;
    case FF_QUADRATIC_ATTENUATION: if (v[0] >= 0) l->attenuation[2] = v[0]; break;
    default: break;
    }
}

void ff_light_model_ambient(ff_context *ctx, const float rgba[4])
{
    memcpy(ctx->light_model_ambient, rgba, 4 * sizeof *rgba);
}

void ff_material(ff_context *ctx, ff_param pname, const float *v)
{
    ff_material_state *m = &ctx->material;
    switch (pname) {
    case FF_AMBIENT: memcpy(m->ambient, v, 4 * sizeof *v); break;
    case FF_DIFFUSE: memcpy(m->diffuse, v, 4 * sizeof *v); break;
    case FF_SPECULAR: memcpy(m->specular, v, 4 * sizeof *v); break;
    case FF_EMISSION: memcpy(m->emission, v, 4 * sizeof *v); break;
    case FF_SHININESS: if (v[0] >= 0 && v[0] <= 128) m->shininess = v[0]; break;
    default: break;
    }
}

void ff_color(ff_context *ctx, float r, float g, float b, float a)
{
    set4(ctx->current_color, r, g, b, a);
}

void ff_polygon_mode_set(ff_context *ctx, ff_polygon_mode mode)
{
    if (mode == FF_FILL || mode == FF_LINE) ctx->polygon_mode = mode;
}

/* ---- textures ------------------------------------------------------------------ */

int ff_texture_create(ff_context *ctx, int width, int height, const uint8_t *rgba,
                      unsigned *id, ff_error *err)
{
    if (ctx->texture_count == ctx->texture_cap) {
        unsigned cap = ctx->texture_cap ? 2 * ctx->texture_cap : 8;
        ff_texture **t = realloc(ctx->textures, cap * sizeof *t);
        if (!t) return ff_fail(err, "out of memory for textures");
        ctx->textures = t;
        ctx->texture_cap = cap;
    }
    ff_texture *tex = calloc(1, sizeof *tex);
    if (!tex) return ff_fail(err, "out of memory for a texture");
    if (ff_texture_init(tex, width, height, rgba, err) != 0) {
        free(tex);
        return -1;
    }
    ctx->textures[ctx->texture_count++] = tex;
    *id = ctx->texture_count;
    return 0;
}

void ff_bind_texture(ff_context *ctx, unsigned id)
{
    if (id <= ctx->texture_count) ctx->bound_texture = id;
}

static ff_texture *bound(ff_context *ctx)
{
    return ctx->bound_texture ? ctx->textures[ctx->bound_texture - 1] : NULL;
}

/* A texture's parameters are read when its triangles are drawn, after the
** call that queued them: those are drawn first, with the old ones, as GL
** would have drawn them. */
void ff_tex_wrap(ff_context *ctx, ff_wrap s, ff_wrap t)
{
    ff_texture *tex = bound(ctx);
    if (!tex || (tex->wrap_s == s && tex->wrap_t == t)) return;
    ff_bins_finish(ctx);
    tex->wrap_s = s;
    tex->wrap_t = t;
}

void ff_tex_filter(ff_context *ctx, ff_filter min, ff_filter mag)
{
    ff_texture *tex = bound(ctx);
    if (!tex || mag > FF_LINEAR || (tex->min_filter == min && tex->mag_filter == mag)) return;
    ff_bins_finish(ctx);
    tex->min_filter = min;
    tex->mag_filter = mag;
}

void ff_tex_env_mode(ff_context *ctx, ff_tex_env mode) { ctx->tex_env = mode; }

/* ---- drawing -------------------------------------------------------------------- */

/* Where set-up triangles go: straight into the bins, or into a chunk's own
** buffer when the vertex stage runs on several threads. */
typedef struct tri_sink {
    /* Each chunk's sink is written by the thread doing the chunk, for every
    ** triangle: on a cache line of its own, or the threads would keep
    ** taking the line from each other (false sharing). */
    _Alignas(64) ff_context *ctx;            /* non-NULL: queue into ctx's bins */
    ff_tri *tris;               /* else: append here */
    size_t count, cap;
    int failed;                 /* out of memory in a chunk buffer */
} tri_sink;

/* Where the next set-up triangle is written (NULL when memory runs out),
** and then, if set-up drew it, queuing it. Written in place, not copied
** (see ff_bins_next). */
static ff_tri *sink_next(tri_sink *sink)
{
    if (sink->ctx) return ff_bins_next(sink->ctx);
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

static void sink_queue(tri_sink *sink)
{
    if (sink->ctx) ff_bins_queue(sink->ctx);
    else sink->count++;
}

static void setup_and_emit(const ff_vertex_state *vs, const ff_clipvert *a, const ff_clipvert *b,
                           const ff_clipvert *c, tri_sink *sink)
{
    ff_tri *tri = sink_next(sink);
    if (tri && ff_setup_triangle(&vs->raster, a, b, c, tri)) sink_queue(sink);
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
/* Its size, FF_VERTEX_CACHE_SIZE, is in internal.h. A small draw call
** already reduced to distinct vertices (draw_index.c) needs no hashing: its
** index gives each vertex's slot. */
#define VERTEX_CACHE_SIZE FF_VERTEX_CACHE_SIZE

typedef struct vertex_cache {
    uint32_t key[VERTEX_CACHE_SIZE][8];
    ff_clipvert out[VERTEX_CACHE_SIZE];
    ff_window_vertex win[VERTEX_CACHE_SIZE];    /* set if code is 0 (inside the view) */
    unsigned char code[VERTEX_CACHE_SIZE];      /* ff_clip_outcode of out */
    unsigned char valid[VERTEX_CACHE_SIZE];     /* out->clip and code are set */
    unsigned char shaded[VERTEX_CACHE_SIZE];    /* so are out->color and out->tex */
} vertex_cache;

/* The inputs of one draw call: vertex j is element j of the arrays, or,
** for an indexed draw call, element index[j] of its distinct vertices. */
typedef struct vertex_input {
    const float *pos, *nrm, *uv;
    const ff_vertex_index *index;
    unsigned distinct;          /* indexed: how many distinct vertices (slots) */
} vertex_input;

/* Marks empty the cache slots the draw call can use: an indexed one's
** distinct vertices, or the slots the hashed path keys into. */
static void vertex_cache_reset(vertex_cache *cache, const vertex_input *in)
{
    memset(cache->valid, 0, in->index ? in->distinct : FF_VERTEX_HASH_SLOTS);
}

/* An indexed draw call's inputs: its distinct vertices. */
static vertex_input indexed_input(const ff_indexed_draw *d)
{
    return (vertex_input){ d->pos, d->has_nrm ? d->nrm : NULL, d->has_uv ? d->uv : NULL, d->index,
                           d->distinct };
}

static inline size_t input_element(const vertex_input *in, size_t j)
{
    return in->index ? in->index[j] : j;
}

/* The position half of the vertex stage for the vertex at pos: its clip
** position into out, its window position into win if it is inside the view;
** returns its outcode. */
static unsigned vertex_position(const ff_vertex_state *vs, const float *pos, ff_clipvert *out,
                                ff_window_vertex *win)
{
    ff_vertex_position(vs, pos, out->clip);
    const unsigned code = ff_clip_outcode(out->clip);
    if (code == 0) ff_setup_vertex(&vs->raster, out, win);
    return code;
}

/* Fills cache slot s from the vertex at pos: clip position, outcode, window
** position; colour and texture coordinates still to come (shade3). */
static void fill_slot(vertex_cache *cache, const ff_vertex_state *vs, const float *pos, unsigned s)
{
    cache->code[s] = (unsigned char)vertex_position(vs, pos, &cache->out[s], &cache->win[s]);
    cache->valid[s] = 1;
    cache->shaded[s] = 0;
}

/* Makes the cache slot of vertex j hold its clip position, outcode and (if
** inside the view) window position, computing them on a miss; returns the
** slot. The results are used where they lie, not copied out: copies of
** freshly written records cost store-forwarding stalls. */
static unsigned vertex_position_cached(vertex_cache *cache, const ff_vertex_state *vs,
                                       const vertex_input *in, size_t j)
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
static inline void tri_vertex_at(vertex_cache *cache, unsigned s, tri_vertices *tv, int k)
{
    tv->slot[k] = s;
    tv->cv[k] = &cache->out[s];
    tv->win[k] = &cache->win[s];
    tv->code[k] = cache->code[s];
}

/* Indexed: each distinct vertex has its own slot, so vertices that share
** one are equal, and nothing needs making again. */
static inline void positions3_indexed(vertex_cache *cache, const ff_vertex_state *vs,
                                      const vertex_input *in, size_t t, tri_vertices *tv)
{
    for (int k = 0; k < 3; k++) {
        const unsigned s = in->index[3 * t + (size_t)k];
        if (!cache->valid[s]) fill_slot(cache, vs, in->pos + 3 * (size_t)s, s);
        tri_vertex_at(cache, s, tv, k);
    }
}

static void positions3_hashed(vertex_cache *cache, const ff_vertex_state *vs,
                              const vertex_input *in, size_t t, tri_vertices *tv)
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

static inline void positions3(vertex_cache *cache, const ff_vertex_state *vs, const vertex_input *in,
                              size_t t, tri_vertices *tv)
{
    if (in->index) positions3_indexed(cache, vs, in, t, tv);
    else positions3_hashed(cache, vs, in, t, tv);
}

/* Colour and texture coordinates for the three vertices, computed unless
** the cache has them. */
static void shade3(vertex_cache *cache, const ff_vertex_state *vs, const vertex_input *in,
                   size_t t, tri_vertices *tv)
{
    for (int k = 0; k < 3; k++) {
        const unsigned s = tv->slot[k];
        const int cached = tv->cv[k] == &cache->out[s];     /* not the triangle's own copy */
        if (cached && cache->shaded[s]) continue;
        const size_t j = input_element(in, 3 * t + (size_t)k);
        ff_vertex_shade(vs, in->pos + 3 * j, in->nrm ? in->nrm + 3 * j : NULL,
                        in->uv ? in->uv + 2 * j : NULL, tv->cv[k]);
        if (cached) cache->shaded[s] = 1;
    }
}

/* Triangles [first, last) of a draw call through the vertex stage, clipping
** and set-up (polygons filled). */
static void process_triangles(const ff_vertex_state *vs, size_t first, size_t last,
                              const vertex_input in, tri_sink *sink)
{
    vertex_cache cache;
    vertex_cache_reset(&cache, &in);
    for (size_t t = first; t < last; t++) {
        tri_vertices tv;
        positions3(&cache, vs, &in, t, &tv);
        const unsigned *code = tv.code;
        const unsigned outside_any = code[0] | code[1] | code[2];
        /* What ff_clip_triangle_coded decides from the outcodes alone. */
        if ((outside_any & FF_CLIP_NAN) || (code[0] & code[1] & code[2])) continue;
        if (!outside_any) {
            /* Wholly inside: set-up's first half decides before lighting. */
            ff_tri *tri = sink_next(sink);
            ff_setup_geometry g;
            if (!tri || !ff_setup_coverage(&vs->raster, tv.win[0], tv.win[1], tv.win[2], tri, &g))
                continue;
            shade3(&cache, vs, &in, t, &tv);
            ff_setup_attributes(&g, tv.cv[0], tv.cv[1], tv.cv[2], tri);
            sink_queue(sink);
            continue;
        }
        shade3(&cache, vs, &in, t, &tv);
        const ff_clipvert *v[3] = { tv.cv[0], tv.cv[1], tv.cv[2] };
        ff_clipvert poly[FF_CLIP_MAX_VERTS];
        const int n = ff_clip_triangle_coded(v, code, poly);
        /* The clipped polygon as the fan (p[k-1], p[k], p[0]), Mesa's order with
        ** the last-vertex provoking convention (FF §3 "Output"). */
        for (int k = 2; k < n; k++) setup_and_emit(vs, &poly[k - 1], &poly[k], &poly[0], sink);
    }
}

/* Window-space signed area (x2) of a triangle whose vertices all have w > 0;
** used to cull before drawing polygon edges as lines. */
static float window_area(const ff_context *ctx, const ff_clipvert *v[3])
{
    float p[3][3];
    for (int i = 0; i < 3; i++) ff_window_position(ctx->width, ctx->height, v[i], p[i]);
    return (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
}

/* glPolygonMode(GL_LINE): the triangle's own edges, after culling by its
** facing (edges made by clipping are not drawn). Lines are drawn at once. */
static void draw_triangle_edges(const ff_context *ctx, const ff_clipvert *v[3])
{
    if (ctx->cull_face) {
        if (!(v[0]->clip[3] > 0 && v[1]->clip[3] > 0 && v[2]->clip[3] > 0)) {
            /* Facing of a triangle crossing w = 0: from its clipped part. */
            ff_clipvert poly[FF_CLIP_MAX_VERTS];
            const int n = ff_clip_triangle(v, poly);
            if (n < 3) return;      /* (w <= 0 somewhere: never FF_CLIP_INSIDE) */
            const ff_clipvert *pv[3] = { &poly[0], &poly[1], &poly[2] };
            if (window_area(ctx, pv) <= 0) return;
        } else if (window_area(ctx, v) <= 0) {
            return;
        }
    }
    for (int k = 0; k < 3; k++) {
        ff_clipvert seg[2];
        if (ff_clip_line(v[k], v[(k + 1) % 3], seg)) ff_line_draw(ctx, &seg[0], &seg[1]);
    }
}

/* ---- the vertex stage on several threads ---------------------------------- */

/* Work is cut into chunks of at most CHUNK triangles of one draw call; each
** chunk is set up into its own buffer, and the buffers are queued in chunk
** order, so the bins see exactly the order one thread would have given them. */
enum { CHUNK = 1024, BATCH_TRIANGLES = 16384 };

typedef struct chunk {
    const ff_vertex_state *vs;
    vertex_input in;
    size_t first, last;
} chunk;

typedef struct chunk_job {
    const chunk *chunks;
    tri_sink *sinks;
} chunk_job;

static void run_chunk(void *arg, int item)
{
    const chunk_job *job = arg;
    const chunk *c = &job->chunks[item];
    job->sinks[item].count = 0;
    process_triangles(c->vs, c->first, c->last, c->in, &job->sinks[item]);
}

/* Runs chunks on the pool, a group at a time, and queues their triangles.
** A group is as many chunks as hold about GROUP_TRIANGLES triangles (their
** set-up records wait in the chunks' buffers, a few megabytes): few enough
** to bound the memory, many enough that waking the threads (tens of
** microseconds here) is paid rarely; many small draw calls come as many
** small chunks. */
enum { GROUP_TRIANGLES = 16384, GROUP_CHUNKS_MAX = 256 };

static void free_sinks(ff_context *ctx)
{
    for (int s = 0; s < 2; s++) {
        if (!ctx->sinks[s]) continue;
        for (size_t i = 0; i < GROUP_CHUNKS_MAX; i++) free(ctx->sinks[s][i].tris);
        free(ctx->sinks[s]);
        ctx->sinks[s] = NULL;
    }
}

/* Which of the two sets of chunk buffers comes next, once nothing queued
** refers to it: ctx->sinks[that], or NULL if it cannot be made. The last
** flush that took its triangles may still be being drawn, unless another
** flush has started since (a flush starts only once the one before it is
** done). Made when first used. */
static int next_sinks(ff_context *ctx)
{
    const int s = ctx->sinks_next;
    ctx->sinks_next = !s;
    if (ctx->bins.started == ctx->sinks_flush[s]) ff_workers_wait(ctx->workers);
    if (!ctx->sinks[s] && (ctx->sinks[s] = aligned_alloc(64, GROUP_CHUNKS_MAX * sizeof(tri_sink))))
        memset(ctx->sinks[s], 0, GROUP_CHUNKS_MAX * sizeof(tri_sink));
    return s;
}

static void run_chunks(ff_context *ctx, const chunk *chunks, size_t n)
{
    const size_t group = GROUP_CHUNKS_MAX;
    for (size_t c = 0, m; c < n; c += m) {
        size_t triangles = 0;
        for (m = 0; c + m < n && m < group && triangles < GROUP_TRIANGLES; m++)
            triangles += chunks[c + m].last - chunks[c + m].first;
        /* The buffers are kept for the next group and draw call: allocating
        ** and first touching them again each time cost page faults. */
        const int set = next_sinks(ctx);
        tri_sink *sinks = ctx->sinks[set];
        if (sinks) {
            chunk_job job = { chunks + c, sinks };
            ff_workers_run(ctx->workers, run_chunk, &job, (int)m);
        }
        for (size_t i = 0; i < m; i++) {
            if (!sinks || sinks[i].failed) {
                /* Out of memory for a chunk's buffer: do it here, directly. */
                const chunk *k = &chunks[c + i];
                tri_sink direct = { ctx, NULL, 0, 0, 0 };
                process_triangles(k->vs, k->first, k->last, k->in, &direct);
                if (sinks) sinks[i].failed = 0;
                continue;
            }
            for (size_t k = 0; k < sinks[i].count; k++) ff_bins_queue_ref(ctx, &sinks[i].tris[k]);
        }
        /* Drawn in the background while the next group is made. */
        ff_bins_flush(ctx);
        ctx->sinks_flush[set] = ctx->bins.started;
    }
    /* But not without bound: a group holds about GROUP_TRIANGLES set-up
    ** triangles; buffers grown far past that (chunks of different sizes
    ** over time) are given back, once drawn. */
    size_t held = 0;
    for (int s = 0; s < 2; s++)
        if (ctx->sinks[s])
            for (size_t i = 0; i < group; i++) held += ctx->sinks[s][i].cap;
    if (held > 8 * GROUP_TRIANGLES) {
        ff_bins_finish(ctx);
        free_sinks(ctx);
    }
}

/* Small draw calls wait here with everything they need (GL reads a draw
** call's arrays during the call, so they are copied), until enough work has
** gathered to be worth the threads. */
typedef struct pending_draw {
    ff_vertex_state vs;
    size_t triangles;
    /* An indexed draw call refers to its entry in ctx->draw_index, held
    ** until the batch is run; any other's arrays are copied. */
    const ff_indexed_draw *indexed;
    size_t pos, nrm, uv;        /* offsets of the copies in the batch's arena; NONE: absent */
} pending_draw;

#define NONE ((size_t)-1)

struct ff_draw_batch {
    pending_draw *draws;
    size_t count, cap, triangles;
    /* The copied arrays, one after another in one buffer that is kept from
    ** batch to batch (a malloc and a free per array cost more than the
    ** copy). Offsets, not pointers: the buffer moves when it grows. */
    float *arena;
    size_t used, room;
};

void ff_draws_free(ff_context *ctx)
{
    free_sinks(ctx);
    ff_draw_index_free(&ctx->draw_index);
    if (!ctx->batch) return;
    free(ctx->batch->draws);
    free(ctx->batch->arena);
    free(ctx->batch);
    ctx->batch = NULL;
}

void ff_draws_flush(ff_context *ctx)
{
    struct ff_draw_batch *b = ctx->batch;
    if (!b || b->count == 0) return;
    /* Taken out of the context first: queuing may flush the bins, which
    ** comes back here and must find nothing waiting. */
    pending_draw *draws = b->draws;
    const size_t count = b->count, cap = b->cap, room = b->room;
    float *arena = b->arena;
    b->draws = NULL;
    b->arena = NULL;
    b->count = b->cap = b->triangles = b->used = b->room = 0;
    size_t n = 0;
    for (size_t i = 0; i < count; i++) n += (draws[i].triangles + CHUNK - 1) / CHUNK;
    chunk *chunks = malloc((n ? n : 1) * sizeof *chunks);
    for (size_t i = 0, k = 0; i < count; i++) {
        const pending_draw *d = &draws[i];
        const vertex_input in =
            d->indexed ? indexed_input(d->indexed)
                       : (vertex_input){ d->pos == NONE ? NULL : arena + d->pos,
                                         d->nrm == NONE ? NULL : arena + d->nrm,
                                         d->uv == NONE ? NULL : arena + d->uv, NULL, 0 };
        if (!chunks) {
            tri_sink direct = { ctx, NULL, 0, 0, 0 };
            process_triangles(&d->vs, 0, d->triangles, in, &direct);
            continue;
        }
        for (size_t f = 0; f < d->triangles; f += CHUNK)
            chunks[k++] = (chunk){ &d->vs, in, f,
                                   f + CHUNK < d->triangles ? f + CHUNK : d->triangles };
    }
    if (chunks) run_chunks(ctx, chunks, n);
    free(chunks);
    ff_draw_index_release(&ctx->draw_index);
    /* The buffers go back to the batch for the next draw calls. */
    b->draws = draws;
    b->cap = cap;
    b->arena = arena;
    b->room = room;
}

/* Copies n floats to the arena; returns their offset, NONE for no array,
** or -2 (as size_t) when memory runs out. */
#define NO_MEMORY ((size_t)-2)

static size_t arena_copy(struct ff_draw_batch *b, const float *src, size_t n)
{
    if (!src) return NONE;
    if (b->room - b->used < n) {
        size_t room = b->room ? 2 * b->room : 65536;
        while (room - b->used < n) room *= 2;
        float *grown = realloc(b->arena, room * sizeof *grown);
        if (!grown) return NO_MEMORY;
        b->arena = grown;
        b->room = room;
    }
    memcpy(b->arena + b->used, src, n * sizeof *src);
    b->used += n;
    return b->used - n;
}

/* Adds a small draw call to the batch; returns -1 (nothing added) when
** memory runs out, and the caller draws it directly. */
static int defer(ff_context *ctx, const ff_vertex_state *vs, size_t triangles,
                 const ff_indexed_draw *indexed, const float *pos, const float *nrm,
                 const float *uv)
{
    if (!ctx->batch && !(ctx->batch = calloc(1, sizeof *ctx->batch))) return -1;
    struct ff_draw_batch *b = ctx->batch;
    if (b->count == b->cap) {
        const size_t cap = b->cap ? 2 * b->cap : 64;
        pending_draw *grown = realloc(b->draws, cap * sizeof *grown);
        if (!grown) return -1;
        b->draws = grown;
        b->cap = cap;
    }
    const size_t used = b->used;
    pending_draw d = { *vs, triangles, indexed, NONE, NONE, NONE };
    if (!indexed) {
        d.pos = arena_copy(b, pos, 9 * triangles);
        d.nrm = arena_copy(b, nrm, 9 * triangles);
        d.uv = arena_copy(b, uv, 6 * triangles);
    }
    if (d.pos == NO_MEMORY || d.nrm == NO_MEMORY || d.uv == NO_MEMORY) {
        b->used = used;
        return -1;
    }
    b->draws[b->count++] = d;
    b->triangles += triangles;
    if (b->triangles >= BATCH_TRIANGLES) ff_draws_flush(ctx);
    return 0;
}

void ff_draw_triangles(ff_context *ctx, size_t count, const float *pos, const float *nrm,
                       const float *uv)
{
    ff_vertex_state vs;
    ff_vertex_begin(ctx, &vs);
    const size_t triangles = count / 3;
    if (ctx->polygon_mode == FF_LINE) {
        ff_bins_settle(ctx);        /* lines are drawn at once: keep the order */
        vertex_cache cache;
        const vertex_input in = { pos, nrm, uv, NULL, 0 };
        vertex_cache_reset(&cache, &in);
        for (size_t t = 0; t < triangles; t++) {
            tri_vertices tv;
            positions3(&cache, &vs, &in, t, &tv);
            shade3(&cache, &vs, &in, t, &tv);
            const ff_clipvert *v[3] = { tv.cv[0], tv.cv[1], tv.cv[2] };
            draw_triangle_edges(ctx, v);
        }
        return;
    }
    /* A small draw call is drawn from its distinct vertices when it has few
    ** (draw_index.c); with threads, the entry is held until the batch is run. */
    const int small = triangles < 2 * CHUNK;
    const ff_indexed_draw *indexed =
        small ? ff_draw_index_find(&ctx->draw_index, 3 * triangles, pos, nrm, uv, ctx->workers != NULL)
              : NULL;
    const vertex_input in = indexed ? indexed_input(indexed) : (vertex_input){ pos, nrm, uv, NULL, 0 };
    if (!ctx->workers) {
        tri_sink direct = { ctx, NULL, 0, 0, 0 };
        process_triangles(&vs, 0, triangles, in, &direct);
        return;
    }
    if (small && defer(ctx, &vs, triangles, indexed, pos, nrm, uv) == 0) return;
    /* A large draw call: what waits first, then this one in chunks. */
    ff_draws_flush(ctx);
    const size_t n = (triangles + CHUNK - 1) / CHUNK;
    chunk *chunks = malloc((n ? n : 1) * sizeof *chunks);
    if (!chunks) {
        tri_sink direct = { ctx, NULL, 0, 0, 0 };
        process_triangles(&vs, 0, triangles, in, &direct);
        return;
    }
    for (size_t i = 0; i < n; i++)
        chunks[i] = (chunk){ &vs, in, i * CHUNK,
                             (i + 1) * CHUNK < triangles ? (i + 1) * CHUNK : triangles };
    run_chunks(ctx, chunks, n);
    free(chunks);
}

void ff_draw_lines(ff_context *ctx, size_t count, const float *pos, int loop)
{
    ff_bins_settle(ctx);        /* lines are drawn at once: keep the order */
    ff_vertex_state vs;
    ff_vertex_begin(ctx, &vs);
    size_t segments = loop ? (count >= 2 ? count : 0) : count / 2;
    for (size_t i = 0; i < segments; i++) {
        size_t a = loop ? i : 2 * i, b = loop ? (i + 1) % count : 2 * i + 1;
        ff_clipvert va, vb, seg[2];
        ff_vertex_run(&vs, pos + 3 * a, NULL, NULL, &va);
        ff_vertex_run(&vs, pos + 3 * b, NULL, NULL, &vb);
        if (ff_clip_line(&va, &vb, seg)) ff_line_draw(ctx, &seg[0], &seg[1]);
    }
}
