/*
** file.c: whole-file reads and atomic writes (see ff_file.h).
*/
#define _POSIX_C_SOURCE 200809L
#include "ff_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int ff_out_open(ff_out *out, const char *path, ff_error *err)
{
    memset(out, 0, sizeof *out);
    size_t n = strlen(path);
    if (n == 0 || n + 16 > sizeof out->temp)
        return ff_fail(err, "%s: output path is empty or too long", path);
    memcpy(out->target, path, n + 1);
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        if (S_ISDIR(st.st_mode))
            return ff_fail(err, "%s: is a folder, not a file", path);
        /* Without blocking: a FIFO that nobody reads would otherwise hold
        ** the open for ever (ENXIO instead). Writes then block as usual. */
        const int fd = open(path, O_WRONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0)
            return ff_fail(err, "%s: cannot open output file: %s", path,
                           errno == ENXIO ? "a FIFO that no process is reading" : strerror(errno));
        const int flags = fcntl(fd, F_GETFL);
        if (flags >= 0) fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
        out->fp = fdopen(fd, "wb");
        if (!out->fp) {
            const int e = errno;
            close(fd);
            return ff_fail(err, "%s: cannot open output file: %s", path, strerror(e));
        }
        return 0;
    }
    /* The temporary name sits beside the target: "dir/.name.tmp-XXXXXX". */
    const char *slash = strrchr(path, '/');
    size_t dirlen = slash ? (size_t)(slash - path) + 1 : 0;
    snprintf(out->temp, sizeof out->temp, "%.*s.%s.tmp-XXXXXX",
             (int)dirlen, path, path + dirlen);
    int fd = mkstemp(out->temp);
    if (fd < 0)
        return ff_fail(err, "%s: cannot create output file: %s", path, strerror(errno));
    /* mkstemp makes the file private (0600); give it the mode an ordinary
    ** new file would get, or the mode of the file it replaces. (Reading the
    ** umask means setting it: done back to back.) */
    mode_t mode;
    if (stat(path, &st) == 0) {
        mode = st.st_mode & 07777;
    } else {
        const mode_t mask = umask(022);
        umask(mask);
        mode = 0666 & ~mask;
    }
    fchmod(fd, mode);
    out->fp = fdopen(fd, "wb");
    if (!out->fp) {
        int e = errno;
        close(fd);
        unlink(out->temp);
        return ff_fail(err, "%s: cannot open output file: %s", path, strerror(e));
    }
    return 0;
}

int ff_out_commit(ff_out *out, ff_error *err)
{
    FILE *fp = out->fp;
    out->fp = NULL;
    int failed = ferror(fp) != 0;
    int e = errno;
    /* fflush reports a full disk; fclose must run in any case. */
    if (fflush(fp) != 0) { failed = 1; e = errno; }
    if (fclose(fp) != 0 && !failed) { failed = 1; e = errno; }
    int direct = out->temp[0] == '\0';
    if (!failed && !direct && rename(out->temp, out->target) != 0) { failed = 1; e = errno; }
    if (failed) {
        if (!direct) unlink(out->temp);
        return ff_fail(err, "%s: cannot write output file: %s", out->target, strerror(e));
    }
    return 0;
}

void ff_out_abort(ff_out *out)
{
    if (out->fp) {
        fclose(out->fp);
        out->fp = NULL;
        if (out->temp[0]) unlink(out->temp);
    }
}

int ff_read_file(const char *path, size_t max_size, char **data, size_t *size,
                 ff_error *err)
{
    *data = NULL;
    *size = 0;
    /* Opened without blocking, then checked to be a regular file: opening a
    ** FIFO with no writer would otherwise wait for ever, and a folder or a
    ** device has no size to read. */
    const int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return ff_fail(err, "%s: cannot open: %s", path, strerror(errno));
    struct stat st;
    if (fstat(fd, &st) != 0) {
        const int e = errno;
        close(fd);
        return ff_fail(err, "%s: cannot read: %s", path, strerror(e));
    }
    if (!S_ISREG(st.st_mode)) {
        close(fd);
        return ff_fail(err, "%s: cannot read: %s", path,
                       S_ISDIR(st.st_mode) ? "is a folder, not a file"
                                           : "not a regular file (a FIFO, device or socket)");
    }
    if (st.st_size < 0 || (unsigned long long)st.st_size > max_size) {
        close(fd);
        return ff_fail(err, "%s: file too large (%lld bytes, limit %zu)", path,
                       (long long)st.st_size, max_size);
    }
    const size_t len = (size_t)st.st_size;
    char *buf = malloc(len + 1);
    if (!buf) {
        close(fd);
        return ff_fail(err, "%s: out of memory reading %zu bytes", path, len);
    }
    /* The whole file, and not a byte more: one that grows or shrinks while
    ** it is read is refused rather than read in part. */
    size_t got = 0;
    int e = 0;
    for (;;) {
        const ssize_t n = read(fd, buf + got, len + 1 - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) { e = errno; break; }
        if (n == 0) break;
        got += (size_t)n;
        if (got > len) break;
    }
    close(fd);
    if (e || got != len) {
        free(buf);
        return e ? ff_fail(err, "%s: read error: %s", path, strerror(e))
                 : ff_fail(err, "%s: read error: the file changed while it was read", path);
    }
    buf[got] = '\0';
    *data = buf;
    *size = got;
    return 0;
}
