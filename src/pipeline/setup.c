/*
** setup.c: triangle set-up (doc/pipeline.md §4, §5). From three clipped vertices to an
** ff_tri record that holds everything a rasteriser needs, so that any
** rectangle of the framebuffer can be rasterised from it alone.
**
** 1. Divide and map to the window: x_d = x_c * (1/w_c) (Mesa multiplies by
**    the reciprocal), x_w = (W/2) x_d + W/2, y_w likewise, z_w = z_d/2 + 1/2.
** 2. Snap to 1/256 pixel, as llvmpipe does (lp_setup_tri.c): the pixel centre
**    offset is subtracted first, X = round((x_w - 1/2) * 256) with ties to
**    even, so that pixel (i, j) is sampled at the integer point (256 i, 256 j).
** 3. The signed area (x2) of the snapped triangle, exact in int64, gives its
**    facing: > 0 is counter-clockwise (y up), the front. Zero draws nothing.
** 4. Edge functions E_k for the counter-clockwise edges v_k -> v_k+1. A pixel
**    is covered iff every E_k > 0, or E_k = 0 on a left edge (dY < 0) or a
**    bottom edge (dY = 0, dX > 0). This is llvmpipe's rule seen through the
**    window's y flip; the GL spec only asks that shared edges draw once.
**    Ties are folded in by subtracting 1 from E_k of the other edges, so the
**    rasteriser tests E_k >= 0 and nothing else.
** 5. Attribute planes from the float (unsnapped) window positions, as
**    llvmpipe builds them: for perspective correction, planes of q = 1/w and
**    of a * q for each attribute; depth is screen-linear.
*/
#include "setup.h"
#include "vec4.h"

#include <math.h>
#include <string.h>

void ff__window_position(int width, int height, const ff_clipvert *v, float out[3])
{
    const float inv_w = 1.0f / v->clip[3];
    const float hw = (float)width * 0.5f, hh = (float)height * 0.5f;
    out[0] = hw * (v->clip[0] * inv_w) + hw;
    out[1] = hh * (v->clip[1] * inv_w) + hh;
    out[2] = 0.5f * (v->clip[2] * inv_w) + 0.5f;
}

/* The same, with y in framebuffer rows (down from the top): Mesa draws into
** a window buffer through a viewport whose y scale is negative, so llvmpipe
** snaps and interpolates in this orientation. */
static inline void framebuffer_position(int width, int height, const ff_clipvert *v, float inv_w,
                                        float out[3])
{
    const float hw = (float)width * 0.5f, hh = (float)height * 0.5f;
    out[0] = hw * (v->clip[0] * inv_w) + hw;
    out[1] = -hh * (v->clip[1] * inv_w) + hh;
    out[2] = 0.5f * (v->clip[2] * inv_w) + 0.5f;
}

void ff__framebuffer_position(int width, int height, const ff_clipvert *v, float out[3])
{
    framebuffer_position(width, height, v, 1.0f / v->clip[3], out);
}

/* llvmpipe's plane (lp_state_setup.c): with d01 = v0 - v1 and d20 = v2 - v0,
**   dadx = (da01 dy20 - dy01 da20) / area,  dady = (da20 dx01 - dx20 da01) / area,
**   a0 = a_v0 - (dadx x0c + dady y0c),
** where (x0c, y0c) is vertex 0 minus the pixel-centre offset, so that the
** plane is evaluated at integer pixel coordinates. Made here for up to four
** attributes at once, one a lane: a0, a1, a2 are their values at the three
** vertices, and lane k's plane goes to p[k] for k < n. Each lane is
** computed alone, by IEEE operations, so its bits are those of the formula
** worked in scalars. */
static inline void make_planes4(v4f a0, v4f a1, v4f a2, const float geo[7], ff_plane *p, int n)
{
    const v4f dx01 = V4F(geo[0]), dy01 = V4F(geo[1]), dx20 = V4F(geo[2]), dy20 = V4F(geo[3]);
    const v4f x0c = V4F(geo[4]), y0c = V4F(geo[5]), inv_area = V4F(geo[6]);
    const v4f da01 = a0 - a1, da20 = a2 - a0;
    const v4f dx = (da01 * dy20 - dy01 * da20) * inv_area;
    const v4f dy = (da20 * dx01 - dx20 * da01) * inv_area;
    const v4f v0 = a0 - (dx * x0c + dy * y0c);
    for (int k = 0; k < n; k++) p[k] = (ff_plane){ v0[k], dx[k], dy[k] };
}

