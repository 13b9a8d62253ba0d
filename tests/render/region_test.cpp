// A region of the frame renders the same bits as those pixels of the whole frame: the seeding by
// frame coordinates is what lets glint split a frame across machines.

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

#include "accel/bvh.h"
#include "render/path_integrator.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace glint {
namespace {

class Region : public ::testing::Test {
  protected:
    Film render_window(const PixelWindow& window, int threads) const {
        RenderOptions options;
        options.width = 48;
        options.height = 30;
        options.spp = 3;
        options.seed = 7;
        options.threads = threads;
        options.tile_size = 8;
        options.region = window;
        return render(Camera(scene_.cameras.at(0), options.width, options.height), integrator_,
                      options);
    }

    Scene scene_ = load_gltf(
        std::string(GLINT_SOURCE_DIR) + "/scenes/cornell_box.gltf",
        LoadOptions{
            .scene = 1, .anim_time = {}, .animation = {}, .variant = {}, .memory_budget = 0});
    Bvh bvh_{geometry_triangles(scene_)};
    Tracer tracer_{scene_, bvh_};
    PathIntegrator integrator_{tracer_, Environment{glm::vec3(0.0f)}, PathOptions{5, false, {}}};
};

TEST_F(Region, FilmHoldsTheRegionWithTheFullFramesBits) {
    const Film full = render_window({}, 2);
    ASSERT_EQ(full.width(), 48);
    // Odd offsets and sizes, so the region's own tiles do not line up with the full frame's.
    for (const PixelWindow w : {PixelWindow{5, 3, 22, 17}, PixelWindow{0, 29, 48, 30},
                                PixelWindow{47, 0, 48, 30}, PixelWindow{13, 11, 14, 12}}) {
        const Film part = render_window(w, w.x0 % 2 + 1);
        ASSERT_EQ(part.width(), w.width());
        ASSERT_EQ(part.height(), w.height());
        int differing = 0;
        for (int y = 0; y < w.height(); ++y)
            for (int x = 0; x < w.width(); ++x)
                differing += std::memcmp(&part.at(x, y), &full.at(w.x0 + x, w.y0 + y),
                                         sizeof(FilmPixel)) != 0;
        EXPECT_EQ(differing, 0) << "region " << to_string(w);
    }
}

TEST_F(Region, NeighbouringPixelsDiffer) {
    // Guards the test above: a region shifted by one pixel must not match (else it proves nothing).
    const Film a = render_window({10, 10, 20, 20}, 1);
    const Film b = render_window({11, 10, 21, 20}, 1);
    int differing = 0;
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) differing += a.at(x, y).rgb != b.at(x, y).rgb;
    EXPECT_GT(differing, 50);
}

TEST_F(Region, OutsideTheFrameIsRefused) {
    EXPECT_THROW(render_window({40, 0, 49, 30}, 1), std::invalid_argument);
    EXPECT_THROW(render_window({-1, 0, 4, 4}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace glint
