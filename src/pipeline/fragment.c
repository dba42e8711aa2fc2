/*
** fragment.c: shading the 2x2 quads of a block (doc/pipeline.md §5, §6, §7).
**
** For each pixel centre (x + 1/2, y + 1/2) in GL window coordinates, every
** attribute comes from the triangle's planes by one fixed expression,
**     plane(x, y) = v0 + dx * (x - x0) + dy * (y - y0),
** never accumulated from a neighbour, so a pixel's value does not depend on
** where a tile or a block starts. Colour and texture coordinates are
** perspective-correct: a = plane(a q) / plane(q) with q = 1/w. Depth is
** screen-linear, clamped to [0,1] and stored as round(z (2^24 - 1)); GL_LESS
** passes iff it is below the stored value. Texturing sees all four pixel
** centres of the quad, covered or not, for its level of detail. The colour is
** rounded to 8 bits as Mesa does.
**
** Where the processor has AVX2, the quads of a textured triangle's block are
** shaded two at a time (fragment_avx2.c, texture_avx2.c),
** each in one half of 256-bit registers, by the same operations lane for
** lane: a frame is the same bytes on any x86-64 (make check-narrow).
*/
#include "fragment.h"
#include "fragment_quad.h"
#include "raster.h"

#include <string.h>

/* Colour (and texture) of the pixels in mask, written to the buffer. The
** four channels are written out one by one, not looped over: so they stay
** in registers. */
static void shade(const ff_fragment_target *t, const ff_tri *tri, const quad_planes *qp,
                  const quad_at *at)
{
    const float qx = at->qx, qy = at->qy;
    const size_t row0 = at->row0;
    const unsigned mask = at->mask;
    const v4f q = eval4(&qp->q, qx, qy);
    v4f r, g, b;                /* (no alpha: FF_ALPHA_STORED) */
    if (qp->flat) {
        r = qp->rgba[0], g = qp->rgba[1], b = qp->rgba[2];
    } else {
        r = eval4(&qp->color[0], qx, qy) / q, g = eval4(&qp->color[1], qx, qy) / q;
        b = eval4(&qp->color[2], qx, qy) / q;
    }
    if (tri->sampler.image) {
        /* Texture coordinates at all four pixels: the level of detail needs them. */
        const v4f s = eval4(&qp->s, qx, qy) / q;
        const v4f tt = eval4(&qp->t, qx, qy) / q;
        const v4u texels = ff__texture_sample_quad(&tri->sampler, s, tt, mask);
        const v4f tr = texel_channel(texels, 0), tg = texel_channel(texels, 1);
        const v4f tb = texel_channel(texels, 2);
        if (tri->tex_env == FF_REPLACE) {       /* GL_REPLACE: C = Ct */
            r = tr, g = tg, b = tb;
        } else {                                /* GL_MODULATE: C = Cf Ct */
            r *= tr, g *= tg, b *= tb;
        }
    }
    const v4u packed = unorm8_channel(r, 0) | unorm8_channel(g, 1) | unorm8_channel(b, 2) |
                       FF_ALPHA_STORED;
    store_quad(t, row0, packed, mask, qp->inside);
}

/* Four horizontally adjacent pixels' depths z against the stored values
** at d (all four in the buffer), those in mask (bit i: pixel i) taking
** part: the passing ones are stored; returns them as bits. */
static inline unsigned depth_test_row4(v4f z, uint32_t *d, unsigned mask)
{
    if (!mask) return 0;
    const v4i zi = depth24(z);
    v4i stored;
    memcpy(&stored, d, sizeof stored);
    const v4i pass = (zi < stored) & lanes_of(mask);
    const unsigned bits = v4_movemask(pass);
    if (bits) {
        const v4i merged = (pass & zi) | (~pass & stored);
        memcpy(d, &merged, sizeof merged);
    }
    return bits;
}

