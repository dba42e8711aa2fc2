/*
** texture_quad.h: the pieces of sampling a quad that the quad-at-a-time
** sampler (texture.c) and its two-quads-at-once twin (texture_avx2.c)
** share, inline in both (private to those two files; texture.c says how
** the filtering follows llvmpipe).
*/
#ifndef FF_PIPELINE_TEXTURE_QUAD_H
#define FF_PIPELINE_TEXTURE_QUAD_H

#include <math.h>
#include <string.h>
#include "filter.h"
#include "texture.h"
#include "vec4.h"

static inline int wrap_index(int i, int size, ff_wrap mode)
{
    if ((unsigned)i < (unsigned)size) return i;     /* the usual case: inside */
    if (mode == FF_CLAMP_TO_EDGE) return i < 0 ? 0 : size - 1;
    i %= size;
    return i < 0 ? i + size : i;
}

static inline const uint8_t *texel(const ff_mip_level *l, int i, int j)
{
    return l->texels + 4 * ((size_t)j * (size_t)l->width + (size_t)i);
}

/* fastlog2(x) = e + m - 1 for x = m 2^e, 1 <= m < 2 (llvmpipe's lp_build_fast_log2). */
static inline float fast_log2(float x)
{
    if (!(x > 0.0f)) return -1000.0f;
    if (x > 3.0e38f) return 128.0f;
    uint32_t bits;
    memcpy(&bits, &x, sizeof bits);
    const int biased = (int)(bits >> 23);
    if (biased == 0) {                  /* subnormal: frexpf normalises it */
        int e;
        const float m = frexpf(x, &e);  /* x = m 2^e with 1/2 <= m < 1 */
        return (float)(e - 1) + (2.0f * m - 1.0f);
    }
    /* A normal float is 1.f 2^(biased - 127): m - 1 from its own bits. */
    const uint32_t one_f = (bits & 0x7FFFFFu) | 0x3F800000u;
    float m;
    memcpy(&m, &one_f, sizeof m);
    return (float)(biased - 127) + (m - 1.0f);
}

/* texel_coord for the four pixels of a quad at once, in two steps: the
** wrap, which is the same on every level (done once for both levels of a
** trilinear sample), then the scale to a level's size. */
static inline v4f wrap4(v4f s, ff_wrap mode)
{
    return mode == FF_REPEAT ? s - v4_floor(s) : v4_clamp(s, 1.0f);
}

static inline v4i fixed_coord4(v4f u)
{
    /* u >= 0 or NaN, as in fixed_coord: NaN and huge values go to 1e9. */
    return v4_rint_to_int(v4_min(u * V4F(256.0f), V4F(1e9f))) - 128;
}

/* The bilinear sample of one pixel, (i0, j0) the lower-left texel of its
** footprint and (wu, wv) the weights. (Inlined by force: as a call per
** pixel it cost more than it saves.) */
__attribute__((always_inline))
static inline uint32_t linear_lane(const ff_mip_level *l, ff_wrap ws, ff_wrap wt, int i0, int j0,
                                   unsigned wu, unsigned wv)
{
    const int ia = wrap_index(i0, l->width, ws), ib = wrap_index(i0 + 1, l->width, ws);
    const int ja = wrap_index(j0, l->height, wt), jb = wrap_index(j0 + 1, l->height, wt);
    return ff_bilinear(ff_rgba_load(texel(l, ia, ja)), ff_rgba_load(texel(l, ib, ja)),
                       ff_rgba_load(texel(l, ia, jb)), ff_rgba_load(texel(l, ib, jb)), wu, wv);
}

__attribute__((always_inline))
static inline uint32_t nearest_lane(const ff_mip_level *l, ff_wrap ws, ff_wrap wt, int i, int j)
{
    return ff_rgba_load(texel(l, wrap_index(i, l->width, ws), wrap_index(j, l->height, wt)));
}

