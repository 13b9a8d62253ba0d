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

/// The environment a scene gets when none is asked for: black when something in it emits light,
/// else a uniform white sky so that a file without lights is still visible (lit like a clay
/// render). `emitters_are_lights`: whether emissive surfaces light the scene (they do in the
/// path tracer, not in the direct shader).
inline Environment default_environment(const Scene& scene, bool emitters_are_lights = false) {
    bool lit = !scene.lights.empty();
    if (emitters_are_lights)
        for (const Material& m : scene.materials)
            lit = lit || (m.emissive_factor * m.emissive_strength) != glm::vec3(0.0f);
    return Environment{lit ? glm::vec3(0.0f) : glm::vec3(1.0f)};
}

}  // namespace glint
