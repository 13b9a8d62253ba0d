#pragma once

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "image/rgba_image.h"
#include "render/sampling.h"

namespace glint {

// The equirectangular (latitude-longitude) mapping between directions and image coordinates,
// the one Blender and three.js use, in glTF's right-handed +Y-up world. Image coordinates
// (u, v) are in [0, 1]^2 with u = column / width from the left and v = row / height from the top:
//   - row 0 (v = 0) is straight up (+Y), the bottom row straight down (-Y), v = 1/2 the horizon;
//   - along the horizon, u = 1/2 (the middle column) faces +X, u = 1/4 faces -Z (a default glTF
//     camera's view), u = 3/4 faces +Z and both side edges face -X.
// Seen from inside, the image is not mirrored: turning right from -Z (towards +X) moves right
// across the image. With theta the angle from +Y and phi = 2 pi (u - 1/2):
//   dir = (sin theta cos phi, cos theta, sin theta sin phi),  theta = pi v.

/// The image coordinates of a direction (any length but zero).
inline glm::vec2 direction_to_equirect(const glm::vec3& d) {
    // atan2 of the horizontal length keeps theta accurate near the poles, where acos is not.
    const float theta = std::atan2(std::sqrt(d.x * d.x + d.z * d.z), d.y);
    return {0.5f + std::atan2(d.z, d.x) * (0.5f / pi), theta / pi};
}

/// The unit direction at image coordinates (u, v).
inline glm::vec3 equirect_to_direction(glm::vec2 uv) {
    const float theta = pi * uv.y, phi = 2.0f * pi * (uv.x - 0.5f);
    const float s = std::sin(theta);
    return {s * std::cos(phi), std::cos(theta), s * std::sin(phi)};
}

/// A width x height equirectangular map whose texel (col, row) holds radiance(col, row, dir),
/// dir the unit direction through the texel's centre; alpha 1.
template <class Radiance>
RgbaImage tabulate_equirect(int width, int height, Radiance radiance) {
    RgbaImage image;
    image.width = width;
    image.height = height;
    image.pixels.resize(std::size_t(width) * std::size_t(height));
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col) {
            const glm::vec3 dir = equirect_to_direction(
                {(float(col) + 0.5f) / float(width), (float(row) + 0.5f) / float(height)});
            image.pixels[std::size_t(row) * std::size_t(width) + std::size_t(col)] =
                glm::vec4(radiance(col, row, dir), 1.0f);
        }
    return image;
}

}  // namespace glint
