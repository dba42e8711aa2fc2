/*
** ld_files.c: the models and textures a scene names, found (the scene's
** folder, as given, the search folders; every missing file reported at
** once, with near misses), kept inside the sandbox and the budget, and
** loaded once each however their names are spelt (device and inode).
*/
#define _XOPEN_SOURCE 700
#include "loader.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <errno.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ff.h"
#include "ff_file.h"
#include "ff_image.h"
#include "../io/suggest.h"

/* ---- files ------------------------------------------------------------------ */

/* The k-th search folder (search_dir, then search_dirs), or NULL. */
static const char *search_at(const loader *ld, size_t k)
{
    if (!ld->opt) return NULL;
    if (ld->opt->search_dir) {
        if (k == 0) return ld->opt->search_dir;
        k--;
    }
    return k < ld->opt->search_count ? ld->opt->search_dirs[k] : NULL;
}

/* The first existing path among: scene folder + file, file, each search
** folder + file (with --sandbox, not the file as given). 0 found, 1 not
** found, -1 a name too long for a path (*why says so). */
static int resolve(loader *ld, const char *file, char *out, size_t size, const char **why)
{
    const int sandbox = ld->opt && ld->opt->sandbox, relative = file[0] != '/';
    /* "" stands for the name as it is (from the current folder). */
    const char *first[2] = { relative ? ld->dir : NULL,
                             sandbox || (relative && !ld->dir[0]) ? NULL : "" };
    for (size_t k = 0;; k++) {
        const char *base = k < 2 ? first[k] : relative ? search_at(ld, k - 2) : NULL;
        if (k >= 2 && !base) return 1;
        if (!base) continue;
        const int n = base[0] ? snprintf(out, size, "%s/%s", base, file) : snprintf(out, size, "%s", file);
        if (n < 0 || (size_t)n >= size) {
            /* Cut short, it could name another file that exists. */
            *why = "the name is too long for a path";
            return -1;
        }
        if (access(out, F_OK) == 0) return 0;
    }
}

/* Whether real (a resolved path) lies inside folder dir ("" the current). */
static int inside(const char *real, const char *dir)
{
    char *base = realpath(dir[0] ? dir : ".", NULL);
    if (!base) return 0;
    const size_t n = strlen(base);
    const int in = !strncmp(real, base, n) && (real[n] == '/' || real[n] == '\0' || n == 1);
    free(base);
    return in;
}

/* --sandbox: the file must be named relative, without "..", and be, links
** followed, inside the scene's folder or the search folder (sandboxed). */
static int sandbox_name(loader *ld, const xmlNode *node, const char *what, const char *file)
{
    if (file[0] == '/')
        return ff__ld_fail(ld, node, "%s file '%s': an absolute name is not read with --sandbox",
                       what, file);
    for (const char *c = file; (c = strstr(c, "..")) != NULL; c += 2)
        if ((c == file || c[-1] == '/') && (c[2] == '/' || c[2] == '\0'))
            return ff__ld_fail(ld, node, "%s file '%s': '..' is not followed with --sandbox", what,
                           file);
    return 0;
}

static int sandboxed(loader *ld, const xmlNode *node, const char *what, const char *file,
                     const char *path)
{
    char *real = realpath(path, NULL);
    int ok = real && inside(real, ld->dir);
    for (size_t k = 0; real && !ok && search_at(ld, k); k++) ok = inside(real, search_at(ld, k));
    free(real);
    if (!ok)
        return ff__ld_fail(ld, node, "%s file '%s' leads out of the scene's folder (a symbolic "
                       "link?); not read with --sandbox", what, file);
    return 0;
}

static void where_looked(const loader *ld, char *buf, size_t size)
{
    const int sandbox = ld->opt && ld->opt->sandbox;
    int n = snprintf(buf, size, "looked in '%s'", ld->dir[0] ? ld->dir : ".");
    if (ld->dir[0] && !sandbox && n >= 0 && (size_t)n < size)
        n += snprintf(buf + n, size - (size_t)n, " and '.'");
    for (size_t k = 0; search_at(ld, k) && n >= 0 && (size_t)n < size; k++)
        n += snprintf(buf + n, size - (size_t)n, " and '%s'", search_at(ld, k));
}

