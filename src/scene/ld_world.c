/*
** ld_world.c: the newer dialect, root <world> (doc/scene-contract.md §6).
**
**   <world>
**     <window width height/>
**     <camera> <position x y z/> <lookAt x y z/> <up x y z/> <projection fov near far/> </camera>
**     <lights> <light type="point|directional|spot" posx.. dirx.. cutoff/> </lights>
**     <group> <transform> translate | rotate | scale, in order </transform>
**             <models> <model file> <texture file/> <color> diffuse ambient specular
**                      emissive (R G B in 0..255) shininess value </color> </model> </models>
**             <group> ... </group> </group>
**   </world>
**
** Also read, as students' files use them: <eixos value/> (the axes switch)
** and <skybox texture/> under <world>, a name attribute on groups, and an
** intensity on lights (scaling diffuse and specular).
*/
#define _POSIX_C_SOURCE 200809L
#include "loader.h"

#include <stdlib.h>
#include <string.h>

/* A colour of the <world> dialect: R, G, B from 0 to 255. Values outside
** are GL's to clamp (and are, as glMaterial's are); the two likely mistakes
** are warned about: a value over 255, and a colour written from 0 to 1 (all
** of it at most 1, not all 0: almost black here). */
static int rgb255(loader *ld, const xmlNode *node, float out[4])
{
    const char *const names[3] = { "R", "G", "B" };
    double v[3];
    int fractions = 0;
    for (int k = 0; k < 3; k++) {
        if (ff__ld_number1(ld, node, names[k], 0, 0, &v[k])) return -1;
        if (v[k] > 255 || v[k] < 0)
            ff__ld_warn(ld, node, "%s=\"%g\" is outside 0 to 255 (GL clamps it)", names[k], v[k]);
        fractions += v[k] > 0 && v[k] <= 1 && v[k] != (int)v[k];
        out[k] = (float)(v[k] / 255.0);
    }
    if (fractions && v[0] <= 1 && v[1] <= 1 && v[2] <= 1)
        ff__ld_warn(ld, node, "R, G and B are 0 to 255 in <world> files; %g %g %g reads as almost "
                "black (a colour written 0 to 1?)", v[0], v[1], v[2]);
    out[3] = 1;
    return 0;
}

static int read_color(loader *ld, const xmlNode *node, ff_material_desc *m)
{
    static const char *rgb[] = { "R", "G", "B", NULL };
    LD_EACH(ld, c, node) {
        float *dst = NULL;
        if (ff__ld_is(c, "diffuse")) dst = m->diffuse;
        else if (ff__ld_is(c, "ambient")) dst = m->ambient;
        else if (ff__ld_is(c, "specular")) dst = m->specular;
        else if (ff__ld_is(c, "emissive") || ff__ld_is(c, "emission")) dst = m->emission;
        if (dst) {
            ff__ld_known_attrs(ld, c, rgb);
            if (rgb255(ld, c, dst)) return -1;
        } else if (ff__ld_is(c, "shininess")) {
            double v;
            if (ff__ld_number1(ld, c, "value", 1, 0, &v)) return -1;
            if (v < 0 || v > 128)
                return ff__ld_fail(ld, c, "shininess must be from 0 to 128, got %g", v);
            m->shininess = (float)v;
        } else {
            return ff__ld_unexpected(ld, c, "color");
        }
    }
    return 0;
}

