/*
** deflate.c: runs and literals in one fixed-Huffman block (see deflate.h;
** the format is RFC 1950 around RFC 1951).
*/
#include "deflate.h"

#include <string.h>

#define ADLER_MOD 65521u
/* The most bytes summed before a and b must be reduced (zlib's NMAX):
** 255 n (n + 1) / 2 + (n + 1) (ADLER_MOD - 1) stays below 2^32. */
#define ADLER_NMAX 5552

/* The longest copy one length code says, and the fewest. */
#define RUN_MAX 258
#define RUN_MIN 3

/* A code ready to go out: its bits in the order the stream takes them
** (Huffman codes are sent from their first bit, so they are reversed
** here; extra bits are sent as they are) and how many there are. */
typedef struct {
    uint32_t bits;
    uint32_t count;
} code;

/* The stream is written least significant bit first, 32 bits at a time. */
typedef struct {
    uint8_t *out;
    size_t pos;
    uint64_t acc;
    unsigned filled;
} bit_writer;

static void put_bits(bit_writer *w, uint32_t bits, unsigned count)
{
    w->acc |= (uint64_t)bits << w->filled;
    w->filled += count;
    if (w->filled >= 32) {
        for (int k = 0; k < 4; k++) w->out[w->pos++] = (uint8_t)(w->acc >> (8 * k));
        w->acc >>= 32;
        w->filled -= 32;
    }
}

static uint32_t reversed(uint32_t c, unsigned count)
{
    uint32_t r = 0;
    for (unsigned k = 0; k < count; k++) r |= ((c >> k) & 1u) << (count - 1 - k);
    return r;
}

/* RFC 1951 3.2.6: the fixed code of literal/length symbol s (0..287). */
static code fixed_code(unsigned s)
{
    code c;
    if (s < 144)      c = (code){ 0x30u + s, 8 };
    else if (s < 256) c = (code){ 0x190u + (s - 144), 9 };
    else if (s < 280) c = (code){ s - 256, 7 };
    else              c = (code){ 0xC0u + (s - 280), 8 };
    c.bits = reversed(c.bits, c.count);
    return c;
}

/* RFC 1951 3.2.5: the length symbols' first lengths and extra bits. */
static const uint16_t length_base[29] = {
    3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31,
    35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258,
};
static const uint8_t length_extra[29] = {
    0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2,
    3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0,
};

/* The codes of one call: each byte as a literal, and each copy length
** 3..258 with its extra bits and distance 1 (distance symbol 0, five zero
** bits) after it, so a copy goes out in one put. */
typedef struct {
    code literal[256];
    code copy[RUN_MAX + 1];
} code_table;

static void make_table(code_table *t)
{
    for (unsigned b = 0; b < 256; b++) t->literal[b] = fixed_code(b);
    for (unsigned s = 0; s < 29; s++) {
        const unsigned last = s == 28 ? RUN_MAX : length_base[s + 1] - 1u;
        const code c = fixed_code(257 + s);
        for (unsigned len = length_base[s]; len <= last; len++) {
            const uint32_t extra = len - length_base[s];
            t->copy[len].bits = c.bits | extra << c.count;
            t->copy[len].count = c.count + length_extra[s] + 5;
        }
    }
}

/* How many bytes from p on (at most end - p) equal b: eight at a time. */
static size_t run_length(const uint8_t *p, const uint8_t *end, uint8_t b)
{
    const uint8_t *q = p;
    const uint64_t all = 0x0101010101010101ull * b;
    /* Thirty-two bytes a step while they all match: the sky of a frame is
    ** megabytes of one run, so this loop runs at memory speed. */
    while (end - q >= 32) {
        uint64_t w[4];
        memcpy(w, q, 32);
        if (((w[0] ^ all) | (w[1] ^ all) | (w[2] ^ all) | (w[3] ^ all)) != 0) break;
        q += 32;
    }
    while (end - q >= 8) {
        uint64_t w;
        memcpy(&w, q, 8);
        if (w != all) break;
        q += 8;
    }
    while (q < end && *q == b) q++;
    return (size_t)(q - p);
}

size_t ff__deflate_runs(const uint8_t *in, size_t n, uint8_t *out)
{
    code_table t;
    make_table(&t);
    bit_writer w = { out, 0, 0, 0 };
    w.out[w.pos++] = 0x78;      /* deflate, 32 KB window */
    w.out[w.pos++] = 0x01;      /* no dictionary; the check bits make 0x7801 a multiple of 31 */
    put_bits(&w, 1u | 1u << 1, 3);  /* the last block; fixed codes */

    uint32_t a = 1, b = 0;      /* Adler-32 (RFC 1950 section 8.2) */
    unsigned unreduced = 0;
    size_t i = 0;
    while (i < n) {
        if (i > 0 && n - i >= RUN_MIN && in[i] == in[i - 1] && in[i + 1] == in[i - 1] &&
            in[i + 2] == in[i - 1]) {
            const uint8_t v = in[i - 1];
            size_t run = RUN_MIN + run_length(in + i + RUN_MIN, in + n, v);
            /* Adler-32 over `run` bytes of v at once: a gains run v, and b
            ** gains a before each byte plus v (1 + 2 + ... + run). */
            a %= ADLER_MOD;
            b %= ADLER_MOD;
            const uint64_t r = run;
            b = (uint32_t)((b + r % ADLER_MOD * a + (r * (r + 1) / 2) % ADLER_MOD * v) % ADLER_MOD);
            a = (uint32_t)((a + r % ADLER_MOD * v) % ADLER_MOD);
            unreduced = 0;
            i += run;
            for (; run >= RUN_MIN; run -= run > RUN_MAX ? RUN_MAX : run) {
                const code c = t.copy[run > RUN_MAX ? RUN_MAX : run];
                put_bits(&w, c.bits, c.count);
            }
            for (; run > 0; run--) put_bits(&w, t.literal[v].bits, t.literal[v].count);
            continue;
        }
        const uint8_t v = in[i++];
        put_bits(&w, t.literal[v].bits, t.literal[v].count);
        a += v;
        b += a;
        if (++unreduced == ADLER_NMAX) {
            a %= ADLER_MOD;
            b %= ADLER_MOD;
            unreduced = 0;
        }
    }
    a %= ADLER_MOD;
    b %= ADLER_MOD;

    const code end = fixed_code(256);
    put_bits(&w, end.bits, end.count);
    while (w.filled > 0) {      /* the block's last bits, padded to a byte */
        w.out[w.pos++] = (uint8_t)w.acc;
        w.acc >>= 8;
        w.filled = w.filled > 8 ? w.filled - 8 : 0;
    }
    const uint32_t adler = b << 16 | a;
    for (int k = 3; k >= 0; k--) w.out[w.pos++] = (uint8_t)(adler >> (8 * k));
    return w.pos;
}
