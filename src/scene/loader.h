/*
** loader.h: what the two dialect readers share (internal to src/scene/).
**
** The files: loader.c parses the XML and picks the dialect; ld_world.c
** (root <world>) and ld_scene.c (root <scene>) read one dialect each;
** ld_read.c has the helpers for elements, attributes, numbers, lights and
** transforms; ld_files.c finds and loads the models and textures; scene.c
** frees a scene. Internal names start with ff__ld_; the public API is
** ff_scene.h's.
**
** Every message has the form "FILE:LINE: <element>: what is wrong". Element
** and attribute names are matched without regard to case, as the files in
** the wild spell them every way (posx/posX, x/X, True/true).
*/
#ifndef FF_SCENE_LOADER_H
#define FF_SCENE_LOADER_H

#include <stdint.h>
#include <libxml/tree.h>
#include "ff_scene.h"

/* A file by what it is, not by its name (device and inode). */
typedef struct ld_file_id {
    unsigned long long dev, ino;
} ld_file_id;

typedef struct loader {
    ff_scene *scene;
    const char *path;               /* the scene file, for messages */
    char *dir;                      /* its folder, "" for the current one */
    const ff_load_options *opt;
    ff_error *err;
    size_t total_lights;
    int depth;                      /* of the group being read */
    ld_file_id *mesh_ids, *texture_ids;     /* beside the scene's meshes and textures */
    uint64_t texels, vertices;      /* held so far, against the options' budget */
    size_t missing_count;           /* files named that are not there, all reported at the end */
    char first_missing[1024], looked[1024], missing_list[1024];
} loader;

/* Groups may nest this deep: each level is a glPushMatrix, and the matrix
** stack holds FF_MATRIX_STACK_DEPTH (a few are left for the frame itself). */
#define FF_MAX_GROUP_DEPTH (FF_MATRIX_STACK_DEPTH - 4)

/* Enters a nested group: fails past FF_MAX_GROUP_DEPTH. */
int ff__ld_enter_group(loader *ld, const xmlNode *node);

int ff__ld_fail(loader *ld, const xmlNode *node, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void ff__ld_warn(loader *ld, const xmlNode *node, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Adds a warning already formatted (one line). */
void ff__ld_note(loader *ld, const char *message);

/* Is node an element called name (any case)? */
int ff__ld_is(const xmlNode *node, const char *name);
/* The next element child from `from` on (NULL at the end); text other than
** white space is warned about. */
const xmlNode *ff__ld_next(loader *ld, const xmlNode *from);
#define LD_EACH(ld, child, parent) \
    for (const xmlNode *child = ff__ld_next(ld, (parent)->children); child; \
         child = ff__ld_next(ld, child->next))

/* The value of attribute `name` (any case), or NULL; freed by the caller
** with xmlFree. */
char *ff__ld_attr(const xmlNode *node, const char *name);
int ff__ld_has(const xmlNode *node, const char *name);

/* Number attributes. The first of the names present is read; if none is,
** *out = def, or an error when required. Values must be finite numbers,
** all of the attribute (spaces around are allowed). */
int ff__ld_number(loader *ld, const xmlNode *node, const char *const *names, int required,
              double def, double *out);
int ff__ld_number1(loader *ld, const xmlNode *node, const char *name, int required, double def,
               double *out);
/* A yes/no attribute: true/false, yes/no, 1/0, any case. */
int ff__ld_bool(loader *ld, const xmlNode *node, const char *name, int def, int *out);

/* Fails on an element that has no place inside <parent>, suggesting the
** element name it is closest to. */
int ff__ld_unexpected(loader *ld, const xmlNode *node, const char *parent);

/* Warns about each attribute of node not in the NULL-terminated list
** (suggesting the closest one). */
void ff__ld_known_attrs(loader *ld, const xmlNode *node, const char *const *known);

/* Loads (once) the model or texture that `file` names, resolved against the
** scene's folder, then as given, then the search folder. */
int ff__ld_mesh(loader *ld, const xmlNode *node, const char *file, size_t *index);
int ff__ld_texture(loader *ld, const xmlNode *node, const char *file, long *index);

/* A spot light's cutoff (required, 0 to 90) and exponent (default 0, 0 to
** 128), the same in both dialects. */
int ff__ld_spot(loader *ld, const xmlNode *node, ff_light_desc *l);

/* Adds a light, counting against FF_MAX_LIGHTS. */
int ff__ld_light_slot(loader *ld, const xmlNode *node);

/* Appends to a growing array (element size sz); returns the new element. */
void *ff__ld_push(loader *ld, void **array, size_t *count, size_t sz);

/* Reads a light's type attribute (point, directional, spot or spotlight, any
** case); `spelling` is the dialect's way of writing them, for the message. */
int ff__ld_light_type(loader *ld, const xmlNode *node, ff_light_desc *l, const char *spelling);

/* A light's defaults from the contract: ambient 0, diffuse 1, specular 1,
** attenuation (1,0,0), cutoff 180 (no spot), exponent 0. */
void ff__ld_light_defaults(ff_light_desc *l);
/* Reads the transforms of a group: one of each kind at most. */
int ff__ld_rotate(loader *ld, const xmlNode *node, const char *const axis[3], ff_transform *t);
int ff__ld_translate(loader *ld, const xmlNode *node, ff_transform *t);
int ff__ld_scale(loader *ld, const xmlNode *node, ff_transform *t);
/* Checks that a group has at most one transform of each kind. */
int ff__ld_one_of_each(loader *ld, const ff_group *g);

int ff__ld_read_world(loader *ld, const xmlNode *root);
int ff__ld_read_scene(loader *ld, const xmlNode *root);

#endif
