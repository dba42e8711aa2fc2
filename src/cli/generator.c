/*
** generator: writes the assignment's primitives as `.3d` model files.
**
** A thin front end: parse the arguments, build the mesh with ff_shapes.h or
** ff_patch.h, write it with ff_mesh_write_file (whole or not at all). See
** --help and doc/generator.1.
*/
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "ff.h"
#include "../io/text.h"
#include "ff_mesh.h"
#include "ff_patch.h"
#include "ff_shapes.h"
#include "../io/suggest.h"
#include "interrupt.h"

static const char usage[] =
    "usage: generator [options] SHAPE ARGS... OUTPUT.3d\n"
    "       generator [options] -o OUTPUT.3d SHAPE ARGS...\n"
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
    "Sizes are from 1e-15 to 1e15; divisions from 1 to 4096 (slices from 3, sphere\n"
    "stacks from 2); a tessellation from 1 to 1024.\n"
    "\n"
    "options:\n"
    "  -o, --output FILE    the model file (instead of the last argument)\n"
    "  -q, --quiet          no notes\n"
    "  -h, --help           this text;  -V, --version  the version\n"
    "\n"
    "examples:\n"
    "  generator sphere 1 8 8 sphere_1_8_8.3d\n"
    "  generator -o bezier_10.3d patch teapot.patch 10\n"
    "\n"
    "Exit status: 0 written, 1 an error in the arguments' values or a file, 2 bad\n"
    "usage, 128+N stopped by signal N. On any error nothing is written.\n";

static const char *const shape_names[] = { "plane", "box", "sphere", "cone", "cylinder",
                                           "torus", "ring", "patch", "bezier" };

/* A size: a finite number within the shapes' range. */
static int parse_size(const char *shape, const char *what, const char *s, double *out)
{
    double v = 0;
    const ff__number got = ff__string_double(s, 0, &v);
    if (got == FF__NUMBER_NOT || got == FF__NUMBER_INFINITE) {
        fprintf(stderr, "generator: %s: %s '%s' is not a number\n", shape, what, s);
        return -1;
    }
    if (v <= 0) {
        fprintf(stderr, "generator: %s: %s must be positive, got %s\n", shape, what, s);
        return -1;
    }
    if (got != FF__NUMBER_OK || v < FF_SHAPE_MIN_SIZE || v > FF_SHAPE_MAX_SIZE) {
        fprintf(stderr, "generator: %s: %s %s is out of range (sizes are from %g to %g)\n", shape,
                what, s, FF_SHAPE_MIN_SIZE, FF_SHAPE_MAX_SIZE);
        return -1;
    }
    *out = v;
    return 0;
}

