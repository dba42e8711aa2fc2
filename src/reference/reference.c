/*
** reference.c: the fixed-function pipeline for filled triangles, written
** to be read from top to bottom: one triangle at a time, one pixel at a
** time, one thread, plain scalar C; no caches, bins, tiles, batches or
** vector registers. Each stage is a function named for it, in the order a
** triangle meets them:
**
**   transform, light   object space -> clip space, lit colour   (vertex.c, shared)
**   clip               against the six planes                   (clip.c, shared)
**   divide_and_snap    clip -> window position, snapped to 1/256 pixel
**   set_up             facing, edges, attribute planes
**   rasterise          every pixel centre the edges cover
**   interpolate        a plane's value at a pixel
**   texture            level of detail per 2x2 quad, 8-bit bilinear filtering
**   depth_test         GL_LESS against the 24-bit buffer
**   write              8-bit colour into the buffer
**
** The vertex stage and clipping are shared with the fast path, which does
** them one plain function a vertex and a triangle already; everything from
** the window position on is written out here again, simply. It gives the
** same bytes as the fast path (the golden frames and every conformance case
** are compared by make test), so the fast path's speed-ups, listed in
** doc/pipeline.md's last section, are each checked against it. The
** mathematics of every stage is doc/pipeline.md's, cited by section.
*/
#include "reference.h"

#include <math.h>
#include <string.h>

#include "../pipeline/clip.h"
#include "../pipeline/texture.h"
#include "views.h"

/* ---- divide and snap (doc/pipeline.md §4) ---------------------------------------- */

/* A vertex in window space: its position in framebuffer pixels (y down from
** the top row, as the buffer holds them), depth, q = 1/w; its position
** snapped to 1/256 pixel in GL's orientation (y up); and what is
** interpolated. */
typedef struct window_vertex {
    float x, y, z, q;
    int64_t X, Y;
    int ok;                     /* 0: not a finite position (dropped) */
    float color[4], s, t;
} window_vertex;

static window_vertex divide_and_snap(const ff_clipvert *v, int width, int height)
{
    window_vertex w;
    w.q = 1.0f / v->clip[3];
    const float hw = (float)width * 0.5f, hh = (float)height * 0.5f;
    w.x = hw * (v->clip[0] * w.q) + hw;
    w.y = -hh * (v->clip[1] * w.q) + hh;        /* framebuffer rows: y down */
    w.z = 0.5f * (v->clip[2] * w.q) + 0.5f;
    /* Pixel centres at integers, 8 fraction bits, ties to even. */
    const float sx = (w.x - 0.5f) * 256.0f, sy = (w.y - 0.5f) * 256.0f;
    w.ok = fabsf(sx) < 1e9f && fabsf(sy) < 1e9f;
    w.X = w.ok ? (int64_t)rintf(sx) : 0;
    w.Y = w.ok ? (int64_t)(height - 1) * 256 - (int64_t)rintf(sy) : 0;   /* GL rows: y up */
    memcpy(w.color, v->color, sizeof w.color);
    w.s = v->tex[0];
    w.t = v->tex[1];
    return w;
}

/* ---- set-up (doc/pipeline.md §4, §5) ---------------------------------------------- */

/* value(fx, fy) = v0 + dx fx + dy fy at the centre of pixel (fx, fy). */
typedef struct plane {
    float v0, dx, dy;
} plane;

typedef struct triangle {
    const window_vertex *v[3];  /* counter-clockwise */
    int x0, y0, x1, y1;         /* the pixels to test, framebuffer rows */
    plane q, z, color[3], s, t; /* colour and s t multiplied by q */
} triangle;

