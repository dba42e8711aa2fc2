/*
** texture.c: texture objects, their mipmap chain, and sampling (GL §3.8,
** FF §6).
**
** Filtering follows llvmpipe's 8-bit path (lp_bld_sample_aos.c), which the
** GL spec leaves free: texel coordinates go to fixed point with 8 fraction
** bits, u8 = round(u * 256) - 128, so i0 = u8 >> 8 and the weight is u8 & 255;
** each linear step rounds as lerp(a, b, w) = a + ((b - a) w + 128) >> 8 (half
** up), first along s, then along t, then between mipmap levels with an 8-bit
** weight (filter.h, all four channels at once). The mipmap chain is made, as
** Mesa's glGenerateMipmap makes it, by a bilinear clamp-to-edge blit of
** each level into the next through that same filter: an exact 2x2 average
** for even sizes, not for odd ones.
**
** Level of detail, once per 2x2 quad, as llvmpipe computes it: derivatives in
** texel units from the quad's top-left pixel to its right and lower
** neighbours, rho^2 = max(ux^2 + vx^2, uy^2 + vy^2), and
** lambda = fastlog2(rho^2) / 2 with fastlog2(m 2^e) = e + m - 1 (exact at
** powers of two, up to 0.043 off between them).
*/
#include "texture.h"
#include "vec4.h"
#include "filter.h"

#if FF_WIDE
#include <immintrin.h>
#endif

#include <stdlib.h>
#include <string.h>

static inline int wrap_index(int i, int size, ff_wrap mode)
{
    if ((unsigned)i < (unsigned)size) return i;     /* the usual case: inside */
    if (mode == FF_CLAMP_TO_EDGE) return i < 0 ? 0 : size - 1;
    i %= size;
    return i < 0 ? i + size : i;
}

/* The texel-space coordinate of s on a level of `size` texels. */
static inline float texel_coord(float s, int size, ff_wrap mode)
{
    if (mode == FF_REPEAT) {
        s -= ff_floorf(s);              /* GL §3.8.7: s' = s - floor(s) */
    } else {
        s = s > 0.0f ? (s < 1.0f ? s : 1.0f) : 0.0f;
    }
    return s * (float)size;
}

static const uint8_t *texel(const ff_mip_level *l, int i, int j)
{
    return l->texels + 4 * ((size_t)j * (size_t)l->width + (size_t)i);
}

/* Fixed-point coordinate: u scaled by 256 and rounded to an integer, then
** the half-texel offset subtracted in fixed point (-128). The rounding is
** measured on llvmpipe: stretching a 2x1 texture over 512 pixels, its weights
** are round(alpha * 256), not floor (511 of 512 pixels; floor gets 56 %).
** u >= 0 here: REPEAT has taken the fraction, CLAMP clamped. */
static inline int fixed_coord(float u)
{
    const float f = u * 256.0f;
    if (f < 4194304.0f) return (int)ff_rint_small(f) - 128;
    return (int)rintf(f < 1e9f ? f : 1e9f) - 128;
}

/* fastlog2(x) = e + m - 1 for x = m 2^e, 1 <= m < 2 (llvmpipe's lp_build_fast_log2). */
static float fast_log2(float x)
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

