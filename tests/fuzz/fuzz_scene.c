/*
** fuzz_scene: libFuzzer target for the scene loader, both dialects, from a
** buffer, and for drawing what loaded at a few times on a small framebuffer.
** Model and texture names resolve in a folder made at start-up, holding
** m.3d (a small sphere) and t.png (a 4x4 texture); any other name is a
** missing file. Every other third input is loaded with --lenient.
*/
#define _POSIX_C_SOURCE 200809L
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ff.h"
#include "ff_gl.h"
#include "ff_image.h"
#include "ff_scene.h"
#include "ff_shapes.h"

static char scene_path[256];

static void make_assets(void)
{
    static char dir[] = "/tmp/ff-fuzz-XXXXXX";
    if (!mkdtemp(dir)) abort();
    char path[256];
    ff_mesh m;
    ff_error err;
    ff_mesh_init(&m, 1);
    ff_shape_sphere(&m, 1, 6, 4, &err);
    snprintf(path, sizeof path, "%s/m.3d", dir);
    if (ff_mesh_write_file(&m, path, &err) != 0) abort();
    ff_mesh_free(&m);
    uint8_t rgb[4 * 4 * 3];
    for (int i = 0; i < 48; i++) rgb[i] = (uint8_t)(i * 5);
    snprintf(path, sizeof path, "%s/t.png", dir);
    if (ff_image_write(path, rgb, 4, 4, &err) != 0) abort();
    snprintf(scene_path, sizeof scene_path, "%s/s.xml", dir);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int ready = 0, calls = 0;
    if (!ready) {
        make_assets();
        ready = 1;
    }
    ff_load_options opt = { (calls++ % 3) == 2, NULL };
    ff_scene s;
    ff_error err;
    if (ff_scene_load_buffer(&s, (const char *)data, size, scene_path, &opt, &err) != 0) {
        if (!err.msg[0]) __builtin_trap();
        return 0;
    }
    ff_context *ctx;
    if (ff_context_create(&ctx, 24, 16, &err) != 0) abort();
    ff_gl gl;
    ff_gl_ours(&gl, ctx);
    ff_scene_textures tex;
    if (ff_scene_upload(&s, &gl, &tex, &err) == 0) {
        static const double times[3] = { 0, 1.7, 1234.5 };
        for (int i = 0; i < 3; i++) {
            ff_frame f;
            memset(&f, 0, sizeof f);
            f.time = times[i];
            f.width = 24;
            f.height = 16;
            f.axes = i == 1;
            f.wireframe = i == 2;
            ff_scene_default_camera(&s, f.time, 1.5, &f.camera);
            ff_scene_draw(&s, &gl, &tex, &f);
        }
        ff_scene_textures_free(&tex);
    }
    uint8_t rgb[24 * 16 * 3];
    ff_read_rgb(ctx, rgb);
    ff_context_destroy(ctx);
    ff_scene_free(&s);
    return 0;
}
