/*
** cases.c: the conformance cases (see cases.h). Every case starts from the
** frame set-up of doc/scene-contract.md §2 and then exercises one feature.
*/
#include "cases.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ff_mesh.h"
#include "ff_shapes.h"

/* ---- helpers ---------------------------------------------------------- */

static void frame(const ff_gl *gl, double ex, double ey, double ez, double fov, double znear,
                  double zfar)
{
    void *s = gl->self;
    gl->clear_color(s, 0, 0, 0, 1);
    gl->clear(s);
    gl->enable(s, FF_DEPTH_TEST, 1);
    gl->enable(s, FF_CULL_FACE, 1);
    gl->enable(s, FF_NORMALIZE, 1);
    gl->matrix_mode(s, FF_PROJECTION);
    gl->load_identity(s);
    gl->perspective(s, fov, (double)gl->width / gl->height, znear, zfar);
    gl->matrix_mode(s, FF_MODELVIEW);
    gl->load_identity(s);
    gl->look_at(s, ex, ey, ez, 0, 0, 0, 0, 1, 0);
}

static void std_frame(const ff_gl *gl) { frame(gl, 3, 2, 4, 60, 1, 1000); }

static void draw_mesh(const ff_gl *gl, const ff_mesh *m)
{
    gl->draw_triangles(gl->self, m->count, m->pos, m->nrm, m->uv);
}

static void sphere(const ff_gl *gl, double r, int sl, int st)
{
    ff_mesh m;
    ff_mesh_init(&m, 1);
    if (ff_shape_sphere(&m, r, sl, st, NULL) == 0) draw_mesh(gl, &m);
    ff_mesh_free(&m);
}

static void plane(const ff_gl *gl, double len, int div)
{
    ff_mesh m;
    ff_mesh_init(&m, 1);
    if (ff_shape_plane(&m, len, div, NULL) == 0) draw_mesh(gl, &m);
    ff_mesh_free(&m);
}

static void box(const ff_gl *gl, double len, int div)
{
    ff_mesh m;
    ff_mesh_init(&m, 1);
    if (ff_shape_box(&m, len, len, len, div, NULL) == 0) draw_mesh(gl, &m);
    ff_mesh_free(&m);
}

static void light_on(const ff_gl *gl, int i, const float pos[4])
{
    static const float white[4] = { 1, 1, 1, 1 }, black[4] = { 0, 0, 0, 1 };
    gl->enable(gl->self, FF_LIGHTING, 1);
    gl->enable(gl->self, FF_LIGHT0 + i, 1);
    gl->light(gl->self, i, FF_AMBIENT, black);
    gl->light(gl->self, i, FF_DIFFUSE, white);
    gl->light(gl->self, i, FF_SPECULAR, white);
    gl->light(gl->self, i, FF_POSITION, pos);
}

static void material(const ff_gl *gl, float dr, float dg, float db, float spec, float shininess)
{
    const float amb[4] = { 0.2f, 0.2f, 0.2f, 1 }, dif[4] = { dr, dg, db, 1 };
    const float sp[4] = { spec, spec, spec, 1 }, em[4] = { 0, 0, 0, 1 };
    gl->material(gl->self, FF_AMBIENT, amb);
    gl->material(gl->self, FF_DIFFUSE, dif);
    gl->material(gl->self, FF_SPECULAR, sp);
    gl->material(gl->self, FF_EMISSION, em);
    gl->material(gl->self, FF_SHININESS, &shininess);
}

/* A deterministic RGBA test pattern: checks, a ramp and a hash, so that
** orientation, filtering and mip levels all show. */
static uint8_t *pattern(int w, int h)
{
    uint8_t *p = malloc((size_t)w * (size_t)h * 4);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t *t = p + 4 * ((size_t)y * (size_t)w + (size_t)x);
            unsigned hsh = ((unsigned)x * 73856093u) ^ ((unsigned)y * 19349663u);
            int check = ((x / 4) + (y / 4)) & 1;
            t[0] = (uint8_t)(check ? 230 : 30);
            t[1] = (uint8_t)(w > 1 ? 255 * x / (w - 1) : 128);
            t[2] = (uint8_t)((hsh >> 8) & 255);
            t[3] = 255;
        }
    return p;
}