/* What the user likely meant by a file that is not there: the name with /
** for \ (a Windows path), or a file of the same name in another case.
** Empty if nothing comes close. */
static void near_miss(loader *ld, const char *file, char *out, size_t size)
{
    out[0] = '\0';
    char fixed[4096], path[4096];
    const char *why;
    if (strchr(file, '\\') && strlen(file) < sizeof fixed) {
        strcpy(fixed, file);
        for (char *c = fixed; *c; c++)
            if (*c == '\\') *c = '/';
        snprintf(out, size, "; a Windows path? folders are separated by '/'%s",
                 resolve(ld, fixed, path, sizeof path, &why) == 0 ? ", and that file is there" : "");
        return;
    }
    /* Another case: the folder it would be in, read for a name equal but for case. */
    const char *slash = strrchr(file, '/');
    const char *base = slash ? slash + 1 : file;
    char dir[4096];
    const int n = slash ? snprintf(dir, sizeof dir, "%s%s%.*s", file[0] == '/' ? "" : ld->dir,
                                   file[0] == '/' || !ld->dir[0] ? "" : "/", (int)(slash - file), file)
                        : snprintf(dir, sizeof dir, "%s", ld->dir[0] ? ld->dir : ".");
    if (n < 0 || (size_t)n >= sizeof dir) return;
    DIR *d = opendir(dir[0] ? dir : "/");
    if (!d) return;
    for (struct dirent *e; (e = readdir(d)) != NULL;)
        if (!strcasecmp(e->d_name, base) && strcmp(e->d_name, base)) {
            snprintf(out, size, "; did you mean '%.*s%.255s'? (names are case-sensitive here)",
                     slash ? (int)(slash - file + 1 < 256 ? slash - file + 1 : 256) : 0, file, e->d_name);
            break;
        }
    closedir(d);
}

/* A file the scene names is not there: noted, and the load goes on, so
** that every missing file is reported at once (load_buffer ends it). */
static int missing(loader *ld, const xmlNode *node, const char *what, const char *file)
{
    char hint[600];
    near_miss(ld, file, hint, sizeof hint);
    char note[1024];
    snprintf(note, sizeof note, "%s '%.300s' (line %ld%.600s)", what, file,
             node ? (long)xmlGetLineNo(node) : 0L, hint);
    if (ld->missing_count == 0) {
        /* The first in full, as the message is when it is the only one. */
        char looked[1024];
        where_looked(ld, looked, sizeof looked);
        ff__ld_fail(ld, node, "%s file '%s' not found (%s)%s", what, file, looked, hint);
        snprintf(ld->first_missing, sizeof ld->first_missing, "%s", ld->err ? ld->err->msg : file);
        snprintf(ld->looked, sizeof ld->looked, "%s", looked);
    }
    /* As many as fit; the count says how many there are. */
    const size_t used = strlen(ld->missing_list), len = strlen(note);
    if (used + len + 3 < sizeof ld->missing_list) {
        if (used) memcpy(ld->missing_list + used, ", ", 2);
        memcpy(ld->missing_list + used + (used ? 2 : 0), note, len + 1);
    }
    ld->missing_count++;
    return 1;
}

/* Resolves `file` into path and names the file it is, or fails naming
** where it looked (1: missing, noted; the caller goes on without it). */
static int find_file(loader *ld, const xmlNode *node, const char *what, const char *file,
                     char *path, size_t size, ld_file_id *id)
{
    const char *why = NULL;
    if (ld->opt && ld->opt->sandbox && sandbox_name(ld, node, what, file) != 0) return -1;
    const int found = resolve(ld, file, path, size, &why);
    if (found < 0) return ff__ld_fail(ld, node, "%s file '%.64s...': %s", what, file, why);
    if (found > 0) return missing(ld, node, what, file);
    if (ld->opt && ld->opt->sandbox && sandboxed(ld, node, what, file, path) != 0) return -1;
    struct stat st;
    if (stat(path, &st) != 0) return ff__ld_fail(ld, node, "%s: %s", path, strerror(errno));
    id->dev = (unsigned long long)st.st_dev;
    id->ino = (unsigned long long)st.st_ino;
    return 0;
}

/* The index of the file among n already read, or -1. */
static long known(const ld_file_id *ids, size_t n, const ld_file_id *id)
{
    for (size_t i = 0; i < n; i++)
        if (ids[i].dev == id->dev && ids[i].ino == id->ino) return (long)i;
    return -1;
}

