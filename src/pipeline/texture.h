/*
** texture.h: textures: the mipmap chain, and sampling four pixels (a quad)
** at a time with GL's level of detail and filters (texture.c; doc/pipeline.md §6).
*/
#ifndef FF_PIPELINE_TEXTURE_H
#define FF_PIPELINE_TEXTURE_H

#include "stages.h"
#include "vec4.h"

typedef struct ff_mip_level {
    int width, height;
    uint8_t *texels;            /* RGBA, rows bottom (t = 0) to top */
} ff_mip_level;

#define FF_MAX_MIP_LEVELS 15    /* 16384 = 2^14 gives 15 levels */

/* A texture object: its image, and its sampler state as ff_tex_wrap and
** ff_tex_filter last set it (a draw call takes a copy: ff_sampler). */
typedef struct ff_texture {
    int level_count;
    ff_mip_level level[FF_MAX_MIP_LEVELS];
    ff_wrap wrap_s, wrap_t;
    ff_filter min_filter, mag_filter;
} ff_texture;

/* The sampler a draw call made now would use: tex's image and parameters. */
static inline ff_sampler ff_sampler_of(const ff_texture *tex)
{
    return (ff_sampler){ tex, tex->wrap_s, tex->wrap_t, tex->min_filter, tex->mag_filter };
}

/* Texture sampling for one 2x2 quad: s and t at the four pixel centres
** (lanes as in a quad: top-left, top-right, bottom-left, bottom-right; all
** four are used for the level of detail); returns the RGBA8 result of each
** pixel in mask, packed as in the colour buffer (R in the low byte), and 0
** for the others. */
v4u ff__texture_sample_quad(const ff_sampler *smp, v4f s, v4f t, unsigned mask);

/* Two quads at once on processors with AVX2 (FF_WIDE builds): fragment.c
** takes this path when its target's `wide` is set (ff_context_create sets
** it where the processor has AVX2, unless FF_SIMD=sse2 is in the
** environment). The same bytes as the quad-by-quad path, so a frame does not
** depend on the processor; make test checks the golden frames both ways. */
#if defined(__SSE2__) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define FF_WIDE 1
#else
#define FF_WIDE 0
#endif
#if FF_WIDE
/* ff__texture_sample_quad of quad a (s[0..3], t[0..3]) into out[0..3] and
** of quad b (s[4..7], t[4..7]) into out[4..7]. */
void ff__texture_sample_quads2(const ff_sampler *smp, const float s[8], const float t[8],
                              unsigned mask_a, unsigned mask_b, uint32_t out[8]);
#endif

/* Builds level 0 (copied) and the mipmap chain; the sampler state is GL's
** initial one (repeat, linear-mipmap-linear, linear). */
int ff__texture_init(ff_texture *tex, int width, int height, const uint8_t *rgba,
                    ff_error *err);
void ff__texture_release(ff_texture *tex);

#endif
