/*
** compare-shot: compares our frame with a region of a reference screenshot
** (the teachers' window captures: the 512x512 client area at (1,31)).
**
** usage: compare-shot OURS.png SHOT.png X Y [SIDE_BY_SIDE.png]
** Prints "within8 P%" (pixels whose channels are all within 8/255) and the
** mean absolute error; optionally writes ours | theirs | difference. Some
** shots were cropped by hand: offsets within 3 pixels of (X, Y), clamped to
** the shot, are tried and the best is reported with the offset used.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ff_image.h"

int main(int argc, char **argv)
{
    if (argc < 5) {
        fprintf(stderr, "usage: compare-shot OURS.png SHOT.png X Y [SIDE_BY_SIDE.png]\n");
        return 2;
    }
    int w, h, sw, sh;
    uint8_t *ours, *shot;
    ff_error err;
    if (ff_image_load_rgb(argv[1], &w, &h, &ours, &err) ||
        ff_image_load_rgb(argv[2], &sw, &sh, &shot, &err)) {
        fprintf(stderr, "compare-shot: %s\n", err.msg);
        return 1;
    }
    const int ax = atoi(argv[3]), ay = atoi(argv[4]);
    if (w > sw || h > sh) {
        fprintf(stderr, "compare-shot: a %dx%d frame is larger than the %dx%d shot\n", w, h, sw, sh);
        return 1;
    }
    /* The offset with the most pixels within 8/255. */
    int x0 = -1, y0 = -1;
    long best = -1;
    for (int oy = ay - 3; oy <= ay + 3; oy++)
        for (int ox = ax - 3; ox <= ax + 3; ox++) {
            if (ox < 0 || oy < 0 || ox + w > sw || oy + h > sh) continue;
            long n = 0;
            for (int y = 0; y < h; y += 2)
                for (int x = 0; x < w; x += 2) {
                    const uint8_t *a = ours + 3 * ((size_t)y * (size_t)w + (size_t)x);
                    const uint8_t *b = shot + 3 * ((size_t)(oy + y) * (size_t)sw + (size_t)(ox + x));
                    n += abs(a[0] - b[0]) <= 8 && abs(a[1] - b[1]) <= 8 && abs(a[2] - b[2]) <= 8;
                }
            if (n > best) { best = n; x0 = ox; y0 = oy; }
        }
    if (x0 < 0) {
        fprintf(stderr, "compare-shot: no offset near (%d,%d) fits the %dx%d shot\n", ax, ay, sw, sh);
        return 1;
    }
    long within = 0, sum = 0;
    uint8_t *side = malloc((size_t)w * 3 * (size_t)h * 3);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const uint8_t *a = ours + 3 * ((size_t)y * (size_t)w + (size_t)x);
            const uint8_t *b = shot + 3 * ((size_t)(y0 + y) * (size_t)sw + (size_t)(x0 + x));
            int m = 0;
            uint8_t *row = side + 3 * ((size_t)y * (size_t)w * 3);
            for (int c = 0; c < 3; c++) {
                const int d = abs((int)a[c] - (int)b[c]);
                sum += d;
                if (d > m) m = d;
                row[3 * x + c] = a[c];
                row[3 * (w + x) + c] = b[c];
                row[3 * (2 * w + x) + c] = (uint8_t)(d * 4 > 255 ? 255 : d * 4);
            }
            if (m <= 8) within++;
        }
    const double n = (double)w * h;
    printf("within8 %.2f%% mean %.2f at (%d,%d)\n", 100.0 * (double)within / n,
           (double)sum / (3 * n), x0, y0);
    if (argc > 5 && ff_image_write(argv[5], side, 3 * w, h, &err) != 0) {
        fprintf(stderr, "compare-shot: %s\n", err.msg);
        return 1;
    }
    free(side);
    free(ours);
    free(shot);
    return 0;
}
