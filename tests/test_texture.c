/*
** test_texture.c: mipmap generation, wrapping, filtering and level of detail
** (doc/pipeline.md §6), with the values measured on llvmpipe where
** the spec records them.
*/
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "ff_image.h"
#include "pipeline/context.h"
#include "pipeline/clip.h"
#include "pipeline/fragment.h"
#include "pipeline/raster.h"
#include "pipeline/setup.h"

/* A texture whose red channel is given, rows bottom to top. */
static void make(ff_texture *t, int w, int h, const int *red)
{
    uint8_t *p = calloc((size_t)w * (size_t)h, 4);
    for (int i = 0; i < w * h; i++) {
        p[4 * i] = (uint8_t)red[i];
        p[4 * i + 3] = 255;
    }
    ff_error err;
    assert_int_equal(ff__texture_init(t, w, h, p, &err), 0);
    free(p);
}

static int red_at(const ff_texture *t, int level, int i, int j)
{
    const ff_mip_level *l = &t->level[level];
    return l->texels[4 * (j * l->width + i)];
}

static void test_mipmap_odd_sizes(void **state)
{
    (void)state;
    ff_texture t;
    /* 5x5 with R = 10 (5y + x) to 2x2: samples at 0.75 and 3.25 give
    ** 46 71 / 171 196 on llvmpipe (45 70 / 170 195 exactly, rounded up). */
    int r55[25];
    for (int i = 0; i < 25; i++) r55[i] = 10 * i;
    make(&t, 5, 5, r55);
    assert_int_equal(t.level[1].width, 2);
    assert_int_equal(red_at(&t, 1, 0, 0), 46);
    assert_int_equal(red_at(&t, 1, 1, 0), 71);
    assert_int_equal(red_at(&t, 1, 0, 1), 171);
    assert_int_equal(red_at(&t, 1, 1, 1), 196);
    ff__texture_release(&t);
    /* 7x1 ramp 0, 40, ..., 240 to 3x1: 27 120 213. */
    int r71[7] = { 0, 40, 80, 120, 160, 200, 240 };
    make(&t, 7, 1, r71);
    assert_int_equal(red_at(&t, 1, 0, 0), 27);
    assert_int_equal(red_at(&t, 1, 1, 0), 120);
    assert_int_equal(red_at(&t, 1, 2, 0), 213);
    ff__texture_release(&t);
    /* 3x3: the centre texel (40), and a corner's 255 does not leak in. */
    int r33[9] = { 0, 10, 20, 30, 40, 50, 60, 70, 80 };
    make(&t, 3, 3, r33);
    assert_int_equal(red_at(&t, 1, 0, 0), 40);
    ff__texture_release(&t);
    int corner[9] = { 255, 0, 0, 0, 0, 0, 0, 0, 0 };
    make(&t, 3, 3, corner);
    assert_int_equal(red_at(&t, 1, 0, 0), 0);
    ff__texture_release(&t);
    /* Even sizes: an exact 2x2 box, rounded up at .25 and .5. */
    int r22[4] = { 0, 0, 0, 1 };
    make(&t, 2, 2, r22);
    assert_int_equal(red_at(&t, 1, 0, 0), 1);
    ff__texture_release(&t);
}

static void test_chain_sizes(void **state)
{
    (void)state;
    ff_texture t;
    int *z = calloc(37 * 23, sizeof *z);
    make(&t, 37, 23, z);
    static const int w[] = { 37, 18, 9, 4, 2, 1 }, h[] = { 23, 11, 5, 2, 1, 1 };
    assert_int_equal(t.level_count, 6);
    for (int L = 0; L < 6; L++) {
        assert_int_equal(t.level[L].width, w[L]);
        assert_int_equal(t.level[L].height, h[L]);
    }
    ff__texture_release(&t);
    make(&t, 1, 16, z);
    assert_int_equal(t.level_count, 5);
    assert_int_equal(t.level[4].width, 1);
    assert_int_equal(t.level[4].height, 1);
    ff__texture_release(&t);
    free(z);
}

