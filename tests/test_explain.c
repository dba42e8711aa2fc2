/*
** test_explain.c: a pixel's history (ff_explain_pixel, src/reference/
** explain.c) reports the pipeline's own numbers, checked here on a
** triangle worked out by hand: identity matrices, so clip space is object
** space, on an 8x8 frame.
**
**   v0 (-1, -1, 0), v1 (1, -1, 0), v2 (-1, 1, 0), w = 1, unlit, colour (0.25, 0.5, 1)
**   window (doc/pipeline.md §4): x = 4 x_d + 4, y (rows from the top) = -4 y_d + 4,
**     z = z_d / 2 + 1/2: w0 (0, 8, 0.5), w1 (8, 8, 0.5), w2 (0, 0, 0.5)
**   snapped: X = rint((x - 1/2) 256), Y = 7 * 256 - rint((y - 1/2) 256) (GL rows):
**     (-128, -128), (1920, -128), (-128, 1920)
**   pixel (2, 5): centre (2.5, 5.5); weights 1 - 2.5/8 - 2.5/8, 2.5/8, 2.5/8
**   depth 0.5 -> rint(0.5 (2^24 - 1)) = 8388608 (a tie, to even), against the clear's 16777215
**   colour: rint(255 0.25) = 64, rint(255 0.5) = 128 (a tie, to even), 255
** A second triangle, the same but further (z_d = 0.6: 0.8 in the window),
** reaches the pixel and fails the depth test.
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

static char *history(void)
{
    ff_error err;
    ff_context *ctx;
    assert_int_equal(ff_context_create(&ctx, 8, 8, &err), 0);
    ff_enable(ctx, FF_DEPTH_TEST, 1);
    ff_clear(ctx);
    FILE *out = tmpfile();
    assert_non_null(out);
    ff_explain_pixel(ctx, 2, 5, out);
    ff_label(ctx, "hand.3d");
    ff_color(ctx, 0.25f, 0.5f, 1.0f, 1.0f);
    const float near[9] = { -1, -1, 0, 1, -1, 0, -1, 1, 0 };
    const float far[9] = { -1, -1, 0.6f, 1, -1, 0.6f, -1, 1, 0.6f };
    ff_draw_triangles(ctx, 3, near, NULL, NULL);
    ff_draw_triangles(ctx, 3, far, NULL, NULL);
    uint8_t rgb[8 * 8 * 3];
    ff_read_rgb(ctx, rgb);
    const uint8_t *p = rgb + 3 * (5 * 8 + 2);
    assert_int_equal(p[0], 64);
    assert_int_equal(p[1], 128);
    assert_int_equal(p[2], 255);
    ff_context_destroy(ctx);
    const long size = ftell(out);
    assert_true(size > 0);
    char *text = calloc((size_t)size + 1, 1);
    assert_non_null(text);
    rewind(out);
    assert_int_equal(fread(text, 1, (size_t)size, out), (size_t)size);
    fclose(out);
    return text;
}

static void expect(const char *text, const char *line)
{
    if (!strstr(text, line)) {
        print_message("missing from the history: %s\n--- history:\n%s", line, text);
        fail();
    }
}

static void test_hand_computed_triangle(void **state)
{
    (void)state;
    char *text = history();
    expect(text, "fragment 1: hand.3d, draw call 1, triangle 0\n");
    expect(text, "clip (-1, -1, 0, 1)");
    expect(text, "w0 (0, 8, 0.5)  (-128, -128)");
    expect(text, "w1 (8, 8, 0.5)  (1920, -128)");
    expect(text, "w2 (0, 0, 0.5)  (-128, 1920)");
    expect(text, "barycentric weights (screen space): 0.375, 0.3125, 0.3125");
    expect(text, "z 0.5 -> 8388608 against 16777215 stored: passes (GL_LESS)");
    expect(text, "interpolated (0.25, 0.5, 1)");
    expect(text, "written (doc/pipeline.md §7): (64, 128, 255)");
    /* The second one, behind. */
    expect(text, "fragment 2: hand.3d, draw call 2, triangle 0\n");
    expect(text, "z 0.800000012 -> 13421772 against 8388608 stored: fails");
    expect(text, "  not written\n");
    assert_null(strstr(text, "fragment 3"));
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hand_computed_triangle),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
