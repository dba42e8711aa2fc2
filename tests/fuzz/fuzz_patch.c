/*
** fuzz_patch: libFuzzer target for the Bezier patch reader and its
** tessellation (ff_patch_read_buffer, ff_patch_tessellate at level 2).
*/
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "ff_patch.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ff_patch_set ps;
    ff_error err;
    if (ff_patch_read_buffer(&ps, (const char *)data, size, "fuzz.patch", &err) != 0) return 0;
    ff_mesh m;
    ff_mesh_init(&m, 1);
    if (ps.patch_count <= 2000 && ff_patch_tessellate(&ps, 2, &m, &err) == 0) {
        /* Normals are unit length or the documented +z fallback, never NaN. */
        for (size_t i = 0; i < m.count; i++) {
            const float *n = m.nrm + 3 * i;
            const float len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
            if (!(len > 0.99f && len < 1.01f)) __builtin_trap();
        }
    }
    ff_mesh_free(&m);
    ff_patch_free(&ps);
    return 0;
}
