/*
** triangle.c: a lit, textured triangle drawn into a PNG through
** ffraster's public API only (the installed headers and library).
**
**   cc triangle.c $(pkg-config --cflags --libs ffraster) -o triangle
**   ./triangle triangle.png
**
** The calls are the OpenGL 1.x ones the names recall: a perspective
** camera, one white light, a material, a 4x4 checkerboard texture, one
** draw call, and the read-back. The same frame, byte for byte, on every
** machine and thread count.
*/
#include <ffraster/ff.h>
#include <ffraster/ff_image.h>

#include <stdio.h>
#include <stdlib.h>

enum { W = 160, H = 120 };

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "triangle.png";
    ff_error err;
    ff_context *ctx;
    if (ff_context_create(&ctx, W, H, &err) != 0) {
        fprintf(stderr, "triangle: %s\n", err.msg);
        return 1;
    }
    ff_set_threads(ctx, 2);
    ff_clear_color(ctx, 0.1f, 0.1f, 0.2f, 1);
    ff_clear(ctx);
    ff_enable(ctx, FF_DEPTH_TEST, 1);

    ff_matrix_mode_set(ctx, FF_PROJECTION);
    ff_load_identity(ctx);
    ff_perspective(ctx, 45, (double)W / H, 0.5, 10);
    ff_matrix_mode_set(ctx, FF_MODELVIEW);
    ff_load_identity(ctx);
    ff_look_at(ctx, 0, 0, 3, 0, 0, 0, 0, 1, 0);

    /* A white light up and to the right, in eye space (set after the
    ** camera, so it moves with the scene), and a shiny material. */
    const float light_pos[4] = { 1, 1, 2, 0 }, white[4] = { 1, 1, 1, 1 };
    ff_enable(ctx, FF_LIGHTING, 1);
    ff_enable(ctx, FF_LIGHT0, 1);
    ff_light(ctx, 0, FF_POSITION, light_pos);
    ff_light(ctx, 0, FF_DIFFUSE, white);
    ff_light(ctx, 0, FF_SPECULAR, white);
    const float diffuse[4] = { 0.9f, 0.8f, 0.6f, 1 }, specular[4] = { 0.5f, 0.5f, 0.5f, 1 };
    const float shininess = 20;
    ff_material(ctx, FF_DIFFUSE, diffuse);
    ff_material(ctx, FF_SPECULAR, specular);
    ff_material(ctx, FF_SHININESS, &shininess);

    /* A 4x4 checkerboard, modulated by the lit colour. */
    uint8_t texels[4 * 4 * 4];
    for (int i = 0; i < 16; i++) {
        const uint8_t v = ((i % 4) + (i / 4)) % 2 ? 255 : 60;
        texels[4 * i] = v, texels[4 * i + 1] = v, texels[4 * i + 2] = 255, texels[4 * i + 3] = 255;
    }
    unsigned tex;
    if (ff_texture_create(ctx, 4, 4, texels, &tex, &err) != 0) {
        fprintf(stderr, "triangle: %s\n", err.msg);
        ff_context_destroy(ctx);
        return 1;
    }
    ff_bind_texture(ctx, tex);
    ff_tex_filter(ctx, FF_NEAREST, FF_NEAREST);
    ff_enable(ctx, FF_TEXTURE_2D, 1);

    /* One triangle, tilted towards the light: positions, normals, s t. */
    const float pos[9] = { -1, -0.8f, 0, 1, -0.8f, -0.3f, 0, 0.9f, 0.2f };
    const float nrm[9] = { -0.3f, -0.2f, 1, 0.3f, -0.2f, 1, 0, 0.4f, 1 };
    const float uv[6] = { 0, 0, 1, 0, 0.5f, 1 };
    ff_draw_triangles(ctx, 3, pos, nrm, uv);

    uint8_t *rgb = malloc((size_t)W * H * 3);
    if (!rgb) {
        ff_context_destroy(ctx);
        return 1;
    }
    ff_read_rgb(ctx, rgb);
    const int rc = ff_image_write(out, rgb, W, H, &err);
    if (rc != 0) fprintf(stderr, "triangle: %s\n", err.msg);
    free(rgb);
    ff_context_destroy(ctx);
    printf("triangle: ffraster %s, %dx%d frame in %s\n", ff_version(), W, H, out);
    return rc != 0;
}