#if defined(__SSE2__)
/* A weight per pixel (32-bit lanes, 0 to 255) as the 16-bit lanes of two
** registers, each pixel's weight once per channel: pixels 0 and 1 in lo,
** 2 and 3 in hi. */
static inline void spread_weights(v4u w, __m128i *lo, __m128i *hi)
{
    __m128i w16 = _mm_packs_epi32((__m128i)w, (__m128i)w);  /* w0 w1 w2 w3 w0 w1 w2 w3 */
    w16 = _mm_unpacklo_epi16(w16, w16);                     /* w0 w0 w1 w1 w2 w2 w3 w3 */
    *lo = _mm_unpacklo_epi32(w16, w16);
    *hi = _mm_unpackhi_epi32(w16, w16);
}

/* ff_bilinear on two pixels unpacked to 16-bit lanes: along s on the lower
** row (a0, b0) and the upper (a1, b1), then along t. */
static inline __m128i bilinear_lanes(__m128i a0, __m128i b0, __m128i a1, __m128i b1, __m128i wu,
                                     __m128i wv)
{
    return ff_sse2_lerp_lanes(ff_sse2_lerp_lanes(a0, b0, wu), ff_sse2_lerp_lanes(a1, b1, wu), wv);
}

/* linear_lane for all four pixels at once, on a level whose sides are
** powers of two with GL_REPEAT both ways, the usual case: wrapping is a
** mask (i mod 2^k, negatives included, as wrap_index gives), a texel's
** offset a shift and an add, and the filter works on two pixels per
** register. The same texels and the same lerps as linear_lane, so the same
** result; every pixel is sampled, covered or not (the indices are always
** inside the level). */
static inline v4u linear4_repeat_pow2(const ff_mip_level *l, v4i i0, v4i j0, v4u wu, v4u wv)
{
    const __m128i one = _mm_set1_epi32(1);
    const __m128i wmask = _mm_set1_epi32(l->width - 1), hmask = _mm_set1_epi32(l->height - 1);
    const __m128i ia = _mm_and_si128((__m128i)i0, wmask);
    const __m128i ib = _mm_and_si128(_mm_add_epi32((__m128i)i0, one), wmask);
    const __m128i row_shift = _mm_cvtsi32_si128(__builtin_ctz((unsigned)l->width));
    const __m128i ra = _mm_sll_epi32(_mm_and_si128((__m128i)j0, hmask), row_shift);
    const __m128i jb = _mm_and_si128(_mm_add_epi32((__m128i)j0, one), hmask);
    const __m128i rb = _mm_sll_epi32(jb, row_shift);
    /* Texel numbers of the four corners (lower row a, upper row b). */
    const v4i aa = (v4i)_mm_add_epi32(ra, ia), ba = (v4i)_mm_add_epi32(rb, ia);
    const uint8_t *t = l->texels;
    __m128i wu_lo, wu_hi, wv_lo, wv_hi;
    spread_weights(wu, &wu_lo, &wu_hi);
    spread_weights(wv, &wv_lo, &wv_hi);
    const __m128i z = _mm_setzero_si128();
    if (!_mm_movemask_epi8(_mm_cmpeq_epi32(ia, wmask))) {
        /* No footprint wraps around the right edge (the usual case): each
        ** pixel's left and right texels are neighbours in memory, one
        ** 8-byte load a row. Pixels k and k + 1 of a row as the 32-bit
        ** lanes left k, left k + 1, right k, right k + 1. The texel
        ** numbers go through memory: a store and scalar loads cost less
        ** than taking each lane out of a register. */
        int32_t lower[4], upper[4];
        memcpy(lower, &aa, sizeof lower);
        memcpy(upper, &ba, sizeof upper);
#define PAIR(n) _mm_loadl_epi64((const __m128i *)(t + 4 * (size_t)(uint32_t)(n)))
#define ROW2(v, k) _mm_unpacklo_epi32(PAIR(v[k]), PAIR(v[k + 1]))
        const __m128i a01 = ROW2(lower, 0), a23 = ROW2(lower, 2);
        const __m128i b01 = ROW2(upper, 0), b23 = ROW2(upper, 2);
#undef ROW2
#undef PAIR
        const __m128i lo = bilinear_lanes(_mm_unpacklo_epi8(a01, z), _mm_unpackhi_epi8(a01, z),
                                          _mm_unpacklo_epi8(b01, z), _mm_unpackhi_epi8(b01, z),
                                          wu_lo, wv_lo);
        const __m128i hi = bilinear_lanes(_mm_unpacklo_epi8(a23, z), _mm_unpackhi_epi8(a23, z),
                                          _mm_unpacklo_epi8(b23, z), _mm_unpackhi_epi8(b23, z),
                                          wu_hi, wv_hi);
        return (v4u)_mm_packus_epi16(lo, hi);
    }
    const v4i ab = (v4i)_mm_add_epi32(ra, ib), bb = (v4i)_mm_add_epi32(rb, ib);
#define TEXEL(n) ((int)ff_rgba_load(t + 4 * (size_t)(uint32_t)(n)))
#define ROW4(c) _mm_setr_epi32(TEXEL(c[0]), TEXEL(c[1]), TEXEL(c[2]), TEXEL(c[3]))
    const __m128i a0 = ROW4(aa), b0 = ROW4(ab), a1 = ROW4(ba), b1 = ROW4(bb);
#undef ROW4
#undef TEXEL
    const __m128i lo = bilinear_lanes(_mm_unpacklo_epi8(a0, z), _mm_unpacklo_epi8(b0, z),
                                      _mm_unpacklo_epi8(a1, z), _mm_unpacklo_epi8(b1, z),
                                      wu_lo, wv_lo);
    const __m128i hi = bilinear_lanes(_mm_unpackhi_epi8(a0, z), _mm_unpackhi_epi8(b0, z),
                                      _mm_unpackhi_epi8(a1, z), _mm_unpackhi_epi8(b1, z),
                                      wu_hi, wv_hi);
    return (v4u)_mm_packus_epi16(lo, hi);
}
#endif

