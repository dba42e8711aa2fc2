/*
** fragment_quad.h: the pieces of shading a quad that the quad-at-a-time
** kernel (fragment.c) and its two-quads-at-once twin (fragment_avx2.c)
** share, inline in both (private to those two files).
*/
#ifndef FF_PIPELINE_FRAGMENT_QUAD_H
#define FF_PIPELINE_FRAGMENT_QUAD_H

#include <string.h>
#include "fragment.h"
#include "raster.h"
#include "texture.h"
#include "vec4.h"

/* The four pixels of a quad are the four lanes of a vector (vec4.h), in
** the order top-left, top-right, bottom-left, bottom-right. */
#define FF_QUAD_OX ((v4f){ 0, 1, 0, 1 })
#define FF_QUAD_OY ((v4f){ 0, 0, 1, 1 })

/* A plane at the four pixels of a quad: its value at the quad's top-left
** pixel (qx, qy) plus each pixel's offset, as llvmpipe's interpolator forms
** them. The offsets, dx * OX + dy * OY, are the same for every quad. */
typedef struct quad_plane {
    float v0, dx, dy;
    v4f offset;
} quad_plane;

static inline quad_plane quad_plane_of(const ff_plane *p)
{
    return (quad_plane){ p->v0, p->dx, p->dy, p->dx * FF_QUAD_OX + p->dy * FF_QUAD_OY };
}

static inline v4f eval4(const quad_plane *p, float qx, float qy)
{
    const float base = p->v0 + p->dx * qx + p->dy * qy;
    return base + p->offset;
}

/* The planes of one triangle, ready for its quads. */
typedef struct quad_planes {
    quad_plane z, q, color[3], s, t;    /* colour: R, G, B (alpha is not kept) */
    /* Set when q and the colour are the same over the whole triangle (their
    ** planes have no slope: a face-on triangle of one colour): the colour,
    ** computed once. Each quad's own evaluation would give the same values
    ** (v0 + 0 x + 0 y is v0), but for the sign of a zero, which no byte
    ** shows. */
    int flat;
    v4f rgba[3];
    /* Every quad of the block lies in the buffer, as depth_test and
    ** store_quad take it. */
    int inside;
} quad_planes;

static inline int no_slope(const ff_plane *p)
{
    return p->dx == 0.0f && p->dy == 0.0f;
}

/* Window depth to the 24-bit stored value: clamped to [0,1], scaled and
** rounded to nearest even (doc/pipeline.md §5). */
static inline v4i depth24(v4f z)
{
    return v4_rint_to_int(v4_clamp(z, 1.0f) * V4F(FF_DEPTH_SCALE));
}

/* The lanes of a quad whose bits are set in mask, as a comparison gives them. */
static inline v4i lanes_of(unsigned mask)
{
    return ((v4i){ 1, 2, 4, 8 } & (int32_t)mask) != 0;
}

/* The four values of the quad whose top-left pixel is p, p + 1 and,
** a row `width` below, the other two. */
static inline v4i load_quad(const uint32_t *p, size_t width)
{
    v4i v;
    memcpy(&v, p, 8);
    memcpy((uint32_t *)&v + 2, p + width, 8);
    return v;
}

static inline void store_quad_all(uint32_t *p, size_t width, v4i v)
{
    memcpy(p, &v, 8);
    memcpy(p + width, (uint32_t *)&v + 2, 8);
}

/* Depth test (GL_LESS) of the covered pixels of the quad at (qx, qy) whose
** top-left pixel is buffer element row0; returns the pixels that pass,
** their new depth already stored. `inside`: all four pixels lie in the
** buffer, in the tile this thread draws (quads sit at even columns and rows,
** tiles at multiples of 64), so the uncovered ones may be read and written
** back unchanged: no branch per pixel. */
static inline unsigned depth_test(const ff_fragment_target *t, const quad_plane *zp, float qx,
                                  float qy, size_t row0, unsigned mask, int inside)
{
    const v4i z = depth24(eval4(zp, qx, qy));
    uint32_t *d0 = t->depth + row0, *d1 = d0 + t->width;
    if (inside || mask == 0xF) {
        const v4i stored = load_quad(d0, (size_t)t->width);
        mask &= v4_movemask(z < stored);
        if (mask) {
            const v4i pass = lanes_of(mask);
            store_quad_all(d0, (size_t)t->width, (pass & z) | (~pass & stored));
        }
        return mask;
    }
    /* Uncovered pixels may lie outside the buffer: not read; 0 fails. */
    const v4i stored = { mask & 1 ? (int32_t)d0[0] : 0, mask & 2 ? (int32_t)d0[1] : 0,
                         mask & 4 ? (int32_t)d1[0] : 0, mask & 8 ? (int32_t)d1[1] : 0 };
    mask &= v4_movemask(z < stored);
    if (mask & 1) d0[0] = (uint32_t)z[0];
    if (mask & 2) d0[1] = (uint32_t)z[1];
    if (mask & 4) d1[0] = (uint32_t)z[2];
    if (mask & 8) d1[1] = (uint32_t)z[3];
    return mask;
}