/* The plane through a0, a1, a2 at the three vertices' float positions, as
** llvmpipe builds it, with the vertices' differences and 1/area given. */
static plane plane_of(float a0, float a1, float a2, const float d[6], float inv_area)
{
    const float dx01 = d[0], dy01 = d[1], dx20 = d[2], dy20 = d[3], x0c = d[4], y0c = d[5];
    const float da01 = a0 - a1, da20 = a2 - a0;
    plane p;
    p.dx = (da01 * dy20 - dy01 * da20) * inv_area;
    p.dy = (da20 * dx01 - dx20 * da01) * inv_area;
    p.v0 = a0 - (p.dx * x0c + p.dy * y0c);
    return p;
}

/* Facing, the box of pixels to test, and the planes; 0 when nothing is
** drawn (no area, a culled back face, no pixel in the box). */
static int set_up(triangle *tri, const window_vertex *a, const window_vertex *b,
                  const window_vertex *c, const ff_raster_state *rs, ff_mistake mistake)
{
    if (!(a->ok && b->ok && c->ok)) return 0;
    const int64_t area2 = (b->X - a->X) * (c->Y - a->Y) - (c->X - a->X) * (b->Y - a->Y);
    if (area2 == 0) return 0;
    /* Counter-clockwise (area2 > 0) is the front; GL_BACK culls the others
    ** (the wrong-winding mistake culls the fronts instead). */
    const int back = area2 < 0;
    if (rs->cull_face && (mistake == FF_MISTAKE_WRONG_WINDING ? !back : back)) return 0;
    if (back) {
        const window_vertex *swap = b;          /* drawn wound the other way */
        b = c;
        c = swap;
    }
    tri->v[0] = a, tri->v[1] = b, tri->v[2] = c;
    /* Pixel (i, j) is the point (256 i, 256 j): the box of the pixels
    ** whose points lie within the snapped corners, in GL rows. */
    int64_t minX = a->X, maxX = a->X, minY = a->Y, maxY = a->Y;
    for (int k = 1; k < 3; k++) {
        const window_vertex *v = tri->v[k];
        minX = v->X < minX ? v->X : minX, maxX = v->X > maxX ? v->X : maxX;
        minY = v->Y < minY ? v->Y : minY, maxY = v->Y > maxY ? v->Y : maxY;
    }
    const int64_t i0 = -((-minX) >> 8), i1 = (maxX >> 8) + 1;     /* ceil, floor + 1 */
    const int64_t j0 = -((-minY) >> 8), j1 = (maxY >> 8) + 1;
    tri->x0 = i0 > 0 ? (int)i0 : 0;
    tri->x1 = i1 < rs->width ? (int)i1 : rs->width;
    tri->y0 = rs->height - (j1 < rs->height ? (int)j1 : rs->height);
    tri->y1 = rs->height - (j0 > 0 ? (int)j0 : 0);
    if (tri->x0 >= tri->x1 || tri->y0 >= tri->y1) return 0;
    /* The planes, over the float positions. */
    const float d[6] = { a->x - b->x, a->y - b->y, c->x - a->x, c->y - a->y, a->x - 0.5f,
                         a->y - 0.5f };
    const float area = d[0] * d[3] - d[2] * d[1];
    if (area == 0.0f) return 0;                 /* collinear in float */
    const float inv = 1.0f / area;
    if (mistake == FF_MISTAKE_AFFINE) {
        /* Every attribute linear in the window: planes of the values
        ** themselves, and q = 1 everywhere. */
        tri->q = (plane){ 1, 0, 0 };
        tri->z = plane_of(a->z, b->z, c->z, d, inv);
        for (int ch = 0; ch < 3; ch++) tri->color[ch] = plane_of(a->color[ch], b->color[ch], c->color[ch], d, inv);
        tri->s = plane_of(a->s, b->s, c->s, d, inv);
        tri->t = plane_of(a->t, b->t, c->t, d, inv);
        return 1;
    }
    tri->q = plane_of(a->q, b->q, c->q, d, inv);
    tri->z = plane_of(a->z, b->z, c->z, d, inv);
    for (int ch = 0; ch < 3; ch++)
        tri->color[ch] = plane_of(a->color[ch] * a->q, b->color[ch] * b->q, c->color[ch] * c->q,
                                  d, inv);
    tri->s = plane_of(a->s * a->q, b->s * b->q, c->s * c->q, d, inv);
    tri->t = plane_of(a->t * a->q, b->t * b->q, c->t * c->q, d, inv);
    return 1;
}