/* Level `level` has sides that are powers of two, and the texture wraps with
** GL_REPEAT both ways: the four-pixel filters' case. */
static inline int repeat_pow2(const ff_sampler *smp, int level)
{
    const ff_mip_level *l = &smp->image->level[level];
    return smp->wrap_s == FF_REPEAT && smp->wrap_t == FF_REPEAT && !(l->width & (l->width - 1)) &&
           !(l->height & (l->height - 1));
}

/* One level sampled at the covered pixels of a quad, at coordinates s and t
** already wrapped (wrap4), packed RGBA8; the others' lanes hold 0 or a
** sample of their own, never used. The four results are made in registers
** and returned in one: built in memory a word at a time and read back as a
** vector, they would stall the processor (store forwarding). Inlined by
** force into its two calls: as a call, its register saves cost 2 % of fill. */
__attribute__((always_inline))
static inline v4u sample_level4(const ff_sampler *smp, int level, int linear, v4f s, v4f t,
                                unsigned mask)
{
    const ff_mip_level *l = &smp->image->level[level];
    const ff_wrap ws = smp->wrap_s, wt = smp->wrap_t;
    const v4f u = s * V4F((float)l->width), v = t * V4F((float)l->height);
    if (!linear) {
        /* GL §3.8.8: the texel containing (u, v). */
        const v4f fu = v4_min(v4_floor(u), V4F(1e9f)), fv = v4_min(v4_floor(v), V4F(1e9f));
        const v4i i = __builtin_convertvector(fu, v4i), j = __builtin_convertvector(fv, v4i);
        const v4u r = { mask & 1 ? nearest_lane(l, ws, wt, i[0], j[0]) : 0,
                        mask & 2 ? nearest_lane(l, ws, wt, i[1], j[1]) : 0,
                        mask & 4 ? nearest_lane(l, ws, wt, i[2], j[2]) : 0,
                        mask & 8 ? nearest_lane(l, ws, wt, i[3], j[3]) : 0 };
        return r;
    }
    const v4i u8 = fixed_coord4(u), v8 = fixed_coord4(v);
    const v4i i0 = u8 >> 8, j0 = v8 >> 8;      /* arithmetic: floor for negatives */
    const v4u wu = (v4u)(u8 & 255), wv = (v4u)(v8 & 255);
#if defined(__SSE2__)
    if (repeat_pow2(smp, level) && (mask & (mask - 1))) return linear4_repeat_pow2(l, i0, j0, wu, wv);
#endif
    const v4u r = { mask & 1 ? linear_lane(l, ws, wt, i0[0], j0[0], wu[0], wv[0]) : 0,
                    mask & 2 ? linear_lane(l, ws, wt, i0[1], j0[1], wu[1], wv[1]) : 0,
                    mask & 4 ? linear_lane(l, ws, wt, i0[2], j0[2], wu[2], wv[2]) : 0,
                    mask & 8 ? linear_lane(l, ws, wt, i0[3], j0[3], wu[3], wv[3]) : 0 };
    return r;
}

