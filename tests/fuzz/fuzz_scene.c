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
#include <stdlib.h>

#include "scene_harness.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int ready = 0, calls = 0;
    static char dir[] = "/tmp/ff-fuzz-XXXXXX", scene_path[256];
    if (!ready) {
        if (harness_make_assets(dir, scene_path, sizeof scene_path) != 0) abort();
        ready = 1;
    }
    /* A refusal without a message is a bug: stop there. */
    if (harness_scene((const char *)data, size, scene_path, (calls++ % 3) == 2) < 0) __builtin_trap();
    return 0;
}
