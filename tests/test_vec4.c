/*
** test_vec4.c: the lane helpers of vec4.h, the scalar ones of exactmath.h
** and the texel filter of filter.h
** give exactly what the scalar expressions they stand for give (rintf,
** floorf, the clamp, the lerp), for special values (NaN, infinities, signed
** zeros, ties, the 2^23 boundary) and for a million pseudo-random inputs.
**
** Built twice: as it is (SSE2 on x86-64) and, as test_vec4_portable, with
** __SSE2__ undefined, so that the portable code, which other machines run,
** is checked here too.
*/
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "pipeline/exactmath.h"
#include "pipeline/vec4.h"
#include "pipeline/filter.h"

enum { RANDOM_CASES = 1000000 };

static uint32_t next_random(uint32_t *state)      /* xorshift32 */
{
    uint32_t x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return *state = x;
}

static float from_bits(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static uint32_t to_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static const float special[] = {
    0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 1.5f, 2.5f, -0.5f, -1.5f, 0.49999997f, 0.99999994f,
    1.00000012f, 255.0f, 254.5f, 255.5f, 8388607.5f, 8388608.0f, 8388609.0f, 8388610.0f,
    -8388607.5f, -8388608.0f, -8388609.0f, 16777215.0f, 16777216.0f, 1e-45f, -1e-45f,
    1.17549435e-38f, 1e9f, 2147483520.0f, 3.0e38f, INFINITY, -INFINITY, NAN, -NAN,
};
enum { SPECIAL = sizeof special / sizeof special[0] };

static int same_float(float a, float b)
{
    return (isnan(a) && isnan(b)) || to_bits(a) == to_bits(b);
}

/* Runs a lane helper on x in lane k (other lanes: 0) and returns lane k. */
static float lane_of(v4f (*fn)(v4f), float x, int k)
{
    v4f v = { 0, 0, 0, 0 };
    v[k] = x;
    return fn(v)[k];
}

static v4f clamp_one(v4f c) { return v4_clamp(c, 1.0f); }
static v4f clamp_255(v4f c) { return v4_clamp(c, 255.0f); }

static float clamp_scalar(float c, float hi) { return c > 0.0f ? (c < hi ? c : hi) : 0.0f; }

static void check_float_helpers(float x, int k)
{
    if (!same_float(lane_of(clamp_one, x, k), clamp_scalar(x, 1.0f)))
        fail_msg("v4_clamp(%a, 1) = %a, scalar %a", (double)x,
                 (double)lane_of(clamp_one, x, k), (double)clamp_scalar(x, 1.0f));
    if (!same_float(lane_of(clamp_255, x, k), clamp_scalar(x, 255.0f)))
        fail_msg("v4_clamp(%a, 255) differs", (double)x);
    if (!same_float(lane_of(v4_floor, x, k), floorf(x)))
        fail_msg("v4_floor(%a) = %a, floorf %a", (double)x, (double)lane_of(v4_floor, x, k),
                 (double)floorf(x));
    if (k == 0 && !same_float(ff_floorf(x), floorf(x)))
        fail_msg("ff_floorf(%a) = %a, floorf %a", (double)x, (double)ff_floorf(x), (double)floorf(x));
    /* ff_rint_small: equal as numbers (its zeros are +0, see exactmath.h). */
    if (k == 0 && fabsf(x) < 4194304.0f && !(ff_rint_small(x) == rintf(x)))
        fail_msg("ff_rint_small(%a) = %a, rintf %a", (double)x, (double)ff_rint_small(x), (double)rintf(x));
    /* v4_rint_to_int: defined on [0, 2^31). */
    if (x >= 0.0f && x < 2147483648.0f) {
        v4f v = { 0, 0, 0, 0 };
        v[k] = x;
        const int32_t got = v4_rint_to_int(v)[k], want = (int32_t)rintf(x);
        if (got != want) fail_msg("v4_rint_to_int(%a) = %d, rintf %d", (double)x, got, want);
    }
}

static void test_float_helpers(void **state)
{
    (void)state;
    for (int i = 0; i < SPECIAL; i++)
        for (int k = 0; k < 4; k++) check_float_helpers(special[i], k);
    uint32_t r = 12345;
    for (int i = 0; i < RANDOM_CASES; i++) {
        /* Half any bit pattern, half in [0, 2^25), where the roundings matter. */
        const uint32_t u = next_random(&r);
        const float x = i & 1 ? from_bits(u) : (float)(u >> 7) / 4.0f;
        check_float_helpers(x, i & 3);
    }
}

static void test_min_and_movemask(void **state)
{
    (void)state;
    for (int i = 0; i < SPECIAL; i++)
        for (int j = 0; j < SPECIAL; j++) {
            const float a = special[i], b = special[j];
            const v4f va = { a, b, a, 0 }, vb = { b, a, 1, a };
            const v4f m = v4_min(va, vb);
            for (int k = 0; k < 4; k++) {
                const float want = va[k] < vb[k] ? va[k] : vb[k];
                if (!same_float(m[k], want)) fail_msg("v4_min(%a, %a) differs", (double)va[k], (double)vb[k]);
            }
        }
    for (unsigned bits = 0; bits < 16; bits++) {
        const v4i m = { bits & 1 ? -1 : 0, bits & 2 ? -1 : 0, bits & 4 ? -1 : 0, bits & 8 ? -1 : 0 };
        assert_int_equal(v4_movemask(m), bits);
    }
}

/* The filter's definition, channel by channel. */
static unsigned lerp_scalar(unsigned a, unsigned b, unsigned w)
{
    return (a * (256u - w) + b * w + 128u) >> 8;
}

static void test_filter(void **state)
{
    (void)state;
    uint32_t r = 777;
    for (int i = 0; i < RANDOM_CASES; i++) {
        uint32_t t[4];
        for (int k = 0; k < 4; k++) t[k] = next_random(&r);
        /* Extremes often: all-0 and all-255 channels, weights 0, 1, 128, 255. */
        if (i % 7 == 0) t[i % 4] = 0xFFFFFFFFu;
        if (i % 11 == 0) t[(i + 1) % 4] = 0;
        const uint32_t w = next_random(&r);
        const unsigned wu = i % 13 == 0 ? 255u : w & 255u, wv = i % 17 == 0 ? 0u : (w >> 8) & 255u;
        uint32_t want = 0, want_lerp = 0;
        for (int ch = 0; ch < 4; ch++) {
            const unsigned a0 = t[0] >> (8 * ch) & 255, b0 = t[1] >> (8 * ch) & 255;
            const unsigned a1 = t[2] >> (8 * ch) & 255, b1 = t[3] >> (8 * ch) & 255;
            want |= lerp_scalar(lerp_scalar(a0, b0, wu), lerp_scalar(a1, b1, wu), wv) << (8 * ch);
            want_lerp |= lerp_scalar(a0, b0, wu) << (8 * ch);
        }
        const uint32_t got = ff_bilinear(t[0], t[1], t[2], t[3], wu, wv);
        if (got != want) fail_msg("bilinear %08x %08x %08x %08x w %u %u: %08x, want %08x",
                                  t[0], t[1], t[2], t[3], wu, wv, got, want);
        assert_int_equal(ff_lerp_rgba(t[0], t[1], wu), want_lerp);
        /* Four at once: lane 0 is (t0, t1), the others permutations. */
        const v4u a4 = { t[0], t[2], t[1], t[3] }, b4 = { t[1], t[3], t[0], t[2] };
        const v4u l4 = ff_lerp_rgba4(a4, b4, wu);
        assert_int_equal(l4[0], want_lerp);
        for (int k = 0; k < 4; k++) assert_int_equal(l4[k], ff_lerp_rgba_portable(a4[k], b4[k], wu));
        assert_int_equal(ff_bilinear_portable(t[0], t[1], t[2], t[3], wu, wv), want);
    }
    const uint8_t bytes[4] = { 1, 2, 3, 4 };
    assert_int_equal(ff_rgba_load(bytes), 0x04030201u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_float_helpers),
        cmocka_unit_test(test_min_and_movemask),
        cmocka_unit_test(test_filter),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
