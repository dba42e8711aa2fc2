/*
** prescan.c: the raw bytes of a scene file, checked before libxml2 parses
** it (see prescan.h for what and why).
*/
#include "prescan.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The file as the ASCII characters it holds: itself for the encodings that
** extend ASCII; for UTF-16, each 16-bit unit below 128 as its byte and any
** other as 'x' (so a '<' or a '"' is never invented). Returns NULL and sets
** *why for an encoding that cannot be read so; *copy is what to free. */
static const char *as_ascii(const char *p, size_t n, size_t *out_n, char **copy, const char **why)
{
    const unsigned char *u = (const unsigned char *)p;
    *copy = NULL;
    *out_n = n;
    if (n >= 4 && ((u[0] == 0 && u[1] == 0 && (u[2] == 0xFE || u[3] == '<')) ||
                   (u[2] == 0 && u[3] == 0 && (u[0] == 0xFF || u[0] == '<')))) {
        *why = "UTF-32";
        return NULL;
    }
    int big = -1;   /* UTF-16: 1 big-endian, 0 little-endian */
    if (n >= 2 && u[0] == 0xFE && u[1] == 0xFF) big = 1;
    else if (n >= 2 && u[0] == 0xFF && u[1] == 0xFE) big = 0;
    else if (n >= 4 && u[0] == 0 && u[1] == '<' && u[2] == 0 && u[3] == '?') big = 1;
    else if (n >= 4 && u[0] == '<' && u[1] == 0 && u[2] == '?' && u[3] == 0) big = 0;
    if (big < 0) return p;
    char *a = malloc(n / 2 + 1);
    if (!a) {
        *why = "out of memory";
        return NULL;
    }
    size_t k = 0;
    for (size_t i = 0; i + 1 < n; i += 2) {
        const unsigned unit = big ? (unsigned)u[i] << 8 | u[i + 1] : (unsigned)u[i + 1] << 8 | u[i];
        if (unit == 0xFEFF && i == 0) continue;             /* the byte order mark */
        a[k++] = unit < 128 ? (char)unit : 'x';
    }
    a[k] = '\0';
    *copy = a;
    *out_n = k;
    return a;
}

static long line_at(const char *p, size_t i)
{
    long line = 1;
    for (size_t k = 0; k < i; k++) line += p[k] == '\n';
    return line;
}

