/*
** texture_avx2.c: ff__texture_sample_quads2, two quads at once (AVX2; see
** doc/simd.md).
**
** The same steps as ff__texture_sample_quad and linear4_repeat_pow2 for two
** quads side by side, quad a in the lower 128 bits of each register and
** quad b in the upper: every AVX2 instruction used here works on each
** 128-bit half as its SSE2 namesake does on a whole register, so each quad
** gets the very bits it would get alone. Taken when both quads choose the
** same levels, bilinear, power-of-two GL_REPEAT, and no footprint wraps at
** the right edge, however few pixels each has to shade (all eight are
** filtered; a quad alone with one pixel goes pixel by pixel, but the pair
** costs less than a quad alone); otherwise the quads go one by one, at the
** levels already chosen.
*/
#include "texture.h"

#if FF_WIDE
#include <immintrin.h>
#include "texture_quad.h"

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
void ff__texture_sample_quads2(const ff_sampler *smp, const float s[8], const float t[8],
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
