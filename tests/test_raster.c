/*
** test_raster.c: coverage (fill rule, exactly-once on shared edges, tiling),
** degenerate triangles, perspective-correct interpolation against the
** analytic value, and depth ordering (doc/pipeline.md §4 and §5).
*/
#define _DEFAULT_SOURCE
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "pipeline/context.h"
#include "pipeline/clip.h"
#include "pipeline/fragment.h"
#include "pipeline/raster.h"
#include "pipeline/setup.h"
#include "pipeline/depth_bound.h"

enum { W = 32, H = 32 };

static ff_context *ctx;
static int counts[W * H];

static int setup(void **state)
{
    (void)state;
    ff_error err;
    return ff_context_create(&ctx, W, H, &err);
}

static int teardown(void **state)
{
    (void)state;
    ff_context_destroy(ctx);
    return 0;
}

/* A clip-space vertex that lands on window position (x, y), y up. */
static ff_clipvert at(float x, float y)
{
    ff_clipvert v;
    memset(&v, 0, sizeof v);
    v.clip[0] = (x - W / 2.0f) / (W / 2.0f);
    v.clip[1] = (y - H / 2.0f) / (H / 2.0f);
    v.clip[3] = 1;
    return v;
}

static void count_block(void *user, const ff_tri *tri, int bx, int by, uint64_t covered)
{
    (void)user;
    (void)tri;
    assert_true(covered != 0);
    for (int q = 0; q < 16; q++)
        for (int k = 0; k < 4; k++)
            if (FF_QUAD_MASK(covered, q) & (1u << k))
                counts[(by + 2 * (q / 4) + (k >> 1)) * W + bx + 2 * (q % 4) + (k & 1)]++;
}

/* Rasterises the window-space triangle into counts; returns its pixels. */
static int raster(float x0, float y0, float x1, float y1, float x2, float y2)
{
    ff_clipvert a = at(x0, y0), b = at(x1, y1), c = at(x2, y2);
    ff_tri tri;
    ff_vertex_state vs;
    ff__state_snapshot(ctx, &vs);
    if (!ff__setup_triangle(&vs.raster, &a, &b, &c, &tri)) return 0;
    int before = 0, after = 0;
    for (int i = 0; i < W * H; i++) before += counts[i];
    ff_rect all = { 0, 0, W, H };
    ff__raster_triangle(&tri, &all, count_block, NULL);
    for (int i = 0; i < W * H; i++) after += counts[i];
    return after - before;
}

/* Count at GL pixel (i, j), row j from the bottom. */
static int count_at(int i, int j) { return counts[(H - 1 - j) * W + i]; }

static void test_square_ties(void **state)
{
    (void)state;
    /* doc/pipeline.md §4, measured on llvmpipe: the square [1.5, 5.5]^2 as
    ** two triangles covers x, y = 1..4,
    ** each pixel once: left and bottom edges in, right and top out. */
    memset(counts, 0, sizeof counts);
    raster(1.5f, 1.5f, 5.5f, 1.5f, 5.5f, 5.5f);
    raster(1.5f, 1.5f, 5.5f, 5.5f, 1.5f, 5.5f);
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++)
            assert_int_equal(count_at(i, j), (i >= 1 && i <= 4 && j >= 1 && j <= 4) ? 1 : 0);
}

static void test_right_triangle_ties(void **state)
{
    (void)state;
    /* Legs on x = 1.5 and y = 1.5 keep their pixels; the hypotenuse
    ** x + y = 11, which passes through pixel centres, loses them. */
    memset(counts, 0, sizeof counts);
    assert_int_equal(raster(1.5f, 1.5f, 9.5f, 1.5f, 1.5f, 9.5f), 36);
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++)
            assert_int_equal(count_at(i, j), (i >= 1 && j >= 1 && i + j <= 9) ? 1 : 0);
}

static void test_snapping_tie(void **state)
{
    (void)state;
    /* doc/pipeline.md §4, measured on llvmpipe: a left edge at x = 2.5 + d
    ** covers column 2 iff d <= 1/512:
    ** the snapped position rounds half to even. */
    memset(counts, 0, sizeof counts);
    raster(2.5f + 1.0f / 512, 1, 8, 1, 2.5f + 1.0f / 512, 8);
    assert_int_equal(count_at(2, 4), 1);
    memset(counts, 0, sizeof counts);
    raster(2.5f + 1.5f / 512, 1, 8, 1, 2.5f + 1.5f / 512, 8);
    assert_int_equal(count_at(2, 4), 0);
}

static uint32_t lcg(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

static void test_mesh_covers_each_pixel_once(void **state)
{
    (void)state;
    /* A jittered grid that covers more than the window, in both diagonal
    ** orientations: every pixel is drawn exactly once. */
    enum { N = 9 };
    float gx[N + 1][N + 1], gy[N + 1][N + 1];
    uint32_t seed = 12345;
    for (int j = 0; j <= N; j++)
        for (int i = 0; i <= N; i++) {
            float jx = (i > 0 && i < N) ? ((float)(lcg(&seed) % 1000) / 1000.0f - 0.5f) * 2.2f : 0;
            float jy = (j > 0 && j < N) ? ((float)(lcg(&seed) % 1000) / 1000.0f - 0.5f) * 2.2f : 0;
            /* Quarter-pixel positions hit the tie rules often. */
            gx[j][i] = roundf((-2.0f + (float)i * (W + 4.0f) / N + jx) * 4) / 4;
            gy[j][i] = roundf((-2.0f + (float)j * (H + 4.0f) / N + jy) * 4) / 4;
        }
    memset(counts, 0, sizeof counts);
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            const float ax = gx[j][i], ay = gy[j][i], bx = gx[j][i + 1], by = gy[j][i + 1];
            const float cx = gx[j + 1][i + 1], cy = gy[j + 1][i + 1], dx = gx[j + 1][i], dy = gy[j + 1][i];
            if ((i + j) & 1) {
                raster(ax, ay, bx, by, cx, cy);
                raster(ax, ay, cx, cy, dx, dy);
            } else {
                raster(ax, ay, bx, by, dx, dy);
                raster(bx, by, cx, cy, dx, dy);
            }
        }
    for (int p = 0; p < W * H; p++) assert_int_equal(counts[p], 1);
    /* A fan of 13 triangles around an interior point: again once each. */
    memset(counts, 0, sizeof counts);
    const float cx = 13.25f, cy = 17.5f;
    float px[13], py[13];
    for (int k = 0; k < 13; k++) {
        const double a = 2 * M_PI * k / 13;
        px[k] = cx + (float)(40 * cos(a));
        py[k] = cy + (float)(40 * sin(a));
    }
    for (int k = 0; k < 13; k++) raster(cx, cy, px[k], py[k], px[(k + 1) % 13], py[(k + 1) % 13]);
    for (int p = 0; p < W * H; p++) assert_int_equal(counts[p], 1);
}

