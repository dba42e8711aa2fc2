/*
** loader.c: reading a scene file: the XML parse, the helpers both dialect
** readers use, and loading each model and texture once (see ff_scene.h).
**
** libxml2 is asked for no network access and no DTD loading, and a document
** with a DOCTYPE is refused outright: scenes need neither, and it closes the
** door on external entities and entity-expansion bombs.
*/
#define _XOPEN_SOURCE 700
#include "loader.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>
#include <libxml/parser.h>

#include "ff.h"
#include "ff_file.h"
#include "ff_image.h"
#include "../io/c_locale.h"
#include "prescan.h"
#include "../io/suggest.h"

/* ---- messages ----------------------------------------------------------- */

static long line_of(const xmlNode *node) { return node ? xmlGetLineNo(node) : 0; }

static void format_at(loader *ld, const xmlNode *node, char *buf, size_t size,
                      const char *fmt, va_list ap)
{
    int n = node ? snprintf(buf, size, "%s:%ld: <%s>: ", ld->path, line_of(node),
                            (const char *)node->name)
                 : snprintf(buf, size, "%s: ", ld->path);
    if (n < 0) n = 0;
    if ((size_t)n < size) vsnprintf(buf + n, size - (size_t)n, fmt, ap);
}

/* Through ff_fail, so that the message is one line (ff_error.h). */
int ld_fail(loader *ld, const xmlNode *node, const char *fmt, ...)
{
    char buf[sizeof ld->err->msg];
    va_list ap;
    va_start(ap, fmt);
    format_at(ld, node, buf, sizeof buf, fmt, ap);
    va_end(ap);
    return ff_fail(ld->err, "%s", buf);
}

void ld_note(loader *ld, const char *message)
{
    ff_scene *s = ld->scene;
    char **w = realloc(s->warnings, (s->warning_count + 1) * sizeof *w);
    if (!w) return;
    s->warnings = w;
    s->warnings[s->warning_count] = strdup(message);
    if (s->warnings[s->warning_count]) s->warning_count++;
}

void ld_warn(loader *ld, const xmlNode *node, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    format_at(ld, node, buf, sizeof buf, fmt, ap);
    va_end(ap);
    ff_error line;
    ff_fail(&line, "%s", buf);
    ld_note(ld, line.msg);
}

/* ---- elements and attributes --------------------------------------------- */

int ld_is(const xmlNode *node, const char *name)
{
    return node && node->type == XML_ELEMENT_NODE &&
           xmlStrcasecmp(node->name, (const xmlChar *)name) == 0;
}

const xmlNode *ld_next(loader *ld, const xmlNode *n)
{
    for (; n; n = n->next) {
        if (n->type == XML_ELEMENT_NODE) return n;
        if (n->type == XML_TEXT_NODE && n->content) {
            const char *c = (const char *)n->content;
            while (*c == ' ' || *c == '\t' || *c == '\r' || *c == '\n') c++;
            if (*c) ld_warn(ld, n->parent, "text '%.20s' inside the element is ignored", c);
        }
    }
    return NULL;
}

char *ld_attr(const xmlNode *node, const char *name)
{
    for (const xmlAttr *a = node->properties; a; a = a->next)
        if (xmlStrcasecmp(a->name, (const xmlChar *)name) == 0)
            return (char *)xmlNodeListGetString(node->doc, a->children, 1);
    return NULL;
}

int ld_has(const xmlNode *node, const char *name)
{
    for (const xmlAttr *a = node->properties; a; a = a->next)
        if (xmlStrcasecmp(a->name, (const xmlChar *)name) == 0) return 1;
    return 0;
}

int ld_number(loader *ld, const xmlNode *node, const char *const *names, int required,
              double def, double *out)
{
    for (int i = 0; names[i]; i++) {
        char *v = ld_attr(node, names[i]);
        if (!v) continue;
        char *end;
        errno = 0;
        const double d = strtod(v, &end);
        while (*end == ' ' || *end == '\t') end++;
        const int bad = end == v || *end != '\0';
        if (bad || !isfinite(d) || !isfinite((float)d)) {
            ld_fail(ld, node, "attribute '%s' is not a %snumber: '%s'", names[i],
                    bad ? "" : "finite ", v);
            xmlFree(v);
            return -1;
        }
        xmlFree(v);
        *out = d;
        return 0;
    }
    if (required) return ld_fail(ld, node, "missing attribute '%s'", names[0]);
    *out = def;
    return 0;
}

