/*
** light.h: the GL lighting equation, per vertex (light.c; doc/pipeline.md §2).
*/
#ifndef FF_PIPELINE_LIGHT_H
#define FF_PIPELINE_LIGHT_H

#include "stages.h"

/* A light's GL state, as the context keeps it (state.c). */
typedef struct ff_light_state {
    int enabled;
    float ambient[4], diffuse[4], specular[4];
    float position[4];          /* eye coordinates (MV * P at ff_light time) */
    float spot_direction[3];    /* eye coordinates (M3 * d) */
    float spot_exponent, spot_cutoff;
    float attenuation[3];       /* constant, linear, quadratic */
} ff_light_state;

typedef struct ff_material_state {
    float ambient[4], diffuse[4], specular[4], emission[4];
    float shininess;
} ff_material_state;

/* A light as the lighting equation uses it, with what is the same for every
** vertex worked out once per draw call (the same arithmetic, the same bits). */
typedef struct ff_light_prep {
    int positional;             /* w != 0 */
    float position[3];          /* eye space, divided by w (positional) */
    float direction[3];         /* unit vector towards the light (directional) */
    int spot;                   /* cutoff != 180 */
    float spot_dir[3];          /* unit spot direction */
    float cos_cutoff, spot_exponent;
    float attenuation[3];
    float ambient[4], diffuse[4], specular[4];
    int specular_lit;           /* some material x light specular product != 0 */
} ff_light_prep;

/* Everything the lighting of one draw call needs, made once. */
typedef struct ff_lighting {
    ff_material_state material;
    float light_model_ambient[4];
    int light_count;            /* enabled lights, in index order */
    ff_light_prep light[FF_MAX_LIGHTS];
} ff_lighting;

/* Prepares the enabled ones of lights[0..FF_MAX_LIGHTS) with the material
** and the light model's ambient colour. */
void ff__light_prepare(const ff_light_state lights[FF_MAX_LIGHTS], const ff_material_state *material,
                      const float model_ambient[4], ff_lighting *out);

/* The GL lighting equation (doc/pipeline.md §2) at eye position `eye` with unit (or, with
** normalisation off, as-transformed) normal `n`; writes clamped RGBA. */
void ff__light_vertex(const ff_lighting *lit, const float eye[3], const float n[3], float rgba[4]);

#endif
