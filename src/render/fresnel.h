#pragma once

#include <algorithm>
#include <cmath>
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

/// The exact Fresnel reflectance of unpolarized light at a smooth dielectric interface: light
/// arrives at cos(theta_i) = cos_i > 0 on one side, and `eta` is the index of refraction on the
/// far side over the index on its own. 1 beyond the critical angle (total internal reflection).
inline float fresnel_dielectric(float cos_i, float eta) {
    cos_i = std::clamp(cos_i, 0.0f, 1.0f);
    const float sin2_t = (1.0f - cos_i * cos_i) / (eta * eta);
    if (sin2_t >= 1.0f) return 1.0f;
    const float cos_t = std::sqrt(1.0f - sin2_t);
    const float parallel = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const float perpendicular = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return 0.5f * (parallel * parallel + perpendicular * perpendicular);
}

}  // namespace glint