/* ---- rasterise (doc/pipeline.md §4) ------------------------------------------------- */

/* Is the centre of pixel (fx, fy) (framebuffer rows) inside? Edge k runs
** from v[k] to v[k+1]; E > 0 is inside, and E = 0 counts on a left edge
** (dY < 0) or a bottom edge (dY = 0, dX > 0). Exact in 64-bit integers. */
static int covers(const triangle *tri, int fx, int fy, int height)
{
    const int64_t px = 256 * (int64_t)fx, py = 256 * (int64_t)(height - 1 - fy);
    for (int k = 0; k < 3; k++) {
        const window_vertex *p = tri->v[k], *n = tri->v[(k + 1) % 3];
        const int64_t dX = n->X - p->X, dY = n->Y - p->Y;
        const int64_t e = dX * (py - p->Y) - dY * (px - p->X);
        const int on_edge_counts = dY < 0 || (dY == 0 && dX > 0);
        if (e < 0 || (e == 0 && !on_edge_counts)) return 0;
    }
    return 1;
}

/* ---- interpolate (doc/pipeline.md §5) ------------------------------------------------- */

/* A plane at pixel (fx, fy), by the one expression the fast path uses too:
** the value at the top-left pixel of the pixel's 2x2 quad, plus the pixel's
** offset within the quad. */
static float interpolate(const plane *p, int fx, int fy)
{
    const int qx = fx & ~1, qy = fy & ~1;
    const float base = p->v0 + p->dx * (float)qx + p->dy * (float)qy;
    return base + (p->dx * (float)(fx - qx) + p->dy * (float)(fy - qy));
}

/* A perspective-correct attribute: plane(a q) / plane(q), with q the
** value of plane(q) at the pixel (found once for all its attributes). */
static float perspective(const plane *aq, float q, int fx, int fy)
{
    return interpolate(aq, fx, fy) / q;
}

/* ---- texture (doc/pipeline.md §6) ----------------------------------------------------- */

static int wrap(int i, int size, ff_wrap mode)
{
    if (i >= 0 && i < size) return i;
    if (mode == FF_CLAMP_TO_EDGE) return i < 0 ? 0 : size - 1;
    i %= size;
    return i < 0 ? i + size : i;
}

/* One channel of a linear step in 8 bits: a + (b - a) w / 256, rounded. */
static unsigned lerp8(unsigned a, unsigned b, unsigned w)
{
    return (a * (256 - w) + b * w + 128) >> 8;
}

static uint32_t lerp_texel(uint32_t a, uint32_t b, unsigned w)
{
    uint32_t out = 0;
    for (int ch = 0; ch < 4; ch++)
        out |= lerp8(a >> (8 * ch) & 255, b >> (8 * ch) & 255, w) << (8 * ch);
    return out;
}

static uint32_t texel_at(const ff_mip_level *l, int i, int j)
{
    const uint8_t *t = l->texels + 4 * ((size_t)j * (size_t)l->width + (size_t)i);
    return (uint32_t)t[0] | (uint32_t)t[1] << 8 | (uint32_t)t[2] << 16 | (uint32_t)t[3] << 24;
}