/* The bilinear sample of one level at (s, t): the 2x2 texels around it
** (for the mipmap chain; quads go through sample_level4). */
static uint32_t sample_linear(const ff_mip_level *l, ff_wrap ws, ff_wrap wt, float s, float t)
{
    const int u8 = fixed_coord(texel_coord(s, l->width, ws));
    const int v8 = fixed_coord(texel_coord(t, l->height, wt));
    return linear_lane(l, ws, wt, u8 >> 8, v8 >> 8, (unsigned)u8 & 255, (unsigned)v8 & 255);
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
static v4u linear4_repeat_pow2(const ff_mip_level *l, v4i i0, v4i j0, v4u wu, v4u wv)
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

/* Which levels a quad samples, and how (FF §6). */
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
static v4u sample_chosen(const ff_sampler *smp, level_choice c, v4f s, v4f t, unsigned mask)
{
    const v4f ws = wrap4(s, smp->wrap_s), wt = wrap4(t, smp->wrap_t);
    const v4u a = sample_level4(smp, c.level_a, c.linear, ws, wt, mask);
    if (c.level_b < 0 || c.blend == 0) return a;
    return ff_lerp_rgba4(a, sample_level4(smp, c.level_b, c.linear, ws, wt, mask), (unsigned)c.blend);
}

v4u ff_texture_sample_quad(const ff_sampler *smp, v4f s, v4f t, unsigned mask)
{
    float sv[4], tv[4];
    memcpy(sv, &s, sizeof sv);
    memcpy(tv, &t, sizeof tv);
    return sample_chosen(smp, choose_levels(smp, quad_rho2(smp, sv, tv)), s, t, mask);
}

#if FF_WIDE
/* ---- two quads at once (AVX2) --------------------------------------------------
** The same steps as ff_texture_sample_quad and linear4_repeat_pow2 for two
** quads side by side, quad a in the lower 128 bits of each register and
** quad b in the upper: every AVX2 instruction used here works on each
** 128-bit half as its SSE2 namesake does on a whole register, so each quad
** gets the very bits it would get alone. Taken when both quads choose the
** same levels, bilinear, power-of-two GL_REPEAT, and no footprint wraps at
** the right edge, however few pixels each has to shade (all eight are
** filtered; a quad alone with one pixel goes pixel by pixel, but the pair
** costs less than a quad alone); otherwise the quads go one by one, at the
** levels already chosen. */

/* spread_weights for two quads: each half as the SSE2 version makes it. */
__attribute__((target("avx2")))
static inline void spread_weights8(__m256i w, __m256i *lo, __m256i *hi)
{
    __m256i w16 = _mm256_packs_epi32(w, w);
    w16 = _mm256_unpacklo_epi16(w16, w16);
    *lo = _mm256_unpacklo_epi32(w16, w16);
    *hi = _mm256_unpackhi_epi32(w16, w16);
}

/* ff_sse2_lerp_lanes in each half (filter.h). */
__attribute__((target("avx2")))
static inline __m256i lerp_lanes8(__m256i a, __m256i b, __m256i w)
{
    const __m256i wa = _mm256_sub_epi16(_mm256_set1_epi16(256), w);
    const __m256i sum = _mm256_add_epi16(
        _mm256_add_epi16(_mm256_mullo_epi16(a, wa), _mm256_mullo_epi16(b, w)),
        _mm256_set1_epi16(128));
    return _mm256_srli_epi16(sum, 8);
}

__attribute__((target("avx2")))
static inline __m256i bilinear_lanes8(__m256i a0, __m256i b0, __m256i a1, __m256i b1, __m256i wu,
                                      __m256i wv)
{
    return lerp_lanes8(lerp_lanes8(a0, b0, wu), lerp_lanes8(a1, b1, wu), wv);
}

/* fixed_coord4 of s, already wrapped, on a level `size` texels wide. */
__attribute__((target("avx2")))
static inline __m256i fixed_coord8(__m256 s, float size)
{
    const __m256 u = _mm256_mul_ps(s, _mm256_set1_ps(size));
    const __m256 f = _mm256_min_ps(_mm256_mul_ps(u, _mm256_set1_ps(256.0f)), _mm256_set1_ps(1e9f));
    return _mm256_sub_epi32(_mm256_cvtps_epi32(f), _mm256_set1_epi32(128));
}

/* The rows' texel pairs of one quad (texel numbers n[k], n[k + 1]), as
** linear4_repeat_pow2 gathers them. */
static inline __m128i pairs2(const uint8_t *t, const int32_t *n, int k)
{
    return _mm_unpacklo_epi32(_mm_loadl_epi64((const __m128i *)(t + 4 * (size_t)(uint32_t)n[k])),
                              _mm_loadl_epi64((const __m128i *)(t + 4 * (size_t)(uint32_t)n[k + 1])));
}

/* linear4_repeat_pow2 for both quads on level l (a power of two each way,
** GL_REPEAT), at s and t already wrapped; returns 0, with nothing written,
** when a footprint wraps around the right edge (the quads then go one by
** one). */
__attribute__((target("avx2"), always_inline))
static inline int linear8_repeat_pow2(const ff_mip_level *l, __m256 s, __m256 t, __m256i *out)
{
    const __m256i u8 = fixed_coord8(s, (float)l->width), v8 = fixed_coord8(t, (float)l->height);
    const __m256i i0 = _mm256_srai_epi32(u8, 8), j0 = _mm256_srai_epi32(v8, 8);
    const __m256i wmask = _mm256_set1_epi32(l->width - 1);
    const __m256i hmask = _mm256_set1_epi32(l->height - 1);
    const __m256i ia = _mm256_and_si256(i0, wmask);
    if (_mm256_movemask_epi8(_mm256_cmpeq_epi32(ia, wmask))) return 0;
    const __m128i shift = _mm_cvtsi32_si128(__builtin_ctz((unsigned)l->width));
    const __m256i ra = _mm256_sll_epi32(_mm256_and_si256(j0, hmask), shift);
    const __m256i jb = _mm256_and_si256(_mm256_add_epi32(j0, _mm256_set1_epi32(1)), hmask);
    const __m256i rb = _mm256_sll_epi32(jb, shift);
    int32_t lower[8], upper[8];
    _mm256_storeu_si256((__m256i *)lower, _mm256_add_epi32(ra, ia));
    _mm256_storeu_si256((__m256i *)upper, _mm256_add_epi32(rb, ia));
    const uint8_t *tx = l->texels;
#define BOTH(n, k) _mm256_inserti128_si256(_mm256_castsi128_si256(pairs2(tx, n, k)), \
                                           pairs2(tx, n, (k) + 4), 1)
    const __m256i a01 = BOTH(lower, 0), a23 = BOTH(lower, 2);
    const __m256i b01 = BOTH(upper, 0), b23 = BOTH(upper, 2);
#undef BOTH
    const __m256i byte = _mm256_set1_epi32(255);
    __m256i wu_lo, wu_hi, wv_lo, wv_hi;
    spread_weights8(_mm256_and_si256(u8, byte), &wu_lo, &wu_hi);
    spread_weights8(_mm256_and_si256(v8, byte), &wv_lo, &wv_hi);
    const __m256i z = _mm256_setzero_si256();
    const __m256i lo = bilinear_lanes8(_mm256_unpacklo_epi8(a01, z), _mm256_unpackhi_epi8(a01, z),
                                       _mm256_unpacklo_epi8(b01, z), _mm256_unpackhi_epi8(b01, z),
                                       wu_lo, wv_lo);
    const __m256i hi = bilinear_lanes8(_mm256_unpacklo_epi8(a23, z), _mm256_unpackhi_epi8(a23, z),
                                       _mm256_unpacklo_epi8(b23, z), _mm256_unpackhi_epi8(b23, z),
                                       wu_hi, wv_hi);
    *out = _mm256_packus_epi16(lo, hi);
    return 1;
}

