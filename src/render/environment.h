#pragma once

#include <algorithm>
#include <cmath>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace glint {

/// A direction towards the environment, drawn for next-event estimation.
struct EnvSample {
    glm::vec3 wi;  ///< Unit.
    glm::vec3 radiance;
    float pdf;  ///< Solid-angle density.
};

/// Radiance arriving from infinitely far away, seen where rays escape the scene. For now a
/// constant; maps and skies belong to the path-tracing work.
struct Environment {
    glm::vec3 radiance{0.0f};

    glm::vec3 eval(const glm::vec3& /*dir*/) const { return radiance; }
    bool is_black() const { return radiance == glm::vec3(0.0f); }
    /// A uniformly distributed direction on the sphere.
    EnvSample sample(glm::vec2 u) const {
        const float z = 1.0f - 2.0f * u.x;
        const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        const float phi = 6.283185307f * u.y;
        return {{r * std::cos(phi), r * std::sin(phi), z}, radiance, pdf({})};
    }
    float pdf(const glm::vec3& /*dir*/) const { return 0.0795774715f; }  // 1 / (4 pi)
};

/// The environment a scene gets when none is asked for: black when something in it is meant to
/// light it, else a uniform white sky so that a file without lights is still visible (lit like
/// a clay render). Punctual lights count, and so do emissive materials brighter than 1 (that
/// takes KHR_materials_emissive_strength): at strength 1 or below, emission is the glow of a
/// screen or an LED texture, far too weak to be a model's only light.
inline Environment default_environment(const Scene& scene) {
    bool lit = !scene.lights.empty();
    for (const Material& m : scene.materials) {
        const glm::vec3 e = m.emissive_factor * m.emissive_strength;
        lit = lit || std::max(e.x, std::max(e.y, e.z)) > 1.0f;
    }
    return Environment{lit ? glm::vec3(0.0f) : glm::vec3(1.0f)};
}

}  // namespace glint