/* Level `level` at (s, t), already wrapped into [0, 1]: the texel that
** holds the point, or the four around it blended with 8-bit weights. (A
** trace records, as fetch k, the texel and weights used.) */
static uint32_t sample_level(const ff_sampler *smp, int level, int linear, float s, float t,
                             ff__fragment_trace *trace, int k)
{
    const ff_mip_level *l = &smp->image->level[level];
    const float u = s * (float)l->width, v = t * (float)l->height;
    if (!linear) {
        const float fu = floorf(u), fv = floorf(v);
        const int i = (int)(fu < 1e9f ? fu : 1e9f), j = (int)(fv < 1e9f ? fv : 1e9f);
        const int iw = wrap(i, l->width, smp->wrap_s), jw = wrap(j, l->height, smp->wrap_t);
        if (trace) trace->texel_i[k] = iw, trace->texel_j[k] = jw, trace->weight_u[k] = trace->weight_v[k] = 0;
        return texel_at(l, iw, jw);
    }
    /* Fixed point: 8 fraction bits, less the half texel. */
    const float su = u * 256.0f, sv = v * 256.0f;
    const int u8 = (int)rintf(su < 1e9f ? su : 1e9f) - 128;
    const int v8 = (int)rintf(sv < 1e9f ? sv : 1e9f) - 128;
    const int i0 = u8 >> 8, j0 = v8 >> 8;
    const unsigned wu = (unsigned)u8 & 255, wv = (unsigned)v8 & 255;
    const int ia = wrap(i0, l->width, smp->wrap_s), ib = wrap(i0 + 1, l->width, smp->wrap_s);
    const int ja = wrap(j0, l->height, smp->wrap_t), jb = wrap(j0 + 1, l->height, smp->wrap_t);
    if (trace) trace->texel_i[k] = ia, trace->texel_j[k] = ja, trace->weight_u[k] = wu, trace->weight_v[k] = wv;
    const uint32_t lower = lerp_texel(texel_at(l, ia, ja), texel_at(l, ib, ja), wu);
    const uint32_t upper = lerp_texel(texel_at(l, ia, jb), texel_at(l, ib, jb), wu);
    return lerp_texel(lower, upper, wv);
}

/* fastlog2(m 2^e) = e + m - 1 (llvmpipe's), for x > 0. */
static float fast_log2(float x)
{
    if (!(x > 0.0f)) return -1000.0f;
    if (x > 3.0e38f) return 128.0f;
    int e;
    const float m = frexpf(x, &e);              /* x = m 2^e, 1/2 <= m < 1 */
    return (float)(e - 1) + (2.0f * m - 1.0f);
}

