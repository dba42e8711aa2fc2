/*
** walk.c: drawing a scene at time t through an ff_gl (doc/scene-contract.md
** §2 to §5 and §9), and the automatic camera.
**
** A group is push, its transforms in document order, its models, its child
** groups, pop. Each transform becomes one or two primitive operations
** (xf_op), applied either to the GL matrix stack (drawing) or to a matrix of
** our own (the bounds that the automatic camera frames), so that both see
** the very same transforms.
*/
#include "ff_scene.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ff_math.h"
#include "ff_shapes.h"

typedef enum { OP_TRANSLATE, OP_ROTATE, OP_SCALE, OP_MULT } op_kind;

typedef struct xf_op {
    op_kind kind;
    float v[4];
    float m[16];
} xf_op;

/* The operations of one transform at time t; returns how many (0 to 2). */
static int transform_ops(const ff_transform *t, double time, xf_op ops[2])
{
    switch (t->kind) {
    case FF_XF_TRANSLATE:
        ops[0] = (xf_op){ .kind = OP_TRANSLATE, .v = { t->v[0], t->v[1], t->v[2], 0 } };
        return 1;
    case FF_XF_SCALE:
        ops[0] = (xf_op){ .kind = OP_SCALE, .v = { t->v[0], t->v[1], t->v[2], 0 } };
        return 1;
    case FF_XF_ROTATE:
        ops[0] = (xf_op){ .kind = OP_ROTATE, .v = { t->v[0], t->v[1], t->v[2], t->v[3] } };
        return 1;
    case FF_XF_TIMED_ROTATE:
        ops[0] = (xf_op){ .kind = OP_ROTATE,
                          .v = { (float)ff_timed_angle(t->period, time), t->v[1], t->v[2], t->v[3] } };
        return 1;
    case FF_XF_CURVE: {
        double p[3], d[3];
        ff_catmull_rom(t->points, t->point_count, fmod(time, t->period) / t->period, p, d);
        ops[0] = (xf_op){ .kind = OP_TRANSLATE, .v = { (float)p[0], (float)p[1], (float)p[2], 0 } };
        if (!t->align) return 1;
        ops[1].kind = OP_MULT;
        ff_align_matrix(d, ops[1].m);
        return 2;
    }
    }
    return 0;
}

static void gl_apply(const ff_gl *gl, const xf_op *op)
{
    switch (op->kind) {
    case OP_TRANSLATE: gl->translate(gl->self, op->v[0], op->v[1], op->v[2]); break;
    case OP_SCALE: gl->scale(gl->self, op->v[0], op->v[1], op->v[2]); break;
    case OP_ROTATE: gl->rotate(gl->self, op->v[0], op->v[1], op->v[2], op->v[3]); break;
    case OP_MULT: gl->mult_matrix(gl->self, op->m); break;
    }
}

static void mat_apply(ff_mat4 *m, const xf_op *op)
{
    switch (op->kind) {
    case OP_TRANSLATE: ff_mat4_translate(m, op->v[0], op->v[1], op->v[2]); break;
    case OP_SCALE: ff_mat4_scale(m, op->v[0], op->v[1], op->v[2]); break;
    case OP_ROTATE: ff_mat4_rotate(m, op->v[0], op->v[1], op->v[2], op->v[3]); break;
    case OP_MULT: {
        ff_mat4 b;
        memcpy(b.m, op->m, sizeof b.m);
        ff_mat4_mul(m, m, &b);
        break;
    }
    }
}

/* ---- lights ------------------------------------------------------------- */

static void set_light(const ff_gl *gl, int i, const ff_light_desc *l)
{
    void *s = gl->self;
    const int directional = l->kind == FF_LIGHT_DIRECTIONAL;
    const float *p = directional ? l->direction : l->position;
    const float pos[4] = { p[0], p[1], p[2], directional ? 0.0f : 1.0f };
    const float cutoff = l->kind == FF_LIGHT_SPOT ? l->cutoff : 180.0f;
    gl->enable(s, FF_LIGHT0 + i, 1);
    gl->light(s, i, FF_AMBIENT, l->ambient);
    gl->light(s, i, FF_DIFFUSE, l->diffuse);
    gl->light(s, i, FF_SPECULAR, l->specular);
    gl->light(s, i, FF_POSITION, pos);
    gl->light(s, i, FF_SPOT_DIRECTION, l->direction);
    gl->light(s, i, FF_SPOT_CUTOFF, &cutoff);
    gl->light(s, i, FF_SPOT_EXPONENT, &l->exponent);
    gl->light(s, i, FF_CONSTANT_ATTENUATION, &l->attenuation[0]);
    gl->light(s, i, FF_LINEAR_ATTENUATION, &l->attenuation[1]);
    gl->light(s, i, FF_QUADRATIC_ATTENUATION, &l->attenuation[2]);
}