/* Which levels a quad samples, and how (doc/pipeline.md §6). */
typedef struct level_choice {
    int level_a, level_b;       /* level_b < 0: one level only */
    int blend;                  /* 8-bit weight of level_b */
    int linear;                 /* GL_LINEAR within a level, else GL_NEAREST */
} level_choice;

/* rho^2 of the quad with s and t at its four pixels (lanes in quad order):
** derivatives in texel units, in image orientation (x = TR - TL, y = BL - TL). */
static inline float quad_rho2(const ff_sampler *smp, const float s[4], const float t[4])
{
    const float w0 = (float)smp->image->level[0].width, h0 = (float)smp->image->level[0].height;
    const float ux = (s[1] - s[0]) * w0, vx = (t[1] - t[0]) * h0;
    const float uy = (s[2] - s[0]) * w0, vy = (t[2] - t[0]) * h0;
    const float rx = ux * ux + vx * vx, ry = uy * uy + vy * vy;
    return rx > ry ? rx : ry;
}

/* What a quad of that rho^2 samples. (Inlined by force: a call per quad
** costs 5 % of fill.) */
__attribute__((always_inline))
static inline level_choice choose_levels(const ff_sampler *smp, float rho2)
{
    level_choice c = { 0, -1, 0, smp->mag_filter == FF_LINEAR };
    /* Magnification (lambda <= 0, c = 0): level 0 with the magnification
    ** filter. lambda > 0 exactly when rho^2 > 1 (fastlog2 is positive above
    ** 1 and nowhere else; NaN is neither), so no logarithm is needed here. */
    if (!(rho2 > 1.0f)) return c;

    /* Minification. */
    const float lambda = 0.5f * fast_log2(rho2);
    const int qmax = smp->image->level_count - 1;
    const ff_filter f = smp->min_filter;
    c.linear = f == FF_LINEAR || f == FF_LINEAR_MIPMAP_NEAREST || f == FF_LINEAR_MIPMAP_LINEAR;
    if (f == FF_NEAREST_MIPMAP_NEAREST || f == FF_LINEAR_MIPMAP_NEAREST) {
        /* GL §3.8.8: d = ceil(lambda + 1/2) - 1, clamped to the chain. */
        const int d = (int)ceilf(lambda + 0.5f) - 1;
        c.level_a = d > qmax ? qmax : d;
    } else if (f == FF_NEAREST_MIPMAP_LINEAR || f == FF_LINEAR_MIPMAP_LINEAR) {
        if (lambda >= (float)qmax) {
            c.level_a = qmax;
        } else {
            const float fl = ff_floorf(lambda);
            c.level_a = (int)fl;
            c.level_b = c.level_a + 1;
            c.blend = (int)((lambda - fl) * 256.0f);     /* 8-bit weight */
        }
    }
    return c;
}

/* The quad sampled at the levels c chose for it. */
static inline v4u sample_chosen(const ff_sampler *smp, level_choice c, v4f s, v4f t, unsigned mask)
{
    const v4f ws = wrap4(s, smp->wrap_s), wt = wrap4(t, smp->wrap_t);
    const v4u a = sample_level4(smp, c.level_a, c.linear, ws, wt, mask);
    if (c.level_b < 0 || c.blend == 0) return a;
    return ff_lerp_rgba4(a, sample_level4(smp, c.level_b, c.linear, ws, wt, mask), (unsigned)c.blend);
}

#endif
