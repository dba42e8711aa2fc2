/*
** line.c: width-1 line segments (GL §3.4), for the assignment's axes and
** wireframe overlays (doc/scene-contract.md §9).
**
** GL's "diamond exit" rule, in the usual form for width 1: an x-major segment
** (|dx| >= |dy|) lights one pixel per column whose centre x + 1/2 lies in the
** half-open span [x_start, x_end), in the row whose centre is nearest the
** segment there; y-major segments the same with x and y swapped. The ends
** are snapped to 1/256 pixel first, as llvmpipe snaps every vertex, so a
** line that lies on a pixel boundary up to rounding lies on it exactly, and
** the tie goes where the triangle fill rule sends it: to the lower row of a
** horizontal line, the left column of a vertical one (measured against
** llvmpipe on the axes of the conformance scenes: the other choices, or no
** snapping, move whole axes by a pixel).
** Colour and depth interpolate linearly along the segment in window space,
** depth is tested like a triangle's. This matches llvmpipe's lines in most
** pixels but not at every endpoint: llvmpipe draws a line as a thin
** parallelogram with its own endpoint rules (lp_setup_line.c).
*/
#include "line.h"
#include "setup.h"

#include <math.h>

static void plot(const ff_framebuffer *fb, int depth_test, int fx, int fy, float z, const float c[4])
{
    if (fx < 0 || fy < 0 || fx >= fb->width || fy >= fb->height) return;
    const size_t idx = (size_t)fy * (size_t)fb->width + (size_t)fx;
    z = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
    const uint32_t Z = (uint32_t)rintf(z * FF_DEPTH_SCALE);
    if (depth_test) {
        if (!(Z < fb->depth[idx])) return;
        fb->depth[idx] = Z;
    }
    fb->color[idx] = ff_unorm8(c[0]) | ff_unorm8(c[1]) << 8 | ff_unorm8(c[2]) << 16 |
                      ff_unorm8(c[3]) << 24;
}

void ff__line_draw(const ff_framebuffer *fb, int depth_test, const ff_clipvert *a,
                  const ff_clipvert *b)
{
    float pa[3], pb[3];
    ff__framebuffer_position(fb->width, fb->height, a, pa);
    ff__framebuffer_position(fb->width, fb->height, b, pb);
    /* Clipping keeps both ends in the view in exact arithmetic; in float a
    ** huge coordinate can still overflow (a fuzzed scene found a NaN here):
    ** such a segment is not drawn. */
    for (int k = 0; k < 3; k++)
        if (!(fabsf(pa[k]) < 1e7f && fabsf(pb[k]) < 1e7f)) return;
    /* Snapped to 1/256 pixel as triangle vertices are (setup.c). */
    for (int k = 0; k < 2; k++) {
        pa[k] = rintf(pa[k] * 256.0f) / 256.0f;
        pb[k] = rintf(pb[k] * 256.0f) / 256.0f;
    }
    const float dx = pb[0] - pa[0], dy = pb[1] - pa[1];
    const int xmajor = fabsf(dx) >= fabsf(dy);
    const float major_len = xmajor ? dx : dy;
    if (major_len == 0.0f) return;
    const float start = xmajor ? pa[0] : pa[1], end = xmajor ? pb[0] : pb[1];
    const float lo = start < end ? start : end, hi = start < end ? end : start;
    /* Columns (or rows) whose centre lies in [lo, hi), within the framebuffer. */
    const int size = xmajor ? fb->width : fb->height;
    int first = (int)ceilf(lo - 0.5f), last = (int)ceilf(hi - 0.5f) - 1;
    if (first < 0) first = 0;
    if (last > size - 1) last = size - 1;
    for (int m = first; m <= last; m++) {
        const float t = (((float)m + 0.5f) - start) / major_len;
        const float minor = (xmajor ? pa[1] + t * dy : pa[0] + t * dx);
        /* Nearest centre; a tie (the segment exactly between two centres)
        ** goes to the pixel on the left or bottom edge (GL orientation) of
        ** the segment's width-1 parallelogram: the triangle fill rule. In
        ** framebuffer rows, bottom is the larger row. */
        if (!(fabsf(minor) < 1e7f)) continue;
        const int n = xmajor ? (int)floorf(minor) : (int)ceilf(minor) - 1;
        const float z = pa[2] + t * (pb[2] - pa[2]);
        float c[4];
        for (int ch = 0; ch < 4; ch++) c[ch] = a->color[ch] + t * (b->color[ch] - a->color[ch]);
        if (xmajor) plot(fb, depth_test, m, n, z, c);
        else plot(fb, depth_test, n, m, z, c);
    }
}
