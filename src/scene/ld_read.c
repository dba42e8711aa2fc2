/*
** ld_read.c: the reading helpers both dialect readers use (loader.h):
** messages with file, line and element, elements and attributes in any
** case, numbers (text.h), lights and transforms.
*/
#define _XOPEN_SOURCE 700
#include "loader.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "ff.h"
#include "../io/suggest.h"
#include "../io/text.h"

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
int ff__ld_fail(loader *ld, const xmlNode *node, const char *fmt, ...)
{
    char buf[sizeof ld->err->msg];
    va_list ap;
    va_start(ap, fmt);
    format_at(ld, node, buf, sizeof buf, fmt, ap);
    va_end(ap);
    return ff_fail(ld->err, "%s", buf);
}

void ff__ld_note(loader *ld, const char *message)
{
    ff_scene *s = ld->scene;
    char **w = realloc(s->warnings, (s->warning_count + 1) * sizeof *w);
    if (!w) return;
    s->warnings = w;
    s->warnings[s->warning_count] = strdup(message);
    if (s->warnings[s->warning_count]) s->warning_count++;
}

void ff__ld_warn(loader *ld, const xmlNode *node, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    format_at(ld, node, buf, sizeof buf, fmt, ap);
    va_end(ap);
    ff_error line;
    ff_fail(&line, "%s", buf);
    ff__ld_note(ld, line.msg);
}

/* ---- elements and attributes --------------------------------------------- */

int ff__ld_is(const xmlNode *node, const char *name)
{
    return node && node->type == XML_ELEMENT_NODE &&
           xmlStrcasecmp(node->name, (const xmlChar *)name) == 0;
}

const xmlNode *ff__ld_next(loader *ld, const xmlNode *n)
{
    for (; n; n = n->next) {
        if (n->type == XML_ELEMENT_NODE) return n;
        if (n->type == XML_TEXT_NODE && n->content) {
            const char *c = (const char *)n->content;
            while (*c == ' ' || *c == '\t' || *c == '\r' || *c == '\n') c++;
            if (*c) ff__ld_warn(ld, n->parent, "text '%.20s' inside the element is ignored", c);
        }
    }
    return NULL;
}

char *ff__ld_attr(const xmlNode *node, const char *name)
{
    for (const xmlAttr *a = node->properties; a; a = a->next)
        if (xmlStrcasecmp(a->name, (const xmlChar *)name) == 0)
            return (char *)xmlNodeListGetString(node->doc, a->children, 1);
    return NULL;
}

int ff__ld_has(const xmlNode *node, const char *name)
{
    for (const xmlAttr *a = node->properties; a; a = a->next)
        if (xmlStrcasecmp(a->name, (const xmlChar *)name) == 0) return 1;
    return 0;
}

int ff__ld_number(loader *ld, const xmlNode *node, const char *const *names, int required,
              double def, double *out)
{
    for (int i = 0; names[i]; i++) {
        char *v = ff__ld_attr(node, names[i]);
        if (!v) continue;
        double d = 0;
        const ff__number got = ff__string_double(v, 1, &d);
        const int bad = got == FF__NUMBER_NOT;
        if (got != FF__NUMBER_OK && got != FF__NUMBER_UNDERFLOW) {
            ff__ld_fail(ld, node, "attribute '%s' is not a %snumber: '%s'", names[i],
                    bad ? "" : "finite ", v);
            xmlFree(v);
            return -1;
        }
        xmlFree(v);
        *out = d;
        return 0;
    }
    if (required) return ff__ld_fail(ld, node, "missing attribute '%s'", names[0]);
    *out = def;
    return 0;
}

int ff__ld_number1(loader *ld, const xmlNode *node, const char *name, int required, double def,
               double *out)
{
    const char *names[2] = { name, NULL };
    return ff__ld_number(ld, node, names, required, def, out);
}

int ff__ld_bool(loader *ld, const xmlNode *node, const char *name, int def, int *out)
{
    char *v = ff__ld_attr(node, name);
    *out = def;
    if (!v) return 0;
    static const char *yes[] = { "true", "yes", "1", NULL }, *no[] = { "false", "no", "0", NULL };
    int found = 0;
    for (int i = 0; yes[i]; i++)
        if (!xmlStrcasecmp((const xmlChar *)v, (const xmlChar *)yes[i])) { *out = 1; found = 1; }
    for (int i = 0; no[i]; i++)
        if (!xmlStrcasecmp((const xmlChar *)v, (const xmlChar *)no[i])) { *out = 0; found = 1; }
    if (!found) {
        ff__ld_fail(ld, node, "attribute '%s' must be true or false, got '%s'", name, v);
        xmlFree(v);
        return -1;
    }
    xmlFree(v);
    return 0;
}

