/*
** suggest.c: the closest name (see suggest.h).
*/
#include "suggest.h"

#include <ctype.h>
#include <string.h>

/* Optimal string alignment distance, case-insensitive, with a cap: names
** longer than 63 characters are never suggested. */
static int distance(const char *a, const char *b)
{
    const size_t n = strlen(a), m = strlen(b);
    if (n > 63 || m > 63) return 99;
    int d[64][64];
    for (size_t i = 0; i <= n; i++) d[i][0] = (int)i;
    for (size_t j = 0; j <= m; j++) d[0][j] = (int)j;
    for (size_t i = 1; i <= n; i++)
        for (size_t j = 1; j <= m; j++) {
            const int same = tolower((unsigned char)a[i - 1]) == tolower((unsigned char)b[j - 1]);
            int best = d[i - 1][j - 1] + !same;
            if (d[i - 1][j] + 1 < best) best = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < best) best = d[i][j - 1] + 1;
            if (i > 1 && j > 1 && tolower((unsigned char)a[i - 1]) == tolower((unsigned char)b[j - 2]) &&
                tolower((unsigned char)a[i - 2]) == tolower((unsigned char)b[j - 1]) &&
                d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1;
            d[i][j] = best;
        }
    return d[n][m];
}

const char *ff__suggest(const char *word, const char *const *candidates, size_t count)
{
    const char *best = NULL;
    int best_d = 3, ties = 0;
    for (size_t i = 0; i < count; i++) {
        const int d = distance(word, candidates[i]);
        if (d < best_d) {
            best_d = d;
            best = candidates[i];
            ties = 0;
        } else if (d == best_d && best && strcmp(best, candidates[i])) {
            ties++;
        }
    }
    /* A one-letter name is two edits from any other: only a clear winner. */
    return best && !ties && best_d < (int)strlen(word) ? best : NULL;
}