/* The depth test of the covered pixels of a block inside the tile, done
** a row of four pixels at a time, as the buffer holds them; returns the
** passing pixels in the layout of `covered`. Each pixel's depth is the same
** expression as in depth_test, base(quad) + offset(pixel), only gathered
** by rows, so the values and the outcome are the same. */
static uint64_t depth_test_block(const ff_fragment_target *t, const quad_plane *p, int bx, int by,
                                 uint64_t covered)
{
    const v4f qx = __builtin_convertvector(((v4i){ bx, bx + 2, bx + 4, bx + 6 }), v4f);
    const v4f o = p->offset;
    const v4f top_offset = { o[0], o[1], o[0], o[1] }, bottom_offset = { o[2], o[3], o[2], o[3] };
    uint64_t passed = 0;
    for (int row = 0; row < 4; row++) {
        const unsigned quads = (unsigned)(covered >> (16 * row)) & 0xFFFFu;
        if (!quads) continue;
        unsigned up, down;
        rows_of_quads(quads, &up, &down);
        const int fy = by + 2 * row;
        /* The corner values of this row's four quads. */
        const v4f base = (V4F(p->v0) + V4F(p->dx) * qx) + V4F(p->dy * (float)fy);
        const v4f left = { base[0], base[0], base[1], base[1] };
        const v4f right = { base[2], base[2], base[3], base[3] };
        uint32_t *top = t->depth + (size_t)fy * (size_t)t->width + (size_t)bx;
        uint32_t *bottom = top + t->width;
        const unsigned upper = depth_test_row4(left + top_offset, top, up & 0xFu) |
                               depth_test_row4(right + top_offset, top + 4, up >> 4) << 4;
        const unsigned lower = depth_test_row4(left + bottom_offset, bottom, down & 0xFu) |
                               depth_test_row4(right + bottom_offset, bottom + 4, down >> 4) << 4;
        passed |= (uint64_t)ff_quad_row(upper, lower) << (16 * row);
    }
    return passed;
}

/* ---- untextured rows (Gouraud fill) ------------------------------------------
** An untextured triangle's pixels need no level of detail, so nothing ties
** them to quads: a quad row of a block (two rows of eight pixels) is shaded
** as four vectors of four pixels that lie side by side in the buffer, and
** stored as they are. Each pixel's value is the expression the quad path
** evaluates, base(quad) + offset(pixel) with base = (v0 + dx qx) + dy qy,
** only gathered by rows (as depth_test_block gathers depths), so the bytes
** are the quad path's. */

/* Four pixels in a row of the buffer set to `packed` where mask (bit i:
** pixel i) says. */
static inline void store_row4(uint32_t *p, v4u packed, unsigned mask)
{
    if (mask == 0xF) {
        memcpy(p, &packed, sizeof packed);
    } else if (mask) {
        v4u old;
        memcpy(&old, p, sizeof old);
        const v4u keep = (v4u)lanes_of(mask);
        const v4u merged = (keep & packed) | (~keep & old);
        memcpy(p, &merged, sizeof merged);
    }
}

/* The colour of an untextured triangle at the pixels of a block that
** `covered` has (the layout of ff_block_fn), the block inside the tile:
** the colour planes divided by q, to 8 bits, by quad rows; or one colour
** (flat, packed). */
static void shade_rows(const ff_fragment_target *t, const row_plane planes[4], int flat,
                       uint32_t packed_flat, int bx, int by, uint64_t covered)
{
    for (int row = 0; row < 4; row++) {
        const unsigned quads = (unsigned)(covered >> (16 * row)) & 0xFFFFu;
        if (!quads) continue;
        const int fy = by + 2 * row;
        unsigned upper, lower;
        rows_of_quads(quads, &upper, &lower);
        uint32_t *top = t->color + (size_t)fy * (size_t)t->width + (size_t)bx;
        uint32_t *bottom = top + t->width;
        v4u packed[4];
        if (flat) {
            packed[0] = packed[1] = packed[2] = packed[3] =
                (v4u){ packed_flat, packed_flat, packed_flat, packed_flat };
        } else {
            v4f q[4], r[4], g[4], b[4];
            row_values(&planes[0], (float)fy, q);
            row_values(&planes[1], (float)fy, r);
            row_values(&planes[2], (float)fy, g);
            row_values(&planes[3], (float)fy, b);
            for (int k = 0; k < 4; k++)
                packed[k] = unorm8_channel(r[k] / q[k], 0) | unorm8_channel(g[k] / q[k], 1) |
                            unorm8_channel(b[k] / q[k], 2) | FF_ALPHA_STORED;
        }
        store_row4(top, packed[0], upper & 0xFu);
        store_row4(top + 4, packed[1], upper >> 4);
        store_row4(bottom, packed[2], lower & 0xFu);
        store_row4(bottom + 4, packed[3], lower >> 4);
    }
}

