/*
** context.c: making and destroying a render context, and its threads.
** The GL state is state.c's; the draw calls draw.c's; the read-back
** readback.c's (the flow is in stages.h).
*/
#include "context.h"
#include "workers.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int ff_context_create(ff_context **out, int width, int height, ff_error *err)
{
    *out = NULL;
    if (width < 1 || height < 1 || width > FF_MAX_SIZE || height > FF_MAX_SIZE ||
        (long long)width * height > FF_MAX_PIXELS)
        return ff_fail(err, "framebuffer size %dx%d is outside the limits (1 to %d a side, %d "
                       "pixels in all)", width, height, FF_MAX_SIZE, FF_MAX_PIXELS);
    ff_context *ctx = calloc(1, sizeof *ctx);
    if (!ctx) return ff_fail(err, "out of memory for a %dx%d framebuffer", width, height);
    const size_t n = (size_t)width * (size_t)height;
    ctx->fb = (ff_framebuffer){ width, height, malloc(n * sizeof *ctx->fb.color),
                                malloc(n * sizeof *ctx->fb.depth) };
#if FF_WIDE
    /* Two quads at a time where the processor has AVX2 (the same bytes
    ** either way); FF_SIMD=sse2 asks for one at a time, for testing. */
    const char *simd = getenv("FF_SIMD");
    ctx->wide = __builtin_cpu_supports("avx2") && !(simd && !strcmp(simd, "sse2"));
#endif
    if (!ctx->fb.color || !ctx->fb.depth || ff__bins_init(&ctx->bins, ctx->fb, ctx->wide) != 0 ||
        ff__batch_init(&ctx->batch, &ctx->bins, &ctx->draw_index) != 0) {
        ff_context_destroy(ctx);
        return ff_fail(err, "out of memory for a %dx%d framebuffer", width, height);
    }
    ctx->threads = 0;
    ff__state_defaults(ctx);
    ff_clear(ctx);
    *out = ctx;
    return 0;
}

void ff_context_destroy(ff_context *ctx)
{
    if (!ctx) return;
    ff__workers_destroy(ctx->workers);   /* after the flush being drawn, if any */
    ctx->bins.workers = NULL;
    ff__batch_free(&ctx->batch);
    ff__draw_index_free(&ctx->draw_index);
    ff__bins_free(&ctx->bins);
    for (unsigned i = 0; i < ctx->texture_count; i++) {
        ff__texture_release(ctx->textures[i]);
        free(ctx->textures[i]);
    }
    free(ctx->textures);
    free(ctx->views.value);
    free(ctx->fb.color);
    free(ctx->fb.depth);
    free(ctx);
}

int ff_context_width(const ff_context *ctx) { return ctx->fb.width; }
int ff_context_height(const ff_context *ctx) { return ctx->fb.height; }

void ff_set_threads(ff_context *ctx, int threads)
{
    if (threads < 0) threads = 0;
    if (threads == ctx->threads) return;
    /* What waits is drawn first; without memory for the threads' vertex
    ** caches, the threads stay as they are. */
    if (ff__batch_use_threads(&ctx->batch, threads) != 0) return;
    ff__bins_use_workers(&ctx->bins, NULL);
    ff__workers_destroy(ctx->workers);
    ctx->workers = ff__workers_create(threads, 0);
    ctx->threads = ctx->workers ? threads : 0;
    ff__bins_use_workers(&ctx->bins, ctx->workers);
}

void ff_set_reference(ff_context *ctx, int on) { ctx->reference = on != 0; }

void ff_explain_pixel(ff_context *ctx, int x, int y, FILE *out)
{
    ctx->explainer.out = out;
    ctx->probe = (ff__probe){ x, y, out ? ff__explain_fragment : NULL, &ctx->explainer };
    if (out) ctx->reference = 1;
}

void ff_label(ff_context *ctx, const char *what)
{
    snprintf(ctx->explainer.label, sizeof ctx->explainer.label, "%s", what ? what : "");
}