/* The encoding an XML declaration at the start names, into out (empty if
** none is named). */
static void declared_encoding(const char *p, size_t n, char *out, size_t size)
{
    out[0] = '\0';
    size_t i = 0;
    if (n >= 3 && (unsigned char)p[0] == 0xEF && (unsigned char)p[1] == 0xBB && (unsigned char)p[2] == 0xBF)
        i = 3;
    if (n - i < 5 || memcmp(p + i, "<?xml", 5)) return;
    const char *end = NULL;
    for (size_t k = i; k + 1 < n; k++)
        if (p[k] == '?' && p[k + 1] == '>') { end = p + k; break; }
    if (!end) return;
    for (const char *q = p + i; q + 8 < end; q++) {
        if (memcmp(q, "encoding", 8)) continue;
        q += 8;
        while (q < end && (*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n')) q++;
        if (q >= end || *q != '=') return;
        q++;
        while (q < end && (*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n')) q++;
        if (q >= end || (*q != '"' && *q != '\'')) return;
        const char quote = *q++;
        size_t k = 0;
        while (q < end && *q != quote && k + 1 < size) out[k++] = *q++;
        out[k] = '\0';
        return;
    }
}

/* Whether the named encoding writes the characters of markup (< > = " '
** and the letters of names) as their ASCII bytes, and no other byte as
** one of them: true of UTF-8, ISO-8859, the Windows code pages and the East
** Asian multi-byte encodings (Shift_JIS, EUC, GBK, Big5: their second bytes
** lie above '>'); not of the ones listed here. UTF-16 was read as such. */
static int ascii_encoding(const char *e, int utf16)
{
    static const char *const not_ascii[] = { "utf-7", "utf7", "utf-32", "utf32", "ucs-4", "ucs4",
                                             "ucs-2", "ucs2", "iso-10646", "ebcdic", "ibm0",
                                             "ibm-0", "ibm500", "ibm1047", "cp0", "cp500",
                                             "cp1047", "csibm" };
    if (!utf16 && (!strncasecmp(e, "utf-16", 6) || !strncasecmp(e, "utf16", 5))) return 0;
    for (size_t k = 0; k < sizeof not_ascii / sizeof not_ascii[0]; k++)
        if (!strncasecmp(e, not_ascii[k], strlen(not_ascii[k]))) return 0;
    return 1;
}

/* Skips from p[i] (just after "<?", "<!--" or "<![CDATA[") past `end`;
** returns n when it never comes. */
static size_t skip_past(const char *p, size_t n, size_t i, const char *end)
{
    const size_t len = strlen(end);
    for (; i + len <= n; i++)
        if (!memcmp(p + i, end, len)) return i + len;
    return n;
}

int ff__scene_prescan(const char *data, size_t size, const char *path, ff_error *err)
{
    size_t n;
    char *copy;
    const char *why = NULL;
    const char *p = as_ascii(data, size, &n, &copy, &why);
    if (!p) {
        if (!strcmp(why, "out of memory")) return ff_fail(err, "%s: out of memory", path);
        return ff_fail(err, "%s: the file is in %s, which is not read (UTF-8, UTF-16 and the "
                       "encodings that extend ASCII are)", path, why);
    }
    int rc = 0;
    char enc[64];
    declared_encoding(p, n, enc, sizeof enc);
    const void *nul = memchr(p, '\0', n);
    if (!ascii_encoding(enc, copy != NULL)) {
        rc = ff_fail(err, "%s:1: the XML declaration names the encoding '%s', which is not read "
                     "(UTF-8, UTF-16 and the encodings that extend ASCII are)", path, enc);
        goto done;
    }
    if (nul) {
        rc = ff_fail(err, "%s:%ld: a NUL byte: a scene file is text, and nothing may follow the "
                     "document", path, line_at(p, (size_t)((const char *)nul - p)));
        goto done;
    }
    /* One pass over the markup: the prolog for a DOCTYPE, every start tag
    ** for its attributes; comments, CDATA and processing instructions are
    ** passed over whole (a '>' inside them ends nothing). */
    int prolog = 1;
    size_t i = 0;
    if (n >= 3 && (unsigned char)p[0] == 0xEF && (unsigned char)p[1] == 0xBB && (unsigned char)p[2] == 0xBF)
        i = 3;
    while (i < n) {
        if (p[i] != '<') { i++; continue; }
        const size_t at = i;
        if (i + 1 < n && p[i + 1] == '?') { i = skip_past(p, n, i + 2, "?>"); continue; }
        if (i + 3 < n && !memcmp(p + i, "<!--", 4)) { i = skip_past(p, n, i + 4, "-->"); continue; }
        if (i + 8 < n && !memcmp(p + i, "<![CDATA[", 9)) { i = skip_past(p, n, i + 9, "]]>"); continue; }
        if (prolog && i + 9 <= n && !memcmp(p + i, "<!DOCTYPE", 9)) {
            rc = ff_fail(err, "%s:%ld: a DOCTYPE declaration is not allowed in a scene file", path,
                         line_at(p, at));
            goto done;
        }
        if (i + 1 < n && (p[i + 1] == '/' || p[i + 1] == '!')) { i++; continue; }
        prolog = 0;
        /* A start tag: its attributes are its '=' outside quoted values. */
        long attributes = 0;
        char quote = 0;
        for (i++; i < n; i++) {
            const char c = p[i];
            if (quote) { if (c == quote) quote = 0; continue; }
            if (c == '"' || c == '\'') quote = c;
            else if (c == '=') attributes++;
            else if (c == '>' || c == '<') break;
        }
        if (attributes > FF_SCENE_MAX_ATTRIBUTES) {
            rc = ff_fail(err, "%s:%ld: an element with %ld attributes; at most %d are read", path,
                         line_at(p, at), attributes, FF_SCENE_MAX_ATTRIBUTES);
            goto done;
        }
    }
done:
    free(copy);
    return rc;
}
