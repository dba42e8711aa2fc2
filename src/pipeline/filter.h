/*
** filter.h: the 8-bit texel filter (doc/pipeline.md §6), on RGBA8 texels packed in a
** uint32_t with R in the low byte (the colour buffer's layout).
**
** The arithmetic is llvmpipe's (lp_bld_sample_aos.c): each linear step is
**     lerp(a, b, w) = (a (256 - w) + b w + 128) >> 8,   0 <= w <= 255,
** on every channel, which equals a + ((b - a) w + 128) >> 8 rounded half up.
** Two versions compute exactly that: the portable one below is the
** definition (the four channels in the four 16-bit lanes of a uint64_t; a
** lane holds at most 255 * 256 + 128 < 2^16, so lanes never carry into each
** other), and an SSE2 one does the same in eight 16-bit lanes of a vector
** register (x86-64's baseline; pmullw keeps the low 16 bits, which are the
** whole product here). test_texture checks that they agree.
*/
#ifndef FF_FILTER_H
#define FF_FILTER_H

#include <stdint.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include "vec4.h"

/* A texel as stored (bytes R, G, B, A) to its packed value, on any byte order. */
static inline uint32_t ff_rgba_load(const uint8_t *t)
{
    return (uint32_t)t[0] | (uint32_t)t[1] << 8 | (uint32_t)t[2] << 16 | (uint32_t)t[3] << 24;
}

/* ---- portable: SWAR in a uint64_t --------------------------------------- */

static inline uint64_t ff_swar_expand(uint32_t c)
{
    uint64_t v = c;
    v = (v | v << 16) & 0x0000FFFF0000FFFFu;
    return (v | v << 8) & 0x00FF00FF00FF00FFu;
}

static inline uint32_t ff_swar_pack(uint64_t v)
{
    v = (v | v >> 8) & 0x0000FFFF0000FFFFu;
    return (uint32_t)(v | v >> 16);
}

static inline uint64_t ff_swar_lerp(uint64_t a, uint64_t b, unsigned w)
{
    return ((a * (256u - w) + b * w + 0x0080008000800080u) >> 8) & 0x00FF00FF00FF00FFu;
}

/* Bilinear: a0 b0 along s on the lower row, a1 b1 on the upper, then along t. */
static inline uint32_t ff_bilinear_portable(uint32_t a0, uint32_t b0, uint32_t a1, uint32_t b1,
                                            unsigned wu, unsigned wv)
{
    const uint64_t lo = ff_swar_lerp(ff_swar_expand(a0), ff_swar_expand(b0), wu);
    const uint64_t hi = ff_swar_lerp(ff_swar_expand(a1), ff_swar_expand(b1), wu);
    return ff_swar_pack(ff_swar_lerp(lo, hi, wv));
}

static inline uint32_t ff_lerp_rgba_portable(uint32_t a, uint32_t b, unsigned w)
{
    return ff_swar_pack(ff_swar_lerp(ff_swar_expand(a), ff_swar_expand(b), w));
}

/* ---- SSE2: the same lerp in eight 16-bit lanes ---------------------------- */

#if defined(__SSE2__)
/* Each 16-bit lane with a weight of its own (w: 0 to 255 in each lane). */
static inline __m128i ff_sse2_lerp_lanes(__m128i a, __m128i b, __m128i w)
{
    const __m128i wa = _mm_sub_epi16(_mm_set1_epi16(256), w);
    const __m128i sum = _mm_add_epi16(_mm_add_epi16(_mm_mullo_epi16(a, wa), _mm_mullo_epi16(b, w)),
                                      _mm_set1_epi16(128));
    return _mm_srli_epi16(sum, 8);
}

static inline __m128i ff_sse2_lerp(__m128i a, __m128i b, unsigned w)
{
    return ff_sse2_lerp_lanes(a, b, _mm_set1_epi16((short)w));
}

static inline uint32_t ff_bilinear_sse2(uint32_t a0, uint32_t b0, uint32_t a1, uint32_t b1,
                                        unsigned wu, unsigned wv)
{
    const __m128i zero = _mm_setzero_si128();
    /* Lanes 0-3 the lower row, 4-7 the upper: one lerp does both along s. */
    const __m128i a = _mm_unpacklo_epi8(_mm_unpacklo_epi32(_mm_cvtsi32_si128((int)a0),
                                                           _mm_cvtsi32_si128((int)a1)), zero);
    const __m128i b = _mm_unpacklo_epi8(_mm_unpacklo_epi32(_mm_cvtsi32_si128((int)b0),
                                                           _mm_cvtsi32_si128((int)b1)), zero);
    const __m128i s = ff_sse2_lerp(a, b, wu);
    const __m128i t = ff_sse2_lerp(s, _mm_srli_si128(s, 8), wv);
    return (uint32_t)_mm_cvtsi128_si32(_mm_packus_epi16(t, t));
}

static inline uint32_t ff_lerp_rgba_sse2(uint32_t a, uint32_t b, unsigned w)
{
    const __m128i zero = _mm_setzero_si128();
    const __m128i t = ff_sse2_lerp(_mm_unpacklo_epi8(_mm_cvtsi32_si128((int)a), zero),
                                   _mm_unpacklo_epi8(_mm_cvtsi32_si128((int)b), zero), w);
    return (uint32_t)_mm_cvtsi128_si32(_mm_packus_epi16(t, t));
}
#endif

/* ff_lerp_rgba on four packed texels at once (the blend between mipmap
** levels of a quad's four pixels). */
static inline v4u ff_lerp_rgba4_portable(v4u a, v4u b, unsigned w)
{
    const v4u r = { ff_lerp_rgba_portable(a[0], b[0], w), ff_lerp_rgba_portable(a[1], b[1], w),
                    ff_lerp_rgba_portable(a[2], b[2], w), ff_lerp_rgba_portable(a[3], b[3], w) };
    return r;
}

#if defined(__SSE2__)
static inline v4u ff_lerp_rgba4_sse2(v4u a, v4u b, unsigned w)
{
    const __m128i zero = _mm_setzero_si128(), A = (__m128i)a, B = (__m128i)b;
    const __m128i lo = ff_sse2_lerp(_mm_unpacklo_epi8(A, zero), _mm_unpacklo_epi8(B, zero), w);
    const __m128i hi = ff_sse2_lerp(_mm_unpackhi_epi8(A, zero), _mm_unpackhi_epi8(B, zero), w);
    return (v4u)_mm_packus_epi16(lo, hi);
}
#endif

/* What the sampler uses. */
#if defined(__SSE2__)
#define ff_bilinear ff_bilinear_sse2
#define ff_lerp_rgba ff_lerp_rgba_sse2
#define ff_lerp_rgba4 ff_lerp_rgba4_sse2
#else
#define ff_bilinear ff_bilinear_portable
#define ff_lerp_rgba ff_lerp_rgba_portable
#define ff_lerp_rgba4 ff_lerp_rgba4_portable
#endif

#endif
