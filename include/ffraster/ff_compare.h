/*
** ff_compare.h: does an image match a reference? The rule the project's
** own frames are held to (doc/matching.md) and the figures behind it, for
** the conformance harness, ffcompare and render-frame --check alike.
**
** A pixel is "within" when each of its three channels differs from the
** reference's by at most `tolerance` (in 1/255). An image matches when at
** least `share` percent of its pixels are within and the mean absolute
** difference over every channel of every pixel is below `mean` (1/255).
** The project's rule is tolerance 2, share 99.9, mean 0.5; an exact rule
** is tolerance 0, share 100 (then the mean is 0 as well).
*/
#ifndef FF_COMPARE_H
#define FF_COMPARE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ff_compare_rule {
    int tolerance;          /* 0 to 255 */
    double share;           /* percent, 0 to 100 */
    double mean;            /* in 1/255; the mean must be below it (or, at 0, equal to 0) */
} ff_compare_rule;

#define FF_COMPARE_RULE_PROJECT { 2, 99.9, 0.5 }
#define FF_COMPARE_RULE_EXACT { 0, 100.0, 0.0 }

typedef struct ff_compare_stats {
    long pixels;            /* compared */
    long within;            /* pixels within the tolerance */
    long differing;         /* pixels with any channel different at all */
    int max_diff;           /* the largest channel difference */
    double mean;            /* mean absolute channel difference, in 1/255 */
    int first_x, first_y;   /* the first pixel (row by row) over the tolerance; -1 if none */
    int offset_x, offset_y; /* where in the reference the image was laid */
} ff_compare_stats;

/* Compares the w x h RGB image `img` with the w x h rectangle of the RGB
** reference `ref` (ref_w pixels a row) whose top left corner is (rx, ry);
** the caller makes sure the rectangle lies inside the reference. */
void ff_compare_rgb(const uint8_t *img, int w, int h, const uint8_t *ref, int ref_w, int rx,
                    int ry, int tolerance, ff_compare_stats *st);

/* The same at every corner within `radius` of (rx, ry) that keeps the
** rectangle inside the ref_w x ref_h reference, keeping the best: the most
** pixels within, then the smallest mean, then the first in row order (so
** the answer never depends on anything but the pixels). Returns -1 if no
** corner fits. */
int ff_compare_search(const uint8_t *img, int w, int h, const uint8_t *ref, int ref_w, int ref_h,
                      int rx, int ry, int radius, int tolerance, ff_compare_stats *st);

/* Percent of the compared pixels within the tolerance. */
double ff_compare_share(const ff_compare_stats *st);

/* Whether the figures satisfy the rule (st must have been made with the
** rule's tolerance). */
int ff_compare_holds(const ff_compare_rule *rule, const ff_compare_stats *st);

/* The verdict and figures in one line (no newline), as ffcompare and
** render-frame --check print them:
**   "match: within2 99.998% (rule 99.9%) mean 0.003 (rule < 0.5) max 255
**    differing 12 of 65536"
** then " at X,Y" when the corner is not 0,0 and, when the rule fails,
** " first X,Y" (the first pixel beyond the tolerance). */
void ff_compare_describe(const ff_compare_rule *rule, const ff_compare_stats *st, char *out,
                         size_t size);

/* A w x h RGB heat map of the differences: a pixel equal to the
** reference's is the reference's own, darkened to a quarter; one within
** the tolerance is blue; one beyond it goes from dark red to yellow as the
** difference grows. */
void ff_compare_heat_map(const uint8_t *img, int w, int h, const uint8_t *ref, int ref_w, int rx,
                         int ry, int tolerance, uint8_t *out);

#ifdef __cplusplus
}
#endif

#endif
