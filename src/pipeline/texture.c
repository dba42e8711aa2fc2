/*
** texture.c: texture objects, their mipmap chain, and sampling (GL §3.8,
** doc/pipeline.md §6).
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
#include "texture_quad.h"

#include <stdlib.h>
#include <string.h>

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

/* The bilinear sample of one level at (s, t): the 2x2 texels around it
** (for the mipmap chain; quads go through sample_level4). */
static uint32_t sample_linear(const ff_mip_level *l, ff_wrap ws, ff_wrap wt, float s, float t)
{
    const int u8 = fixed_coord(texel_coord(s, l->width, ws));
    const int v8 = fixed_coord(texel_coord(t, l->height, wt));
    return linear_lane(l, ws, wt, u8 >> 8, v8 >> 8, (unsigned)u8 & 255, (unsigned)v8 & 255);
}

v4u ff__texture_sample_quad(const ff_sampler *smp, v4f s, v4f t, unsigned mask)
{
    float sv[4], tv[4];
    memcpy(sv, &s, sizeof sv);
    memcpy(tv, &t, sizeof tv);
    return sample_chosen(smp, choose_levels(smp, quad_rho2(smp, sv, tv)), s, t, mask);
}

int ff__texture_init(ff_texture *tex, int width, int height, const uint8_t *rgba,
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
            ff__texture_release(tex);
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

void ff__texture_release(ff_texture *tex)
{
    for (int L = 0; L < tex->level_count; L++) free(tex->level[L].texels);
    tex->level_count = 0;
}
