/*
** fragment_avx2.c: shade for two quads of a block at once, in the two
** halves of 256-bit registers (AVX2): the same operations on each lane as
** fragment.c's shade does, so the same bytes. Textured triangles only:
** that is where it pays (doc/simd.md).
*/
#include "fragment_quad.h"

#if FF_WIDE
#include <immintrin.h>

typedef float v8f __attribute__((vector_size(32)));
typedef int32_t v8i __attribute__((vector_size(32)));
typedef uint32_t v8u __attribute__((vector_size(32)));

__attribute__((target("avx2")))
static inline v8f join(v4f a, v4f b)
{
    return _mm256_insertf128_ps(_mm256_castps128_ps256((__m128)a), (__m128)b, 1);
}

__attribute__((target("avx2")))
static inline v8f texel_channel8(v8u texels, int ch)
{
    return __builtin_convertvector((v8i)((texels >> (8 * ch)) & 255u), v8f) / 255.0f;
}

/* unorm8_channel in each lane: v4_clamp is minps then maxps, rounding cvtps2dq. */
__attribute__((target("avx2")))
static inline v8u unorm8_channel8(v8f c, int ch)
{
    const __m256 clamped = _mm256_max_ps(_mm256_min_ps(_mm256_set1_ps(1.0f), (__m256)c),
                                         _mm256_setzero_ps());
    return (v8u)_mm256_cvtps_epi32(_mm256_mul_ps(clamped, _mm256_set1_ps(255.0f))) << (8 * ch);
}

__attribute__((target("avx2")))
void ff__fragment_shade2(const ff_fragment_target *t, const ff_tri *tri, const quad_planes *qp,
                         float qx_a, float qy_a, float qx_b, float qy_b, size_t row0_a,
                         size_t row0_b, unsigned masks)
{
    const unsigned mask_a = masks & 0xFu, mask_b = masks >> 4;
#define BOTH(p) join(eval4(p, qx_a, qy_a), eval4(p, qx_b, qy_b))
    const v8f q = BOTH(&qp->q);
    v8f r, g, b;                /* (no alpha: FF_ALPHA_STORED) */
    if (qp->flat) {
        r = join(qp->rgba[0], qp->rgba[0]), g = join(qp->rgba[1], qp->rgba[1]);
        b = join(qp->rgba[2], qp->rgba[2]);
    } else {
        r = BOTH(&qp->color[0]) / q, g = BOTH(&qp->color[1]) / q;
        b = BOTH(&qp->color[2]) / q;
    }
    const v8f s = BOTH(&qp->s) / q;
    const v8f tt = BOTH(&qp->t) / q;
#undef BOTH
    float sv[8], tv[8];
    memcpy(sv, &s, sizeof sv);
    memcpy(tv, &tt, sizeof tv);
    v8u texels;
    ff__texture_sample_quads2(&tri->sampler, sv, tv, mask_a, mask_b, (uint32_t *)&texels);
    const v8f tr = texel_channel8(texels, 0), tg = texel_channel8(texels, 1);
    const v8f tb = texel_channel8(texels, 2);
    if (tri->tex_env == FF_REPLACE) {
        r = tr, g = tg, b = tb;
    } else {
        r *= tr, g *= tg, b *= tb;
    }
    const v8u packed = unorm8_channel8(r, 0) | unorm8_channel8(g, 1) | unorm8_channel8(b, 2) |
                       (v8u)_mm256_set1_epi32((int)FF_ALPHA_STORED);
    v4u quad[2];
    memcpy(quad, &packed, sizeof quad);
    store_quad(t, row0_a, quad[0], mask_a, qp->inside);
    store_quad(t, row0_b, quad[1], mask_b, qp->inside);
}

/* Eight pixels in a row of the buffer set to `packed` where mask (bit i:
** pixel i) says. */
__attribute__((target("avx2")))
static inline void store_row8(uint32_t *p, v8u packed, unsigned mask)
{
    if (mask == 0xFFu) {
        memcpy(p, &packed, sizeof packed);
    } else if (mask) {
        const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
        const __m256i keep = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32((int)mask), bit), bit);
        _mm256_maskstore_epi32((int *)p, keep, (__m256i)packed);
    }
}

