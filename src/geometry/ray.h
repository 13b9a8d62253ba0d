#pragma once

#include <glm/vec3.hpp>
#include <limits>

namespace glint {

/// A ray segment: the points origin + t * dir for t in [t_min, t_max].
struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 dir{0.0f, 0.0f, -1.0f};
    float t_min = 0.0f;
    float t_max = std::numeric_limits<float>::infinity();
};

}  // namespace glint
