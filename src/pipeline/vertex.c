/*
** vertex.c: the vertex stage. Object space to clip space, normals to eye
** space, per-vertex colour (doc/pipeline.md §1, §2).
**
** Mesa forms the product projection * modelview once per draw, in float,
** and transforms positions by it; lighting uses the eye-space position
** modelview * v. We do the same, so clip coordinates round as Mesa's do.
*/
#include "vertex.h"

#include <string.h>

void ff__vertex_prepare(ff_vertex_state *vs, const ff_mat4 *modelview, const ff_mat4 *projection)
{
    vs->modelview = *modelview;
    ff_mat4_mul(&vs->mvp, projection, &vs->modelview);
    if (vs->lighting) ff_mat4_normal_matrix(&vs->modelview, vs->normal_matrix);
}

void ff__vertex_position(const ff_vertex_state *vs, const float pos[3], float clip[4])
{
    const float p[4] = { pos[0], pos[1], pos[2], 1.0f };
    ff_mat4_apply(&vs->mvp, p, clip);
}

void ff__vertex_shade(const ff_vertex_state *vs, const float pos[3], const float *nrm,
                     const float *uv, ff_clipvert *out)
{
    out->tex[0] = uv ? uv[0] : 0.0f;
    out->tex[1] = uv ? uv[1] : 0.0f;
    if (!vs->lighting) {
        memcpy(out->color, vs->current_color, sizeof out->color);
        return;
    }
    const float p[4] = { pos[0], pos[1], pos[2], 1.0f };
    float eye[4];
    ff_mat4_apply(&vs->modelview, p, eye);
    /* GL's current normal is (0,0,1) for a model without normals. */
    static const float z_axis[3] = { 0, 0, 1 };
    const float *n = nrm ? nrm : z_axis;
    const float *N = vs->normal_matrix;
    float ne[3];
    for (int r = 0; r < 3; r++) ne[r] = N[r] * n[0] + N[3 + r] * n[1] + N[6 + r] * n[2];
    if (vs->normalize) {
        /* n * rsqrt(n.n): a zero normal gives NaN, as in GL (doc/pipeline.md §1). */
        const float inv = 1.0f / sqrtf(ne[0] * ne[0] + ne[1] * ne[1] + ne[2] * ne[2]);
        for (int r = 0; r < 3; r++) ne[r] *= inv;
    }
    /* Eye position as a point: divide by w (1 for every affine modelview). */
    float v[3] = { eye[0], eye[1], eye[2] };
    if (eye[3] != 1.0f && eye[3] != 0.0f)
        for (int r = 0; r < 3; r++) v[r] = eye[r] / eye[3];
    ff__light_vertex(&vs->lit, v, ne, out->color);
}

void ff__vertex_run(const ff_vertex_state *vs, const float pos[3], const float *nrm,
                   const float *uv, ff_clipvert *out)
{
    ff__vertex_position(vs, pos, out->clip);
    ff__vertex_shade(vs, pos, nrm, uv, out);
}