static int read_model(loader *ld, const xmlNode *node, ff_group *g)
{
    static const char *known[] = { "file", NULL };
    ff__ld_known_attrs(ld, node, known);
    ff_model *m = ff__ld_push(ld, (void **)&g->models, &g->model_count, sizeof *m);
    if (!m) return -1;
    m->line = xmlGetLineNo(node);
    m->texture = -1;
    /* The assignment's defaults: diffuse 200/255, ambient 50/255. */
    for (int k = 0; k < 3; k++) {
        m->material.diffuse[k] = 200.0f / 255.0f;
        m->material.ambient[k] = 50.0f / 255.0f;
    }
    m->material.diffuse[3] = m->material.ambient[3] = 1;
    m->material.specular[3] = m->material.emission[3] = 1;
    char *file = ff__ld_attr(node, "file");
    if (!file) return ff__ld_fail(ld, node, "missing attribute 'file'");
    int rc = ff__ld_mesh(ld, node, file, &m->mesh);
    xmlFree(file);
    if (rc) return -1;
    int textures = 0, colors = 0;
    LD_EACH(ld, c, node) {
        if (ff__ld_is(c, "texture")) {
            if (textures++) return ff__ld_fail(ld, c, "a second <texture> in one model");
            char *tf = ff__ld_attr(c, "file");
            if (!tf) return ff__ld_fail(ld, c, "missing attribute 'file'");
            rc = ff__ld_texture(ld, c, tf, &m->texture);
            xmlFree(tf);
            if (rc) return -1;
        } else if (ff__ld_is(c, "color") || ff__ld_is(c, "colour")) {
            if (colors++) return ff__ld_fail(ld, c, "a second <color> in one model");
            if (read_color(ld, c, &m->material)) return -1;
        } else {
            return ff__ld_unexpected(ld, c, "model");
        }
    }
    return 0;
}

static int read_transform(loader *ld, const xmlNode *node, ff_group *g)
{
    static const char *rot_axis[3] = { "x", "y", "z" };
    static const char *k_rotate[] = { "angle", "time", "x", "y", "z", NULL };
    static const char *k_translate[] = { "x", "y", "z", "time", "align", "draw", NULL };
    static const char *k_scale[] = { "x", "y", "z", NULL };
    LD_EACH(ld, c, node) {
        ff_transform *t = ff__ld_push(ld, (void **)&g->transforms, &g->transform_count, sizeof *t);
        if (!t) return -1;
        int rc;
        if (ff__ld_is(c, "translate")) {
            ff__ld_known_attrs(ld, c, k_translate);
            rc = ff__ld_translate(ld, c, t);
        } else if (ff__ld_is(c, "rotate")) {
            ff__ld_known_attrs(ld, c, k_rotate);
            rc = ff__ld_rotate(ld, c, rot_axis, t);
        } else if (ff__ld_is(c, "scale")) {
            ff__ld_known_attrs(ld, c, k_scale);
            rc = ff__ld_scale(ld, c, t);
        } else {
            g->transform_count--;
            return ff__ld_unexpected(ld, c, "transform");
        }
        if (rc) return -1;
    }
    return ff__ld_one_of_each(ld, g);
}

static int read_group(loader *ld, const xmlNode *node, ff_group *g)
{
    static const char *known[] = { "name", "nome", "a", NULL };
    ff__ld_known_attrs(ld, node, known);
    g->line = xmlGetLineNo(node);
    for (int i = 0; known[i] && !g->name; i++) g->name = ff__ld_attr(node, known[i]);
    if (g->name) {                  /* xmlFree'd strings are not ours to keep */
        char *copy = strdup(g->name);
        xmlFree(g->name);
        g->name = copy;
    }
    int transforms = 0;
    LD_EACH(ld, c, node) {
        if (ff__ld_is(c, "transform")) {
            if (transforms++) return ff__ld_fail(ld, c, "a second <transform> in one group");
            if (g->model_count || g->child_count)
                ff__ld_warn(ld, c, "<transform> after models or groups still applies to all of them");
            if (read_transform(ld, c, g)) return -1;
        } else if (ff__ld_is(c, "models")) {
            LD_EACH(ld, m, c) {
                if (!ff__ld_is(m, "model")) return ff__ld_unexpected(ld, m, "models");
                if (read_model(ld, m, g)) return -1;
            }
        } else if (ff__ld_is(c, "group")) {
            ff_group *child = ff__ld_push(ld, (void **)&g->children, &g->child_count, sizeof *child);
            if (!child || ff__ld_enter_group(ld, c) || read_group(ld, c, child)) return -1;
            ld->depth--;
        } else {
            return ff__ld_unexpected(ld, c, "group");
        }
    }
    return 0;
}

