/*
** ld_scene.c: the older dialect, root <scene> (doc/scene-contract.md §6).
**
**   <scene>
**     <lights> <light type="POINT|DIRECTIONAL|SPOT" posX posY posZ dirX ... /> </lights>
**     <group> <translate X Y Z/> or <translate time> <point X Y Z/>... </translate>
**             <rotate angle|time axisX axisY axisZ/> <scale X Y Z/> <color R G B/>
**             <models> <model file texture diffR.. ambR.. specR.. emiR.. shininess/> </models>
**             <group> ... </group> </group>
**   </scene>
**
** Phase-1 files put <model> (or <models>) straight under <scene>. Colour
** components are 0 to 1; a colour group given in the file replaces GL's
** default whole, its missing components 0. Students' spellings read too:
** ambiR/emisR/shine on models, X/Y/Z for a light's position, diff/amb/spec
** colours on lights, <lights> inside groups (placed by the group's
** transforms), <colour> for <color>, name/nome/a on groups.
*/
#define _POSIX_C_SOURCE 200809L
#include "loader.h"

#include <stdlib.h>
#include <string.h>

/* Reads a colour group from attributes prefix+R/G/B, for each prefix given;
** *given says whether any was present. */
static int rgb_attrs(loader *ld, const xmlNode *node, const char *const *prefixes, float out[4],
                     int *given)
{
    *given = 0;
    for (int p = 0; prefixes[p] && !*given; p++) {
        char names[3][32];
        const char *ch = "RGB";
        for (int k = 0; k < 3; k++) {
            snprintf(names[k], sizeof names[k], "%s%c", prefixes[p], ch[k]);
            *given |= ff__ld_has(node, names[k]);
        }
        if (!*given) continue;
        for (int k = 0; k < 3; k++) {
            double v;
            if (ff__ld_number1(ld, node, names[k], 0, 0, &v)) return -1;
            out[k] = (float)v;
        }
        out[3] = 1;
    }
    return 0;
}

static int read_model(loader *ld, const xmlNode *node, ff_group *g)
{
    static const char *known[] = { "file", "texture", "diffR", "diffG", "diffB", "ambR", "ambG",
                                   "ambB", "ambiR", "ambiG", "ambiB", "specR", "specG", "specB",
                                   "emiR", "emiG", "emiB", "emisR", "emisG", "emisB", "shininess",
                                   "shine", NULL };
    ff__ld_known_attrs(ld, node, known);
    ff_model *m = ff__ld_push(ld, (void **)&g->models, &g->model_count, sizeof *m);
    if (!m) return -1;
    m->line = xmlGetLineNo(node);
    m->texture = -1;
    /* GL's defaults. */
    ff_material_desc *mat = &m->material;
    for (int k = 0; k < 3; k++) {
        mat->ambient[k] = 0.2f;
        mat->diffuse[k] = 0.8f;
    }
    mat->ambient[3] = mat->diffuse[3] = mat->specular[3] = mat->emission[3] = 1;
    char *file = ff__ld_attr(node, "file");
    if (!file) return ff__ld_fail(ld, node, "missing attribute 'file'");
    int rc = ff__ld_mesh(ld, node, file, &m->mesh);
    xmlFree(file);
    if (rc) return -1;
    char *tex = ff__ld_attr(node, "texture");
    if (tex) {
        rc = ff__ld_texture(ld, node, tex, &m->texture);
        xmlFree(tex);
        if (rc) return -1;
    }
    static const char *diff[] = { "diff", NULL }, *amb[] = { "amb", "ambi", NULL };
    static const char *spec[] = { "spec", NULL }, *emi[] = { "emi", "emis", NULL };
    int given;
    if (rgb_attrs(ld, node, diff, mat->diffuse, &given) || rgb_attrs(ld, node, amb, mat->ambient, &given) ||
        rgb_attrs(ld, node, spec, mat->specular, &given) || rgb_attrs(ld, node, emi, mat->emission, &given))
        return -1;
    static const char *shin[] = { "shininess", "shine", NULL };
    double sh;
    if (ff__ld_number(ld, node, shin, 0, 0, &sh)) return -1;
    if (sh < 0 || sh > 128)
        ff__ld_warn(ld, node, "shininess %g is outside 0 to 128; GL ignores it (kept 0)", sh);
    else
        mat->shininess = (float)sh;
    LD_EACH(ld, c, node) return ff__ld_unexpected(ld, c, "model");
    return 0;
}

