/*
** internal.h: the render context and the records that flow between the
** pipeline's stages (not a public header).
**
**   ff_draw_triangles (context.c; small draw calls batched, see ff_draws_flush)
**     (draw_index.c: a small draw call as distinct vertices and an index)
**     -> vertex.c:   ff_vertex_run      object space -> ff_clipvert
**     -> clip.c:     ff_clip_triangle   ff_clipvert[3] -> polygon of <= 9
**     -> setup.c:    ff_setup_triangle  window space -> ff_tri (self-contained)
**     -> bin.c:      ff_bins_queue      ff_tri -> the 64x64 tiles it touches
**   at a flush (ff_bins_flush), in the background while the caller bins the
**   next triangles into a second set of bins, each tile on one thread (workers.c):
**     (depth_bound.c: a triangle wholly behind what the tile holds is skipped)
**     -> raster.c:   ff_raster_triangle ff_tri x tile rectangle -> 8x8 blocks of 2x2 quads
**     -> fragment.c: ff_fragment_block  quads -> depth test, texels, pixels
** The vertex stage, clipping and set-up of chunks of triangles also run on
** the threads when they are free; results are queued in submission order
** either way.
*/
#ifndef FF_PIPELINE_INTERNAL_H
#define FF_PIPELINE_INTERNAL_H

#include <math.h>
#include <stdint.h>
#include <string.h>
#include "ff.h"
#include "exactmath.h"
#include "vec4.h"

/* ---- state ------------------------------------------------------------- */

typedef struct ff_light_state {
    int enabled;
    float ambient[4], diffuse[4], specular[4];
    float position[4];          /* eye coordinates (MV * P at ff_light time) */
    float spot_direction[3];    /* eye coordinates (M3 * d) */
    float spot_exponent, spot_cutoff;
    float attenuation[3];       /* constant, linear, quadratic */
} ff_light_state;

typedef struct ff_material_state {
    float ambient[4], diffuse[4], specular[4], emission[4];
    float shininess;
} ff_material_state;

typedef struct ff_mip_level {
    int width, height;
    uint8_t *texels;            /* RGBA, rows bottom (t = 0) to top */
} ff_mip_level;

#define FF_MAX_MIP_LEVELS 15    /* 16384 = 2^14 gives 15 levels */

typedef struct ff_texture {
    int level_count;
    ff_mip_level level[FF_MAX_MIP_LEVELS];
    ff_wrap wrap_s, wrap_t;
    ff_filter min_filter, mag_filter;
} ff_texture;

typedef struct ff_matrix_stack {
    int depth;                  /* index of the current matrix */
    ff_mat4 m[FF_MATRIX_STACK_DEPTH];
} ff_matrix_stack;

/* Triangles waiting to be rasterised, sorted into tiles (bin.c). */
#define FF_TILE 64
#define FF_BIN_CAPACITY 16384
/* A tile's cells, the unit of its lazy clear: 8 x 8 of 8 x 8 pixels, one
** bit each of a uint64_t. */
#define FF_CELL 8
#define FF_CELLS_X (FF_TILE / FF_CELL)
_Static_assert(FF_CELLS_X * FF_CELLS_X == 64, "a tile's cells are the bits of a uint64_t");

typedef struct ff_tile_list {
    const struct ff_tri **tri;  /* in submission order */
    uint32_t count, cap;
} ff_tile_list;

struct ff_tri;
/* One flush's triangles, sorted into tiles. There are two: while one is
** drawn in the background, the caller fills the other (bin.c). */
typedef struct ff_bin_set {
    struct ff_tri *tris;        /* the set's own records (ff_bins_next) */
    size_t own;                 /* of them in use */
    size_t count;               /* triangles queued, own and referenced */
    ff_tile_list *tiles;
    uint64_t *used;             /* the tiles its flush draws, (~count << 32) | tile */
    int used_count;
} ff_bin_set;