/* row_values (fragment_quad.h) of one pixel row, the eight pixels in one
** register: the same sums, lane for lane. */
__attribute__((target("avx2")))
static inline void row_values8(const row_plane *p, float fy, v8f *upper, v8f *lower)
{
    const v4f base = p->vx + V4F(p->dy * fy);
    const v4f left = { base[0], base[0], base[1], base[1] };
    const v4f right = { base[2], base[2], base[3], base[3] };
    const v8f both = join(left, right);
    *upper = both + join(p->top, p->top);
    *lower = both + join(p->bottom, p->bottom);
}

__attribute__((target("avx2")))
void ff__fragment_shade_rows2(const ff_fragment_target *t, const row_plane planes[4], int bx,
                              int by, uint64_t covered)
{
    const v8u alpha = (v8u)_mm256_set1_epi32((int)FF_ALPHA_STORED);
    for (int row = 0; row < 4; row++) {
        const unsigned quads = (unsigned)(covered >> (16 * row)) & 0xFFFFu;
        if (!quads) continue;
        const int fy = by + 2 * row;
        unsigned upper, lower;
        rows_of_quads(quads, &upper, &lower);
        uint32_t *top = t->color + (size_t)fy * (size_t)t->width + (size_t)bx;
        v8f q[2], r[2], g[2], b[2];
        row_values8(&planes[0], (float)fy, &q[0], &q[1]);
        row_values8(&planes[1], (float)fy, &r[0], &r[1]);
        row_values8(&planes[2], (float)fy, &g[0], &g[1]);
        row_values8(&planes[3], (float)fy, &b[0], &b[1]);
        for (int k = 0; k < 2; k++) {
            const v8u packed = unorm8_channel8(r[k] / q[k], 0) | unorm8_channel8(g[k] / q[k], 1) |
                               unorm8_channel8(b[k] / q[k], 2) | alpha;
            store_row8(top + (size_t)k * (size_t)t->width, packed, k ? lower : upper);
        }
    }
}

/* depth_test_block (fragment.c) eight pixels a step: each row's depths as
** one register, clamped, scaled and rounded as depth24 does, lane for
** lane; only the pixels in mask take part. */
__attribute__((target("avx2")))
static inline unsigned depth_test_row8(v8f z, uint32_t *d, unsigned mask)
{
    if (!mask) return 0;
    const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    const __m256i in = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32((int)mask), bit), bit);
    const __m256 clamped = _mm256_max_ps(_mm256_min_ps(_mm256_set1_ps(1.0f), (__m256)z),
                                         _mm256_setzero_ps());
    const __m256i zi = _mm256_cvtps_epi32(_mm256_mul_ps(clamped, _mm256_set1_ps(FF_DEPTH_SCALE)));
    const __m256i stored = _mm256_loadu_si256((const __m256i *)(const void *)d);
    const __m256i pass = _mm256_and_si256(_mm256_cmpgt_epi32(stored, zi), in);
    const unsigned bits = (unsigned)_mm256_movemask_ps(_mm256_castsi256_ps(pass));
    if (bits) _mm256_storeu_si256((__m256i *)(void *)d, _mm256_blendv_epi8(stored, zi, pass));
    return bits;
}

__attribute__((target("avx2")))
uint64_t ff__fragment_depth_block2(const ff_fragment_target *t, const quad_plane *p, int bx, int by,
                                   uint64_t covered)
{
    const v4f qx = __builtin_convertvector(((v4i){ bx, bx + 2, bx + 4, bx + 6 }), v4f);
    const row_plane rp = row_plane_of(p, qx);
    uint64_t passed = 0;
    for (int row = 0; row < 4; row++) {
        const unsigned quads = (unsigned)(covered >> (16 * row)) & 0xFFFFu;
        if (!quads) continue;
        unsigned up_mask, down_mask;
        rows_of_quads(quads, &up_mask, &down_mask);
        const int fy = by + 2 * row;
        v8f upper, lower;
        row_values8(&rp, (float)fy, &upper, &lower);
        uint32_t *top = t->depth + (size_t)fy * (size_t)t->width + (size_t)bx;
        const unsigned up = depth_test_row8(upper, top, up_mask);
        const unsigned down = depth_test_row8(lower, top + t->width, down_mask);
        passed |= (uint64_t)ff_quad_row(up, down) << (16 * row);
    }
    return passed;
}
#endif
