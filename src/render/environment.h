#pragma once

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace glint {

/// Radiance arriving from infinitely far away, seen where rays escape the scene. For now a
/// constant; maps and skies belong to the path-tracing work.
struct Environment {
    glm::vec3 radiance{0.0f};

    glm::vec3 eval(const glm::vec3& /*dir*/) const { return radiance; }
    bool is_black() const { return radiance == glm::vec3(0.0f); }
};

/// The environment a scene gets when none is asked for: black when it has punctual lights, else a
/// uniform white sky so that a file without lights is still visible (lit like a clay render).
inline Environment default_environment(const Scene& scene) {
    return Environment{scene.lights.empty() ? glm::vec3(1.0f) : glm::vec3(0.0f)};
}

}  // namespace glint