static int vec3(loader *ld, const xmlNode *node, double out[3], int required)
{
    static const char *known[] = { "x", "y", "z", NULL };
    ff__ld_known_attrs(ld, node, known);
    for (int k = 0; k < 3; k++)
        if (ff__ld_number1(ld, node, known[k], required, out[k], &out[k])) return -1;
    return 0;
}

static int read_camera(loader *ld, const xmlNode *node)
{
    ff_camera_desc *cam = &ld->scene->camera;
    int have_pos = 0, have_at = 0;
    LD_EACH(ld, c, node) {
        if (ff__ld_is(c, "position")) {
            if (vec3(ld, c, cam->position, 1)) return -1;
            have_pos = 1;
        } else if (ff__ld_is(c, "lookAt")) {
            if (vec3(ld, c, cam->look_at, 1)) return -1;
            have_at = 1;
        } else if (ff__ld_is(c, "up")) {
            if (vec3(ld, c, cam->up, 1)) return -1;
        } else if (ff__ld_is(c, "projection")) {
            static const char *known[] = { "fov", "near", "far", NULL };
            ff__ld_known_attrs(ld, c, known);
            if (ff__ld_number1(ld, c, "fov", 0, 60, &cam->fov) ||
                ff__ld_number1(ld, c, "near", 0, 1, &cam->znear) ||
                ff__ld_number1(ld, c, "far", 0, 1000, &cam->zfar)) return -1;
            if (!(cam->fov > 0 && cam->fov < 180))
                return ff__ld_fail(ld, c, "fov must be between 0 and 180 degrees, got %g", cam->fov);
            if (!(cam->znear > 0 && cam->zfar > cam->znear))
                return ff__ld_fail(ld, c, "need 0 < near < far, got near %g, far %g", cam->znear,
                               cam->zfar);
        } else {
            return ff__ld_unexpected(ld, c, "camera");
        }
    }
    if (!have_pos) return ff__ld_fail(ld, node, "missing <position>");
    if (!have_at) return ff__ld_fail(ld, node, "missing <lookAt>");
    /* gluLookAt needs a view direction and an up vector not along it; without
    ** them its matrix has zero rows and the frame shows nothing. Such a
    ** camera is legal GL, so it is drawn as GL would, with a warning. */
    double d[3], side[3];
    for (int k = 0; k < 3; k++) d[k] = (double)cam->look_at[k] - cam->position[k];
    side[0] = d[1] * cam->up[2] - d[2] * cam->up[1];
    side[1] = d[2] * cam->up[0] - d[0] * cam->up[2];
    side[2] = d[0] * cam->up[1] - d[1] * cam->up[0];
    if (d[0] == 0 && d[1] == 0 && d[2] == 0)
        ff__ld_warn(ld, node, "the camera's position and lookAt are the same point: no view direction");
    else if (side[0] == 0 && side[1] == 0 && side[2] == 0)
        ff__ld_warn(ld, node, "the camera's up vector is zero or along its view direction");
    ld->scene->has_camera = 1;
    return 0;
}