static void test_tiles_cover_the_same(void **state)
{
    (void)state;
    /* Rasterising in 4 tiles of odd sizes gives exactly the whole. */
    ff_clipvert a = at(-3.3f, 2.1f), b = at(29.7f, 5.9f), c = at(7.1f, 31.4f);
    ff_tri tri;
    ff_vertex_state vs;
    ff__state_snapshot(ctx, &vs);
    assert_int_equal(ff__setup_triangle(&vs.raster, &a, &b, &c, &tri), 1);
    memset(counts, 0, sizeof counts);
    ff_rect all = { 0, 0, W, H };
    ff__raster_triangle(&tri, &all, count_block, NULL);
    int whole[W * H];
    memcpy(whole, counts, sizeof whole);
    memset(counts, 0, sizeof counts);
    const ff_rect tiles[4] = { { 0, 0, 14, 10 }, { 14, 0, W, 10 }, { 0, 10, 14, H }, { 14, 10, W, H } };
    for (int t = 0; t < 4; t++) ff__raster_triangle(&tri, &tiles[t], count_block, NULL);
    assert_memory_equal(whole, counts, sizeof whole);
}

static void test_degenerate_and_tiny(void **state)
{
    (void)state;
    memset(counts, 0, sizeof counts);
    /* Collinear: no area, nothing drawn. */
    assert_int_equal(raster(1, 1, 5, 5, 9, 9), 0);
    /* Sub-pixel, containing no pixel centre. */
    assert_int_equal(raster(3.6f, 3.6f, 3.9f, 3.6f, 3.6f, 3.9f), 0);
    /* Sub-pixel around one centre (4.5, 4.5): exactly that pixel. */
    assert_int_equal(raster(4.3f, 4.3f, 4.8f, 4.4f, 4.4f, 4.8f), 1);
    assert_int_equal(count_at(4, 4), 1);
    /* Clockwise (a back face) is culled when culling is on, and covers the
    ** same pixels as its counter-clockwise twin when it is off. */
    ff_enable(ctx, FF_CULL_FACE, 1);
    assert_int_equal(raster(1, 1, 1, 9, 9, 1), 0);
    ff_enable(ctx, FF_CULL_FACE, 0);
    memset(counts, 0, sizeof counts);
    int cw = raster(1.2f, 1.7f, 1.9f, 9.3f, 9.1f, 1.4f);
    int cw_counts[W * H];
    memcpy(cw_counts, counts, sizeof counts);
    memset(counts, 0, sizeof counts);
    int ccw = raster(1.2f, 1.7f, 9.1f, 1.4f, 1.9f, 9.3f);
    assert_int_equal(cw, ccw);
    assert_memory_equal(cw_counts, counts, sizeof counts);
}

/* ---- through the whole pipeline ------------------------------------------ */

static void look_down_a_floor(ff_context *c, int w, int h)
{
    ff_matrix_mode_set(c, FF_PROJECTION);
    ff_load_identity(c);
    ff_perspective(c, 60, (double)w / h, 1, 100);
    ff_matrix_mode_set(c, FF_MODELVIEW);
    ff_load_identity(c);
}

static void test_perspective_correct(void **state)
{
    (void)state;
    /* A floor y = -1 from z = -2 to z = -10 (eye space), with colour red
    ** = its depth fraction (-z - 2) / 8 at each vertex. Perspective-correct
    ** interpolation gives, at each pixel, the value on the floor point that
    ** the pixel's ray hits; screen-linear interpolation would be off by up
    ** to about 0.3 here. */
    enum { S = 64 };
    ff_context *c;
    ff_error err;
    assert_int_equal(ff_context_create(&c, S, S, &err), 0);
    look_down_a_floor(c, S, S);
    const float pos[] = { -4, -1, -2, 4, -1, -2, 4, -1, -10, -4, -1, -2, 4, -1, -10, -4, -1, -10 };
    float z_of[6];
    for (int i = 0; i < 6; i++) z_of[i] = (-pos[3 * i + 2] - 2) / 8;
    /* Vertex colours through ff_draw_triangles need lighting off and a
    ** per-vertex colour: draw each triangle with the colour in texcoords
    ** instead, read back through a 256x1 ramp texture (nearest, replace). */
    uint8_t ramp[256 * 4];
    for (int i = 0; i < 256; i++) {
        ramp[4 * i] = (uint8_t)i;
        ramp[4 * i + 1] = ramp[4 * i + 2] = 0;
        ramp[4 * i + 3] = 255;
    }
    unsigned id;
    assert_int_equal(ff_texture_create(c, 256, 1, ramp, &id, &err), 0);
    ff_bind_texture(c, id);
    ff_tex_filter(c, FF_NEAREST, FF_NEAREST);
    ff_tex_wrap(c, FF_CLAMP_TO_EDGE, FF_CLAMP_TO_EDGE);
    ff_tex_env_mode(c, FF_REPLACE);
    ff_enable(c, FF_TEXTURE_2D, 1);
    float uv[12];
    for (int i = 0; i < 6; i++) {
        uv[2 * i] = z_of[i];
        uv[2 * i + 1] = 0.5f;
    }
    ff_draw_triangles(c, 6, pos, NULL, uv);
    uint8_t rgb[S * S * 3];
    ff_read_rgb(c, rgb);
    const double g = 1 / tan(M_PI / 6);     /* cot(fovy / 2) */
    int checked = 0;
    double worst = 0;
    for (int fy = 0; fy < S; fy++)
        for (int fx = 0; fx < S; fx++) {
            /* The ray through the pixel centre, in eye space. */
            const double xd = (fx + 0.5) / S * 2 - 1, yd = 1 - (fy + 0.5) / S * 2;
            if (yd >= -0.02) continue;                  /* above the horizon */
            const double t = -1 / (yd / g);             /* ray (xd/g, yd/g, -1) * t hits y = -1 */
            const double z = -t, x = t * xd / g;
            if (-z < 2.05 || -z > 9.95 || fabs(x) > 3.95) continue;     /* off the floor's edge */
            const double expect = (-z - 2) / 8 * 256;   /* texel index, continuous */
            const double got = rgb[3 * (fy * S + fx)];
            const double d = fabs(got + 0.5 - expect);
            if (d > worst) worst = d;
            checked++;
        }
    print_message("perspective: %d pixels, worst |texel - analytic| = %.3f\n", checked, worst);
    assert_true(checked > 500);
    assert_true(worst <= 0.51 + 0.01);      /* nearest texel: within half a texel */
    ff_context_destroy(c);
}