struct ff_flush_job;
typedef struct ff_bins {
    ff_bin_set set[2];
    int filling;                /* set[filling] takes new triangles */
    struct ff_flush_job *job;   /* per set: what drawing it works from (bin.c) */
    unsigned long started;      /* flushes started in the background so far */
    int tiles_x, tiles_y;
    /* A clear is not done at once: every cell (8 x 8 pixels, FF_CELL) of
    ** every tile is marked stale, holding the clear colour and depth 1 in
    ** effect but not in the buffers. A flush clears only the stale cells it
    ** draws in (each by the thread that has the tile, just before it draws
    ** there: ff_bins_clear_cells); the read-back makes a stale cell's pixels
    ** from clear_rgba without reading the buffer. Most of a frame of the
    ** Solar System is never drawn in, nor most of the tiles it draws in. */
    uint64_t *stale;            /* per tile: bit FF_CELLS_X * cy + cx, cell (cx, cy) */
    int any_stale;
    uint32_t clear_rgba;
    /* Per tile: an upper bound of its stored depths, and the whole blocks
    ** depth-tested and written in it since the bound was made
    ** (depth_bound.c). Each is touched only by the thread that has the tile. */
    uint32_t *depth_max;
    uint32_t *blocks_written;
    unsigned char *rows_in_flight;  /* per tile row, for ff_read_rgb */
} ff_bins;

/* The vertex cache's slots (context.c): a power of two. An indexed draw
** call (draw_index.c) gives each of its distinct vertices a slot of its
** own, so it may have this many; the hashed path keys vertices into the
** first FF_VERTEX_HASH_SLOTS only, which keeps the slots it touches (31 KB)
** in the first-level cache. make test also builds the renderer with 2
** (-DFF_VERTEX_CACHE_SIZE=2), where vertices of one triangle keep meeting in
** a slot and no draw call is indexed, and checks the golden frames again. */
#ifndef FF_VERTEX_CACHE_SIZE
#define FF_VERTEX_CACHE_SIZE 1024
#endif
#define FF_VERTEX_HASH_SLOTS (FF_VERTEX_CACHE_SIZE < 256 ? FF_VERTEX_CACHE_SIZE : 256)

/* A distinct vertex's number in an indexed draw call: its cache slot. */
typedef uint16_t ff_vertex_index;

/* A float's bits: what the vertex cache and the draw index key a vertex by
** (so that -0 and +0, or two NaNs, are different vertices). */
static inline uint32_t ff_float_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

/* A small draw call reduced to its distinct vertices and an index
** (draw_index.c). Made once per content and kept for the next draw calls
** with the same content. */
#define FF_DRAW_INDEX_MAX_VERTICES 6144
#define FF_DRAW_INDEX_ENTRIES 8

typedef struct ff_indexed_draw {
    /* What it was made from, compared in full on every use. */
    size_t count;                       /* vertices */
    int has_nrm, has_uv;
    float *content;                     /* positions, then normals, then texture coordinates */
    size_t content_cap;
    /* What it was made into: distinct = 0 when there are too many. */
    unsigned distinct;
    float pos[3 * FF_VERTEX_CACHE_SIZE], nrm[3 * FF_VERTEX_CACHE_SIZE];
    float uv[2 * FF_VERTEX_CACHE_SIZE];
    ff_vertex_index *index;             /* each vertex's distinct one */
    size_t index_cap;
    int held;                           /* a waiting draw call refers to it */
    uint64_t used;                      /* when last found, for replacing the oldest */
} ff_indexed_draw;

typedef struct ff_draw_index {
    ff_indexed_draw entry[FF_DRAW_INDEX_ENTRIES];
    uint64_t clock;
} ff_draw_index;

/* The indexed form of the draw call (count vertices; nrm and uv may be NULL),
** made now if its content has not been seen lately; NULL when it is not
** indexed (too many vertices or distinct ones, out of memory, or every entry
** held). With hold, the entry is kept unchanged until ff_draw_index_release. */
const ff_indexed_draw *ff_draw_index_find(ff_draw_index *di, size_t count, const float *pos,
                                          const float *nrm, const float *uv, int hold);
void ff_draw_index_release(ff_draw_index *di);
void ff_draw_index_free(ff_draw_index *di);

struct ff_workers;
struct ff_draw_batch;

