/*
** clip.c: clipping in homogeneous clip space, before any division (GL §2.12,
** doc/pipeline.md §3). The view volume is -w <= x, y, z <= w.
**
** Triangles: one Sutherland-Hodgman pass per plane, in Mesa's order
** x <= w, x >= -w, y <= w, y >= -w, z >= -w (near), z <= w (far). A vertex is
** inside a plane when its distance dp = plane . clip >= 0. Where an edge
** crosses, the new vertex interpolates position, colour and texture
** coordinates linearly in clip space, which is exactly perspective-correct.
**
** Like Mesa's draw_pipe_clip.c, the interpolation always starts from the
** vertex outside the plane (t = dp_out / (dp_out - dp_in)): an edge shared by
** two triangles is then cut at the same point whichever way round each
** triangle walks it, so clipped meshes stay watertight.
**
** The near plane also removes every point with w <= 0 (at the near plane
** w = znear > 0), so nothing behind the eye survives to the division.
*/
#include "clip.h"
#include "vec4.h"

#include <string.h>

/* Signed distance to plane p (0..5), positive inside. */
static float plane_dist(int p, const float c[4])
{
    switch (p) {
    case 0: return c[3] - c[0];     /* x <= w */
    case 1: return c[3] + c[0];     /* x >= -w */
    case 2: return c[3] - c[1];     /* y <= w */
    case 3: return c[3] + c[1];     /* y >= -w */
    case 4: return c[3] + c[2];     /* z >= -w, near */
    default: return c[3] - c[2];    /* z <= w, far */
    }
}

/* out = a + t (b - a), every attribute. */
static void lerp_vert(const ff_clipvert *a, const ff_clipvert *b, float t, ff_clipvert *out)
{
    for (int k = 0; k < 4; k++) out->clip[k] = a->clip[k] + t * (b->clip[k] - a->clip[k]);
    for (int k = 0; k < 4; k++) out->color[k] = a->color[k] + t * (b->color[k] - a->color[k]);
    for (int k = 0; k < 2; k++) out->tex[k] = a->tex[k] + t * (b->tex[k] - a->tex[k]);
}

/* The crossing of edge in-out, interpolated from the outside vertex. */
static void crossing(const ff_clipvert *out_v, float dp_out, const ff_clipvert *in_v,
                     float dp_in, ff_clipvert *res)
{
    lerp_vert(out_v, in_v, dp_out / (dp_out - dp_in), res);
}

unsigned ff__clip_outcode(const float c[4])
{
    /* The six distances of plane_dist, four and two at once: this test runs
    ** for every vertex, and almost every vertex is inside. (w - x is
    ** w + (-x) in IEEE arithmetic, the same bits.) */
    const v4f w = V4F(c[3]);
    const v4f d0 = w + (v4f){ -c[0], c[0], -c[1], c[1] };     /* planes 0-3 */
    const v4f d1 = w + (v4f){ c[2], -c[2], 0.0f, 0.0f };      /* planes 4, 5 */
    if ((v4_movemask(d0 != d0) | (v4_movemask(d1 != d1) & 3u)) != 0) return FF_CLIP_NAN;
    const v4f zero = V4F(0.0f);
    return (v4_movemask(~(d0 >= zero)) | (v4_movemask(~(d1 >= zero)) & 3u) << 4);
}

int ff__clip_triangle(const ff_clipvert *in[3], ff_clipvert out[FF_CLIP_MAX_VERTS])
{
    const unsigned code[3] = { ff__clip_outcode(in[0]->clip), ff__clip_outcode(in[1]->clip),
                               ff__clip_outcode(in[2]->clip) };
    return ff__clip_triangle_coded(in, code, out);
}

int ff__clip_triangle_coded(const ff_clipvert *in[3], const unsigned code[3],
                           ff_clipvert out[FF_CLIP_MAX_VERTS])
{
    if ((code[0] | code[1] | code[2]) & FF_CLIP_NAN) return 0;  /* a NaN drops the triangle */
    const unsigned outside_all = code[0] & code[1] & code[2];
    const unsigned outside_any = code[0] | code[1] | code[2];
    if (outside_all) return 0;                  /* all three outside one plane */
    if (!outside_any) return FF_CLIP_INSIDE;    /* untouched */
    for (int i = 0; i < 3; i++) out[i] = *in[i];

    ff_clipvert buf[FF_CLIP_MAX_VERTS];
    ff_clipvert *src = out, *dst = buf;
    int n = 3;
    for (int p = 0; p < 6 && n > 0; p++) {
        if (!(outside_any & (1u << p))) continue;
        int m = 0;
        for (int i = 1; i <= n; i++) {
            /* Edges v0->v1, v1->v2, ..., v(n-1)->v0, so that the polygon
            ** starts where Mesa's does and the fan below matches its fan. */
            const ff_clipvert *prev = &src[i - 1], *cur = &src[i % n];
            const float dprev = plane_dist(p, prev->clip), dcur = plane_dist(p, cur->clip);
            /* Each edge prev -> cur: keep prev if inside; add the crossing
            ** if the edge crosses (in Mesa's order, prev first). */
            if (dprev >= 0) {
                if (m < FF_CLIP_MAX_VERTS) dst[m++] = *prev;
            }
            if ((dprev >= 0) != (dcur >= 0) && m < FF_CLIP_MAX_VERTS) {
                if (dprev < 0) crossing(prev, dprev, cur, dcur, &dst[m++]);
                else crossing(cur, dcur, prev, dprev, &dst[m++]);
            }
        }
        n = m;
        ff_clipvert *t = src; src = dst; dst = t;
    }
    if (n < 3) return 0;
    if (src != out) memcpy(out, src, (size_t)n * sizeof *out);
    return n;
}

int ff__clip_line(const ff_clipvert *a, const ff_clipvert *b, ff_clipvert out[2])
{
    /* Parametric clipping: keep t in [t0, t1] of a + t (b - a). */
    float t0 = 0.0f, t1 = 1.0f;
    for (int p = 0; p < 6; p++) {
        const float da = plane_dist(p, a->clip), db = plane_dist(p, b->clip);
        if (da != da || db != db) return 0;
        if (da < 0 && db < 0) return 0;
        if (da < 0) {
            const float t = da / (da - db);
            if (t > t0) t0 = t;
        } else if (db < 0) {
            const float t = da / (da - db);
            if (t < t1) t1 = t;
        }
    }
    if (t0 > t1) return 0;
    /* Cut from the outside end, as for triangles. */
    if (t0 > 0.0f) lerp_vert(a, b, t0, &out[0]); else out[0] = *a;
    if (t1 < 1.0f) lerp_vert(b, a, 1.0f - t1, &out[1]); else out[1] = *b;
    return 1;
}