int ld_number1(loader *ld, const xmlNode *node, const char *name, int required, double def,
               double *out)
{
    const char *names[2] = { name, NULL };
    return ld_number(ld, node, names, required, def, out);
}

int ld_bool(loader *ld, const xmlNode *node, const char *name, int def, int *out)
{
    char *v = ld_attr(node, name);
    *out = def;
    if (!v) return 0;
    static const char *yes[] = { "true", "yes", "1", NULL }, *no[] = { "false", "no", "0", NULL };
    int found = 0;
    for (int i = 0; yes[i]; i++)
        if (!xmlStrcasecmp((const xmlChar *)v, (const xmlChar *)yes[i])) { *out = 1; found = 1; }
    for (int i = 0; no[i]; i++)
        if (!xmlStrcasecmp((const xmlChar *)v, (const xmlChar *)no[i])) { *out = 0; found = 1; }
    if (!found) {
        ld_fail(ld, node, "attribute '%s' must be true or false, got '%s'", name, v);
        xmlFree(v);
        return -1;
    }
    xmlFree(v);
    return 0;
}

void ld_known_attrs(loader *ld, const xmlNode *node, const char *const *known)
{
    size_t n = 0;
    while (known[n]) n++;
    for (const xmlAttr *a = node->properties; a; a = a->next) {
        int ok = 0;
        for (int i = 0; known[i] && !ok; i++)
            ok = xmlStrcasecmp(a->name, (const xmlChar *)known[i]) == 0;
        if (ok) continue;
        const char *near = ff__suggest((const char *)a->name, known, n);
        if (near)
            ld_warn(ld, node, "unknown attribute '%s' ignored; did you mean '%s'?",
                    (const char *)a->name, near);
        else
            ld_warn(ld, node, "unknown attribute '%s' ignored", (const char *)a->name);
    }
}

/* Every element name of both dialects, for "did you mean". */
static const char *const element_names[] = {
    "world", "scene", "window", "camera", "position", "lookAt", "up", "projection", "group",
    "transform", "translate", "rotate", "scale", "point", "models", "model", "texture", "color",
    "colour", "diffuse", "ambient", "specular", "emissive", "shininess", "lights", "light",
    "eixos", "axes", "skybox",
};

int ld_unexpected(loader *ld, const xmlNode *node, const char *parent)
{
    const char *near = ff__suggest((const char *)node->name, element_names,
                                   sizeof element_names / sizeof element_names[0]);
    if (near && xmlStrcasecmp(node->name, (const xmlChar *)near))
        return ld_fail(ld, node, "unexpected element inside <%s>; did you mean <%s>?", parent, near);
    return ld_fail(ld, node, "unexpected element inside <%s>", parent);
}

void *ld_push(loader *ld, void **array, size_t *count, size_t sz)
{
    void *grown = realloc(*array, (*count + 1) * sz);
    if (!grown) {
        ld_fail(ld, NULL, "out of memory");
        return NULL;
    }
    *array = grown;
    void *item = (char *)grown + *count * sz;
    memset(item, 0, sz);
    (*count)++;
    return item;
}

int ld_enter_group(loader *ld, const xmlNode *node)
{
    if (ld->depth >= FF_MAX_GROUP_DEPTH)
        return ld_fail(ld, node, "groups nested more than %d deep (the matrix stack holds %d)",
                       FF_MAX_GROUP_DEPTH, FF_MATRIX_STACK_DEPTH);
    ld->depth++;
    return 0;
}

int ld_light_slot(loader *ld, const xmlNode *node)
{
    if (ld->total_lights >= FF_MAX_LIGHTS)
        return ld_fail(ld, node, "more than %d lights (GL_LIGHT0 to GL_LIGHT%d)",
                       FF_MAX_LIGHTS, FF_MAX_LIGHTS - 1);
    ld->total_lights++;
    return 0;
}