struct ff_context {
    int width, height;
    int threads;                /* besides the caller's (ff_set_threads) */
    struct ff_workers *workers; /* NULL with none */
    struct ff_draw_batch *batch;/* small draw calls waiting for their vertex stage */
    /* The chunks' set-up buffers, kept between groups: two, used in turn,
    ** as the bins may still refer to the last group's while it is drawn;
    ** sinks_flush[i] is the value of bins.started after the last group
    ** queued from sinks[i] (context.c, run_chunks). */
    struct tri_sink *sinks[2];
    unsigned long sinks_flush[2];
    int sinks_next;
    ff_draw_index draw_index;   /* small draw calls seen lately, as distinct vertices */
    ff_bins bins;
    uint32_t *color;            /* RGBA8 (R in the low byte), rows top to bottom */
    uint32_t *depth;            /* 24-bit depth values, rows top to bottom */
    float clear_color[4];

    ff_matrix_stack stack[2];   /* FF_MODELVIEW, FF_PROJECTION */
    ff_matrix_mode matrix_mode;

    int lighting, cull_face, depth_test, texture_2d, normalize;
    ff_light_state light[FF_MAX_LIGHTS];
    float light_model_ambient[4];
    ff_material_state material;
    float current_color[4];
    ff_polygon_mode polygon_mode;

    ff_texture **textures;      /* id i is textures[i - 1] */
    unsigned texture_count, texture_cap;
    unsigned bound_texture;     /* 0: none */
    ff_tex_env tex_env;
    int wide;                   /* the fragment stage's two-quad path (FF_WIDE) */
};

/* ---- vertex stage (vertex.c, light.c) ------------------------------------ */

/* A vertex after transformation and lighting: what clipping interpolates. */
typedef struct ff_clipvert {
    float clip[4];              /* clip-space position */
    float color[4];             /* RGBA in [0,1] */
    float tex[2];               /* s, t */
} ff_clipvert;

/* A light as the lighting equation uses it, with what is the same for every
** vertex worked out once per draw call (the same arithmetic, the same bits). */
typedef struct ff_light_prep {
    int positional;             /* w != 0 */
    float position[3];          /* eye space, divided by w (positional) */
    float direction[3];         /* unit vector towards the light (directional) */
    int spot;                   /* cutoff != 180 */
    float spot_dir[3];          /* unit spot direction */
    float cos_cutoff, spot_exponent;
    float attenuation[3];
    float ambient[4], diffuse[4], specular[4];
    int specular_lit;           /* some material x light specular product != 0 */
} ff_light_prep;

/* What set-up takes from the context, captured with the draw call. */
typedef struct ff_raster_state {
    int width, height;
    int cull_face, depth_test;
    const struct ff_texture *texture;   /* NULL: untextured */
    ff_tex_env tex_env;
} ff_raster_state;

/* Everything the vertex stage and set-up need for one draw call, computed
** once: nothing refers back to the context, so a draw call can be
** processed later, on any thread. */
typedef struct ff_vertex_state {
    ff_raster_state raster;
    ff_mat4 modelview, mvp;     /* mvp = projection * modelview, in float */
    float normal_matrix[9];
    int lighting, normalize;
    float current_color[4];
    ff_material_state material;
    float light_model_ambient[4];
    int light_count;            /* enabled lights, in index order */
    ff_light_prep light[FF_MAX_LIGHTS];
} ff_vertex_state;

void ff_vertex_begin(const ff_context *ctx, ff_vertex_state *vs);
void ff_vertex_run(const ff_vertex_state *vs, const float pos[3], const float *nrm,
                   const float *uv, ff_clipvert *out);
/* ff_vertex_run in two parts: the clip position, and the rest of the
** ff_clipvert (colour, lit or not, and texture coordinates). */
void ff_vertex_position(const ff_vertex_state *vs, const float pos[3], float clip[4]);
void ff_vertex_shade(const ff_vertex_state *vs, const float pos[3], const float *nrm,
                     const float *uv, ff_clipvert *out);

/* Fills the lights and material of vs from the context (light.c). */
void ff_light_begin(const ff_context *ctx, ff_vertex_state *vs);

/* The GL lighting equation (FF §2) at eye position `eye` with unit (or, with
** normalisation off, as-transformed) normal `n`; writes clamped RGBA. */
void ff_light_vertex(const ff_vertex_state *vs, const float eye[3], const float n[3],
                     float rgba[4]);

/* ---- clipping (clip.c) ------------------------------------------------------ */

#define FF_CLIP_MAX_VERTS 9     /* a triangle cut by 6 planes */