void ff__ld_known_attrs(loader *ld, const xmlNode *node, const char *const *known)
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
            ff__ld_warn(ld, node, "unknown attribute '%s' ignored; did you mean '%s'?",
                    (const char *)a->name, near);
        else
            ff__ld_warn(ld, node, "unknown attribute '%s' ignored", (const char *)a->name);
    }
}

/* Every element name of both dialects, for "did you mean". */
static const char *const element_names[] = {
    "world", "scene", "window", "camera", "position", "lookAt", "up", "projection", "group",
    "transform", "translate", "rotate", "scale", "point", "models", "model", "texture", "color",
    "colour", "diffuse", "ambient", "specular", "emissive", "shininess", "lights", "light",
    "eixos", "axes", "skybox",
};

int ff__ld_unexpected(loader *ld, const xmlNode *node, const char *parent)
{
    const char *near = ff__suggest((const char *)node->name, element_names,
                                   sizeof element_names / sizeof element_names[0]);
    if (near && xmlStrcasecmp(node->name, (const xmlChar *)near))
        return ff__ld_fail(ld, node, "unexpected element inside <%s>; did you mean <%s>?", parent, near);
    return ff__ld_fail(ld, node, "unexpected element inside <%s>", parent);
}

void *ff__ld_push(loader *ld, void **array, size_t *count, size_t sz)
{
    void *grown = realloc(*array, (*count + 1) * sz);
    if (!grown) {
        ff__ld_fail(ld, NULL, "out of memory");
        return NULL;
    }
    *array = grown;
    void *item = (char *)grown + *count * sz;
    memset(item, 0, sz);
    (*count)++;
    return item;
}

int ff__ld_enter_group(loader *ld, const xmlNode *node)
{
    if (ld->depth >= FF_MAX_GROUP_DEPTH)
        return ff__ld_fail(ld, node, "groups nested more than %d deep (the matrix stack holds %d)",
                       FF_MAX_GROUP_DEPTH, FF_MATRIX_STACK_DEPTH);
    ld->depth++;
    return 0;
}

int ff__ld_light_slot(loader *ld, const xmlNode *node)
{
    if (ld->total_lights >= FF_MAX_LIGHTS)
        return ff__ld_fail(ld, node, "more than %d lights (GL_LIGHT0 to GL_LIGHT%d)",
                       FF_MAX_LIGHTS, FF_MAX_LIGHTS - 1);
    ld->total_lights++;
    return 0;
}

int ff__ld_light_type(loader *ld, const xmlNode *node, ff_light_desc *l, const char *spelling)
{
    char *type = ff__ld_attr(node, "type");
    if (!type) return ff__ld_fail(ld, node, "missing attribute 'type'");
    const xmlChar *t = (const xmlChar *)type;
    int rc = 0;
    if (!xmlStrcasecmp(t, (const xmlChar *)"point")) l->kind = FF_LIGHT_POINT;
    else if (!xmlStrcasecmp(t, (const xmlChar *)"directional")) l->kind = FF_LIGHT_DIRECTIONAL;
    else if (!xmlStrcasecmp(t, (const xmlChar *)"spot") ||
             !xmlStrcasecmp(t, (const xmlChar *)"spotlight")) l->kind = FF_LIGHT_SPOT;
    else rc = ff__ld_fail(ld, node, "unknown light type '%s' (%s)", type, spelling);
    xmlFree(type);
    return rc;
}

int ff__ld_spot(loader *ld, const xmlNode *node, ff_light_desc *l)
{
    double v;
    /* GL_SPOT_CUTOFF is 0..90 or 180 (no spot), GL_SPOT_EXPONENT 0..128
    ** (GL §2.14.1, GL_INVALID_VALUE outside); a spot light needs a cutoff. */
    if (ff__ld_number1(ld, node, "cutoff", 1, 0, &v)) return -1;
    if (!(v >= 0 && v <= 90))
        return ff__ld_fail(ld, node, "cutoff must be from 0 to 90 degrees, got %g", v);
    l->cutoff = (float)v;
    if (ff__ld_number1(ld, node, "exponent", 0, 0, &v)) return -1;
    if (!(v >= 0 && v <= 128))
        return ff__ld_fail(ld, node, "exponent must be from 0 to 128, got %g", v);
    l->exponent = (float)v;
    return 0;
}