/* Channel `ch` of four packed texels as floats in [0,1] (GL §3.8.13:
** Ct = texel / 255). */
static inline v4f texel_channel(v4u texels, int ch)
{
    return __builtin_convertvector((v4i)((texels >> (8 * ch)) & 255u), v4f) / 255.0f;
}

/* The alpha byte of every pixel written: nothing reads a pixel's alpha
** (no blending, no alpha test, an RGB read-back), so none is computed. */
#define FF_ALPHA_STORED (0xFFu << 24)

/* Four colours' channel c to 8 bits, as ff_unorm8 makes it, shifted to
** its byte. */
static inline v4u unorm8_channel(v4f c, int ch)
{
    return (v4u)v4_rint_to_int(v4_clamp(c, 1.0f) * V4F(255.0f)) << (8 * ch);
}

/* The pixels in mask of the quad whose top-left pixel is buffer element
** row0 set to `packed`; a whole quad, or one `inside` (depth_test), as two
** 8-byte rows. */
static inline void store_quad(const ff_fragment_target *t, size_t row0, v4u packed, unsigned mask,
                              int inside)
{
    uint32_t *p0 = t->color + row0, *p1 = p0 + t->width;
    if (mask == 0xF) {
        store_quad_all(p0, (size_t)t->width, (v4i)packed);
        return;
    }
    if (inside) {
        const v4i keep = lanes_of(mask), old = load_quad(p0, (size_t)t->width);
        store_quad_all(p0, (size_t)t->width, (keep & (v4i)packed) | (~keep & old));
        return;
    }
    if (mask & 1) p0[0] = packed[0];
    if (mask & 2) p0[1] = packed[1];
    if (mask & 4) p1[0] = packed[2];
    if (mask & 8) p1[1] = packed[3];
}

/* A quad to shade: its top-left pixel (qx, qy), that pixel's buffer
** element, and the pixels to write. */
typedef struct quad_at {
    float qx, qy;
    size_t row0;
    unsigned mask;
} quad_at;

/* ---- untextured rows (fragment.c says how) ---- */

/* A plane over one block: (v0 + dx qx) for the block's four quad columns,
** made once a block, and each pixel's offset within its quad, by rows. */
typedef struct row_plane {
    v4f vx;                     /* v0 + dx qx, qx = bx, bx + 2, bx + 4, bx + 6 */
    float dy;
    v4f top, bottom;            /* offsets of the pixels TL TR TL TR, BL BR BL BR */
} row_plane;

static inline row_plane row_plane_of(const quad_plane *p, v4f qx)
{
    const v4f o = p->offset;
    return (row_plane){ V4F(p->v0) + V4F(p->dx) * qx, p->dy, (v4f){ o[0], o[1], o[0], o[1] },
                        (v4f){ o[2], o[3], o[2], o[3] } };
}

/* The plane's sixteen values on the quad row at fy: top row pixels 0-3
** and 4-7, then the bottom row's. */
static inline void row_values(const row_plane *p, float fy, v4f out[4])
{
    const v4f base = p->vx + V4F(p->dy * fy);
    const v4f left = { base[0], base[0], base[1], base[1] };
    const v4f right = { base[2], base[2], base[3], base[3] };
    out[0] = left + p->top;
    out[1] = right + p->top;
    out[2] = left + p->bottom;
    out[3] = right + p->bottom;
}

/* The pixel masks of the two rows of quad row `quads` (16 bits in the
** layout of `covered`): bit i of *upper and *lower is pixel i of the row. */
static inline void rows_of_quads(unsigned quads, unsigned *upper, unsigned *lower)
{
    if (quads == 0xFFFFu) {
        *upper = *lower = 0xFFu;
        return;
    }
    unsigned u = 0, l = 0;
    for (int c = 0; c < 4; c++) {
        u |= (quads >> (4 * c) & 3u) << (2 * c);
        l |= (quads >> (4 * c + 2) & 3u) << (2 * c);
    }
    *upper = u;
    *lower = l;
}

#if FF_WIDE
/* shade_rows (fragment.c) of an untextured triangle whose colour is not
** flat, eight pixels a step (fragment_avx2.c). */
void ff__fragment_shade_rows2(const ff_fragment_target *t, const row_plane planes[4], int bx,
                              int by, uint64_t covered);

/* depth_test_block (fragment.c), eight pixels a step (fragment_avx2.c). */
uint64_t ff__fragment_depth_block2(const ff_fragment_target *t, const quad_plane *p, int bx,
                                   int by, uint64_t covered);

/* shade for two quads a and b of a block, at (qx, qy), buffer elements
** row0, with pixel masks (a in the low four bits, b in the next four):
** textured triangles only (fragment_avx2.c). */
void ff__fragment_shade2(const ff_fragment_target *t, const ff_tri *tri, const quad_planes *qp,
                         float qx_a, float qy_a, float qx_b, float qy_b, size_t row0_a,
                         size_t row0_b, unsigned masks);
#endif

#endif