/* Smallest pixel index i with 256 i >= X, and largest with 256 i <= X. */
static int64_t ceil_div256(int64_t x) { return -((-x) >> 8); }
static int64_t floor_div256(int64_t x) { return x >> 8; }

void ff__setup_vertex(const ff_raster_state *rs, const ff_clipvert *v, ff_window_vertex *out)
{
    out->q = 1.0f / v->clip[3];     /* also the divisor of the position: one division */
    framebuffer_position(rs->width, rs->height, v, out->q, out->win);
    const float sx = (out->win[0] - 0.5f) * 256.0f, sy = (out->win[1] - 0.5f) * 256.0f;
    /* Clipping keeps positions within the window; anything else (NaN
    ** from a degenerate w) is dropped. */
    out->ok = fabsf(sx) < 1e9f && fabsf(sy) < 1e9f;
    if (!out->ok) {
        out->X = out->Y = 0;
        return;
    }
    /* Ties to even, as cvtps2dq; ff_rint_small is exact below 2^22. */
    const float rx = fabsf(sx) < 4194304.0f ? ff_rint_small(sx) : rintf(sx);
    const float ry = fabsf(sy) < 4194304.0f ? ff_rint_small(sy) : rintf(sy);
    out->X = (int64_t)rx;
    /* Snapped in framebuffer rows, then turned exactly to GL's y-up. */
    out->Y = (int64_t)(rs->height - 1) * 256 - (int64_t)ry;
}

int ff__setup_coverage(const ff_raster_state *rs, const ff_window_vertex *w0,
                      const ff_window_vertex *w1, const ff_window_vertex *w2, ff_tri *tri,
                      ff_setup_geometry *g)
{
    const ff_window_vertex *wv[3] = { w0, w1, w2 };
    if (!(w0->ok && w1->ok && w2->ok)) return 0;
    const int64_t X[3] = { w0->X, w1->X, w2->X }, Y[3] = { w0->Y, w1->Y, w2->Y };
    const int H = rs->height;
    int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area2 == 0) return 0;
    int order[3] = { 0, 1, 2 };
    if (area2 < 0) {
        if (rs->cull_face) return 0;            /* glCullFace(GL_BACK) */
        order[1] = 2;                           /* draw it, wound the other way */
        order[2] = 1;
    }

    /* Bounding box of the sample points inside the snapped triangle; first,
    ** since many small triangles hold no pixel centre at all. */
    int64_t minX = X[0], maxX = X[0], minY = Y[0], maxY = Y[0];
    for (int k = 1; k < 3; k++) {
        if (X[k] < minX) minX = X[k];
        if (X[k] > maxX) maxX = X[k];
        if (Y[k] < minY) minY = Y[k];
        if (Y[k] > maxY) maxY = Y[k];
    }
    int64_t i0 = ceil_div256(minX), i1 = floor_div256(maxX) + 1;
    int64_t j0 = ceil_div256(minY), j1 = floor_div256(maxY) + 1;
    if (i0 < 0) i0 = 0;
    if (j0 < 0) j0 = 0;
    if (i1 > rs->width) i1 = rs->width;
    if (j1 > H) j1 = H;
    if (i0 >= i1 || j0 >= j1) return 0;
    tri->x0 = (int)i0;
    tri->x1 = (int)i1;
    tri->y0 = H - (int)j1;          /* GL rows [j0, j1) are framebuffer rows (H-j1, H-j0] */
    tri->y1 = H - (int)j0;

    /* Edges, in GL pixel coordinates (i, j), then turned into framebuffer
    ** rows fy = H - 1 - j. */
    for (int k = 0; k < 3; k++) {
        const int a = order[k], b = order[(k + 1) % 3];
        const int64_t dX = X[b] - X[a], dY = Y[b] - Y[a];
        /* E(i, j) = dX (256 j - Y_a) - dY (256 i - X_a) = A i + B j + C */
        const int64_t A = -256 * dY, B = 256 * dX;
        int64_t C = dY * X[a] - dX * Y[a];
        const int inclusive = dY < 0 || (dY == 0 && dX > 0);   /* left or bottom */
        if (!inclusive) C -= 1;
        tri->ex[k] = A;
        tri->ey[k] = -B;
        tri->e0[k] = C + B * (H - 1);
    }

    /* Attribute planes over the float positions (framebuffer orientation),
    ** in the possibly reordered winding. */
    const int a = order[0], b = order[1], c = order[2];
    float *geo = g->geo;
    geo[0] = wv[a]->win[0] - wv[b]->win[0];                 /* dx01 */
    geo[1] = wv[a]->win[1] - wv[b]->win[1];                 /* dy01 */
    geo[2] = wv[c]->win[0] - wv[a]->win[0];                 /* dx20 */
    geo[3] = wv[c]->win[1] - wv[a]->win[1];                 /* dy20 */
    geo[4] = wv[a]->win[0] - 0.5f;                      /* x0c */
    geo[5] = wv[a]->win[1] - 0.5f;                      /* y0c */
    float area = geo[0] * geo[3] - geo[2] * geo[1];
    if (area == 0.0f) return 0;     /* collinear in float: no plane (sub-ulp sliver) */
    geo[6] = 1.0f / area;
    g->order[0] = a;
    g->order[1] = b;
    g->order[2] = c;
    g->q[0] = wv[a]->q;
    g->q[1] = wv[b]->q;
    g->q[2] = wv[c]->q;
    /* The planes of q and of depth, one a lane. */
    ff_plane qz[2];
    make_planes4((v4f){ g->q[0], wv[a]->win[2] }, (v4f){ g->q[1], wv[b]->win[2] },
                 (v4f){ g->q[2], wv[c]->win[2] }, geo, qz, 2);
    tri->attr[FF_ATTR_Q] = qz[0];
    tri->z = qz[1];

    tri->sampler = rs->sampler;
    tri->tex_env = rs->tex_env;
    tri->depth_test = rs->depth_test;
    return 1;
}

