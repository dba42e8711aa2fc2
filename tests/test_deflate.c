/*
** test_deflate.c: the PNG writer's run coder (src/io/deflate.h) makes
** streams zlib reads back to the same bytes, with the right Adler-32, for
** runs of every length around the code's limits, for bytes that never
** repeat, and for random data; and the same input gives the same bytes.
*/
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>
#include <zlib.h>

#include "io/deflate.h"

/* Compresses in, checks the stream's size against the bound and that
** zlib inflates it (checking the Adler-32 itself) to exactly in. Returns
** the stream's size. */
static size_t round_trip(const uint8_t *in, size_t n)
{
    uint8_t *z = malloc(FF__DEFLATE_RUNS_BOUND(n));
    assert_non_null(z);
    /* Poison: a byte the coder forgot to write shows. */
    memset(z, 0xA5, FF__DEFLATE_RUNS_BOUND(n));
    const size_t zn = ff__deflate_runs(in, n, z);
    assert_true(zn <= FF__DEFLATE_RUNS_BOUND(n));
    uint8_t *back = malloc(n + 1);
    assert_non_null(back);
    uLongf back_n = (uLongf)n + 1;
    assert_int_equal(uncompress(back, &back_n, z, (uLong)zn), Z_OK);
    assert_int_equal(back_n, n);
    assert_memory_equal(back, in, n);
    /* The trailer is zlib's own Adler-32 of the input. */
    const uint32_t adler = (uint32_t)adler32(adler32(0, NULL, 0), in, (uInt)n);
    const uint32_t got = (uint32_t)z[zn - 4] << 24 | (uint32_t)z[zn - 3] << 16 |
                         (uint32_t)z[zn - 2] << 8 | z[zn - 1];
    assert_int_equal(got, adler);
    free(back);
    free(z);
    return zn;
}

static void test_empty_and_tiny(void **state)
{
    (void)state;
    const uint8_t bytes[4] = { 7, 7, 7, 7 };
    for (size_t n = 0; n <= 4; n++) round_trip(bytes, n);
}

/* A run after a literal, of every length up to three copies and a bit:
** the lengths where a copy ends (258), where one or two bytes are left
** over, and around the length codes' bases. */
static void test_runs_of_every_length(void **state)
{
    (void)state;
    enum { MAX = 3 * 258 + 8 };
    uint8_t buf[MAX + 3];
    for (size_t len = 1; len <= MAX; len++) {
        buf[0] = 9;
        memset(buf + 1, 9, len);
        buf[len + 1] = 200;       /* a literal after the run, with a 9-bit code */
        buf[len + 2] = 0;
        round_trip(buf, len + 3);
    }
}

/* A long run is cheap: 13 bits a copy of 258. */
static void test_long_run_is_small(void **state)
{
    (void)state;
    const size_t n = 6u << 20;
    uint8_t *zeros = calloc(n, 1);
    assert_non_null(zeros);
    const size_t zn = round_trip(zeros, n);
    assert_true(zn < n / 258 * 13 / 8 + 64);
    free(zeros);
}

/* No byte repeats: all literals, the bound's worst case (9 bits each for
** bytes 144 to 255), past the Adler-32's reduction points. */
static void test_literals(void **state)
{
    (void)state;
    const size_t n = 3 * 5552 + 17;
    uint8_t *in = malloc(n);
    assert_non_null(in);
    for (size_t i = 0; i < n; i++) in[i] = (uint8_t)(144 + i % 112);
    round_trip(in, n);
    for (size_t i = 0; i < n; i++) in[i] = (uint8_t)(255 - (i & 1));
    round_trip(in, n);
    free(in);
}

/* Random data with runs of random lengths mixed in, many seeds. */
static void test_random(void **state)
{
    (void)state;
    uint32_t s = 12345;
    for (int seed = 0; seed < 200; seed++) {
        const size_t n = 1 + (size_t)(seed * 997) % 40000;
        uint8_t *in = malloc(n);
        assert_non_null(in);
        size_t i = 0;
        while (i < n) {
            s = s * 1664525u + 1013904223u;
            const uint8_t v = (uint8_t)(s >> 24);
            size_t len = (s >> 8) % 4 == 0 ? (s >> 12) % 700 : 1;
            for (; len > 0 && i < n; len--) in[i++] = v;
        }
        round_trip(in, n);
        free(in);
    }
}

/* The same input gives the same bytes (nothing but the input counts). */
static void test_same_bytes(void **state)
{
    (void)state;
    uint8_t in[5000];
    for (size_t i = 0; i < sizeof in; i++) in[i] = (uint8_t)((i / 40) * 37);
    uint8_t a[FF__DEFLATE_RUNS_BOUND(sizeof in)], b[FF__DEFLATE_RUNS_BOUND(sizeof in)];
    memset(a, 1, sizeof a);
    memset(b, 2, sizeof b);
    const size_t na = ff__deflate_runs(in, sizeof in, a);
    const size_t nb = ff__deflate_runs(in, sizeof in, b);
    assert_int_equal(na, nb);
    assert_memory_equal(a, b, na);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_empty_and_tiny),
        cmocka_unit_test(test_runs_of_every_length),
        cmocka_unit_test(test_long_run_is_small),
        cmocka_unit_test(test_literals),
        cmocka_unit_test(test_random),
        cmocka_unit_test(test_same_bytes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