/* Bilinear sample of level 0 at (s, 0.5): the quad's coordinates equal, so
** the level of detail is magnification. */
static int sample(const ff_texture *t, float s)
{
    const v4f S = { s, s, s, s }, T = { 0.5f, 0.5f, 0.5f, 0.5f };
    const v4u out = ff__texture_sample_quad((const ff_sampler[]){ ff_sampler_of(t) }, S, T, 0xF);
    return (int)(out[0] & 0xFF);     /* red */
}

static void test_wrap_and_bilinear(void **state)
{
    (void)state;
    ff_texture t;
    int row[4] = { 0, 100, 200, 250 };
    make(&t, 4, 1, row);
    /* doc/pipeline.md §6, measured on llvmpipe: s = 1 is the average of
    ** the last and the first texel. */
    assert_int_equal(sample(&t, 1.0f), 125);
    /* Texel centres give the texels. */
    assert_int_equal(sample(&t, 0.375f), 100);
    /* REPEAT: -0.7 and 1.3 sample like 0.3; -0.25 like 0.75. */
    assert_int_equal(sample(&t, -0.7f), sample(&t, 0.3f));
    assert_int_equal(sample(&t, 1.3f), sample(&t, 0.3f));
    assert_int_equal(sample(&t, -0.25f), sample(&t, 0.75f));
    assert_int_equal(sample(&t, -1000.25f), sample(&t, 0.75f));
    /* CLAMP_TO_EDGE: beyond the edge is the edge texel. */
    t.wrap_s = FF_CLAMP_TO_EDGE;
    assert_int_equal(sample(&t, 1.0f), 250);
    assert_int_equal(sample(&t, -3.0f), 0);
    /* NEAREST: the texel the coordinate falls in. */
    t.mag_filter = FF_NEAREST;
    t.wrap_s = FF_REPEAT;
    assert_int_equal(sample(&t, 0.49f), 100);
    assert_int_equal(sample(&t, 0.51f), 200);
    assert_int_equal(sample(&t, -0.01f), 250);
    ff__texture_release(&t);
}

/* Sample a quad whose s changes by ds per pixel along x and dt along y. */
static int sample_lod(const ff_texture *t, float ds_x, float dt_x, float ds_y, float dt_y)
{
    const float s0 = 0.3f, t0 = 0.6f;
    const v4f S = { s0, s0 + ds_x, s0 + ds_y, s0 + ds_x + ds_y };
    const v4f T = { t0, t0 + dt_x, t0 + dt_y, t0 + dt_x + dt_y };
    const v4u out = ff__texture_sample_quad((const ff_sampler[]){ ff_sampler_of(t) }, S, T, 0x1);
    assert_int_equal(out[1] | out[2] | out[3], 0);      /* pixels not in the mask */
    return (int)(out[0] & 0xFF);     /* red */
}

static void test_level_of_detail(void **state)
{
    (void)state;
    /* A 64x64 checker of single texels: level 0 alternates 0 / 255, every
    ** level above is a flat 128 (127.5 rounded up). */
    ff_texture t;
    int *c = malloc(64 * 64 * sizeof *c);
    for (int j = 0; j < 64; j++)
        for (int i = 0; i < 64; i++) c[j * 64 + i] = ((i + j) & 1) ? 255 : 0;
    make(&t, 64, 64, c);
    free(c);
    assert_int_equal(red_at(&t, 1, 0, 0), 128);
    const float texel = 1.0f / 64;
    /* Two texels per pixel along x: lambda = 1, level 1 only: 128. */
    assert_int_equal(sample_lod(&t, 2 * texel, 0, 0, texel), 128);
    /* The same footprint turned 45 degrees gives the same lambda. */
    const float d = (float)(2 * texel / sqrt(2.0));
    assert_int_equal(sample_lod(&t, d, d, -d / 2, d / 2), 128);
    /* Magnified (half a texel per pixel): level 0, bilinear, at s = 0.3 ->
    ** u = 19.2 between a 0 and a 255 texel. Not 128. */
    const int mag = sample_lod(&t, texel / 2, 0, 0, texel / 2);
    assert_true(mag != 128);
    /* lambda = 1/2 (rho^2 = 2, fastlog2 exact there): halfway between the
    ** level-0 value and 128, blended with an 8-bit weight of 128. */
    const float r2 = (float)(sqrt(2.0) * texel);
    const int half = sample_lod(&t, r2, 0, 0, texel);
    const int level0 = sample_lod(&t, 1e-9f, 0, 0, 1e-9f);
    const int expect = level0 + ((((128 - level0) * 128 + 128 + (255 << 8)) >> 8) - 255);
    assert_int_equal(half, expect);
    /* Far beyond the chain: the last level. */
    assert_int_equal(sample_lod(&t, 1000 * texel, 0, 0, 1000 * texel), 128);
    ff__texture_release(&t);
}

