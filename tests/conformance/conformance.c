/*
** conformance: renders every case on our pipeline and on Mesa (OSMesa or EGL, mesa_backend.h) at
** several sizes and compares the frames under the project's rule
** (doc/matching.md, ff_compare.h): a frame matches when at least 99.9 % of
** its pixels are within 2/255 of Mesa's on every channel and the mean
** absolute error is below 0.5/255.
**
** usage: conformance [--sizes WxH,...] [--case NAME] [--out DIR] [--quiet] [--save-all]
**                    [--scenes LIST] [--peers DIR] [--search DIR]
** With --scenes, it also renders each scene file of LIST (lines "PATH TIME
** WxH [--axes] [--wireframe] [--lenient]", PATH may start with $PEERS) on
** both renderers through the same scene walk, and reports it the same way.
** Mesa's driver comes from GALLIUM_DRIVER (default llvmpipe, the pixel
** reference). For each case and size it prints the share of pixels within 0,
** 1 and 2 of 255, the largest difference, the mean error, and the number of
** pixels covered in one frame but not the other (background is black);
** failing cases (every case with --save-all) get ours/mesa/difference PNGs in DIR. Exit status 1 if any
** case fails, other than the known deviations from the GL spec.
*/
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <stb_image_write.h>

#include "cases.h"
#include "ff.h"
#include "ff_compare.h"
#include "ff_gl.h"
#include "ff_scene.h"
#include "mesa_backend.h"

/* The Mesa build the reference figures were taken with (Debian 12). */
#define PINNED_MESA "Mesa 22.3.6"

typedef struct compare_stats {
    double within[3];       /* share of pixels with max channel difference <= 0, 1, 2 */
    int max_diff;
    double mean;            /* mean absolute difference over all channels, in 1/255 */
    long coverage;          /* pixels black in one frame and not in the other */
} compare_stats;

static void compare(const uint8_t *a, const uint8_t *b, int w, int h, compare_stats *st,
                    uint8_t *diff)
{
    long n = (long)w * h, within[3] = { 0, 0, 0 }, sum = 0, cov = 0;
    int maxd = 0;
    for (long i = 0; i < n; i++) {
        int m = 0;
        for (int c = 0; c < 3; c++) {
            int d = abs((int)a[3 * i + c] - (int)b[3 * i + c]);
            sum += d;
            if (d > m) m = d;
            if (diff) diff[3 * i + c] = (uint8_t)(d * 32 > 255 ? 255 : d * 32);
        }
        for (int k = 0; k < 3; k++)
            if (m <= k) within[k]++;
        if (m > maxd) maxd = m;
        int bg_a = !a[3 * i] && !a[3 * i + 1] && !a[3 * i + 2];
        int bg_b = !b[3 * i] && !b[3 * i + 1] && !b[3 * i + 2];
        if (bg_a != bg_b) cov++;
    }
    for (int k = 0; k < 3; k++) st->within[k] = 100.0 * (double)within[k] / (double)n;
    st->max_diff = maxd;
    st->mean = (double)sum / (3.0 * (double)n);
    st->coverage = cov;
}

/* The project's rule (ff_compare.h), the one ffcompare and render-frame
** --check apply. */
static int matches(const uint8_t *ours, const uint8_t *mesa, int w, int h)
{
    const ff_compare_rule rule = FF_COMPARE_RULE_PROJECT;
    ff_compare_stats st;
    ff_compare_rgb(ours, w, h, mesa, w, 0, 0, rule.tolerance, &st);
    return ff_compare_holds(&rule, &st);
}

/* Ours, through the fast pipeline, or the reference one (reference). */
static int render_ours(const conformance_case *c, int w, int h, uint8_t *rgb, int reference)
{
    ff_context *ctx;
    ff_error err;
    if (ff_context_create(&ctx, w, h, &err) != 0) {
        fprintf(stderr, "conformance: %s\n", err.msg);
        return -1;
    }
    ff_set_reference(ctx, reference);
    ff_gl gl;
    ff_gl_ours(&gl, ctx);
    c->draw(&gl);
    gl.read_rgb(gl.self, rgb);
    ff_context_destroy(ctx);
    return 0;
}

static int render_mesa(const conformance_case *c, int w, int h, uint8_t *rgb)
{
    ff_gl gl;
    mesa_backend *b = mesa_backend_create(w, h, &gl);
    if (!b) return -1;
    c->draw(&gl);
    gl.read_rgb(gl.self, rgb);
    mesa_backend_destroy(b);
    return 0;
}

typedef struct scene_job {
    const ff_scene *scene;
    ff_frame frame;
} scene_job;

/* Draws a loaded scene through gl (textures uploaded to that backend). */
static int draw_scene(const scene_job *job, const ff_gl *gl, uint8_t *rgb)
{
    ff_scene_textures tex;
    ff_error err;
    if (ff_scene_upload(job->scene, gl, &tex, &err) != 0) {
        fprintf(stderr, "conformance: %s\n", err.msg);
        return -1;
    }
    ff_scene_draw(job->scene, gl, &tex, &job->frame);
    gl->read_rgb(gl->self, rgb);
    ff_scene_textures_free(&tex);
    return 0;
}

