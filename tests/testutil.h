/*
** testutil.h: helpers shared by the cmocka tests.
*/
#ifndef FF_TESTUTIL_H
#define FF_TESTUTIL_H

#include <stddef.h>
#include "ff_mesh.h"

/* Path of a file under the build folder ($FF_BUILD, default "build"). */
const char *tu_build(const char *rel);
/* A fresh temporary folder for a test (removed by tu_rmdir). */
void tu_tmpdir(char *out, size_t size);
void tu_rmdir(const char *dir);
int tu_file_exists(const char *path);

/* Geometry of one triangle of a mesh. */
void tu_face_normal(const ff_mesh *m, size_t tri, double n[3], double *area2);

/* Watertightness: merges vertices whose positions agree to `tol`, then checks
** that every directed edge of a non-degenerate triangle appears exactly once
** and its reverse exactly once (a closed surface, consistently oriented).
** With closed = 0 it checks only that no directed edge appears twice and no
** undirected edge more than twice (an oriented surface with a boundary).
** Returns the number of offending edges. */
size_t tu_edge_defects(const ff_mesh *m, double tol, int closed);

#endif
