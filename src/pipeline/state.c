/*
** state.c: the context's GL state: matrices, enables, lights, material,
** colour, polygon mode, textures and their parameters; and the snapshot of
** it that every draw call takes (ff__state_snapshot), the one place the
** pipeline reads it.
*/
#include "context.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a; d[1] = b; d[2] = c; d[3] = e;
}


/* GL's initial state (doc/pipeline.md §2 "Defaults"). */
void ff__state_defaults(ff_context *ctx)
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

void ff_clear_color(ff_context *ctx, float r, float g, float b, float a)
{
    set4(ctx->clear_color, r, g, b, a);
}

void ff_clear(ff_context *ctx)
{
    const float *c = ctx->clear_color;
    const uint32_t rgba = ff_unorm8(c[0]) | ff_unorm8(c[1]) << 8 | ff_unorm8(c[2]) << 16 |
                          ff_unorm8(c[3]) << 24;
    ff__batch_flush(&ctx->batch);        /* what was drawn before the clear */
    ff__bins_clear(&ctx->bins, rgba);    /* done on the threads at the next flush */
    if (ctx->views.value)                /* a view's values start again too */
        memset(ctx->views.value, 0,
               (size_t)ctx->fb.width * (size_t)ctx->fb.height * sizeof *ctx->views.value);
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
    case FF_POSITION: ff_mat4_apply(mv, v, l->position); break;      /* doc/pipeline.md §1 "Lights" */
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
    if (ff__texture_init(tex, width, height, rgba, err) != 0) {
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

/* A texture's parameters are copied into each draw call (ff_sampler), so
** changing them needs no wait: what was drawn before keeps the old ones, as
** GL would have drawn it. */
void ff_tex_wrap(ff_context *ctx, ff_wrap s, ff_wrap t)
{
    ff_texture *tex = bound(ctx);
    if (!tex) return;
    tex->wrap_s = s;
    tex->wrap_t = t;
}

void ff_tex_filter(ff_context *ctx, ff_filter min, ff_filter mag)
{
    ff_texture *tex = bound(ctx);
    if (!tex || mag > FF_LINEAR) return;
    tex->min_filter = min;
    tex->mag_filter = mag;
}

void ff_tex_env_mode(ff_context *ctx, ff_tex_env mode) { ctx->tex_env = mode; }

/* ---- the snapshot ------------------------------------------------------------ */

void ff__state_snapshot(const ff_context *ctx, ff_vertex_state *vs)
{
    ff_raster_state *rs = &vs->raster;
    rs->width = ctx->fb.width;
    rs->height = ctx->fb.height;
    rs->cull_face = ctx->cull_face;
    rs->depth_test = ctx->depth_test;
    const ff_texture *tex =
        ctx->texture_2d && ctx->bound_texture ? ctx->textures[ctx->bound_texture - 1] : NULL;
    rs->sampler = tex ? ff_sampler_of(tex) : (ff_sampler){ NULL, FF_REPEAT, FF_REPEAT, FF_NEAREST, FF_NEAREST };
    rs->tex_env = ctx->tex_env;
    vs->lighting = ctx->lighting;
    vs->normalize = ctx->normalize;
    memcpy(vs->current_color, ctx->current_color, sizeof vs->current_color);
    ff__vertex_prepare(vs, ff_get_matrix(ctx, FF_MODELVIEW), ff_get_matrix(ctx, FF_PROJECTION));
    if (vs->lighting)
        ff__light_prepare(ctx->light, &ctx->material, ctx->light_model_ambient, &vs->lit);
}