/* The two quads at once, when they sample the same levels, bilinear, on
** power-of-two GL_REPEAT levels; 0 otherwise. */
__attribute__((target("avx2")))
static int sample_both(const ff_sampler *smp, const level_choice c[2], const float s[8],
                       const float t[8], uint32_t out[8])
{
    const level_choice ca = c[0], cb = c[1];
    if (!ca.linear || !cb.linear || ca.level_a != cb.level_a || ca.level_b != cb.level_b ||
        !repeat_pow2(smp, ca.level_a) || (ca.level_b >= 0 && !repeat_pow2(smp, ca.level_b)))
        return 0;
    /* wrap4 (GL_REPEAT): s - floor(s), floor by rounding down (roundps, floorf exactly). */
    const __m256 s8 = _mm256_loadu_ps(s), t8 = _mm256_loadu_ps(t);
#define DOWN (_MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)
    const __m256 ws = _mm256_sub_ps(s8, _mm256_round_ps(s8, DOWN));
    const __m256 wt = _mm256_sub_ps(t8, _mm256_round_ps(t8, DOWN));
#undef DOWN
    __m256i a, b;
    if (!linear8_repeat_pow2(&smp->image->level[ca.level_a], ws, wt, &a)) return 0;
    if (ca.level_b >= 0 && (ca.blend || cb.blend)) {
        if (!linear8_repeat_pow2(&smp->image->level[ca.level_b], ws, wt, &b)) return 0;
        /* ff_lerp_rgba4 of each quad with its own weight (a weight of 0
        ** gives a exactly, as leaving the lerp out does). */
        const short wa = (short)ca.blend, wb = (short)cb.blend;
        const __m256i w = _mm256_setr_epi16(wa, wa, wa, wa, wa, wa, wa, wa, wb, wb, wb, wb, wb, wb,
                                            wb, wb);
        const __m256i z = _mm256_setzero_si256();
        const __m256i lo = lerp_lanes8(_mm256_unpacklo_epi8(a, z), _mm256_unpacklo_epi8(b, z), w);
        const __m256i hi = lerp_lanes8(_mm256_unpackhi_epi8(a, z), _mm256_unpackhi_epi8(b, z), w);
        a = _mm256_packus_epi16(lo, hi);
    }
    _mm256_storeu_si256((__m256i *)out, a);
    return 1;
}

/* The two quads one by one, at the levels chosen. */
static void sample_each(const ff_sampler *smp, const level_choice c[2], const float s[8],
                        const float t[8], unsigned mask_a, unsigned mask_b, uint32_t out[8])
{
    v4f sa, ta, sb, tb;
    memcpy(&sa, s, sizeof sa);
    memcpy(&ta, t, sizeof ta);
    memcpy(&sb, s + 4, sizeof sb);
    memcpy(&tb, t + 4, sizeof tb);
    const v4u a = sample_chosen(smp, c[0], sa, ta, mask_a);
    const v4u b = sample_chosen(smp, c[1], sb, tb, mask_b);
    memcpy(out, &a, sizeof a);
    memcpy(out + 4, &b, sizeof b);
}

