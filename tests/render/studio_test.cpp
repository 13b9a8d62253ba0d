// The default studio lighting, pinned: its power, its direction and its colour must not drift
// silently, and it must shade a white model with clear form.

#include "render/studio.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "render/environment.h"
#include "render/equirect.h"
#include "render/sampling.h"

namespace glint {
namespace {

/// What a white Lambertian surface facing `n` reflects under the studio: irradiance / pi,
/// integrated over a fine latitude-longitude grid.
float white_lambert(const StudioModel& studio, glm::vec3 n) {
    n = glm::normalize(n);
    const int w = 1024, h = 512;
    double sum = 0.0;
    for (int j = 0; j < h; ++j) {
        const float v = (float(j) + 0.5f) / h;
        const double solid_angle = (2.0 * pi / w) * (pi / h) * std::sin(pi * v);
        for (int i = 0; i < w; ++i) {
            const glm::vec3 d = equirect_to_direction({(float(i) + 0.5f) / w, v});
            const float c = glm::dot(d, n);
            if (c > 0.0f) sum += double(studio_radiance(studio, d)) * c * solid_angle;
        }
    }
    return float(sum / pi);
}

TEST(Studio, IsGreyEverywhere) {
    const RgbaImage map = tabulate_studio(StudioModel{});
    ASSERT_EQ(map.width, 512);
    ASSERT_EQ(map.height, 256);
    for (const glm::vec4& p : map.pixels) {
        ASSERT_EQ(p.r, p.g);
        ASSERT_EQ(p.g, p.b);
        ASSERT_GT(p.r, 0.0f);
    }
}

TEST(Studio, PowerAndDirectionArePinned) {
    const Environment env = Environment::equirect(tabulate_studio(StudioModel{}));
    const glm::vec3 total = env.integral();
    EXPECT_EQ(total.r, total.g);
    EXPECT_EQ(total.g, total.b);
    EXPECT_NEAR(total.r, 5.3195f, 5.3195f * 1e-3f);  // W/m^2 over the sphere.
    // The radiance-weighted mean direction: the light comes mostly from above, at the viewer's
    // left, from the viewer's side.
    const RgbaImage map = tabulate_studio(StudioModel{});
    glm::dvec3 mean(0.0);
    for (int j = 0; j < map.height; ++j)
        for (int i = 0; i < map.width; ++i) {
            const glm::vec2 uv((float(i) + 0.5f) / map.width, (float(j) + 0.5f) / map.height);
            mean += glm::dvec3(equirect_to_direction(uv)) * double(map.at(i, j).r) *
                    double(std::sin(pi * uv.y));
        }
    const glm::vec3 dir = glm::normalize(glm::vec3(mean));
    EXPECT_NEAR(dir.x, -0.1402f, 1e-3f);
    EXPECT_NEAR(dir.y, 0.9227f, 1e-3f);
    EXPECT_NEAR(dir.z, 0.3590f, 1e-3f);
}

TEST(Studio, AWhiteModelShowsItsForm) {
    const StudioModel studio;
    const float key = white_lambert(studio, studio.key.direction);
    const float away = white_lambert(studio, -studio.key.direction);
    const float top = white_lambert(studio, {0, 1, 0});
    const float bottom = white_lambert(studio, {0, -1, 0});
    EXPECT_GT(key, 0.8f);
    EXPECT_LT(key, 1.2f);
    EXPECT_GT(away, 0.1f);
    EXPECT_LT(away, 0.35f);
    EXPECT_GT(key / away, 3.0f);    // Form: the lit side stands out from the shadowed one.
    EXPECT_GT(top, 2.0f * bottom);  // Lit from above, as people expect.
    // The backdrop is darker than the lit side and not brighter than the darkest side.
    EXPECT_LT(studio_backdrop, 0.5f * key);
    EXPECT_LE(studio_backdrop, away);
}

}  // namespace
}  // namespace glint
