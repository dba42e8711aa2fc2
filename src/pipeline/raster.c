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
** and so whatever the tiling or thread count (doc/pipeline.md §8).
*/
#include "raster.h"
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

/* The pixels of the block at (bx, by) inside all three edges, quads up to
** column ex1 and row ey1 (exclusive). The edge values are stepped from the
** block's corner, exactly (int64), so they are the values edge_at gives. A
** pixel is covered iff no edge value is negative: the sign bit of their OR.
** With SSE2, two pixels of a quad share a register (64-bit lanes; the sign
** bits come out with movmskpd); the same integers either way. */
static uint64_t block_coverage(const ff_tri *t, int bx, int by, int ex1, int ey1)
{
    const int64_t ax = t->ex[0], bx_ = t->ex[1], cx = t->ex[2];
    const int64_t ay = t->ey[0], by_ = t->ey[1], cy = t->ey[2];
    int64_t ra = edge_at(t, 0, bx, by), rb = edge_at(t, 1, bx, by), rc = edge_at(t, 2, bx, by);
    uint64_t covered = 0;
#if defined(__SSE2__)
    /* Lanes: a quad's upper pixels (x, x + 1) and its lower ones. */
    const __m128i step_a = _mm_set1_epi64x(2 * ax), step_b = _mm_set1_epi64x(2 * bx_);
    const __m128i step_c = _mm_set1_epi64x(2 * cx);
    const __m128i off_a = _mm_set_epi64x(ax, 0), off_b = _mm_set_epi64x(bx_, 0);
    const __m128i off_c = _mm_set_epi64x(cx, 0);
    const __m128i down_a = _mm_set1_epi64x(ay), down_b = _mm_set1_epi64x(by_);
    const __m128i down_c = _mm_set1_epi64x(cy);
    for (int fy = by, q = 0; fy < ey1; fy += 2, q += 4) {
        __m128i a = _mm_add_epi64(_mm_set1_epi64x(ra), off_a);
        __m128i b = _mm_add_epi64(_mm_set1_epi64x(rb), off_b);
        __m128i c = _mm_add_epi64(_mm_set1_epi64x(rc), off_c);
        for (int fx = bx, qc = q; fx < ex1; fx += 2, qc++) {
            const __m128i upper = _mm_or_si128(_mm_or_si128(a, b), c);
            const __m128i lower = _mm_or_si128(_mm_or_si128(_mm_add_epi64(a, down_a),
                                                            _mm_add_epi64(b, down_b)),
                                               _mm_add_epi64(c, down_c));
            const unsigned negative = (unsigned)_mm_movemask_pd(_mm_castsi128_pd(upper)) |
                                      (unsigned)_mm_movemask_pd(_mm_castsi128_pd(lower)) << 2;
            covered |= (uint64_t)(~negative & 0xFu) << (4 * qc);
            a = _mm_add_epi64(a, step_a);
            b = _mm_add_epi64(b, step_b);
            c = _mm_add_epi64(c, step_c);
        }
        ra += 2 * ay;
        rb += 2 * by_;
        rc += 2 * cy;
    }
#else
    for (int fy = by, q = 0; fy < ey1; fy += 2, q += 4) {
        int64_t a = ra, b = rb, c = rc;
        for (int fx = bx, qc = q; fx < ex1; fx += 2, qc++) {
            unsigned m = (a | b | c) >= 0;
            m |= (unsigned)(((a + ax) | (b + bx_) | (c + cx)) >= 0) << 1;
            m |= (unsigned)(((a + ay) | (b + by_) | (c + cy)) >= 0) << 2;
            m |= (unsigned)(((a + ax + ay) | (b + bx_ + by_) | (c + cx + cy)) >= 0) << 3;
            covered |= (uint64_t)m << (4 * qc);
            a += 2 * ax;
            b += 2 * bx_;
            c += 2 * cx;
        }
        ra += 2 * ay;
        rb += 2 * by_;
        rc += 2 * cy;
    }
#endif
    return covered;
}

/* The pixels of the block at (bx, by) inside the rectangle r. */
static uint64_t block_bounds(int bx, int by, const ff_rect *r)
{
    /* Bit i of cols: column bx + i is inside; of rows likewise. */
    const int c0 = r->x0 - bx > 0 ? r->x0 - bx : 0, c1 = r->x1 - bx < BLOCK ? r->x1 - bx : BLOCK;
    const int r0 = r->y0 - by > 0 ? r->y0 - by : 0, r1 = r->y1 - by < BLOCK ? r->y1 - by : BLOCK;
    if (c0 >= c1 || r0 >= r1) return 0;
    const unsigned cols = ((1u << c1) - 1) & ~((1u << c0) - 1);
    const unsigned rows = ((1u << r1) - 1) & ~((1u << r0) - 1);
    /* The columns as the upper pixels of a row of quads; a lower pixel row
    ** is the same pattern two bits up. */
    const uint64_t upper = ff_quad_row(cols, 0);
    uint64_t inside = 0;
    for (int q = 0; q < 4; q++) {
        if (rows >> (2 * q) & 1u) inside |= upper << (16 * q);
        if (rows >> (2 * q + 1) & 1u) inside |= upper << (16 * q + 2);
    }
    return inside;
}

void ff__raster_triangle(const ff_tri *tri, const ff_rect *rect, ff_block_fn fn, void *user)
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
            /* Edge tests never pass outside the triangle's bounding box
            ** (it holds every sample point inside the triangle), so only
            ** the rectangle's bounds need masking, and only if the block
            ** reaches past them. */
            const int whole = bx >= rect->x0 && by >= rect->y0 && bx + BLOCK <= rect->x1 &&
                              by + BLOCK <= rect->y1;
            if (inside_all && whole) {
                fn(user, tri, bx, by, ~(uint64_t)0);     /* the common case: all 64 */
                continue;
            }
            const int ex1 = bx + BLOCK < x1 ? bx + BLOCK : x1;
            const int ey1 = by + BLOCK < y1 ? by + BLOCK : y1;
            uint64_t covered = inside_all ? ~(uint64_t)0 : block_coverage(tri, bx, by, ex1, ey1);
            if (!whole) covered &= block_bounds(bx, by, rect);
            if (covered) fn(user, tri, bx, by, covered);
        }
}
