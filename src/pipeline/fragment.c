/*
** fragment.c: shading one 2x2 quad (FF §5, §6, §7).
**
** For each pixel centre (x + 1/2, y + 1/2) in GL window coordinates, every
** attribute comes from the triangle's planes by one fixed expression,
**     plane(x, y) = v0 + dx * (x - x0) + dy * (y - y0),
** never accumulated from a neighbour, so a pixel's value does not depend on
** where a tile starts. Colour and texture coordinates are perspective-correct:
** a = plane(a q) / plane(q) with q = 1/w. Depth is screen-linear, clamped to
** [0,1] and stored as round(z (2^24 - 1)); GL_LESS passes iff it is below the
** stored value. Texturing sees all four pixel centres of the quad, covered or
** not, for its level of detail. The colour is rounded to 8 bits as Mesa does.
*/
#include "internal.h"

/* The four pixels of a quad as the four lanes of a vector, in the order
** top-left, top-right, bottom-left, bottom-right. Each lane does exactly the
** scalar IEEE operation (GCC and Clang vector extensions: SSE on x86, NEON
** on ARM, plain code elsewhere), so the bytes do not depend on the machine. */
typedef float v4f __attribute__((vector_size(16)));

static const v4f OX = { 0, 1, 0, 1 }, OY = { 0, 0, 1, 1 };

/* A plane at the four pixels of the quad whose top-left pixel is (qx, qy):
** the value at the quad's corner plus each pixel's offset, as llvmpipe's
** interpolator forms them. */
static inline v4f eval4(const ff_plane *p, float qx, float qy)
{
    const float base = p->v0 + p->dx * qx + p->dy * qy;
    return base + (p->dx * OX + p->dy * OY);
}

void ff_fragment_quad(void *target, const ff_tri *tri, int fx, int fy, unsigned mask)
{
    const ff_fragment_target *t = target;
    const float qx = (float)fx, qy = (float)fy;
    const size_t row0 = (size_t)fy * (size_t)t->width + (size_t)fx;
    const size_t index[4] = { row0, row0 + 1, row0 + (size_t)t->width, row0 + (size_t)t->width + 1 };
    /* Depth first: it needs no division, and it decides which pixels need
    ** colour and texels at all. */
    const v4f z = eval4(&tri->z, qx, qy);
    if (tri->depth_test) {
        for (int k = 0; k < 4; k++) {
            if (!(mask & (1u << k))) continue;
            const float zk = z[k] > 0.0f ? (z[k] < 1.0f ? z[k] : 1.0f) : 0.0f;
            const uint32_t Z = (uint32_t)rintf(zk * 16777215.0f);   /* up to 2^24: libm's */
            if (Z < t->depth[index[k]]) t->depth[index[k]] = Z;
            else mask &= ~(1u << k);
        }
        if (!mask) return;
    }
    const v4f q = eval4(&tri->attr[FF_ATTR_Q], qx, qy);
    v4f c[4];
    for (int ch = 0; ch < 4; ch++) c[ch] = eval4(&tri->attr[FF_ATTR_R + ch], qx, qy) / q;
    if (tri->texture) {
        /* Texture coordinates at all four pixels: the level of detail needs them. */
        const v4f s = eval4(&tri->attr[FF_ATTR_S], qx, qy) / q;
        const v4f tt = eval4(&tri->attr[FF_ATTR_T], qx, qy) / q;
        const float sa[4] = { s[0], s[1], s[2], s[3] }, ta[4] = { tt[0], tt[1], tt[2], tt[3] };
        uint8_t texel[4][4];
        ff_texture_sample_quad(tri->texture, sa, ta, mask, texel);
        for (int ch = 0; ch < 4; ch++) {
            const v4f tex = { (float)texel[0][ch], (float)texel[1][ch], (float)texel[2][ch],
                              (float)texel[3][ch] };
            /* GL_MODULATE (GL §3.8.13): C = Cf Ct with Ct = texel / 255;
            ** GL_REPLACE: C = Ct. */
            if (tri->tex_env == FF_REPLACE) c[ch] = tex / 255.0f;
            else c[ch] *= tex / 255.0f;
        }
    }
    for (int k = 0; k < 4; k++) {
        if (!(mask & (1u << k))) continue;
        t->color[index[k]] = ff_unorm8(c[0][k]) | ff_unorm8(c[1][k]) << 8 |
                             ff_unorm8(c[2][k]) << 16 | ff_unorm8(c[3][k]) << 24;
    }
}