static unsigned texture(const ff_gl *gl, int w, int h)
{
    uint8_t *p = pattern(w, h);
    unsigned id = gl->texture_create(gl->self, w, h, p);
    free(p);
    gl->bind_texture(gl->self, id);
    gl->enable(gl->self, FF_TEXTURE_2D, 1);
    return id;
}

/* ---- lighting ---------------------------------------------------------- */

static void c_point_light(const ff_gl *gl)
{
    std_frame(gl);
    const float pos[4] = { 2, 3, 2, 1 };
    light_on(gl, 0, pos);
    material(gl, 0.8f, 0.5f, 0.2f, 0, 0);
    sphere(gl, 1.2, 24, 16);
}

static void c_directional_light(const ff_gl *gl)
{
    std_frame(gl);
    const float dir[4] = { 1, 0.7f, 0.5f, 0 };
    light_on(gl, 0, dir);
    material(gl, 0.2f, 0.6f, 0.9f, 0, 0);
    sphere(gl, 1.2, 24, 16);
}

static void spot(const ff_gl *gl, float cutoff, float exponent)
{
    frame(gl, 0, 4, 4, 60, 1, 100);
    const float pos[4] = { 0, 2, 0, 1 }, dir[3] = { 0, -1, 0 };
    light_on(gl, 0, pos);
    gl->light(gl->self, 0, FF_SPOT_DIRECTION, dir);
    gl->light(gl->self, 0, FF_SPOT_CUTOFF, &cutoff);
    gl->light(gl->self, 0, FF_SPOT_EXPONENT, &exponent);
    material(gl, 0.9f, 0.9f, 0.9f, 0, 0);
    plane(gl, 4, 24);
}

static void c_spot_cutoff(const ff_gl *gl) { spot(gl, 35, 0); }
static void c_spot_exponent(const ff_gl *gl) { spot(gl, 60, 12); }

static void c_all_lights(const ff_gl *gl)
{
    std_frame(gl);
    const float p0[4] = { -2, 2, 2, 1 }, p1[4] = { 1, 0.2f, 1, 0 }, p2[4] = { 0, 3, 0, 1 };
    const float dir[3] = { 0, -1, 0 }, cut = 40, red[4] = { 1, 0.2f, 0.2f, 1 };
    light_on(gl, 0, p0);
    light_on(gl, 1, p1);
    gl->light(gl->self, 1, FF_DIFFUSE, red);
    light_on(gl, 2, p2);
    gl->light(gl->self, 2, FF_SPOT_DIRECTION, dir);
    gl->light(gl->self, 2, FF_SPOT_CUTOFF, &cut);
    material(gl, 0.6f, 0.6f, 0.6f, 0.5f, 20);
    sphere(gl, 1.2, 24, 16);
    gl->translate(gl->self, 0, -1.2f, 0);
    plane(gl, 5, 10);
}

static void c_attenuation(const ff_gl *gl)
{
    frame(gl, 0, 3, 5, 60, 1, 100);
    const float pos[4] = { 0, 1, 0, 1 }, k0 = 0.5f, k1 = 0.4f, k2 = 0.2f;
    light_on(gl, 0, pos);
    gl->light(gl->self, 0, FF_CONSTANT_ATTENUATION, &k0);
    gl->light(gl->self, 0, FF_LINEAR_ATTENUATION, &k1);
    gl->light(gl->self, 0, FF_QUADRATIC_ATTENUATION, &k2);
    material(gl, 0.9f, 0.8f, 0.7f, 0.6f, 30);
    plane(gl, 6, 30);
}

static void c_specular(const ff_gl *gl)
{
    frame(gl, 0, 0, 8, 50, 1, 100);
    const float dir[4] = { 0.3f, 0.5f, 1, 0 };
    light_on(gl, 0, dir);
    const float shin[4] = { 1, 10, 50, 128 };
    for (int i = 0; i < 4; i++) {
        gl->push_matrix(gl->self);
        gl->translate(gl->self, -3.0f + 2.0f * (float)i, 0, 0);
        material(gl, 0.4f, 0.1f, 0.1f, 1.0f, shin[i]);
        sphere(gl, 0.9, 32, 24);
        gl->pop_matrix(gl->self);
    }
}

