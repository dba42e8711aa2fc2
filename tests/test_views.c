/*
** test_views.c: the views of the stages (ff_set_view, src/reference/
** views.c), each on a frame whose answer is known.
*/
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "ff.h"

enum { W = 32, H = 32 };

/* A context with a perspective camera at the origin looking down -z, the
** view on. */
static ff_context *viewing(ff_view view)
{
    ff_error err;
    ff_context *ctx;
    assert_int_equal(ff_context_create(&ctx, W, H, &err), 0);
    assert_int_equal(ff_set_view(ctx, view, &err), 0);
    ff_enable(ctx, FF_DEPTH_TEST, 1);
    ff_clear(ctx);
    ff_matrix_mode_set(ctx, FF_PROJECTION);
    ff_perspective(ctx, 90, 1, 1, 10);
    ff_matrix_mode_set(ctx, FF_MODELVIEW);
    return ctx;
}

/* A square facing the eye, [x0, x1] x [y0, y1] at eye depth z (< 0). */
static void square(ff_context *ctx, float x0, float y0, float x1, float y1, float z,
                   const float uv[12])
{
    const float pos[18] = { x0, y0, z, x1, y0, z, x1, y1, z, x0, y0, z, x1, y1, z, x0, y1, z };
    const float nrm[18] = { 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1 };
    ff_draw_triangles(ctx, 6, pos, nrm, uv);
}

static const uint8_t *pixel(const uint8_t *rgb, int x, int y) { return rgb + 3 * (y * W + x); }

static void expect_rgb(const uint8_t *rgb, int x, int y, int r, int g, int b)
{
    const uint8_t *p = pixel(rgb, x, y);
    if (p[0] != r || p[1] != g || p[2] != b) {
        print_message("pixel (%d, %d) is (%d, %d, %d), expected (%d, %d, %d)\n", x, y, p[0], p[1],
                      p[2], r, g, b);
        fail();
    }
}

/* Two squares, the left half of the view at eye distance 2, the right at
** 4: the nearest is white, the farthest dark grey (40), the legend says 2
** and 4. */
static void test_depth(void **state)
{
    (void)state;
    ff_context *ctx = viewing(FF_VIEW_DEPTH);
    square(ctx, -2, -2, 0, 2, -2, NULL);
    square(ctx, 0, -4, 4, 4, -4, NULL);
    uint8_t rgb[W * H * 3];
    ff_read_rgb(ctx, rgb);
    expect_rgb(rgb, 4, 16, 255, 255, 255);
    expect_rgb(rgb, 28, 16, 40, 40, 40);
    char legend[512];
    ff_view_legend(ctx, legend, sizeof legend);
    assert_non_null(strstr(legend, "white 2 (nearest) to dark grey 4 (farthest)"));
    ff_context_destroy(ctx);
}

/* Overlapping squares: one fragment blue, two green, whatever passes. */
static void test_overdraw(void **state)
{
    (void)state;
    ff_context *ctx = viewing(FF_VIEW_OVERDRAW);
    square(ctx, -2, -2, 1, 2, -2, NULL);
    square(ctx, -1, -2, 2, 2, -3, NULL);       /* behind, overlapping: fails there */
    uint8_t rgb[W * H * 3];
    ff_read_rgb(ctx, rgb);
    expect_rgb(rgb, 2, 16, 30, 60, 200);       /* the first only */
    expect_rgb(rgb, 16, 16, 40, 180, 60);      /* both */
    expect_rgb(rgb, 28, 16, 0, 0, 0);          /* neither */
    expect_rgb(rgb, 25, 16, 30, 60, 200);      /* the second only (x 1 to 2 at depth 3: pixels 24 to 26) */
    ff_context_destroy(ctx);
}

/* A square facing the eye: the normal (0, 0, 1) shows as (128, 128, 255). */
static void test_normals(void **state)
{
    (void)state;
    ff_context *ctx = viewing(FF_VIEW_NORMALS);
    square(ctx, -2, -2, 2, 2, -2, NULL);
    uint8_t rgb[W * H * 3];
    ff_read_rgb(ctx, rgb);
    expect_rgb(rgb, 16, 16, 128, 128, 255);
    ff_context_destroy(ctx);
}

