/*
** context.c: the render context: state, matrix stacks, and the draw calls
** that run the pipeline's stages in order (see internal.h for the flow).
*/
#include "internal.h"

#include <stdlib.h>
#include <string.h>

static void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a; d[1] = b; d[2] = c; d[3] = e;
}

/* GL's initial state (FF §2 "Defaults"). */
static void default_state(ff_context *ctx)
{
    for (int i = 0; i < 2; i++) {
        ctx->stack[i].depth = 0;
        ff_mat4_identity(&ctx->stack[i].m[0]);
    }
    ctx->matrix_mode = FF_MODELVIEW;
    ctx->lighting = ctx->cull_face = ctx->depth_test = ctx->texture_2d = ctx->normalize = 0;
    for (int i = 0; i < FF_MAX_LIGHTS; i++) {
        ff_light_state *l = &ctx->light[i];
        memset(l, 0, sizeof *l);
        set4(l->ambient, 0, 0, 0, 1);
        if (i == 0) {
            set4(l->diffuse, 1, 1, 1, 1);
            set4(l->specular, 1, 1, 1, 1);
        } else {
            set4(l->diffuse, 0, 0, 0, 1);
            set4(l->specular, 0, 0, 0, 1);
        }
        set4(l->position, 0, 0, 1, 0);
        l->spot_direction[2] = -1;
        l->spot_cutoff = 180;
        l->attenuation[0] = 1;
    }
    set4(ctx->light_model_ambient, 0.2f, 0.2f, 0.2f, 1);
    ff_material_state *m = &ctx->material;
    set4(m->ambient, 0.2f, 0.2f, 0.2f, 1);
    set4(m->diffuse, 0.8f, 0.8f, 0.8f, 1);
    set4(m->specular, 0, 0, 0, 1);
    set4(m->emission, 0, 0, 0, 1);
    m->shininess = 0;
    set4(ctx->current_color, 1, 1, 1, 1);
    set4(ctx->clear_color, 0, 0, 0, 0);
    ctx->polygon_mode = FF_FILL;
    ctx->tex_env = FF_MODULATE;
    ctx->bound_texture = 0;
}

int ff_context_create(ff_context **out, int width, int height, ff_error *err)
{
    *out = NULL;
    if (width < 1 || height < 1 || width > FF_MAX_SIZE || height > FF_MAX_SIZE)
        return ff_fail(err, "framebuffer size %dx%d is outside 1x1 to %dx%d", width, height,
                       FF_MAX_SIZE, FF_MAX_SIZE);
    ff_context *ctx = calloc(1, sizeof *ctx);
    size_t n = (size_t)width * (size_t)height;
    if (ctx) {
        ctx->color = malloc(n * sizeof *ctx->color);
        ctx->depth = malloc(n * sizeof *ctx->depth);
    }
    if (!ctx || !ctx->color || !ctx->depth) {
        ff_context_destroy(ctx);
        return ff_fail(err, "out of memory for a %dx%d framebuffer", width, height);
    }
    ctx->width = width;
    ctx->height = height;
    ctx->threads = 1;
    default_state(ctx);
    ff_clear(ctx);
    *out = ctx;
    return 0;
}

void ff_context_destroy(ff_context *ctx)
{
    if (!ctx) return;
    for (unsigned i = 0; i < ctx->texture_count; i++) {
        ff_texture_release(ctx->textures[i]);
        free(ctx->textures[i]);
    }
    free(ctx->textures);
    free(ctx->color);
    free(ctx->depth);
    free(ctx);
}

int ff_context_width(const ff_context *ctx) { return ctx->width; }

void ff_set_threads(ff_context *ctx, int threads) { ctx->threads = threads < 1 ? 1 : threads; }
int ff_context_height(const ff_context *ctx) { return ctx->height; }

void ff_clear_color(ff_context *ctx, float r, float g, float b, float a)
{
    set4(ctx->clear_color, r, g, b, a);
}

void ff_clear(ff_context *ctx)
{
    const float *c = ctx->clear_color;
    uint32_t rgba = ff_unorm8(c[0]) | ff_unorm8(c[1]) << 8 | ff_unorm8(c[2]) << 16 |
                    ff_unorm8(c[3]) << 24;
    size_t n = (size_t)ctx->width * (size_t)ctx->height;
    for (size_t i = 0; i < n; i++) {
        ctx->color[i] = rgba;
        ctx->depth[i] = 0xFFFFFFu;      /* depth 1.0 in 24 bits */
    }
}

