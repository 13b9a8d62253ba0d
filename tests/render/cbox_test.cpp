// The path tracer against an independent renderer: scenes/cornell_box.gltf scene 1 is Mitsuba 3's
// Cornell box, and tests/data/reference/cbox_reference.exr is Mitsuba's converged render of it.
// The metrics are those of the reference's README: per-channel image mean ratio, and the block
// error (mean over 8x8 blocks and channels of |glint - ref| / (ref + 0.01)).

#include <gtest/gtest.h>

#include <cmath>

#include "accel/bvh.h"
#include "image/image_io.h"
#include "render/path_integrator.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace glint {
namespace {

struct Metrics {
    glm::dvec3 mean_ratio;
    double block_error;
};

Metrics compare(const Film& film, const RgbaImage& ref) {
    glm::dvec3 sum(0), ref_sum(0);
    double block_error = 0;
    int blocks = 0;
    for (int by = 0; by < ref.height; by += 8)
        for (int bx = 0; bx < ref.width; bx += 8) {
            glm::dvec3 a(0), b(0);
            for (int y = by; y < by + 8; ++y)
                for (int x = bx; x < bx + 8; ++x) {
                    a += glm::dvec3(film.at(x, y).rgb);
                    b += glm::dvec3(glm::vec3(ref.at(x, y)));
                }
            sum += a;
            ref_sum += b;
            a /= 64.0, b /= 64.0;
            for (int c = 0; c < 3; ++c) block_error += std::abs(a[c] - b[c]) / (b[c] + 0.01);
            blocks += 3;
        }
    return {sum / ref_sum, block_error / blocks};
}

Film render_cbox(int spp, int max_depth) {
    const Scene scene = load_gltf(
        std::string(GLINT_SOURCE_DIR) + "/scenes/cornell_box.gltf",
        LoadOptions{
            .scene = 1, .anim_time = {}, .animation = {}, .variant = {}, .memory_budget = 0});
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    const Environment black;
    const PathIntegrator integrator(tracer, black, PathOptions{max_depth, false, {}});
    RenderOptions options;
    options.width = options.height = 256;
    options.spp = spp;
    options.seed = 3;
    return render(Camera(scene.cameras.at(0), 256, 256), integrator, options);
}

TEST(CornellBox, PathTracerMatchesMitsuba) {
    const RgbaImage ref =
        read_image(std::string(GLINT_SOURCE_DIR) + "/tests/data/reference/cbox_reference.exr");
    ASSERT_EQ(ref.width, 256);
    const Metrics m = compare(render_cbox(48, 64), ref);
    std::printf("mean ratio %.4f %.4f %.4f, block error %.4f\n", m.mean_ratio.r, m.mean_ratio.g,
                m.mean_ratio.b, m.block_error);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.mean_ratio[c], 1.0, 0.01) << "channel " << c;
    // At 48 spp noise alone gives about 1.4% block error (measured: means within 0.1%); a
    // missing cosine, a factor of pi, a double-counted light or a depth limit that is too low
    // moves these figures by several percent or more.
    EXPECT_LT(m.block_error, 0.025);
}

TEST(CornellBox, DepthLimitDarkensAsItShould) {
    // Direct lighting only (max depth 0) loses the interreflections: the image is far darker.
    const RgbaImage ref =
        read_image(std::string(GLINT_SOURCE_DIR) + "/tests/data/reference/cbox_reference.exr");
    const Metrics m = compare(render_cbox(4, 0), ref);
    EXPECT_LT(m.mean_ratio.r, 0.8);
}

}  // namespace
}  // namespace glint