int ld_light_type(loader *ld, const xmlNode *node, ff_light_desc *l, const char *spelling)
{
    char *type = ld_attr(node, "type");
    if (!type) return ld_fail(ld, node, "missing attribute 'type'");
    const xmlChar *t = (const xmlChar *)type;
    int rc = 0;
    if (!xmlStrcasecmp(t, (const xmlChar *)"point")) l->kind = FF_LIGHT_POINT;
    else if (!xmlStrcasecmp(t, (const xmlChar *)"directional")) l->kind = FF_LIGHT_DIRECTIONAL;
    else if (!xmlStrcasecmp(t, (const xmlChar *)"spot") ||
             !xmlStrcasecmp(t, (const xmlChar *)"spotlight")) l->kind = FF_LIGHT_SPOT;
    else rc = ld_fail(ld, node, "unknown light type '%s' (%s)", type, spelling);
    xmlFree(type);
    return rc;
}

int ld_spot(loader *ld, const xmlNode *node, ff_light_desc *l)
{
    double v;
    /* GL_SPOT_CUTOFF is 0..90 or 180 (no spot), GL_SPOT_EXPONENT 0..128
    ** (GL §2.14.1, GL_INVALID_VALUE outside); a spot light needs a cutoff. */
    if (ld_number1(ld, node, "cutoff", 1, 0, &v)) return -1;
    if (!(v >= 0 && v <= 90))
        return ld_fail(ld, node, "cutoff must be from 0 to 90 degrees, got %g", v);
    l->cutoff = (float)v;
    if (ld_number1(ld, node, "exponent", 0, 0, &v)) return -1;
    if (!(v >= 0 && v <= 128))
        return ld_fail(ld, node, "exponent must be from 0 to 128, got %g", v);
    l->exponent = (float)v;
    return 0;
}

void ld_light_defaults(ff_light_desc *l)
{
    memset(l, 0, sizeof *l);
    l->ambient[3] = 1;
    for (int k = 0; k < 4; k++) l->diffuse[k] = l->specular[k] = 1;
    l->attenuation[0] = 1;
    l->cutoff = 180;
}

/* ---- transforms ------------------------------------------------------------ */

int ld_rotate(loader *ld, const xmlNode *node, const char *const axis[3], ff_transform *t)
{
    const char *ax[3][3] = { { axis[0], "x", NULL }, { axis[1], "y", NULL }, { axis[2], "z", NULL } };
    double a[3];
    for (int k = 0; k < 3; k++)
        if (ld_number(ld, node, ax[k], 0, 0, &a[k])) return -1;
    if (a[0] == 0 && a[1] == 0 && a[2] == 0)
        return ld_fail(ld, node, "the rotation axis is zero");
    t->line = line_of(node);
    for (int k = 0; k < 3; k++) t->v[k + 1] = (float)a[k];
    if (ld_has(node, "time")) {
        if (ld_has(node, "angle")) ld_warn(ld, node, "both 'time' and 'angle': 'angle' ignored");
        if (ld_number1(ld, node, "time", 1, 0, &t->period)) return -1;
        if (!(t->period > 0))
            return ld_fail(ld, node, "attribute 'time' must be positive, got %g", t->period);
        t->kind = FF_XF_TIMED_ROTATE;
        return 0;
    }
    double angle;
    if (ld_number1(ld, node, "angle", 0, 0, &angle)) return -1;
    if (!ld_has(node, "angle"))
        ld_warn(ld, node, "a <rotate> with neither 'angle' nor 'time' turns by 0 degrees");
    t->kind = FF_XF_ROTATE;
    t->v[0] = (float)angle;
    return 0;
}

