/*
** draw.c: the draw calls. A draw call takes a snapshot of the state
** (state.c), then hands its triangles to the batch (batch.c), which runs
** the per-vertex stages and queues the set-up triangles into the bins;
** polygon mode GL_LINE and line segments are drawn at once, as lines.
*/
#include "batch.h"
#include "clip.h"
#include "context.h"
#include "line.h"
#include "setup.h"
#include "vertex_cache.h"
#include "../reference/reference.h"

#include <stdlib.h>

/* Window-space signed area (x2) of a triangle whose vertices all have w > 0;
** used to cull before drawing polygon edges as lines. */
static float window_area(const ff_framebuffer *fb, const ff_clipvert *v[3])
{
    float p[3][3];
    for (int i = 0; i < 3; i++) ff__window_position(fb->width, fb->height, v[i], p[i]);
    return (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
}

/* glPolygonMode(GL_LINE): the triangle's own edges, after culling by its
** facing (edges made by clipping are not drawn). Lines are drawn at once. */
static void draw_triangle_edges(const ff_context *ctx, const ff_clipvert *v[3])
{
    if (ctx->cull_face) {
        if (!(v[0]->clip[3] > 0 && v[1]->clip[3] > 0 && v[2]->clip[3] > 0)) {
            /* Facing of a triangle crossing w = 0: from its clipped part. */
            ff_clipvert poly[FF_CLIP_MAX_VERTS];
            const int n = ff__clip_triangle(v, poly);
            if (n < 3) return;      /* (w <= 0 somewhere: never FF_CLIP_INSIDE) */
            const ff_clipvert *pv[3] = { &poly[0], &poly[1], &poly[2] };
            if (window_area(&ctx->fb, pv) <= 0) return;
        } else if (window_area(&ctx->fb, v) <= 0) {
            return;
        }
    }
    for (int k = 0; k < 3; k++) {
        ff_clipvert seg[2];
        if (ff__clip_line(v[k], v[(k + 1) % 3], seg)) ff__line_draw(&ctx->fb, ctx->depth_test, &seg[0], &seg[1]);
    }
}

/* Polygon mode GL_LINE: each triangle's edges, at once. */
static void draw_edges(ff_context *ctx, const ff_vertex_state *vs, size_t triangles,
                       const float *pos, const float *nrm, const float *uv)
{
    ff__batch_flush(&ctx->batch);
    ff__bins_settle(&ctx->bins);     /* lines are drawn at once: keep the order */
    ff_vertex_cache *cache = ff__vertex_caches_take(&ctx->batch.caches);
    const ff_vertex_input in = { pos, nrm, uv, NULL, 0 };
    ff__vertex_cache_begin(cache, &in);
    for (size_t t = 0; t < triangles; t++) {
        ff_clipvert cv[3];
        ff__vertex_cache_triangle(cache, vs, &in, t, cv);
        const ff_clipvert *v[3] = { &cv[0], &cv[1], &cv[2] };
        draw_triangle_edges(ctx, v);
    }
    ff__vertex_caches_give(&ctx->batch.caches, cache);
}

void ff_draw_triangles(ff_context *ctx, size_t count, const float *pos, const float *nrm,
                       const float *uv)
{
    ff_vertex_state vs;
    ff__state_snapshot(ctx, &vs);
    const size_t triangles = count / 3;
    if (ctx->polygon_mode == FF_LINE) {
        draw_edges(ctx, &vs, triangles, pos, nrm, uv);
        return;
    }
    if (ctx->reference) {
        /* Straight into the buffers, after what waits, with the lazy
        ** clear made real first. */
        ff__batch_flush(&ctx->batch);
        ff__bins_settle(&ctx->bins);
        ctx->explainer.draw_call++;
        ctx->views.draw_call = ctx->explainer.draw_call;
        const ff__reference_options opt = { ctx->probe.fn ? &ctx->probe : NULL,
                                            ctx->views.view != FF_VIEW_NONE &&
                                                    ctx->views.view != FF_VIEW_TILES ? &ctx->views : NULL,
                                            ctx->mistake };
        ff__reference_triangles(&ctx->fb, &vs, 3 * triangles, pos, nrm, uv, &opt);
        return;
    }
    /* A small draw call is drawn from its distinct vertices when it has few
    ** (draw_index.c); with threads, the entry is held until the batch runs. */
    const ff_indexed_draw *indexed =
        triangles < FF_BATCH_SMALL_DRAW
            ? ff__draw_index_find(&ctx->draw_index, 3 * triangles, pos, nrm, uv, ctx->workers != NULL)
            : NULL;
    ff__batch_draw(&ctx->batch, &vs, triangles, indexed, pos, nrm, uv);
}

void ff_draw_lines(ff_context *ctx, size_t count, const float *pos, int loop)
{
    ff__batch_flush(&ctx->batch);
    ff__bins_settle(&ctx->bins);     /* lines are drawn at once: keep the order */
    ff_vertex_state vs;
    ff__state_snapshot(ctx, &vs);
    size_t segments = loop ? (count >= 2 ? count : 0) : count / 2;
    for (size_t i = 0; i < segments; i++) {
        size_t a = loop ? i : 2 * i, b = loop ? (i + 1) % count : 2 * i + 1;
        ff_clipvert va, vb, seg[2];
        ff__vertex_run(&vs, pos + 3 * a, NULL, NULL, &va);
        ff__vertex_run(&vs, pos + 3 * b, NULL, NULL, &vb);
        if (ff__clip_line(&va, &vb, seg)) ff__line_draw(&ctx->fb, ctx->depth_test, &seg[0], &seg[1]);
    }
}
