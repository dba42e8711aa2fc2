/*
** ffcompare: does an image match a reference, under a stated rule? For
** graders and CI (see --help and doc/ffcompare.1; the rule is
** doc/matching.md). A thin front end over ff_compare.h and ff_image.h.
*/
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ff.h"
#include "../io/text.h"
#include "ff_compare.h"
#include "ff_image.h"

static const char usage[] =
    "usage: ffcompare [options] IMAGE REFERENCE\n"
    "       ffcompare --identify IMAGE\n"
    "\n"
    "Compares IMAGE with REFERENCE (PNG, PPM, JPEG, BMP, TGA, ...) under a rule and\n"
    "prints one line of figures. The default rule is the project's own: at least\n"
    "99.9 % of the pixels within 2/255 on every channel, and a mean absolute\n"
    "difference below 0.5/255.\n"
    "\n"
    "rule:\n"
    "  -t, --tolerance N    a pixel is within when no channel differs by more than\n"
    "                       N/255 (0 to 255; default 2)\n"
    "  -s, --share P        at least P percent of the pixels must be within (default 99.9)\n"
    "  -m, --mean M         the mean difference must be below M/255 (default 0.5;\n"
    "                       0: must be 0)\n"
    "  -e, --exact          every byte equal: --tolerance 0 --share 100 --mean 0\n"
    "where:\n"
    "  -c, --crop X,Y       compare IMAGE with the rectangle of REFERENCE of IMAGE's\n"
    "                       size whose top left corner is (X,Y), e.g. a window's\n"
    "                       client area in a screenshot (default 0,0 when the sizes\n"
    "                       differ; equal sizes are compared whole)\n"
    "  -r, --offset R       also try every corner within R pixels of it, and keep\n"
    "                       the best (for hand-cropped screenshots; default 0)\n"
    "output:\n"
    "  -j, --json           print the figures as one JSON object instead\n"
    "  -d, --diff FILE      write a heat map of the differences (PNG or PPM): equal\n"
    "                       pixels dimmed, within the tolerance blue, beyond it red\n"
    "                       to yellow as the difference grows\n"
    "  -b, --side-by-side FILE  write IMAGE | REFERENCE | heat map\n"
    "  -q, --quiet          print nothing; the exit status says it\n"
    "  -i, --identify       print IMAGE's size as WxH and exit (REFERENCE not needed)\n"
    "  -h, --help           this text;  -V, --version  the version\n"
    "\n"
    "Exit status: 0 the rule holds, 1 it does not (also when the sizes cannot be\n"
    "compared), 2 bad usage or an image that cannot be read or written.\n";

static int usage_error(const char *what, const char *arg)
{
    fprintf(stderr, "ffcompare: %s '%s' (try --help)\n", what, arg);
    return 2;
}

static int parse_number(const char *s, double lo, double hi, double *out)
{
    double v;
    if (ff__string_double(s, 0, &v) != FF__NUMBER_OK || !(v >= lo && v <= hi)) return -1;
    *out = v;
    return 0;
}

static int parse_int(const char *s, long lo, long hi, int *out)
{
    long v;
    if (ff__string_long(s, lo, hi, &v) != FF__NUMBER_OK) return -1;
    *out = (int)v;
    return 0;
}

/* A JSON string: the name with quotes, backslashes and control characters
** escaped. */
static void json_string(const char *s)
{
    putchar('"');
    for (const unsigned char *c = (const unsigned char *)s; *c; c++) {
        if (*c == '"' || *c == '\\') printf("\\%c", *c);
        else if (*c < 0x20) printf("\\u%04x", *c);
        else putchar(*c);
    }
    putchar('"');
}

typedef struct options {
    ff_compare_rule rule;
    int crop, crop_x, crop_y, radius, json, quiet, identify;
    const char *diff, *side, *image, *reference;
} options;

static int parse_args(int argc, char **argv, options *o)
{
    static const struct option longs[] = {
        { "tolerance", required_argument, NULL, 't' }, { "share", required_argument, NULL, 's' },
        { "mean", required_argument, NULL, 'm' },      { "exact", no_argument, NULL, 'e' },
        { "crop", required_argument, NULL, 'c' },      { "offset", required_argument, NULL, 'r' },
        { "json", no_argument, NULL, 'j' },            { "diff", required_argument, NULL, 'd' },
        { "side-by-side", required_argument, NULL, 'b' },
        { "quiet", no_argument, NULL, 'q' },           { "help", no_argument, NULL, 'h' },
        { "identify", no_argument, NULL, 'i' },
        { "version", no_argument, NULL, 'V' },         { NULL, 0, NULL, 0 },
    };
    const ff_compare_rule project = FF_COMPARE_RULE_PROJECT, exact = FF_COMPARE_RULE_EXACT;
    memset(o, 0, sizeof *o);
    o->rule = project;
    opterr = 0;
    int c;
    while ((c = getopt_long(argc, argv, ":t:s:m:ec:r:jd:b:qihV", longs, NULL)) != -1) {
        double d;
        switch (c) {
        case 't':
            if (parse_int(optarg, 0, 255, &o->rule.tolerance))
                return usage_error("--tolerance must be a whole number from 0 to 255, not", optarg);
            break;
        case 's':
            if (parse_number(optarg, 0, 100, &d))
                return usage_error("--share must be a percentage from 0 to 100, not", optarg);
            o->rule.share = d;
            break;
        case 'm':
            if (parse_number(optarg, 0, 255, &d))
                return usage_error("--mean must be a number from 0 to 255, not", optarg);
            o->rule.mean = d;
            break;
        case 'e': o->rule = exact; break;
        case 'c': {
            char *comma = strchr(optarg, ',');
            if (!comma) return usage_error("--crop needs X,Y, not", optarg);
            *comma = 0;
            const int bad = parse_int(optarg, 0, FF_IMAGE_MAX_SIDE, &o->crop_x) ||
                            parse_int(comma + 1, 0, FF_IMAGE_MAX_SIDE, &o->crop_y);
            *comma = ',';
            if (bad) return usage_error("--crop needs X,Y, two whole numbers from 0, not", optarg);
            o->crop = 1;
            break;
        }
        case 'r':
            if (parse_int(optarg, 0, 64, &o->radius))
                return usage_error("--offset must be a whole number from 0 to 64, not", optarg);
            break;
        case 'j': o->json = 1; break;
        case 'd': o->diff = optarg; break;
        case 'b': o->side = optarg; break;
        case 'q': o->quiet = 1; break;
        case 'i': o->identify = 1; break;
        case 'h': fputs(usage, stdout); exit(0);
        case 'V': printf("ffcompare %s\n", ff_version()); exit(0);
        case ':': return usage_error("this option needs a value:", argv[optind - 1]);
        default: return usage_error("unknown option", argv[optind - 1]);
        }
    }
    if (argc - optind != (o->identify ? 1 : 2)) {
        fputs(usage, stderr);
        return 2;
    }
    o->image = argv[optind];
    o->reference = o->identify ? NULL : argv[optind + 1];
    return 0;
}