static int scene_ours(const scene_job *job, uint8_t *rgb, int reference)
{
    ff_context *ctx;
    ff_error err;
    if (ff_context_create(&ctx, job->frame.width, job->frame.height, &err) != 0) return -1;
    ff_set_reference(ctx, reference);
    ff_gl gl;
    ff_gl_ours(&gl, ctx);
    const int rc = draw_scene(job, &gl, rgb);
    ff_context_destroy(ctx);
    return rc;
}

static int scene_mesa(const scene_job *job, uint8_t *rgb)
{
    ff_gl gl;
    mesa_backend *b = mesa_backend_create(job->frame.width, job->frame.height, &gl);
    if (!b) return -1;
    const int rc = draw_scene(job, &gl, rgb);
    mesa_backend_destroy(b);
    return rc;
}

static void write_png(const char *dir, const char *name, int w, int h, const char *what,
                      const uint8_t *rgb)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s_%dx%d_%s.png", dir, name, w, h, what);
    if (!stbi_write_png(path, w, h, 3, rgb, w * 3))
        fprintf(stderr, "conformance: cannot write %s\n", path);
}

int main(int argc, char **argv)
{
    const char *sizes = "64x64,160x120,257x131";
    const char *only = NULL, *out_dir = "build/conformance-out";
    int quiet = 0, save_all = 0;
    const char *scene_list = NULL, *peers = "../shared/peers", *search = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--sizes") && i + 1 < argc) sizes = argv[++i];
        else if (!strcmp(argv[i], "--case") && i + 1 < argc) only = argv[++i];
        else if (!strcmp(argv[i], "--out") && i + 1 < argc) out_dir = argv[++i];
        else if (!strcmp(argv[i], "--quiet")) quiet = 1;
        else if (!strcmp(argv[i], "--save-all")) save_all = 1;
        else if (!strcmp(argv[i], "--scenes") && i + 1 < argc) scene_list = argv[++i];
        else if (!strcmp(argv[i], "--peers") && i + 1 < argc) peers = argv[++i];
        else if (!strcmp(argv[i], "--search") && i + 1 < argc) search = argv[++i];
        else {
            fprintf(stderr, "usage: conformance [--sizes WxH,...] [--case NAME] [--out DIR] "
                            "[--quiet] [--save-all]\n");
            return 2;
        }
    }
    mkdir(out_dir, 0777);

    /* A first context, to name the driver. */
    ff_gl probe;
    mesa_backend *pb = mesa_backend_create(8, 8, &probe);
    if (!pb) return 1;
    const char *renderer = mesa_backend_renderer(), *version = mesa_backend_version();
    printf("reference: %s, OpenGL %s, through %s\n", renderer, version, mesa_backend_kind());
    if (!strstr(version, PINNED_MESA))
        printf("warning: the reference figures were taken with %s; this is %s\n", PINNED_MESA,
               version);
    mesa_backend_destroy(pb);

    printf("%-24s %-8s %8s %8s %8s %4s %6s %5s  %s\n", "case", "size", "=0", "<=1", "<=2",
           "max", "mean", "cov", "result");
    int failed = 0, passed = 0, deviations = 0, skipped = 0, reference_same = 0;
    char *list = strdup(sizes);
    for (int ci = 0; ci < conformance_case_count; ci++) {
        const conformance_case *c = &conformance_cases[ci];
        if (only && strcmp(only, c->name)) continue;
        char *save = NULL, *copy = strdup(list);
        for (char *tok = strtok_r(copy, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
            int w, h;
            if (sscanf(tok, "%dx%d", &w, &h) != 2 || w < 1 || h < 1) {
                fprintf(stderr, "conformance: bad size '%s'\n", tok);
                return 2;
            }
            size_t n = (size_t)w * (size_t)h * 3;
            uint8_t *ours = malloc(n), *mesa = malloc(n), *diff = malloc(n), *ref = malloc(n);
            if (render_ours(c, w, h, ours, 0) || render_ours(c, w, h, ref, 1) ||
                render_mesa(c, w, h, mesa))
                return 1;
            /* The reference pipeline gives the fast one's bytes. */
            if (memcmp(ours, ref, n) != 0) {
                printf("%-24s %-8s the reference pipeline differs from the fast one\n", c->name, tok);
                failed++;
            } else {
                reference_same++;
            }
            free(ref);
            compare_stats st;
            compare(ours, mesa, w, h, &st, diff);
            const int ok = matches(ours, mesa, w, h);
            const char *result = ok ? "match" : (c->flags & CASE_KNOWN_DEVIATION) ? "deviation" : "FAIL";
            if (!quiet || !ok)
                printf("%-24s %-8s %7.3f%% %7.3f%% %7.3f%% %4d %6.3f %5ld  %s\n", c->name, tok,
                       st.within[0], st.within[1], st.within[2], st.max_diff, st.mean,
                       st.coverage, result);
            if (!ok || save_all) {
                write_png(out_dir, c->name, w, h, "ours", ours);
                write_png(out_dir, c->name, w, h, "mesa", mesa);
                write_png(out_dir, c->name, w, h, "diff", diff);
            }
            if (ok) passed++;
            else if (c->flags & CASE_KNOWN_DEVIATION) deviations++;
            else failed++;
            free(ours);
            free(mesa);
            free(diff);
        }
        free(copy);
        if ((c->flags & CASE_KNOWN_DEVIATION) && c->note && !quiet)
            printf("%-24s known deviation: %s\n", "", c->note);
    }
    free(list);

    /* Scene files, through the same walk on both renderers. */
    FILE *sl = scene_list ? fopen(scene_list, "r") : NULL;
    if (scene_list && !sl) {
        fprintf(stderr, "conformance: cannot open %s\n", scene_list);
        return 2;
    }
    char line[2048];
    while (sl && fgets(line, sizeof line, sl)) {
        char rel[1024], path[2048], size[64], f1[32] = "", f2[32] = "", f3[32] = "";
        double t;
        if (line[0] == '#' || sscanf(line, "%1023s %lf %63s %31s %31s %31s", rel, &t, size, f1, f2, f3) < 3)
            continue;
        /* "known: why" at the end of a line marks a known difference. */
        const char *known = strstr(line, "known:");
        if (!strncmp(rel, "$PEERS/", 7)) {
            /* The assignment's files are not part of the repository: without
               them their cases are skipped, not failed. */
            struct stat pst;
            if (stat(peers, &pst) != 0 || !S_ISDIR(pst.st_mode)) {
                skipped++;
                continue;
            }
            snprintf(path, sizeof path, "%s/%s", peers, rel + 7);
        } else {
            snprintf(path, sizeof path, "%s", rel);
        }
        const char *flags[3] = { f1, f2, f3 };
        int axes = 0, wire = 0, lenient = 0;
        for (int k = 0; k < 3; k++) {
            axes |= !strcmp(flags[k], "--axes");
            wire |= !strcmp(flags[k], "--wireframe");
            lenient |= !strcmp(flags[k], "--lenient");
        }
        int w, h;
        if (sscanf(size, "%dx%d", &w, &h) != 2) continue;
        ff_scene scene;
        ff_error err;
        ff_load_options lo = { .lenient = lenient, .search_dir = search };
        if (ff_scene_load(&scene, path, &lo, &err) != 0) {
            printf("%-24s %-8s cannot load: %s\n", rel, size, err.msg);
            failed++;
            continue;
        }
        scene_job job = { &scene, { .time = t, .width = w, .height = h, .axes = axes, .wireframe = wire } };
        ff_scene_default_camera(&scene, t, (double)w / h, &job.frame.camera);
        size_t n = (size_t)w * (size_t)h * 3;
        uint8_t *ours = malloc(n), *mesa = malloc(n), *diff = malloc(n), *ref = malloc(n);
        if (scene_ours(&job, ours, 0) || scene_ours(&job, ref, 1) || scene_mesa(&job, mesa)) return 1;
        if (memcmp(ours, ref, n) != 0) {
            printf("%-24s %-8s the reference pipeline differs from the fast one\n", rel, size);
            failed++;
        } else {
            reference_same++;
        }
        free(ref);
        compare_stats st;
        compare(ours, mesa, w, h, &st, diff);
        const int ok = matches(ours, mesa, w, h);
        const char *base = strrchr(rel, '/') ? strrchr(rel, '/') + 1 : rel;
        char label[256];
        snprintf(label, sizeof label, "%.200s@%g", base, t);
        printf("%-24s %-8s %7.3f%% %7.3f%% %7.3f%% %4d %6.3f %5ld  %s%s%s\n", label, size,
               st.within[0], st.within[1], st.within[2], st.max_diff, st.mean, st.coverage,
               ok ? "match" : known ? "known difference" : "FAIL", wire ? " (wireframe)" : "",
               axes ? " (axes)" : "");
        if (!ok && known && !quiet) printf("%-24s %s", "", known);
        if (!ok || save_all) {
            write_png(out_dir, base, w, h, "ours", ours);
            write_png(out_dir, base, w, h, "mesa", mesa);
            write_png(out_dir, base, w, h, "diff", diff);
        }
        if (ok) passed++;
        else if (known) deviations++;
        else failed++;
        free(ours);
        free(mesa);
        free(diff);
        ff_scene_free(&scene);
    }
    if (sl) fclose(sl);
    if (skipped)
        printf("conformance: skipped %d scene(s) of the assignment's files: %s not found "
               "(pass --peers DIR, or set FF_SHARED for make test)\n", skipped, peers);
    printf("conformance: %d passed, %d failed, %d known deviations (images of failures in %s)\n",
           passed, failed, deviations, out_dir);
    printf("conformance: %d frames the same bytes through the reference pipeline\n", reference_same);
    if (skipped) printf("%d passed, %d failed, %d skipped\n", passed + deviations, failed, skipped);
    else printf("%d passed, %d failed\n", passed + deviations, failed);
    return failed ? 1 : 0;
}
