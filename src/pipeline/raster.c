/*
** raster.c: which pixels a set-up triangle covers, walked as 2x2 quads and
** handed on as blocks of 4x4 quads.
**
** Quads sit at even columns and even framebuffer rows (rows counted from
** the top of the image), where llvmpipe puts them for an OSMesa buffer (FF
** §6 "One lambda per 2x2 quad"); the texture level of detail is chosen once
** per quad, so the alignment shows in the picture.
**
** The edge functions are stepped in int64, which is exact: the same pixels
** are covered whatever the rectangle, its origin or the order of the walk,
** and so whatever the tiling or thread count (FF §8).
*/
#include "internal.h"

/* Blocks of BLOCK x BLOCK pixels (4 x 4 quads) are decided first: since an
** edge function is linear, its extremes over a block are at the block's
** corners. A block outside one edge is skipped; a block inside all three has
** every pixel covered, with no test per pixel; only the others are walked
** quad by quad. The pixels covered are the same either way. */
#define BLOCK 8


static inline int64_t edge_at(const ff_tri *t, int k, int fx, int fy)
{
    return t->ex[k] * fx + t->ey[k] * fy + t->e0[k];
}

/* Covered-pixel mask of the quad at (fx, fy). */
static inline unsigned quad_mask(const ff_tri *t, int fx, int fy)
{
    unsigned mask = 0;
    const int64_t a0 = edge_at(t, 0, fx, fy), a1 = edge_at(t, 1, fx, fy), a2 = edge_at(t, 2, fx, fy);
    for (int k = 0; k < 4; k++) {
        const int dx = k & 1, dy = k >> 1;
        const int64_t a = a0 + dx * t->ex[0] + dy * t->ey[0];
        const int64_t b = a1 + dx * t->ex[1] + dy * t->ey[1];
        const int64_t c = a2 + dx * t->ex[2] + dy * t->ey[2];
        if ((a | b | c) >= 0) mask |= 1u << k;
    }
    return mask;
}

void ff_raster_triangle(const ff_tri *tri, const ff_rect *rect, ff_block_fn fn, void *user)
{
    const int x0 = tri->x0 > rect->x0 ? tri->x0 : rect->x0;
    const int y0 = tri->y0 > rect->y0 ? tri->y0 : rect->y0;
    const int x1 = tri->x1 < rect->x1 ? tri->x1 : rect->x1;
    const int y1 = tri->y1 < rect->y1 ? tri->y1 : rect->y1;
    if (x0 >= x1 || y0 >= y1) return;
    /* Quad-aligned start; pixels outside [x0,x1) x [y0,y1) are masked off. */
    const int qx0 = x0 & ~1, qy0 = y0 & ~1;
    for (int by = qy0; by < y1; by += BLOCK)
        for (int bx = qx0; bx < x1; bx += BLOCK) {
            const int bw = BLOCK - 1;
            int inside_all = 1, outside = 0;
            for (int k = 0; k < 3 && !outside; k++) {
                const int64_t e = edge_at(tri, k, bx, by);
                const int64_t sx = tri->ex[k] * bw, sy = tri->ey[k] * bw;
                const int64_t lo = e + (sx < 0 ? sx : 0) + (sy < 0 ? sy : 0);
                const int64_t hi = e + (sx > 0 ? sx : 0) + (sy > 0 ? sy : 0);
                if (hi < 0) outside = 1;
                else if (lo < 0) inside_all = 0;
            }
            if (outside) continue;
            const int ey1 = by + BLOCK < y1 ? by + BLOCK : y1;
            const int ex1 = bx + BLOCK < x1 ? bx + BLOCK : x1;
            uint64_t covered = 0;
            if (inside_all && bx >= x0 && by >= y0 && ex1 - bx == BLOCK && ey1 - by == BLOCK) {
                fn(user, tri, bx, by, ~(uint64_t)0);     /* the common case: all 64 */
                continue;
            }
            for (int fy = by; fy < ey1; fy += 2) {
                /* Rows of this quad inside the rectangle and the box. */
                unsigned rows = 0;
                if (fy >= y0) rows |= 0x3;
                if (fy + 1 < y1) rows |= 0xC;
                for (int fx = bx; fx < ex1; fx += 2) {
                    unsigned cols = 0;
                    if (fx >= x0) cols |= 0x5;
                    if (fx + 1 < x1) cols |= 0xA;
                    const unsigned mask = (inside_all ? 0xFu : quad_mask(tri, fx, fy)) & rows & cols;
                    const int q = 4 * ((fy - by) / 2) + (fx - bx) / 2;     /* quad in the block */
                    covered |= (uint64_t)mask << (4 * q);
                }
            }
            if (covered) fn(user, tri, bx, by, covered);
        }
}
