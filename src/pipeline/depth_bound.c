/*
** depth_bound.c: skipping a triangle that lies wholly behind what a tile
** already holds (a coarse "hierarchical depth" test, one level: the tile).
**
** Each tile keeps an upper bound of the depth values stored in it (ff_bins:
** depth_max). With the depth test GL_LESS, a pixel is drawn only if its
** depth is below the stored value, and a drawn pixel only ever lowers it,
** so the bound stays true whatever is drawn; a clear sets it back to 1.0.
** If the smallest depth a triangle can have in the tile is at or above the
** bound, none of its pixels can pass and the tile's rasteriser skips it.
** The skip is exact: it leaves out only work whose every pixel would fail,
** so no byte changes (doc/pipeline.md §8).
**
** The smallest depth comes from the triangle's depth plane at the corners
** of the rectangle it may touch, less a margin for the float rounding of
** each pixel's own evaluation (fragment.c), so it is never above the value
** any pixel gets. The bound itself is made again from the buffer (the
** largest stored value) only after enough whole blocks were written since
** the last time to lower it, and only when a triangle could use it.
*/
#include "depth_bound.h"

#include <math.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

uint32_t ff__depth_lower_bound(const ff_plane *z, int x0, int y0, int x1, int y1)
{
    /* The pixels are (x, y) with x0 <= x < x1, y0 <= y < y1 (centres at the
    ** integer coordinates the planes are written in, stages.h). A plane's
    ** smallest value over a rectangle is at a corner. */
    const double v0 = z->v0, dx = z->dx, dy = z->dy;
    const double xa = x0, xb = x1 - 1, ya = y0, yb = y1 - 1;
    const double lo = v0 + fmin(dx * xa, dx * xb) + fmin(dy * ya, dy * yb);
    /* Each pixel's depth is a few float additions and products of terms no
    ** larger than these (fragment.c: eval4 and depth_test_block); each step
    ** errs by at most 2^-24 of its result. 2^-20 of their sum is well above
    ** that total. */
    const double terms = fabs(v0) + fabs(dx) * (fabs(xa) + fabs(xb) + 2) +
                         fabs(dy) * (fabs(ya) + fabs(yb) + 2);
    const double zmin = lo - 0x1p-20 * terms;
    if (!isfinite(zmin) || zmin <= 0.0) return 0;    /* NaN depths are stored as 0 */
    /* depth24 = rint(clamp(z) * (2^24 - 1)) in float: at least
    ** floor(z (2^24 - 1)) - 1; one more for this double arithmetic. */
    const double scaled = floor((zmin < 1.0 ? zmin : 1.0) * (double)FF_DEPTH_SCALE) - 2.0;
    return scaled > 0.0 ? (uint32_t)scaled : 0;
}

uint32_t ff__depth_max(const uint32_t *depth, int width, const ff_rect *r)
{
    uint32_t top = 0;
#if defined(__SSE2__)
    /* Stored depths are below 2^24, so each is exactly a float, and SSE's
    ** float maximum (one instruction) orders them. */
    __m128 m = _mm_setzero_ps();
#endif
    for (int y = r->y0; y < r->y1; y++) {
        const uint32_t *row = depth + (size_t)y * (size_t)width;
        int x = r->x0;
#if defined(__SSE2__)
        for (; x + 4 <= r->x1; x += 4)
            m = _mm_max_ps(m, _mm_cvtepi32_ps(_mm_loadu_si128((const __m128i *)(row + x))));
#endif
        for (; x < r->x1; x++) top = row[x] > top ? row[x] : top;
    }
#if defined(__SSE2__)
    float lanes[4];
    _mm_storeu_ps(lanes, m);
    for (int k = 0; k < 4; k++) top = (uint32_t)lanes[k] > top ? (uint32_t)lanes[k] : top;
#endif
    return top;
}