/* A block of an untextured triangle, inside the tile, its depth tested
** already: by rows (shade_rows), not quads. */
static inline void untextured_block(ff_fragment_target *t, const ff_tri *tri, int bx, int by,
                                    uint64_t covered, int wide)
{
    (void)wide;
    const ff_plane *attr = tri->attr;
    int flat = no_slope(&attr[FF_ATTR_Q]);
    for (int ch = 0; ch < 3; ch++) flat &= no_slope(&attr[FF_ATTR_R + ch]);
    quad_plane qp[4];
    qp[0] = quad_plane_of(&attr[FF_ATTR_Q]);
    for (int ch = 0; ch < 3; ch++) qp[1 + ch] = quad_plane_of(&attr[FF_ATTR_R + ch]);
    if (flat) {
        /* One colour: as the quad path makes it at the block's first quad. */
        const v4f q = eval4(&qp[0], (float)bx, (float)by);
        const v4u packed = unorm8_channel(eval4(&qp[1], (float)bx, (float)by) / q, 0) |
                           unorm8_channel(eval4(&qp[2], (float)bx, (float)by) / q, 1) |
                           unorm8_channel(eval4(&qp[3], (float)bx, (float)by) / q, 2) |
                           FF_ALPHA_STORED;
        shade_rows(t, NULL, 1, packed[0], bx, by, covered);
        return;
    }
    const v4f qx = __builtin_convertvector(((v4i){ bx, bx + 2, bx + 4, bx + 6 }), v4f);
    row_plane planes[4];
    for (int k = 0; k < 4; k++) planes[k] = row_plane_of(&qp[k], qx);
#if FF_WIDE
    if (wide) {
        ff__fragment_shade_rows2(t, planes, bx, by, covered);
        return;
    }
#endif
    shade_rows(t, planes, 0, 0, bx, by, covered);
}

/* A stale cell is cleared by the thread about to draw in it, only there:
** its pixels are then in that processor's cache for the triangles that
** follow, not written to memory and read back (-10 % on fill at 2 threads
** against clearing all the tiles drawn in first, in long runs of rows), and
** the cells of a tile no triangle reaches are never written at all (most of
** those a planet's tiles hold). */
void ff__fragment_clear_cells(ff_fragment_target *t, uint64_t cells)
{
    const size_t w = (size_t)t->width;
    const uint32_t rgba = t->clear_rgba;
    for (uint64_t left = t->stale & cells; left; left &= left - 1) {
        const int cell = __builtin_ctzll(left);
        const int px0 = t->tile_x0 + FF_CELL * (cell % FF_CELLS_X);
        const int py0 = t->tile_y0 + FF_CELL * (cell / FF_CELLS_X);
        const int py1 = py0 + FF_CELL < t->height ? py0 + FF_CELL : t->height;
        if (px0 + FF_CELL <= t->width) {
            /* A whole row of the cell: a fixed count, a few vector stores. */
            for (int y = py0; y < py1; y++) {
                uint32_t *color = t->color + (size_t)y * w + px0, *depth = t->depth + (size_t)y * w + px0;
                for (int x = 0; x < FF_CELL; x++) color[x] = rgba;
                for (int x = 0; x < FF_CELL; x++) depth[x] = FF_DEPTH_FAR;
            }
        } else {
            /* At the framebuffer's right edge; the bound in a local, or the
            ** stores might alias it. */
            const int px1 = t->width;
            for (int y = py0; y < py1; y++) {
                uint32_t *color = t->color + (size_t)y * w, *depth = t->depth + (size_t)y * w;
                for (int x = px0; x < px1; x++) color[x] = rgba;
                for (int x = px0; x < px1; x++) depth[x] = FF_DEPTH_FAR;
            }
        }
    }
    t->stale &= ~cells;
}

/* The cells of the tile (bin.h) that the block at (bx, by) reaches: the
** block starts in the tile, at an even pixel, and may reach into the cells
** right of and below its own. */
static inline uint64_t cells_under(const ff_fragment_target *t, int bx, int by)
{
    const int ox = bx - t->tile_x0, oy = by - t->tile_y0;
    const int cx = ox / FF_CELL, cy = oy / FF_CELL;
    uint64_t cells = (ox % FF_CELL && cx < FF_CELLS_X - 1 ? 3u : 1u) << cx;
    if (oy % FF_CELL && cy < FF_CELLS_X - 1) cells |= cells << FF_CELLS_X;
    return cells << (FF_CELLS_X * cy);
}