/* Shininess 0 with a plain directional light: 0^0 = 1 on both sides. */
static void c_shininess0_directional(const ff_gl *gl)
{
    std_frame(gl);
    const float dir[4] = { 1, 1, 1, 0 };
    light_on(gl, 0, dir);
    material(gl, 0.3f, 0.3f, 0.6f, 0.5f, 0);
    sphere(gl, 1.2, 24, 16);
}

/* Shininess 0 with an attenuated light: Mesa's (n.L)^(n.L) quirk. */
static void c_shininess0_attenuated(const ff_gl *gl)
{
    std_frame(gl);
    const float pos[4] = { 2, 2, 2, 1 }, k0 = 2;
    light_on(gl, 0, pos);
    gl->light(gl->self, 0, FF_CONSTANT_ATTENUATION, &k0);
    material(gl, 0.0f, 0.0f, 0.0f, 1.0f, 0);
    sphere(gl, 1.2, 24, 16);
}

static void c_emission(const ff_gl *gl)
{
    std_frame(gl);
    const float pos[4] = { 2, 3, 2, 1 }, em[4] = { 0.5f, 0.3f, 0, 1 };
    light_on(gl, 0, pos);
    material(gl, 0.2f, 0.2f, 0.8f, 0, 0);
    gl->material(gl->self, FF_EMISSION, em);
    sphere(gl, 1.2, 24, 16);
}

static void c_light_model_ambient(const ff_gl *gl)
{
    std_frame(gl);
    const float pos[4] = { -2, 1, 3, 1 }, lma[4] = { 1, 1, 1, 1 };
    const float amb[4] = { 50 / 255.0f, 50 / 255.0f, 0, 1 }, dif[4] = { 200 / 255.0f, 200 / 255.0f, 0, 1 };
    light_on(gl, 0, pos);
    gl->light_model_ambient(gl->self, lma);
    gl->material(gl->self, FF_AMBIENT, amb);
    gl->material(gl->self, FF_DIFFUSE, dif);
    box(gl, 2, 3);
}

/* ---- transforms --------------------------------------------------------- */

static void c_scaled(const ff_gl *gl)
{
    std_frame(gl);
    const float pos[4] = { 2, 3, 2, 1 };
    light_on(gl, 0, pos);
    material(gl, 0.8f, 0.8f, 0.3f, 0.5f, 20);
    gl->scale(gl->self, 0.4f, 0.4f, 0.4f);
    sphere(gl, 3, 24, 16);
}

static void c_nonuniform_scale(const ff_gl *gl)
{
    std_frame(gl);
    const float pos[4] = { 2, 3, 2, 1 };
    light_on(gl, 0, pos);
    material(gl, 0.3f, 0.8f, 0.3f, 0.5f, 20);
    gl->rotate(gl->self, 30, 0, 0, 1);
    gl->scale(gl->self, 1.6f, 0.5f, 0.9f);
    sphere(gl, 1, 24, 16);
}

static void c_nested_stacks(const ff_gl *gl)
{
    std_frame(gl);
    const float pos[4] = { 2, 3, 2, 1 };
    light_on(gl, 0, pos);
    material(gl, 0.7f, 0.7f, 0.7f, 0.3f, 10);
    for (int i = 0; i < 3; i++) {
        gl->push_matrix(gl->self);
        gl->rotate(gl->self, 120.0f * (float)i, 0, 1, 0);
        gl->translate(gl->self, 1.5f, 0, 0);
        gl->push_matrix(gl->self);
        gl->rotate(gl->self, 33, 1, 1, 0);
        gl->scale(gl->self, 0.5f, 0.5f, 0.5f);
        box(gl, 1, 2);
        gl->pop_matrix(gl->self);
        gl->translate(gl->self, 0, 0.8f, 0);
        gl->scale(gl->self, 0.3f, 0.3f, 0.3f);
        sphere(gl, 1, 12, 8);
        gl->pop_matrix(gl->self);
    }
}

/* ---- clipping ------------------------------------------------------------- */

static void c_near_plane(const ff_gl *gl)
{
    /* A lit floor running under and behind the eye: its triangles cross
    ** z = -w, some have vertices with w < 0. */
    frame(gl, 0.3, 0.25, 1.5, 70, 0.5, 50);
    const float dir[4] = { 0.2f, 1, 0.4f, 0 };
    light_on(gl, 0, dir);
    texture(gl, 32, 32);
    material(gl, 0.8f, 0.6f, 0.4f, 0, 0);
    plane(gl, 12, 6);
}

