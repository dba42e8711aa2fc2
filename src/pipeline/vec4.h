/*
** vec4.h: four floats or ints as one value, for the 2x2 quads of the
** fragment stage and the texture sampler.
**
** GCC's and Clang's vector extensions: SSE2 on x86-64, NEON on ARM, plain
** code elsewhere. Every lane does exactly the scalar IEEE operation the same
** C expression would do on one float, so the bytes do not depend on the
** machine or on whether the compiler used vector instructions. The helpers
** that stand for a scalar expression (a clamp, rintf, floorf) give exactly
** what it gives, lane by lane, for the inputs they accept: they are not
** approximations. Where SSE2 has one instruction with that very result it is
** used (it is x86-64's baseline); the portable code beside it is the
** definition.
*/
#ifndef FF_VEC4_H
#define FF_VEC4_H

#include <stdint.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

typedef float v4f __attribute__((vector_size(16)));
typedef int32_t v4i __attribute__((vector_size(16)));
typedef uint32_t v4u __attribute__((vector_size(16)));

#define V4F(x) ((v4f){ (x), (x), (x), (x) })

/* Lane by lane m ? a : b, where each lane of m is 0 or -1 (a comparison). */
static inline v4f v4_select(v4i m, v4f a, v4f b)
{
    return (v4f)((m & (v4i)a) | (~m & (v4i)b));
}

/* Bit k set iff lane k of the comparison result m is true. */
static inline unsigned v4_movemask(v4i m)
{
#if defined(__SSE2__)
    return (unsigned)_mm_movemask_ps((__m128)m);
#else
    return (unsigned)((m[0] & 1) | (m[1] & 2) | (m[2] & 4) | (m[3] & 8));
#endif
}

/* a < b ? a : b in each lane (so NaN in a gives b): SSE's minps. */
static inline v4f v4_min(v4f a, v4f b)
{
#if defined(__SSE2__)
    return (v4f)_mm_min_ps((__m128)a, (__m128)b);
#else
    return v4_select(a < b, a, b);
#endif
}

/* c > 0 ? (c < hi ? c : hi) : 0 in each lane, for hi > 0: NaN gives 0.
** (SSE's minps(a, b) is a < b ? a : b and maxps(a, b) is a > b ? a : b,
** NaN included, so min(hi, c) then max(., 0) is that expression.) */
static inline v4f v4_clamp(v4f c, float hi)
{
#if defined(__SSE2__)
    return (v4f)_mm_max_ps(_mm_min_ps(_mm_set1_ps(hi), (__m128)c), _mm_setzero_ps());
#else
    return v4_select(c > V4F(0.0f), v4_select(c < V4F(hi), c, V4F(hi)), V4F(0.0f));
#endif
}

/* (int32_t)rintf(x) for lanes in [0, 2^31), rounding half to even (the
** default rounding mode, which nothing here changes). Below 2^23, adding
** 2^23 lands where the float spacing is 1, so the addition rounds the
** fraction away (2^23 is even, so ties go the same way) and subtracting is
** exact; from 2^23 on, a float is a whole number already. SSE2's cvtps2dq
** rounds in the current mode: the same result in one instruction. */
static inline v4i v4_rint_to_int(v4f x)
{
#if defined(__SSE2__)
    return (v4i)_mm_cvtps_epi32((__m128)x);
#else
    const v4f two23 = V4F(8388608.0f);
    return __builtin_convertvector(v4_select(x < two23, (x + two23) - two23, x), v4i);
#endif
}

/* floorf(x) in each lane (ff_floorf of exactmath.h): truncation corrects by
** one below zero; a float of magnitude 2^23 or more is whole already, and
** NaN passes through; so do both zeros (truncation would make -0 into +0). */
static inline v4f v4_floor(v4f x)
{
    const v4i magnitude_bits = { 0x7fffffff, 0x7fffffff, 0x7fffffff, 0x7fffffff };
    const v4f ax = (v4f)((v4i)x & magnitude_bits);     /* |x| */
    const v4f t = __builtin_convertvector(__builtin_convertvector(
        v4_select(ax < V4F(8388608.0f), x, V4F(0.0f)), v4i), v4f);
    const v4f f = v4_select(t > x, t - V4F(1.0f), t);
    return v4_select((ax < V4F(8388608.0f)) & (ax != V4F(0.0f)), f, x);
}

#endif
