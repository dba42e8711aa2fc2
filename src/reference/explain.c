/*
** explain.c: a fragment's history in words and numbers (see explain.h).
** Every number is the reference pipeline's own, as it computed it; %.9g
** prints a float so that it reads back to the same bits.
*/
#include "explain.h"

#include <inttypes.h>

static void rgba_line(FILE *out, const char *what, const float *c, int n)
{
    fprintf(out, "%s", what);
    for (int k = 0; k < n; k++) fprintf(out, "%s%.9g", k ? ", " : " (", (double)c[k]);
    fprintf(out, ")");
}

void ff__explain_fragment(void *user, const ff__fragment_trace *t)
{
    ff__explainer *e = user;
    FILE *out = e->out;
    e->fragments++;
    fprintf(out, "fragment %lu: %s, draw call %lu, triangle %zu", e->fragments,
            e->label[0] ? e->label : "(unnamed)", e->draw_call, t->triangle);
    if (t->pieces != 1) fprintf(out, ", clipped: piece %d of %d", t->piece, t->pieces);
    fprintf(out, "\n  vertices (doc/pipeline.md §1, §2):\n");
    for (int k = 0; k < 3; k++) {
        const ff_clipvert *c = &t->clip[k];
        fprintf(out, "    v%d object (%.9g, %.9g, %.9g)  eye (%.9g, %.9g, %.9g)\n", k,
                (double)t->object[k][0], (double)t->object[k][1], (double)t->object[k][2],
                (double)t->eye[k][0], (double)t->eye[k][1], (double)t->eye[k][2]);
        fprintf(out, "       clip (%.9g, %.9g, %.9g, %.9g)", (double)c->clip[0], (double)c->clip[1],
                (double)c->clip[2], (double)c->clip[3]);
        rgba_line(out, "  lit colour", c->color, 4);
        fprintf(out, "  s t (%.9g, %.9g)\n", (double)c->tex[0], (double)c->tex[1]);
    }
    fprintf(out, "  drawn (doc/pipeline.md §3, §4), window x y (rows from the top) z, snapped X Y (1/256 px, GL rows):\n");
    for (int k = 0; k < 3; k++)
        fprintf(out, "    w%d (%.9g, %.9g, %.9g)  (%" PRId64 ", %" PRId64 ")\n", k,
                (double)t->window[k][0], (double)t->window[k][1], (double)t->window[k][2],
                t->snapped[k][0], t->snapped[k][1]);
    fprintf(out, "  barycentric weights (screen space): %.9g, %.9g, %.9g\n", (double)t->weights[0],
            (double)t->weights[1], (double)t->weights[2]);
    fprintf(out, "  depth (doc/pipeline.md §5): z %.9g -> %" PRIu32, (double)t->z, t->z_value);
    if (t->depth_tested)
        fprintf(out, " against %" PRIu32 " stored: %s\n", t->z_stored, t->passed ? "passes (GL_LESS)" : "fails");
    else
        fprintf(out, " (no depth test)\n");
    fprintf(out, "  colour (doc/pipeline.md §5): q = 1/w %.9g", (double)t->q);
    rgba_line(out, ", interpolated", t->rgb, 3);
    fprintf(out, "\n");
    if (t->textured && t->passed) {
        fprintf(out, "  texture (doc/pipeline.md §6): s t at the quad's pixels");
        for (int k = 0; k < 4; k++) fprintf(out, " (%.9g, %.9g)", (double)t->s[k], (double)t->t[k]);
        fprintf(out, "\n    rho^2 %.9g, lambda %.9g: level %d", (double)t->rho2, (double)t->lambda,
                t->level_a);
        if (t->level_b >= 0) fprintf(out, " and %d, blend %d/256", t->level_b, t->blend);
        fprintf(out, ", %s\n", t->linear ? "bilinear" : "nearest");
        const int fetches = t->level_b >= 0 && t->blend ? 2 : 1;
        for (int k = 0; k < fetches; k++)
            fprintf(out, "    level %d: texel (%d, %d)%s, weights %u/256 along s, %u/256 along t\n",
                    k ? t->level_b : t->level_a, t->texel_i[k], t->texel_j[k],
                    t->linear ? " (wrapped) and the three to its right and above" : "",
                    t->weight_u[k], t->weight_v[k]);
        fprintf(out, "    texel (%u, %u, %u, %u)\n", (unsigned)(t->texel & 255),
                (unsigned)(t->texel >> 8 & 255), (unsigned)(t->texel >> 16 & 255), (unsigned)(t->texel >> 24));
    }
    if (t->passed)
        fprintf(out, "  written (doc/pipeline.md §7): (%u, %u, %u)\n", (unsigned)(t->written & 255),
                (unsigned)(t->written >> 8 & 255), (unsigned)(t->written >> 16 & 255));
    else
        fprintf(out, "  not written\n");
}
