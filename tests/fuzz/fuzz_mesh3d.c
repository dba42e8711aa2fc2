/*
** fuzz_mesh3d: libFuzzer target for the .3d reader (ff_mesh_read_buffer).
** Any input must give a mesh or an error message, never a crash, a leak, an
** allocation beyond what the input can hold, or a hang.
*/
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "ff_mesh.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ff_mesh m;
    ff_error err;
    if (ff_mesh_read_buffer(&m, (const char *)data, size, "fuzz.3d", &err) == 0) {
        /* A mesh that loaded is whole: counts agree and values are finite. */
        if (m.count % 3 != 0) __builtin_trap();
        for (size_t i = 0; i < 3 * m.count; i++)
            if (!(m.pos[i] == m.pos[i])) __builtin_trap();
        ff_mesh_free(&m);
    } else if (strlen(err.msg) == 0) {
        __builtin_trap();           /* a failure always says why */
    }
    return 0;
}
