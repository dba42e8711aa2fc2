/*
** line.c: width-1 line segments (GL §3.4), for the assignment's axes and
** wireframe overlays (render-contract §9).
**
** GL's "diamond exit" rule, in the usual form for width 1: an x-major segment
** (|dx| >= |dy|) lights one pixel per column whose centre x + 1/2 lies in the
** half-open span [x_start, x_end), in the row whose centre is nearest the
** segment there (a tie goes to the lower row, as the bottom-edge rule of the
** triangle rasteriser would); y-major segments the same with x and y swapped.
** Colour and depth interpolate linearly along the segment in window space,
** depth is tested like a triangle's. This matches llvmpipe's lines in most
** pixels but not at every endpoint: llvmpipe draws a line as a thin
** parallelogram with its own endpoint rules (lp_setup_line.c).
*/
#include "internal.h"

#include <math.h>

static void plot(const ff_context *ctx, int i, int j, float z, const float c[4])
{
    if (i < 0 || j < 0 || i >= ctx->width || j >= ctx->height) return;
    const size_t idx = (size_t)(ctx->height - 1 - j) * (size_t)ctx->width + (size_t)i;
    z = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
    const uint32_t Z = (uint32_t)rintf(z * 16777215.0f);
    if (ctx->depth_test) {
        if (!(Z < ctx->depth[idx])) return;
        ctx->depth[idx] = Z;
    }
    ctx->color[idx] = ff_unorm8(c[0]) | ff_unorm8(c[1]) << 8 | ff_unorm8(c[2]) << 16 |
                      ff_unorm8(c[3]) << 24;
}

void ff_line_draw(const ff_context *ctx, const ff_clipvert *a, const ff_clipvert *b)
{
    float pa[3], pb[3];
    ff_window_position(ctx, a, pa);
    ff_window_position(ctx, b, pb);
    const float dx = pb[0] - pa[0], dy = pb[1] - pa[1];
    const int xmajor = fabsf(dx) >= fabsf(dy);
    const float major_len = xmajor ? dx : dy;
    if (major_len == 0.0f) return;
    const float start = xmajor ? pa[0] : pa[1], end = xmajor ? pb[0] : pb[1];
    const float lo = start < end ? start : end, hi = start < end ? end : start;
    /* Columns (or rows) whose centre lies in [lo, hi). */
    const int first = (int)ceilf(lo - 0.5f), last = (int)ceilf(hi - 0.5f) - 1;
    for (int m = first; m <= last; m++) {
        const float t = (((float)m + 0.5f) - start) / major_len;
        const float minor = (xmajor ? pa[1] + t * dy : pa[0] + t * dx);
        const int n = (int)ceilf(minor) - 1;    /* centre nearest; ties to the lower */
        const float z = pa[2] + t * (pb[2] - pa[2]);
        float c[4];
        for (int ch = 0; ch < 4; ch++) c[ch] = a->color[ch] + t * (b->color[ch] - a->color[ch]);
        if (xmajor) plot(ctx, m, n, z, c);
        else plot(ctx, n, m, z, c);
    }
}
