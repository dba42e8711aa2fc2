// triangle.cpp: the same frame as triangle.c, from C++: the headers'
// extern "C" guards let a C++ program link the C library as it is.
//
//   c++ triangle.cpp $(pkg-config --cflags --libs ffraster) -o triangle-cpp
#include <ffraster/ff.h>
#include <ffraster/ff_image.h>

#include <cstdio>
#include <vector>

namespace {

const int W = 160, H = 120;

// The context, destroyed however the function is left.
struct Context {
    ff_context *ctx = nullptr;
    ~Context() { ff_context_destroy(ctx); }
};

}  // namespace

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "triangle-cpp.png";
    ff_error err;
    Context c;
    if (ff_context_create(&c.ctx, W, H, &err) != 0) {
        std::fprintf(stderr, "triangle-cpp: %s\n", err.msg);
        return 1;
    }
    ff_context *ctx = c.ctx;
    ff_set_threads(ctx, 2);
    ff_clear_color(ctx, 0.1f, 0.1f, 0.2f, 1);
    ff_clear(ctx);
    ff_enable(ctx, FF_DEPTH_TEST, 1);

    ff_matrix_mode_set(ctx, FF_PROJECTION);
    ff_load_identity(ctx);
    ff_perspective(ctx, 45, static_cast<double>(W) / H, 0.5, 10);
    ff_matrix_mode_set(ctx, FF_MODELVIEW);
    ff_load_identity(ctx);
    ff_look_at(ctx, 0, 0, 3, 0, 0, 0, 0, 1, 0);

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

    std::vector<uint8_t> texels(4 * 4 * 4);
    for (int i = 0; i < 16; i++) {
        const uint8_t v = ((i % 4) + (i / 4)) % 2 ? 255 : 60;
        texels[4 * i] = v, texels[4 * i + 1] = v, texels[4 * i + 2] = 255, texels[4 * i + 3] = 255;
    }
    unsigned tex;
    if (ff_texture_create(ctx, 4, 4, texels.data(), &tex, &err) != 0) {
        std::fprintf(stderr, "triangle-cpp: %s\n", err.msg);
        return 1;
    }
    ff_bind_texture(ctx, tex);
    ff_tex_filter(ctx, FF_NEAREST, FF_NEAREST);
    ff_enable(ctx, FF_TEXTURE_2D, 1);

    const float pos[9] = { -1, -0.8f, 0, 1, -0.8f, -0.3f, 0, 0.9f, 0.2f };
    const float nrm[9] = { -0.3f, -0.2f, 1, 0.3f, -0.2f, 1, 0, 0.4f, 1 };
    const float uv[6] = { 0, 0, 1, 0, 0.5f, 1 };
    ff_draw_triangles(ctx, 3, pos, nrm, uv);

    std::vector<uint8_t> rgb(static_cast<size_t>(W) * H * 3);
    ff_read_rgb(ctx, rgb.data());
    if (ff_image_write(out, rgb.data(), W, H, &err) != 0) {
        std::fprintf(stderr, "triangle-cpp: %s\n", err.msg);
        return 1;
    }
    std::printf("triangle-cpp: ffraster %s, %dx%d frame in %s\n", ff_version(), W, H, out);
    return 0;
}
