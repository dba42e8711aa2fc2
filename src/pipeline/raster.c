/*
** raster.c: which pixels a set-up triangle covers, walked as 2x2 quads.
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

void ff_raster_triangle(const ff_tri *tri, const ff_rect *rect, ff_quad_fn fn, void *user)
{
    int x0 = tri->x0 > rect->x0 ? tri->x0 : rect->x0;
    int y0 = tri->y0 > rect->y0 ? tri->y0 : rect->y0;
    const int x1 = tri->x1 < rect->x1 ? tri->x1 : rect->x1;
    const int y1 = tri->y1 < rect->y1 ? tri->y1 : rect->y1;
    if (x0 >= x1 || y0 >= y1) return;
    x0 &= ~1;   /* quad-aligned; pixels left of the box are masked below */
    y0 &= ~1;
    const int64_t ex0 = tri->ex[0], ex1 = tri->ex[1], ex2 = tri->ex[2];
    const int64_t ey0 = tri->ey[0], ey1 = tri->ey[1], ey2 = tri->ey[2];
    for (int fy = y0; fy < y1; fy += 2) {
        /* Edge values at the quad's top-left pixel, then stepped along x. */
        int64_t e0 = ex0 * x0 + ey0 * fy + tri->e0[0];
        int64_t e1 = ex1 * x0 + ey1 * fy + tri->e0[1];
        int64_t e2 = ex2 * x0 + ey2 * fy + tri->e0[2];
        /* Rows of this quad inside the rectangle and the box. */
        unsigned rows = 0;
        if (fy >= rect->y0 && fy >= tri->y0) rows |= 0x3;
        if (fy + 1 < y1) rows |= 0xC;
        for (int fx = x0; fx < x1; fx += 2, e0 += 2 * ex0, e1 += 2 * ex1, e2 += 2 * ex2) {
            unsigned mask = 0;
            /* Pixels TL, TR, BL, BR: offsets (0,0) (1,0) (0,1) (1,1). */
            for (int k = 0; k < 4; k++) {
                const int dx = k & 1, dy = k >> 1;
                const int64_t a = e0 + dx * ex0 + dy * ey0;
                const int64_t b = e1 + dx * ex1 + dy * ey1;
                const int64_t c = e2 + dx * ex2 + dy * ey2;
                if ((a | b | c) >= 0) mask |= 1u << k;
            }
            unsigned cols = 0;
            if (fx >= rect->x0 && fx >= tri->x0) cols |= 0x5;
            if (fx + 1 < x1) cols |= 0xA;
            mask &= rows & cols;
            if (mask) fn(user, tri, fx, fy, mask);
        }
    }
}
