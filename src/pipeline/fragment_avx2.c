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
    v8f r, g, b, a;
    if (qp->flat) {
        r = join(qp->rgba[0], qp->rgba[0]), g = join(qp->rgba[1], qp->rgba[1]);
        b = join(qp->rgba[2], qp->rgba[2]), a = join(qp->rgba[3], qp->rgba[3]);
    } else {
        r = BOTH(&qp->color[0]) / q, g = BOTH(&qp->color[1]) / q;
        b = BOTH(&qp->color[2]) / q, a = BOTH(&qp->color[3]) / q;
    }
    const v8f s = BOTH(&qp->s) / q;
    const v8f tt = BOTH(&qp->t) / q;
#undef BOTH
    float sv[8], tv[8];
    memcpy(sv, &s, sizeof sv);
    memcpy(tv, &tt, sizeof tv);
    v8u texels;
    ff_texture_sample_quads2(&tri->sampler, sv, tv, mask_a, mask_b, (uint32_t *)&texels);
    const v8f tr = texel_channel8(texels, 0), tg = texel_channel8(texels, 1);
    const v8f tb = texel_channel8(texels, 2), ta = texel_channel8(texels, 3);
    if (tri->tex_env == FF_REPLACE) {
        r = tr, g = tg, b = tb, a = ta;
    } else {
        r *= tr, g *= tg, b *= tb, a *= ta;
    }
    const v8u packed = unorm8_channel8(r, 0) | unorm8_channel8(g, 1) | unorm8_channel8(b, 2) |
                       unorm8_channel8(a, 3);
    v4u quad[2];
    memcpy(quad, &packed, sizeof quad);
    store_quad(t, row0_a, quad[0], mask_a, qp->inside);
    store_quad(t, row0_b, quad[1], mask_b, qp->inside);
}
#endif