int ff_set_view(ff_context *ctx, ff_view view, ff_error *err)
{
    const size_t n = (size_t)ctx->fb.width * (size_t)ctx->fb.height;
    if (view != FF_VIEW_NONE && !ctx->views.value) {
        if (!(ctx->views.value = calloc(n, sizeof *ctx->views.value)))
            return ff_fail(err, "out of memory for the %s view", ff_view_name(view));
    }
    /* The tiles view is the fast pipeline's: its bins keep who drew each tile. */
    if (ff__bins_record(&ctx->bins, view == FF_VIEW_TILES) != 0)
        return ff_fail(err, "out of memory for the tiles view");
    ctx->views.view = view;
    ctx->views.width = ctx->fb.width;
    ctx->views.height = ctx->fb.height;
    ctx->views.caller = pthread_self();
    if (view != FF_VIEW_NONE) ctx->reference = view != FF_VIEW_TILES;
    return 0;
}

void ff_view_legend(const ff_context *ctx, char *buf, size_t size)
{
    const ff__views *v = &ctx->views;
    switch (v->view) {
    case FF_VIEW_DEPTH:
        if (v->hi > 0) snprintf(buf, size, "depth: eye distance, white %.4g (nearest) to dark grey %.4g (farthest), linear; black: nothing drawn", (double)v->lo, (double)v->hi);
        else snprintf(buf, size, "depth: nothing drawn");
        break;
    case FF_VIEW_NORMALS: snprintf(buf, size, "normals: the eye-space normal n as RGB (n + 1) / 2: +x red, +y green, towards the eye blue"); break;
    case FF_VIEW_UV: snprintf(buf, size, "uv: the fractions of s (red) and t (green) at each pixel"); break;
    case FF_VIEW_MIP: snprintf(buf, size, "mip: level 0 red, 1 orange, 2 yellow, 3 green, 4 cyan, 5 blue, 6 violet, 7+ white, blended as sampled; grey: untextured"); break;
    case FF_VIEW_OVERDRAW: snprintf(buf, size, "overdraw: fragments a pixel (depth test passed or not): 0 black, 1 blue, 2 green, 3 yellow, 4 orange, 5 red, 6+ white; at most %.0f here", (double)v->hi); break;
    case FF_VIEW_TRIANGLES: snprintf(buf, size, "triangles: each triangle of each draw call a colour of its own"); break;
    case FF_VIEW_TILES:
        snprintf(buf, size, "tiles: each %dx%d tile in the colour of the thread that drew it (this one red, then green, blue, yellow, violet, cyan), brighter with more triangles; black: none; %.0f thread(s) drew", FF_TILE, FF_TILE, (double)v->hi);
        break;
    case FF_VIEW_AMBIENT: case FF_VIEW_DIFFUSE: case FF_VIEW_SPECULAR: case FF_VIEW_EMISSION:
        snprintf(buf, size, "%s: that term of the lighting equation alone, per vertex, untextured (unlit models keep their colour)", ff_view_name(v->view));
        break;
    default: snprintf(buf, size, "the colour"); break;
    }
}

static const char *const mistake_names[] = {
    "none", "affine-texturing", "normals-no-inverse-transpose", "normals-not-renormalised",
    "wrong-winding", "no-depth-test", "texture-not-flipped", "no-mipmaps",
};

const char *ff_mistake_name(ff_mistake mistake)
{
    return (unsigned)mistake < sizeof mistake_names / sizeof mistake_names[0] ? mistake_names[mistake]
                                                                               : "none";
}

ff_mistake ff_mistake_of(const char *name)
{
    for (unsigned k = 0; k < sizeof mistake_names / sizeof mistake_names[0]; k++)
        if (!strcmp(name, mistake_names[k])) return (ff_mistake)k;
    return FF_MISTAKE_NONE;
}

void ff_set_mistake(ff_context *ctx, ff_mistake mistake)
{
    ctx->mistake = mistake;
    if (mistake != FF_MISTAKE_NONE) ctx->reference = 1;
}