static void c_side_planes(const ff_gl *gl)
{
    frame(gl, 0, 0, 3, 60, 1, 100);
    gl->enable(gl->self, FF_CULL_FACE, 0);
    /* Big triangles poking out of each side of the view volume. */
    const float pos[] = {
        -6, -0.5f, 0, 0, 0.2f, 0, -0.5f, 1.2f, 0,      /* out left */
        6, 0.5f, 0, 0.3f, -0.2f, 0, 0.5f, -1.4f, 0,    /* out right */
        -0.3f, 5, -1, 0.8f, 0.3f, -1, -0.8f, 0.1f, -1, /* out top */
        0.2f, -5, 0.5f, 1, 0, 0.5f, -1, -0.2f, 0.5f,   /* out bottom */
    };
    const float col[][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 0 } };
    for (int i = 0; i < 4; i++) {
        gl->color(gl->self, col[i][0], col[i][1], col[i][2], 1);
        gl->draw_triangles(gl->self, 3, pos + 9 * i, NULL, NULL);
    }
}

static void c_far_plane(const ff_gl *gl)
{
    frame(gl, 0, 1, 0, 60, 1, 20);
    gl->color(gl->self, 0.6f, 0.8f, 1, 1);
    gl->translate(gl->self, 0, -1, 0);
    plane(gl, 60, 8);
}

/* ---- rasterisation ----------------------------------------------------------- */

static void c_back_face_culling(const ff_gl *gl)
{
    std_frame(gl);
    const float pos[4] = { 2, 3, 2, 1 };
    light_on(gl, 0, pos);
    material(gl, 0.8f, 0.3f, 0.3f, 0, 0);
    box(gl, 1.5, 2);
    /* A triangle wound clockwise, facing away: culled. */
    const float tri[] = { -1, 1.2f, 1, 1, 1.2f, 1, 0, 2, 1 };
    gl->draw_triangles(gl->self, 3, tri, NULL, NULL);
}

static void c_overlapping_depth(const ff_gl *gl)
{
    frame(gl, 0, 0, 4, 60, 1, 100);
    /* Two triangles that pierce each other, and one drawn twice. */
    const float a[] = { -1.5f, -1, -1, 1.5f, -1, 1, 0, 1.5f, 0 };
    const float b[] = { -1.5f, -0.5f, 1, 1.5f, -0.5f, -1, 0.3f, 1.2f, 0.2f };
    gl->color(gl->self, 1, 0.5f, 0, 1);
    gl->draw_triangles(gl->self, 3, a, NULL, NULL);
    gl->color(gl->self, 0, 0.5f, 1, 1);
    gl->draw_triangles(gl->self, 3, b, NULL, NULL);
    gl->color(gl->self, 1, 1, 1, 1);
    gl->draw_triangles(gl->self, 3, a, NULL, NULL);
}

static void c_tiny_triangles(const ff_gl *gl)
{
    frame(gl, 0, 0, 60, 60, 1, 1000);
    const float dir[4] = { 0.3f, 0.5f, 1, 0 };
    light_on(gl, 0, dir);
    material(gl, 0.8f, 0.8f, 0.8f, 0.5f, 10);
    for (int i = -3; i <= 3; i++)
        for (int j = -2; j <= 2; j++) {
            gl->push_matrix(gl->self);
            gl->translate(gl->self, 4.0f * (float)i, 4.0f * (float)j, 0);
            sphere(gl, 1.5, 40, 30);
            gl->pop_matrix(gl->self);
        }
}

static void c_slivers(const ff_gl *gl)
{
    frame(gl, 0, 0, 3, 60, 1, 100);
    gl->enable(gl->self, FF_CULL_FACE, 0);
    float pos[9 * 24];
    for (int i = 0; i < 24; i++) {
        const float a = (float)i * 0.2617994f;
        const float c = cosf(a), s = sinf(a);
        const float v[9] = { 0, 0, 0, 2 * c, 2 * s, 0, 2 * c - 0.02f * s, 2 * s + 0.02f * c, 0 };
        memcpy(pos + 9 * i, v, sizeof v);
    }
    gl->color(gl->self, 1, 1, 0.5f, 1);
    gl->draw_triangles(gl->self, 72, pos, NULL, NULL);
}