/* The texel for pixel (fx, fy): the level of detail from the texture
** coordinates at the four pixels of its quad, then the filter. */
static uint32_t texture(const triangle *tri, const ff_sampler *smp, int fx, int fy,
                        ff__fragment_trace *trace, ff_mistake mistake)
{
    const int qx = fx & ~1, qy = fy & ~1;
    float s[4], t[4];                           /* top-left, top-right, bottom-left, bottom-right */
    for (int k = 0; k < 4; k++) {
        const int px = qx + (k & 1), py = qy + (k >> 1);
        const float q = interpolate(&tri->q, px, py);
        s[k] = perspective(&tri->s, q, px, py);
        t[k] = perspective(&tri->t, q, px, py);
    }
    const ff_texture *tex = smp->image;
    const float w0 = (float)tex->level[0].width, h0 = (float)tex->level[0].height;
    const float ux = (s[1] - s[0]) * w0, vx = (t[1] - t[0]) * h0;
    const float uy = (s[2] - s[0]) * w0, vy = (t[2] - t[0]) * h0;
    const float rx = ux * ux + vx * vx, ry = uy * uy + vy * vy;
    const float rho2 = rx > ry ? rx : ry;
    /* Which levels, and how. */
    int level_a = 0, level_b = -1, blend = 0, linear = smp->mag_filter == FF_LINEAR;
    if (rho2 > 1.0f) {                          /* minified: lambda > 0 */
        const float lambda = 0.5f * fast_log2(rho2);
        const int last = tex->level_count - 1;
        const ff_filter f = smp->min_filter;
        linear = f == FF_LINEAR || f == FF_LINEAR_MIPMAP_NEAREST || f == FF_LINEAR_MIPMAP_LINEAR;
        if (f == FF_NEAREST_MIPMAP_NEAREST || f == FF_LINEAR_MIPMAP_NEAREST) {
            const int d = (int)ceilf(lambda + 0.5f) - 1;
            level_a = d > last ? last : d;
        } else if (f == FF_NEAREST_MIPMAP_LINEAR || f == FF_LINEAR_MIPMAP_LINEAR) {
            if (lambda >= (float)last) {
                level_a = last;
            } else {
                level_a = (int)floorf(lambda);
                level_b = level_a + 1;
                blend = (int)((lambda - floorf(lambda)) * 256.0f);
            }
        }
    }
    if (mistake == FF_MISTAKE_NO_MIPMAPS) level_a = 0, level_b = -1;   /* level 0 always */
    /* This pixel's coordinates, wrapped once for both levels. */
    float ps = s[(fx - qx) + 2 * (fy - qy)], pt = t[(fx - qx) + 2 * (fy - qy)];
    if (smp->wrap_s == FF_REPEAT) ps -= floorf(ps);
    else ps = ps > 0.0f ? (ps < 1.0f ? ps : 1.0f) : 0.0f;
    if (smp->wrap_t == FF_REPEAT) pt -= floorf(pt);
    else pt = pt > 0.0f ? (pt < 1.0f ? pt : 1.0f) : 0.0f;
    if (trace) {
        memcpy(trace->s, s, sizeof s);
        memcpy(trace->t, t, sizeof t);
        trace->rho2 = rho2;
        trace->lambda = rho2 > 1.0f ? 0.5f * fast_log2(rho2) : 0.0f;
        trace->level_a = level_a, trace->level_b = level_b, trace->blend = blend;
        trace->linear = linear;
    }
    const uint32_t a = sample_level(smp, level_a, linear, ps, pt, trace, 0);
    if (level_b < 0 || blend == 0) return a;
    return lerp_texel(a, sample_level(smp, level_b, linear, ps, pt, trace, 1), (unsigned)blend);
}

/* ---- depth test and write (doc/pipeline.md §5, §7) ----------------------------------- */

/* GL_LESS against the stored 24-bit depth; the passing value is stored. */
static int depth_test(const ff_framebuffer *fb, size_t pixel, float z, ff__fragment_trace *trace)
{
    z = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
    const uint32_t Z = (uint32_t)rintf(z * FF_DEPTH_SCALE);
    if (trace) trace->z_value = Z, trace->z_stored = fb->depth[pixel];
    if (!(Z < fb->depth[pixel])) return 0;
    fb->depth[pixel] = Z;
    return 1;
}

static void write(const ff_framebuffer *fb, size_t pixel, const float rgb[3])
{
    fb->color[pixel] = ff_unorm8(rgb[0]) | ff_unorm8(rgb[1]) << 8 | ff_unorm8(rgb[2]) << 16 |
                       0xFFu << 24;             /* alpha: not kept (nothing reads it) */
}

/* ---- one triangle, pixel by pixel ------------------------------------------------------ */

/* The pixel's screen-space barycentric weights, for a history only (the
** pipeline itself works with planes). */
static void weights_at(const triangle *tri, int fx, int fy, float w[3])
{
    const float px = (float)fx + 0.5f, py = (float)fy + 0.5f;
    float area[3];
    for (int k = 0; k < 3; k++) {
        const window_vertex *a = tri->v[(k + 1) % 3], *b = tri->v[(k + 2) % 3];
        area[k] = (b->x - a->x) * (py - a->y) - (b->y - a->y) * (px - a->x);
    }
    const float sum = area[0] + area[1] + area[2];
    for (int k = 0; k < 3; k++) w[k] = sum != 0.0f ? area[k] / sum : 0.0f;
}

/* GL_MODULATE (the colour times the texel) or GL_REPLACE (the texel). */
static void apply_texel(float rgb[3], uint32_t texel, ff_tex_env env)
{
    for (int ch = 0; ch < 3; ch++) {
        const float tc = (float)(texel >> (8 * ch) & 255) / 255.0f;
        rgb[ch] = env == FF_REPLACE ? tc : rgb[ch] * tc;
    }
}