void ff_read_rgb(const ff_context *ctx, uint8_t *rgb)
{
    size_t n = (size_t)ctx->width * (size_t)ctx->height;
    for (size_t i = 0; i < n; i++) {
        uint32_t p = ctx->color[i];
        rgb[3 * i] = (uint8_t)p;
        rgb[3 * i + 1] = (uint8_t)(p >> 8);
        rgb[3 * i + 2] = (uint8_t)(p >> 16);
    }
}

/* ---- matrices -------------------------------------------------------------- */

static ff_mat4 *current(ff_context *ctx)
{
    ff_matrix_stack *s = &ctx->stack[ctx->matrix_mode];
    return &s->m[s->depth];
}

const ff_mat4 *ff_get_matrix(const ff_context *ctx, ff_matrix_mode mode)
{
    const ff_matrix_stack *s = &ctx->stack[mode == FF_PROJECTION];
    return &s->m[s->depth];
}

void ff_matrix_mode_set(ff_context *ctx, ff_matrix_mode mode)
{
    if (mode == FF_MODELVIEW || mode == FF_PROJECTION) ctx->matrix_mode = mode;
}

void ff_load_identity(ff_context *ctx) { ff_mat4_identity(current(ctx)); }

int ff_push_matrix(ff_context *ctx, ff_error *err)
{
    ff_matrix_stack *s = &ctx->stack[ctx->matrix_mode];
    if (s->depth + 1 >= FF_MATRIX_STACK_DEPTH)
        return ff_fail(err, "matrix stack overflow (depth %d)", FF_MATRIX_STACK_DEPTH);
    s->m[s->depth + 1] = s->m[s->depth];
    s->depth++;
    return 0;
}

int ff_pop_matrix(ff_context *ctx, ff_error *err)
{
    ff_matrix_stack *s = &ctx->stack[ctx->matrix_mode];
    if (s->depth == 0)
        return ff_fail(err, "matrix stack underflow");
    s->depth--;
    return 0;
}

void ff_mult_matrix(ff_context *ctx, const float m[16])
{
    ff_mat4 b;
    memcpy(b.m, m, sizeof b.m);
    ff_mat4_mul(current(ctx), current(ctx), &b);
}

void ff_translate(ff_context *ctx, float x, float y, float z)
{
    ff_mat4_translate(current(ctx), x, y, z);
}

void ff_rotate(ff_context *ctx, float degrees, float x, float y, float z)
{
    ff_mat4_rotate(current(ctx), degrees, x, y, z);
}

void ff_scale(ff_context *ctx, float x, float y, float z) { ff_mat4_scale(current(ctx), x, y, z); }

void ff_perspective(ff_context *ctx, double fovy, double aspect, double znear, double zfar)
{
    ff_mat4_perspective(current(ctx), fovy, aspect, znear, zfar);
}

void ff_look_at(ff_context *ctx, double ex, double ey, double ez, double cx, double cy,
                double cz, double ux, double uy, double uz)
{
    ff_mat4_look_at(current(ctx), ex, ey, ez, cx, cy, cz, ux, uy, uz);
}

/* ---- state ------------------------------------------------------------------ */

void ff_enable(ff_context *ctx, ff_cap cap, int on)
{
    on = on != 0;
    switch (cap) {
    case FF_LIGHTING: ctx->lighting = on; break;
    case FF_CULL_FACE: ctx->cull_face = on; break;
    case FF_DEPTH_TEST: ctx->depth_test = on; break;
    case FF_TEXTURE_2D: ctx->texture_2d = on; break;
    case FF_NORMALIZE: ctx->normalize = on; break;
    default:
        if (cap >= FF_LIGHT0 && cap < FF_LIGHT0 + FF_MAX_LIGHTS)
            ctx->light[cap - FF_LIGHT0].enabled = on;
    }
}

