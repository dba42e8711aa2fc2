/*
** ff_mesh.h: a triangle list and the `.3d` file format (doc/scene-contract.md §7).
**
** A mesh is what a `.3d` file holds and what the generator makes: `count`
** vertices, every three one triangle, counter-clockwise seen from the front.
** Positions are always present; normals and texture coordinates are either
** both present (the generator's layout) or both absent (positions only).
**
** The `.3d` layout:
**     N                       vertex count, a multiple of 3
**     x y z                   } one line per vertex (positions only), or
**     x y z / nx ny nz / u v  } three lines per vertex (full layout)
*/
#ifndef FF_MESH_H
#define FF_MESH_H

#include <stddef.h>
#include "ff_error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ff_mesh {
    size_t count;   /* number of vertices, a multiple of 3 */
    size_t cap;     /* allocated vertices (for building) */
    int has_attributes; /* 1: normals and texture coordinates are present */
    float *pos;     /* 3 * count floats */
    float *nrm;     /* 3 * count floats if has_attributes, else NULL */
    float *uv;      /* 2 * count floats if has_attributes, else NULL */
} ff_mesh;

/* The most vertices a mesh may hold: about 2.4 GB of attributes. A `.3d`
** header or a generator call asking for more is refused before allocating. */
#define FF_MESH_MAX_VERTICES 100000000u

/* Starts an empty mesh; with_attributes chooses the full layout. */
void ff_mesh_init(ff_mesh *m, int with_attributes);
void ff_mesh_free(ff_mesh *m);

/* Reserves room for n more vertices. Fails past FF_MESH_MAX_VERTICES or when
** memory runs out. */
int ff_mesh_reserve(ff_mesh *m, size_t n, ff_error *err);

/* Appends one vertex (nrm and uv ignored for a positions-only mesh). The
** caller reserves first; pushing past the reservation is a programming error. */
void ff_mesh_push(ff_mesh *m, const float pos[3], const float nrm[3], const float uv[2]);

/* Reads a `.3d` file strictly: rejects a short file, extra or non-numeric
** tokens, NaN or infinity, a count that is not a multiple of 3 or that the
** file is too small to hold, naming the file and line. On failure the mesh is
** left empty. */
int ff_mesh_read_file(ff_mesh *m, const char *path, ff_error *err);

/* Same, from a buffer in memory (name is used in messages only). */
int ff_mesh_read_buffer(ff_mesh *m, const char *data, size_t size,
                        const char *name, ff_error *err);

/* Writes the mesh whole or not at all: to a temporary file in the target's
** folder, renamed over `path` once complete. Floats are written with 9
** significant digits, enough for the reader to get back the same bits. */
int ff_mesh_write_file(const ff_mesh *m, const char *path, ff_error *err);

#ifdef __cplusplus
}
#endif

#endif