static int read_models(loader *ld, const xmlNode *node, ff_group *g)
{
    LD_EACH(ld, m, node) {
        if (!ff__ld_is(m, "model")) return ff__ld_unexpected(ld, m, "models");
        if (read_model(ld, m, g)) return -1;
    }
    return 0;
}

static int read_light(loader *ld, const xmlNode *node, ff_light_desc *l)
{
    static const char *known[] = { "type", "posX", "posY", "posZ", "X", "Y", "Z", "dirX", "dirY",
                                   "dirZ", "cutoff", "exponent", "diffR", "diffG", "diffB",
                                   "ambR", "ambG", "ambB", "specR", "specG", "specB", NULL };
    ff__ld_known_attrs(ld, node, known);
    ff__ld_light_defaults(l);
    l->line = xmlGetLineNo(node);
    if (ff__ld_light_type(ld, node, l, "POINT, DIRECTIONAL or SPOT")) return -1;
    static const char *px[] = { "posX", "X", NULL }, *py[] = { "posY", "Y", NULL },
                      *pz[] = { "posZ", "Z", NULL };
    static const char *dx[] = { "dirX", NULL }, *dy[] = { "dirY", NULL }, *dz[] = { "dirZ", NULL };
    const char *const *pos[3] = { px, py, pz }, *const *dir[3] = { dx, dy, dz };
    double v;
    for (int k = 0; k < 3; k++) {
        /* Missing components are 0, as the dialect's other vectors. */
        if (ff__ld_number(ld, node, pos[k], 0, 0, &v)) return -1;
        l->position[k] = (float)v;
        if (ff__ld_number(ld, node, dir[k], 0, 0, &v)) return -1;
        l->direction[k] = (float)v;
    }
    if (l->kind != FF_LIGHT_POINT && !l->direction[0] && !l->direction[1] && !l->direction[2])
        return ff__ld_fail(ld, node, "the light's direction is zero (dirX, dirY, dirZ)");
    if (l->kind == FF_LIGHT_SPOT && ff__ld_spot(ld, node, l)) return -1;
    static const char *diff[] = { "diff", NULL }, *amb[] = { "amb", NULL }, *spec[] = { "spec", NULL };
    int given;
    if (rgb_attrs(ld, node, diff, l->diffuse, &given) || rgb_attrs(ld, node, amb, l->ambient, &given) ||
        rgb_attrs(ld, node, spec, l->specular, &given))
        return -1;
    return 0;
}

static int read_lights(loader *ld, const xmlNode *node, ff_light_desc **list, size_t *count)
{
    LD_EACH(ld, l, node) {
        if (!ff__ld_is(l, "light")) return ff__ld_unexpected(ld, l, "lights");
        if (ff__ld_light_slot(ld, l)) return -1;
        ff_light_desc *d = ff__ld_push(ld, (void **)list, count, sizeof *d);
        if (!d || read_light(ld, l, d)) return -1;
    }
    return 0;
}