void ff_light(ff_context *ctx, int i, ff_param pname, const float *v)
{
    if (i < 0 || i >= FF_MAX_LIGHTS) return;
    ff_light_state *l = &ctx->light[i];
    const ff_mat4 *mv = ff_get_matrix(ctx, FF_MODELVIEW);
    switch (pname) {
    case FF_AMBIENT: memcpy(l->ambient, v, 4 * sizeof *v); break;
    case FF_DIFFUSE: memcpy(l->diffuse, v, 4 * sizeof *v); break;
    case FF_SPECULAR: memcpy(l->specular, v, 4 * sizeof *v); break;
    case FF_POSITION: ff_mat4_apply(mv, v, l->position); break;      /* FF §1 "Lights" */
    case FF_SPOT_DIRECTION: {
        /* The plain upper 3x3 of the modelview, not its inverse transpose. */
        const float *m = mv->m;
        for (int r = 0; r < 3; r++)
            l->spot_direction[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2];
        break;
    }
    case FF_SPOT_EXPONENT: if (v[0] >= 0 && v[0] <= 128) l->spot_exponent = v[0]; break;
    case FF_SPOT_CUTOFF:
        if ((v[0] >= 0 && v[0] <= 90) || v[0] == 180) l->spot_cutoff = v[0];
        break;
    case FF_CONSTANT_ATTENUATION: if (v[0] >= 0) l->attenuation[0] = v[0]; break;
    case FF_LINEAR_ATTENUATION: if (v[0] >= 0) l->attenuation[1] = v[0]; break;
    case FF_QUADRATIC_ATTENUATION: if (v[0] >= 0) l->attenuation[2] = v[0]; break;
    default: break;
    }
}

void ff_light_model_ambient(ff_context *ctx, const float rgba[4])
{
    memcpy(ctx->light_model_ambient, rgba, 4 * sizeof *rgba);
}

void ff_material(ff_context *ctx, ff_param pname, const float *v)
{
    ff_material_state *m = &ctx->material;
    switch (pname) {
    case FF_AMBIENT: memcpy(m->ambient, v, 4 * sizeof *v); break;
    case FF_DIFFUSE: memcpy(m->diffuse, v, 4 * sizeof *v); break;
    case FF_SPECULAR: memcpy(m->specular, v, 4 * sizeof *v); break;
    case FF_EMISSION: memcpy(m->emission, v, 4 * sizeof *v); break;
    case FF_SHININESS: if (v[0] >= 0 && v[0] <= 128) m->shininess = v[0]; break;
    default: break;
    }
}

void ff_color(ff_context *ctx, float r, float g, float b, float a)
{
    set4(ctx->current_color, r, g, b, a);
}

void ff_polygon_mode_set(ff_context *ctx, ff_polygon_mode mode)
{
    if (mode == FF_FILL || mode == FF_LINE) ctx->polygon_mode = mode;
}

/* ---- textures ------------------------------------------------------------------ */

int ff_texture_create(ff_context *ctx, int width, int height, const uint8_t *rgba,
                      unsigned *id, ff_error *err)
{
    if (ctx->texture_count == ctx->texture_cap) {
        unsigned cap = ctx->texture_cap ? 2 * ctx->texture_cap : 8;
        ff_texture **t = realloc(ctx->textures, cap * sizeof *t);
        if (!t) return ff_fail(err, "out of memory for textures");
        ctx->textures = t;
        ctx->texture_cap = cap;
    }
    ff_texture *tex = calloc(1, sizeof *tex);
    if (!tex) return ff_fail(err, "out of memory for a texture");
    if (ff_texture_init(tex, width, height, rgba, err) != 0) {
        free(tex);
        return -1;
    }
    ctx->textures[ctx->texture_count++] = tex;
    *id = ctx->texture_count;
    return 0;
}

void ff_bind_texture(ff_context *ctx, unsigned id)
{
    if (id <= ctx->texture_count) ctx->bound_texture = id;
}

static ff_texture *bound(ff_context *ctx)
{
    return ctx->bound_texture ? ctx->textures[ctx->bound_texture - 1] : NULL;
}

void ff_tex_wrap(ff_context *ctx, ff_wrap s, ff_wrap t)
{
    ff_texture *tex = bound(ctx);
    if (tex) { tex->wrap_s = s; tex->wrap_t = t; }
}

void ff_tex_filter(ff_context *ctx, ff_filter min, ff_filter mag)
{
    ff_texture *tex = bound(ctx);
    if (tex && mag <= FF_LINEAR) { tex->min_filter = min; tex->mag_filter = mag; }
}

void ff_tex_env_mode(ff_context *ctx, ff_tex_env mode) { ctx->tex_env = mode; }

/* ---- drawing -------------------------------------------------------------------- */

