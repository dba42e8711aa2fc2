/*
** loader.c: reading a scene file: the bytes checked (prescan.h), the XML
** parse with its first error made a message, the lenient repair of common
** mistakes, and the root handed to its dialect's reader (ld_world.c,
** ld_scene.c). The public entry points are ff_scene_load and
** ff_scene_load_buffer (ff_scene.h).
**
** libxml2 is asked for no network access and no DTD loading, and a document
** with a DOCTYPE is refused outright: scenes need neither, and it closes the
** door on external entities and entity-expansion bombs.
*/
#define _XOPEN_SOURCE 700
#include "loader.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <libxml/parser.h>

#include "ff.h"
#include "ff_file.h"
#include "../io/c_locale.h"
#include "prescan.h"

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
            if (warned_line != line) ff__ld_warn(ld, NULL, "line %ld: typographic quotes read as '\"'", line);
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
                if (warned_line != line) ff__ld_warn(ld, NULL, "line %ld: quoted an attribute value", line);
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
        ff__ld_warn(&ld, NULL, "line %d: not well-formed XML, recovered (--lenient): %s", xe->line,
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
    if (ff__ld_is(root, "world")) {
        s->dialect = FF_DIALECT_WORLD;
        rc = ff__ld_read_world(&ld, root);
    } else if (ff__ld_is(root, "scene")) {
        s->dialect = FF_DIALECT_SCENE;
        rc = ff__ld_read_scene(&ld, root);
    } else {
        ff__ld_fail(&ld, root, "the root element must be <world> or <scene>");
    }
    if (rc == 0 && ld.missing_count == 0) {
        size_t models, triangles;
        ff_scene_count(s, &models, &triangles);
        if (models == 0) ff__ld_warn(&ld, root, "the scene has no <model>: the frame is only the background");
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