/* A 4x4 texture stretched over the whole frame is magnified: level 0
** (red) everywhere; a 256x256 one on a few pixels is minified (not red). */
static void test_mip(void **state)
{
    (void)state;
    static uint8_t texels[256 * 256 * 4];
    for (size_t i = 0; i < sizeof texels; i++) texels[i] = (uint8_t)(i * 37);
    const float uv[12] = { 0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1 };
    for (int big = 0; big < 2; big++) {
        ff_context *ctx = viewing(FF_VIEW_MIP);
        unsigned id;
        ff_error err;
        assert_int_equal(ff_texture_create(ctx, big ? 256 : 4, big ? 256 : 4, texels, &id, &err), 0);
        ff_bind_texture(ctx, id);
        ff_enable(ctx, FF_TEXTURE_2D, 1);
        square(ctx, -2, -2, 2, 2, -2, uv);
        uint8_t rgb[W * H * 3];
        ff_read_rgb(ctx, rgb);
        if (!big) {
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++) expect_rgb(rgb, x, y, 255, 0, 0);
        } else {
            const uint8_t *p = pixel(rgb, 16, 16);
            assert_false(p[0] == 255 && p[1] == 0 && p[2] == 0);
        }
        ff_context_destroy(ctx);
    }
}

/* The two triangles of a square: two colours, each triangle one. */
static void test_triangles(void **state)
{
    (void)state;
    ff_context *ctx = viewing(FF_VIEW_TRIANGLES);
    square(ctx, -2, -2, 2, 2, -2, NULL);
    uint8_t rgb[W * H * 3];
    ff_read_rgb(ctx, rgb);
    const uint8_t *below = pixel(rgb, 28, 28), *above = pixel(rgb, 4, 4);
    assert_memory_not_equal(below, above, 3);
    assert_memory_equal(pixel(rgb, 26, 30), below, 3);     /* the same triangle */
    assert_memory_equal(pixel(rgb, 2, 8), above, 3);
    ff_context_destroy(ctx);
}

/* A lit square whose material has only emission shows it under the
** emission view, and black under the specular view (no specular colour). */
static void test_lighting_terms(void **state)
{
    (void)state;
    for (int view = 0; view < 2; view++) {
        ff_context *ctx = viewing(view ? FF_VIEW_SPECULAR : FF_VIEW_EMISSION);
        ff_enable(ctx, FF_LIGHTING, 1);
        ff_enable(ctx, FF_LIGHT0, 1);
        const float emission[4] = { 0.2f, 0.4f, 0.6f, 1 };
        ff_material(ctx, FF_EMISSION, emission);
        square(ctx, -2, -2, 2, 2, -2, NULL);
        uint8_t rgb[W * H * 3];
        ff_read_rgb(ctx, rgb);
        if (view) expect_rgb(rgb, 16, 16, 0, 0, 0);
        else expect_rgb(rgb, 16, 16, 51, 102, 153);
        ff_context_destroy(ctx);
    }
}

/* The uv view: s and t's fractions; at the square's centre s = t = 0.5. */
static void test_uv(void **state)
{
    (void)state;
    ff_context *ctx = viewing(FF_VIEW_UV);
    const float uv[12] = { 0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1 };
    square(ctx, -2, -2, 2, 2, -2, uv);
    uint8_t rgb[W * H * 3];
    ff_read_rgb(ctx, rgb);
    const uint8_t *p = pixel(rgb, 16, 16);     /* centre (16.5, 16.5): s = 0.516, t = 0.484 */
    assert_true(p[0] >= 128 && p[0] <= 136 && p[1] >= 119 && p[1] <= 127 && p[2] == 0);
    ff_context_destroy(ctx);
}

/* The tiles view (the fast pipeline's): with no threads, the tiles a
** square reaches are this thread's red, the others black. */
static void test_tiles(void **state)
{
    (void)state;
    ff_error err;
    ff_context *ctx;
    assert_int_equal(ff_context_create(&ctx, 256, 128, &err), 0);
    assert_int_equal(ff_set_view(ctx, FF_VIEW_TILES, &err), 0);
    ff_clear(ctx);
    const float left[18] = { -1, -1, 0, -0.1f, -1, 0, -0.1f, 1, 0, -1, -1, 0, -0.1f, 1, 0, -1, 1, 0 };
    ff_draw_triangles(ctx, 6, left, NULL, NULL);
    static uint8_t rgb[256 * 128 * 3];
    ff_read_rgb(ctx, rgb);
    const uint8_t *in = rgb + 3 * (32 * 256 + 32), *out = rgb + 3 * (32 * 256 + 224);
    assert_true(in[0] > 150 && in[1] < 100 && in[2] < 100);     /* red, bright */
    assert_int_equal(out[0] + out[1] + out[2], 0);
    char legend[512];
    ff_view_legend(ctx, legend, sizeof legend);
    assert_non_null(strstr(legend, "1 thread(s) drew"));
    ff_context_destroy(ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_depth),     cmocka_unit_test(test_overdraw),
        cmocka_unit_test(test_normals),   cmocka_unit_test(test_mip),
        cmocka_unit_test(test_triangles), cmocka_unit_test(test_lighting_terms),
        cmocka_unit_test(test_uv),        cmocka_unit_test(test_tiles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
