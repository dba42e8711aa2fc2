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
#include "internal.h"
#include "vec4.h"
#include "filter.h"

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

/* One level sampled at the covered pixels of a quad, at coordinates s and t
** already wrapped (wrap4), packed RGBA8; the others' lanes hold 0 or a
** sample of their own, never used. The four results are made in registers
** and returned in one: built in memory a word at a time and read back as a
** vector, they would stall the processor (store forwarding). Inlined by
** force into its two calls: as a call, its register saves cost 2 % of fill. */
__attribute__((always_inline))
static inline v4u sample_level4(const ff_texture *tex, int level, int linear, v4f s, v4f t,
                                unsigned mask)
{
    const ff_mip_level *l = &tex->level[level];
    const ff_wrap ws = tex->wrap_s, wt = tex->wrap_t;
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
    if (ws == FF_REPEAT && wt == FF_REPEAT && !(l->width & (l->width - 1)) &&
        !(l->height & (l->height - 1)) && (mask & (mask - 1)))
        return linear4_repeat_pow2(l, i0, j0, wu, wv);
#endif
    const v4u r = { mask & 1 ? linear_lane(l, ws, wt, i0[0], j0[0], wu[0], wv[0]) : 0,
                    mask & 2 ? linear_lane(l, ws, wt, i0[1], j0[1], wu[1], wv[1]) : 0,
                    mask & 4 ? linear_lane(l, ws, wt, i0[2], j0[2], wu[2], wv[2]) : 0,
                    mask & 8 ? linear_lane(l, ws, wt, i0[3], j0[3], wu[3], wv[3]) : 0 };
    return r;
}

v4u ff_texture_sample_quad(const ff_texture *tex, v4f s, v4f t, unsigned mask)
{
    const float w0 = (float)tex->level[0].width, h0 = (float)tex->level[0].height;
    /* Derivatives in image orientation: x = TR - TL, y = BL - TL. */
    const float ux = (s[1] - s[0]) * w0, vx = (t[1] - t[0]) * h0;
    const float uy = (s[2] - s[0]) * w0, vy = (t[2] - t[0]) * h0;
    const float rx = ux * ux + vx * vx, ry = uy * uy + vy * vy;
    const float rho2 = rx > ry ? rx : ry;
    const v4f ws = wrap4(s, tex->wrap_s), wt = wrap4(t, tex->wrap_t);
    /* Magnification (lambda <= 0, c = 0): level 0 with the magnification
    ** filter. lambda > 0 exactly when rho^2 > 1 (fastlog2 is positive above
    ** 1 and nowhere else; NaN is neither), so no logarithm is needed here. */
    if (!(rho2 > 1.0f)) return sample_level4(tex, 0, tex->mag_filter == FF_LINEAR, ws, wt, mask);

    /* Minification. */
    const float lambda = 0.5f * fast_log2(rho2);
    const int qmax = tex->level_count - 1;
    const ff_filter f = tex->min_filter;
    const int linear = f == FF_LINEAR || f == FF_LINEAR_MIPMAP_NEAREST || f == FF_LINEAR_MIPMAP_LINEAR;
    int level_a = 0, level_b = -1, blend = 0;
    if (f == FF_NEAREST_MIPMAP_NEAREST || f == FF_LINEAR_MIPMAP_NEAREST) {
        /* GL §3.8.8: d = ceil(lambda + 1/2) - 1, clamped to the chain. */
        const int d = (int)ceilf(lambda + 0.5f) - 1;
        level_a = d > qmax ? qmax : d;
    } else if (f == FF_NEAREST_MIPMAP_LINEAR || f == FF_LINEAR_MIPMAP_LINEAR) {
        if (lambda >= (float)qmax) {
            level_a = qmax;
        } else {
            const float fl = ff_floorf(lambda);
            level_a = (int)fl;
            level_b = level_a + 1;
            blend = (int)((lambda - fl) * 256.0f);     /* 8-bit weight */
        }
    }
    const v4u a = sample_level4(tex, level_a, linear, ws, wt, mask);
    if (level_b < 0 || blend == 0) return a;
    return ff_lerp_rgba4(a, sample_level4(tex, level_b, linear, ws, wt, mask), (unsigned)blend);
}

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