/* Lights declared inside groups are placed by their groups' transforms:
** a pass over the tree that moves the matrix stack and draws nothing. */
static void place_group_lights(const ff_gl *gl, const ff_group *g, double t, int *next)
{
    gl->push_matrix(gl->self);
    for (size_t i = 0; i < g->transform_count; i++) {
        xf_op ops[2];
        const int n = transform_ops(&g->transforms[i], t, ops);
        for (int k = 0; k < n; k++) gl_apply(gl, &ops[k]);
    }
    for (size_t i = 0; i < g->light_count; i++) set_light(gl, (*next)++, &g->lights[i]);
    for (size_t i = 0; i < g->child_count; i++) place_group_lights(gl, &g->children[i], t, next);
    gl->pop_matrix(gl->self);
}

static size_t count_lights(const ff_group *g)
{
    size_t n = g->light_count;
    for (size_t i = 0; i < g->child_count; i++) n += count_lights(&g->children[i]);
    return n;
}

/* ---- groups -------------------------------------------------------------- */

typedef struct walk {
    const ff_scene *scene;
    const ff_gl *gl;
    const ff_scene_textures *tex;
    const ff_frame *frame;
    int lit;
} walk;

static void draw_path(const walk *w, const ff_transform *t)
{
    enum { SAMPLES = 100 };
    float pts[3 * SAMPLES];
    for (int i = 0; i < SAMPLES; i++) {
        double p[3], d[3];
        ff_catmull_rom(t->points, t->point_count, (double)i / SAMPLES, p, d);
        for (int k = 0; k < 3; k++) pts[3 * i + k] = (float)p[k];
    }
    const ff_gl *gl = w->gl;
    if (w->lit) gl->enable(gl->self, FF_LIGHTING, 0);
    gl->polygon_mode(gl->self, FF_FILL);
    gl->color(gl->self, 1, 1, 1, 1);
    gl->draw_lines(gl->self, SAMPLES, pts, 1);
    if (w->frame->wireframe) gl->polygon_mode(gl->self, FF_LINE);
    if (w->lit) gl->enable(gl->self, FF_LIGHTING, 1);
}

static void draw_model(const walk *w, const ff_model *m, const float color[4])
{
    const ff_gl *gl = w->gl;
    void *s = gl->self;
    const ff_mesh *mesh = &w->scene->meshes[m->mesh];
    if (gl->label) gl->label(s, w->scene->mesh_paths[m->mesh]);
    if (w->frame->wireframe) {
        gl->color(s, 1, 1, 1, 1);
        gl->draw_triangles(s, mesh->count, mesh->pos, NULL, NULL);
        return;
    }
    gl->color(s, color[0], color[1], color[2], color[3]);
    if (w->lit) {
        const ff_material_desc *mat = &m->material;
        gl->material(s, FF_AMBIENT, mat->ambient);
        gl->material(s, FF_DIFFUSE, mat->diffuse);
        gl->material(s, FF_SPECULAR, mat->specular);
        gl->material(s, FF_EMISSION, mat->emission);
        gl->material(s, FF_SHININESS, &mat->shininess);
    }
    const int textured = m->texture >= 0;
    if (textured) gl->bind_texture(s, w->tex->ids[m->texture]);
    gl->enable(s, FF_TEXTURE_2D, textured);
    gl->draw_triangles(s, mesh->count, mesh->pos, mesh->nrm, mesh->uv);
    if (textured) {
        gl->enable(s, FF_TEXTURE_2D, 0);
        gl->bind_texture(s, 0);
    }
}

static void draw_group(const walk *w, const ff_group *g, const float inherited[4])
{
    const ff_gl *gl = w->gl;
    const float *color = g->has_color ? g->color : inherited;
    gl->push_matrix(gl->self);
    for (size_t i = 0; i < g->transform_count; i++) {
        const ff_transform *t = &g->transforms[i];
        if (t->kind == FF_XF_CURVE && (t->draw_path || w->frame->wireframe)) draw_path(w, t);
        xf_op ops[2];
        const int n = transform_ops(t, w->frame->time, ops);
        for (int k = 0; k < n; k++) gl_apply(gl, &ops[k]);
    }
    for (size_t i = 0; i < g->model_count; i++) draw_model(w, &g->models[i], color);
    for (size_t i = 0; i < g->child_count; i++) draw_group(w, &g->children[i], color);
    gl->pop_matrix(gl->self);
}