static void c_fan(const ff_gl *gl)
{
    frame(gl, 0, 0, 3, 60, 1, 100);
    float pos[9 * 17], col[17];
    for (int i = 0; i < 17; i++) {
        const float a0 = (float)i * 0.369599f, a1 = (float)(i + 1) * 0.369599f;
        const float v[9] = { 0.1f, 0.05f, 0, 1.3f * cosf(a0), 1.3f * sinf(a0), 0,
                             1.3f * cosf(a1), 1.3f * sinf(a1), 0 };
        memcpy(pos + 9 * i, v, sizeof v);
        col[i] = (float)(i % 5) / 4.0f;
    }
    for (int i = 0; i < 17; i++) {
        gl->color(gl->self, col[i], 1 - col[i], 0.5f, 1);
        gl->draw_triangles(gl->self, 3, pos + 9 * i, NULL, NULL);
    }
}

/* ---- texturing ----------------------------------------------------------------- */

static void c_texture_grazing(const ff_gl *gl)
{
    frame(gl, 0, 0.6, 3, 60, 0.5, 100);
    texture(gl, 64, 64);
    gl->color(gl->self, 1, 1, 1, 1);
    gl->scale(gl->self, 1, 1, 20);
    plane(gl, 2, 4);
}

static void c_texture_lit(const ff_gl *gl)
{
    std_frame(gl);
    const float pos[4] = { 2, 3, 2, 1 };
    light_on(gl, 0, pos);
    material(gl, 0.9f, 0.9f, 0.9f, 0.4f, 20);
    texture(gl, 128, 64);
    sphere(gl, 1.3, 32, 24);
}

static void c_texture_npot(const ff_gl *gl)
{
    frame(gl, 0, 2, 2.5, 60, 0.5, 100);
    texture(gl, 37, 23);
    gl->color(gl->self, 1, 1, 1, 1);
    plane(gl, 3, 3);
}

static void c_texture_one_wide(const ff_gl *gl)
{
    frame(gl, 0, 2, 2.5, 60, 0.5, 100);
    texture(gl, 1, 16);
    gl->color(gl->self, 1, 0.8f, 0.8f, 1);
    plane(gl, 3, 3);
}

static void c_texcoords_far(const ff_gl *gl)
{
    frame(gl, 0, 0, 3, 60, 1, 100);
    texture(gl, 16, 16);
    const float pos[] = { -1.5f, -1, 0, 1.5f, -1, 0, 1.5f, 1, 0, -1.5f, -1, 0, 1.5f, 1, 0, -1.5f, 1, 0 };
    const float uv[] = { -7.25f, -3.5f, 5.75f, -3.5f, 5.75f, 4.5f, -7.25f, -3.5f, 5.75f, 4.5f, -7.25f, 4.5f };
    gl->draw_triangles(gl->self, 6, pos, NULL, uv);
}

static void c_texture_clamp_nearest(const ff_gl *gl)
{
    frame(gl, 0, 0, 3, 60, 1, 100);
    texture(gl, 8, 8);
    gl->tex_wrap(gl->self, FF_CLAMP_TO_EDGE, FF_CLAMP_TO_EDGE);
    gl->tex_filter(gl->self, FF_NEAREST_MIPMAP_NEAREST, FF_NEAREST);
    gl->tex_env_mode(gl->self, FF_REPLACE);
    /* Slightly off-centre: a quad symmetric about the view axis puts pixel
    ** centres of odd-sized frames exactly on texel boundaries, where the
    ** last bit of interpolation decides (see README, "Known differences"). */
    const float pos[] = { -1.47f, -0.97f, 0, 1.53f, -0.97f, 0, 1.53f, 1.03f, 0,
                          -1.47f, -0.97f, 0, 1.53f, 1.03f, 0, -1.47f, 1.03f, 0 };
    const float uv[] = { -0.5f, -0.5f, 1.5f, -0.5f, 1.5f, 1.5f, -0.5f, -0.5f, 1.5f, 1.5f, -0.5f, 1.5f };
    gl->draw_triangles(gl->self, 6, pos, NULL, uv);
}

