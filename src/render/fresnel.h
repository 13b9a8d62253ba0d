#pragma once

#include <algorithm>
#include <glm/vec3.hpp>

namespace glint {

/// Schlick's Fresnel weight (1 - c)^5 at cos(theta) = c: F = f0 + (1 - f0) schlick_weight(c).
inline float schlick_weight(float c) {
    const float m = std::clamp(1.0f - c, 0.0f, 1.0f);
    const float m2 = m * m;
    return m2 * m2 * m;
}

/// Schlick's Fresnel reflectance f0 + (1 - f0) (1 - c)^5, per channel.
inline glm::vec3 schlick_fresnel(const glm::vec3& f0, float c) {
    return f0 + (1.0f - f0) * schlick_weight(c);
}

/// The F0 of a dielectric of index of refraction ior against air: ((ior - 1) / (ior + 1))^2.
inline float dielectric_f0(float ior) {
    const float r = (ior - 1.0f) / (ior + 1.0f);
    return r * r;
}

}  // namespace glint