static int parse_count(const char *shape, const char *what, const char *s, int max, int *out)
{
    long v = 0;
    const ff__number got = ff__string_long(s, 1, max, &v);
    if (got == FF__NUMBER_NOT) {
        fprintf(stderr, "generator: %s: %s '%s' is not a whole number\n", shape, what, s);
        return -1;
    }
    if (got != FF__NUMBER_OK) {
        fprintf(stderr, "generator: %s: %s must be from 1 to %d, got %s\n", shape, what, max, s);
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
    const char *spelling;           /* for messages */
} shape_form;

static const shape_form forms[] = {
    { "plane", "sn", { "length", "divisions" }, "plane LENGTH DIVISIONS" },
    { "box", "sn", { "length", "divisions" }, "box LENGTH DIVISIONS" },
    { "box", "sss", { "x size", "y size", "z size" }, "box X Y Z" },
    { "box", "sssn", { "x size", "y size", "z size", "divisions" }, "box X Y Z DIVISIONS" },
    { "sphere", "snn", { "radius", "slices", "stacks" }, "sphere RADIUS SLICES STACKS" },
    { "cone", "ssnn", { "radius", "height", "slices", "stacks" }, "cone RADIUS HEIGHT SLICES STACKS" },
    { "cylinder", "ssnn", { "radius", "height", "slices", "stacks" },
      "cylinder RADIUS HEIGHT SLICES STACKS" },
    { "torus", "ssnn", { "radius", "tube radius", "slices", "stacks" },
      "torus RADIUS TUBE SLICES STACKS" },
    { "ring", "ssn", { "inner radius", "outer radius", "slices" }, "ring INNER OUTER SLICES" },
    { "patch", "fn", { "patch file", "tessellation" }, "patch FILE.patch TESSELLATION" },
    { "bezier", "fn", { "patch file", "tessellation" }, "bezier FILE.patch TESSELLATION" },
};

/* The wrong number of arguments: what the shape takes, and the likely cause
** (given counts the shape's arguments; the output was taken from the end
** unless -o named it). */
static int wrong_count(const char *shape, int given, int output_named, const char *output)
{
    /* Missing when the last argument, taken for the output, is a number
    ** that would complete a form. */
    char *end = NULL;
    if (output) (void)strtod(output, &end);
    int output_missing = 0;
    for (size_t i = 0; i < sizeof forms / sizeof forms[0]; i++)
        if (!strcmp(forms[i].shape, shape) && !output_named && end && end != output && !*end &&
            (int)strlen(forms[i].kinds) == given + 1)
            output_missing = 1;
    const int total = given + !output_named;     /* as the user typed them */
    if (output_missing) fprintf(stderr, "generator: %s: the output file is missing; ", shape);
    else if (total == 0) fprintf(stderr, "generator: %s: no arguments given; ", shape);
    else fprintf(stderr, "generator: %s: %d argument%s given; ", shape, total, total == 1 ? "" : "s");
    fprintf(stderr, "%s takes\n", shape);
    for (size_t i = 0; i < sizeof forms / sizeof forms[0]; i++)
        if (!strcmp(forms[i].shape, shape))
            fprintf(stderr, "    generator %s OUTPUT.3d\n", forms[i].spelling);
    return 2;
}

/* Other names people give the shapes (English and the assignment's
** Portuguese). */
static const char *alias(const char *name)
{
    static const char *const pairs[][2] = {
        { "cube", "box" },      { "cubo", "box" },       { "caixa", "box" },
        { "esfera", "sphere" }, { "plano", "plane" },    { "cilindro", "cylinder" },
        { "toro", "torus" },    { "donut", "torus" },    { "anel", "ring" },
        { "teapot", "patch" },  { "bule", "patch" },
    };
    for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++)
        if (!strcasecmp(name, pairs[i][0])) return pairs[i][1];
    return NULL;
}

/* Every coordinate a finite float, and not all at one point. */
static int check_model(const char *shape, const ff_mesh *m)
{
    int spread = 0;
    for (size_t i = 0; i < 3 * m->count; i++) {
        if (!isfinite(m->pos[i]) || !isfinite(m->nrm[i])) {
            fprintf(stderr, "generator: %s: the model's coordinates overflow a float (sizes too "
                            "large, or control points too far out)\n", shape);
            return -1;
        }
        spread |= m->pos[i] != m->pos[i % 3];
    }
    if (m->count && !spread) {
        fprintf(stderr, "generator: %s: every vertex lies at one point as a float (sizes too "
                        "small)\n", shape);
        return -1;
    }
    return 0;
}

/* Whether path is the same file as input (device and inode). */
static int same_file(const char *path, const char *input)
{
    struct stat a, b;
    return stat(path, &a) == 0 && stat(input, &b) == 0 && a.st_dev == b.st_dev &&
           a.st_ino == b.st_ino;
}