/* Magnified bilinear texels without modulation: the filter alone. */
static void c_texture_linear_replace(const ff_gl *gl)
{
    frame(gl, 0, 0, 3, 60, 1, 100);
    texture(gl, 8, 8);
    gl->tex_env_mode(gl->self, FF_REPLACE);
    const float pos[] = { -1.3f, -0.9f, 0, 1.4f, -1, 0, 1.5f, 1.1f, 0, -1.3f, -0.9f, 0, 1.5f, 1.1f, 0, -1.4f, 1, 0 };
    const float uv[] = { 0.03f, 0.02f, 0.97f, 0, 1, 0.99f, 0.03f, 0.02f, 1, 0.99f, 0, 1 };
    gl->draw_triangles(gl->self, 6, pos, NULL, uv);
}

/* Nearest texels times a smooth colour: GL_MODULATE alone. */
static void c_texture_nearest_modulate(const ff_gl *gl)
{
    frame(gl, 0, 0, 3, 60, 1, 100);
    texture(gl, 8, 8);
    gl->tex_filter(gl->self, FF_NEAREST, FF_NEAREST);
    const float dir[4] = { 0.3f, 0.2f, 1, 0 };
    light_on(gl, 0, dir);
    material(gl, 0.9f, 0.7f, 0.5f, 0.3f, 5);
    sphere(gl, 1.2, 24, 16);
}

/* ---- lines ---------------------------------------------------------------------- */

static void c_wireframe_and_axes(const ff_gl *gl)
{
    std_frame(gl);
    const float axes[] = { -100, 0, 0, 100, 0, 0, 0, -100, 0, 0, 100, 0, 0, 0, -100, 0, 0, 100 };
    const float rgb[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    for (int i = 0; i < 3; i++) {
        gl->color(gl->self, rgb[i][0], rgb[i][1], rgb[i][2], 1);
        gl->draw_lines(gl->self, 2, axes + 6 * i, 0);
    }
    gl->color(gl->self, 1, 1, 1, 1);
    gl->polygon_mode(gl->self, FF_LINE);
    sphere(gl, 1, 10, 10);
    gl->polygon_mode(gl->self, FF_FILL);
}

const conformance_case conformance_cases[] = {
    { "point_light", c_point_light, 0, NULL },
    { "directional_light", c_directional_light, 0, NULL },
    { "spot_cutoff", c_spot_cutoff, 0, NULL },
    { "spot_exponent", c_spot_exponent, 0, NULL },
    { "all_lights", c_all_lights, 0, NULL },
    { "attenuation", c_attenuation, 0, NULL },
    { "specular_shininess", c_specular, 0, NULL },
    { "shininess0_directional", c_shininess0_directional, 0, NULL },
    { "shininess0_attenuated", c_shininess0_attenuated, CASE_KNOWN_DEVIATION,
      "Mesa computes (n.L)^(n.L) for 0^0 with an attenuated or spot light" },
    { "emission", c_emission, 0, NULL },
    { "light_model_ambient", c_light_model_ambient, 0, NULL },
    { "scaled", c_scaled, 0, NULL },
    { "nonuniform_scale", c_nonuniform_scale, 0, NULL },
    { "nested_stacks", c_nested_stacks, 0, NULL },
    { "near_plane", c_near_plane, 0, NULL },
    { "side_planes", c_side_planes, 0, NULL },
    { "far_plane", c_far_plane, 0, NULL },
    { "back_face_culling", c_back_face_culling, 0, NULL },
    { "overlapping_depth", c_overlapping_depth, 0, NULL },
    { "tiny_triangles", c_tiny_triangles, 0, NULL },
    { "slivers", c_slivers, 0, NULL },
    { "fan", c_fan, 0, NULL },
    { "texture_grazing", c_texture_grazing, 0, NULL },
    { "texture_lit", c_texture_lit, 0, NULL },
    { "texture_npot", c_texture_npot, 0, NULL },
    { "texture_one_wide", c_texture_one_wide, 0, NULL },
    { "texcoords_far", c_texcoords_far, 0, NULL },
    { "texture_clamp_nearest", c_texture_clamp_nearest, 0, NULL },
    { "texture_linear_replace", c_texture_linear_replace, 0, NULL },
    { "texture_nearest_modulate", c_texture_nearest_modulate, 0, NULL },
    { "wireframe_and_axes", c_wireframe_and_axes, 0, NULL },
};
const int conformance_case_count = (int)(sizeof conformance_cases / sizeof conformance_cases[0]);