static void test_depth_ordering(void **state)
{
    (void)state;
    ff_context *c;
    ff_error err;
    assert_int_equal(ff_context_create(&c, 8, 8, &err), 0);
    ff_enable(c, FF_DEPTH_TEST, 1);
    /* Identity matrices: positions are clip coordinates, z in [-1, 1]. */
    const float near_tri[] = { -1, -1, -0.5f, 3, -1, -0.5f, -1, 3, -0.5f };
    const float far_tri[] = { -1, -1, 0.5f, 3, -1, 0.5f, -1, 3, 0.5f };
    uint8_t rgb[8 * 8 * 3];
    /* Far then near, and near then far: near wins both ways. */
    ff_color(c, 1, 0, 0, 1);
    ff_draw_triangles(c, 3, far_tri, NULL, NULL);
    ff_color(c, 0, 1, 0, 1);
    ff_draw_triangles(c, 3, near_tri, NULL, NULL);
    ff_read_rgb(c, rgb);
    assert_int_equal(rgb[3 * 27 + 1], 255);
    ff_clear(c);
    ff_color(c, 0, 1, 0, 1);
    ff_draw_triangles(c, 3, near_tri, NULL, NULL);
    ff_color(c, 1, 0, 0, 1);
    ff_draw_triangles(c, 3, far_tri, NULL, NULL);
    ff_read_rgb(c, rgb);
    assert_int_equal(rgb[3 * 27 + 1], 255);
    assert_int_equal(rgb[3 * 27], 0);
    /* The same depth again: GL_LESS keeps the first. */
    ff_color(c, 0, 0, 1, 1);
    ff_draw_triangles(c, 3, near_tri, NULL, NULL);
    ff_read_rgb(c, rgb);
    assert_int_equal(rgb[3 * 27 + 1], 255);
    /* z_w = 1 (on the far plane) fails against the cleared depth 1.0. */
    ff_clear(c);
    const float at_far[] = { -1, -1, 1, 3, -1, 1, -1, 3, 1 };
    ff_draw_triangles(c, 3, at_far, NULL, NULL);
    ff_read_rgb(c, rgb);
    for (int i = 0; i < 8 * 8 * 3; i++) assert_int_equal(rgb[i], 0);
    ff_context_destroy(c);
}

/* A w x h context drawing on `threads` threads besides the caller's. */
static ff_context *threads_context(int w, int h, int threads)
{
    ff_context *c;
    ff_error err;
    assert_int_equal(ff_context_create(&c, w, h, &err), 0);
    ff_set_threads(c, threads);
    return c;
}

/* A clear waits with the queued triangles (bin.c) and must keep its place
** in the order of calls, on any number of threads and tiles. */
static void test_clear_order(void **state)
{
    (void)state;
    for (int threads = 0; threads <= 3; threads += 3) {
        enum { CW = 150, CH = 70 };         /* 3 x 2 tiles, the last ones partial */
        ff_context *c = threads_context(CW, CH, threads);
        static uint8_t rgb[CW * CH * 3];
        const float whole[] = { -1, -1, 0, 3, -1, 0, -1, 3, 0 };
        /* Drawn, then cleared before anything is read: the clear wins. */
        ff_color(c, 1, 0, 0, 1);
        ff_draw_triangles(c, 3, whole, NULL, NULL);
        ff_clear_color(c, 0, 0, 1, 1);
        ff_clear(c);
        ff_read_rgb(c, rgb);
        for (int i = 0; i < CW * CH; i++) assert_int_equal(rgb[3 * i + 2], 255);
        /* Two clears in a row: the second wins; a triangle after it shows. */
        ff_clear_color(c, 1, 1, 1, 1);
        ff_clear(c);
        ff_clear_color(c, 0, 0, 0, 1);
        ff_clear(c);
        ff_color(c, 0, 1, 0, 1);
        const float left[] = { -1, -1, 0, 0, -1, 0, -1, 1, 0 };
        ff_draw_triangles(c, 3, left, NULL, NULL);
        ff_read_rgb(c, rgb);
        int green = 0, black = 0;
        for (int i = 0; i < CW * CH; i++) {
            if (rgb[3 * i] == 0 && rgb[3 * i + 1] == 255 && rgb[3 * i + 2] == 0) green++;
            else if (rgb[3 * i] == 0 && rgb[3 * i + 1] == 0 && rgb[3 * i + 2] == 0) black++;
        }
        assert_int_equal(green + black, CW * CH);
        assert_true(green > CW * CH / 5 && green < CW * CH / 3);     /* a quarter */
        /* The depth buffer is cleared too: the same depth draws again. */
        ff_enable(c, FF_DEPTH_TEST, 1);
        ff_draw_triangles(c, 3, whole, NULL, NULL);
        ff_clear(c);
        ff_color(c, 1, 0, 0, 1);
        ff_draw_triangles(c, 3, whole, NULL, NULL);
        ff_read_rgb(c, rgb);
        for (int i = 0; i < CW * CH; i++) assert_int_equal(rgb[3 * i], 255);
        ff_context_destroy(c);
    }
}

/* A w x h context drawing on `threads` threads with the depth test on. */
static ff_context *depth_context(int w, int h, int threads)
{
    ff_context *c = threads_context(w, h, threads);
    ff_enable(c, FF_DEPTH_TEST, 1);
    return c;
}