/* Clips a triangle; returns the vertex count of the polygon left (0, or 3 to
** 9), in the triangle's winding. Returns FF_CLIP_INSIDE, with out untouched,
** when the triangle lies wholly inside and needs no clipping. */
#define FF_CLIP_INSIDE (-1)
int ff_clip_triangle(const ff_clipvert *in[3], ff_clipvert out[FF_CLIP_MAX_VERTS]);

/* A vertex's outcode: bit p set when it is outside plane p (Mesa's order),
** FF_CLIP_NAN when a distance is NaN. ff_clip_triangle_coded is
** ff_clip_triangle given the three outcodes already (the vertex cache keeps
** them with each vertex, so a shared vertex is tested once). */
#define FF_CLIP_NAN 0x40u
unsigned ff_clip_outcode(const float clip[4]);
int ff_clip_triangle_coded(const ff_clipvert *in[3], const unsigned code[3],
                           ff_clipvert out[FF_CLIP_MAX_VERTS]);

/* Clips a segment; returns 0 if nothing is left, else writes both ends. */
int ff_clip_line(const ff_clipvert *a, const ff_clipvert *b, ff_clipvert out[2]);

/* ---- triangle set-up (setup.c) ---------------------------------------------- */

/* An attribute plane: value(fx, fy) = v0 + dx * fx + dy * fy at the centre of
** framebuffer pixel (fx, fy) (rows from the top), as llvmpipe's planes. */
typedef struct ff_plane {
    float v0, dx, dy;
} ff_plane;

enum { FF_ATTR_Q, FF_ATTR_R, FF_ATTR_G, FF_ATTR_B, FF_ATTR_A, FF_ATTR_S, FF_ATTR_T,
       FF_ATTR_COUNT };

/* A set-up triangle: a self-contained record that a rasteriser for any
** rectangle of the framebuffer (a tile) can consume on its own. Coordinates
** are in framebuffer pixels with rows counted from the top (fy), the layout
** of the colour and depth buffers; the flip from GL's bottom-up rows is done
** once, here in set-up. */
typedef struct ff_tri {
    int x0, y0, x1, y1;         /* pixel bounding box, [x0, x1) x [y0, y1) */
    /* Edge k: E_k(fx, fy) = ex[k] * fx + ey[k] * fy + e0[k]; a pixel is
    ** covered iff E_k >= 0 for all three (the fill rule's ties are folded
    ** into e0). Exact in int64. */
    int64_t ex[3], ey[3], e0[3];
    /* Perspective-correct attributes: planes of q = 1/w and of a * q. */
    ff_plane attr[FF_ATTR_COUNT];
    ff_plane z;                 /* screen-linear window depth */
    const ff_texture *texture;  /* NULL: untextured */
    ff_tex_env tex_env;
    int depth_test;
} ff_tri;

/* Divides, maps to the window, snaps, culls, and fills `tri`. Returns 0 if
** nothing is to be drawn (zero area after snapping, culled, or outside). */
int ff_setup_triangle(const ff_raster_state *rs, const ff_clipvert *v0, const ff_clipvert *v1,
                      const ff_clipvert *v2, ff_tri *tri);

/* ff_setup_triangle in two halves. The first looks at the window positions
** only (ff_setup_vertex): it decides whether anything is drawn and fills all of `tri` but the
** colour and texture planes, which the second adds from the vertices'
** colours and texture coordinates. So the vertex stage can leave lighting
** out for the many triangles that are culled or cover no pixel centre
** (context.c); the result is the same record. */
typedef struct ff_setup_geometry {
    float geo[7];               /* dx01, dy01, dx20, dy20, x0c, y0c, 1/area */
    float q[3];                 /* 1/w of the vertices, in drawing order */
    int order[3];               /* the drawing order (the winding of a back face swapped) */
} ff_setup_geometry;

/* A vertex as set-up's first half needs it: its framebuffer position (x,
** y down from the top row, depth), q = 1/w, and x and y snapped to 1/256
** pixel (FF §4); ok = 0 when it cannot be snapped (NaN, or far outside,
** which clipping rules out). A function of the clip position alone, so the
** vertex cache keeps it too. */
typedef struct ff_window_vertex {
    float win[3];
    float q;
    int64_t X, Y;
    int ok;
} ff_window_vertex;