/* The next number of the generator at *seed, in [0, 1). */
static float unit_random(uint32_t *seed)
{
    *seed = *seed * 1664525u + 1013904223u;
    return (float)(*seed >> 8) / 16777216.0f;
}

/* n of them, one after another. */
static void unit_randoms(float *r, int n, uint32_t *seed)
{
    for (int i = 0; i < n; i++) r[i] = unit_random(seed);
}

/* A w x h texture of random texels (and its mipmap chain). */
static void random_texture(ff_texture *t, int w, int h, uint32_t *seed)
{
    uint8_t *px = malloc((size_t)w * (size_t)h * 4);
    for (int i = 0; i < 4 * w * h; i++) {
        *seed = *seed * 1664525u + 1013904223u;
        px[i] = (uint8_t)(*seed >> 24);
    }
    ff_error err;
    assert_int_equal(ff__texture_init(t, w, h, px, &err), 0);
    free(px);
}

/* A whole quad on a power-of-two texture with GL_REPEAT goes through the
** four-pixel filter (texture.c, linear4_repeat_pow2); a quad with one
** pixel covered through the one-pixel one. They must agree on every pixel,
** for random texels, coordinates (negative, beyond 1, huge) and
** footprints from magnified to the last level, on square and oblong
** levels; and with CLAMP_TO_EDGE, which takes the one-pixel path always. */
static void test_quad_filter_matches_pixel_filter(void **state)
{
    (void)state;
    static const int sizes[][2] = { { 16, 16 }, { 64, 8 }, { 4, 32 }, { 1, 8 }, { 256, 1 } };
    uint32_t seed = 12345;
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        const int w = sizes[k][0], h = sizes[k][1];
        ff_texture t;
        random_texture(&t, w, h, &seed);
        for (int wrap = 0; wrap < 2; wrap++) {
            t.wrap_s = t.wrap_t = wrap ? FF_CLAMP_TO_EDGE : FF_REPEAT;
            for (int n = 0; n < 20000; n++) {
                float r[6];
                unit_randoms(r, 6, &seed);
                const float scale = n % 100 == 0 ? 1e6f : 8.0f;
                const float s0 = (r[0] - 0.5f) * scale, t0 = (r[1] - 0.5f) * scale;
                /* Footprints from 1/64 texel to 64 texels a pixel. */
                const float ds = ldexpf(r[2] - 0.5f, (int)(r[4] * 13) - 12);
                const float dt = ldexpf(r[3] - 0.5f, (int)(r[5] * 13) - 12);
                const v4f S = { s0, s0 + ds, s0 + dt, s0 + ds + dt };
                const v4f T = { t0, t0 - dt, t0 + ds, t0 + ds - dt };
                const v4u quad = ff__texture_sample_quad((const ff_sampler[]){ ff_sampler_of(&t) }, S, T, 0xF);
                for (int lane = 0; lane < 4; lane++) {
                    const v4u one = ff__texture_sample_quad((const ff_sampler[]){ ff_sampler_of(&t) }, S, T, 1u << lane);
                    assert_int_equal(quad[lane], one[lane]);
                }
            }
        }
        ff__texture_release(&t);
    }
}

