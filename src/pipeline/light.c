/*
** light.c: the GL 2.1 lighting equation, per vertex in eye space
** (GL §2.14.1; doc/pipeline.md §2). With local viewer off, one colour, one-sided:
**
**   c = e_m + a_m * a_lm + sum_i att_i * spot_i * (a_m * a_i
**                          + max(n.L_i, 0) * d_m * d_i
**                          + f_i * max(n.h_i, 0)^sh * s_m * s_i)
**
** L_i is the unit vector from the vertex to light i (or the light's own
** direction when w = 0); h_i = norm(L_i + (0,0,1)); f_i = 1 iff n.L_i > 0.
** Each channel is clamped to [0,1]; alpha is the diffuse alpha.
**
** Known deviation from Mesa: with shininess 0, 0^0 = 1 here as the
** specification says; Mesa computes (n.L)^(n.L) instead when the light is a
** spot or is attenuated (its ffvertex_prog.c), so such highlights are up to
** 20 % brighter here than in Mesa (doc/pipeline.md §2 "Mesa quirk").
*/
#include "light.h"
#include "ff_math.h"

#include <string.h>

static float dot3(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Normalises into out; returns the original length. */
static float normalize3(const float v[3], float out[3])
{
    float len = sqrtf(dot3(v, v));
    float inv = len > 0 ? 1.0f / len : 0.0f;
    for (int k = 0; k < 3; k++) out[k] = v[k] * inv;
    return len;
}

/* x^y for the spot and specular exponents, with 0^0 = 1. Computed in double
** and rounded once, so that it does not depend on a libm's powf. A whole
** exponent (the usual case; GL allows 0 to 128) is done by repeated
** squaring, which is exact to within a few units in the last place of a
** double, far below a float's, and uses no libm at all. */
static float power(float x, float y)
{
    if (y == 0.0f) return 1.0f;
    if (y >= 1.0f && y <= 128.0f && y == (float)(int)y) {
        double base = x, result = 1.0;
        for (unsigned n = (unsigned)y; n; n >>= 1) {
            if (n & 1u) result *= base;
            base *= base;
        }
        return (float)result;
    }
    return (float)pow((double)x, (double)y);
}

void ff__light_prepare(const ff_light_state lights[FF_MAX_LIGHTS], const ff_material_state *material,
                      const float model_ambient[4], ff_lighting *lit)
{
    lit->material = *material;
    memcpy(lit->light_model_ambient, model_ambient, sizeof lit->light_model_ambient);
    lit->light_count = 0;
    for (int i = 0; i < FF_MAX_LIGHTS; i++) {
        const ff_light_state *l = &lights[i];
        if (!l->enabled) continue;
        ff_light_prep *p = &lit->light[lit->light_count++];
        memset(p, 0, sizeof *p);
        p->positional = l->position[3] != 0.0f;
        if (p->positional)
            for (int k = 0; k < 3; k++) p->position[k] = l->position[k] / l->position[3];
        else
            normalize3(l->position, p->direction);
        p->spot = l->spot_cutoff != 180.0f;
        if (p->spot) {
            normalize3(l->spot_direction, p->spot_dir);
            /* The cutoff's cosine in double, rounded once. */
            p->cos_cutoff = (float)cos((double)l->spot_cutoff * FF_PI / 180.0);
            p->spot_exponent = l->spot_exponent;
        }
        memcpy(p->attenuation, l->attenuation, sizeof p->attenuation);
        memcpy(p->ambient, l->ambient, sizeof p->ambient);
        memcpy(p->diffuse, l->diffuse, sizeof p->diffuse);
        memcpy(p->specular, l->specular, sizeof p->specular);
        for (int ch = 0; ch < 3; ch++)
            if (material->specular[ch] * l->specular[ch] != 0.0f) p->specular_lit = 1;
    }
}

void ff__light_vertex(const ff_lighting *lit, const float V[3], const float n[3], float rgba[4])
{
    const ff_material_state *m = &lit->material;
    float c[3];
    for (int k = 0; k < 3; k++) c[k] = m->emission[k] + m->ambient[k] * lit->light_model_ambient[k];

    for (int i = 0; i < lit->light_count; i++) {
        const ff_light_prep *l = &lit->light[i];
        float L[3], att = 1.0f;
        if (l->positional) {
            /* Positional: from the vertex to the light, with attenuation. */
            float d[3];
            for (int k = 0; k < 3; k++) d[k] = l->position[k] - V[k];
            const float dist = normalize3(d, L);
            att = 1.0f / (l->attenuation[0] + l->attenuation[1] * dist +
                          l->attenuation[2] * dist * dist);
        } else {
            memcpy(L, l->direction, sizeof L);
        }
        float spot = 1.0f;
        if (l->spot) {
            /* The cone test uses -L against the spot direction; outside the
            ** cone the light adds nothing, ambient included (doc/pipeline.md §2). */
            const float t = -dot3(L, l->spot_dir);
            spot = t >= l->cos_cutoff ? power(t, l->spot_exponent) : 0.0f;
        }
        const float k = att * spot;
        if (k == 0.0f) continue;
        const float ndotl = dot3(n, L);
        const float diff = ndotl > 0.0f ? ndotl : 0.0f;
        /* With a black specular product the term is +0 whatever spec is
        ** (spec is finite and >= +0), so its pow is skipped: GL's default
        ** material has no specular colour. */
        float spec = 0.0f;
        if (ndotl > 0.0f && l->specular_lit) {
            const float hv[3] = { L[0], L[1], L[2] + 1.0f };
            float h[3];
            normalize3(hv, h);
            const float ndoth = dot3(n, h);
            spec = power(ndoth > 0.0f ? ndoth : 0.0f, m->shininess);
        }
        for (int ch = 0; ch < 3; ch++)
            c[ch] += k * (m->ambient[ch] * l->ambient[ch] + diff * m->diffuse[ch] * l->diffuse[ch] +
                          spec * m->specular[ch] * l->specular[ch]);
    }
    for (int ch = 0; ch < 3; ch++) rgba[ch] = c[ch] < 0 ? 0 : (c[ch] > 1 ? 1 : c[ch]);
    const float a = m->diffuse[3];
    rgba[3] = a < 0 ? 0 : (a > 1 ? 1 : a);
}
