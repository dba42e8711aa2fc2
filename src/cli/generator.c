/*
** generator: writes the assignment's primitives as `.3d` model files.
**
** A thin front end: parse the arguments, build the mesh with ff_shapes.h or
** ff_patch.h, write it with ff_mesh_write_file (whole or not at all).
*/
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ff_mesh.h"
#include "ff_patch.h"
#include "ff_shapes.h"
#include "interrupt.h"

static const char usage[] =
    "usage: generator SHAPE ARGS... OUTPUT.3d\n"
    "\n"
    "Writes a triangle list in the .3d format (positions, normals, texture\n"
    "coordinates), counter-clockwise seen from outside.\n"
    "\n"
    "shapes:\n"
    "  plane    LENGTH DIVISIONS               square in the xz plane, facing +y\n"
    "  box      LENGTH DIVISIONS               cube centred at the origin\n"
    "  box      X Y Z [DIVISIONS]              box of the given sizes (default 1 division)\n"
    "  sphere   RADIUS SLICES STACKS           sphere centred at the origin\n"
    "           (\"sphere 8 8 1\", the 2021/22 order SLICES STACKS RADIUS, is\n"
    "           read that way when RADIUS SLICES STACKS cannot be meant)\n"
    "  cone     RADIUS HEIGHT SLICES STACKS    base on y=0, apex at y=HEIGHT\n"
    "  cylinder RADIUS HEIGHT SLICES STACKS    base on y=0, top at y=HEIGHT\n"
    "  torus    RADIUS TUBE SLICES STACKS      in the xz plane\n"
    "  ring     INNER OUTER SLICES             flat annulus in the xz plane, both sides\n"
    "  patch    FILE.patch TESSELLATION        Bezier patches (alias: bezier)\n"
    "\n"
    "examples:\n"
    "  generator sphere 1 8 8 sphere_1_8_8.3d\n"
    "  generator patch teapot.patch 10 bezier_10.3d\n"
    "\n"
    "On any error nothing is written and the exit status is 1 (2 for bad usage).\n";

static int parse_size(const char *shape, const char *what, const char *s, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE || !isfinite(v)) {
        fprintf(stderr, "generator: %s: %s '%s' is not a number\n", shape, what, s);
        return -1;
    }
    if (v <= 0) {
        fprintf(stderr, "generator: %s: %s must be positive, got %s\n", shape, what, s);
        return -1;
    }
    *out = v;
    return 0;
}

static int parse_count(const char *shape, const char *what, const char *s, int *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE) {
        fprintf(stderr, "generator: %s: %s '%s' is not a whole number\n", shape, what, s);
        return -1;
    }
    if (v < 1 || v > FF_SHAPE_MAX_DIVISIONS) {
        fprintf(stderr, "generator: %s: %s must be from 1 to %d, got %s\n", shape, what,
                FF_SHAPE_MAX_DIVISIONS, s);
        return -1;
    }
    *out = (int)v;
    return 0;
}

/* Argument names of each shape's form: 's' size, 'n' count, 'f' file. */
typedef struct shape_form {
    const char *shape;
    const char *kinds;
    const char *names[4];
} shape_form;

static const shape_form forms[] = {
    { "plane", "sn", { "length", "divisions" } },
    { "box", "sn", { "length", "divisions" } },
    { "box", "sss", { "x size", "y size", "z size" } },
    { "box", "sssn", { "x size", "y size", "z size", "divisions" } },
    { "sphere", "snn", { "radius", "slices", "stacks" } },
    { "cone", "ssnn", { "radius", "height", "slices", "stacks" } },
    { "cylinder", "ssnn", { "radius", "height", "slices", "stacks" } },
    { "torus", "ssnn", { "radius", "tube radius", "slices", "stacks" } },
    { "ring", "ssn", { "inner radius", "outer radius", "slices" } },
    { "patch", "fn", { "patch file", "tessellation" } },
    { "bezier", "fn", { "patch file", "tessellation" } },
};