int ld_translate(loader *ld, const xmlNode *node, ff_transform *t)
{
    t->line = line_of(node);
    if (!ld_has(node, "time")) {
        t->kind = FF_XF_TRANSLATE;
        const char *const names[3] = { "x", "y", "z" };
        for (int k = 0; k < 3; k++) {
            double v;
            if (ld_number1(ld, node, names[k], 0, 0, &v)) return -1;
            t->v[k] = (float)v;
        }
        LD_EACH(ld, c, node) return ld_fail(ld, c, "points need a 'time' on their <translate>");
        return 0;
    }
    t->kind = FF_XF_CURVE;
    if (ld_number1(ld, node, "time", 1, 0, &t->period)) return -1;
    if (!(t->period > 0))
        return ld_fail(ld, node, "attribute 'time' must be positive, got %g", t->period);
    if (ld_bool(ld, node, "align", 0, &t->align) || ld_bool(ld, node, "draw", 0, &t->draw_path))
        return -1;
    if (ld_has(node, "x") || ld_has(node, "y") || ld_has(node, "z"))
        ld_warn(ld, node, "x, y and z are ignored on a timed translate (the points define it)");
    size_t n = 0;
    LD_EACH(ld, c, node) {
        if (!ld_is(c, "point")) return ld_unexpected(ld, c, "translate");
        n++;
    }
    if (n < 4)
        return ld_fail(ld, node, "a timed translate needs at least 4 points, got %zu", n);
    t->points = malloc(n * 3 * sizeof *t->points);
    if (!t->points) return ld_fail(ld, node, "out of memory");
    static const char *known[] = { "x", "y", "z", NULL };
    LD_EACH(ld, c, node) {
        ld_known_attrs(ld, c, known);
        for (int k = 0; k < 3; k++) {
            double v;
            if (ld_number1(ld, c, known[k], 0, 0, &v)) return -1;
            t->points[3 * t->point_count + (size_t)k] = (float)v;
        }
        t->point_count++;
    }
    return 0;
}

int ld_scale(loader *ld, const xmlNode *node, ff_transform *t)
{
    t->line = line_of(node);
    t->kind = FF_XF_SCALE;
    const char *const names[3] = { "x", "y", "z" };
    for (int k = 0; k < 3; k++) {
        double v;
        if (ld_number1(ld, node, names[k], 0, 1, &v)) return -1;   /* missing: 1 */
        t->v[k] = (float)v;
    }
    return 0;
}