/* A clear is lazy (bin.c): tiles never drawn in are read back as the clear
** colour, a tile drawn in is cleared first, and lines, which draw into the
** buffers at once, find every tile cleared. 3 x 2 tiles; on the caller
** alone and with 3 threads. */
static void test_lazy_clear(void **state)
{
    (void)state;
    enum { CW = 150, CH = 70 };
    static uint8_t rgb[CW * CH * 3];
    for (int threads = 0; threads <= 3; threads += 3) {
        ff_context *c = depth_context(CW, CH, threads);
        /* Blue, then a red triangle in the top-left tile only. */
        ff_clear_color(c, 0, 0, 1, 1);
        ff_clear(c);
        ff_color(c, 1, 0, 0, 1);
        const float corner[] = { -0.95f, 0.95f, 0.5f, -0.6f, 0.95f, 0.5f, -0.95f, 0.1f, 0.5f };
        ff_draw_triangles(c, 3, corner, NULL, NULL);
        ff_read_rgb(c, rgb);
        int red = 0;
        for (int y = 0; y < CH; y++)
            for (int x = 0; x < CW; x++) {
                const uint8_t *p = rgb + 3 * (y * CW + x);
                if (p[0] == 255 && p[1] == 0 && p[2] == 0) {
                    red++;
                    assert_true(x < 64 && y < 64);
                } else {
                    assert_true(p[0] == 0 && p[1] == 0 && p[2] == 255);
                }
            }
        assert_true(red > 100);
        /* Green: everything green, the drawn tile too. */
        ff_clear_color(c, 0, 1, 0, 1);
        ff_clear(c);
        ff_read_rgb(c, rgb);
        for (int i = 0; i < CW * CH; i++)
            assert_true(rgb[3 * i] == 0 && rgb[3 * i + 1] == 255 && rgb[3 * i + 2] == 0);
        /* The triangle again, at the same depth: it draws, since its tile's
        ** depth was cleared (when the flush first drew in it). */
        ff_color(c, 1, 0, 0, 1);
        ff_draw_triangles(c, 3, corner, NULL, NULL);
        ff_read_rgb(c, rgb);
        const uint8_t *inside = rgb + 3 * (10 * CW + 5);
        assert_true(inside[0] == 255 && inside[1] == 0 && inside[2] == 0);
        /* A line across every tile after a clear: the line, and green
        ** everywhere else (the tile drawn in just now too). */
        ff_clear(c);
        ff_color(c, 1, 1, 1, 1);
        const float line[] = { -1.5f, 0, 0, 1.5f, 0, 0 };
        ff_draw_lines(c, 2, line, 0);
        ff_read_rgb(c, rgb);
        int white = 0;
        for (int i = 0; i < CW * CH; i++) {
            const uint8_t *p = rgb + 3 * i;
            if (p[0] == 255 && p[1] == 255 && p[2] == 255) white++;
            else assert_true(p[0] == 0 && p[1] == 255 && p[2] == 0);
        }
        assert_int_equal(white, CW);
        ff_context_destroy(c);
    }
}

/* Every pixel's colour and depth made to be in the buffers (bin.h). */
static void settle(ff_context *c)
{
    ff__batch_flush(&c->batch);
    ff__bins_settle(&c->bins);
}

/* Small triangles of random colours and depths, depth-tested, after a
** clear to `background`: done lazily, or (eager) at once, all the buffers. */
static void small_triangles(ff_context *c, uint32_t seed, int count, float background, int eager)
{
    ff_clear_color(c, background, 0.5f, 1 - background, 1);
    ff_clear(c);
    if (eager) settle(c);
    for (int i = 0; i < count; i++) {
        const float cx = (float)(lcg(&seed) % 2000) / 1000 - 1;
        const float cy = (float)(lcg(&seed) % 2000) / 1000 - 1;
        const float z = (float)(lcg(&seed) % 1800) / 1000 - 0.9f;
        const float size = 0.02f + (float)(lcg(&seed) % 100) / 1000;
        const float tri[] = { cx, cy, z, cx + size, cy, z + 0.05f, cx, cy + size, z - 0.05f };
        ff_color(c, (float)(lcg(&seed) % 256) / 255, (float)(i % 7) / 6, 0.25f, 1);
        ff_draw_triangles(c, 3, tri, NULL, NULL);
    }
}

/* After a clear (lazy, or at once: eager), a band over the left 56 of
** w pixels at depth 0, whole cells, enough whole blocks for the tile's
** depth bound to be made again (bin.c), then a triangle behind it, to its
** right, where the cells are still stale: it must show. */
static void band_and_behind(ff_context *c, int w, int eager)
{
    ff_clear(c);
    if (eager) settle(c);
    const float e = -1 + 2 * 56.0f / (float)w;
    const float band[] = { -1, -1, 0, e, -1, 0, -1, 1, 0, e, -1, 0, e, 1, 0, -1, 1, 0 };
    ff_color(c, 0, 0, 0, 1);
    ff_draw_triangles(c, 6, band, NULL, NULL);
    const float behind[] = { e + 0.02f, 0.9f, 0.5f, e + 0.25f, 0.9f, 0.5f, e + 0.02f, 0.2f, 0.5f };
    ff_color(c, 1, 1, 0, 1);
    ff_draw_triangles(c, 3, behind, NULL, NULL);
}

/* The lazy clear goes cell by cell (8 x 8 pixels, bin.c): a frame drawn
** over an earlier one, with a clear between, is the same bytes as that
** frame drawn on a new context after a clear done at once, and as its own
** buffers read once every stale cell is cleared (ff__bins_settle). The
** earlier frame covers the whole frame near the viewer, so any pixel or
** depth left over shows. The size cuts cells and tiles at the right and
** bottom edges. */
static void test_cell_clear(void **state)
{
    (void)state;
    enum { CW = 141, CH = 75 };
    static uint8_t fresh[CW * CH * 3], over[CW * CH * 3], settled[CW * CH * 3];
    for (int threads = 0; threads <= 3; threads += 3) {
        ff_context *a = depth_context(CW, CH, threads), *b = depth_context(CW, CH, threads);
        small_triangles(a, 5, 300, 0.2f, 1);
        ff_read_rgb(a, fresh);
        ff_clear(b);
        ff_color(b, 1, 1, 1, 1);
        const float near[] = { -3, -3, -0.99f, 3, -3, -0.99f, 0, 3, -0.99f };
        ff_draw_triangles(b, 3, near, NULL, NULL);
        small_triangles(b, 99, 40, 0.7f, 0);    /* a frame of its own, read back */
        ff_read_rgb(b, over);
        small_triangles(b, 5, 300, 0.2f, 0);
        ff_read_rgb(b, over);
        assert_memory_equal(over, fresh, sizeof fresh);
        settle(b);
        ff_read_rgb(b, settled);
        assert_memory_equal(settled, fresh, sizeof fresh);
        /* The depth bound of a tile with stale cells: their depth is 1. */
        band_and_behind(a, CW, 1);
        ff_read_rgb(a, fresh);
        ff_draw_triangles(b, 3, near, NULL, NULL);
        ff_read_rgb(b, over);
        band_and_behind(b, CW, 0);
        ff_read_rgb(b, over);
        assert_memory_equal(over, fresh, sizeof fresh);
        ff_context_destroy(a);
        ff_context_destroy(b);
    }
    /* The last frame: the band and the triangle behind it are there. */
    int band = 0, behind = 0;
    for (int i = 0; i < CW * CH; i++) {
        const uint8_t *p = fresh + 3 * i;
        band += p[0] == 0 && p[1] == 0 && p[2] == 0;
        behind += p[0] == 255 && p[1] == 255 && p[2] == 0;
    }
    assert_int_equal(band, 56 * CH);
    assert_true(behind > 50);
}