/* A view of a stage (views.c) in place of the fragment's colour. */
static void apply_view(ff__views *views, const triangle *tri, int fx, int fy, int passed,
                       const ff__fragment_trace *look, size_t number, float rgb[3])
{
    const int lane = (fx & 1) + 2 * (fy & 1), textured = look->level_a >= 0;
    const float q = interpolate(&tri->q, fx, fy);
    const ff__view_fragment f = {
        fx, fy, passed, 1.0f / q,
        textured ? look->s[lane] : perspective(&tri->s, q, fx, fy),
        textured ? look->t[lane] : perspective(&tri->t, q, fx, fy),
        look->level_a, look->level_b, look->blend, number };
    ff__views_fragment(views, &f, rgb);
}

/* The rest of a pixel's history, after the texture's part (explain.c). */
static void report(const ff__probe *probe, ff__fragment_trace *tr, const triangle *tri,
                   const window_vertex w[3], const ff_clipvert *v[3], int fx, int fy,
                   const ff_raster_state *rs, int passed, const float rgb[3], uint32_t written)
{
    for (int k = 0; k < 3; k++) {
        tr->drawn[k] = *v[k];
        tr->window[k][0] = w[k].x, tr->window[k][1] = w[k].y, tr->window[k][2] = w[k].z;
        tr->snapped[k][0] = w[k].X, tr->snapped[k][1] = w[k].Y;
    }
    weights_at(tri, fx, fy, tr->weights);
    tr->z = interpolate(&tri->z, fx, fy);
    tr->depth_tested = rs->depth_test;
    tr->passed = passed;
    tr->q = interpolate(&tri->q, fx, fy);
    memcpy(tr->rgb, rgb, sizeof tr->rgb);
    tr->textured = rs->sampler.image != NULL;
    tr->written = written;
    probe->fn(probe->user, tr);
}

static void draw_triangle(const ff_framebuffer *fb, const ff_raster_state *rs,
                          const ff_clipvert *a, const ff_clipvert *b, const ff_clipvert *c,
                          const ff__reference_options *opt, ff__fragment_trace *trace,
                          size_t number)
{
    const window_vertex w[3] = { divide_and_snap(a, fb->width, fb->height),
                                 divide_and_snap(b, fb->width, fb->height),
                                 divide_and_snap(c, fb->width, fb->height) };
    triangle tri;
    if (!set_up(&tri, &w[0], &w[1], &w[2], rs, opt->mistake)) return;
    for (int fy = tri.y0; fy < tri.y1; fy++)
        for (int fx = tri.x0; fx < tri.x1; fx++) {
            if (!covers(&tri, fx, fy, fb->height)) continue;
            /* A pixel whose history is asked for is traced. */
            const ff__probe *probe = opt->probe;
            ff__fragment_trace *tr = probe && fx == probe->x && fy == probe->y ? trace : NULL;
            const size_t pixel = (size_t)fy * (size_t)fb->width + (size_t)fx;
            const int passed =
                !rs->depth_test || depth_test(fb, pixel, interpolate(&tri.z, fx, fy), tr);
            float rgb[3];
            const float q = interpolate(&tri.q, fx, fy);
            for (int ch = 0; ch < 3; ch++) rgb[ch] = perspective(&tri.color[ch], q, fx, fy);
            float lit[3];                       /* before texturing, for a history */
            memcpy(lit, rgb, sizeof lit);
            ff__fragment_trace scratch;         /* the texture's numbers, when not traced */
            ff__fragment_trace *look = tr ? tr : &scratch;
            look->level_a = look->level_b = -1, look->blend = 0;
            if (passed && rs->sampler.image) {
                look->texel = texture(&tri, &rs->sampler, fx, fy, look, opt->mistake);
                if (!opt->views) apply_texel(rgb, look->texel, rs->tex_env);
            }
            if (opt->views) apply_view(opt->views, &tri, fx, fy, passed, look, number, rgb);
            if (passed) write(fb, pixel, rgb);
            if (tr) {
                const ff_clipvert *v[3] = { a, b, c };
                report(probe, tr, &tri, w, v, fx, fy, rs, passed, lit, passed ? fb->color[pixel] : 0);
            }
        }
}

