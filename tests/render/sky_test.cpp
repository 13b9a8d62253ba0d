#include "render/sky.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "image/luminance.h"
#include "render/environment.h"
#include "render/equirect.h"
#include "render/sampling.h"

namespace glint {
namespace {

TEST(Sky, SunDirectionFollowsElevationAndAzimuth) {
    SkyModel sky;
    sky.sun_elevation_degrees = 90.0f;
    EXPECT_NEAR(glm::length(sun_direction(sky) - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
    sky.sun_elevation_degrees = 0.0f;
    sky.sun_azimuth_degrees = 0.0f;
    EXPECT_NEAR(glm::length(sun_direction(sky) - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
    sky.sun_azimuth_degrees = 90.0f;
    EXPECT_NEAR(glm::length(sun_direction(sky) - glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
    const glm::vec3 d = sun_direction(SkyModel{});
    EXPECT_NEAR(std::asin(d.y) * 180.0f / pi, 35.0f, 1e-3f);
    EXPECT_GT(d.x, 0.0f);
    EXPECT_GT(d.z, d.x);
}

TEST(Sky, GradientGlowSunAndGround) {
    const SkyModel sky;
    const glm::vec3 sun = sun_direction(sky);
    EXPECT_EQ(sky_radiance(sky, {0, -1, 0}), sky.ground);
    EXPECT_EQ(sky_radiance(sky, glm::normalize(glm::vec3(1, -0.01f, 0))), sky.ground);
    // The zenith is bluer than the horizon; the sun outshines everything by orders of magnitude.
    const glm::vec3 zenith = sky_radiance(sky, {0, 1, 0});
    const glm::vec3 away = -glm::vec3(sun.x, 0, sun.z) / glm::length(glm::vec3(sun.x, 0, sun.z));
    const glm::vec3 horizon = sky_radiance(sky, glm::normalize(away + glm::vec3(0, 0.02f, 0)));
    EXPECT_GT(zenith.b / zenith.r, horizon.b / horizon.r);
    EXPECT_GT(luminance(sky_radiance(sky, sun)), 1000.0f * luminance(zenith));
    // Just outside the disc the glow is brighter than the sky opposite the sun.
    const glm::vec3 beside = glm::normalize(sun + glm::vec3(0, 0.03f, 0));
    EXPECT_LT(luminance(sky_radiance(sky, beside)), 100.0f);
    EXPECT_GT(luminance(sky_radiance(sky, beside)), 1.5f * luminance(horizon));
}

TEST(Sky, TableKeepsTheSunsIrradianceAndTheSmoothSky) {
    SkyModel sky;
    SkyModel no_sun = sky;
    no_sun.sun_irradiance = 0.0f;
    for (int width : {256, 1024}) {
        const Environment with = Environment::equirect(tabulate_sky(sky, width, width / 2));
        const Environment without = Environment::equirect(tabulate_sky(no_sun, width, width / 2));
        // The disc is small, so its integral over the sphere is its irradiance at normal incidence.
        EXPECT_NEAR(luminance(with.integral() - without.integral()), sky.sun_irradiance,
                    0.02f * sky.sun_irradiance)
            << width;
    }
    const RgbaImage table = tabulate_sky(sky, 64, 32);
    for (glm::ivec2 t : {glm::ivec2(3, 4), glm::ivec2(40, 12), glm::ivec2(10, 20)}) {
        const glm::vec3 dir = equirect_to_direction({(t.x + 0.5f) / 64.0f, (t.y + 0.5f) / 32.0f});
        const glm::vec3 expected = sky_radiance(sky, dir);
        const glm::vec4 got = table.at(t.x, t.y);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-6f);
    }
    // The texel holding the sun's centre is the brightest.
    const Environment env = Environment::equirect(table);
    const glm::vec3 at_sun = env.eval(sun_direction(sky));
    for (const glm::vec4& p : table.pixels) EXPECT_LE(luminance(glm::vec3(p)), luminance(at_sun));
}

TEST(Sky, SunSamplesMatchItsShareOfTheLight) {
    const SkyModel sky;
    const Environment env = Environment::equirect(tabulate_sky(sky, 512, 256));
    const float share = sky.sun_irradiance / luminance(env.integral());
    int near_sun = 0;
    constexpr int n = 20000;
    for (int k = 0; k < n; ++k) {
        const glm::vec2 u((k % 200 + 0.5f) / 200.0f, (k / 200 + 0.5f) / 100.0f);
        near_sun += glm::dot(env.sample(u).wi, sun_direction(sky)) > std::cos(0.03f);
    }
    // The glow adds a little near the disc; nothing else comes close.
    EXPECT_GT(float(near_sun) / n, share * 0.97f);
    EXPECT_LT(float(near_sun) / n, share * 1.10f);
}

}  // namespace
}  // namespace glint