/* A face-on triangle of one colour takes fragment.c's flat path (colour
** worked out once a block): every pixel is the colour as ff_unorm8 makes
** it, in each channel, with 0 and 3 threads, for q = 1 and q = 1/4. */
static void test_flat_colour(void **state)
{
    (void)state;
    enum { CW = 80, CH = 72 };
    static uint8_t rgb[CW * CH * 3];
    const float c[4] = { 0.3f, 0.6f, 0.9f, 0.5f };
    for (int threads = 0; threads <= 3; threads += 3)
        for (int w = 1; w <= 4; w += 3) {
            ff_context *ctx = threads_context(CW, CH, threads);
            ff_color(ctx, c[0], c[1], c[2], c[3]);
            const float W = (float)w;     /* the same w at every vertex: q = 1/w */
            const float m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, W };
            ff_mult_matrix(ctx, m);
            const float s = W * 0.9f;
            const float quad[] = { -s, -s, 0, s, -s, 0, s, s, 0, -s, -s, 0, s, s, 0, -s, s, 0 };
            ff_draw_triangles(ctx, 6, quad, NULL, NULL);
            ff_read_rgb(ctx, rgb);
            const float q = 1.0f / W;
            uint8_t want[3];
            for (int ch = 0; ch < 3; ch++) want[ch] = ff_unorm8(c[ch] * q / q);
            int drawn = 0;
            for (int i = 0; i < CW * CH; i++) {
                const uint8_t *p = rgb + 3 * i;
                if (!p[0] && !p[1] && !p[2]) continue;
                drawn++;
                assert_int_equal(p[0], want[0]);
                assert_int_equal(p[1], want[1]);
                assert_int_equal(p[2], want[2]);
            }
            assert_true(drawn > CW * CH * 3 / 4);
            ff_context_destroy(ctx);
        }
}

/* ff__depth_lower_bound is never above the stored depth of any pixel in its
** rectangle, as the fragment stage works that out (fragment.c: the quad's
** top-left value v0 + dx qx + dy qy, then the pixel's offset, in float),
** and it is close: within 64 of the least such depth for these planes.
** Planes of many slopes and sizes, rectangles up to 16 x 16 anywhere in a
** 16384-pixel-wide framebuffer. */
static void test_depth_lower_bound(void **state)
{
    (void)state;
    uint32_t seed = 12345;
    int tight = 0;
    for (int n = 0; n < 20000; n++) {
        const float unit = (float)(lcg(&seed) % 100000) / 100000.0f;
        const float scale = ldexpf(1.0f, -(int)(lcg(&seed) % 24));
        ff_plane z = { unit * 1.5f - 0.25f, ((float)(lcg(&seed) % 2001) - 1000.0f) * scale * 1e-3f,
                       ((float)(lcg(&seed) % 2001) - 1000.0f) * scale * 1e-3f };
        if (n % 4 == 0) z.v0 -= z.dx * 8000.0f + z.dy * 8000.0f;   /* values near 0..1 far out */
        const int x0 = (int)(lcg(&seed) % 16368), y0 = (int)(lcg(&seed) % 16368);
        const int x1 = x0 + 1 + (int)(lcg(&seed) % 16), y1 = y0 + 1 + (int)(lcg(&seed) % 16);
        const uint32_t bound = ff__depth_lower_bound(&z, x0, y0, x1, y1);
        uint32_t least = 0xFFFFFFFFu;
        for (int y = y0; y < y1; y++)
            for (int x = x0; x < x1; x++) {
                const float qx = (float)(x & ~1), qy = (float)(y & ~1);
                const float offset = z.dx * (float)(x & 1) + z.dy * (float)(y & 1);
                float v = (z.v0 + z.dx * qx + z.dy * qy) + offset;
                v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
                const uint32_t d = (uint32_t)rintf(v * 16777215.0f);
                if (d < least) least = d;
            }
        assert_true(bound <= least);
        if (least - bound <= 64) tight++;
    }
    assert_true(tight > 20000 * 9 / 10);
    /* NaN and infinite planes give 0: never a reason to skip. */
    const ff_plane bad[] = { { NAN, 0, 0 }, { 0.5f, INFINITY, 0 }, { 0.5f, 0, -INFINITY } };
    for (int i = 0; i < 3; i++) assert_int_equal(ff__depth_lower_bound(&bad[i], 0, 0, 8, 8), 0);
}

