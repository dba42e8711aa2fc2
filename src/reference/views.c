/*
** views.c: the views of the stages (see views.h). Each view is what the
** reference pipeline writes for a fragment in place of its colour, or, for
** depth and overdraw, a value per pixel turned into a colour when the frame
** is read back (the range is the frame's own, so the legend says it).
*/
#include "views.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *const names[] = { "none", "depth", "normals", "uv", "mip", "overdraw",
                                     "triangles", "ambient", "diffuse", "specular", "emission",
                                     "tiles" };

const char *ff_view_name(ff_view view)
{
    return (unsigned)view < sizeof names / sizeof names[0] ? names[view] : "none";
}

ff_view ff_view_of(const char *name)
{
    for (unsigned k = 0; k < sizeof names / sizeof names[0]; k++)
        if (!strcmp(name, names[k])) return (ff_view)k;
    return FF_VIEW_NONE;
}

/* ---- per vertex ---------------------------------------------------------------- */

ff_vertex_state ff__views_vertex_state(const ff__views *v, const ff_vertex_state *vs)
{
    ff_vertex_state out = *vs;
    /* The normals view needs the normal matrix, made once a draw call
    ** (the vertex stage makes it only when lighting). */
    if (v->view == FF_VIEW_NORMALS && !vs->lighting)
        ff_mat4_normal_matrix(&out.modelview, out.normal_matrix);      /* doc/pipeline.md §1 */
    if (!vs->lighting || v->view < FF_VIEW_AMBIENT) return out;
    /* One term of doc/pipeline.md §2 alone: the material's other colours
    ** (and the light model's ambient, which only the ambient term uses)
    ** set to 0, so the same equation gives that term. */
    ff_material_state *m = &out.lit.material;
    static const float zero[3] = { 0, 0, 0 };
    if (v->view != FF_VIEW_AMBIENT) memcpy(m->ambient, zero, sizeof zero);
    if (v->view != FF_VIEW_DIFFUSE) memcpy(m->diffuse, zero, sizeof zero);   /* (alpha kept) */
    if (v->view != FF_VIEW_SPECULAR) memcpy(m->specular, zero, sizeof zero);
    if (v->view != FF_VIEW_EMISSION) memcpy(m->emission, zero, sizeof zero);
    return out;
}

void ff__views_vertex(const ff__views *v, const ff_vertex_state *vs, const float *nrm,
                      ff_clipvert *out)
{
    if (v->view != FF_VIEW_NORMALS) return;
    static const float z_axis[3] = { 0, 0, 1 };
    const float *n = nrm ? nrm : z_axis;
    const float *N = vs->normal_matrix;     /* (ff__views_vertex_state) */
    float e[3];
    for (int r = 0; r < 3; r++) e[r] = N[r] * n[0] + N[3 + r] * n[1] + N[6 + r] * n[2];
    const float len = sqrtf(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    for (int r = 0; r < 3; r++) out->color[r] = len > 0 ? 0.5f * (e[r] / len) + 0.5f : 0.0f;
    out->color[3] = 1;
}

/* ---- per fragment ------------------------------------------------------------- */

/* A mipmap level's colour: red, orange, yellow, green, cyan, blue, violet, ... */
static const float level_colour[8][3] = {
    { 1, 0, 0 }, { 1, 0.5f, 0 }, { 1, 1, 0 }, { 0, 1, 0 },
    { 0, 1, 1 }, { 0, 0.3f, 1 }, { 0.6f, 0, 1 }, { 1, 1, 1 },
};

void ff__views_fragment(ff__views *v, const ff__view_fragment *f, float rgb[3])
{
    const size_t pixel = (size_t)f->fy * (size_t)v->width + (size_t)f->fx;
    switch (v->view) {
    case FF_VIEW_DEPTH:
        if (f->passed) v->value[pixel] = f->w;
        break;
    case FF_VIEW_OVERDRAW:
        v->value[pixel] += 1.0f;
        break;
    case FF_VIEW_UV:
        rgb[0] = f->s - floorf(f->s);
        rgb[1] = f->t - floorf(f->t);
        rgb[2] = 0;
        break;
    case FF_VIEW_MIP: {
        if (f->level_a < 0) {                       /* untextured */
            rgb[0] = rgb[1] = rgb[2] = 0.15f;
            break;
        }
        const float *a = level_colour[f->level_a < 7 ? f->level_a : 7];
        const float *b = level_colour[f->level_b < 0 ? (f->level_a < 7 ? f->level_a : 7)
                                                      : f->level_b < 7 ? f->level_b : 7];
        const float w = f->level_b < 0 ? 0.0f : (float)f->blend / 256.0f;
        for (int k = 0; k < 3; k++) rgb[k] = a[k] + (b[k] - a[k]) * w;
        break;
    }
    case FF_VIEW_TRIANGLES: {
        /* A colour from the draw call and triangle numbers, well spread. */
        uint32_t h = (uint32_t)v->draw_call * 0x9E3779B1u ^ (uint32_t)f->triangle * 0x85EBCA77u;
        h ^= h >> 15;
        h *= 0xC2B2AE3Du;
        h ^= h >> 13;
        for (int k = 0; k < 3; k++) rgb[k] = (float)(64 + (h >> (8 * k) & 191)) / 255.0f;
        break;
    }
    default:
        break;                                      /* the colour is the view (normals, terms) */
    }
}

/* ---- at the read-back -------------------------------------------------------- */

/* Fragments a pixel to a colour: none black, then blue, green, yellow,
** orange, red, and white for 6 or more. */
static const uint8_t overdraw_colour[7][3] = {
    { 0, 0, 0 }, { 30, 60, 200 }, { 40, 180, 60 }, { 230, 220, 40 },
    { 240, 140, 30 }, { 220, 30, 30 }, { 255, 255, 255 },
};

void ff__views_finish(ff__views *v, uint8_t *rgb)
{
    const size_t n = (size_t)v->width * (size_t)v->height;
    if (v->view == FF_VIEW_OVERDRAW) {
        v->lo = 0, v->hi = 0;
        for (size_t p = 0; p < n; p++) {
            const int c = (int)v->value[p];
            v->hi = (float)c > v->hi ? (float)c : v->hi;
            memcpy(rgb + 3 * p, overdraw_colour[c < 6 ? c : 6], 3);
        }
        return;
    }
    if (v->view != FF_VIEW_DEPTH) return;
    /* Linear in eye distance over the frame's own range: the nearest pixel
    ** white, the farthest dark grey, pixels never drawn black. */
    float lo = INFINITY, hi = 0;
    for (size_t p = 0; p < n; p++)
        if (v->value[p] > 0) {
            lo = v->value[p] < lo ? v->value[p] : lo;
            hi = v->value[p] > hi ? v->value[p] : hi;
        }
    v->lo = lo, v->hi = hi;
    for (size_t p = 0; p < n; p++) {
        const float d = v->value[p];
        const float shade = d > 0 ? (hi > lo ? 40.0f + 215.0f * (hi - d) / (hi - lo) : 255.0f) : 0.0f;
        const uint8_t g = (uint8_t)rintf(shade);
        rgb[3 * p] = rgb[3 * p + 1] = rgb[3 * p + 2] = g;
    }
}