ff_vertex_state ff__mistake_vertex_state(ff_mistake mistake, const ff_vertex_state *vs)
{
    ff_vertex_state out = *vs;
    switch (mistake) {
    case FF_MISTAKE_NORMALS_NO_INVERSE_TRANSPOSE:     /* the modelview's own 3x3 */
        for (int c = 0; c < 3; c++)
            for (int r = 0; r < 3; r++) out.normal_matrix[3 * c + r] = vs->modelview.m[4 * c + r];
        break;
    case FF_MISTAKE_NORMALS_NOT_RENORMALISED: out.normalize = 0; break;
    case FF_MISTAKE_NO_DEPTH_TEST: out.raster.depth_test = 0; break;
    default: break;
    }
    return out;
}

void ff__reference_triangles(const ff_framebuffer *fb, const ff_vertex_state *state, size_t count,
                             const float *pos, const float *nrm, const float *uv,
                             const ff__reference_options *opt)
{
    const ff__probe *probe = opt->probe;
    ff__views *views = opt->views;
    ff__fragment_trace trace;
    /* A view of one lighting term draws with the others taken out; a
    ** mistake, with the state an engine making it would have. */
    const ff_vertex_state mistaken = ff__mistake_vertex_state(opt->mistake, state);
    const ff_vertex_state viewed = views ? ff__views_vertex_state(views, &mistaken) : mistaken;
    const ff_vertex_state *vs = &viewed;
    for (size_t t = 0; t + 3 <= count; t += 3) {
        /* transform and light (doc/pipeline.md §1, §2) */
        ff_clipvert v[3];
        for (int k = 0; k < 3; k++) {
            const size_t j = t + (size_t)k;
            ff__vertex_run(vs, pos + 3 * j, nrm ? nrm + 3 * j : NULL, uv ? uv + 2 * j : NULL, &v[k]);
            if (views) ff__views_vertex(views, vs, nrm ? nrm + 3 * j : NULL, &v[k]);
            if (opt->mistake == FF_MISTAKE_TEXTURE_NOT_FLIPPED) v[k].tex[1] = 1.0f - v[k].tex[1];
        }
        /* clip (doc/pipeline.md §3): the polygon left, as a fan */
        const ff_clipvert *in[3] = { &v[0], &v[1], &v[2] };
        ff_clipvert poly[FF_CLIP_MAX_VERTS];
        const int n = ff__clip_triangle(in, poly);
        if (probe) {                            /* what a history shows of the input */
            memset(&trace, 0, sizeof trace);
            trace.triangle = t / 3;
            for (int k = 0; k < 3; k++) {
                const float *p = pos + 3 * (t + (size_t)k);
                const float p4[4] = { p[0], p[1], p[2], 1.0f };
                memcpy(trace.object[k], p, sizeof trace.object[k]);
                ff_mat4_apply(&vs->modelview, p4, trace.eye[k]);
                trace.clip[k] = v[k];
            }
            trace.pieces = n == FF_CLIP_INSIDE ? 1 : n > 2 ? n - 2 : 0;
        }
        if (n == FF_CLIP_INSIDE) {
            trace.piece = 1;
            draw_triangle(fb, &vs->raster, &v[0], &v[1], &v[2], opt, &trace, t / 3);
            continue;
        }
        for (int k = 2; k < n; k++) {
            trace.piece = k - 1;
            draw_triangle(fb, &vs->raster, &poly[k - 1], &poly[k], &poly[0], opt, &trace, t / 3);
        }
    }
}