/* Triangles behind what a tile holds are skipped there (bin.c,
** depth_bound.c), exactly: a layer 3 depth units in front of a drawn one
** still shows everywhere, one 3 units behind nowhere, and two crossing
** quads give the same picture in either order. 4 x 3 tiles, the last ones
** partial; with 0 and 3 threads. */
static void test_hidden_layers(void **state)
{
    (void)state;
    enum { CW = 200, CH = 136 };
    static uint8_t rgb[CW * CH * 3], first[CW * CH * 3];
    /* Identity matrices: clip z = 2 window z - 1; a depth unit is 2 / (2^24 - 1) in clip z. */
    const float unit = 2.0f / 16777215.0f;
    for (int threads = 0; threads <= 3; threads += 3) {
        ff_context *c = depth_context(CW, CH, threads);
        const float z0 = 0.25f;
#define QUAD(name, za, zb) \
    const float name[] = { -1, -1, za, 1, -1, zb, 1, 1, zb, -1, -1, za, 1, 1, zb, -1, 1, za }
        QUAD(front, z0, z0);
        QUAD(ahead, z0 - 3 * unit, z0 - 3 * unit);
        QUAD(behind, z0 + 3 * unit, z0 + 3 * unit);
        ff_color(c, 1, 0, 0, 1);
        ff_draw_triangles(c, 6, front, NULL, NULL);
        ff_color(c, 0, 1, 0, 1);
        ff_draw_triangles(c, 6, behind, NULL, NULL);       /* hidden */
        ff_read_rgb(c, rgb);
        for (int i = 0; i < CW * CH; i++) assert_int_equal(rgb[3 * i], 255);
        /* The first tile's bound is now the front quad's depth (made
        ** again from the buffer): the skipping was tried. */
        assert_true(c->bins.depth_max[0] < 0xFFFFFFu);
        /* ... and exactly the quad's stored depth, rint(0.625 (2^24 - 1)). */
        assert_int_equal(c->bins.depth_max[0], (uint32_t)rintf(0.625f * 16777215.0f));
        ff_color(c, 0, 0, 1, 1);
        ff_draw_triangles(c, 6, ahead, NULL, NULL);        /* in front everywhere */
        ff_read_rgb(c, rgb);
        for (int i = 0; i < CW * CH; i++) assert_int_equal(rgb[3 * i + 2], 255);
        /* Two quads crossing: one level, one sloping through it. */
        QUAD(slope, z0 - 0.01f, z0 + 0.01f);
        for (int order = 0; order < 2; order++) {
            ff_clear(c);
            for (int k = 0; k < 2; k++) {
                const int level = (k == 0) == (order == 0);
                ff_color(c, level ? 1.0f : 0.0f, level ? 0.0f : 1.0f, 0, 1);
                ff_draw_triangles(c, 6, level ? front : slope, NULL, NULL);
            }
            ff_read_rgb(c, order == 0 ? first : rgb);
        }
        assert_memory_equal(first, rgb, sizeof rgb);
        int red = 0;
        for (int i = 0; i < CW * CH; i++) red += rgb[3 * i] == 255;
        assert_true(red > CW * CH / 3 && red < CW * CH * 2 / 3);
#undef QUAD
        ff_context_destroy(c);
    }
}

static void test_unorm8_rounding(void **state)
{
    (void)state;
    /* doc/pipeline.md §7: 255 c rounded half to even; 0.5 -> 128 (127.5 is a tie). */
    assert_int_equal(ff_unorm8(0.5f), 128);
    assert_int_equal(ff_unorm8(1.5f / 255), 2);
    assert_int_equal(ff_unorm8(2.5f / 255), 2);
    assert_int_equal(ff_unorm8(-0.1f), 0);
    assert_int_equal(ff_unorm8(7.0f), 255);
    assert_int_equal(ff_unorm8(NAN), 0);
}


/* Small triangles scattered over a 3 x 2-tile frame, each of its own
** colour, overlapping, no depth test (the last one drawn wins): three full
** sets of bins and a part, so flushes are drawn behind the caller while it
** bins the next (bin.c). Drawn as one large draw call or as many small ones
** (the batched path), forwards or backwards. */
enum { OW = 150, OH = 70, ORDER_TRIANGLES = 3 * FF_BIN_CAPACITY + 1000 };

static void draw_scattered(ff_context *c, const float *pos, const float *colour, int backwards,
                           int small)
{
    for (int k = 0; k < ORDER_TRIANGLES; k += 100) {
        const int n = small && ORDER_TRIANGLES - k > 100 ? 100 : ORDER_TRIANGLES - k;
        if (!small) {
            ff_draw_triangles(c, 3 * (size_t)n, pos, NULL, NULL);
            break;
        }
        const int i = backwards ? ORDER_TRIANGLES - n - k : k;
        ff_color(c, colour[3 * i], colour[3 * i + 1], colour[3 * i + 2], 1);
        ff_draw_triangles(c, 3 * (size_t)n, pos + 9 * (size_t)i, NULL, NULL);
    }
}

static void test_flush_order(void **state)
{
    (void)state;
    static float pos[9 * ORDER_TRIANGLES], colour[3 * ORDER_TRIANGLES];
    static uint8_t rgb[OW * OH * 3], expected[OW * OH * 3];
    uint32_t r = 12345;
    for (int i = 0; i < ORDER_TRIANGLES; i++) {
        float cx = 0, cy = 0;
        for (int k = 0; k < 3; k++) {
            uint32_t v = lcg(&r);
            if (k == 0) {
                cx = (float)v / 16777216.0f * 2.2f - 1.1f;
                v = lcg(&r);
                cy = (float)v / 16777216.0f * 2.2f - 1.1f;
            }
            /* Corners counter-clockwise around (cx, cy), a few pixels out. */
            const float a = 2.0944f * (float)k + (float)(v >> 16) / 256.0f;
            pos[9 * i + 3 * k] = cx + 0.08f * cosf(a);
            pos[9 * i + 3 * k + 1] = cy + 0.16f * sinf(a);
            pos[9 * i + 3 * k + 2] = 0;
        }
        colour[3 * i] = (float)(i % 7) / 6, colour[3 * i + 1] = (float)(i % 11) / 10;
        colour[3 * i + 2] = (float)(i % 13) / 12;
    }
    for (int small = 0; small <= 1; small++) {
        for (int threads = 0; threads <= 3; threads++) {
            ff_context *c = threads_context(OW, OH, threads);
            ff_color(c, 0.2f, 0.9f, 0.4f, 1);
            draw_scattered(c, pos, colour, 0, small);
            ff_read_rgb(c, threads == 0 ? expected : rgb);
            if (threads > 0) assert_memory_equal(rgb, expected, sizeof rgb);
            if (threads == 3 && small) {
                /* The order shows: drawn backwards, the picture differs. */
                ff_clear(c);
                draw_scattered(c, pos, colour, 1, small);
                ff_read_rgb(c, rgb);
                assert_memory_not_equal(rgb, expected, sizeof rgb);
            }
            ff_context_destroy(c);
        }
    }
}

/* A w x h context on `threads` threads with the tw x th texture `texels`
** bound, GL_REPLACE, texturing on. */
static ff_context *textured_context(int w, int h, int threads, const uint8_t *texels, int tw,
                                    int th)
{
    ff_context *c = threads_context(w, h, threads);
    unsigned id;
    ff_error err;
    assert_int_equal(ff_texture_create(c, tw, th, texels, &id, &err), 0);
    ff_bind_texture(c, id);
    ff_tex_env_mode(c, FF_REPLACE);
    ff_enable(c, FF_TEXTURE_2D, 1);
    return c;
}