/* The two-quad path (AVX2, texture.h: FF_WIDE) gives what the quads give
** one by one: random pairs of quads, magnified and minified by different
** amounts (so that they choose the same levels or not), with random masks
** (some of one pixel), on power-of-two and other levels, REPEAT and CLAMP,
** all minification filters. On a processor without AVX2 there is nothing
** to compare, and the test says so. */
static void test_two_quads_match_one_by_one(void **state)
{
    (void)state;
#if FF_WIDE
    if (!__builtin_cpu_supports("avx2")) {
        print_message("no AVX2 here: the two-quad path is not compared\n");
        return;
    }
    static const int sizes[][2] = { { 64, 64 }, { 256, 16 }, { 8, 8 }, { 48, 32 }, { 2, 1 } };
    static const ff_filter mins[] = { FF_LINEAR_MIPMAP_LINEAR, FF_NEAREST_MIPMAP_LINEAR,
                                      FF_LINEAR_MIPMAP_NEAREST, FF_LINEAR, FF_NEAREST };
    uint32_t seed = 777;
    long wide = 0;
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        const int w = sizes[k][0], h = sizes[k][1];
        ff_texture t;
        random_texture(&t, w, h, &seed);
        for (int mode = 0; mode < 10; mode++) {
            t.wrap_s = t.wrap_t = mode % 2 ? FF_CLAMP_TO_EDGE : FF_REPEAT;
            t.min_filter = mins[mode / 2];
            for (int n = 0; n < 6000; n++) {
                float S[8], T[8];
                unsigned mask[2];
                float r[7];
                unit_randoms(r, 7, &seed);
                /* Footprints from 1/64 texel to 64 texels a pixel; the second
                ** quad two pixels on, often with the same footprint. */
                const float s0 = (r[0] - 0.5f) * 8.0f, t0 = (r[1] - 0.5f) * 8.0f;
                const float ds = ldexpf(r[2] - 0.5f, (int)(r[4] * 13) - 12) / (float)w;
                const float dt = ldexpf(r[3] - 0.5f, (int)(r[5] * 13) - 12) / (float)h;
                const float grow = r[6] < 0.5f ? 1.0f : 1.0f + r[6];
                for (int q = 0; q < 2; q++) {
                    const float qs = s0 + 2 * q * ds, qt = t0 + 2 * q * dt;
                    const float es = q ? ds * grow : ds, et = q ? dt * grow : dt;
                    const float quad_s[4] = { qs, qs + es, qs + et, qs + es + et };
                    const float quad_t[4] = { qt, qt - et, qt + es, qt + es - et };
                    memcpy(S + 4 * q, quad_s, sizeof quad_s);
                    memcpy(T + 4 * q, quad_t, sizeof quad_t);
                    seed = seed * 1664525u + 1013904223u;
                    mask[q] = seed >> 28 ? seed >> 28 : 0xF;
                    if (n % 3 == 0) mask[q] = 0xF;
                }
                uint32_t both[8];
                ff__texture_sample_quads2((const ff_sampler[]){ ff_sampler_of(&t) }, S, T, mask[0], mask[1], both);
                for (int q = 0; q < 2; q++) {
                    v4f qs, qt;
                    memcpy(&qs, S + 4 * q, sizeof qs);
                    memcpy(&qt, T + 4 * q, sizeof qt);
                    const v4u one = ff__texture_sample_quad((const ff_sampler[]){ ff_sampler_of(&t) }, qs, qt, mask[q]);
                    for (int lane = 0; lane < 4; lane++)
                        if (mask[q] >> lane & 1) assert_int_equal(both[4 * q + lane], one[lane]);
                }
                wide++;
            }
        }
        ff__texture_release(&t);
    }
    assert_true(wide > 0);
#endif
}