int ld_one_of_each(loader *ld, const ff_group *g)
{
    static const char *names[] = { "translate", "rotate", "scale", "rotate", "translate" };
    int seen[3] = { 0, 0, 0 };
    for (size_t i = 0; i < g->transform_count; i++) {
        const ff_xf_kind k = g->transforms[i].kind;
        const int slot = k == FF_XF_TRANSLATE || k == FF_XF_CURVE ? 0
                       : k == FF_XF_ROTATE || k == FF_XF_TIMED_ROTATE ? 1 : 2;
        /* GL's meaning is plain: each in document order, as the render
        ** contract says. The assignment's statement asks for one of each,
        ** so it is a warning (an error with --strict). */
        if (seen[slot]++ == 1) {
            ff_error note;
            ff_fail_at(&note, ld->path, g->transforms[i].line,
                       "<%s>: a second <%s> in one group; applied in document order (the "
                       "assignment asks for one transform of each kind)", names[k], names[k]);
            ld_note(ld, note.msg);
        }
    }
    return 0;
}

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
        return ld_fail(ld, node, "%s file '%s': an absolute name is not read with --sandbox",
                       what, file);
    for (const char *c = file; (c = strstr(c, "..")) != NULL; c += 2)
        if ((c == file || c[-1] == '/') && (c[2] == '/' || c[2] == '\0'))
            return ld_fail(ld, node, "%s file '%s': '..' is not followed with --sandbox", what,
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
        return ld_fail(ld, node, "%s file '%s' leads out of the scene's folder (a symbolic "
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
        ld_fail(ld, node, "%s file '%s' not found (%s)%s", what, file, looked, hint);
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
    if (found < 0) return ld_fail(ld, node, "%s file '%.64s...': %s", what, file, why);
    if (found > 0) return missing(ld, node, what, file);
    if (ld->opt && ld->opt->sandbox && sandboxed(ld, node, what, file, path) != 0) return -1;
    struct stat st;
    if (stat(path, &st) != 0) return ld_fail(ld, node, "%s: %s", path, strerror(errno));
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

int ld_mesh(loader *ld, const xmlNode *node, const char *file, size_t *index)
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
    if (ff_mesh_read_file(&m, path, &e) != 0) return ld_fail(ld, node, "%s", e.msg);
    const uint64_t limit = budget(ld->opt ? ld->opt->max_vertices : 0, FF_SCENE_MAX_VERTICES);
    if (ld->vertices + m.count > limit) {
        ff_mesh_free(&m);
        return ld_fail(ld, node, "%s: the scene's models would hold %llu vertices, over the "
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
        return ld_fail(ld, node, "out of memory");
    }
    ld->vertices += m.count;
    s->meshes[s->mesh_count] = m;
    s->mesh_paths[s->mesh_count] = copy;
    ld->mesh_ids[s->mesh_count] = id;
    *index = s->mesh_count++;
    return 0;
}

int ld_texture(loader *ld, const xmlNode *node, const char *file, long *index)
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
        return ld_fail(ld, node, "%s", e.msg);
    const uint64_t texels = (uint64_t)img.width * (uint64_t)img.height;
    const uint64_t limit = budget(ld->opt ? ld->opt->max_texels : 0, FF_SCENE_MAX_TEXELS);
    if (ld->texels + texels > limit) {
        free(img.rgba);
        return ld_fail(ld, node, "%s: the scene's textures would hold %llu texels, over the "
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
        return ld_fail(ld, node, "out of memory");
    }
    ld->texels += texels;
    s->textures[s->texture_count] = img;
    ld->texture_ids[s->texture_count] = id;
    *index = (long)s->texture_count++;
    return 0;
}

/* ---- the document ----------------------------------------------------------------- */

static void free_group(ff_group *g)
{
    for (size_t i = 0; i < g->transform_count; i++) free(g->transforms[i].points);
    free(g->transforms);
    free(g->models);
    for (size_t i = 0; i < g->child_count; i++) free_group(&g->children[i]);
    free(g->children);
    free(g->lights);
    free(g->name);
}

void ff_scene_free(ff_scene *s)
{
    free_group(&s->root);
    free(s->lights);
    for (size_t i = 0; i < s->mesh_count; i++) {
        ff_mesh_free(&s->meshes[i]);
        free(s->mesh_paths[i]);
    }
    free(s->meshes);
    free(s->mesh_paths);
    for (size_t i = 0; i < s->texture_count; i++) {
        free(s->textures[i].rgba);
        free(s->textures[i].path);
    }
    free(s->textures);
    for (size_t i = 0; i < s->warning_count; i++) free(s->warnings[i]);
    free(s->warnings);
    free(s->path);
    memset(s, 0, sizeof *s);
}

static void count_group(const ff_scene *s, const ff_group *g, size_t *models, size_t *tris)
{
    for (size_t i = 0; i < g->model_count; i++) {
        (*models)++;
        *tris += s->meshes[g->models[i].mesh].count / 3;
    }
    for (size_t i = 0; i < g->child_count; i++) count_group(s, &g->children[i], models, tris);
}

void ff_scene_count(const ff_scene *s, size_t *models, size_t *triangles)
{
    *models = *triangles = 0;
    count_group(s, &s->root, models, triangles);
}

/* libxml2 reports some errors (a failed encoding conversion, for one) not
** through the parser context but through its generic error function, which
** prints to stderr. While a scene is parsed that function is pointed here, so
** the first such message becomes part of ours instead. (libxml2 keeps the
** generic function per thread, so this touches no other thread's parse.) */
typedef struct generic_errors {
    char first[256];
    size_t used;
    int complete;                       /* the first message's line has ended */
} generic_errors;

static void collect_generic_error(void *ctx, const char *fmt, ...)
{
    generic_errors *ge = ctx;
    if (ge->complete) return;
    char part[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(part, sizeof part, fmt, ap);
    va_end(ap);
    for (const char *c = part; *c && !ge->complete; c++) {
        if (*c == '\n') ge->complete = 1;
        else if (ge->used + 1 < sizeof ge->first) ge->first[ge->used++] = *c;
    }
    ge->first[ge->used] = '\0';
}

/* --lenient repairs, before libxml2's own recovery, the two faults that the
** assignment's hand-written files have: attribute values without quotes
** (angle=-90) and typographic quotes (“...”) around values. Comments are
** left alone. Each repair is a warning with its line. Returns a new buffer. */
static char *lenient_repair(loader *ld, const char *in, size_t n, size_t *out_n)
{
    char *out = malloc(3 * n + 1);      /* a quote pair per character at most */
    if (!out) return NULL;
    size_t o = 0;
    long line = 1, warned_line = 0;
    int in_tag = 0;
    for (size_t i = 0; i < n; i++) {
        const char c = in[i];
        if (c == '\n') line++;
        if (!in_tag && c == '<' && i + 3 < n && !memcmp(in + i, "<!--", 4)) {
            /* The comment's end, searched within the buffer: it need not
            ** end in a NUL (a fuzzed input found the strstr that was here). */
            size_t j = i + 4;
            while (j + 2 < n && memcmp(in + j, "-->", 3)) j++;
            const size_t len = j + 2 < n ? j + 3 - i : n - i;
            for (size_t k = 0; k < len; k++) line += in[i + k] == '\n';
            line -= c == '\n';
            memcpy(out + o, in + i, len);
            o += len;
            i += len - 1;
            continue;
        }
        if (c == '<') in_tag = 1;
        else if (c == '>') in_tag = 0;
        /* U+201C and U+201D, E2 80 9C / E2 80 9D in UTF-8. */
        if (in_tag && (unsigned char)c == 0xE2 && i + 2 < n && (unsigned char)in[i + 1] == 0x80 &&
            ((unsigned char)in[i + 2] == 0x9C || (unsigned char)in[i + 2] == 0x9D)) {
            out[o++] = '"';
            i += 2;
            if (warned_line != line) ld_warn(ld, NULL, "line %ld: typographic quotes read as '\"'", line);
            warned_line = line;
            continue;
        }
        out[o++] = c;
        if (in_tag && c == '=') {
            size_t j = i + 1;
            while (j < n && (in[j] == ' ' || in[j] == '\t')) out[o++] = in[j++];
            if (j < n && in[j] != '"' && in[j] != '\'' && (unsigned char)in[j] != 0xE2 &&
                in[j] != '>' && in[j] != '\n') {
                out[o++] = '"';
                while (j < n && in[j] != ' ' && in[j] != '\t' && in[j] != '\n' && in[j] != '\r' &&
                       in[j] != '>' && !(in[j] == '/' && j + 1 < n && in[j + 1] == '>'))
                    out[o++] = in[j++];
                out[o++] = '"';
                if (warned_line != line) ld_warn(ld, NULL, "line %ld: quoted an attribute value", line);
                warned_line = line;
            }
            i = j - 1;
        }
    }
    out[o] = '\0';
    *out_n = o;
    return out;
}

/* The first error libxml2 raises (its structured error function is pointed
** here while a scene is parsed; libxml2 keeps it per thread). */
typedef struct first_error {
    int seen, line, column;
    char message[256];
} first_error;

static void keep_first_error(void *ctx, xmlErrorPtr e)
{
    first_error *f = ctx;
    if (f->seen || !e || e->level < XML_ERR_ERROR) return;
    f->seen = 1;
    f->line = e->line;
    f->column = e->int2;
    snprintf(f->message, sizeof f->message, "%s", e->message ? e->message : "error");
    size_t n = strlen(f->message);
    while (n && (f->message[n - 1] == '\n' || f->message[n - 1] == ' ')) f->message[--n] = '\0';
    /* libxml2's words for the commonest mistake, an element left open. */
    char open[64], close[64];
    int line;
    if (sscanf(f->message, "Opening and ending tag mismatch: %63s line %d and %63s", open, &line,
               close) == 3)
        snprintf(f->message, sizeof f->message, "<%s> (line %d) is not closed before </%s>", open,
                 line, close);
}

/* What --lenient would do about the error on `line`: a typographic quote
** or an attribute value without quotes there is named; else the general
** hint. */
static const char *lenient_hint(const char *data, size_t size, int line)
{
    const char *p = data, *end = data + size;
    for (int l = 1; l < line && p < end; l++) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        p = nl ? nl + 1 : end;
    }
    const char *e = memchr(p, '\n', (size_t)(end - p));
    if (!e) e = end;
    for (const char *c = p; c + 2 < e; c++)
        if ((unsigned char)c[0] == 0xE2 && (unsigned char)c[1] == 0x80 &&
            ((unsigned char)c[2] == 0x9C || (unsigned char)c[2] == 0x9D ||
             (unsigned char)c[2] == 0x98 || (unsigned char)c[2] == 0x99))
            return " (a typographic quote where XML needs \" or '; --lenient repairs it)";
    for (const char *c = p; c + 1 < e; c++)
        if (c[0] == '=' && c[1] != '"' && c[1] != '\'' && c[1] != ' ')
            return " (an attribute value without quotes; --lenient repairs it)";
    return " (--lenient tries to recover)";
}

static int load_buffer(ff_scene *s, const char *data, size_t size, const char *path,
                         const ff_load_options *opt, ff_error *err)
{
    memset(s, 0, sizeof *s);
    s->axes = -1;
    s->skybox_texture = -1;
    s->path = strdup(path);
    loader ld = { .scene = s, .path = path, .opt = opt, .err = err };
    const char *slash = strrchr(path, '/');
    ld.dir = slash ? strndup(path, (size_t)(slash - path)) : strdup("");
    if (!s->path || !ld.dir) {
        free(ld.dir);
        ff_scene_free(s);
        return ff_fail(err, "%s: out of memory", path);
    }
    if (size > FF_SCENE_MAX_FILE) {
        free(ld.dir);
        ff_scene_free(s);
        return ff_fail(err, "%s: a scene file of %zu bytes; the limit is %d MiB", path, size,
                       FF_SCENE_MAX_FILE >> 20);
    }

    /* The bytes first (prescan.h): a DOCTYPE, a NUL byte, an element with
    ** thousands of attributes or an encoding that is not ASCII's extension
    ** is refused before libxml2 spends anything on it. */
    if (ff__scene_prescan(data, size, path, err) != 0) {
        free(ld.dir);
        ff_scene_free(s);
        return -1;
    }
    /* No network, no DTD, no entity substitution; errors kept, not printed. */
    int options = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_BIG_LINES;
    char *repaired = NULL;
    if (opt && opt->lenient) {
        options |= XML_PARSE_RECOVER;
        repaired = lenient_repair(&ld, data, size, &size);
        if (!repaired) {
            free(ld.dir);
            ff_scene_free(s);
            return ff_fail(err, "%s: out of memory", path);
        }
        data = repaired;
    }
    generic_errors generic = {{0}, 0, 0};
    first_error first = { 0, 0, 0, {0} };
    xmlGenericErrorFunc saved_func = xmlGenericError;
    void *saved_ctx = xmlGenericErrorContext;
    xmlStructuredErrorFunc saved_sfunc = xmlStructuredError;
    void *saved_sctx = xmlStructuredErrorContext;
    xmlSetGenericErrorFunc(&generic, collect_generic_error);
    xmlSetStructuredErrorFunc(&first, keep_first_error);
    xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
    xmlDocPtr doc = ctxt ? xmlCtxtReadMemory(ctxt, data, (int)size, path, NULL, options) : NULL;
    xmlSetGenericErrorFunc(saved_ctx, saved_func);
    xmlSetStructuredErrorFunc(saved_sctx, saved_sfunc);
    const xmlError *xe = ctxt ? xmlCtxtGetLastError(ctxt) : NULL;
    int rc = -1;
    if (!doc || (xe && xe->level >= XML_ERR_ERROR && !(opt && opt->lenient))) {
        if (xe && xe->message) {
            char msg[512];
            snprintf(msg, sizeof msg, "%s", xe->message);
            size_t n = strlen(msg);
            while (n && (msg[n - 1] == '\n' || msg[n - 1] == ' ')) msg[--n] = '\0';
            if (!strncmp(msg, "Excessive depth in document", 27))
                /* libxml2's own limit; its message names an option of its API. */
                ff_fail(err, "%s:%d: elements nested more than 256 deep (groups may nest %d "
                        "deep)", path, xe->line, FF_MAX_GROUP_DEPTH);
            else if (generic.used)
                /* The generic message says what went wrong (bad bytes for the
                ** declared encoding); the context's is only the consequence. */
                ff_fail(err, "%s:%d: cannot read the XML: %s", path, xe->line, generic.first);
            else if (first.seen && first.line == 0)
                /* No line: the bytes could not be read as the encoding says. */
                ff_fail(err, "%s:%d: cannot read the XML: %s", path, xe->line, first.message);
            else if (first.seen)
                /* The first error, where the file goes wrong: the later ones
                ** (and the last, "Premature end of data") follow from it. */
                ff_fail(err, "%s:%d:%d: not well-formed XML: %s%s", path, first.line, first.column,
                        first.message, opt && opt->lenient ? ""
                                       : lenient_hint(data, size, first.line));
            else
                ff_fail(err, "%s:%d: not well-formed XML: %s%s", path, xe->line, msg,
                        opt && opt->lenient ? "" : " (--lenient tries to recover)");
        } else {
            ff_fail(err, "%s: cannot parse the XML", path);
        }
        goto done;
    }
    if (xe && xe->level >= XML_ERR_ERROR) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s", xe->message ? xe->message : "error");
        size_t n = strlen(msg);
        while (n && (msg[n - 1] == '\n' || msg[n - 1] == ' ')) msg[--n] = '\0';
        ld_warn(&ld, NULL, "line %d: not well-formed XML, recovered (--lenient): %s", xe->line,
                generic.used ? generic.first : msg);
    }
    if (doc->intSubset || doc->extSubset) {
        ff_fail(err, "%s: a DOCTYPE declaration is not allowed in a scene file", path);
        goto done;
    }
    const xmlNode *root = xmlDocGetRootElement(doc);
    if (!root) {
        ff_fail(err, "%s: the file has no root element", path);
        goto done;
    }
    if (ld_is(root, "world")) {
        s->dialect = FF_DIALECT_WORLD;
        rc = ff_load_world(&ld, root);
    } else if (ld_is(root, "scene")) {
        s->dialect = FF_DIALECT_SCENE;
        rc = ff_load_scene(&ld, root);
    } else {
        ld_fail(&ld, root, "the root element must be <world> or <scene>");
    }
    if (rc == 0 && ld.missing_count == 0) {
        size_t models, triangles;
        ff_scene_count(s, &models, &triangles);
        if (models == 0) ld_warn(&ld, root, "the scene has no <model>: the frame is only the background");
    }
    if (rc == 0 && ld.missing_count == 1) {
        ff_fail(err, "%s", ld.first_missing);
        rc = -1;
    } else if (rc == 0 && ld.missing_count > 1) {
        ff_fail(err, "%s: %zu files the scene names are missing (%s): %s", path, ld.missing_count,
                ld.looked, ld.missing_list);
        rc = -1;
    }
done:
    free(repaired);
    if (doc) xmlFreeDoc(doc);
    if (ctxt) xmlFreeParserCtxt(ctxt);
    free(ld.dir);
    free(ld.mesh_ids);
    free(ld.texture_ids);
    if (rc != 0) ff_scene_free(s);
    return rc;
}

int ff_scene_load_buffer(ff_scene *s, const char *data, size_t size, const char *path,
                         const ff_load_options *opt, ff_error *err)
{
    /* Numbers as the format spells them, whatever the program's locale. */
    ff__c_locale loc;
    ff__c_locale_enter(&loc);
    const int rc = load_buffer(s, data, size, path, opt, err);
    ff__c_locale_leave(&loc);
    return rc;
}

int ff_scene_load(ff_scene *s, const char *path, const ff_load_options *opt, ff_error *err)
{
    char *data;
    size_t size;
    memset(s, 0, sizeof *s);
    if (ff_read_file(path, FF_SCENE_MAX_FILE, &data, &size, err) != 0) return -1;
    int rc = ff_scene_load_buffer(s, data, size, path, opt, err);
    free(data);
    return rc;
}