static int read_light(loader *ld, const xmlNode *node, ff_light_desc *l)
{
    static const char *known[] = { "type", "posx", "posy", "posz", "dirx", "diry", "dirz",
                                   "cutoff", "exponent", "intensity", NULL };
    ff__ld_known_attrs(ld, node, known);
    ff__ld_light_defaults(l);
    l->line = xmlGetLineNo(node);
    if (ff__ld_light_type(ld, node, l, "point, directional or spot")) return -1;
    const int pos = l->kind != FF_LIGHT_DIRECTIONAL, dir = l->kind != FF_LIGHT_POINT;
    static const char *p[3] = { "posx", "posy", "posz" }, *d[3] = { "dirx", "diry", "dirz" };
    double v;
    for (int k = 0; k < 3; k++) {
        if (pos) {
            if (ff__ld_number1(ld, node, p[k], 1, 0, &v)) return -1;
            l->position[k] = (float)v;
        }
        if (dir) {
            if (ff__ld_number1(ld, node, d[k], 1, 0, &v)) return -1;
            l->direction[k] = (float)v;
        }
    }
    if (dir && !l->direction[0] && !l->direction[1] && !l->direction[2])
        return ff__ld_fail(ld, node, "the light's direction is zero");
    if (l->kind == FF_LIGHT_SPOT && ff__ld_spot(ld, node, l)) return -1;
    if (ff__ld_number1(ld, node, "intensity", 0, 1, &v)) return -1;
    if (v < 0) return ff__ld_fail(ld, node, "intensity must not be negative, got %g", v);
    for (int k = 0; k < 3; k++) l->diffuse[k] = l->specular[k] = (float)v;
    return 0;
}

int ff__ld_read_world(loader *ld, const xmlNode *root)
{
    ff_scene *s = ld->scene;
    ff_camera_desc *cam = &s->camera;
    cam->up[1] = 1;
    cam->fov = 60;
    cam->znear = 1;
    cam->zfar = 1000;
    int windows = 0, cameras = 0;
    LD_EACH(ld, c, root) {
        if (ff__ld_is(c, "window")) {
            if (windows++) return ff__ld_fail(ld, c, "a second <window>");
            static const char *known[] = { "width", "height", NULL };
            ff__ld_known_attrs(ld, c, known);
            double w, h;
            if (ff__ld_number1(ld, c, "width", 1, 0, &w) || ff__ld_number1(ld, c, "height", 1, 0, &h))
                return -1;
            /* The range first: converting a huge double to int is undefined
            ** (a fuzzed input found the order that was here). */
            if (!(w >= 1 && h >= 1 && w <= FF_MAX_SIZE && h <= FF_MAX_SIZE) || w != (int)w || h != (int)h)
                return ff__ld_fail(ld, c, "window size %gx%g is not whole numbers from 1 to %d", w, h,
                               FF_MAX_SIZE);
            if (w * h > FF_MAX_PIXELS)
                return ff__ld_fail(ld, c, "window size %gx%g is %.0f pixels; the limit is %d", w, h,
                               w * h, FF_MAX_PIXELS);
            s->width = (int)w;
            s->height = (int)h;
        } else if (ff__ld_is(c, "camera")) {
            if (cameras++) return ff__ld_fail(ld, c, "a second <camera>");
            if (read_camera(ld, c)) return -1;
        } else if (ff__ld_is(c, "lights")) {
            LD_EACH(ld, l, c) {
                if (!ff__ld_is(l, "light")) return ff__ld_unexpected(ld, l, "lights");
                if (ff__ld_light_slot(ld, l)) return -1;
                ff_light_desc *d = ff__ld_push(ld, (void **)&s->lights, &s->light_count, sizeof *d);
                if (!d || read_light(ld, l, d)) return -1;
            }
        } else if (ff__ld_is(c, "group")) {
            ff_group *g = ff__ld_push(ld, (void **)&s->root.children, &s->root.child_count, sizeof *g);
            /* A group at the top counts as one level too: it is a push. */
            if (!g || ff__ld_enter_group(ld, c) || read_group(ld, c, g)) return -1;
            ld->depth--;
        } else if (ff__ld_is(c, "eixos") || ff__ld_is(c, "axes")) {
            int on;
            if (ff__ld_bool(ld, c, "value", 1, &on)) return -1;
            s->axes = on;
        } else if (ff__ld_is(c, "skybox")) {
            char *tf = ff__ld_attr(c, "texture");
            if (!tf) return ff__ld_fail(ld, c, "missing attribute 'texture'");
            int rc = ff__ld_texture(ld, c, tf, &s->skybox_texture);
            xmlFree(tf);
            if (rc) return -1;
        } else {
            return ff__ld_unexpected(ld, c, "world");
        }
    }
    return 0;
}