/* A sphere around the eye, seen from inside, textured and unlit, drawn
** first without depth so that everything else covers it. */
static void draw_skybox(const walk *w)
{
    const ff_gl *gl = w->gl;
    void *s = gl->self;
    ff_mesh m;
    ff_mesh_init(&m, 1);
    if (ff_shape_sphere(&m, 1, 48, 24, NULL) != 0) {
        ff_mesh_free(&m);
        return;
    }
    for (size_t i = 0; i < m.count; i += 3) {   /* turn it inside out */
        float t[3];
        memcpy(t, m.pos + 3 * (i + 1), sizeof t);
        memcpy(m.pos + 3 * (i + 1), m.pos + 3 * (i + 2), sizeof t);
        memcpy(m.pos + 3 * (i + 2), t, sizeof t);
        float u[2];
        memcpy(u, m.uv + 2 * (i + 1), sizeof u);
        memcpy(m.uv + 2 * (i + 1), m.uv + 2 * (i + 2), sizeof u);
        memcpy(m.uv + 2 * (i + 2), u, sizeof u);
    }
    const ff_camera_desc *c = &w->frame->camera;
    const float r = (float)(0.5 * (c->znear + c->zfar));
    gl->enable(s, FF_LIGHTING, 0);
    gl->enable(s, FF_DEPTH_TEST, 0);
    gl->color(s, 1, 1, 1, 1);
    gl->bind_texture(s, w->tex->ids[w->scene->skybox_texture]);
    gl->enable(s, FF_TEXTURE_2D, 1);
    gl->push_matrix(s);
    gl->translate(s, (float)c->position[0], (float)c->position[1], (float)c->position[2]);
    gl->scale(s, r, r, r);
    gl->draw_triangles(s, m.count, m.pos, NULL, m.uv);
    gl->pop_matrix(s);
    gl->enable(s, FF_TEXTURE_2D, 0);
    gl->bind_texture(s, 0);
    gl->enable(s, FF_DEPTH_TEST, 1);
    gl->enable(s, FF_LIGHTING, w->lit);
    ff_mesh_free(&m);
}

