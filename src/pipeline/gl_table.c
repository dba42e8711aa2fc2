/*
** gl_table.c: the ff_gl table of our own pipeline: each entry forwards to the
** ff_context function of the same name (see ff_gl.h).
*/
#include "ff_gl.h"

static void o_clear_color(void *s, float r, float g, float b, float a) { ff_clear_color(s, r, g, b, a); }
static void o_clear(void *s) { ff_clear(s); }
static void o_matrix_mode(void *s, ff_matrix_mode m) { ff_matrix_mode_set(s, m); }
static void o_load_identity(void *s) { ff_load_identity(s); }
/* GL ignores an overflowing push or underflowing pop (GL_STACK_OVERFLOW). */
static void o_push_matrix(void *s) { (void)ff_push_matrix(s, NULL); }
static void o_pop_matrix(void *s) { (void)ff_pop_matrix(s, NULL); }
static void o_mult_matrix(void *s, const float m[16]) { ff_mult_matrix(s, m); }
static void o_translate(void *s, float x, float y, float z) { ff_translate(s, x, y, z); }
static void o_rotate(void *s, float a, float x, float y, float z) { ff_rotate(s, a, x, y, z); }
static void o_scale(void *s, float x, float y, float z) { ff_scale(s, x, y, z); }
static void o_perspective(void *s, double f, double a, double n, double far)
{
    ff_perspective(s, f, a, n, far);
}
static void o_look_at(void *s, double ex, double ey, double ez, double cx, double cy, double cz,
                      double ux, double uy, double uz)
{
    ff_look_at(s, ex, ey, ez, cx, cy, cz, ux, uy, uz);
}
static void o_enable(void *s, ff_cap c, int on) { ff_enable(s, c, on); }
static void o_light(void *s, int i, ff_param p, const float *v) { ff_light(s, i, p, v); }
static void o_light_model_ambient(void *s, const float c[4]) { ff_light_model_ambient(s, c); }
static void o_material(void *s, ff_param p, const float *v) { ff_material(s, p, v); }
static void o_color(void *s, float r, float g, float b, float a) { ff_color(s, r, g, b, a); }
static void o_polygon_mode(void *s, ff_polygon_mode m) { ff_polygon_mode_set(s, m); }
static unsigned o_texture_create(void *s, int w, int h, const uint8_t *rgba)
{
    unsigned id = 0;
    return ff_texture_create(s, w, h, rgba, &id, NULL) == 0 ? id : 0;
}
static void o_bind_texture(void *s, unsigned id) { ff_bind_texture(s, id); }
static void o_tex_wrap(void *s, ff_wrap ws, ff_wrap wt) { ff_tex_wrap(s, ws, wt); }
static void o_tex_filter(void *s, ff_filter mn, ff_filter mg) { ff_tex_filter(s, mn, mg); }
static void o_tex_env_mode(void *s, ff_tex_env m) { ff_tex_env_mode(s, m); }
static void o_draw_triangles(void *s, size_t n, const float *p, const float *nr, const float *uv)
{
    ff_draw_triangles(s, n, p, nr, uv);
}
static void o_draw_lines(void *s, size_t n, const float *p, int loop) { ff_draw_lines(s, n, p, loop); }
static void o_read_rgb(void *s, uint8_t *rgb) { ff_read_rgb(s, rgb); }

static void o_label(void *s, const char *what) { ff_label(s, what); }

void ff_gl_ours(ff_gl *gl, ff_context *ctx)
{
    *gl = (ff_gl){
        .self = ctx, .name = "ffraster",
        .width = ff_context_width(ctx), .height = ff_context_height(ctx),
        .clear_color = o_clear_color, .clear = o_clear, .matrix_mode = o_matrix_mode,
        .load_identity = o_load_identity, .push_matrix = o_push_matrix,
        .pop_matrix = o_pop_matrix, .mult_matrix = o_mult_matrix, .translate = o_translate,
        .rotate = o_rotate, .scale = o_scale, .perspective = o_perspective,
        .look_at = o_look_at, .enable = o_enable, .light = o_light,
        .light_model_ambient = o_light_model_ambient, .material = o_material,
        .color = o_color, .polygon_mode = o_polygon_mode,
        .texture_create = o_texture_create, .bind_texture = o_bind_texture,
        .tex_wrap = o_tex_wrap, .tex_filter = o_tex_filter, .tex_env_mode = o_tex_env_mode,
        .draw_triangles = o_draw_triangles, .draw_lines = o_draw_lines, .read_rgb = o_read_rgb,
        .label = o_label,
    };
}
