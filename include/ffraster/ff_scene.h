/*
** ff_scene.h: scenes of the assignment's engine, in both XML dialects, and
** drawing them at a time t through any ff_gl (doc/scene-contract.md §2 to §6).
**
** Loading parses the XML (libxml2, no network, no DTD) into plain structs,
** loads each `.3d` model and each texture once however often it is used,
** and validates as it goes: every error names the file, the line and the
** element, e.g.
**     "solar.xml:42: <rotate>: attribute 'time' must be positive, got 0".
** Unknown attributes are warnings, kept in ff_scene.warnings for the caller.
**
** Drawing is a pure function of the time t: the same scene at the same t
** issues the same calls, whether the frame is rendered alone or in a
** sequence (timed transforms: section 4 of the contract).
*/
#ifndef FF_SCENE_H
#define FF_SCENE_H

#include <stddef.h>
#include <stdint.h>
#include "ff_error.h"
#include "ff_gl.h"
#include "ff_mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { FF_DIALECT_WORLD, FF_DIALECT_SCENE } ff_dialect;

typedef enum {
    FF_XF_TRANSLATE,        /* v[0..2] */
    FF_XF_ROTATE,           /* v[0] degrees, v[1..3] axis */
    FF_XF_SCALE,            /* v[0..2] */
    FF_XF_TIMED_ROTATE,     /* period, v[1..3] axis: 360 fmod(t, T) / T degrees */
    FF_XF_CURVE             /* period, points: closed Catmull-Rom loop, optional align */
} ff_xf_kind;

typedef struct ff_transform {
    ff_xf_kind kind;
    float v[4];
    double period;          /* seconds, timed kinds only */
    int align, draw_path;   /* curve only */
    size_t point_count;     /* curve only, >= 4 */
    float *points;          /* 3 * point_count */
    long line;
} ff_transform;

typedef struct ff_material_desc {
    float diffuse[4], ambient[4], specular[4], emission[4];
    float shininess;
} ff_material_desc;

typedef struct ff_model {
    size_t mesh;            /* index into ff_scene.meshes */
    long texture;           /* index into ff_scene.textures, or -1 */
    ff_material_desc material;
    long line;
} ff_model;

typedef enum { FF_LIGHT_POINT, FF_LIGHT_DIRECTIONAL, FF_LIGHT_SPOT } ff_light_kind;

typedef struct ff_light_desc {
    ff_light_kind kind;
    float position[3], direction[3];
    float cutoff, exponent;
    float ambient[4], diffuse[4], specular[4];
    float attenuation[3];
    long line;
} ff_light_desc;

typedef struct ff_group {
    char *name;                     /* from a name-like attribute, or NULL */
    ff_transform *transforms;
    size_t transform_count;
    ff_model *models;
    size_t model_count;
    struct ff_group *children;
    size_t child_count;
    ff_light_desc *lights;          /* lights declared inside the group (older dialect) */
    size_t light_count;
    int has_color;                  /* older dialect <color>/<colour>: unlit colour */
    float color[4];
    long line;
} ff_group;

typedef struct ff_camera_desc {
    double position[3], look_at[3], up[3];
    double fov, znear, zfar;
} ff_camera_desc;

typedef struct ff_texture_image {
    int width, height;
    uint8_t *rgba;                  /* rows bottom (t = 0) to top, as uploaded */
    char *path;
} ff_texture_image;

typedef struct ff_scene {
    char *path;                     /* the scene file as given */
    ff_dialect dialect;
    int width, height;              /* <window>, or 0 */
    int has_camera;
    ff_camera_desc camera;          /* defaults filled in */
    ff_light_desc *lights;          /* top-level <lights> */
    size_t light_count;
    ff_group root;                  /* the scene itself as a group (no transforms) */
    int axes;                       /* -1 unset, else the file's own axes switch (<eixos>) */
    long skybox_texture;            /* index into textures, or -1 */
    ff_mesh *meshes;
    char **mesh_paths;
    size_t mesh_count;
    ff_texture_image *textures;
    size_t texture_count;
    char **warnings;
    size_t warning_count;
} ff_scene;