/* FF_SIMD=sse2 turns the two-quad path off (make check-narrow relies on
** it); without it, a context takes the path where the processor has AVX2. */
static void test_simd_choice(void **state)
{
    (void)state;
    ff_context *ctx;
    ff_error err;
    setenv("FF_SIMD", "sse2", 1);
    assert_int_equal(ff_context_create(&ctx, 8, 8, &err), 0);
    assert_int_equal(ctx->wide, 0);
    ff_context_destroy(ctx);
    unsetenv("FF_SIMD");
    assert_int_equal(ff_context_create(&ctx, 8, 8, &err), 0);
#if FF_WIDE
    assert_int_equal(ctx->wide, __builtin_cpu_supports("avx2") ? 1 : 0);
#else
    assert_int_equal(ctx->wide, 0);
#endif
    ff_context_destroy(ctx);
}

static void test_limits(void **state)
{
    (void)state;
    ff_texture t;
    ff_error err;
    uint8_t px[4] = { 0 };
    assert_int_equal(ff__texture_init(&t, 0, 4, px, &err), -1);
    assert_string_equal(err.msg, "texture size 0x4 is outside 1x1 to 16384x16384");
    assert_int_equal(ff__texture_init(&t, 1, 1, px, &err), 0);
    assert_int_equal(t.level_count, 1);
    ff__texture_release(&t);
}

/* A 4x4 24-bit BMP whose rows, in the order the file holds them, are
** red, red, blue, blue; top-down (negative height) or bottom-up. */
static size_t make_bmp(uint8_t *out, int top_down)
{
    const uint8_t red[3] = { 0, 0, 255 }, blue[3] = { 255, 0, 0 };    /* BGR */
    const uint32_t data = 4 * 4 * 3, file = 54 + data;
    const int32_t height = top_down ? -4 : 4;
    memset(out, 0, 54);
    out[0] = 'B';
    out[1] = 'M';
    memcpy(out + 2, &file, 4);
    out[10] = 54;
    out[14] = 40;
    out[18] = 4;
    memcpy(out + 22, &height, 4);
    out[26] = 1;
    out[28] = 24;
    memcpy(out + 34, &data, 4);
    for (int row = 0; row < 4; row++)
        for (int x = 0; x < 4; x++) memcpy(out + 54 + 12 * row + 3 * x, row < 2 ? red : blue, 3);
    return file;
}

/* A top-down BMP (valid: a negative height) is read the right way up: its
** first row is the top, as a bottom-up BMP's last row is. */
static void test_top_down_bmp(void **state)
{
    (void)state;
    uint8_t file[54 + 48];
    int w, h;
    uint8_t *rgba;
    ff_error err;
    make_bmp(file, 1);
    assert_int_equal(ff_image_load_texture_buffer(file, sizeof file, "td.bmp", &w, &h, &rgba, &err), 0);
    assert_true(w == 4 && h == 4);
    /* Texture rows run bottom (t = 0) to top: the last row is the file's first, red. */
    assert_true(rgba[4 * 12] == 255 && rgba[4 * 12 + 2] == 0);
    assert_true(rgba[0] == 0 && rgba[2] == 255);
    free(rgba);
    make_bmp(file, 0);
    assert_int_equal(ff_image_load_texture_buffer(file, sizeof file, "bu.bmp", &w, &h, &rgba, &err), 0);
    /* Bottom-up: the file's first row is the bottom, red at t = 0. */
    assert_true(rgba[0] == 255 && rgba[2] == 0);
    free(rgba);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_top_down_bmp),
        cmocka_unit_test(test_mipmap_odd_sizes),
        cmocka_unit_test(test_chain_sizes),
        cmocka_unit_test(test_wrap_and_bilinear),
        cmocka_unit_test(test_level_of_detail),
        cmocka_unit_test(test_quad_filter_matches_pixel_filter),
        cmocka_unit_test(test_two_quads_match_one_by_one),
        cmocka_unit_test(test_simd_choice),
        cmocka_unit_test(test_limits),
    };
    return cmocka_run_group_tests_name("texture", tests, NULL, NULL);
}