void ff_setup_vertex(const ff_raster_state *rs, const ff_clipvert *v, ff_window_vertex *out);
int ff_setup_coverage(const ff_raster_state *rs, const ff_window_vertex *w0,
                      const ff_window_vertex *w1, const ff_window_vertex *w2, ff_tri *tri,
                      ff_setup_geometry *g);
void ff_setup_attributes(const ff_setup_geometry *g, const ff_clipvert *v0, const ff_clipvert *v1,
                         const ff_clipvert *v2, ff_tri *tri);

/* Window-space (GL orientation) position of a clipped vertex in a
** width x height viewport: FF §4. */
void ff_window_position(int width, int height, const ff_clipvert *v, float out[3]);
/* The same with y counted down from the top row (the framebuffer's rows). */
void ff_framebuffer_position(int width, int height, const ff_clipvert *v, float out[3]);

/* ---- deferred draw calls (context.c) --------------------------------------------- */

/* Runs the vertex stage of the small draw calls waiting in the batch, on
** every thread, and queues their triangles in order. ff_bins_flush calls it
** first, so nothing waits past a flush. */
void ff_draws_flush(ff_context *ctx);
void ff_draws_free(ff_context *ctx);

/* ---- binning (bin.c) ----------------------------------------------------------- */

int ff_bins_init(ff_bins *b, int width, int height);
void ff_bins_free(ff_bins *b);
/* Queues a set-up triangle in two steps, so that set-up writes the record
** in place (a copy of a record just written costs store-forwarding stalls):
** the slot for the next triangle (flushing first when the queue is full),
** then queuing what was written there; a slot not queued is simply reused. */
ff_tri *ff_bins_next(ff_context *ctx);
void ff_bins_queue(ff_context *ctx);
/* Queues a triangle by reference, not copied: the caller keeps it
** unchanged until it is drawn: until the flush after the one that took it
** has started (bins.started grows), or ff_workers_wait (the vertex stage's
** chunk buffers, context.c). */
void ff_bins_queue_ref(ff_context *ctx, const ff_tri *tri);
/* Rasterises everything queued (a stale cell cleared just before it is
** drawn in), tiles on the context's threads, in the background: returns
** once the flush before it is done and this one has started. */
void ff_bins_flush(ff_context *ctx);
/* ff_bins_flush, and waits until everything queued is drawn: before the
** pixels are read, or anything a queued triangle refers to changes. */
void ff_bins_finish(ff_context *ctx);
/* Per tile row, 1 if the flush last started (which may still be being
** drawn) draws in it, 0 if its pixels are final until the next flush
** starts; held in ff_bins until the next call. */
const unsigned char *ff_bins_rows_in_flight(ff_context *ctx);
/* Clears every pixel to rgba and depth 1 after what is queued is drawn:
** lazily, by marking every cell of every tile stale (ff_bins). */
void ff_bins_clear(ff_context *ctx, uint32_t rgba);
/* ff_bins_finish, and the buffers made to hold every pixel's colour and depth
** (stale cells cleared): before drawing into them directly (lines). */
void ff_bins_settle(ff_context *ctx);
/* Those of `cells` (bits as in ff_bins's stale) of t's tile that are stale
** cleared, by the thread drawing the tile, before it draws there. */
struct ff_fragment_target;
void ff_bins_clear_cells(struct ff_fragment_target *t, uint64_t cells);

/* ---- rasterisation (raster.c) ----------------------------------------------- */

/* The framebuffer rectangle a rasteriser may touch, [x0,x1) x [y0,y1) in
** framebuffer pixels (rows from the top). x0 and y0 are even. */
typedef struct ff_rect {
    int x0, y0, x1, y1;
} ff_rect;

/* Coverage is handed on a block of 8x8 pixels at a time: (bx, by) is the
** block's top-left pixel (both even), and bit 4 q + k of `covered` is pixel
** k of quad q, with q = 4 * row + column of the 2x2 quad in the block and k
** in the order top-left, top-right, bottom-left, bottom-right. Called only
** for blocks with at least one covered pixel. One call per block lets the
** fragment stage work out what is the same for all its quads once. */
typedef void (*ff_block_fn)(void *user, const ff_tri *tri, int bx, int by, uint64_t covered);

#define FF_QUAD_MASK(covered, q) ((unsigned)((covered) >> (4 * (q))) & 0xFu)