static void fill_target(ff_context *ctx, ff_fragment_target *t)
{
    t->width = ctx->width;
    t->height = ctx->height;
    t->color = ctx->color;
    t->depth = ctx->depth;
}

/* One clipped, set-up triangle, rasterised over the whole framebuffer. */
static void draw_setup(ff_context *ctx, const ff_clipvert *a, const ff_clipvert *b,
                       const ff_clipvert *c)
{
    ff_tri tri;
    if (!ff_setup_triangle(ctx, a, b, c, &tri)) return;
    ff_fragment_target target;
    fill_target(ctx, &target);
    ff_rect all = { 0, 0, ctx->width, ctx->height };
    ff_raster_triangle(&tri, &all, ff_fragment_quad, &target);
}

/* Window-space signed area (x2) of a triangle whose vertices all have w > 0;
** used to cull before drawing polygon edges as lines. */
static float window_area(const ff_context *ctx, const ff_clipvert *v[3])
{
    float p[3][3];
    for (int i = 0; i < 3; i++) ff_window_position(ctx, v[i], p[i]);
    return (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
}

static void draw_triangle(ff_context *ctx, const ff_clipvert *v[3])
{
    if (ctx->polygon_mode == FF_LINE) {
        /* glPolygonMode(GL_LINE): the triangle's own edges, after culling by
        ** its facing (edges made by clipping are not drawn). */
        if (ctx->cull_face) {
            if (!(v[0]->clip[3] > 0 && v[1]->clip[3] > 0 && v[2]->clip[3] > 0)) {
                /* Facing of a triangle crossing w = 0: from its clipped part. */
                ff_clipvert poly[FF_CLIP_MAX_VERTS];
                int n = ff_clip_triangle(v, poly);
                if (n < 3) return;      /* (w <= 0 somewhere: never FF_CLIP_INSIDE) */
                const ff_clipvert *pv[3] = { &poly[0], &poly[1], &poly[2] };
                if (window_area(ctx, pv) <= 0) return;
            } else if (window_area(ctx, v) <= 0) {
                return;
            }
        }
        for (int k = 0; k < 3; k++) {
            ff_clipvert seg[2];
            if (ff_clip_line(v[k], v[(k + 1) % 3], seg)) ff_line_draw(ctx, &seg[0], &seg[1]);
        }
        return;
    }
    ff_clipvert poly[FF_CLIP_MAX_VERTS];
    int n = ff_clip_triangle(v, poly);
    if (n == FF_CLIP_INSIDE) {
        draw_setup(ctx, v[0], v[1], v[2]);
        return;
    }
    /* The clipped polygon as the fan (p[k-1], p[k], p[0]), Mesa's order with
    ** the last-vertex provoking convention (FF §3 "Output"). */
    for (int k = 2; k < n; k++) draw_setup(ctx, &poly[k - 1], &poly[k], &poly[0]);
}

void ff_draw_triangles(ff_context *ctx, size_t count, const float *pos, const float *nrm,
                       const float *uv)
{
    ff_vertex_state vs;
    ff_vertex_begin(ctx, &vs);
    for (size_t i = 0; i + 3 <= count; i += 3) {
        ff_clipvert cv[3];
        const ff_clipvert *v[3] = { &cv[0], &cv[1], &cv[2] };
        for (int k = 0; k < 3; k++) {
            size_t j = i + (size_t)k;
            ff_vertex_run(&vs, pos + 3 * j, nrm ? nrm + 3 * j : NULL, uv ? uv + 2 * j : NULL,
                          &cv[k]);
        }
        draw_triangle(ctx, v);
    }
}

void ff_draw_lines(ff_context *ctx, size_t count, const float *pos, int loop)
{
    ff_vertex_state vs;
    ff_vertex_begin(ctx, &vs);
    size_t segments = loop ? (count >= 2 ? count : 0) : count / 2;
    for (size_t i = 0; i < segments; i++) {
        size_t a = loop ? i : 2 * i, b = loop ? (i + 1) % count : 2 * i + 1;
        ff_clipvert va, vb, seg[2];
        ff_vertex_run(&vs, pos + 3 * a, NULL, NULL, &va);
        ff_vertex_run(&vs, pos + 3 * b, NULL, NULL, &vb);
        if (ff_clip_line(&va, &vb, seg)) ff_line_draw(ctx, &seg[0], &seg[1]);
    }
}