/* Triangles queued before a texture's filter changes are drawn with the
** filter they were queued with, as if each draw call were drawn at once:
** each draw call takes a copy of the sampler state (stages.h, ff_sampler). */
static void test_texture_change_waits(void **state)
{
    (void)state;
    enum { TW = 128, TH = 64 };
    static uint8_t rgb[TW * TH * 3], expected[TW * TH * 3], all_linear[TW * TH * 3];
    static uint8_t scratch[TW * TH * 3];
    const uint8_t checker[2 * 2 * 4] = { 255, 0, 0, 255, 0, 0, 255, 255,
                                         0, 255, 0, 255, 255, 255, 255, 255 };
    const float left[] = { -1, -1, 0, 0, -1, 0, 0, 1, 0, -1, -1, 0, 0, 1, 0, -1, 1, 0 };
    const float right[] = { 0, -1, 0, 1, -1, 0, 1, 1, 0, 0, -1, 0, 1, 1, 0, 0, 1, 0 };
    const float uv[] = { 0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1 };
    for (int threads = 0; threads <= 3; threads += 3)
        for (int pass = 0; pass < 3; pass++) {
            ff_context *c = textured_context(TW, TH, threads, checker, 2, 2);
            ff_tex_filter(c, pass == 2 ? FF_LINEAR : FF_NEAREST, pass == 2 ? FF_LINEAR : FF_NEAREST);
            ff_draw_triangles(c, 6, left, NULL, uv);
            /* pass 1: the left half drawn before the change, for certain. */
            if (pass == 1) ff_read_rgb(c, scratch);
            ff_tex_filter(c, FF_LINEAR, FF_LINEAR);
            ff_draw_triangles(c, 6, right, NULL, uv);
            ff_read_rgb(c, pass == 0 ? rgb : pass == 1 ? expected : all_linear);
            ff_context_destroy(c);
        }
    assert_memory_equal(rgb, expected, sizeof rgb);
    assert_memory_not_equal(expected, all_linear, sizeof expected);
}

/* The read-back gives the same bytes wherever the caller's buffer starts
** (whole tile rows at a 16-byte boundary take the streaming path, the
** others the plain one): drawn and never-drawn tiles, a partial last tile. */
static void test_read_back_alignment(void **state)
{
    (void)state;
    enum { RW = 200, RH = 70 };
    static uint8_t base[RW * RH * 3 + 64];
    uint8_t reference[RW * RH * 3];
    for (int threads = 0; threads <= 3; threads += 3) {
        ff_context *c = threads_context(RW, RH, threads);
        ff_clear_color(c, 0.2f, 0.4f, 0.6f, 1);
        ff_clear(c);
        const float tri[] = { -0.9f, -0.9f, 0, 0.2f, -0.8f, 0, -0.5f, 0.9f, 0 };
        ff_color(c, 1, 0.5f, 0.25f, 1);
        ff_draw_triangles(c, 3, tri, NULL, NULL);
        for (int offset = 0; offset < 17; offset++) {
            uint8_t *out = base + ((16 - (uintptr_t)base % 16) % 16) + offset;
            ff_read_rgb(c, out);
            if (threads == 0 && offset == 0) memcpy(reference, out, sizeof reference);
            assert_memory_equal(out, reference, sizeof reference);
        }
        ff_context_destroy(c);
    }
    /* Both colours are there: the clear colour where nothing was drawn
    ** (the top right), the triangle's at its centre. */
    const uint8_t *corner = reference + 3 * (RW - 1);
    assert_true(corner[0] == 51 && corner[1] == 102 && corner[2] == 153);
    const uint8_t *inside = reference + 3 * ((RH * 3 / 5) * RW + RW * 3 / 10);
    assert_true(inside[0] == 255 && inside[1] == 128 && inside[2] == 64);
}

/* A random sequence of calls (draw calls large and small, clears, lines,
** wireframe, the depth test and texturing switched, a texture's filter
** changed, pixels read back midway) gives the same bytes on 0 to 3
** threads: whatever is drawn in the background keeps its place among the
** calls that must wait for it. */
static void random_calls(ff_context *c, const float *pos, const float *uv, int triangles,
                         uint8_t *rgb)
{
    enum { RW = 150, RH = 70 };
    static uint8_t midway[RW * RH * 3];
    uint8_t checker[4 * 4 * 4];
    for (int i = 0; i < 16; i++) {
        const uint8_t v = (uint8_t)(((i ^ i >> 2) & 1) ? 230 : 30);
        checker[4 * i] = v, checker[4 * i + 1] = (uint8_t)(16 * i), checker[4 * i + 2] = 90;
        checker[4 * i + 3] = 255;
    }
    unsigned id;
    ff_error err;
    assert_int_equal(ff_texture_create(c, 4, 4, checker, &id, &err), 0);
    ff_bind_texture(c, id);
    uint32_t r = 2024;
    for (int op = 0; op < 400; op++) {
        const uint32_t what = lcg(&r) % 100;
        if (what < 70) {                        /* a draw call, mostly small */
            const int n = what < 60 ? 1 + (int)(lcg(&r) % 40)
                                    : 1000 + (int)(lcg(&r) % 1500);
            const int first = (int)(lcg(&r) % (uint32_t)(triangles - n));
            ff_color(c, (float)(lcg(&r) % 256) / 255, (float)(op % 7) / 6, 0.5f, 1);
            ff_draw_triangles(c, 3 * (size_t)n, pos + 9 * (size_t)first, NULL, uv + 6 * (size_t)first);
        } else if (what < 74) {
            ff_clear_color(c, (float)(op % 5) / 4, 0.25f, (float)(op % 3) / 2, 1);
            ff_clear(c);
        } else if (what < 78) {
            const float line[6] = { -1, (float)(op % 9) / 4 - 1, 0, 1, 0.3f, 0 };
            ff_draw_lines(c, 2, line, 0);
        } else if (what < 82) {
            ff_polygon_mode_set(c, what & 1 ? FF_LINE : FF_FILL);
        } else if (what < 88) {
            ff_enable(c, FF_DEPTH_TEST, (int)(what & 1));
        } else if (what < 93) {
            ff_enable(c, FF_TEXTURE_2D, (int)(what & 1));
        } else if (what < 97) {
            ff_tex_filter(c, what & 1 ? FF_LINEAR : FF_NEAREST, what & 1 ? FF_LINEAR : FF_NEAREST);
        } else {
            ff_read_rgb(c, midway);
        }
    }
    ff_read_rgb(c, rgb);
}