int main(int argc, char **argv)
{
    cli_catch_signals();
    static const struct option longs[] = {
        { "output", required_argument, NULL, 'o' }, { "quiet", no_argument, NULL, 'q' },
        { "help", no_argument, NULL, 'h' },         { "version", no_argument, NULL, 'V' },
        { NULL, 0, NULL, 0 },
    };
    const char *output = NULL;
    int quiet = 0, c;
    opterr = 0;
    /* "+": options end at the shape's name, so that a negative-looking
    ** argument after it is the shape's (and refused as a size). */
    while ((c = getopt_long(argc, argv, "+:o:qhV", longs, NULL)) != -1) {
        switch (c) {
        case 'o': output = optarg; break;
        case 'q': quiet = 1; break;
        case 'h': fputs(usage, stdout); return 0;
        case 'V': printf("generator %s\n", ff_version()); return 0;
        case ':':
            fprintf(stderr, "generator: %s needs a value (try --help)\n", argv[optind - 1]);
            return 2;
        default:
            fprintf(stderr, "generator: unknown option '%s' (try --help)\n", argv[optind - 1]);
            return 2;
        }
    }
    if (optind >= argc) {
        fputs(usage, stderr);
        return 2;
    }
    const char *shape = argv[optind];
    char **args = argv + optind + 1;
    int nargs = argc - optind - 1;
    const int output_named = output != NULL;
    int known = 0;
    for (size_t i = 0; i < sizeof forms / sizeof forms[0]; i++) known |= !strcmp(forms[i].shape, shape);
    if (known && !output) {
        if (nargs < 1) return wrong_count(shape, -1, 0, NULL);
        output = args[--nargs];
    }
    const shape_form *form = NULL;
    for (size_t i = 0; i < sizeof forms / sizeof forms[0]; i++)
        if (!strcmp(forms[i].shape, shape) && (int)strlen(forms[i].kinds) == nargs) form = &forms[i];
    if (!known) {
        const char *near = alias(shape);
        if (!near) near = ff__suggest(shape, shape_names, sizeof shape_names / sizeof *shape_names);
        fprintf(stderr, "generator: unknown shape '%s'", shape);
        if (near) fprintf(stderr, "; did you mean '%s'?", near);
        fprintf(stderr, " (shapes: plane, box, sphere, cone, cylinder, torus, ring, patch)\n");
        return 2;
    }
    if (!form) return wrong_count(shape, nargs, output_named, output);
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
        long n = strtol(args[2], &end3, 10);
        int third_is_stacks = *end3 == '\0' && n >= 2;
        if (!*end1 && !*end2 && a >= 3 && b >= 2 && a <= FF_SHAPE_MAX_DIVISIONS &&
            b <= FF_SHAPE_MAX_DIVISIONS && r > 0 && !third_is_stacks) {
            if (!quiet)
                fprintf(stderr, "generator: note: sphere %s %s %s read as %s slices, %s stacks, "
                                "radius %s (the 2021/22 order)\n", args[0], args[1], args[2],
                        args[0], args[1], args[2]);
            legacy[0] = args[2];
            legacy[1] = args[0];
            legacy[2] = args[1];
            args = legacy;
        }
    }
    const int is_patch = form->kinds[0] == 'f';
    double sz[4] = { 0 };
    int cnt[4] = { 0 };
    for (int i = 0; i < nargs; i++) {
        int bad = 0;
        if (form->kinds[i] == 's') bad = parse_size(shape, form->names[i], args[i], &sz[i]);
        if (form->kinds[i] == 'n')
            bad = parse_count(shape, form->names[i], args[i],
                              is_patch ? FF_PATCH_MAX_TESSELLATION : FF_SHAPE_MAX_DIVISIONS, &cnt[i]);
        if (bad) return 1;
    }
    if (output[0] == '\0') {
        fprintf(stderr, "generator: the output file name is empty\n");
        return 2;
    }
    if (is_patch && same_file(output, args[0])) {
        fprintf(stderr, "generator: %s is the patch file read; not writing the model over it\n",
                output);
        return 1;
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
    if (rc == 0 && check_model(shape, &m) != 0) {
        ff_mesh_free(&m);
        return 1;
    }
    /* Interrupted before the model is written: no file (interrupt.h). */
    if (rc == 0 && cli_interrupted()) {
        ff_mesh_free(&m);
        fprintf(stderr, "generator: %s: stopped; nothing written\n",
                cli_signal_name(cli_interrupted()));
        return 128 + cli_interrupted();
    }
    if (rc == 0) rc = ff_mesh_write_file(&m, output, &err);
    ff_mesh_free(&m);
    if (rc != 0) {
        fprintf(stderr, "generator: %s\n", err.msg);
        return 1;
    }
    return 0;
}