/* quad_rho2 of both quads at once: lanes (a's x, a's y, b's x, b's y),
** each by the same operations as there, and the greater of x and y as its
** `rx > ry ? rx : ry`, which is maxps. */
__attribute__((target("avx2")))
static inline void quad_rho2_both(const ff_sampler *smp, const float s[8], const float t[8],
                                  float *rho2_a, float *rho2_b)
{
    const __m128 w0 = _mm_set1_ps((float)smp->image->level[0].width);
    const __m128 h0 = _mm_set1_ps((float)smp->image->level[0].height);
    const __m128 s1 = _mm_setr_ps(s[1], s[2], s[5], s[6]), s0 = _mm_setr_ps(s[0], s[0], s[4], s[4]);
    const __m128 t1 = _mm_setr_ps(t[1], t[2], t[5], t[6]), t0 = _mm_setr_ps(t[0], t[0], t[4], t[4]);
    const __m128 u = _mm_mul_ps(_mm_sub_ps(s1, s0), w0), v = _mm_mul_ps(_mm_sub_ps(t1, t0), h0);
    const __m128 r = _mm_add_ps(_mm_mul_ps(u, u), _mm_mul_ps(v, v));    /* rx, ry of a, then b */
    const __m128 greater = _mm_max_ps(r, _mm_shuffle_ps(r, r, _MM_SHUFFLE(2, 3, 0, 1)));
    *rho2_a = _mm_cvtss_f32(greater);
    *rho2_b = _mm_cvtss_f32(_mm_movehl_ps(greater, greater));
}

__attribute__((target("avx2")))
void ff_texture_sample_quads2(const ff_sampler *smp, const float s[8], const float t[8],
                              unsigned mask_a, unsigned mask_b, uint32_t out[8])
{
    float rho2_a, rho2_b;
    quad_rho2_both(smp, s, t, &rho2_a, &rho2_b);
    level_choice c[2];
    if (!(rho2_a > 1.0f) && !(rho2_b > 1.0f)) {
        /* Both magnified (the common case of a near surface): level 0, as
        ** choose_levels gives; settled once for both, 0.7 % of fill. */
        c[0] = c[1] = (level_choice){ 0, -1, 0, smp->mag_filter == FF_LINEAR };
    } else {
        c[0] = choose_levels(smp, rho2_a);
        c[1] = choose_levels(smp, rho2_b);
    }
    if (!sample_both(smp, c, s, t, out)) sample_each(smp, c, s, t, mask_a, mask_b, out);
}
#endif

int ff_texture_init(ff_texture *tex, int width, int height, const uint8_t *rgba,
                    ff_error *err)
{
    memset(tex, 0, sizeof *tex);
    if (width < 1 || height < 1 || width > FF_MAX_TEXTURE_SIZE || height > FF_MAX_TEXTURE_SIZE)
        return ff_fail(err, "texture size %dx%d is outside 1x1 to %dx%d", width, height,
                       FF_MAX_TEXTURE_SIZE, FF_MAX_TEXTURE_SIZE);
    tex->wrap_s = tex->wrap_t = FF_REPEAT;
    tex->min_filter = FF_LINEAR_MIPMAP_LINEAR;
    tex->mag_filter = FF_LINEAR;
    int w = width, h = height;
    for (int L = 0; L < FF_MAX_MIP_LEVELS; L++) {
        ff_mip_level *l = &tex->level[L];
        l->width = w;
        l->height = h;
        l->texels = malloc((size_t)w * (size_t)h * 4);
        if (!l->texels) {
            ff_texture_release(tex);
            return ff_fail(err, "out of memory for a %dx%d texture", width, height);
        }
        tex->level_count = L + 1;
        if (L == 0) {
            memcpy(l->texels, rgba, (size_t)w * (size_t)h * 4);
        } else {
            /* glGenerateMipmap as Mesa does it: texel (i, j) of the new level
            ** samples the previous one at ((i + 1/2) / w, (j + 1/2) / h),
            ** bilinear, clamped to the edge. */
            const ff_mip_level *prev = &tex->level[L - 1];
            for (int j = 0; j < h; j++)
                for (int i = 0; i < w; i++) {
                    const float s = ((float)i + 0.5f) / (float)w, t = ((float)j + 0.5f) / (float)h;
                    const uint32_t c =
                        sample_linear(prev, FF_CLAMP_TO_EDGE, FF_CLAMP_TO_EDGE, s, t);
                    uint8_t *out = l->texels + 4 * ((size_t)j * (size_t)w + (size_t)i);
                    for (int ch = 0; ch < 4; ch++) out[ch] = (uint8_t)(c >> (8 * ch));
                }
        }
        if (w == 1 && h == 1) break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
    return 0;
}

void ff_texture_release(ff_texture *tex)
{
    for (int L = 0; L < tex->level_count; L++) free(tex->level[L].texels);
    tex->level_count = 0;
}
