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

/* Value at pixel (qx + ox, qy + oy) of the quad at (qx, qy): the quad's
** value plus the pixel's offset within it, as llvmpipe's interpolator does. */
static inline float eval(const ff_plane *p, float qx, float qy, int ox, int oy)
{
    const float base = p->v0 + p->dx * qx + p->dy * qy;
    const float off = (ox ? p->dx : 0.0f) + (oy ? p->dy : 0.0f);
    return base + off;
}

void ff_fragment_quad(void *target, const ff_tri *tri, int fx, int fy, unsigned mask)
{
    const ff_fragment_target *t = target;
    float rgba[4][4], s[4], tt[4];
    uint32_t zval[4];
    for (int k = 0; k < 4; k++) {
        /* Planes are evaluated at integer framebuffer coordinates: the
        ** pixel-centre offset is folded into each plane's v0 (setup.c). */
        const float qx = (float)fx, qy = (float)fy;
        const int ox = k & 1, oy = k >> 1;
        const float q = eval(&tri->attr[FF_ATTR_Q], qx, qy, ox, oy);
        for (int ch = 0; ch < 4; ch++)
            rgba[k][ch] = eval(&tri->attr[FF_ATTR_R + ch], qx, qy, ox, oy) / q;
        s[k] = eval(&tri->attr[FF_ATTR_S], qx, qy, ox, oy) / q;
        tt[k] = eval(&tri->attr[FF_ATTR_T], qx, qy, ox, oy) / q;
        float z = eval(&tri->z, qx, qy, ox, oy);
        z = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
        zval[k] = (uint32_t)rintf(z * 16777215.0f);
    }
    /* Depth test first: it does not depend on the texture, and it decides
    ** which pixels need a texel at all. */
    if (tri->depth_test) {
        for (int k = 0; k < 4; k++) {
            if (!(mask & (1u << k))) continue;
            const size_t i = (size_t)(fy + (k >> 1)) * (size_t)t->width + (size_t)(fx + (k & 1));
            if (zval[k] < t->depth[i]) t->depth[i] = zval[k];
            else mask &= ~(1u << k);
        }
        if (!mask) return;
    }
    uint8_t texel[4][4];
    if (tri->texture) ff_texture_sample_quad(tri->texture, s, tt, mask, texel);
    for (int k = 0; k < 4; k++) {
        if (!(mask & (1u << k))) continue;
        float *c = rgba[k];
        if (tri->texture) {
            if (tri->tex_env == FF_REPLACE) {
                for (int ch = 0; ch < 4; ch++) c[ch] = (float)texel[k][ch] / 255.0f;
            } else {
                /* GL_MODULATE (GL §3.8.13): C = Cf Ct with Ct = texel / 255. */
                for (int ch = 0; ch < 4; ch++) c[ch] *= (float)texel[k][ch] / 255.0f;
            }
        }
        const size_t i = (size_t)(fy + (k >> 1)) * (size_t)t->width + (size_t)(fx + (k & 1));
        t->color[i] = ff_unorm8(c[0]) | ff_unorm8(c[1]) << 8 | ff_unorm8(c[2]) << 16 |
                      ff_unorm8(c[3]) << 24;
    }
}