/* One row of four quads in that layout (16 bits) from its two rows of eight
** pixels, upper and lower (bit i: column i): pixels 2c and 2c + 1 of the
** upper row are quad c's top-left and top-right, of the lower its bottom. */
static inline unsigned ff_quad_row(unsigned upper, unsigned lower)
{
    if (((upper | lower) & 0xFFu) == 0) return 0;              /* the usual cases first */
    if ((upper & lower & 0xFFu) == 0xFFu) return 0xFFFFu;
    unsigned row = 0;
    for (int c = 0; c < 4; c++)
        row |= ((upper >> (2 * c) & 3u) | (lower >> (2 * c) & 3u) << 2) << (4 * c);
    return row;
}

void ff_raster_triangle(const ff_tri *tri, const ff_rect *rect, ff_block_fn fn, void *user);

/* ---- fragments (fragment.c, texture.c) ---------------------------------------- */

typedef struct ff_fragment_target {
    int width, height;
    uint32_t *color, *depth;
    /* The tile drawn: its stale cells (ff_bins; 0 when none can be), a copy
    ** kept here while the tile is drawn and stored back after (the masks
    ** of neighbouring tiles, drawn by other threads, share a cache line),
    ** and its top-left pixel. */
    uint64_t stale;
    int tile_x0, tile_y0;
    uint32_t clear_rgba;
    /* Whole 8x8 blocks depth-tested at once with some pixel written:
    ** counted for the tile's depth bound (depth_bound.c). */
    uint32_t blocks_written;
    int wide;                   /* shade two quads at once (AVX2; FF_WIDE) */
} ff_fragment_target;

/* The ff_block_fn that shades and writes pixels into an ff_fragment_target. */
void ff_fragment_block(void *target, const ff_tri *tri, int bx, int by, uint64_t covered);

/* Texture sampling for one 2x2 quad: s and t at the four pixel centres
** (lanes as in a quad: top-left, top-right, bottom-left, bottom-right; all
** four are used for the level of detail); returns the RGBA8 result of each
** pixel in mask, packed as in the colour buffer (R in the low byte), and 0
** for the others. */
v4u ff_texture_sample_quad(const ff_texture *tex, v4f s, v4f t, unsigned mask);

/* Two quads at once on processors with AVX2 (FF_WIDE builds): fragment.c
** takes this path when the context's `wide` is set (ff_context_create sets
** it where the processor has AVX2, unless FF_SIMD=sse2 is in the
** environment). The same bytes as the quad-by-quad path, so a frame does not
** depend on the processor; make test checks the golden frames both ways. */
#if defined(__SSE2__) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define FF_WIDE 1
#else
#define FF_WIDE 0
#endif
#if FF_WIDE
/* ff_texture_sample_quad of quad a (s[0..3], t[0..3]) into out[0..3] and
** of quad b (s[4..7], t[4..7]) into out[4..7]. */
void ff_texture_sample_quads2(const ff_texture *tex, const float s[8], const float t[8],
                              unsigned mask_a, unsigned mask_b, uint32_t out[8]);
#endif

/* Builds level 0 (copied) and the mipmap chain. */
int ff_texture_init(ff_texture *tex, int width, int height, const uint8_t *rgba,
                    ff_error *err);
void ff_texture_release(ff_texture *tex);

/* ---- skipping hidden triangles (depth_bound.c) ------------------------------------ */

/* A value no pixel (x, y) with x0 <= x < x1, y0 <= y < y1 gets below as its
** stored depth (24 bits) from the depth plane z. With GL_LESS, a triangle
** whose bound is at or above every stored depth there draws nothing. */
uint32_t ff_depth_lower_bound(const ff_plane *z, int x0, int y0, int x1, int y1);
/* The largest stored depth in the rectangle r of a buffer `width` wide. */
uint32_t ff_depth_max(const uint32_t *depth, int width, const ff_rect *r);

/* ---- lines (line.c) ------------------------------------------------------------- */

void ff_line_draw(const ff_context *ctx, const ff_clipvert *a, const ff_clipvert *b);

/* ---- colour conversion (FF §7) ------------------------------------------------- */

/* 255 c rounded half to even, after clamping to [0,1] (NaN gives 0). */
static inline uint32_t ff_unorm8(float c)
{
    c = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
    return (uint32_t)ff_rint_small(c * 255.0f);
}

#endif
