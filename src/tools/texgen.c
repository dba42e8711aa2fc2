/*
** texgen: makes the project's textures from procedural noise, so that none
** of them is an image of unclear licence. Deterministic: integer hashing
** and float arithmetic without transcendental functions, so every machine
** makes the same bytes.
**
** usage: texgen OUTDIR      writes OUTDIR/<name>.png for every texture below
*/
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ff_image.h"

/* A 2D integer hash to [0,1). */
static float hash2(int x, int y, uint32_t seed)
{
    uint32_t h = (uint32_t)x * 0x8da6b343u ^ (uint32_t)y * 0xd8163841u ^ seed * 0xcb1ab31fu;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return (float)(h & 0xFFFFFFu) / 16777216.0f;
}

static float smooth(float t) { return t * t * (3.0f - 2.0f * t); }

/* Value noise on a lattice of `period` cells across x, wrapping so that the
** texture tiles around a sphere without a seam. */
static float noise(float x, float y, int period, uint32_t seed)
{
    const int xi = (int)floorf(x), yi = (int)floorf(y);
    const float fx = smooth(x - (float)xi), fy = smooth(y - (float)yi);
    const int x0 = ((xi % period) + period) % period, x1 = (x0 + 1) % period;
    const float a = hash2(x0, yi, seed), b = hash2(x1, yi, seed);
    const float c = hash2(x0, yi + 1, seed), d = hash2(x1, yi + 1, seed);
    return (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
}

/* Fractal sum of octaves, in [0,1). u and v in [0,1). */
static float fbm(float u, float v, int base, int octaves, uint32_t seed)
{
    float sum = 0, amp = 0.5f, norm = 0;
    int period = base;
    for (int o = 0; o < octaves; o++) {
        sum += amp * noise(u * (float)period, v * (float)period, period, seed + (uint32_t)o);
        norm += amp;
        amp *= 0.5f;
        period *= 2;
    }
    return sum / norm;
}

typedef struct { float r, g, b; } rgb;

static rgb mix(rgb a, rgb b, float t)
{
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return (rgb){ a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t };
}

typedef rgb (*texel_fn)(float u, float v);

/* u around (0..1, tiles), v from the bottom (0) to the top (1) of a sphere. */
static rgb sun(float u, float v)
{
    const float n = fbm(u, v, 8, 5, 11);
    return mix((rgb){ 1.0f, 0.55f, 0.1f }, (rgb){ 1.0f, 0.95f, 0.55f }, n * 1.6f - 0.3f);
}

static rgb rocky(float u, float v, rgb lo, rgb hi, uint32_t seed)
{
    const float n = fbm(u, v, 6, 6, seed), crater = fbm(u, v, 24, 2, seed + 50);
    rgb c = mix(lo, hi, n);
    if (crater > 0.68f) c = mix(c, lo, (crater - 0.68f) * 4);
    return c;
}

static rgb mercury(float u, float v) { return rocky(u, v, (rgb){ 0.35f, 0.33f, 0.31f }, (rgb){ 0.75f, 0.72f, 0.68f }, 21); }
static rgb moon(float u, float v) { return rocky(u, v, (rgb){ 0.3f, 0.3f, 0.32f }, (rgb){ 0.85f, 0.85f, 0.85f }, 31); }
static rgb mars(float u, float v) { return rocky(u, v, (rgb){ 0.45f, 0.17f, 0.08f }, (rgb){ 0.86f, 0.45f, 0.25f }, 41); }
static rgb comet(float u, float v) { return rocky(u, v, (rgb){ 0.25f, 0.3f, 0.35f }, (rgb){ 0.7f, 0.8f, 0.9f }, 51); }

static rgb venus(float u, float v)
{
    const float n = fbm(u, v * 0.5f + fbm(u, v, 4, 3, 60) * 0.2f, 4, 5, 61);
    return mix((rgb){ 0.78f, 0.6f, 0.32f }, (rgb){ 0.98f, 0.9f, 0.7f }, n);
}

static rgb earth(float u, float v)
{
    const float land = fbm(u, v, 5, 6, 71);
    const float lat = v < 0.5f ? 0.5f - v : v - 0.5f;        /* 0 at the equator */
    rgb c = land > 0.55f ? mix((rgb){ 0.2f, 0.5f, 0.15f }, (rgb){ 0.55f, 0.45f, 0.25f }, (land - 0.55f) * 4)
                         : mix((rgb){ 0.02f, 0.1f, 0.4f }, (rgb){ 0.1f, 0.35f, 0.7f }, land * 1.6f);
    if (lat > 0.42f) c = mix(c, (rgb){ 0.95f, 0.97f, 1.0f }, (lat - 0.42f) * 25);
    const float cloud = fbm(u, v, 8, 5, 79);
    if (cloud > 0.62f) c = mix(c, (rgb){ 1, 1, 1 }, (cloud - 0.62f) * 3);
    return c;
}

/* Gas giants: bands in v, stirred by noise. */
static rgb banded(float u, float v, const rgb *palette, int n, uint32_t seed)
{
    float t = v + (fbm(u, v, 6, 4, seed) - 0.5f) * 0.08f;
    t = t * (float)n * 1.7f;
    const float f = t - floorf(t);
    const int i = ((int)floorf(t) % n + n) % n;
    return mix(palette[i], palette[(i + 1) % n], smooth(f));
}

static rgb jupiter(float u, float v)
{
    static const rgb p[] = { { 0.85f, 0.75f, 0.6f }, { 0.6f, 0.4f, 0.28f }, { 0.95f, 0.9f, 0.82f },
                             { 0.7f, 0.5f, 0.35f }, { 0.9f, 0.82f, 0.7f } };
    return banded(u, v, p, 5, 81);
}

static rgb saturn(float u, float v)
{
    static const rgb p[] = { { 0.9f, 0.82f, 0.62f }, { 0.78f, 0.68f, 0.48f }, { 0.95f, 0.9f, 0.75f } };
    return banded(u, v, p, 3, 91);
}

static rgb uranus(float u, float v)
{
    static const rgb p[] = { { 0.6f, 0.85f, 0.88f }, { 0.55f, 0.8f, 0.85f } };
    return banded(u, v, p, 2, 101);
}

static rgb neptune(float u, float v)
{
    static const rgb p[] = { { 0.2f, 0.35f, 0.8f }, { 0.3f, 0.45f, 0.9f }, { 0.15f, 0.28f, 0.7f } };
    return banded(u, v, p, 3, 111);
}

/* Ring: v runs from the inner edge to the outer one. */
static rgb ring(float u, float v)
{
    (void)u;
    const float n = fbm(0.5f, v, 16, 4, 121);
    const float gap = v > 0.62f && v < 0.68f ? 0.25f : 1.0f;
    return mix((rgb){ 0.35f * gap, 0.3f * gap, 0.25f * gap }, (rgb){ 0.9f * gap, 0.82f * gap, 0.68f * gap }, n);
}

static rgb checker(float u, float v)
{
    const int c = ((int)floorf(u * 8) + (int)floorf(v * 8)) & 1;
    return c ? (rgb){ 0.92f, 0.92f, 0.9f } : (rgb){ 0.15f, 0.25f, 0.55f };
}

static rgb grass(float u, float v)
{
    const float n = fbm(u, v, 16, 5, 131);
    return mix((rgb){ 0.12f, 0.3f, 0.06f }, (rgb){ 0.45f, 0.65f, 0.2f }, n);
}

static rgb wood(float u, float v)
{
    const float n = fbm(u, v * 0.1f, 4, 4, 141) * 6 + u * 10;
    const float ring = n - floorf(n);
    return mix((rgb){ 0.45f, 0.25f, 0.1f }, (rgb){ 0.8f, 0.55f, 0.3f }, ring);
}

typedef struct texture_def {
    const char *name;
    int width, height;
    texel_fn fn;
} texture_def;

static const texture_def defs[] = {
    { "sun", 256, 128, sun }, { "mercury", 128, 64, mercury }, { "venus", 128, 64, venus },
    { "earth", 256, 128, earth }, { "moon", 128, 64, moon }, { "mars", 128, 64, mars },
    { "jupiter", 256, 128, jupiter }, { "saturn", 256, 128, saturn }, { "ring", 16, 128, ring },
    { "uranus", 128, 64, uranus }, { "neptune", 128, 64, neptune }, { "comet", 64, 64, comet },
    { "checker", 64, 64, checker }, { "grass", 128, 128, grass }, { "wood", 128, 128, wood },
};

int main(int argc, char **argv)
{
    if (argc != 2 || argv[1][0] == '-') {
        fprintf(stderr, "usage: texgen OUTDIR\n");
        return 2;
    }
    for (size_t i = 0; i < sizeof defs / sizeof defs[0]; i++) {
        const texture_def *d = &defs[i];
        uint8_t *px = malloc((size_t)d->width * (size_t)d->height * 3);
        for (int y = 0; y < d->height; y++)
            for (int x = 0; x < d->width; x++) {
                /* File row 0 is the top of the picture: v = 1 there. */
                const float u = ((float)x + 0.5f) / (float)d->width;
                const float v = 1.0f - ((float)y + 0.5f) / (float)d->height;
                const rgb c = d->fn(u, v);
                uint8_t *p = px + 3 * ((size_t)y * (size_t)d->width + (size_t)x);
                p[0] = (uint8_t)lrintf((c.r < 0 ? 0 : c.r > 1 ? 1 : c.r) * 255);
                p[1] = (uint8_t)lrintf((c.g < 0 ? 0 : c.g > 1 ? 1 : c.g) * 255);
                p[2] = (uint8_t)lrintf((c.b < 0 ? 0 : c.b > 1 ? 1 : c.b) * 255);
            }
        char path[4096];
        snprintf(path, sizeof path, "%s/%s.png", argv[1], d->name);
        ff_error err;
        if (ff_image_write(path, px, d->width, d->height, &err) != 0) {
            fprintf(stderr, "texgen: %s\n", err.msg);
            return 1;
        }
        free(px);
    }
    return 0;
}