static void test_random_calls(void **state)
{
    (void)state;
    enum { RW = 150, RH = 70, TRIANGLES = 8000 };
    static float pos[9 * TRIANGLES], uv[6 * TRIANGLES];
    static uint8_t rgb[RW * RH * 3], expected[RW * RH * 3];
    uint32_t r = 77;
    for (int i = 0; i < TRIANGLES; i++) {
        const float cx = (float)(lcg(&r) % 2000) / 1000 - 1;
        const float cy = (float)(lcg(&r) % 2000) / 1000 - 1;
        const float z = (float)(lcg(&r) % 2000) / 1000 - 1;
        const float size = 0.01f + (float)(lcg(&r) % 60) / 1000;
        const float corner[3][2] = { { -1, -1 }, { 1, -0.5f }, { -0.2f, 1 } };
        for (int k = 0; k < 3; k++) {
            /* Some wound backwards; z differs per corner so depth matters. */
            const int kk = i % 5 == 0 ? 2 - k : k;
            pos[9 * i + 3 * kk] = cx + size * corner[k][0];
            pos[9 * i + 3 * kk + 1] = cy + size * corner[k][1];
            pos[9 * i + 3 * kk + 2] = z + 0.1f * (float)k;
            uv[6 * i + 2 * kk] = corner[k][0] * 2, uv[6 * i + 2 * kk + 1] = corner[k][1] * 2;
        }
    }
    for (int threads = 0; threads <= 3; threads++) {
        ff_context *c = threads_context(RW, RH, threads);
        random_calls(c, pos, uv, TRIANGLES, threads == 0 ? expected : rgb);
        ff_context_destroy(c);
        if (threads > 0) assert_memory_equal(rgb, expected, sizeof rgb);
    }
    /* Something was drawn in more than one colour (the test can fail). */
    int changes = 0;
    for (int i = 3; i < RW * RH * 3; i += 3) changes += memcmp(expected + i, expected + i - 3, 3) != 0;
    assert_true(changes > RW * RH / 20);
}

/* The vertex stage's chunk buffers are used in turn, two sets, and a set
** is reused only once the flush that refers to it is drawn (batch.c,
** next_sinks): here a group of triangles slow to draw (large ones last), then a
** group wholly culled (no flush, so nothing waits), then a group that
** reuses the first group's buffers while that group may still be drawing.
** One draw call; each triangle one texel's colour, so which triangles were
** drawn shows. Without the wait the pixels rarely differ (the flush is
** mostly done by then), but make check-tsan, which runs this test, reports
** the chunk job's writes as a race with the drawing's reads. */
static void test_chunk_buffers_reused(void **state)
{
    (void)state;
    enum { CW = 150, CH = 70, GROUP = 16384, TRIS = 3 * GROUP };
    static float pos[9 * TRIS], uv[6 * TRIS];
    static uint8_t rgb[CW * CH * 3], expected[CW * CH * 3];
    uint8_t texels[16 * 4];
    for (int i = 0; i < 16; i++) {
        texels[4 * i] = (uint8_t)(17 * i), texels[4 * i + 1] = (uint8_t)(255 - 13 * i);
        texels[4 * i + 2] = (uint8_t)(40 + 9 * i), texels[4 * i + 3] = 255;
    }
    uint32_t r = 5;
    for (int i = 0; i < TRIS; i++) {
        /* The large ones last in the group: the last drawn in each tile. */
        const int big = i >= GROUP - 3000 && i < GROUP, culled = i >= GROUP && i < 2 * GROUP;
        const float size = big ? 1.0f : 0.03f;
        const float cx = (float)(lcg(&r) % 2000) / 1000 - 1;
        const float cy = (float)(lcg(&r) % 2000) / 1000 - 1;
        const float corner[3][2] = { { -1, -1 }, { 1, -1 }, { 0, 1 } };
        for (int k = 0; k < 3; k++) {
            const int kk = culled ? 2 - k : k;      /* clockwise: a back face */
            pos[9 * i + 3 * kk] = cx + size * corner[k][0];
            pos[9 * i + 3 * kk + 1] = cy + size * corner[k][1];
            pos[9 * i + 3 * kk + 2] = 0;
            uv[6 * i + 2 * kk] = ((float)(i % 4) + 0.5f) / 4;
            uv[6 * i + 2 * kk + 1] = ((float)(i / 4 % 4) + 0.5f) / 4;
        }
    }
    for (int threads = 0; threads <= 3; threads++) {
        ff_context *c = textured_context(CW, CH, threads, texels, 4, 4);
        ff_tex_filter(c, FF_NEAREST, FF_NEAREST);
        ff_enable(c, FF_CULL_FACE, 1);
        ff_draw_triangles(c, 3 * (size_t)TRIS, pos, NULL, uv);
        ff_read_rgb(c, threads == 0 ? expected : rgb);
        ff_context_destroy(c);
        if (threads > 0) assert_memory_equal(rgb, expected, sizeof rgb);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_square_ties),
        cmocka_unit_test(test_right_triangle_ties),
        cmocka_unit_test(test_snapping_tie),
        cmocka_unit_test(test_mesh_covers_each_pixel_once),
        cmocka_unit_test(test_tiles_cover_the_same),
        cmocka_unit_test(test_degenerate_and_tiny),
        cmocka_unit_test(test_perspective_correct),
        cmocka_unit_test(test_depth_ordering),
        cmocka_unit_test(test_clear_order),
        cmocka_unit_test(test_lazy_clear),
        cmocka_unit_test(test_flat_colour),
        cmocka_unit_test(test_depth_lower_bound),
        cmocka_unit_test(test_hidden_layers),
        cmocka_unit_test(test_unorm8_rounding),
        cmocka_unit_test(test_flush_order),
        cmocka_unit_test(test_texture_change_waits),
        cmocka_unit_test(test_read_back_alignment),
        cmocka_unit_test(test_cell_clear),
        cmocka_unit_test(test_random_calls),
        cmocka_unit_test(test_chunk_buffers_reused),
    };
    return cmocka_run_group_tests_name("raster", tests, setup, teardown);
}
