/*
** fuzz_texture: libFuzzer target for texture loading through our loader
** (stb_image behind ff_image_load_texture_buffer, size limits first) and
** the mipmap chain built from what it decodes.
*/
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "ff.h"
#include "ff_image.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    int w, h;
    uint8_t *rgba;
    ff_error err;
    if (ff_image_load_texture_buffer(data, size, "fuzz.img", &w, &h, &rgba, &err) != 0) return 0;
    /* Keep each run small: big images are legal, but slow to mipmap. */
    if ((size_t)w * (size_t)h <= 1u << 20) {
        ff_context *ctx;
        if (ff_context_create(&ctx, 4, 4, &err) != 0) abort();
        unsigned id;
        if (ff_texture_create(ctx, w, h, rgba, &id, &err) != 0) __builtin_trap();
        ff_context_destroy(ctx);
    }
    free(rgba);
    return 0;
}