static void draw_axes(const walk *w)
{
    const ff_gl *gl = w->gl;
    static const float lines[3][6] = { { -100, 0, 0, 100, 0, 0 }, { 0, -100, 0, 0, 100, 0 },
                                       { 0, 0, -100, 0, 0, 100 } };
    static const float rgb[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    gl->enable(gl->self, FF_LIGHTING, 0);
    gl->polygon_mode(gl->self, FF_FILL);
    for (int i = 0; i < 3; i++) {
        gl->color(gl->self, rgb[i][0], rgb[i][1], rgb[i][2], 1);
        gl->draw_lines(gl->self, 2, lines[i], 0);
    }
    gl->enable(gl->self, FF_LIGHTING, w->lit);
}

void ff_scene_draw(const ff_scene *scene, const ff_gl *gl, const ff_scene_textures *tex,
                   const ff_frame *frame)
{
    void *s = gl->self;
    const ff_camera_desc *c = &frame->camera;
    /* Frame set-up, doc/scene-contract.md §2. */
    gl->clear_color(s, frame->background[0], frame->background[1], frame->background[2], 1);
    gl->clear(s);
    gl->enable(s, FF_DEPTH_TEST, 1);
    gl->enable(s, FF_CULL_FACE, 1);
    gl->enable(s, FF_NORMALIZE, 1);
    gl->polygon_mode(s, FF_FILL);
    gl->matrix_mode(s, FF_PROJECTION);
    gl->load_identity(s);
    gl->perspective(s, c->fov, (double)frame->width / frame->height, c->znear, c->zfar);
    gl->matrix_mode(s, FF_MODELVIEW);
    gl->load_identity(s);
    gl->look_at(s, c->position[0], c->position[1], c->position[2], c->look_at[0], c->look_at[1],
                c->look_at[2], c->up[0], c->up[1], c->up[2]);

    walk w = { scene, gl, tex, frame, 0 };
    /* Lighting is on exactly when the scene declares a light (section 3). */
    w.lit = !frame->wireframe && (scene->light_count > 0 || count_lights(&scene->root) > 0);
    for (int i = 0; i < FF_MAX_LIGHTS; i++) gl->enable(s, FF_LIGHT0 + i, 0);
    if (w.lit) {
        static const float white[4] = { 1, 1, 1, 1 };
        gl->light_model_ambient(s, white);
        int next = 0;
        for (size_t i = 0; i < scene->light_count; i++) set_light(gl, next++, &scene->lights[i]);
        place_group_lights(gl, &scene->root, frame->time, &next);
    }
    gl->enable(s, FF_LIGHTING, w.lit);
    if (scene->skybox_texture >= 0 && !frame->wireframe) draw_skybox(&w);
    if (frame->axes) draw_axes(&w);
    if (frame->wireframe) {
        gl->enable(s, FF_LIGHTING, 0);
        gl->polygon_mode(s, FF_LINE);
    }
    static const float white[4] = { 1, 1, 1, 1 };
    draw_group(&w, &scene->root, white);
    gl->polygon_mode(s, FF_FILL);
}

/* ---- textures -------------------------------------------------------------- */

int ff_scene_upload(const ff_scene *scene, const ff_gl *gl, ff_scene_textures *tex,
                    ff_error *err)
{
    tex->count = scene->texture_count;
    tex->ids = calloc(tex->count ? tex->count : 1, sizeof *tex->ids);
    if (!tex->ids) return ff_fail(err, "out of memory for textures");
    for (size_t i = 0; i < tex->count; i++) {
        const ff_texture_image *t = &scene->textures[i];
        tex->ids[i] = gl->texture_create(gl->self, t->width, t->height, t->rgba);
        if (!tex->ids[i]) {
            ff_scene_textures_free(tex);
            return ff_fail(err, "%s: cannot make a texture of it", t->path);
        }
    }
    return 0;
}

void ff_scene_textures_free(ff_scene_textures *tex)
{
    free(tex->ids);
    tex->ids = NULL;
    tex->count = 0;
}

/* ---- the automatic camera ------------------------------------------------------ */

typedef struct bounds {
    double lo[3], hi[3];
    int any;
} bounds;

static void bound_group(const ff_scene *s, const ff_group *g, ff_mat4 m, double t, bounds *b)
{
    for (size_t i = 0; i < g->transform_count; i++) {
        xf_op ops[2];
        const int n = transform_ops(&g->transforms[i], t, ops);
        for (int k = 0; k < n; k++) mat_apply(&m, &ops[k]);
    }
    for (size_t i = 0; i < g->model_count; i++) {
        const ff_mesh *mesh = &s->meshes[g->models[i].mesh];
        for (size_t v = 0; v < mesh->count; v++) {
            const float p[4] = { mesh->pos[3 * v], mesh->pos[3 * v + 1], mesh->pos[3 * v + 2], 1 };
            float q[4];
            ff_mat4_apply(&m, p, q);
            for (int k = 0; k < 3; k++) {
                if (!b->any || q[k] < b->lo[k]) b->lo[k] = q[k];
                if (!b->any || q[k] > b->hi[k]) b->hi[k] = q[k];
            }
            b->any = 1;
        }
    }
    for (size_t i = 0; i < g->child_count; i++) bound_group(s, &g->children[i], m, t, b);
}

void ff_scene_default_camera(const ff_scene *scene, double t, double aspect, ff_camera_desc *cam)
{
    if (scene->has_camera) {
        *cam = scene->camera;
        return;
    }
    ff_mat4 id;
    ff_mat4_identity(&id);
    bounds b = { { 0, 0, 0 }, { 0, 0, 0 }, 0 };
    bound_group(scene, &scene->root, id, t, &b);
    double centre[3] = { 0, 0, 0 }, radius = 1;
    if (b.any) {
        radius = 0;
        for (int k = 0; k < 3; k++) {
            centre[k] = 0.5 * (b.lo[k] + b.hi[k]);
            const double h = 0.5 * (b.hi[k] - b.lo[k]);
            radius += h * h;
        }
        radius = sqrt(radius);
        if (!(radius > 1e-6)) radius = 1;
    }
    /* A three-quarter view from above, far enough for the bounding sphere
    ** to fit the narrower of the two fields of view. */
    const double fov = 60;
    double half = fov * 0.5 * FF_PI / 180;
    if (aspect < 1) half = atan(tan(half) * aspect);
    const double dist = radius / sin(half) * 1.05;
    const double dir[3] = { 0.5773502691896258, 0.4618802153517006, 0.6735753140545634 };
    for (int k = 0; k < 3; k++) {
        cam->position[k] = centre[k] + dir[k] * dist;
        cam->look_at[k] = centre[k];
    }
    cam->up[0] = 0; cam->up[1] = 1; cam->up[2] = 0;
    cam->fov = fov;
    cam->znear = dist - radius > dist * 0.01 ? dist - radius : dist * 0.01;
    cam->zfar = dist + radius * 1.01;
}
