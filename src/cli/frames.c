/*
** frames.c: the frame plan and file name patterns (see frames.h).
*/
#include "frames.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double frames_time(const frame_plan *p, long n)
{
    if (p->range_step > 0) return p->range_step * (double)n;
    return p->offset + (double)n / p->fps;
}

int frames_span(frame_plan *p, long first, long last, long step, char *why, size_t size)
{
    if (step < 1 || last < first) {
        snprintf(why, size, "no frames from %ld to %ld", first, last);
        return -1;
    }
    const long count = (last - first) / step + 1;
    if (count > FRAMES_MAX) {
        snprintf(why, size, "%ld frames; the limit is %ld", count, FRAMES_MAX);
        return -1;
    }
    p->numbers = malloc((size_t)count * sizeof *p->numbers);
    if (!p->numbers) {
        snprintf(why, size, "out of memory for %ld frames", count);
        return -1;
    }
    for (long i = 0; i < count; i++) p->numbers[i] = first + i * step;
    p->count = count;
    return 0;
}

void frames_shard(frame_plan *p, long k, long n, int contiguous)
{
    long kept = 0;
    if (contiguous) {
        /* Shard k of n gets the frames from floor((k-1) c / n) up to floor(k c / n). */
        const long from = (long)((k - 1) * (long long)p->count / n);
        const long to = (long)(k * (long long)p->count / n);
        for (long i = from; i < to; i++) p->numbers[kept++] = p->numbers[i];
    } else {
        for (long i = k - 1; i < p->count; i += n) p->numbers[kept++] = p->numbers[i];
    }
    p->count = kept;
}

void frames_free(frame_plan *p)
{
    free(p->numbers);
    p->numbers = NULL;
    p->count = 0;
}

int frames_pattern(const char *pattern, char *why, size_t size)
{
    int numbers = 0;
    for (const char *c = pattern; *c; c++) {
        if (*c == '#') {
            while (c[1] == '#') c++;
            numbers++;
            continue;
        }
        if (*c != '%') continue;
        if (c[1] == '%') { c++; continue; }
        const char *digits = ++c;
        while (*c >= '0' && *c <= '9') c++;
        if (*c != 'd') {
            snprintf(why, size, "'%%%.*s' is not a frame number (%%d, %%04d or ####)",
                     (int)(c - digits) + (*c ? 1 : 0), digits);
            return -1;
        }
        if (c - digits > 2 || (c - digits > 0 && atoi(digits) > 32)) {
            snprintf(why, size, "the frame number's width '%.*s' is over 32", (int)(c - digits), digits);
            return -1;
        }
        numbers++;
    }
    if (numbers > 1) {
        snprintf(why, size, "%d frame numbers in one name; it holds one", numbers);
        return -1;
    }
    return numbers;
}

int frames_name(const char *pattern, long n, char *out, size_t size)
{
    size_t o = 0;
    for (const char *c = pattern; *c; c++) {
        char part[64];
        const char *add = part;
        if (*c == '#') {
            int width = 1;
            while (c[1] == '#') { c++; width++; }
            snprintf(part, sizeof part, "%0*ld", width > 32 ? 32 : width, n);
        } else if (*c == '%' && c[1] == '%') {
            add = "%";
            c++;
        } else if (*c == '%') {
            const int zero = c[1] == '0';
            const int width = atoi(c + 1);
            c++;
            while (*c >= '0' && *c <= '9') c++;        /* then the 'd' */
            snprintf(part, sizeof part, zero ? "%0*ld" : "%*ld", width > 32 ? 32 : width, n);
        } else {
            part[0] = *c;
            part[1] = '\0';
        }
        const size_t len = strlen(add);
        if (o + len >= size) return -1;
        memcpy(out + o, add, len);
        o += len;
    }
    out[o] = '\0';
    return 0;
}
