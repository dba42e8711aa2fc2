/*
** scene.c: a loaded scene's memory, and its counts (ff_scene.h).
*/
#include "ff_scene.h"

#include <stdlib.h>
#include <string.h>

static void free_group(ff_group *g)
{
    for (size_t i = 0; i < g->transform_count; i++) free(g->transforms[i].points);
    free(g->transforms);
    free(g->models);
    for (size_t i = 0; i < g->child_count; i++) free_group(&g->children[i]);
    free(g->children);
    free(g->lights);
    free(g->name);
}

void ff_scene_free(ff_scene *s)
{
    free_group(&s->root);
    free(s->lights);
    for (size_t i = 0; i < s->mesh_count; i++) {
        ff_mesh_free(&s->meshes[i]);
        free(s->mesh_paths[i]);
    }
    free(s->meshes);
    free(s->mesh_paths);
    for (size_t i = 0; i < s->texture_count; i++) {
        free(s->textures[i].rgba);
        free(s->textures[i].path);
    }
    free(s->textures);
    for (size_t i = 0; i < s->warning_count; i++) free(s->warnings[i]);
    free(s->warnings);
    free(s->path);
    memset(s, 0, sizeof *s);
}

static void count_group(const ff_scene *s, const ff_group *g, size_t *models, size_t *tris)
{
    for (size_t i = 0; i < g->model_count; i++) {
        (*models)++;
        *tris += s->meshes[g->models[i].mesh].count / 3;
    }
    for (size_t i = 0; i < g->child_count; i++) count_group(s, &g->children[i], models, tris);
}

void ff_scene_count(const ff_scene *s, size_t *models, size_t *triangles)
{
    *models = *triangles = 0;
    count_group(s, &s->root, models, triangles);
}
