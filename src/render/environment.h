#pragma once

#include <glm/vec3.hpp>

namespace glint {

/// Radiance arriving from infinitely far away, seen where rays escape the scene. For now a
/// constant; maps and skies belong to the path-tracing work.
struct Environment {
    glm::vec3 radiance{0.0f};

    glm::vec3 eval(const glm::vec3& /*dir*/) const { return radiance; }
    bool is_black() const { return radiance == glm::vec3(0.0f); }
};

}  // namespace glint
