/*
** imgcmp: are two images the same, pixel for pixel? (The golden-frame test.)
**
** usage: imgcmp EXPECTED.png ACTUAL.png
** Exit 0 when the sizes and every RGB byte agree; else 1, with the number of
** differing pixels, the largest difference and the first differing pixel.
*/
#include <stdio.h>
#include <stdlib.h>

#include "ff_image.h"

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: imgcmp EXPECTED.png ACTUAL.png\n");
        return 2;
    }
    int w1, h1, w2, h2;
    uint8_t *a, *b;
    ff_error err;
    if (ff_image_load_rgb(argv[1], &w1, &h1, &a, &err) || ff_image_load_rgb(argv[2], &w2, &h2, &b, &err)) {
        fprintf(stderr, "imgcmp: %s\n", err.msg);
        return 2;
    }
    if (w1 != w2 || h1 != h2) {
        printf("imgcmp: sizes differ: %dx%d and %dx%d\n", w1, h1, w2, h2);
        return 1;
    }
    long diff = 0, first = -1;
    int maxd = 0;
    for (long i = 0; i < (long)w1 * h1; i++) {
        int m = 0;
        for (int c = 0; c < 3; c++) {
            const int d = abs((int)a[3 * i + c] - (int)b[3 * i + c]);
            if (d > m) m = d;
        }
        if (m) {
            if (first < 0) first = i;
            diff++;
            if (m > maxd) maxd = m;
        }
    }
    free(a);
    free(b);
    if (diff) {
        printf("imgcmp: %ld of %ld pixels differ (largest by %d/255; first at x=%ld, y=%ld)\n", diff,
               (long)w1 * h1, maxd, first % w1, first / w1);
        return 1;
    }
    return 0;
}