/* One block, with the two-quad path (wide) or without: a constant in each
** of the two kernels below, so each is compiled with its own path alone. */
static inline void fragment_block(void *target, const ff_tri *tri, int bx, int by,
                                  uint64_t covered, const int wide)
{
    (void)wide;                 /* (no two-quad path without FF_WIDE) */
    ff_fragment_target *t = target;
    if (t->stale) {
        const uint64_t cells = cells_under(t, bx, by);
        if (t->stale & cells) ff__fragment_clear_cells(t, cells);
    }
    quad_planes qp;
    qp.z = quad_plane_of(&tri->z);
    /* Depth first: it needs no division, and it decides which pixels need
    ** colour and texels at all. A whole covered block is tested at once;
    ** otherwise quad by quad, below. */
    /* Every quad of the block in the buffer (so in the tile drawn: quads
    ** never straddle tiles). */
    qp.inside = bx + 8 <= t->width && by + 8 <= t->height;
    /* The whole block in the tile drawn (a block starts at the triangle's
    ** first even column and row, so it may reach into the next tile, which
    ** another thread draws): then its rows may be read and written whole,
    ** the pixels not covered written back unchanged, and the depth test and
    ** an untextured triangle's colour go by rows. */
    const int by_rows = qp.inside && bx + 8 <= t->tile_x0 + FF_TILE && by + 8 <= t->tile_y0 + FF_TILE;
    const int block_tested = tri->depth_test && by_rows;
    if (block_tested) {
        const int whole = covered == ~(uint64_t)0;
#if FF_WIDE
        covered = wide ? ff__fragment_depth_block2(t, &qp.z, bx, by, covered)
                       : depth_test_block(t, &qp.z, bx, by, covered);
#else
        covered = depth_test_block(t, &qp.z, bx, by, covered);
#endif
        if (!covered) return;
        t->blocks_written += (uint32_t)whole;
    }
    if (!tri->sampler.image && by_rows) {
        untextured_block(t, tri, bx, by, covered, wide);
        return;
    }
    qp.q = quad_plane_of(&tri->attr[FF_ATTR_Q]);
    for (int ch = 0; ch < 3; ch++) qp.color[ch] = quad_plane_of(&tri->attr[FF_ATTR_R + ch]);
    qp.s = quad_plane_of(&tri->attr[FF_ATTR_S]);
    qp.t = quad_plane_of(&tri->attr[FF_ATTR_T]);
    qp.flat = no_slope(&tri->attr[FF_ATTR_Q]);
    for (int ch = 0; ch < 3; ch++) qp.flat &= no_slope(&tri->attr[FF_ATTR_R + ch]);
    if (qp.flat) {
        const v4f q = eval4(&qp.q, (float)bx, (float)by);
        for (int ch = 0; ch < 3; ch++) qp.rgba[ch] = eval4(&qp.color[ch], (float)bx, (float)by) / q;
    }
#if FF_WIDE
    /* Textured quads go two at a time: neighbours in a row where both have
    ** pixels to shade, and the others as they come, each waiting for the
    ** next. Each quad's values come from its own position alone, so the
    ** pairing changes no bit. */
    const int paired = wide && tri->sampler.image != NULL;
    quad_at waiting = { 0, 0, 0, 0 };
#endif
    const int test_quads = tri->depth_test && !block_tested;
    for (int row = 0; row < 4; row++) {
        if (!((covered >> (16 * row)) & 0xFFFFu)) continue;
        const int fy = by + 2 * row;
        const float qy = (float)fy;
        const size_t row_start = (size_t)fy * (size_t)t->width;
        unsigned masks[4];
        for (int col = 0; col < 4; col++) masks[col] = FF_QUAD_MASK(covered, 4 * row + col);
        if (test_quads)
            for (int col = 0; col < 4; col++)
                if (masks[col]) {
                    const int fx = bx + 2 * col;
                    masks[col] = depth_test(t, &qp.z, (float)fx, qy, row_start + (size_t)fx,
                                            masks[col], qp.inside);
                }
        for (int col = 0; col < 4; col++) {
            if (!masks[col]) continue;
            const int fx = bx + 2 * col;
            const size_t row0 = row_start + (size_t)fx;
#if FF_WIDE
            if (paired) {
                if ((col & 1) == 0 && masks[col + 1]) {
                    ff__fragment_shade2(t, tri, &qp, (float)fx, qy, (float)fx + 2.0f, qy, row0,
                                        row0 + 2, masks[col] | masks[col + 1] << 4);
                    col++;
                } else if (waiting.mask) {
                    ff__fragment_shade2(t, tri, &qp, waiting.qx, waiting.qy, (float)fx, qy,
                                        waiting.row0, row0, waiting.mask | masks[col] << 4);
                    waiting.mask = 0;
                } else {
                    waiting = (quad_at){ (float)fx, qy, row0, masks[col] };
                }
                continue;
            }
#endif
            const quad_at quad = { (float)fx, qy, row0, masks[col] };
            shade(t, tri, &qp, &quad);
        }
    }
#if FF_WIDE
    if (waiting.mask) shade(t, tri, &qp, &waiting);
#endif
}

/* ---- the kernels, chosen once ------------------------------------------------ */

void ff__fragment_block(void *target, const ff_tri *tri, int bx, int by, uint64_t covered)
{
    fragment_block(target, tri, bx, by, covered, 0);
}

#if FF_WIDE
static void fragment_block_wide(void *target, const ff_tri *tri, int bx, int by, uint64_t covered)
{
    fragment_block(target, tri, bx, by, covered, 1);
}
#endif

ff_block_fn ff__fragment_kernel(int wide)
{
#if FF_WIDE
    if (wide) return fragment_block_wide;
#endif
    (void)wide;
    return ff__fragment_block;
}