static void print_figures(const options *o, const ff_compare_stats *st, int w, int h, int rw,
                          int rh, int holds, int comparable)
{
    const double share = comparable ? ff_compare_share(st) : 0.0;
    if (o->json) {
        printf("{\"image\": ");
        json_string(o->image);
        printf(", \"reference\": ");
        json_string(o->reference);
        printf(", \"size\": [%d, %d], \"reference_size\": [%d, %d]", w, h, rw, rh);
        if (comparable)
            printf(", \"offset\": [%d, %d], \"pixels\": %ld, \"within\": %ld, \"share\": %.4f, "
                   "\"differing\": %ld, \"max\": %d, \"mean\": %.4f",
                   st->offset_x, st->offset_y, st->pixels, st->within, share, st->differing,
                   st->max_diff, st->mean);
        printf(", \"rule\": {\"tolerance\": %d, \"share\": %g, \"mean\": %g}, \"match\": %s}\n",
               o->rule.tolerance, o->rule.share, o->rule.mean, holds ? "true" : "false");
        return;
    }
    if (!comparable) {
        printf("differ: sizes %dx%d and %dx%d cannot be compared%s  %s %s\n", w, h, rw, rh,
               o->crop ? " at that corner" : "", o->image, o->reference);
        return;
    }
    char line[512];
    ff_compare_describe(&o->rule, st, line, sizeof line);
    printf("%s", line);
    printf("  %s %s\n", o->image, o->reference);
}

int main(int argc, char **argv)
{
    options o;
    int rc = parse_args(argc, argv, &o);
    if (rc) return rc;
    int w, h, rw, rh;
    uint8_t *img = NULL, *ref = NULL;
    ff_error err;
    if (o.identify) {
        if (ff_image_load_rgb(o.image, &w, &h, &img, &err) != 0) {
            fprintf(stderr, "ffcompare: %s\n", err.msg);
            return 2;
        }
        printf("%dx%d\n", w, h);
        free(img);
        return 0;
    }
    if (ff_image_load_rgb(o.image, &w, &h, &img, &err) != 0 ||
        ff_image_load_rgb(o.reference, &rw, &rh, &ref, &err) != 0) {
        fprintf(stderr, "ffcompare: %s\n", err.msg);
        free(img);
        return 2;
    }
    /* Equal sizes are compared whole unless a corner is given; otherwise
    ** the image is laid on the reference at the corner (0,0 by default). */
    const int cx = o.crop ? o.crop_x : 0, cy = o.crop ? o.crop_y : 0;
    ff_compare_stats st;
    const int comparable =
        ff_compare_search(img, w, h, ref, rw, rh, cx, cy, o.radius, o.rule.tolerance, &st) == 0;
    const int holds = comparable && ff_compare_holds(&o.rule, &st);
    if (!o.quiet) print_figures(&o, &st, w, h, rw, rh, holds, comparable);
    rc = holds ? 0 : 1;
    if (comparable && (o.diff || o.side)) {
        const size_t n = (size_t)w * (size_t)h * 3;
        uint8_t *heat = malloc(n), *side = o.side ? malloc(3 * n) : NULL;
        if (!heat || (o.side && !side)) {
            fprintf(stderr, "ffcompare: out of memory for the difference pictures\n");
            rc = 2;
        } else {
            ff_compare_heat_map(img, w, h, ref, rw, st.offset_x, st.offset_y, o.rule.tolerance, heat);
            if (o.diff && ff_image_write(o.diff, heat, w, h, &err) != 0) {
                fprintf(stderr, "ffcompare: %s\n", err.msg);
                rc = 2;
            }
            if (side) {
                for (int y = 0; y < h; y++) {
                    uint8_t *row = side + 9 * (size_t)w * (size_t)y;
                    const size_t line = 3 * (size_t)w;
                    memcpy(row, img + line * (size_t)y, line);
                    memcpy(row + line,
                           ref + 3 * ((size_t)(st.offset_y + y) * (size_t)rw + (size_t)st.offset_x),
                           line);
                    memcpy(row + 2 * line, heat + line * (size_t)y, line);
                }
                if (ff_image_write(o.side, side, 3 * w, h, &err) != 0) {
                    fprintf(stderr, "ffcompare: %s\n", err.msg);
                    rc = 2;
                }
            }
        }
        free(heat);
        free(side);
    }
    free(img);
    free(ref);
    return rc;
}
