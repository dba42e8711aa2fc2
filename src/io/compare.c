/*
** compare.c: image against reference (see ff_compare.h; the rule is
** doc/matching.md).
*/
#include "ff_compare.h"

#include <stdio.h>
#include <stdlib.h>

void ff_compare_rgb(const uint8_t *img, int w, int h, const uint8_t *ref, int ref_w, int rx,
                    int ry, int tolerance, ff_compare_stats *st)
{
    long within = 0, differing = 0;
    unsigned long long sum = 0;
    int max_diff = 0, first_x = -1, first_y = -1;
    for (int y = 0; y < h; y++) {
        const uint8_t *a = img + 3 * (size_t)y * (size_t)w;
        const uint8_t *b = ref + 3 * ((size_t)(ry + y) * (size_t)ref_w + (size_t)rx);
        for (int x = 0; x < w; x++, a += 3, b += 3) {
            int m = 0;
            for (int c = 0; c < 3; c++) {
                const int d = abs((int)a[c] - (int)b[c]);
                sum += (unsigned)d;
                if (d > m) m = d;
            }
            if (m > max_diff) max_diff = m;
            differing += m > 0;
            if (m <= tolerance) within++;
            else if (first_x < 0) {
                first_x = x;
                first_y = y;
            }
        }
    }
    st->pixels = (long)w * h;
    st->within = within;
    st->differing = differing;
    st->max_diff = max_diff;
    st->mean = st->pixels ? (double)sum / (3.0 * (double)st->pixels) : 0.0;
    st->first_x = first_x;
    st->first_y = first_y;
    st->offset_x = rx;
    st->offset_y = ry;
}

int ff_compare_search(const uint8_t *img, int w, int h, const uint8_t *ref, int ref_w, int ref_h,
                      int rx, int ry, int radius, int tolerance, ff_compare_stats *st)
{
    int found = 0;
    for (int oy = ry - radius; oy <= ry + radius; oy++)
        for (int ox = rx - radius; ox <= rx + radius; ox++) {
            if (ox < 0 || oy < 0 || ox + w > ref_w || oy + h > ref_h) continue;
            ff_compare_stats s;
            ff_compare_rgb(img, w, h, ref, ref_w, ox, oy, tolerance, &s);
            if (!found || s.within > st->within || (s.within == st->within && s.mean < st->mean))
                *st = s;
            found = 1;
        }
    return found ? 0 : -1;
}

double ff_compare_share(const ff_compare_stats *st)
{
    return st->pixels ? 100.0 * (double)st->within / (double)st->pixels : 100.0;
}

int ff_compare_holds(const ff_compare_rule *rule, const ff_compare_stats *st)
{
    /* Exact counts rather than a rounded percentage where the rule asks for
    ** every pixel: 100 % must not pass with one pixel out of millions. */
    const int share_ok = rule->share >= 100.0 ? st->within == st->pixels
                                              : ff_compare_share(st) >= rule->share;
    const int mean_ok = rule->mean > 0 ? st->mean < rule->mean : st->mean == 0;
    return share_ok && mean_ok;
}

void ff_compare_describe(const ff_compare_rule *rule, const ff_compare_stats *st, char *out,
                         size_t size)
{
    const int holds = ff_compare_holds(rule, st);
    int n = snprintf(out, size,
                     "%s: within%d %.3f%% (rule %g%%) mean %.3f (rule %s %g) max %d differing %ld "
                     "of %ld",
                     holds ? "match" : "differ", rule->tolerance, ff_compare_share(st), rule->share,
                     st->mean, rule->mean > 0 ? "<" : "=", rule->mean, st->max_diff, st->differing,
                     st->pixels);
    if (n > 0 && (size_t)n < size && (st->offset_x || st->offset_y))
        n += snprintf(out + n, size - (size_t)n, " at %d,%d", st->offset_x, st->offset_y);
    if (n > 0 && (size_t)n < size && !holds && st->first_x >= 0)
        snprintf(out + n, size - (size_t)n, " first %d,%d", st->first_x, st->first_y);
}

void ff_compare_heat_map(const uint8_t *img, int w, int h, const uint8_t *ref, int ref_w, int rx,
                         int ry, int tolerance, uint8_t *out)
{
    for (int y = 0; y < h; y++) {
        const uint8_t *a = img + 3 * (size_t)y * (size_t)w;
        const uint8_t *b = ref + 3 * ((size_t)(ry + y) * (size_t)ref_w + (size_t)rx);
        uint8_t *o = out + 3 * (size_t)y * (size_t)w;
        for (int x = 0; x < w; x++, a += 3, b += 3, o += 3) {
            int m = 0;
            for (int c = 0; c < 3; c++) {
                const int d = abs((int)a[c] - (int)b[c]);
                if (d > m) m = d;
            }
            if (m == 0) {
                for (int c = 0; c < 3; c++) o[c] = (uint8_t)(b[c] / 4);
            } else if (m <= tolerance) {
                o[0] = 0;
                o[1] = 64;
                o[2] = 255;
            } else {
                /* tolerance+1 .. 255 onto dark red .. red .. yellow. */
                const int span = 255 - tolerance, k = span > 0 ? 510 * (m - tolerance) / span : 510;
                o[0] = (uint8_t)(k < 255 ? 128 + k / 2 : 255);
                o[1] = (uint8_t)(k < 255 ? 0 : k - 255);
                o[2] = 0;
            }
        }
    }
}
