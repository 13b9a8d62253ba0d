#include "render/sky.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "image/luminance.h"
#include "render/equirect.h"
#include "render/sampling.h"

namespace glint {
namespace {

/// cos of the sun's angular radius: directions with a larger dot product see the disc.
float cos_sun_radius(const SkyModel& sky) {
    return std::cos(glm::radians(sky.sun_radius_degrees));
}

/// The disc's radiance: sun_irradiance over its solid angle 2 pi (1 - cos r), in luminance.
glm::vec3 sun_radiance(const SkyModel& sky) {
    const float solid_angle = 2.0f * pi * (1.0f - cos_sun_radius(sky));
    const float y = luminance(sky.sun_color);
    return y > 0.0f ? sky.sun_color * (sky.sun_irradiance / (solid_angle * y)) : glm::vec3(0.0f);
}

/// Everything but the disc: gradient, glow and ground.
glm::vec3 smooth_sky(const SkyModel& sky, const glm::vec3& dir, const glm::vec3& sun) {
    if (dir.y < 0.0f) return sky.ground;
    const float blend = std::sqrt(std::min(dir.y, 1.0f));
    const glm::vec3 gradient = sky.horizon + (sky.zenith - sky.horizon) * blend;
    const float c = glm::dot(dir, sun) - 1.0f;  // cos g - 1, in [-2, 0].
    const float glow = 0.6f * std::exp(80.0f * c) + 0.25f * std::exp(6.0f * c);
    // Fade the glow over the lowest few degrees so that it meets the ground without a bright rim.
    const float fade = std::min(dir.y * 10.0f, 1.0f);
    return gradient + sky.glow * (glow * fade);
}

}  // namespace

glm::vec3 sun_direction(const SkyModel& sky) {
    const float el = glm::radians(sky.sun_elevation_degrees),
                az = glm::radians(sky.sun_azimuth_degrees);
    return {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}

glm::vec3 sky_radiance(const SkyModel& sky, const glm::vec3& dir) {
    const glm::vec3 sun = sun_direction(sky);
    glm::vec3 l = smooth_sky(sky, dir, sun);
    if (glm::dot(dir, sun) >= cos_sun_radius(sky) && dir.y >= 0.0f) l += sun_radiance(sky);
    return l;
}

RgbaImage tabulate_sky(const SkyModel& sky, int width, int height) {
    const glm::vec3 sun = sun_direction(sky), disc = sun_radiance(sky);
    const float cos_radius = cos_sun_radius(sky);
    // A texel whose centre is further from the sun than the disc's radius plus the texel's
    // half-diagonal (at most pi / height for a 2:1 map; 2 pi / width bounds wider ones) cannot
    // touch the disc.
    const float reach =
        glm::radians(sky.sun_radius_degrees) + 2.0f * pi / float(std::min(width, 2 * height));
    const float cos_reach = std::cos(std::min(reach, pi));
    constexpr int n = 32;  // Stratified points per texel side for the disc's coverage.
    return tabulate_equirect(width, height, [&](int col, int row, const glm::vec3& dir) {
        glm::vec3 l = smooth_sky(sky, dir, sun);
        if (glm::dot(dir, sun) >= cos_reach) {
            int inside = 0;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const glm::vec3 d = equirect_to_direction(
                        {(float(col) + (float(i) + 0.5f) / n) / float(width),
                         (float(row) + (float(j) + 0.5f) / n) / float(height)});
                    inside += glm::dot(d, sun) >= cos_radius && d.y >= 0.0f;
                }
            l += disc * (float(inside) / float(n * n));
        }
        return l;
    });
}

}  // namespace glint