static int read_group(loader *ld, const xmlNode *node, ff_group *g)
{
    static const char *known[] = { "name", "nome", "a", NULL };
    static const char *axis[3] = { "axisX", "axisY", "axisZ" };
    static const char *k_rotate[] = { "angle", "time", "axisX", "axisY", "axisZ", "x", "y", "z", NULL };
    static const char *k_translate[] = { "X", "Y", "Z", "time", "align", "draw", NULL };
    static const char *k_scale[] = { "X", "Y", "Z", NULL };
    static const char *k_color[] = { "R", "G", "B", NULL };
    ff__ld_known_attrs(ld, node, known);
    g->line = xmlGetLineNo(node);
    for (int i = 0; known[i] && !g->name; i++) {
        char *n = ff__ld_attr(node, known[i]);
        if (n) {
            g->name = strdup(n);
            xmlFree(n);
        }
    }
    int colors = 0;
    LD_EACH(ld, c, node) {
        int rc = 0;
        if (ff__ld_is(c, "translate") || ff__ld_is(c, "rotate") || ff__ld_is(c, "scale")) {
            ff_transform *t = ff__ld_push(ld, (void **)&g->transforms, &g->transform_count, sizeof *t);
            if (!t) return -1;
            if (ff__ld_is(c, "translate")) {
                ff__ld_known_attrs(ld, c, k_translate);
                rc = ff__ld_translate(ld, c, t);
            } else if (ff__ld_is(c, "rotate")) {
                ff__ld_known_attrs(ld, c, k_rotate);
                rc = ff__ld_rotate(ld, c, axis, t);
            } else {
                ff__ld_known_attrs(ld, c, k_scale);
                rc = ff__ld_scale(ld, c, t);
            }
        } else if (ff__ld_is(c, "color") || ff__ld_is(c, "colour")) {
            if (colors++) return ff__ld_fail(ld, c, "a second <%s> in one group", (const char *)c->name);
            ff__ld_known_attrs(ld, c, k_color);
            double v[3];
            for (int k = 0; k < 3; k++)
                if (ff__ld_number1(ld, c, k_color[k], 0, 0, &v[k])) return -1;
            /* 0 to 1 as the dialect says; files with components above 1 were
            ** written for 0 to 255. */
            const double scale = (v[0] > 1 || v[1] > 1 || v[2] > 1) ? 255 : 1;
            if (scale > 1) ff__ld_warn(ld, c, "colour components above 1: read as 0 to 255");
            for (int k = 0; k < 3; k++) g->color[k] = (float)(v[k] / scale);
            g->color[3] = 1;
            g->has_color = 1;
        } else if (ff__ld_is(c, "models")) {
            rc = read_models(ld, c, g);
        } else if (ff__ld_is(c, "model")) {
            rc = read_model(ld, c, g);
        } else if (ff__ld_is(c, "lights")) {
            rc = read_lights(ld, c, &g->lights, &g->light_count);
        } else if (ff__ld_is(c, "group")) {
            ff_group *child = ff__ld_push(ld, (void **)&g->children, &g->child_count, sizeof *child);
            rc = child && !ff__ld_enter_group(ld, c) ? read_group(ld, c, child) : -1;
            if (rc == 0) ld->depth--;
        } else {
            return ff__ld_unexpected(ld, c, "group");
        }
        if (rc) return -1;
    }
    return ff__ld_one_of_each(ld, g);
}

int ff__ld_read_scene(loader *ld, const xmlNode *root)
{
    ff_scene *s = ld->scene;
    LD_EACH(ld, c, root) {
        int rc;
        if (ff__ld_is(c, "lights")) {
            rc = read_lights(ld, c, &s->lights, &s->light_count);
        } else if (ff__ld_is(c, "group")) {
            ff_group *g = ff__ld_push(ld, (void **)&s->root.children, &s->root.child_count, sizeof *g);
            /* A group at the top counts as one level too: it is a push. */
            rc = g && !ff__ld_enter_group(ld, c) ? read_group(ld, c, g) : -1;
            if (rc == 0) ld->depth--;
        } else if (ff__ld_is(c, "model")) {
            rc = read_model(ld, c, &s->root);          /* phase-1 files */
        } else if (ff__ld_is(c, "models")) {
            rc = read_models(ld, c, &s->root);
        } else {
            return ff__ld_unexpected(ld, c, "scene");
        }
        if (rc) return -1;
    }
    return 0;
}