void ff__setup_attributes(const ff_setup_geometry *g, const ff_clipvert *v0, const ff_clipvert *v1,
                         const ff_clipvert *v2, ff_tri *tri)
{
    const ff_clipvert *v[3] = { v0, v1, v2 };
    const ff_clipvert *va = v[g->order[0]], *vb = v[g->order[1]], *vc = v[g->order[2]];
    const v4f q0 = V4F(g->q[0]), q1 = V4F(g->q[1]), q2 = V4F(g->q[2]);
    /* The four colour channels, then s and t, each channel a lane. */
    v4f ca, cb, cc;
    memcpy(&ca, va->color, sizeof ca);
    memcpy(&cb, vb->color, sizeof cb);
    memcpy(&cc, vc->color, sizeof cc);
    make_planes4(ca * q0, cb * q1, cc * q2, g->geo, &tri->attr[FF_ATTR_R], 4);
    const v4f ta = { va->tex[0], va->tex[1], 0, 0 }, tb = { vb->tex[0], vb->tex[1], 0, 0 };
    const v4f tc = { vc->tex[0], vc->tex[1], 0, 0 };
    make_planes4(ta * q0, tb * q1, tc * q2, g->geo, &tri->attr[FF_ATTR_S], 2);
}

int ff__setup_triangle(const ff_raster_state *rs, const ff_clipvert *v0, const ff_clipvert *v1,
                      const ff_clipvert *v2, ff_tri *tri)
{
    ff_window_vertex w[3];
    ff__setup_vertex(rs, v0, &w[0]);
    ff__setup_vertex(rs, v1, &w[1]);
    ff__setup_vertex(rs, v2, &w[2]);
    ff_setup_geometry g;
    if (!ff__setup_coverage(rs, &w[0], &w[1], &w[2], tri, &g)) return 0;
    ff__setup_attributes(&g, v0, v1, v2, tri);
    return 1;
}