/* What one scene may make the loader hold, at most, unless its options say
** otherwise (for trusted inputs): the decoded texels of all its textures
** (4 bytes each: 1 GiB) and the vertices of all its models (up to 32 bytes
** each). A file named twice, under any spelling, is read and counted once. */
#define FF_SCENE_MAX_TEXELS ((uint64_t)1 << 28)
/* The largest scene file read: the largest real one is tens of KB. */
#define FF_SCENE_MAX_FILE (64 << 20)
#define FF_SCENE_MAX_VERTICES ((uint64_t)100000000)

typedef struct ff_load_options {
    int lenient;                    /* libxml2's recovery for files that are not well-formed */
    const char *search_dir;         /* another folder to look for models and textures, or NULL */
    const char *const *search_dirs; /* more of them, looked in after search_dir, in order */
    size_t search_count;
    uint64_t max_texels;            /* 0: FF_SCENE_MAX_TEXELS */
    uint64_t max_vertices;          /* 0: FF_SCENE_MAX_VERTICES */
    /* For scenes nobody checked: models and textures are read only from
    ** the scene's folder and the search folders, below them: no absolute
    ** names, no "..", no symbolic link that leads out. */
    int sandbox;
} ff_load_options;

/* The most lights a scene may declare: ff.h's FF_MAX_LIGHTS. */

int ff_scene_load(ff_scene *scene, const char *path, const ff_load_options *opt, ff_error *err);
/* The same from a buffer (path is used for messages and to resolve files). */
int ff_scene_load_buffer(ff_scene *scene, const char *data, size_t size, const char *path,
                         const ff_load_options *opt, ff_error *err);
void ff_scene_free(ff_scene *scene);

/* Counts what a frame draws: models and triangles (for -v). */
void ff_scene_count(const ff_scene *scene, size_t *models, size_t *triangles);

/* ---- drawing ------------------------------------------------------------ */

typedef struct ff_frame {
    double time;
    int width, height;
    ff_camera_desc camera;          /* what to use; see ff_scene_default_camera */
    int axes, wireframe;
    float background[3];
} ff_frame;

/* The scene's camera if it has one, else one that frames every model at
** time t from a three-quarter view above (the whole bounding sphere in view). */
void ff_scene_default_camera(const ff_scene *scene, double t, double aspect,
                             ff_camera_desc *cam);

/* The textures of a scene uploaded to one backend: ids[i] for texture i. */
typedef struct ff_scene_textures {
    unsigned *ids;
    size_t count;
} ff_scene_textures;

int ff_scene_upload(const ff_scene *scene, const ff_gl *gl, ff_scene_textures *tex,
                    ff_error *err);
void ff_scene_textures_free(ff_scene_textures *tex);

/* Draws one frame: the state of doc/scene-contract.md §2, the camera, the
** lights, the groups, and the optional overlays of section 9. */
void ff_scene_draw(const ff_scene *scene, const ff_gl *gl, const ff_scene_textures *tex,
                   const ff_frame *frame);

/* ---- animation (section 4), exposed for tests ---------------------------- */

/* Position and derivative (per unit of the global parameter gt in [0,1)) on
** the closed Catmull-Rom loop through n points. */
void ff_catmull_rom(const float *points, size_t n, double gt, double pos[3], double deriv[3]);
/* The align rotation for tangent d: columns X = norm(d), Z = norm(X x (0,1,0)),
** Y = norm(Z x X), as a column-major 4x4. Returns 0 (identity) where the
** tangent is zero or vertical. */
int ff_align_matrix(const double d[3], float m[16]);
/* The rotation angle in degrees of a timed rotate at time t. */
double ff_timed_angle(double period, double t);

#ifdef __cplusplus
}
#endif

#endif