static uint64_t budget(uint64_t set, uint64_t def)
{
    return set ? set : def;
}

int ff__ld_mesh(loader *ld, const xmlNode *node, const char *file, size_t *index)
{
    char path[4096];
    ld_file_id id;
    const int found = find_file(ld, node, "model", file, path, sizeof path, &id);
    if (found != 0) {
        *index = 0;                 /* never drawn: the load fails at its end */
        return found < 0 ? -1 : 0;
    }
    ff_scene *s = ld->scene;
    const long seen = known(ld->mesh_ids, s->mesh_count, &id);
    if (seen >= 0) {
        *index = (size_t)seen;
        return 0;
    }
    ff_mesh m;
    ff_error e;
    if (ff_mesh_read_file(&m, path, &e) != 0) return ff__ld_fail(ld, node, "%s", e.msg);
    const uint64_t limit = budget(ld->opt ? ld->opt->max_vertices : 0, FF_SCENE_MAX_VERTICES);
    if (ld->vertices + m.count > limit) {
        ff_mesh_free(&m);
        return ff__ld_fail(ld, node, "%s: the scene's models would hold %llu vertices, over the "
                       "limit of %llu (--max-vertices raises it)", path,
                       (unsigned long long)(ld->vertices + m.count), (unsigned long long)limit);
    }
    ff_mesh *grown = realloc(s->meshes, (s->mesh_count + 1) * sizeof *grown);
    if (grown) s->meshes = grown;
    char **names = grown ? realloc(s->mesh_paths, (s->mesh_count + 1) * sizeof *names) : NULL;
    if (names) s->mesh_paths = names;
    ld_file_id *ids = names ? realloc(ld->mesh_ids, (s->mesh_count + 1) * sizeof *ids) : NULL;
    if (ids) ld->mesh_ids = ids;
    char *copy = strdup(path);
    if (!grown || !names || !ids || !copy) {
        free(copy);
        ff_mesh_free(&m);
        return ff__ld_fail(ld, node, "out of memory");
    }
    ld->vertices += m.count;
    s->meshes[s->mesh_count] = m;
    s->mesh_paths[s->mesh_count] = copy;
    ld->mesh_ids[s->mesh_count] = id;
    *index = s->mesh_count++;
    return 0;
}

int ff__ld_texture(loader *ld, const xmlNode *node, const char *file, long *index)
{
    char path[4096];
    ld_file_id id;
    const int found = find_file(ld, node, "texture", file, path, sizeof path, &id);
    if (found != 0) {
        *index = -1;
        return found < 0 ? -1 : 0;
    }
    ff_scene *s = ld->scene;
    const long seen = known(ld->texture_ids, s->texture_count, &id);
    if (seen >= 0) {
        *index = seen;
        return 0;
    }
    ff_texture_image img;
    ff_error e;
    if (ff_image_load_texture(path, &img.width, &img.height, &img.rgba, &e) != 0)
        return ff__ld_fail(ld, node, "%s", e.msg);
    const uint64_t texels = (uint64_t)img.width * (uint64_t)img.height;
    const uint64_t limit = budget(ld->opt ? ld->opt->max_texels : 0, FF_SCENE_MAX_TEXELS);
    if (ld->texels + texels > limit) {
        free(img.rgba);
        return ff__ld_fail(ld, node, "%s: the scene's textures would hold %llu texels, over the "
                       "limit of %llu (--max-texels raises it)", path,
                       (unsigned long long)(ld->texels + texels), (unsigned long long)limit);
    }
    img.path = strdup(path);
    ff_texture_image *grown = realloc(s->textures, (s->texture_count + 1) * sizeof *grown);
    if (grown) s->textures = grown;
    ld_file_id *ids = grown ? realloc(ld->texture_ids, (s->texture_count + 1) * sizeof *ids) : NULL;
    if (ids) ld->texture_ids = ids;
    if (!grown || !ids || !img.path) {
        free(img.rgba);
        free(img.path);
        return ff__ld_fail(ld, node, "out of memory");
    }
    ld->texels += texels;
    s->textures[s->texture_count] = img;
    ld->texture_ids[s->texture_count] = id;
    *index = (long)s->texture_count++;
    return 0;
}
