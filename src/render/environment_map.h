#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "image/rgba_image.h"
#include "render/distribution.h"
#include "render/environment.h"

namespace glint {

/// The data behind an equirectangular Environment: texels (intensity applied), the texel
/// distribution and the rotation. Texel (col, row) covers a cell uniform in phi and cos(theta);
/// it is chosen with probability proportional to luminance x its solid angle and then sampled
/// uniformly in solid angle inside, so the estimate L / pdf is constant across each texel.
class EnvironmentMap {
  public:
    EnvironmentMap(const RgbaImage& image, const EnvironmentPlacement& placement);

    glm::vec3 eval(const glm::vec3& dir) const;
    EnvSample sample(glm::vec2 u) const;
    float pdf(const glm::vec3& dir) const;
    glm::vec3 integral() const { return integral_; }
    /// True when every texel is black (then the Environment is made black instead).
    bool is_black() const { return integral_ == glm::vec3(0.0f); }

  private:
    /// World direction to the map's frame, and back (the rotation about +Y).
    glm::vec3 to_map(const glm::vec3& d) const;
    glm::vec3 to_world(const glm::vec3& d) const;
    /// Texel index of a map-frame direction.
    glm::ivec2 texel_of(const glm::vec3& d) const;
    /// Solid angle of one texel of row `row`.
    float texel_solid_angle(int row) const;

    int width_, height_;
    std::vector<glm::vec3> texels_;  ///< Row-major, row 0 at the top (+Y).
    std::vector<float> cos_theta_;   ///< height + 1 row edges, cos of the angle from +Y.
    Distribution2D distribution_;
    glm::vec3 integral_{0.0f};
    float cos_rotation_, sin_rotation_;
};

}  // namespace glint