int main(int argc, char **argv)
{
    cli_catch_signals();
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(usage, stdout);
            return 0;
        }
    if (argc < 3) {
        fputs(usage, stderr);
        return 2;
    }
    const char *shape = argv[1];
    const char *output = argv[argc - 1];
    int nargs = argc - 3;
    char **args = argv + 2;

    const shape_form *form = NULL;
    int known = 0;
    for (size_t i = 0; i < sizeof forms / sizeof forms[0]; i++)
        if (!strcmp(forms[i].shape, shape)) {
            known = 1;
            if ((int)strlen(forms[i].kinds) == nargs) form = &forms[i];
        }
    if (!known) {
        fprintf(stderr, "generator: unknown shape '%s' (try --help)\n", shape);
        return 2;
    }
    if (!form) {
        fprintf(stderr, "generator: %s: wrong number of arguments (%d); see --help\n", shape,
                nargs);
        return 2;
    }
    /* The 2021/22 test files were made with "generator sphere 8 8 1", slices
    ** stacks radius (the 2022/23 copies of the same tests say sphere 1 8 8).
    ** That order is read only when the standard one cannot be meant: two
    ** whole numbers of 3 or more slices and 2 or more stacks, then a radius
    ** that is not a whole number of stacks >= 2. */
    char *legacy[3];
    if (!strcmp(shape, "sphere") && nargs == 3) {
        char *end1, *end2, *end3;
        long a = strtol(args[0], &end1, 10), b = strtol(args[1], &end2, 10);
        double r = strtod(args[2], &end3);
        long c = strtol(args[2], &end3, 10);
        int third_is_stacks = *end3 == '\0' && c >= 2;
        if (!*end1 && !*end2 && a >= 3 && b >= 2 && a <= FF_SHAPE_MAX_DIVISIONS &&
            b <= FF_SHAPE_MAX_DIVISIONS && r > 0 && !third_is_stacks) {
            fprintf(stderr, "generator: note: sphere %s %s %s read as %s slices, %s stacks, "
                            "radius %s (the 2021/22 order)\n", args[0], args[1], args[2],
                    args[0], args[1], args[2]);
            legacy[0] = args[2];
            legacy[1] = args[0];
            legacy[2] = args[1];
            args = legacy;
        }
    }
    double sz[4] = { 0 };
    int cnt[4] = { 0 };
    for (int i = 0; i < nargs; i++) {
        int bad = 0;
        if (form->kinds[i] == 's') bad = parse_size(shape, form->names[i], args[i], &sz[i]);
        if (form->kinds[i] == 'n') bad = parse_count(shape, form->names[i], args[i], &cnt[i]);
        if (bad) return 1;
    }
    const size_t olen = strlen(output);
    if (olen == 0) {
        fprintf(stderr, "generator: the output file name is empty\n");
        return 2;
    }

    ff_mesh m;
    ff_error err = { "" };
    ff_mesh_init(&m, 1);
    int rc;
    if (!strcmp(shape, "plane")) {
        rc = ff_shape_plane(&m, sz[0], cnt[1], &err);
    } else if (!strcmp(shape, "box")) {
        if (nargs == 2) rc = ff_shape_box(&m, sz[0], sz[0], sz[0], cnt[1], &err);
        else rc = ff_shape_box(&m, sz[0], sz[1], sz[2], nargs == 4 ? cnt[3] : 1, &err);
    } else if (!strcmp(shape, "sphere")) {
        rc = ff_shape_sphere(&m, sz[0], cnt[1], cnt[2], &err);
    } else if (!strcmp(shape, "cone")) {
        rc = ff_shape_cone(&m, sz[0], sz[1], cnt[2], cnt[3], &err);
    } else if (!strcmp(shape, "cylinder")) {
        rc = ff_shape_cylinder(&m, sz[0], sz[1], cnt[2], cnt[3], &err);
    } else if (!strcmp(shape, "torus")) {
        rc = ff_shape_torus(&m, sz[0], sz[1], cnt[2], cnt[3], &err);
    } else if (!strcmp(shape, "ring")) {
        rc = ff_shape_ring(&m, sz[0], sz[1], cnt[2], &err);
    } else {
        ff_patch_set ps;
        rc = ff_patch_read_file(&ps, args[0], &err);
        if (rc == 0) {
            rc = ff_patch_tessellate(&ps, cnt[1], &m, &err);
            ff_patch_free(&ps);
        }
    }
    /* Interrupted before the model is written: no file (interrupt.h). */
    if (rc == 0 && cli_interrupted()) {
        ff_mesh_free(&m);
        fprintf(stderr, "generator: %s: stopped; nothing written\n",
                cli_signal_name(cli_interrupted()));
        return 128 + cli_interrupted();
    }
    if (rc == 0)
        rc = ff_mesh_write_file(&m, output, &err);
    ff_mesh_free(&m);
    if (rc != 0) {
        fprintf(stderr, "generator: %s\n", err.msg);
        return 1;
    }
    return 0;
}