void ff__ld_light_defaults(ff_light_desc *l)
{
    memset(l, 0, sizeof *l);
    l->ambient[3] = 1;
    for (int k = 0; k < 4; k++) l->diffuse[k] = l->specular[k] = 1;
    l->attenuation[0] = 1;
    l->cutoff = 180;
}

/* ---- transforms ------------------------------------------------------------ */

int ff__ld_rotate(loader *ld, const xmlNode *node, const char *const axis[3], ff_transform *t)
{
    const char *ax[3][3] = { { axis[0], "x", NULL }, { axis[1], "y", NULL }, { axis[2], "z", NULL } };
    double a[3];
    for (int k = 0; k < 3; k++)
        if (ff__ld_number(ld, node, ax[k], 0, 0, &a[k])) return -1;
    if (a[0] == 0 && a[1] == 0 && a[2] == 0)
        return ff__ld_fail(ld, node, "the rotation axis is zero");
    t->line = line_of(node);
    for (int k = 0; k < 3; k++) t->v[k + 1] = (float)a[k];
    if (ff__ld_has(node, "time")) {
        if (ff__ld_has(node, "angle")) ff__ld_warn(ld, node, "both 'time' and 'angle': 'angle' ignored");
        if (ff__ld_number1(ld, node, "time", 1, 0, &t->period)) return -1;
        if (!(t->period > 0))
            return ff__ld_fail(ld, node, "attribute 'time' must be positive, got %g", t->period);
        t->kind = FF_XF_TIMED_ROTATE;
        return 0;
    }
    double angle;
    if (ff__ld_number1(ld, node, "angle", 0, 0, &angle)) return -1;
    if (!ff__ld_has(node, "angle"))
        ff__ld_warn(ld, node, "a <rotate> with neither 'angle' nor 'time' turns by 0 degrees");
    t->kind = FF_XF_ROTATE;
    t->v[0] = (float)angle;
    return 0;
}

int ff__ld_translate(loader *ld, const xmlNode *node, ff_transform *t)
{
    t->line = line_of(node);
    if (!ff__ld_has(node, "time")) {
        t->kind = FF_XF_TRANSLATE;
        const char *const names[3] = { "x", "y", "z" };
        for (int k = 0; k < 3; k++) {
            double v;
            if (ff__ld_number1(ld, node, names[k], 0, 0, &v)) return -1;
            t->v[k] = (float)v;
        }
        LD_EACH(ld, c, node) return ff__ld_fail(ld, c, "points need a 'time' on their <translate>");
        return 0;
    }
    t->kind = FF_XF_CURVE;
    if (ff__ld_number1(ld, node, "time", 1, 0, &t->period)) return -1;
    if (!(t->period > 0))
        return ff__ld_fail(ld, node, "attribute 'time' must be positive, got %g", t->period);
    if (ff__ld_bool(ld, node, "align", 0, &t->align) || ff__ld_bool(ld, node, "draw", 0, &t->draw_path))
        return -1;
    if (ff__ld_has(node, "x") || ff__ld_has(node, "y") || ff__ld_has(node, "z"))
        ff__ld_warn(ld, node, "x, y and z are ignored on a timed translate (the points define it)");
    size_t n = 0;
    LD_EACH(ld, c, node) {
        if (!ff__ld_is(c, "point")) return ff__ld_unexpected(ld, c, "translate");
        n++;
    }
    if (n < 4)
        return ff__ld_fail(ld, node, "a timed translate needs at least 4 points, got %zu", n);
    t->points = malloc(n * 3 * sizeof *t->points);
    if (!t->points) return ff__ld_fail(ld, node, "out of memory");
    static const char *known[] = { "x", "y", "z", NULL };
    LD_EACH(ld, c, node) {
        ff__ld_known_attrs(ld, c, known);
        for (int k = 0; k < 3; k++) {
            double v;
            if (ff__ld_number1(ld, c, known[k], 0, 0, &v)) return -1;
            t->points[3 * t->point_count + (size_t)k] = (float)v;
        }
        t->point_count++;
    }
    return 0;
}

int ff__ld_scale(loader *ld, const xmlNode *node, ff_transform *t)
{
    t->line = line_of(node);
    t->kind = FF_XF_SCALE;
    const char *const names[3] = { "x", "y", "z" };
    for (int k = 0; k < 3; k++) {
        double v;
        if (ff__ld_number1(ld, node, names[k], 0, 1, &v)) return -1;   /* missing: 1 */
        t->v[k] = (float)v;
    }
    return 0;
}

int ff__ld_one_of_each(loader *ld, const ff_group *g)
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
            ff__ld_note(ld, note.msg);
        }
    }
    return 0;
}
